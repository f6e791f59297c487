"""The protocol of an actuator between the controller's command and the plant.

An actuator may have ODE states xa (the hydraulic force of (7.3)), which the engine
integrates with [x; ξ]; delays and sample-and-hold are not ODE states but memory of the
command on the step grid. So an actuator is prepared for one run with :meth:`for_run`,
which returns the object the engine integrates (:class:`ActuatorRun`): memoryless
actuators return themselves, the others a fresh object that owns the run's memory.

The engine's order within step k, from t[k] to t[k+1]:
``commanded = controller.output(t[k], …)``, ``run.begin_step(k, xa, commanded, x)``,
then ``applied`` and ``derivative`` at the Runge–Kutta stages t[k], t[k] + dt/2 and
t[k] + dt. Everything an actuator latches (a sample, a fault switching on) changes only
in ``begin_step``, so it switches between steps and never inside one.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np


class ActuatorRun(Protocol):
    n_states: int

    def initial_state(self) -> np.ndarray:
        """xa(0), shape (n_states,)."""

    def begin_step(self, k: int, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> None:
        """Step k starts at t[k] with state xa, this command and plant state x."""

    def applied(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                x: np.ndarray) -> np.ndarray:
        """The force delivered to the plant (n_inputs,) at a stage time t of the current step."""

    def derivative(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> np.ndarray:
        """ẋa, shape (n_states,)."""


class MeasuredRun(ActuatorRun, Protocol):
    """An actuator whose delivered force is a state, not a function of the command (the
    electro-hydraulic force of (7.3)): a law may measure it."""

    def measured(self, t: float, xa: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The force delivered now (n_inputs,), whatever is commanded."""


class Actuator(Protocol):
    def for_run(self, t: np.ndarray, n_inputs: int) -> ActuatorRun:
        """This actuator for one run on the uniform step grid t (s) with n_inputs forces."""


class Memoryless:
    """An actuator that remembers nothing between steps: it is its own run."""

    def for_run(self, t: np.ndarray, n_inputs: int) -> "Memoryless":
        return self

    def begin_step(self, k: int, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> None:
        pass


class Stateless:
    """An actuator without ODE states."""

    n_states = 0

    def initial_state(self) -> np.ndarray:
        return np.zeros(0)

    def derivative(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> np.ndarray:
        return xa  # empty, as the state it differentiates
