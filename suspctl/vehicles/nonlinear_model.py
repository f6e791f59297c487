"""The protocol every vehicle model offers the nonlinear engine.

Coordinates are measured from the static equilibrium, so gravity does not appear in the
right-hand side; the static tire loads enter only as the limits of the tire-load ratios.
Road inputs arrive per wheel as displacement zr and velocity żr (see RoadProfile).

A model with compiled kernels also offers ``kernel()`` (its ``rhs``) and
``stroke_parameters``, the array of its stroke velocity in kernels
(:mod:`suspctl.vehicles.stroke_rates`), which an actuator across the stroke needs to run
compiled.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from suspctl.limits import Limits
from suspctl.vehicles.linear_plant import LinearPlant
from suspctl.vehicles.signals import Signal


class VehicleModel(Protocol):
    state_names: tuple[str, ...]
    actuator_names: tuple[str, ...]
    wheel_positions: tuple[tuple[float, float], ...]
    """(longitudinal distance behind the front axle, lateral offset, left positive) of each
    wheel (m); the road under wheel i is delayed by its longitudinal distance / V."""

    is_linear: bool
    """True when the model equals its linear plant, so the exact engine may simulate it."""

    def signal_meta(self, limits: Limits) -> dict[str, Signal]:
        """The named outputs with units and limits."""

    def stroke_velocity(self, x: np.ndarray) -> np.ndarray:
        """The stroke velocity across each actuator (n_actuators,) (m/s) at the state x."""

    def rhs(self, t: float, x: np.ndarray, u: np.ndarray, zr: np.ndarray,
            zr_dot: np.ndarray) -> np.ndarray:
        """ẋ for state x (n,), actuator forces u (n_u,), road zr, żr (n_wheels,)."""

    def signals(self, x: np.ndarray, u: np.ndarray, zr: np.ndarray, zr_dot: np.ndarray,
                t: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """Every signal of :meth:`signal_meta` over a trajectory: x (n, N), u (n_u, N),
        zr and żr (n_wheels, N) → arrays of shape (N,). ``t`` (N,) is needed by models with
        external forces (friction, lumped disturbance), which enter the accelerations."""

    def linear_plant(self, limits: Limits) -> LinearPlant:
        """The linear(ised) state-space form, where the model has one."""
