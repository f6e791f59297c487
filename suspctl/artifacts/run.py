"""The simulate stage's artifact: one controller on one input (on one vehicle variant)."""

from __future__ import annotations

from dataclasses import dataclass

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
