"""Isolated bump, (1.8)–(1.9): zr = (A/2)(1 − cos(2πVt/L)) for 0 ≤ t ≤ L/V."""

from __future__ import annotations

from typing import Literal

import numpy as np

from suspctl.section import NonNegative, Positive
from suspctl.roads.base import RoadSpec
from suspctl.roads.profile import RoadProfile, delayed


class BumpSpec(RoadSpec):
    type: Literal["bump"]
    amplitude: Positive
    """Bump height A (m)."""
    length: Positive
    """Bump length L (m)."""
    speed: Positive
    """Vehicle speed V (m/s)."""
    start: NonNegative = 0.0
    """Time the front wheel reaches the bump (s)."""

    def profile(self, t: np.ndarray, delays: np.ndarray) -> RoadProfile:
        tau = delayed(t, delays) - self.start
        on = (tau >= 0) & (tau <= self.length / self.speed)
        phase = 2 * np.pi * self.speed * tau / self.length
        z = np.where(on, 0.5 * self.amplitude * (1 - np.cos(phase)), 0.0)
        zdot = np.where(on, np.pi * self.amplitude * self.speed / self.length * np.sin(phase), 0.0)
        return RoadProfile(t, z, zdot)
