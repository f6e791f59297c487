"""Constrained H∞ state feedback with actuator input delay, Sect. 6.1: Theorem 6.4,
(6.31)–(6.34) (after Sun, Zhao, Li, Zhang and Gao, IEEE TIE 59(1), 2012).

The closed loop (6.2) is ẋ = A x + B K x(t − d) + Bw w, z1 = C1 x + D1 K x(t − d). With
Ȳ = Y⁻¹ (a general matrix), K̄ = K Ȳᵀ, the barred symmetric matrices Ȳ X Ȳᵀ of the
Lyapunov–Krasovskii functionals (6.10)–(6.11) and (6.14)–(6.17), [X]s = X + Xᵀ and g = γ²,
the inequalities read (our reading of the garbled print; the derivation is Theorem 6.1's
(6.5)–(6.8) under the congruences Ĵ1…Ĵ4):

(6.31) stability, ζ = [ẋ; x; x(t − d)], Finsler multiplier [Y; αY; 0] of −ẋ + Ax + BKx_d:

    [[d²S̄1 − [Ȳ]s,  P̄1 + AȲᵀ − αȲ,          BK̄          ],
     [*,             R̄1 − S̄1 + α[AȲᵀ]s,      S̄1 + αBK̄    ],
     [*,             *,                        −R̄1 − S̄1   ]] < 0

(6.32) performance, ξ = [ζ; w], Finsler multiplier [β1Y; β2Y; 0; 0] of −ẋ + Ax + BKx_d + Bw w,
and the generalised-KYP term M = Fᵀ(Φ⊗P + Ψ⊗Q)F of the band ϖ1 ≤ ω ≤ ϖ2 (ϖc = (ϖ1+ϖ2)/2):

    [[d²S̄2 − Q̄ − β1[Ȳ]s,  P̄2 + P̄ + jϖcQ̄ + β1AȲᵀ − β2Ȳ,  β1BK̄,          β1Bw,  0      ],
     [*,                    R̄2 − S̄2 − ϖ1ϖ2Q̄ + β2[AȲᵀ]s,   S̄2 + β2BK̄,     β2Bw,  ȲC1ᵀ   ],
     [*,                    *,                              −R̄2 − S̄2,     0,     K̄ᵀD1ᵀ ],
     [*,                    *,                              *,              −g I,  0      ],
     [*,                    *,                              *,              *,     −I     ]] < 0

posed over the reals as [[Re, −Im], [Im, Re]] < 0 (complex_lmi.real_form). ``frequency: entire`` drops M (P̄ and
Q̄): the entire-frequency bounded-real version of the same functional.

(6.33) [[−I, √ρ {C2}_i Ȳᵀ], [*, −P̄2]] < 0, i = 1, 2;   (6.34) [[−I, √ρ K̄], [*, −umax² P̄2]] < 0;

and P̄1, R̄1, S̄1, P̄2, R̄2, S̄2 (and Q̄) > 0. Then K = K̄ Ȳ⁻ᵀ.

What the print leaves open, and what it gets wrong:

- α, β1, β2 are not published. Scaling Y by 1/β1 and (P1, R1, S1) by β1 leaves (6.5)
  unchanged, so γ depends on α and the ratio β2/β1 only. The synthesis solves a grid of
  (α, β2) at the given β1, keeps the smallest γ and records every point (``search`` and a
  report table).
- In the finite-frequency version P̄2 enters (6.32) only through P̄2 + P̄, and P̄ is free
  (no sign): (P̄2 + Δ, P̄ − Δ) satisfies (6.32) for every Δ ⪰ 0, and a large Δ satisfies
  (6.33)–(6.34) whatever the gain. The printed constraints bind nothing. We therefore
  solve (6.31)–(6.32) in Ps = P̄2 + P̄ and choose P̄2 afterwards (:func:`printed_p2`); the
  a-posteriori check re-evaluates all of (6.31)–(6.34) at that point. (The proof's step
  (6.27)–(6.29) needs V̇ < γ² wᵀw in the time domain, which a band-limited KYP condition
  does not give.) ``reachable_set: dissipative`` adds that inequality, (6.32) without M and
  without the z1 row and column, for the functional (6.14)–(6.17) of P̄2 with its own
  R̄3, S̄3: V(t) ≤ γ²‖w‖₂² ≤ ρ then makes (6.33)–(6.34) a true guarantee for ‖w‖₂² ≤ ρ/γ².
  In the entire-frequency version P̄2 is the functional's own matrix and (6.33)–(6.34)
  hold as stated.
- The frequency-domain claim itself is sound with the delay: on jω, the P̄2 and R̄2 terms
  of ξ*Π2ξ vanish and the S̄2 term is (d²ω² − 4 sin²(ωd/2))·x*S̄2x ≥ 0, so
  |z1|² − γ²|w|² < −ξ*Mξ ≤ 0 on the band for the delayed loop's G(jω)
  (evaluation/delay_stability.py checks it).

With a gain given (``fixed_gain``), K̄ = K Ȳᵀ makes the same inequalities linear: their
minimum over the other variables is the γ that K certifies, searched over the same grid.
"""

