"""How long a body displacement takes to die out (Sect. 5.2's settling time): the first
time after which |x| stays within 2 % of its peak over the run, and the final |x| as a
fraction of the peak (near 1 for a motion that never settles, a road-driven one)."""

from __future__ import annotations

import numpy as np

from suspctl.evaluation.metrics.base import RunMetric
from suspctl.vehicles.signals import Kind

BAND = 0.02
"""The settling band, a fraction of the peak |x|."""


def settling_time(x: np.ndarray, dt: float, band: float = BAND) -> float:
    """The first time (s, from the record's start) after which |x| ≤ band·max|x| for good;
    0 for a record that never leaves the band (a zero signal)."""
    a = np.abs(np.asarray(x, dtype=float))
    outside = np.nonzero(a > band * a.max())[0]
    return 0.0 if outside.size == 0 else float(min(outside[-1] + 1, a.size - 1) * dt)


class Settling(RunMetric):
    kind = "settling"

    @staticmethod
    def applies(signal) -> bool:
        return signal.kind is Kind.DISPLACEMENT

    @staticmethod
    def compute(x, dt, signal, signals) -> dict[str, float]:
        a = np.abs(x)
        peak = float(a.max())
        return {"settling_time": settling_time(x, dt),
                "final_ratio": float(a[-1] / peak) if peak > 0 else 0.0}
