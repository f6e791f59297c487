"""The mechanical power an actuator delivers, P = u·ẋ1 (W), and its energy; and the mean
of u·x1 that the book calls the power P of the actuator in Sect. 3.1.2 (its ratio δ)."""

from __future__ import annotations

import numpy as np

from suspctl.evaluation.metrics.base import RunMetric
from suspctl.vehicles.signals import Kind


class Power(RunMetric):
    kind = "power"

    @staticmethod
    def applies(signal) -> bool:
        return signal.kind is Kind.FORCE and signal.velocity is not None

    @staticmethod
    def compute(x, dt, signal, signals) -> dict[str, float]:
        """power_mean and power_peak of P; energy_net = ∫P dt, energy_drive =
        ∫max(P, 0) dt; force_stroke_mean = (1/T)∫u·x1 dt over the run."""
        p = x * signals[signal.velocity]
        duration = dt * (p.size - 1)
        net = float(np.trapezoid(p, dx=dt))
        return {"power_mean": net / duration, "power_peak": float(np.max(np.abs(p))),
                "energy_net": net, "energy_drive": float(np.trapezoid(np.maximum(p, 0), dx=dt)),
                "force_stroke_mean": float(np.trapezoid(x * signals[signal.stroke],
                                                     dx=dt)) / duration}
