"""Constrained adaptive robust control of Sect. 5.2, (5.29)–(5.37), on the quarter-car bench
(5.26): x1 = zs, x2 = żs, x3 = zu, x4 = żu, ms·ẋ2 = ψ(x) + sat(u) + Fl, ψ = −Fd − Fs.

    z1 = x1 − yd,                                                                    (5.29)
    α1 = ẏd − δ1(z1),  z2 = x2 − α1,                                           (5.30)–(5.32)
    u = −ψ(x) + m̂s·a − δ2(z2),  a = ÿd − ∂δ1/∂z1·(z2 − δ1),                    (5.34)–(5.36)
    m̂̇s = Proj(rm·τ),  τ = −a·z2,  m̂s ∈ [ms min, ms max],                            (5.37)

a = α̇1 being the virtual control's rate. yd is the quartic (5.52) — yd(0) = x1(0),
ẏd(0) = x2(0), yd = ẏd = ÿd = 0 at Tr — i.e. :class:`~.reference.QuarticReference` (whose
third derivative jumps at Tr: the book's "yd ∈ C³" does not hold). ψ uses the law's
``model`` coefficients (ks1, kn1, be, bc); the law does not see Fl. The actuator clips u to
±umax (sat of (5.26)); the law itself uses only what it commands.

``robust="saturating"`` is the book's law, δ1, δ2 of :mod:`.saturating_robust` (Figs.
5.8–5.9). ``robust="linear"`` is the "standard ARC" S2 of Sect. 5.2.3 as docs/scenarios.md
(Sect. 5.2) decides it: δ1 = k11·z1 (∂δ1/∂z1 = k11), δ2 = k21·z2, the rest unchanged.

Decisions:
- **Adaptation sign and gain.** Unsaturated, the error dynamics are
  ms·ż2 = (m̂s − ms)·a − δ2(z2) + Fl, and V2 = ms·z2²/2 + m̃s²/(2·rm), m̃s = m̂s − ms (5.49),
  gives V̇2 = m̃s·(m̂̇s/rm + a·z2) − z2·δ2: the cancelling (stabilising) law is
  m̂̇s = −rm·a·z2. The printed τ = (ÿd − ∂δ1/∂z1·(z2 − δ1))·z2 = +a·z2 with
  m̂̇s = Proj(rm⁻¹τ) has the opposite sign, and its rm⁻¹ disagrees with (5.49) and the
  projection property m̃(rm⁻¹·Proj(rm·τ) − τ) ≤ 0 the proof uses; so τ = −a·z2 and the
  gain is rm (Table 5.4: 100).
- Projection by :class:`~.projection.Projection` (the RK4-safe integrator/clip split);
  m̂s(0) = 2 kg = ms min, so the estimate starts on its lower bound.

Printed conditions that cannot hold (so the book's guarantees — the invariance of
Ω = {|z1| ≤ L11, |z2| ≤ L22} (Lemma 5.7), the bound of Lemma 5.9, Theorem 5.11 — are not
claimed, and nothing in the code relies on them):
- "k21 ≤ k22" for δ2, against Table 5.4's k21 = 150, k22 = 100. δ2 is built with slope
  k21 inside L21 and k22 up to L22 either way.
- Lemma 5.7, 2: M2 ≥ 2·umax − d, i.e. ≥ 7 N for umax = 4 N and d ≥ max|Fl| = 1 N. A
  continuous δ2 with those slopes and breakpoints reaches only
  M2 = k21·L21 + k22·(L22 − L21) = 2.5 N (any slope ≤ 150 would give ≤ 150·L22 = 3 N);
  only a jump in δ2 — a discontinuous, chattering term — would reach 7 N. The
  implementation keeps δ2 continuous and M2 = 2.5 N.
- Lemma 5.7, 3: |ÿd| ≤ (umax − h − d − ε)/ms max − k11·(L22 + M1). Its right side is at
  most umax/ms max − k11·(L22 + M1) = 4/3 − 162 m/s² < 0 for any h, d, ε ≥ 0, so no
  reference, not even ÿd ≡ 0, satisfies it. (Condition 1, h + d < umax, needs
  |ψ| < 3 N, i.e. strokes below about 3 mm; condition 4, k11·L11 = 1 > L22 = 0.02, holds.)
The Case 1 argument needs 2 and 3 together (u ≤ h − M2 + umax − h − d − ε ≤ −umax − ε);
with both failing, saturation is handled only by the actuator's clip and the bounded δ1,
δ2 limiting how hard the law pushes into it.

Controller state ξ = [ρ], the estimate m̂s = clip(ρ, ms min, ms max).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np

from suspctl.controllers.law import RuntimeLaw
from suspctl.controllers.nonlinear.bench import bench_suspension, law_model, model_parameters
from suspctl.controllers.nonlinear.projection import Projection, estimate, rate
from suspctl.controllers.nonlinear.reference import QuarticReference, quartic
from suspctl.controllers.nonlinear.saturating_robust import (check_delta1, check_delta2,
                                                             checked_delta1, checked_delta2)
from suspctl.kernels import Kernel, compiled, jitable, vector
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear

# The kernels' parameters: [rm, 1 for the linear δ1, δ2 (else 0), k11, L11, L12, M1, k21, k22,
# L21, L22, ms min, ms max, κ, x0, v0, Tr, the model (bench.py)]. The kernels' values are
# arrays of one entry (δ1, δ2 and the projection are elementwise).
_MODEL = 16


@jitable
def _delta1(p, z1):
    """(δ1, ∂δ1/∂z1) of (5.32): Fig. 5.8's saturating δ1, or k11·z1 (the standard ARC)."""
    if p[1]:
        return p[2] * z1, np.full(1, p[2])
    return checked_delta1(z1, p[2], p[3], p[4], p[5])


