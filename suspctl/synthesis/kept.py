"""The compiled LMI programs a process keeps, so that a design solved at many values of its
scalars (a sweep over the sampling period h, Sect. 6.2; the (α, β2) grid of Sect. 6.1) is
canonicalised by cvxpy once and solved again with those scalars as Parameters.

A program is kept under the digest of everything it was built from except the Parameters'
values; each solve applies its values to the same canonical form, so a design's numbers
do not depend on whether its program was built for it or kept from another.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Any, Callable

from suspctl.fingerprint import digest


class KeptPrograms:
    """The last ``size`` programs built, by the digest of what built them."""

    def __init__(self, size: int):
        self.size = size
        self._programs: OrderedDict[str, Any] = OrderedDict()

    def get(self, built_from: dict, build: Callable[[], Any]) -> Any:
        """The program ``build()`` makes from ``built_from`` (digestible data), kept or
        built now."""
        key = digest(built_from)
        if key in self._programs:
            self._programs.move_to_end(key)
            return self._programs[key]
        self._programs[key] = build()
        while len(self._programs) > self.size:
            self._programs.popitem(last=False)
        return self._programs[key]

    def clear(self) -> None:
        self._programs.clear()

    def __len__(self) -> int:
        return len(self._programs)
