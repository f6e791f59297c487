"""The load-dependent state feedback of Sect. 2.2: u = K(ms) x with

    K(ms) = (Σ αi K̄i)(Σ αi P̄i)⁻¹                                        (2.104)–(2.105)
    α1 = (1/ms − 1/ms2) / (1/ms1 − 1/ms2),  α2 = 1 − α1                   (2.106)

for the two vertices ms1 = 320 − λ̄ and ms2 = 320 + λ̄ of the polytope affine in 1/ms.
The body mass is read at run time, so on a vehicle of mass ms the law is the static
gain K(ms): :meth:`LoadDependentGain.at` returns it as a LinearController, which both
engines run (the Controller protocol and the exact discretisation).

Outside [ms1, ms2] the design guarantees nothing; α is clipped to [0, 1], so a vehicle
lighter or heavier than the range gets the nearest vertex's gain K̄i P̄i⁻¹.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspctl.artifacts.design import Law
from suspctl.controllers.law import RuntimeLaw
from suspctl.controllers.linear import LinearController


@dataclass(frozen=True)
class LoadDependentGain(RuntimeLaw):
    kind = "load_dependent"
    shown_as = "load_dependent"

    P_bar: tuple[np.ndarray, np.ndarray]
    """P̄1, P̄2 (the inverse Lyapunov matrices at the vertices, (2.85))."""
    K_bar: tuple[np.ndarray, np.ndarray]
    """K̄1, K̄2 (K̄ = K P̄, (2.77))."""
    vertex_ms: tuple[float, float]
    """ms1 (α1 = 1) and ms2 (α2 = 1), kg."""

    def alpha(self, ms: float) -> np.ndarray:
        """(α1, α2) of (2.106), clipped to the polytope."""
        m1, m2 = self.vertex_ms
        a1 = float(np.clip((1 / ms - 1 / m2) / (1 / m1 - 1 / m2), 0.0, 1.0))
        return np.array([a1, 1.0 - a1])

    def gain(self, ms: float) -> np.ndarray:
        """K(ms) of (2.104)."""
        a = self.alpha(ms)
        K = sum(ai * np.asarray(Ki, dtype=float) for ai, Ki in zip(a, self.K_bar))
        P = sum(ai * np.asarray(Pi, dtype=float) for ai, Pi in zip(a, self.P_bar))
        return np.atleast_2d(np.linalg.solve(P.T, K.T).T)

    def at(self, ms: float) -> LinearController:
        """The run-time law on a vehicle of body mass ms."""
        return LinearController.static(self.gain(ms))

    def law(self) -> Law:
        """As a design hands it over."""
        return Law(self.kind, {"P_bar": [np.asarray(P, dtype=float) for P in self.P_bar],
                               "K_bar": [np.atleast_2d(np.asarray(K, dtype=float))
                                         for K in self.K_bar],
                               "vertex_ms": list(self.vertex_ms)})

    @classmethod
    def stored(cls, parameters: dict) -> "LoadDependentGain":
        return cls(tuple(np.asarray(P, dtype=float) for P in parameters["P_bar"]),
                   tuple(np.atleast_2d(np.asarray(K, dtype=float)) for K in parameters["K_bar"]),
                   tuple(float(m) for m in parameters["vertex_ms"]))

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> LinearController:
        """K(ms) of (2.104) at the vehicle's body mass."""
        return cls.stored(parameters).at(vehicle.ms)
