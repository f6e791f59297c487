"""Step 2 of the ARC-based H∞ control of Sect. 7.2, (7.35)–(7.40): valve openings that make
the electro-hydraulic forces F track the virtual force Fa = H x of Step 1
(:mod:`suspctl.synthesis.lmi.virtual_force`).

The force dynamics (7.28), Ḟ = θ1(−Ctp F − A² ż2 + η) + d0, θ1 = α = 4βe/Vt unknown,
η_i = A·k·x_vi·√(Ps − sgn(x_vi)·P_Li), k = Cdω√(1/ρ) the valve constant (μ = α·k in
(7.27)), P_Li = F_i/A. With e1 = F − Fa and ż2 = C2(A_p x + B_p F) (C2 B_w = 0: the road
does not reach the stroke velocities directly),

    ηa = Ctp F + A² C2(A_p x + B_p F) + (H(A_p x + B_p F) − 2 B_pᵀ P x − ε1 e1)/θ̂1,   (7.36)
    θ̂̇1 = Proj(r τ),  τ = e1ᵀ(−Ctp F − A² C2(A_p x + B_p F) + η),                    (7.37)
    ηs = −h e1/(4 θ1m),                                                              (7.39)
    u_i = x_vi = η_i/(A·k·√(Ps − sgn(η_i)·P_Li)),  η = ηa + ηs.                      (7.40)

Substituted, ė1 = (θ1/θ̂1)(H(A_p x + B_p F) − 2B_pᵀPx − ε1 e1) + θ1 ηs + d0 − H ẋ: with
θ̂1 = θ1 the cross term −2B_pᵀPx cancels the 2xᵀPB_p e1 of V = xᵀPx + ½e1ᵀe1 (7.41), and
the leakage and the hydraulic stiffness αA²Δẏ are cancelled exactly whatever θ̂1 (both
are multiplied by the true θ1 in the plant).

What the text leaves open, and what is done here:
- h is the book's constant 1000 (its "smooth function" taken constant); the condition of
  (7.38) on h involves ε2a, ε2b, which are not given, so it is not enforced. With it the
  force loop has the rate ε1·θ1/θ̂1 + h·θ1/(4θ1m) ≈ 86 + 858 1/s for θ1 = 2.3e12.
- θ̂1(0) is not given: a parameter (the experiments start at θ1M, as Sect. 7.1 starts its
  β̂e at the upper bound 800 MPa). With r = 10 the rate r·τ is of the order of 1e-3 1/s
  while θ1 is 1e12: θ̂1 does not move visibly on a 10 s run (the law signals show it).
- The pressure drop under the root of (7.40) is floored (:mod:`.valve`).

Controller state ξ = [ρ], θ̂1 = clip(ρ, θ1m, θ1M) (:mod:`.projection`). The law measures F
(``reads_actuator``): a load-pressure sensor, as (7.36) needs. The equations are the kernel
functions below, which the engine runs compiled and the methods call.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.law import RuntimeLaw
from suspctl.controllers.nonlinear.force_loop import (ForceLoop, force_error, loop_matrices,
                                                      loop_opening, nominal_rate)
from suspctl.controllers.nonlinear.projection import Projection, estimate, rate
from suspctl.kernels import Kernel, compiled, dot, jitable, vector

# The kernels' parameters: [Ctp, k, ε1, h, r, θ1m, θ1M, κ, n_u, n, 2B_pᵀP (n_u × n,
# row-major), the loop (force_loop.py)].
_CROSS = 10


@jitable
def _loop(p):
    """The force loop's array (its A at [2])."""
    return p[_CROSS + int(p[8]) * int(p[9]):]


@jitable
def _terms(p, xi, x, F):
    """(e1, ηa, ηs, A_p x + B_p F) of (7.36), (7.39)."""
    n_u, n = int(p[8]), int(p[9])
    q = _loop(p)
    theta = estimate(xi, p[5:6], p[6:7])[0]
    H, _, _, C2 = loop_matrices(q)
    nominal = nominal_rate(q, x, F)
    e1 = force_error(q, x, F)
    cross = dot(p[_CROSS:_CROSS + n_u * n].reshape(n_u, n), x)
    eta_a = p[0] * F + q[2]**2 * dot(C2, nominal) + (dot(H, nominal) - cross - p[2] * e1) / theta
    eta_s = -p[3] * e1 / (4 * p[5])
    return e1, eta_a, eta_s, nominal


