"""Velocity pulse, (3.32) and (6.35): w = żr = a·sin(2πft) for 0 ≤ t ≤ 1/f, else 0."""

from __future__ import annotations

from typing import Literal

import numpy as np

from suspctl.section import NonNegative, Positive
from suspctl.roads.base import RoadSpec
from suspctl.roads.profile import RoadProfile, delayed


class VelocityPulseSpec(RoadSpec):
    type: Literal["velocity_pulse"]
    amplitude: Positive
    """Peak road velocity a (m/s)."""
    frequency: Positive
    """f (Hz); the pulse lasts T = 1/f."""
    start: NonNegative = 0.0
    speed: Positive | None = None
    """Vehicle speed (m/s), needed only to delay the rear wheels."""

    def profile(self, t: np.ndarray, delays: np.ndarray) -> RoadProfile:
        tau = delayed(t, delays) - self.start
        on = (tau >= 0) & (tau <= 1.0 / self.frequency)
        w = 2 * np.pi * self.frequency
        zdot = np.where(on, self.amplitude * np.sin(w * tau), 0.0)
        z = np.where(on, self.amplitude / w * (1 - np.cos(w * tau)), 0.0)  # a full period: back to 0
        return RoadProfile(t, z, zdot)
