"""RMS and peak |·| of every signal and, where the signal has a limit (stroke x1max,
static tire deflection or load, umax), the peak and RMS ratios to it, which the book's
constraints require below 1."""

from __future__ import annotations

import numpy as np

from suspctl.evaluation.metrics.base import RunMetric
from suspctl.vehicles.signals import Kind


class Amplitude(RunMetric):
    kind = "amplitude"

    @staticmethod
    def applies(signal) -> bool:
        return signal.kind is not Kind.STROKE_VELOCITY

    @staticmethod
    def compute(x, dt, signal, signals) -> dict[str, float]:
        out = {"rms": float(np.sqrt(np.mean(x**2))), "peak": float(np.max(np.abs(x)))}
        if signal.limit is not None:
            out["peak_ratio"] = out["peak"] / signal.limit
            out["rms_ratio"] = out["rms"] / signal.limit
        return out