def _output(p, t, xi, x, measured):
    """u = x_v of (7.40) for η = ηa + ηs."""
    _, eta_a, eta_s, _ = _terms(p, xi, x, measured)
    return loop_opening(_loop(p), eta_a + eta_s, measured, p[1])


def _derivative(p, t, xi, x, commanded, applied):
    """ρ̇ = Proj(r τ) of (7.37), τ = e1ᵀ(−Ctp F − A² C2(A_p x + B_p F) + η)."""
    e1, eta_a, eta_s, nominal = _terms(p, xi, x, applied)
    q = _loop(p)
    bracket = -p[0] * applied - q[2]**2 * dot(loop_matrices(q)[3], nominal) + eta_a + eta_s
    return rate(xi, np.array([np.sum(p[4] * e1 * bracket)]), p[5:6], p[6:7], p[7])


@dataclass(frozen=True)
class ArcHinf(RuntimeLaw):
    kind = "arc_hinf"

    loop: ForceLoop
    """Fa = H x and the nominal body the ARC law predicts ẋ with."""
    lyapunov: np.ndarray
    """P of (7.31) (the Step-1 solution), (n, n)."""
    ctp: float
    """Leakage coefficient Ctp (m⁵/(N·s))."""
    valve_constant: float
    """k = Cdω√(1/ρ) of η_i (m²/(s·√Pa))."""
    epsilon1: float
    """ε1 of (7.36) (1/s)."""
    robust_gain: float
    """h of (7.39) (1/s)."""
    rate: float
    """r of (7.37)."""
    projection: Projection
    """θ1 ∈ [θ1m, θ1M] (N/m⁵)."""
    initial_estimate: float
    """θ̂1(0) (N/m⁵)."""

    n_states = 1
    reads_actuator = True

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "ArcHinf":
        p = parameters
        return cls(loop=ForceLoop.from_parameters(p), lyapunov=np.asarray(p["P"], dtype=float),
                   ctp=p["ctp"], valve_constant=p["valve_constant"], epsilon1=p["epsilon1"],
                   robust_gain=p["robust_gain"], rate=p["rate"],
                   projection=Projection(np.array([p["theta_range"][0]]),
                                         np.array([p["theta_range"][1]])),
                   initial_estimate=p["initial_estimate"])

    def initial_state(self) -> np.ndarray:
        return np.array([self.initial_estimate], dtype=float)

    @cached_property
    def _parameters(self) -> np.ndarray:
        lp, pr = self.loop, self.projection
        cross = 2 * lp.B.T @ self.lyapunov
        return np.concatenate([
            [self.ctp, self.valve_constant, self.epsilon1, self.robust_gain, self.rate,
             pr.lower[0], pr.upper[0], pr.return_rate, *cross.shape], np.ravel(cross),
            lp.parameters]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _output, "derivative": _derivative}, self._parameters)

    def terms(self, xi: np.ndarray, x: np.ndarray, F: np.ndarray):
        """(e1, ηa, ηs) of (7.36), (7.39) at the state x, forces F and the θ̂1 of ξ."""
        return compiled(_terms)(self._parameters, vector(xi), vector(x), vector(F))[:3]

    def flow(self, xi: np.ndarray, x: np.ndarray, F: np.ndarray) -> np.ndarray:
        """η = ηa + ηs."""
        _, eta_a, eta_s = self.terms(xi, x, F)
        return eta_a + eta_s

    def output(self, t: float, xi: np.ndarray, x: np.ndarray, F: np.ndarray) -> np.ndarray:
        """u = x_v of (7.40)."""
        return compiled(_output)(self._parameters, float(t), vector(xi), vector(x), vector(F))

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        """ρ̇ = Proj(r τ), τ = e1ᵀ(−Ctp F − A² C2(A_p x + B_p F) + η), F the delivered force."""
        return compiled(_derivative)(self._parameters, float(t), vector(xi), vector(x),
                                     vector(commanded), vector(applied))

    def traces(self, t, xi, x, signals) -> dict:
        """The force errors e1 = F − H x, the valve openings and θ̂1."""
        out = self.loop.traces(self.kernel(), t, xi, x, signals)
        out["theta1_estimate"] = ("estimate θ̂1 (N/m⁵)", self.projection.estimate(xi[:1])[0])
        return out
