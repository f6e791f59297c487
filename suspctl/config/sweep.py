"""The ``sweep:`` entry of an experiment: keys of the experiment (dotted paths, as
``--set`` takes them) and the values each takes, combined as a grid (``product``: every
combination) or side by side (``zip``: the i-th value of each). Every combination is a
point: the experiment with those values set, named by them (``h=0p005``: the dots of a
value become ``p`` so that the name is one component of a metrics path).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import product
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from suspctl.section import Name, Section

MAX_POINTS = 2000
"""The most points one sweep may expand into."""
SIGNIFICANT = 12
"""Range values are rounded to this many significant digits (0.003, not 0.0030000000000000005)."""


class ValueRange(Section):
    """``num`` values from ``start`` to ``stop`` (both included), evenly spaced on a linear
    or a logarithmic scale."""

    start: float
    stop: float
    num: int = Field(ge=2, le=MAX_POINTS)
    scale: Literal["linear", "log"] = "linear"

    @model_validator(mode="after")
    def _log_positive(self) -> "ValueRange":
        if self.scale == "log" and (self.start <= 0 or self.stop <= 0):
            raise ValueError("a log range needs start > 0 and stop > 0")
        if self.start == self.stop:
            raise ValueError("start and stop must differ")
        return self

    def values(self) -> list[float]:
        spaced = (np.geomspace if self.scale == "log" else np.linspace)(self.start, self.stop,
                                                                         self.num)
        return [float(f"{v:.{SIGNIFICANT}g}") for v in spaced]


Value = float | int | str | bool


class SweepParameter(Section):
    """One swept key: its values (a list, or a range), and how tables and figures name it."""

    key: str | list[str] = Field(min_length=1)
    """A dotted path into the experiment, as ``--set`` takes it
    (``controllers.sd.actuator.0.period``), or several, each set to the value (the load
    range λ̄ of both designs Table 2.3 compares)."""
    name: Name
    """Short name: the column of the tables and the start of the point names (``h``)."""
    label: str = ""
    """Axis label without the unit (default: the name)."""
    unit: str = ""
    """SI unit of the values, shown on axes and in column headers (``s``)."""
    values: list[Value] | None = Field(default=None, min_length=1, max_length=MAX_POINTS)
    range: ValueRange | None = None

    @model_validator(mode="after")
    def _one_source(self) -> "SweepParameter":
        if (self.values is None) == (self.range is None):
            raise ValueError("give values or range (one of them)")
        if len(set(map(repr, self.taken()))) != len(self.taken()):
            raise ValueError("a value is given twice")
        if any(not part for key in self.keys for part in key.split(".")):
            raise ValueError("key must be a dotted path (a.b.c)")
        if len(set(self.keys)) != len(self.keys):
            raise ValueError("a key is given twice")
        return self

    @property
    def keys(self) -> list[str]:
        """The paths the values are set at."""
        return [self.key] if isinstance(self.key, str) else list(self.key)

    def taken(self) -> list[Value]:
        """The values, in order."""
        return list(self.values) if self.values is not None else self.range.values()

    @property
    def axis_label(self) -> str:
        text = self.label or self.name
        return f"{text} ({self.unit})" if self.unit else text


@dataclass(frozen=True)
class Point:
    """One point of a sweep: its name, the swept values by parameter name, and the
    overrides (key → value) that make its experiment."""

    name: str
    values: dict[str, Value]
    overrides: dict[str, Value]


def token(value: Value) -> str:
    """A value as it appears in a point name: no dots, no signs that read as operators."""
    text = repr(value) if isinstance(value, float) else str(value)
    return text.replace(".", "p").replace("-", "m").replace("+", "")


class SweepSpec(Section):
    parameters: list[SweepParameter] = Field(min_length=1, max_length=8)
    grid: Literal["product", "zip"] = "product"
    """product: every combination of the values; zip: the i-th value of each parameter
    together (all must have as many values)."""
    controllers: list[Name] | None = Field(default=None, min_length=1)
    """The controllers every point designs, runs and evaluates (None: all of the
    experiment's): the designs the swept keys change, without repeating at every point
    the ones they leave as they are."""

    @model_validator(mode="after")
    def _consistent(self) -> "SweepSpec":
        names = [p.name for p in self.parameters]
        keys = [k for p in self.parameters for k in p.keys]
        for what, items in (("name", names), ("key", keys)):
            repeated = sorted({x for x in items if items.count(x) > 1})
            if repeated:
                raise ValueError(f"two parameters have the {what} {repeated[0]!r}")
        counts = {len(p.taken()) for p in self.parameters}
        if self.grid == "zip" and len(counts) > 1:
            raise ValueError("grid: zip needs as many values for every parameter "
                             f"(they have {sorted(counts)})")
        n = (int(np.prod([len(p.taken()) for p in self.parameters])) if self.grid == "product"
             else counts.pop())
        if n > MAX_POINTS:
            raise ValueError(f"the sweep has {n} points, more than {MAX_POINTS}")
        for p in self.parameters:
            tokens = [token(v) for v in p.taken()]
            if len(set(tokens)) != len(tokens):
                raise ValueError(f"two values of {p.name} give the same point name")
        return self

    def points(self) -> list[Point]:
        """Every point, in order (the last parameter varying fastest for a product)."""
        columns = [p.taken() for p in self.parameters]
        combos = product(*columns) if self.grid == "product" else zip(*columns)
        out = []
        for combo in combos:
            values = {p.name: v for p, v in zip(self.parameters, combo)}
            out.append(Point(",".join(f"{n}={token(v)}" for n, v in values.items()), values,
                             {k: v for p, v in zip(self.parameters, combo) for k in p.keys}))
        return out
