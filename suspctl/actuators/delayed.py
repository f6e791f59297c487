"""Input delay (Sect. 6.1): u(t) = commanded(t − d), e.g. ẋ = A x + B K x(t − d) + Bw w.

The run keeps the command of every step (the controller's output at t[k], the first
Runge–Kutta stage); between steps it is interpolated linearly, as the road is, so the
stages at t[k] + dt/2 read the mean of two stored commands. d must be a whole number
(≥ 1) of steps, so every command read is already stored. Before the first command arrives
(t < d) the actuator delivers nothing: the book's zero initial function on [−d, 0].
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar, Literal

import numpy as np

from suspctl.actuators.capabilities import HeldInput, LoopCertificate, LoopResponse
from suspctl.actuators.grid import whole_steps
from suspctl.actuators.protocol import Stateless
from suspctl.actuators.spec import ActuatorSpec
from suspctl.evaluation.delay_stability import certify_delayed, delayed_loop
from suspctl.evaluation.delay_stability import response as delayed_response
from suspctl.limits import Limits
from suspctl.section import Positive


@dataclass(frozen=True)
class Delayed:
    delay: float
    """d (s)."""

    def for_run(self, t: np.ndarray, n_inputs: int) -> "_DelayLine":
        return _DelayLine(t, whole_steps(self.delay, t, "input delay d"), n_inputs)


class _DelayLine(Stateless):
    def __init__(self, t: np.ndarray, m: int, n_inputs: int):
        self.t, self.dt = t, t[1] - t[0]
        # Row j + m: the command at t[j]; the first m rows are the zero initial function.
        self.history = np.zeros((t.size + m, n_inputs))
        self.m = m
        self.k = 0

    def begin_step(self, k: int, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> None:
        self.k = k
        self.history[k + self.m] = commanded

    def applied(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                x: np.ndarray) -> np.ndarray:
        # t − d lies between t[k − m] and t[k + 1 − m]: rows k and k + 1.
        before = self.history[self.k]
        f = (t - self.t[self.k]) / self.dt
        return before + f * (self.history[self.k + 1] - before) if f else before


class DelayedSpec(ActuatorSpec, LoopCertificate, LoopResponse, HeldInput):
    type: Literal["delayed"]
    delay: Positive
    """Input delay d (s), Sect. 6.1; a whole number of simulation steps."""

    certificate_title: ClassVar[str] = "the delayed loop's certificate"

    def build(self, limits: Limits, model=None) -> Delayed:
        return Delayed(self.delay)

    def loop_certificate(self, plant, law, gamma: float | None, bound) -> dict:
        """The loop ẋ = A x + B K x(t − d): rightmost roots two ways (spectral and Padé),
        the entire and band norms with the delay, and the norm γ bounds against γ."""
        band = tuple(bound.band_hz) if bound is not None and bound.norm == "band" else None
        return certify_delayed(delayed_loop(plant, law, self.delay), gamma, band)

    def loop_response(self, plant, law, output: str, f_hz):
        """G(j2πf) of w → output with the delay in the loop."""
        return delayed_response(delayed_loop(plant, law, self.delay), output, f_hz)

    def held_steps(self, dt: float) -> dict[str, int]:
        return {"delay_steps": whole_steps(self.delay, np.array([0.0, dt]), "input delay d")}
