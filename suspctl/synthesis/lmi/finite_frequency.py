"""Constrained H∞ state feedback with a slack matrix F̄, Sect. 3.1: the finite-frequency
design of Theorem 3.5 (after Sun, Gao and Kaynak, IEEE TCST 19(2), 2011) and its
entire-frequency counterpart (Controller II of Sect. 3.1.2).

Variables: F̄ (general n×n), K̄ = K F̄, P̄1 > 0, g = γ² (minimised); every inequality is
linear in them and K = K̄ F̄⁻¹. With Ā = A + B K, C̄ = C1 + D1 K and [X]s = X + Xᵀ:

(3.28) reachable set. With D(P̄, w) = [[−[F̄]s, A F̄ + B K̄ + P̄, F̄, Bw],
                                       [*, −P̄, 0, 0], [*, *, −P̄, 0], [*, *, *, −w I]],
  D(P̄1, η) < 0. By (3.13)–(3.15) (Schur, the congruence diag(F̄⁻¹, F̄⁻¹, F̄⁻¹, I),
  Lemma 3.3 with Ψ = Bw Bwᵀ/η, S = X Āᵀ and the matrix X = P1⁻¹ itself) it gives
  Āᵀ P1 + P1 Ā + P1 Bw Bwᵀ P1 / η < 0 for P1 = F̄⁻ᵀ P̄1 F̄⁻¹: V = xᵀP1x has V̇ ≤ η wᵀw, so
  from rest xᵀ P1 x ≤ η ‖w‖₂², which is ≤ ρ for ‖w‖₂² ≤ ρ/η (3.24).

(3.29) band ϖ1 ≤ ω ≤ ϖ2, ϖc = (ϖ1+ϖ2)/2, P̄ Hermitian, Q̄ > 0 Hermitian:

    [[−Q̄, P̄ + jϖc Q̄ − F̄ᵀ, 0, 0],
     [*, −ϖ1ϖ2 Q̄ + [A F̄ + B K̄]s, Bw, F̄ᵀC1ᵀ + K̄ᵀD1ᵀ],
     [*, *, −g I, 0],
     [*, *, *, −I]] < 0,

  posed as [[Re, −Im], [Im, Re]] < 0 (Remark 3.6, complex_lmi.py). It is (3.10) under the
  congruence diag(F̄, F̄, I, I) of (3.27). (3.10) is Θ + [Γ F Λ]s with Γ = [−I; Āᵀ; Bwᵀ; 0],
  Λ = [0, I, 0, 0]; its projection (Lemma 3.2) is the generalised KYP inequality (3.3) of
  Lemma 3.1 (Iwasaki and Hara, 2005: Ξ = [[−Q, P + jϖcQ], [*, −ϖ1ϖ2Q]], whose form in
  [jωx; x] is (ω − ϖ1)(ϖ2 − ω)·x*Qx ≥ 0 on the band) for Π = diag(I, −γ²I), hence
  σ̄(C̄(jωI − Ā)⁻¹Bw) < γ on the band. The congruence turns F̄ᵀ F F̄ into F̄ᵀ, where the
  printed (3.29) has −F̄. That reading is sound too — it is Θ + [Γ' F̄ Λ]s with
  Γ' = [−I; Ā; 0; C̄], whose projection is the dual KYP inequality of the transposed
  system, of the same σ̄ — but it is not what the proof derives; we implement −F̄ᵀ. (On
  the Sect. 3.1 data both give the same γ for the design and for both published gains.)

(3.30) [[−I, √ρ K̄], [*, −umax² P̄1]] < 0;   (3.31) [[−I, √ρ {C2}_i F̄], [*, −P̄1]] < 0:
  ρ KᵀK < umax² P1 and ρ {C2}_iᵀ{C2}_i < P1 (3.26): |u| < umax and |{z2}_i| < 1 on the
  reachable set xᵀP1x ≤ ρ.

Entire frequency (``entire_frequency_slack_hinf``). (3.10) with the Ξ of the standard KYP
lemma, [[0, P], [P, 0]] (Q = 0), is infeasible as a strict inequality: its (1,1) block
vanishes. A multiplier of the ẋ row fills it (Finsler's lemma with the multiplier
[αF; F; 0]ᵀ of ẋ = Āx + Bw w, α > 0 a time; after Ebihara and Hagiwara, 2004). Under the
congruence of (3.27), with P̄2 = F̄ᵀ P2 F̄ > 0:

    [[−α[F̄]s, α(A F̄ + B K̄) − F̄ᵀ + P̄2, α Bw, 0],
     [*, [A F̄ + B K̄]s, Bw, F̄ᵀC1ᵀ + K̄ᵀD1ᵀ],
     [*, *, −g I, 0],
     [*, *, *, −I]] < 0,

  which on ẋ = Āx + Bw w reads d/dt(xᵀP2x) + |z1|² − γ²|w|² < 0: Ā is Hurwitz and
  ‖G‖∞ < γ. For a given K it is exact when α‖Ā‖ is small (0.1 s on the Sect. 2.1 car);
  coupled to (3.28) through F̄, γ depends on α, so the synthesis solves the grid ``alpha``
  and keeps the best (the artifact's table records γ at each α).

``pole_region`` (the practical variant), with the same F̄ and their own P̄3, P̄4 > 0:

    max_real m: D(P̄3, ·) with A − m I for A and no Bw column, the dilation of
                (Ā − mI)X + X(Ā − mI)ᵀ < 0: every pole has Re λ < m;
    radius r:   [[−r P̄4, A F̄ + B K̄], [*, r(P̄4 − [F̄]s)]] < 0 gives Āᵀ P̄4⁻¹ Ā < r² P̄4⁻¹
                as F̄ᵀP̄4⁻¹F̄ ⪰ [F̄]s − P̄4 (after de Oliveira, Bernussou and Geromel, 1999):
                every pole has |λ| < r. Through the shared F̄ it constrains far more than
                the poles (r = 300 rad/s already raises γ from 2.5 to 5.5 here).

Why a practical variant: with η = 10⁴ the constraints hold only for ‖w‖₂² ≤ ρ/η, so they
barely bind, and the γ-optimal gains grow to ~10⁵ N/m with slow poles (Re λ ≈ −0.7 s⁻¹)
and an ill-conditioned P1; max_real = −2 s⁻¹ keeps the gains at the size of the book's.

The optimum sits in a thin part of the feasible set (all inequalities share F̄), so the
centring step of LmiProgram may need one of its larger backoffs; the LMI message says
which (γ² is then within that relative distance of the optimum).

With a gain given (``fixed_gain``), K̄ = K F̄ makes the inequalities linear in the other
variables: their minimum is the smallest γ that K certifies by the same theorem.

Every inequality reads the closed loop only through the terms (Ā F̄, Bw, C̄ F̄, K F̄, C2 F̄,
F̄) of :class:`SlackTerms`. Sect. 3.2's dynamic output feedback (output_feedback.py) is the
same theorem with those terms taken under the congruence of the linearising change of
variables: only ``terms`` and the variables differ.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np
from pydantic import Field, model_validator

from suspctl.section import Positive, Section
from suspctl.controllers.linear import LinearController
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.complex_lmi import real_form
from suspctl.artifacts.design import Bound, Table
from suspctl.synthesis.lmi.design import LmiDesignSpec, Solution
from suspctl.synthesis.lmi.problem_data import DesignData
from suspctl.synthesis.lmi.program import solve_blocks

_GAIN = "Kb"
"""K̄ (m×n); the other matrix variables are n×n, the scalars are g and the constants."""


def _ct(X):
    """Conjugate transpose of a cvxpy expression or a numpy array."""
    return X.H if isinstance(X, cp.Expression) else np.conj(X).T


def hermitian(upper: dict, sizes: list[int], bmat):
    """The Hermitian block matrix with the given blocks on and above the diagonal."""
    k = len(sizes)
    rows = [[np.zeros((sizes[i], sizes[j])) for j in range(k)] for i in range(k)]
    for (i, j), M in upper.items():
        rows[i][j] = M
        if i != j:
            rows[j][i] = _ct(M)
    return bmat(rows)


@dataclass(frozen=True)
class SlackTerms:
    """The closed loop ẋ = Ā x + Bw w, z1 = C̄ x, u = K x, z2 = C2 x as it enters the
    dilated inequalities with the slack F̄ (cvxpy expressions or numpy arrays)."""

    AF: Any
    """Ā F̄."""
    Bw: Any
    """Bw (the disturbance input, the book's B1 of Chs. 3 and 6)."""
    CF: Any
    """C̄ F̄ (z1)."""
    UF: Any
    """K F̄ (= K̄: the force)."""
    C2F: Any
    """C2 F̄ (the constrained outputs, one row each)."""
    F: Any
    """F̄."""


def state_feedback_terms(d: DesignData, v: dict) -> SlackTerms:
    """u = K x with K̄ = K F̄: Ā F̄ = A F̄ + B K̄ and C̄ F̄ = C1 F̄ + D1 K̄."""
    F, Kb = v["F"], v[_GAIN]
    return SlackTerms(d.A @ F + d.B @ Kb, d.Bw, d.C1 @ F + d.D1 @ Kb, Kb, d.C2 @ F, F)


def dilated(t: SlackTerms, P, bmat, weight=None, shift: float = 0.0):
    """D(P, weight) of (3.28); without the Bw column when ``weight`` is None, and with
    A − shift·I in place of A (see the module docstring)."""
    n = t.F.shape[0]
    F = t.F
    AF = t.AF - shift * F
    sizes, upper = [n, n, n], {(0, 0): -(F + F.T), (0, 1): AF + P, (0, 2): F,
                               (1, 1): -P, (2, 2): -P}
    if weight is not None:
        m = t.Bw.shape[1]
        sizes.append(m)
        upper[(0, 3)], upper[(3, 3)] = t.Bw, -weight * np.eye(m)
    return hermitian(upper, sizes, bmat)


def band_kyp(t: SlackTerms, v: dict, band_hz, bmat):
    """(3.29) as a complex Hermitian matrix, with P, Q and g = γ² from ``v``."""
    n, m, p = t.F.shape[0], t.Bw.shape[1], t.CF.shape[0]
    w1, w2 = 2 * np.pi * band_hz[0], 2 * np.pi * band_hz[1]
    P, Q = v["P"], v["Q"]
    return hermitian({
        (0, 0): -Q, (0, 1): P + 1j * (w1 + w2) / 2 * Q - t.F.T,
        (1, 1): -w1 * w2 * Q + t.AF + t.AF.T, (1, 2): t.Bw, (1, 3): t.CF.T,
        (2, 2): -v["g"] * np.eye(m), (3, 3): -np.eye(p),
    }, [n, n, m, p], bmat)


def entire_kyp(t: SlackTerms, v: dict, bmat):
    """The entire-frequency bounded-real inequality with the slack F̄ and multiplier α
    (P2, α and g from ``v``)."""
    n, m, p = t.F.shape[0], t.Bw.shape[1], t.CF.shape[0]
    F, a = t.F, v["alpha"]
    return hermitian({
        (0, 0): -a * (F + F.T), (0, 1): a * t.AF - F.T + v["P2"], (0, 2): a * t.Bw,
        (1, 1): t.AF + t.AF.T, (1, 2): t.Bw, (1, 3): t.CF.T,
        (2, 2): -v["g"] * np.eye(m), (3, 3): -np.eye(p),
    }, [n, n, m, p], bmat)


class PoleRegion(Section):
    """Closed-loop poles λ in {Re λ < max_real} ∩ {|λ| < radius}."""

    max_real: float | None = Field(default=None, lt=0)
    """The largest real part allowed (1/s, negative): a decay rate."""
    radius: Positive | None = None
    """The largest pole magnitude allowed (rad/s): a bandwidth."""

    @model_validator(mode="after")
    def _some(self) -> "PoleRegion":
        if self.max_real is None and self.radius is None:
            raise ValueError("give max_real, radius or both")
        return self


class SlackHinfDesign(LmiDesignSpec):
    """What the designs of Theorem 3.5 share, whatever the feedback: (3.28), (3.30)–(3.31)
    and the pole region, written on the :class:`SlackTerms` of ``terms``."""

    rho: Positive
    """ρ, the bound of the reachable set xᵀP1x ≤ ρ (Table 3.1: 0.9)."""
    eta: Positive
    """η of (3.28), V̇ ≤ η wᵀw (Table 3.1: 10000)."""
    force_constraint: bool = True
    """Constrain |u| < umax by (3.30) (Sect. 3.2 constrains only stroke and tire)."""
    pole_region: PoleRegion | None = None
    """Also place the closed-loop poles in this region (the practical variant)."""

    def terms(self, d: DesignData, v: dict) -> SlackTerms:
        raise NotImplementedError

    def structure_variables(self, d: DesignData) -> dict:
        """The feedback's own variables (F̄ and K̄ for state feedback)."""
        raise NotImplementedError

    def loop_order(self, d: DesignData) -> int:
        """The order of the closed loop, the size of P̄1, P̄, Q̄."""
        return d.A.shape[0]

    def performance(self, t: SlackTerms, v: dict, bmat) -> dict:
        """The inequalities that bound γ (each must be < 0)."""
        raise NotImplementedError

    def performance_variables(self, n: int) -> dict:
        raise NotImplementedError

    def blocks(self, d: DesignData, v: dict, bmat) -> dict:
        """Every inequality's matrix (each must be < 0); ``bmat`` is cp.bmat for the solve
        and np.block for the check in the original coordinates."""
        return self.inequalities(self.terms(d, v), v, d.umax, bmat)

    def inequalities(self, t: SlackTerms, v: dict, umax: float, bmat) -> dict:
        out = {"reachable_set_3_28": dilated(t, v["P1"], bmat, weight=self.eta),
               **self.performance(t, v, bmat)}
        r = np.sqrt(self.rho)
        P1 = v["P1"]
        if self.force_constraint:
            out["constraint_u_3_30"] = bmat([[-np.eye(t.UF.shape[0]), r * t.UF],
                                             [r * t.UF.T, -umax**2 * P1]])
        for i in range(t.C2F.shape[0]):
            cF = t.C2F[i:i + 1, :]
            out[f"constraint_z2_{i + 1}_3_31"] = bmat([[-np.eye(1), r * cF], [r * cF.T, -P1]])
        out["P1_positive"] = -P1
        region = self.pole_region
        if region is not None and region.max_real is not None:
            out["pole_max_real"] = dilated(t, v["P3"], bmat, shift=region.max_real)
        if region is not None and region.radius is not None:
            out["pole_radius"] = bmat([[-region.radius * v["P4"], t.AF],
                                       [t.AF.T, region.radius * (v["P4"] - t.F - t.F.T)]])
        return out

    def solve(self, d: DesignData) -> Solution:
        return self.solve_with(d, {})

    def solve_with(self, d: DesignData, constants: dict) -> Solution:
        """One solve, with ``constants`` (e.g. α) among the variables."""
        n = self.loop_order(d)
        v = {"P1": cp.Variable((n, n), symmetric=True), "g": cp.Variable(nonneg=True),
             **self.performance_variables(n), **self.structure_variables(d)}
        region = self.pole_region
        if region is not None and region.max_real is not None:
            v["P3"] = cp.Variable((n, n), symmetric=True)
        if region is not None and region.radius is not None:
            v["P4"] = cp.Variable((n, n), symmetric=True)
        outcome, values = solve_blocks(self.blocks(d, {**v, **constants}, cp.bmat), v,
                                       self.solver_name)
        return Solution(outcome, {**values, **constants} if values else {})


class StateFeedbackSlack(SlackHinfDesign):
    """u = K x (Sect. 3.1): the variables F̄ and K̄ = K F̄, or K given."""

    fixed_gain: list[float] | None = Field(default=None, min_length=1)
    """Certify this K instead of designing one (the smallest γ it certifies)."""

    def terms(self, d: DesignData, v: dict) -> SlackTerms:
        return state_feedback_terms(d, v)

    def structure_variables(self, d: DesignData) -> dict:
        n, m_u = d.A.shape[0], d.B.shape[1]
        F = cp.Variable((n, n))
        Kb = self.scaled_fixed_gain(d) @ F if self.fixed_gain is not None else cp.Variable((m_u, n))
        return {"F": F, _GAIN: Kb}

    def law(self, d: DesignData, values: dict) -> LinearController:
        if self.fixed_gain is not None:
            return super().law(d, values)
        return LinearController.static(d.gain(values[_GAIN] @ np.linalg.inv(values["F"])))

    def original_blocks(self, raw: DesignData, d: DesignData, values: dict) -> dict:
        """The same inequalities in the original coordinates. With x = Tx x̃ and u = su ũ,
        each n×n variable is X = Tx X̃ Txᵀ and K̄ = su K̃̄ Txᵀ (each inequality is then the
        scaled one under a congruence diag(Tx, …, I), or diag(1, su Tx) for (3.30))."""
        v = {k: (d.su * x @ d.Tx.T if k == _GAIN else d.Tx @ x @ d.Tx.T)
             for k, x in values.items() if np.ndim(x) == 2}
        scalars = {k: x for k, x in values.items() if np.ndim(x) == 0}
        return self.blocks(raw, {**v, **scalars}, np.block)


class BandPerformance(Section):
    """Theorem 3.5's performance: σ̄(G(jω)) < γ for 2π·band_hz[0] ≤ ω ≤ 2π·band_hz[1]."""

    band_hz: list[Positive] = [4.0, 8.0]
    """The band [f1, f2] (Hz) of (3.29): ϖ1 = 2πf1, ϖ2 = 2πf2 (Table 3.1: 4 and 8 Hz)."""

    @model_validator(mode="after")
    def _interval(self) -> "BandPerformance":
        if len(self.band_hz) != 2 or self.band_hz[0] >= self.band_hz[1]:
            raise ValueError("band_hz must be [low, high] with low < high")
        return self

    def performance_variables(self, n: int) -> dict:
        return {"P": cp.Variable((n, n), hermitian=True),
                "Q": cp.Variable((n, n), hermitian=True)}

    def performance(self, t: SlackTerms, v: dict, bmat) -> dict:
        return {"band_kyp_3_29": real_form(band_kyp(t, v, self.band_hz, bmat)),
                "Q_positive": -real_form(v["Q"])}

    def solve(self, d: DesignData) -> Solution:
        band = Table("the band over which γ bounds σ̄ of żr → z̈s, (3.29) (the "
                     "entire-frequency ‖T‖∞ may exceed γ)", ["f1 (Hz)", "f2 (Hz)"],
                     [list(self.band_hz)])
        return replace(super().solve(d), tables=[band])

    def bound(self) -> Bound:
        return Bound("band", list(self.band_hz))


class FiniteFrequencyHinfSpec(BandPerformance, StateFeedbackSlack):
    """Theorem 3.5: minimise γ, σ̄(G(jω)) < γ on the band, by state feedback."""

    type: Literal["finite_frequency_hinf"]
    label: str = "Finite-frequency H∞"


class EntireFrequencySlackHinfSpec(StateFeedbackSlack):
    """The same design with the bounded-real inequality over all ω (Controller II)."""

    type: Literal["entire_frequency_slack_hinf"]
    label: str = "Entire-frequency H∞ (slack)"
    alpha: list[Positive] = Field(default=[0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3],
                                  min_length=1)
    """The multipliers α (s) of ẋ tried; the design keeps the one of least γ."""

    def performance_variables(self, n: int) -> dict:
        return {"P2": cp.Variable((n, n), symmetric=True)}

    def performance(self, t: SlackTerms, v: dict, bmat) -> dict:
        return {"bounded_real": entire_kyp(t, v, bmat), "P2_positive": -v["P2"]}

    def solve(self, d: DesignData) -> Solution:
        rows, best = [], None
        for a in self.alpha:
            solution = self.solve_with(d, {"alpha": a})
            values = solution.values
            rows.append([a, solution.outcome.status,
                         float(np.sqrt(values["g"])) if values else None])
            if values and (best is None or values["g"] < best.values["g"]):
                best = solution
        search = Table("γ at each multiplier α of the bounded-real inequality (the least is "
                       "kept)", ["α (s)", "status", "γ"], rows)
        return replace(best or Solution(solution.outcome), tables=[search])
