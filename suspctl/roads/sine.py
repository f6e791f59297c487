"""Sine road zr = A·sin(2πft) (the 3 Hz road of Ch. 4 and Sect. 6.3)."""

from __future__ import annotations

from typing import Literal

import numpy as np

from suspctl.section import Positive
from suspctl.roads.base import RoadSpec
from suspctl.roads.profile import RoadProfile, delayed


class SineSpec(RoadSpec):
    type: Literal["sine"]
    amplitude: Positive
    """A (m)."""
    frequency: Positive
    """f (Hz)."""
    speed: Positive | None = None
    """Vehicle speed (m/s), needed only to delay the rear wheels."""

    def profile(self, t: np.ndarray, delays: np.ndarray) -> RoadProfile:
        w = 2 * np.pi * self.frequency
        tau = delayed(t, delays)
        return RoadProfile(t, self.amplitude * np.sin(w * tau), self.amplitude * w * np.cos(w * tau))
