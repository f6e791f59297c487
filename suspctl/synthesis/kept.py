"""What a process keeps of the work of its syntheses, by the digest of what it was made from:
compiled LMI programs, so that a design solved at many values of its scalars (a sweep over
the sampling period h, Sect. 6.2; the (α, β2) grid of Sect. 6.1) is canonicalised by cvxpy
once and solved again with those scalars as Parameters; and designs that several entries
repeat (Step 1 of both force-tracking laws of Sect. 7.2).

A program is kept under everything it was built from except its Parameters' values; each
solve applies its values to the same canonical form, so a design's numbers do not depend
on whether its program was built for it or kept from another.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import Any, Callable

from suspctl.fingerprint import digest


class Kept:
    """The last ``size`` things built, by the digest of what built them."""

    def __init__(self, size: int):
        self.size = size
        self._kept: OrderedDict[str, Any] = OrderedDict()

    def get(self, built_from: dict, build: Callable[[], Any]) -> Any:
        """What ``build()`` makes from ``built_from`` (digestible data), kept or built now."""
        key = digest(built_from)
        if key in self._kept:
            self._kept.move_to_end(key)
            return self._kept[key]
        self._kept[key] = build()
        while len(self._kept) > self.size:
            self._kept.popitem(last=False)
        return self._kept[key]

    def clear(self) -> None:
        self._kept.clear()

    def __len__(self) -> int:
        return len(self._kept)
