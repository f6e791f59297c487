"""Raised-cosine bump at a given time, (5.24), (5.53), (7.26), (7.46):
zr = (h/2)(1 − cos(ω(t − t0))) for t0 ≤ t ≤ t1, else 0 (the book's t0 = 1 s, t1 = 1.25 s,
ω = 8π or 6π; since ω·t0 is a multiple of 2π this equals the book's cos(ωt))."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import model_validator

from suspctl.section import NonNegative, Positive
from suspctl.roads.base import RoadSpec
from suspctl.roads.profile import RoadProfile, delayed


class RaisedCosineSpec(RoadSpec):
    type: Literal["raised_cosine"]
    height: Positive
    """Bump height h (m)."""
    omega: Positive
    """ω (rad/s)."""
    start: NonNegative = 1.0
    """Time t0 the bump starts (s)."""
    end: Positive = 1.25
    """Time t1 the bump ends (s)."""
    speed: Positive | None = None
    """Vehicle speed (m/s), needed only to delay the rear wheels by (a+b)/V."""

    @model_validator(mode="after")
    def _ordered(self) -> "RaisedCosineSpec":
        if self.end <= self.start:
            raise ValueError("end must be after start")
        return self

    def profile(self, t: np.ndarray, delays: np.ndarray) -> RoadProfile:
        tau = delayed(t, delays) - self.start
        on = (tau >= 0) & (tau <= self.end - self.start)
        z = np.where(on, 0.5 * self.height * (1 - np.cos(self.omega * tau)), 0.0)
        zdot = np.where(on, 0.5 * self.height * self.omega * np.sin(self.omega * tau), 0.0)
        return RoadProfile(t, z, zdot)
