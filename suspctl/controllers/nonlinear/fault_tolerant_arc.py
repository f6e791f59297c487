"""Fault-tolerant adaptive robust control (ARC) of Sect. 6.3, (6.74)–(6.83), on the
nonlinear half car (see :mod:`.body_axes`: Ψ1 = −Fz, Ψ2 = −Fφ of (1.6)).

Plant with faults (6.74)–(6.75): actuator i delivers αi·ui* + βi, αi = ηi(1 − σi) the
remaining effectiveness, βi = σi·ūi the stuck force, so

    M z̈c = Ψ1 + Σi (αi ui* + βi) + Fl,   I φ̈ = Ψ2 + a(α1 u1* + β1) − b(α2 u2* + β2) + Fφ.

Law. Errors ez = zc − rz, eφ = φ − rφ, pi = ėi + ki·ei (i = z, φ); with
Az = r̈z − kz·ėz, Aφ = r̈φ − kφ·ėφ (6.76)–(6.77) read M ṗz = M z̈c − M·Az, I ṗφ = I φ̈ − I·Aφ.

- Adaptive part (6.79)–(6.80), written as what it is: the axis forces

      Uz = −Ψ1 + M̂·Az − kpz·pz,   Uφ = −Ψ2 + Î·Aφ − kpφ·pφ

  are shared between the corners by the inverse map of (4.61),
  v1 = (b·Uz + Uφ)/(a + b), v2 = (a·Uz − Uφ)/(a + b), and each corner force vi is what
  actuator i should deliver by the fault model's own estimate, vi = α̂i·uia* + β̂i, so
  uia* = (vi − β̂i)/α̂i. Expanding gives (6.79)–(6.80) term by term, and
  Σ(α̂i uia* + β̂i) = Uz, a(α̂1 u1a* + β̂1) − b(α̂2 u2a* + β̂2) = Uφ: with exact estimates
  and no friction, M ṗz = −kpz·pz and I ṗφ = −kpφ·pφ.
- Robust part (after (6.82)): u1s* = −(b·h1·pz + h2·pφ)/(4(a + b)α1min),
  u2s* = −(a·h1·pz − h2·pφ)/(4(a + b)α2min), i.e. the axis forces −h1·pz/4, −h2·pφ/4 through
  the same inverse map, each corner divided by αimin, with h1, h2 the book's lower bounds
  taken with equality (δi the friction bounds of Assumption 4, Δ the range widths):

      h1 = (Σ Δβi + ΔM·|Az| + Σ Δαi·|uia*|)²/ε1a + δ1²/ε1b,
      h2 = (a(Δα1|u1a*| + Δβ1) + b(Δα2|u2a*| + Δβ2) + ΔI·|Aφ|)²/ε2a + δ2²/ε2b.

  Everything here is continuous in the state (|·| and the clip of the projection are),
  so the law does not switch.
- Control (6.78): ui* = uia* + uis*.
- Adaptation (6.81)–(6.82), projected on the sets of Assumption 3:
  α̂̇i = Proj(γαi·ταi), β̂̇i = Proj(γβi·τβi), M̂̇ = Proj(γM·τM), Î̇ = Proj(γI·τI),
  τα1 = (pz + a·pφ)u1*, τα2 = (pz − b·pφ)u2*, τβ1 = pz + a·pφ, τβ2 = pz − b·pφ,
  τM = −pz·Az, τI = −pφ·Aφ, with the total command ui* (the book's u_i*).

Reference (6.83): the same five conditions as (4.73)–(4.74), so rz is
:class:`~.reference.QuarticReference` from zc(0), żc(0); rφ = 0 is that reference with a
zero start.

What the text leaves open, and what is done here:

- The ε constants are not given: ``epsilon_a`` = [ε1a, ε2a], ``epsilon_b`` = [ε1b, ε2b]
  (W; εi = εia + εib) are parameters. They set the robust gain: for true effectiveness αi
  the heave robust force is −((c1·b + c2·a)/(a + b))·h1·pz/4 with ci = αi/αimin, so on
  healthy actuators with αimin = 0.5 (ci = 2) it is −h1·pz/2 and adds h1/(2M) 1/s to the
  rate kpz/M of pz (pitch: h2/(2I) beside kpφ/I). The fault widths alone give h1 ≥ (ΣΔβi)²/ε1a and
  h2 ≥ (a·Δβ1 + b·Δβ2)²/ε2a, and h grows with |uia*|²: small ε makes the loop stiff, the
  RK4 step must shrink in proportion, and too large a step is caught by the engine's
  divergence check, not returned as numbers. What ε buys is the bound of (6.87),
  V(∞) ≤ (ε1 + ε2)/λ.
- The proof's rate (6.85) reads −kz·pz² − kφ·pφ²; by (6.79)–(6.80) it is −kpz·pz² − kpφ·pφ²
  (kz, kφ are the error-filter gains in 1/s), and λ of (6.86) is min(2kpz/Mmax, 2kpφ/Imax).
- The printed robust terms satisfy conditions 2 and 4 when α1/α1min = α2/α2min: the heave
  and pitch robust forces are then −c·h1·pz/4, −c·h2·pφ/4 with c ≥ 1, and (6.85) follows.
  For unequal ratios they also push heave by pφ and pitch by pz, conditions 2 and 4 fail
  one by one and the proof does not cover the case: the robust forces still draw power
  from [pz, pφ] unless the ratios differ much, but no longer dominate the uncertainty in
  every direction. With a dead actuator (c1 = 0, outside Ωα) the remaining one's robust
  term is indefinite in [pz, pφ] (unless h2 = a·b·h1) and can feed the errors. They are
  kept as printed.
- Table 6.3's second row has lost one label in the text (kz, –, kpz, kpφ over 100, 10,
  1000, 1000); read, as docs/scenarios.md (Sect. 6.3) decides, kz = 100, kφ = 10 (1/s), kpz = 1000 N·s/m,
  kpφ = 1000 N·m·s/rad; the first row is γα1 = γα2 = γβ1 = γβ2 = 1, γM = 1000, γI = 66.
- ``friction_bound`` δ = [δ1, δ2] (N, N·m): Assumption 4's unknown bounds, constants here
  (Sect. 6.3: the friction amplitude 50).
- ``fault_compensation = False`` is system C, the "traditional ARC" (not defined by the
  book; docs/scenarios.md, Sect. 6.3): the same law with the fault sets collapsed to Ωα = {1},
  Ωβ = {0}. The projection then freezes α̂i = 1, β̂i = 0 (a degenerate set stops every
  gradient), their widths drop out of h1, h2, and αimin = 1 in the robust terms: an ARC
  that adapts M and I only and believes its actuators healthy. System B (A on healthy
  actuators) needs no option.

Controller state ξ = the integrators ρ of [M̂, Î, α̂1, α̂2, β̂1, β̂2], the estimates
clip(ρ) (see :mod:`.projection`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.law import RuntimeLaw
from suspctl.controllers.nonlinear.body_axes import (BodyAxes, body_position, body_suspension,
                                                     body_to_actuators, body_velocity)
from suspctl.controllers.nonlinear.body_loop import half_car_model
from suspctl.controllers.nonlinear.projection import Projection, estimate, rate
from suspctl.controllers.nonlinear.reference import QuarticReference, quartic
from suspctl.kernels import Kernel, compiled, jitable, vector

# The kernels' parameters: [kz, kφ, kpz, kpφ, γ (6), the sets' lower (6), upper (6) bounds,
# κ, δ1, δ2, ε1a, ε2a, ε1b, ε2b, rz's and rφ's x0 (2), v0 (2), Tr, the body (body_axes.py)].
_BODY = 34


@jitable
def _errors(p, t, x):
    """[pz, pφ] with pi = ėi + ki·ei, and [Az, Aφ] = r̈ − k·ė (6.76)–(6.77)."""
    body = p[_BODY:]
    r, dr, ddr = quartic(p[29:31], p[31:33], p[33], t)
    de = body_velocity(body, x) - dr
    k_error = p[0:2]
    return de + k_error * (body_position(body, x) - r), ddr - k_error * de


@jitable
def _law(p, t, xi, x):
    """(u*, its adaptive part ua*, [h1, h2]): (6.78)–(6.80) and the robust part after
    (6.82)."""
    body = p[_BODY:]
    lower, upper = p[10:16], p[16:22]
    est = estimate(xi, lower, upper)
    width = upper - lower
    a, b = body[0], body[1]
    e, acc = _errors(p, t, x)
    axes = body_suspension(body, x) + est[:2] * acc - p[2:4] * e          # [Uz, Uφ]
    u_a = (body_to_actuators(body, axes) - est[4:]) / est[2:4]            # (6.79)–(6.80)
    bracket = np.array([
        width[4] + width[5] + width[0] * abs(acc[0]) + width[2] * abs(u_a[0])
        + width[3] * abs(u_a[1]),
        a * (width[2] * abs(u_a[0]) + width[4]) + b * (width[3] * abs(u_a[1]) + width[5])
        + width[1] * abs(acc[1])])
    h = bracket**2 / p[25:27] + p[23:25]**2 / p[27:29]
    u_s = body_to_actuators(body, -h * e / 4) / lower[2:4]
    return u_a + u_s, u_a, h                                              # (6.78)


@jitable
def _gradient(p, t, x, commanded):
    """γ·τ of (6.81)–(6.82) for [M̂, Î, α̂1, α̂2, β̂1, β̂2], with u* = ``commanded``."""
    body = p[_BODY:]
    e, acc = _errors(p, t, x)
    corner = np.array([e[0] + body[0] * e[1], e[0] - body[1] * e[1]])
    tau = np.empty(6)
    tau[:2] = -e * acc
    tau[2:4] = corner * commanded
    tau[4:] = corner
    return p[4:10] * tau


def _output(p, t, xi, x, measured):
    return _law(p, t, xi, x)[0]


def _derivative(p, t, xi, x, commanded, applied):
    return rate(xi, _gradient(p, t, x, commanded), p[10:16], p[16:22], p[22])


@dataclass(frozen=True)
class FaultTolerantArc(RuntimeLaw):
    kind = "fault_tolerant_arc"
    shown_as = "law"

    body: BodyAxes
    reference: QuarticReference
    """[rz, rφ] (6.83); rφ = 0 is the quartic with a zero start."""
    k_error: np.ndarray
    """[kz, kφ] of pi = ėi + ki·ei (1/s)."""
    k_feedback: np.ndarray
    """[kpz, kpφ] of (6.79)–(6.80) (N·s/m, N·m·s/rad)."""
    rate: np.ndarray
    """[γM, γI, γα1, γα2, γβ1, γβ2] of (6.81)–(6.82) (kg·s²/m², kg·m²·s²/rad², 1/J, 1/J,
    N/m, N/m)."""
    initial_estimate: np.ndarray
    """[M̂, Î, α̂1, α̂2, β̂1, β̂2] at t = 0 (kg, kg·m², –, –, N, N)."""
    projection: Projection
    """The sets of Assumption 3 over [M, I, α1, α2, β1, β2]."""
    friction_bound: np.ndarray
    """[δ1, δ2] of Assumption 4 (N, N·m)."""
    epsilon_a: np.ndarray
    """[ε1a, ε2a] of h1, h2 (W)."""
    epsilon_b: np.ndarray
    """[ε1b, ε2b] of h1, h2 (W)."""
    fault_compensation: bool = True
    """True: system A (B on healthy actuators); False: system C, Ωα = {1}, Ωβ = {0}."""

    n_states = 6

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "FaultTolerantArc":
        p = parameters
        return cls(body=BodyAxes(half_car_model(vehicle, p["model_params"])),
                   reference=QuarticReference(p["start"], p["start_rate"], p["settling_time"]),
                   k_error=np.asarray(p["k_error"], dtype=float),
                   k_feedback=np.asarray(p["k_feedback"], dtype=float),
                   rate=np.asarray(p["rate"], dtype=float),
                   initial_estimate=np.asarray(p["initial_estimate"], dtype=float),
                   projection=Projection(np.asarray(p["lower"], dtype=float),
                                         np.asarray(p["upper"], dtype=float)),
                   friction_bound=np.asarray(p["friction_bound"], dtype=float),
                   epsilon_a=np.asarray(p["epsilon_a"], dtype=float),
                   epsilon_b=np.asarray(p["epsilon_b"], dtype=float),
                   fault_compensation=p["fault_compensation"])

    def traces(self, t, xi, x, signals) -> dict:
        """The tracking errors e1 = zc − rz, e3 = φ − rφ and the estimates."""
        e = self.body.position(x) - self.reference.over(t)
        est = self.sets.estimate(xi.T).T
        return {"e1": ("tracking error e1 = zc − rz (m)", e[0]),
                "e3": ("tracking error e3 = φ − rφ (rad)", e[1]),
                "mass_estimate": ("estimate M̂ (kg)", est[0]),
                "inertia_estimate": ("estimate Î (kg·m²)", est[1]),
                "alpha1_estimate": ("estimate α̂1 (–)", est[2]),
                "alpha2_estimate": ("estimate α̂2 (–)", est[3]),
                "beta1_estimate": ("estimate β̂1 (N)", est[4]),
                "beta2_estimate": ("estimate β̂2 (N)", est[5])}

    @cached_property
    def sets(self) -> Projection:
        """The projection the law runs: ``projection``, or for system C the same with the
        fault sets collapsed to α = 1, β = 0."""
        if self.fault_compensation:
            return self.projection
        lower = np.array(self.projection.lower, dtype=float)
        upper = np.array(self.projection.upper, dtype=float)
        lower[2:] = upper[2:] = [1.0, 1.0, 0.0, 0.0]
        return Projection(lower, upper, self.projection.return_rate)

    def initial_state(self) -> np.ndarray:
        return self.sets.estimate(np.asarray(self.initial_estimate, dtype=float))

    @cached_property
    def _parameters(self) -> np.ndarray:
        return np.concatenate([
            self.k_error, self.k_feedback, self.rate, self.sets.parameters,
            self.friction_bound, self.epsilon_a, self.epsilon_b, self.reference.parameters,
            self.body.parameters]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _output, "derivative": _derivative}, self._parameters)

    def errors(self, t: float, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """[pz, pφ] and [Az, Aφ] = r̈ − k·ė."""
        return compiled(_errors)(self._parameters, float(t), vector(x))

    def law(self, t: float, xi: np.ndarray, x: np.ndarray):
        """(u*, its adaptive part ua*, [h1, h2])."""
        return compiled(_law)(self._parameters, float(t), vector(xi), vector(x))

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        return compiled(_output)(self._parameters, float(t), vector(xi), vector(x),
                                 np.zeros(0))

    def gradient(self, t: float, x: np.ndarray, commanded: np.ndarray) -> np.ndarray:
        """γ·τ of (6.81)–(6.82) for [M̂, Î, α̂1, α̂2, β̂1, β̂2], with u* = ``commanded``."""
        return compiled(_gradient)(self._parameters, float(t), vector(x), vector(commanded))

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        """The engine passes the law's own output at this stage as ``commanded``."""
        return compiled(_derivative)(self._parameters, float(t), vector(xi), vector(x),
                                     vector(commanded), vector(applied))