from __future__ import annotations

from dataclasses import asdict, replace
from itertools import product
from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from suspctl.section import Positive
from suspctl.evaluation.delay_stability import DelayedLoop, certify_delayed
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.complex_lmi import real_form
from suspctl.actuators.delayed import DelayedSpec
from suspctl.artifacts.design import Bound, Table
from suspctl.synthesis.base import given_once
from suspctl.synthesis.lmi.design import LmiDesignSpec, Solution
from suspctl.synthesis.kept import Kept
from suspctl.synthesis.lmi.problem_data import DesignData
from suspctl.synthesis.lmi.program import LmiProgram, Outcome, variable_values

SEARCH_LABELS = {"alpha": "α (1/s)", "beta1": "β1 (–)", "beta2": "β2 (1/s)",
                 "time_unit": "time unit T0 (s)"}
"""The searched scalars' symbols and units, by their keys in ``search``: in the Finsler
multipliers [Y; αY; 0] and [β1Y; β2Y; 0; 0], α and β2 weight the rows of x against those
of ẋ = x/s (so 1/s, as the time scaling α → αT0 shows), β1 the row of ẋ (dimensionless)."""

MAX_GRID = 64
"""The largest (α, β2) grid one synthesis may solve (each point at most len(time_units)
solves of a few tenths of a second)."""
GRID = [1.0, 3.0, 10.0, 30.0, 100.0]
"""The default candidates of α and β2 (1/s): γ varies from 2.3 to 29 over them (d = 5 ms)."""

KEPT_PROGRAMS = 8
"""Compiled programs a process keeps (:meth:`InputDelayHinfSpec.program`): one per design
and time unit T0."""
_KEPT = Kept(KEPT_PROGRAMS)

_POSITIVE = ("P1", "R1", "S1", "P2", "R2", "S2", "Q", "R3", "S3")
_TIME_POWER = {"Yb": 2, "Kb": 2, "Q": 2, "Ps": 3, "P1": 3, "P2": 3,
               "R1": 4, "S1": 4, "R2": 4, "S2": 4, "R3": 4, "S3": 4}
"""A barred matrix solved with time in units of T0 is T0^k times the one in seconds."""


def _he(M):
    return M + M.T


def _functional(d: DesignData, v: dict, delay: float, b1: float, b2: float, P, R, S,
                q11=0.0, q22=0.0) -> list[list]:
    """Π̄ + [Ȳ-multiplier]s for ζ = [ẋ; x; x(t − d)]: the state part of (6.31)
    (b1 = 1, b2 = α) and of (6.32) (b1 = β1, b2 = β2; q11, q22 the real part of M)."""
    A_Y, BK, Yb = d.A @ v["Yb"].T, d.B @ v["Kb"], v["Yb"]
    top = P + b1 * A_Y - b2 * Yb
    return [
        [delay**2 * S - b1 * _he(Yb) + q11, top, b1 * BK],
        [top.T, R - S + b2 * _he(A_Y) + q22, S + b2 * BK],
        [(b1 * BK).T, (S + b2 * BK).T, -R - S],
    ]


