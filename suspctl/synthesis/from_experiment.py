"""A controller designed by another experiment, taken through the cache (Chapter 8 uses
the Sect. 2.1 design this way instead of copying its gain): if that experiment's design
changes, this one follows."""

from __future__ import annotations

import dataclasses
from typing import Literal

from suspctl.artifacts.design import Design
from suspctl.section import Name
from suspctl.synthesis.base import ControllerSpec


class FromExperimentSpec(ControllerSpec):
    type: Literal["from_experiment"]
    experiment: str
    """The other experiment file, relative to this one's folder."""
    controller: Name
    """The controller of that experiment."""

    def upstream(self) -> list[tuple[str, str]]:
        return [(self.experiment, self.controller)]

    def design(self, plants, limits, *, upstream=(), **_) -> Design:
        (design,) = upstream
        return dataclasses.replace(design, type=self.type, certificate=None,
                                   source=f"{self.experiment}: controllers.{self.controller}")
