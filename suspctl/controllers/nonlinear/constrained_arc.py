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
from typing import Literal

import numpy as np

from suspctl.controllers.law import RuntimeLaw
from suspctl.controllers.nonlinear.bench import law_model, suspension_force
from suspctl.controllers.nonlinear.projection import Projection
from suspctl.controllers.nonlinear.reference import QuarticReference
from suspctl.controllers.nonlinear.saturating_robust import delta1, delta2
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear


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
            yd, yd_dot, _ = (float(r[0]) for r in self.reference(t[k]))
            z1[k] = x[0, k] - yd
            z2[k] = x[1, k] - (yd_dot - self._delta1(z1[k])[0])
        return {"z1": ("tracking error z1 (m)", z1), "z2": ("z2 = żs − α1 (m/s)", z2),
                "mass_estimate": ("estimate m̂s (kg)", self.projection.estimate(xi[:1])[0])}

    def initial_state(self) -> np.ndarray:
        return np.array([self.initial_estimate], dtype=float)

    def _delta1(self, z1: float) -> tuple[float, float]:
        """(δ1, ∂δ1/∂z1)."""
        if self.robust == "linear":
            return self.k11 * z1, self.k11
        d1, slope = delta1(z1, self.k11, self.L11, self.L12, self.M1)
        return float(d1), float(slope)

    def _delta2(self, z2: float) -> float:
        if self.robust == "linear":
            return self.k21 * z2
        return float(delta2(z2, self.k21, self.k22, self.L21, self.L22))

    def terms(self, t: float, xi: np.ndarray, x: np.ndarray) -> tuple[float, float]:
        """(u, τ) of (5.34)–(5.37), τ with the stabilising sign."""
        yd, yd_dot, yd_ddot = (float(r[0]) for r in self.reference(t))
        z1 = x[0] - yd
        d1, slope = self._delta1(z1)
        z2 = x[1] - (yd_dot - d1)
        a = yd_ddot - slope * (z2 - d1)
        m_hat = float(self.projection.estimate(xi)[0])
        u = -float(suspension_force(self.model, x)) + m_hat * a - self._delta2(z2)
        return u, -a * z2

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        return np.array([self.terms(t, xi, x)[0]])

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        return self.projection.rate(xi, np.array([self.rate * self.terms(t, xi, x)[1]]))