def blocks(d: DesignData, v: dict, *, delay: float, alpha: float, beta1: float, beta2: float,
           band: tuple[float, float] | None, reachable_set: str, rho: float, bmat) -> dict:
    """The inequalities' matrices (each must be < 0); ``band`` (rad/s) None: entire frequency,
    where (6.32) holds P̄2 itself, else Ps = P̄2 + P̄. (6.33)–(6.34) appear when v has P̄2.
    ``bmat`` is cp.bmat for the solve and np.block for the check in original coordinates."""
    n, m, p = d.A.shape[0], d.Bw.shape[1], d.C1.shape[0]
    Z = np.zeros
    out = {"stability_6_31": bmat(_functional(d, v, delay, 1.0, alpha,
                                              v["P1"], v["R1"], v["S1"]))}
    w_col = [beta1 * d.Bw, beta2 * d.Bw, Z((n, m))]
    z_col = [Z((n, p)), v["Yb"] @ d.C1.T, v["Kb"].T @ d.D1.T]
    if band is None:
        state = _functional(d, v, delay, beta1, beta2, v["P2"], v["R2"], v["S2"])
    else:
        state = _functional(d, v, delay, beta1, beta2, v["Ps"], v["R2"], v["S2"],
                            -v["Q"], -band[0] * band[1] * v["Q"])
    real = bmat([state[i] + [w_col[i], z_col[i]] for i in range(3)]
                + [[c.T for c in w_col] + [-v["g"] * np.eye(m), Z((m, p))],
                   [c.T for c in z_col] + [Z((p, m)), -np.eye(p)]])
    if band is None:
        out["performance_6_32"] = real
    else:
        k, wc = 3 * n + m + p, (band[0] + band[1]) / 2
        imag = bmat([[Z((n, n)), wc * v["Q"], Z((n, k - 2 * n))],
                     [-wc * v["Q"], Z((n, k - n))],
                     [Z((k - 2 * n, k))]])
        out["performance_6_32"] = real_form(real + 1j * imag)
    if reachable_set == "dissipative":
        state = _functional(d, v, delay, beta1, beta2, v["P2"], v["R3"], v["S3"])
        out["dissipation"] = bmat([state[i] + [w_col[i]] for i in range(3)]
                                  + [[c.T for c in w_col] + [-v["g"] * np.eye(m)]])
    if "P2" in v:
        r = np.sqrt(rho)
        for i, row in enumerate(d.C2):
            c = row[None, :]
            out[f"constraint_z2_{i + 1}_6_33"] = bmat([[-np.eye(1), r * c @ v["Yb"].T],
                                                       [r * v["Yb"] @ c.T, -v["P2"]]])
        out["constraint_u_6_34"] = bmat([[-np.eye(v["Kb"].shape[0]), r * v["Kb"]],
                                         [r * v["Kb"].T, -d.umax**2 * v["P2"]]])
    for name in _POSITIVE:
        if name in v:
            out[f"{name}_positive"] = -v[name]
    return out


def printed_p2(d: DesignData, v: dict, rho: float) -> np.ndarray:
    """A P̄2 for which (6.33)–(6.34) hold at the solved Ȳ, K̄: 2M + λmax(M)·I with
    M = ρ(Σi Ȳ{C2}iᵀ{C2}iȲᵀ + K̄ᵀK̄/umax²) (any larger one would do as well, P̄ = Ps − P̄2
    keeping (6.32) unchanged)."""
    M = rho * (v["Yb"] @ d.C2.T @ d.C2 @ v["Yb"].T + v["Kb"].T @ v["Kb"] / d.umax**2)
    return 2 * M + np.max(np.linalg.eigvalsh(M)) * np.eye(M.shape[0])


