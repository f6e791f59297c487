"""The metrics of one run: every registered run metric on every signal it applies to, and
where an actuator stands between command and plant, how much it changed the command."""

from __future__ import annotations

import numpy as np

from suspctl.registry import METRICS
from suspctl.vehicles.signals import Signal


def run_metrics(signals: dict[str, np.ndarray], meta: dict[str, Signal], dt: float) -> dict:
    """Signal name → metric name → value, for the signals some metric applies to."""
    out: dict[str, dict] = {}
    for name, x in signals.items():
        for metric in METRICS.types().values():
            if metric.applies(meta[name]):
                out.setdefault(name, {}).update(metric.compute(x, dt, meta[name], signals))
    return out


def actuator_use(commanded: np.ndarray, applied: np.ndarray, dt: float) -> dict:
    """The time the applied force differs from the commanded force (saturated, faulty,
    limited by a circuit) and the peaks of both (N). For an actuator commanded by a force
    only: a valve opening (m) and the force it makes do not compare."""
    cmd, app = np.atleast_2d(commanded), np.atleast_2d(applied)
    differs = np.any(np.abs(cmd - app) > 1e-9 * (1 + np.abs(cmd)), axis=0)
    return {"time_limited": float(np.sum(differs[:-1]) * dt),
            "peak_commanded": float(np.max(np.abs(cmd))),
            "peak_applied": float(np.max(np.abs(app)))}