@jitable
def _delta2(p, z2):
    """δ2 of (5.36): Fig. 5.9's saturating δ2, or k21·z2 (the standard ARC)."""
    if p[1]:
        return p[6] * z2
    return checked_delta2(z2, p[6], p[7], p[8], p[9])


@jitable
def _terms(p, t, xi, x):
    """(u, τ) of (5.34)–(5.37), τ with the stabilising sign, and z1, z2 of (5.29), (5.31)."""
    yd, yd_dot, yd_ddot = quartic(p[13:14], p[14:15], p[15], t)
    z1 = x[0:1] - yd
    d1, slope = _delta1(p, z1)
    z2 = x[1:2] - (yd_dot - d1)
    a = yd_ddot - slope * (z2 - d1)
    u = -bench_suspension(p[_MODEL:], x) + estimate(xi, p[10:11], p[11:12]) * a \
        - _delta2(p, z2)
    return u, -a * z2, z1, z2


def _output(p, t, xi, x, measured):
    return _terms(p, t, xi, x)[0]


def _derivative(p, t, xi, x, commanded, applied):
    return rate(xi, p[0] * _terms(p, t, xi, x)[1], p[10:11], p[11:12], p[12])


def bench_reference(x0: np.ndarray, settling_time: float) -> QuarticReference:
    """yd of (5.52) from the bench's initial state x0 = [zs, żs, zu, żu] for Tr."""
    return QuarticReference(start=np.array([x0[0]]), start_rate=np.array([x0[1]]),
                            settling_time=settling_time)


@dataclass(frozen=True)
class ConstrainedArc(RuntimeLaw):
    kind = "constrained_arc"
    shown_as = "law"

    model: QuarterCarNonlinear
    """The law's model of ψ: only ks1, kn1, be, bc are used."""
    reference: QuarticReference
    """yd (5.52), one axis (see :func:`bench_reference`)."""
    rate: float
    """rm (kg·s²/m²) of (5.37)."""
    initial_estimate: float
    """m̂s(0) (kg)."""
    projection: Projection
    """[ms min, ms max] (kg), one estimate."""
    k11: float
    """Slope of δ1 at 0 (1/s)."""
    L11: float
    """End of δ1's linear piece (m)."""
    L12: float
    """Start of δ1's plateau (m)."""
    M1: float
    """δ1's plateau (m/s)."""
    k21: float
    """Slope of δ2 at 0 (N·s/m)."""
    k22: float
    """Slope of δ2 on L21 ≤ |z2| ≤ L22 (N·s/m)."""
    L21: float
    """End of δ2's first piece (m/s)."""
    L22: float
    """Start of δ2's plateau (m/s)."""
    robust: Literal["saturating", "linear"] = "saturating"
    """The book's δ1, δ2 (S3), or the linear ones of the standard ARC (S2)."""

    n_states = 1

    def __post_init__(self):
        """Raises ValueError for saturating terms :mod:`.saturating_robust` cannot build."""
        if self.robust == "saturating":
            check_delta1(self.k11, self.L11, self.L12, self.M1)
            check_delta2(self.L21, self.L22)

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "ConstrainedArc":
        p = parameters
        reference = QuarticReference(p["start"], p["start_rate"], p["settling_time"])
        return cls(law_model(vehicle, p["model_params"]), reference, p["rate"],
                   p["initial_estimate"], Projection(np.array([p["lower"]]),
                                                     np.array([p["upper"]])),
                   p["k11"], p["L11"], p["L12"], p["M1"], p["k21"], p["k22"], p["L21"],
                   p["L22"], p["robust"])

    def traces(self, t, xi, x, signals) -> dict:
        """The tracking errors z1 (5.29), z2 (5.31) and the mass estimate m̂s."""
        z1, z2 = np.empty(t.size), np.empty(t.size)
        for k in range(t.size):
            _, _, e1, e2 = self.terms(t[k], xi[:, k], x[:, k])
            z1[k], z2[k] = e1[0], e2[0]
        return {"z1": ("tracking error z1 (m)", z1), "z2": ("z2 = żs − α1 (m/s)", z2),
                "mass_estimate": ("estimate m̂s (kg)", self.projection.estimate(xi[:1])[0])}

    def initial_state(self) -> np.ndarray:
        return np.array([self.initial_estimate], dtype=float)

    @cached_property
    def _parameters(self) -> np.ndarray:
        return np.concatenate([
            [self.rate, 1.0 if self.robust == "linear" else 0.0, self.k11, self.L11, self.L12,
             self.M1, self.k21, self.k22, self.L21, self.L22], self.projection.parameters,
            self.reference.parameters, model_parameters(self.model)]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _output, "derivative": _derivative}, self._parameters)

    def terms(self, t: float, xi: np.ndarray, x: np.ndarray):
        """(u, τ) of (5.34)–(5.37), τ with the stabilising sign, and z1, z2 of (5.29),
        (5.31), each an array of one entry."""
        return compiled(_terms)(self._parameters, float(t), vector(xi), vector(x))

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        return compiled(_output)(self._parameters, float(t), vector(xi), vector(x), np.zeros(0))

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        return compiled(_derivative)(self._parameters, float(t), vector(xi), vector(x),
                                     vector(commanded), vector(applied))