def _check_table(c: dict, delay: float) -> Table:
    rows = [["rightmost root, real part (1/s)", c["max_real_part"], c["pade_max_real_part"],
             c["rightmost_abs_diff"]]]
    if c["stable"]:
        rows.append(["entire H∞ of w → z1", c["hinf"]["sweep"], c["hinf"]["pade_slicot"],
                     c["hinf"]["rel_diff"]])
        if "band_hinf" in c:
            rows.append(["band H∞ of w → z1", c["band_hinf"]["sweep"],
                         c["band_hinf"]["pade_uniform_grid"], c["band_hinf"]["rel_diff"]])
        rows.append(["achieved norm ≤ γ", c["achieved_within_gamma"], "", ""])
    return Table(f"the loop closed through the delay d = {delay * 1e3:g} ms, checked "
                 "independently of the LMIs (evaluation/delay_stability.py)",
                 ["quantity", "exact (spectral + Newton; dense sweep)",
                  "Padé cascade (eigenvalues; SLICOT / uniform grid)", "difference"], rows)


class InputDelayHinfSpec(LmiDesignSpec):
    type: Literal["input_delay_hinf"]
    label: str = "H∞ with input delay"
    delay: Positive | None = None
    """Actuator input delay d (s) (Sect. 6.1.3: 5 ms and 20 ms); by default the delay of
    the controller's delayed actuator, which it must equal when both are given."""
    frequency: Literal["finite", "entire"] = "finite"
    """finite: the generalised-KYP band of (6.32); entire: (6.32) without M."""
    band_hz: list[Positive] = [4.0, 8.0]
    """[ϖ1, ϖ2] (Hz) of the finite-frequency version."""
    rho: Positive
    """ρ of (6.29): the reachable-set bound (Sect. 6.1.3: 0.01)."""
    reachable_set: Literal["printed", "dissipative"] = "printed"
    """How (6.33)–(6.34) are tied to the dynamics in the finite-frequency version (module
    doc): as printed (they bind nothing), or with the dissipation inequality that makes
    them hold."""
    alpha: list[Positive] = Field(default=GRID, min_length=1)
    """Candidate α of (6.31) (1/s); the synthesis keeps the best."""
    beta1: Positive = 1.0
    """β1 of (6.32); only β2/β1 matters (module doc)."""
    beta2: list[Positive] = Field(default=GRID, min_length=1)
    """Candidate β2 of (6.32) (1/s); the synthesis keeps the best."""
    time_units: list[Positive] = Field(default=[0.1, 0.03, 0.3], min_length=1)
    """T0 (s), tried in turn until Clarabel succeeds: the LMIs are solved with time in
    units of T0 (A, B, Bw, d, ϖ, α, β2 in those units), which leaves γ unchanged but not
    the solver's path; in seconds it stalls (γ 7.71 for 7.22 at α = β2 = 10)."""
    fixed_gain: list[float] | None = Field(default=None, min_length=1)
    """Certify this K instead of designing one (the smallest γ it certifies)."""

    def bound(self) -> Bound:
        """γ bounds the loop with the delay in it (checked by the delayed actuator's loop
        certificate): over the band for the finite-frequency version."""
        if self.frequency == "finite":
            return Bound("band", list(self.band_hz), loop="delayed")
        return Bound("hinf", loop="delayed")

    @model_validator(mode="after")
    def _consistent(self) -> "InputDelayHinfSpec":
        given_once(self, "delay", DelayedSpec, "delay")
        if len(self.band_hz) != 2 or self.band_hz[0] >= self.band_hz[1]:
            raise ValueError("band_hz must be [low, high] with low < high")
        if len(self.alpha) * len(self.beta2) > MAX_GRID:
            raise ValueError(f"the (alpha, beta2) grid may have at most {MAX_GRID} points")
        if self.frequency == "entire" and self.reachable_set == "dissipative":
            raise ValueError("the entire-frequency (6.32) is itself the dissipation inequality")
        return self

    def _in_time_unit(self, T0: float) -> dict:
        """The arguments of :func:`blocks` but α and β2 with time in units of T0: ẋ → T0 ẋ
        turns (6.5)–(6.8) into the same inequalities of the time-scaled system (a
        congruence), with Y → Y/T0² (so α → αT0, β2 → β2T0) and ρ → ρ/T0 (the functional
        is V/T0)."""
        band = (None if self.frequency == "entire"
                else tuple(2 * np.pi * f * T0 for f in self.band_hz))
        return {"delay": self.delay / T0, "beta1": self.beta1, "band": band,
                "reachable_set": self.reachable_set, "rho": self.rho / T0}

    def solve(self, d: DesignData) -> Solution:
        """The LMI optimum γ at every (α, β2) of the grid (phase 1 alone, each at the first
        time unit where Clarabel succeeds), then the least certified γ: the points are
        certified (centred, :meth:`LmiProgram.solve`) in the order of their optima until
        the next optimum exceeds the least certified γ, which no later point can then
        undercut (centring only raises γ). The design is the grid's least certified γ, as
        if every point had been certified (ties to the earlier point of the grid), at the
        cost of one or two centrings instead of one per point."""
        tried, optima = [], {}
        for i, (alpha, beta2) in enumerate(product(self.alpha, self.beta2)):
            for T0 in self.time_units:
                outcome = self._minimum_at(d, T0, alpha, beta2)
                if outcome.status == "optimal":
                    optima[i] = outcome.objective
                    break
            tried.append({"alpha": alpha, "beta1": self.beta1, "beta2": beta2,
                          "time_unit": T0 if i in optima else None, "status": outcome.status,
                          "message": outcome.message, "certified_gamma": None,
                          "gamma": float(np.sqrt(optima[i])) if i in optima else None})
        best = None
        for i in sorted(optima, key=lambda i: (optima[i], i)):
            if best is not None and optima[i] > best[2]["g"]:
                break
            point = tried[i]
            for T0 in self.time_units[self.time_units.index(point["time_unit"]):]:
                certified, values = self._solve_at(d, T0, point["alpha"], point["beta2"])
                if values:
                    point["certified_gamma"] = float(np.sqrt(values["g"]))
                    if best is None or (values["g"], i) < (best[2]["g"], best[0]):
                        best = (i, certified, values)
                    break
            outcome = certified
        search = self._search_table(tried)
        if best is None:
            return Solution(outcome, tables=[search],
                            extras={"search": tried, "search_labels": SEARCH_LABELS})
        _, outcome, values = best
        T0, alpha, beta2 = values["scalars"]
        check = self._delayed_check(d, values)
        return Solution(outcome, values, [search, _check_table(check, self.delay)],
                        {"search": tried, "search_labels": SEARCH_LABELS, "delay_check": check,
                         "scalars": {"alpha": alpha, "beta1": self.beta1, "beta2": beta2,
                                     "time_unit": T0}})

    def _search_table(self, tried: list[dict]) -> Table:
        kind = (f"finite frequency {self.band_hz[0]:g}–{self.band_hz[1]:g} Hz"
                if self.frequency == "finite" else "entire frequency")
        return Table(f"γ of Theorem 6.4 ({kind}, d = {self.delay * 1e3:g} ms, reachable set "
                     f"{self.reachable_set}) at every searched scalar: the LMI optimum, and "
                     "the certified γ (centred) of the points whose optimum could undercut "
                     "the least certified one",
                     ["α (1/s)", "β1", "β2 (1/s)", "γ, LMI optimum", "γ, certified",
                      "time unit T0 (s)", "solver"],
                     [[r["alpha"], r["beta1"], r["beta2"], r["gamma"], r["certified_gamma"],
                       r["time_unit"],
                       r["status"] + (f" ({r['message']})" if r["message"] else "")]
                      for r in tried])

    def _delayed_check(self, d: DesignData, values: dict) -> dict:
        """The independent check of w → z1 with the delay (w and z1 are not scaled, so the
        scaled data give the same loop)."""
        loop = DelayedLoop(d.A, d.B, values["K"], d.Bw, {"z1": d.C1}, {"z1": d.D1},
                           {"z1": np.zeros((d.C1.shape[0], d.Bw.shape[1]))}, self.delay, "z1")
        band = tuple(self.band_hz) if self.frequency == "finite" else None
        return certify_delayed(loop, float(np.sqrt(values["g"])), band)

    def program(self, d: DesignData, T0: float) -> tuple[LmiProgram, dict, dict]:
        """Theorem 6.4's program on the scaled data ``d`` with time in units of T0, αT0 and
        β2T0 cvxpy Parameters: (program, variables, {"alpha", "beta2"} Parameters). Kept
        (synthesis/kept.py), so the (α, β2) grid and its centring steps are canonicalised
        once per time unit. The printed finite-frequency version has no P̄2 variable
        ((6.32) holds only Ps = P̄2 + P̄)."""
        args = self._in_time_unit(T0)

        def build():
            n, m_u = d.A.shape[0], d.B.shape[1]
            names = ["P1", "R1", "S1", "R2", "S2"]
            names += (["P2"] if self.frequency == "entire" else ["Ps", "Q"]
                      + (["P2", "R3", "S3"] if self.reachable_set == "dissipative" else []))
            v = {name: cp.Variable((n, n), symmetric=True) for name in names}
            v["Yb"] = cp.Variable((n, n))
            v["Kb"] = (self.scaled_fixed_gain(d) @ v["Yb"].T if self.fixed_gain is not None
                       else cp.Variable((m_u, n)))
            v["g"] = cp.Variable(nonneg=True)
            scalars = {"alpha": cp.Parameter(nonneg=True), "beta2": cp.Parameter(nonneg=True)}
            prog = LmiProgram(keep=True)
            for name, M in blocks(d, v, bmat=cp.bmat, **args, **scalars).items():
                prog.negative(name, M)
            return prog, v, scalars

        return _KEPT.get({"data": asdict(d), "time_unit": T0, **args,
                          "fixed_gain": self.fixed_gain}, build)

    def _minimum_at(self, d: DesignData, T0: float, alpha: float, beta2: float) -> Outcome:
        """Phase 1 alone at given scalars, time in units of T0 (γ² is the same in any)."""
        prog, v, _ = self._program_at(d, T0, alpha, beta2)
        return prog.minimum(v["g"], self.solver_name)

    def _program_at(self, d: DesignData, T0: float, alpha: float,
                    beta2: float) -> tuple[LmiProgram, dict, DesignData]:
        """The kept program of time unit T0 with its scalars set to α, β2: (program,
        variables, the data in that time unit)."""
        d = replace(d, A=T0 * d.A, B=T0 * d.B, Bw=T0 * d.Bw)
        prog, v, scalars = self.program(d, T0)
        scalars["alpha"].value, scalars["beta2"].value = alpha * T0, beta2 * T0
        return prog, v, d

    def _solve_at(self, d: DesignData, T0: float, alpha: float,
                  beta2: float) -> tuple[Outcome, dict]:
        """One certified solve at given scalars, time in units of T0; the printed
        finite-frequency version gets its P̄2 after (:func:`printed_p2`)."""
        prog, v, d = self._program_at(d, T0, alpha, beta2)
        outcome = prog.solve(v["g"], self.solver_name)
        if outcome.status != "optimal":
            return outcome, {}
        values = variable_values(v)
        values["K"] = values["Kb"] @ np.linalg.inv(values["Yb"].T)
        if "P2" not in values:
            values["P2"] = printed_p2(d, values, self.rho / T0)
        values["scalars"] = (T0, alpha, beta2)
        return outcome, values

    def original_blocks(self, raw: DesignData, d: DesignData, values: dict) -> dict:
        """The same inequalities in the original coordinates and seconds: a barred matrix
        solved as X̃ is Tx X̃ Txᵀ / T0^k (k of _TIME_POWER), K̄ is su K̃̄ Txᵀ / T0²."""
        T0, alpha, beta2 = values["scalars"]
        v = {k: d.Tx @ x @ d.Tx.T / T0 ** _TIME_POWER[k] for k, x in values.items()
             if k in _TIME_POWER and k != "Kb"}
        v["Kb"] = d.su * values["Kb"] @ d.Tx.T / T0 ** _TIME_POWER["Kb"]
        v["g"] = values["g"]
        return blocks(raw, v, bmat=np.block, alpha=alpha, beta2=beta2,
                      **self._in_time_unit(1.0))
