"""An unmodelled force-rate disturbance d0 of (7.28), Ḟ = θ1(−Ctp F − A² ż2 + η) + d0,
placed after an actuator whose force is a state (the electro-hydraulic one): it adds the
integral D(t) = ∫₀ᵗ d0 dt to every force it passes on, so the delivered force F + D has
the rate Ḟ + d0. Sect. 7.2.3 takes d0 = d̄ = (−1)^round(t) (N/s): a square wave of period
2 s, switching at t = k + 1/2, whose integral stays within ±½ N.

Measured through a chain (``measured``), the law sees F + D as well: the disturbance is
the plant's, not a sensor error. The hydraulic force's own pressure term still reads its
state F (D is five orders of magnitude below A·Ps)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from suspctl.actuators.protocol import Memoryless, no_begin
from suspctl.actuators.spec import ActuatorSpec
from suspctl.kernels import Kernel, jitable
from suspctl.limits import Limits
from suspctl.section import Positive


# The kernels' parameters: [|d0|].

def _passed_on(p, t, xa, commanded, x):
    """F + D: the force passed on with the integral of d0."""
    return commanded + xa


@jitable
def _alternating(amplitude, t):
    """d0(t) = amplitude·(−1)^round(t) (N/s)."""
    return amplitude * (-1.0) ** np.round(t)


def _rate(p, t, xa, commanded, x):
    """Ḋ = d0(t) for every actuator."""
    return np.full(xa.size, _alternating(p[0], t))


@dataclass(frozen=True)
class ForceRateDisturbance(Memoryless):
    amplitude: float
    """|d0| (N/s)."""
    n_states: int
    """One integral D per actuator."""

    def initial_state(self) -> np.ndarray:
        return np.zeros(self.n_states)

    def rate(self, t: float) -> float:
        """d0(t) = amplitude·(−1)^round(t) (N/s)."""
        return _alternating(self.amplitude, t)

    def kernel(self) -> Kernel:
        return Kernel({"begin": no_begin, "applied": _passed_on, "rate": _rate},
                      np.array([self.amplitude], dtype=float))

    def applied(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                x: np.ndarray) -> np.ndarray:
        return _passed_on(None, t, xa, commanded, x)

    def derivative(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> np.ndarray:
        return _rate(np.array([self.amplitude]), t, xa, commanded, x)


class ForceRateDisturbanceSpec(ActuatorSpec):
    type: Literal["force_rate_disturbance"]
    shape: Literal["alternating"]
    """d0 = amplitude·(−1)^round(t), Sect. 7.2.3's d̄."""
    amplitude: Positive
    """|d0| (N/s); Sect. 7.2.3: d̄M = 1."""

    def build(self, limits: Limits, model) -> ForceRateDisturbance:
        return ForceRateDisturbance(self.amplitude, len(model.actuator_names))
