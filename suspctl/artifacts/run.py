"""The simulate stage's artifact: one controller on one input (on one vehicle variant)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from suspctl.artifacts.record import Record


@dataclass(frozen=True)
class Run(Record):
    """Arrays on the step grid ``t`` (N,), vectors as (dimension, N)."""

    t: np.ndarray
    road_z: np.ndarray
    """zr under each wheel (n_wheels, N)."""
    road_zdot: np.ndarray
    engine: str
    """"exact" (discretised linear loop) or "rk4"."""
    state: np.ndarray
    """The plant state (the exact engine's closed loop: with the controller's state)."""
    signals: dict[str, np.ndarray]
    """Every output signal of the vehicle model, by name."""
    applied: np.ndarray | None = None
    """The forces the actuators delivered (rk4 and the held exact runs)."""
    commanded: np.ndarray | None = None
    """The controller's commands (rk4 only)."""
    controller_state: np.ndarray | None = None
    actuator_state: np.ndarray | None = None
    traces: dict[str, np.ndarray] = field(default_factory=dict)
    """The law's own signals (``traces`` of its RuntimeLaw), by name."""
    trace_labels: dict[str, str] = field(default_factory=dict)
    """Their labels, with units."""
    step_check: dict = field(default_factory=dict)
    """The half-step check (simulation.step_check): the signal whose RMS moved most when
    dt was halved, and by how much (a fraction)."""
