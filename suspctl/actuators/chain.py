"""Actuators in series: the command passes through each in turn, e.g.
``Chain(Delayed(d), Saturated(umax))`` delays the command, then clips it, and
``Chain(Saturated(umax), Faulty(6.0, effectiveness=0.6))`` clips, then loses 40 %."""

from __future__ import annotations

import numpy as np

from suspctl.actuators.protocol import Actuator, ActuatorRun


class Chain:
    def __init__(self, *actuators: Actuator):
        if not actuators:
            raise ValueError("a chain needs at least one actuator")
        self.actuators = actuators

    def for_run(self, t: np.ndarray, n_inputs: int) -> "_ChainRun":
        return _ChainRun(t, [a.for_run(t, n_inputs) for a in self.actuators])


class _ChainRun:
    """The runs in series; their states stacked in order."""

    def __init__(self, t: np.ndarray, runs: list[ActuatorRun]):
        self.t, self.runs = t, runs
        ends = np.cumsum([r.n_states for r in runs])
        self.slices = [slice(e - r.n_states, e) for r, e in zip(runs, ends)]
        self.n_states = int(ends[-1])
        # ẋa needs the runs up to the last one with states (and their inputs) only.
        last = max((i for i, r in enumerate(runs) if r.n_states), default=-1)
        self.stateful = list(zip(runs, self.slices))[:last + 1]

    def initial_state(self) -> np.ndarray:
        return np.concatenate([r.initial_state() for r in self.runs])

    def begin_step(self, k: int, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> None:
        # Each run latches its own input: the output of the runs before it at t[k].
        for r, s in zip(self.runs, self.slices):
            r.begin_step(k, xa[s], commanded, x)
            commanded = r.applied(self.t[k], xa[s], commanded, x)

    def applied(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                x: np.ndarray) -> np.ndarray:
        for r, s in zip(self.runs, self.slices):
            commanded = r.applied(t, xa[s], commanded, x)
        return commanded

    def measured(self, t: float, xa: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The last measurable force of the chain (a hydraulic actuator's), passed on
        through the stages after it (a fault scaling what it delivers)."""
        found = [i for i, r in enumerate(self.runs) if hasattr(r, "measured")]
        if not found:
            raise ValueError("no actuator of this chain measures its force")
        i = found[-1]
        force = self.runs[i].measured(t, xa[self.slices[i]], x)
        for r, s in zip(self.runs[i + 1:], self.slices[i + 1:]):
            force = r.applied(t, xa[s], force, x)
        return force

    def derivative(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> np.ndarray:
        parts = [np.zeros(0)]
        for r, s in self.stateful:
            parts.append(r.derivative(t, xa[s], commanded, x))
            commanded = r.applied(t, xa[s], commanded, x)
        return np.concatenate(parts)
