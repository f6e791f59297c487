"""Constrained robust sampled-data H∞ state feedback by the input-delay approach, Sect. 6.2:
Theorem 6.8, (6.68)–(6.72) (after Gao, Sun and Shi, IEEE TCST 18(1), 2010; the input-delay
model of sampled-data control is Fridman, Seuret and Richard's).

The sampled law u(t) = K x(t_k), t_k ≤ t < t_{k+1}, t_{k+1} − t_k ≤ h (6.44) is written
u = K x(t − d(t)) with the sawtooth delay d(t) = t − t_k ∈ [0, h) (6.47), giving the
delay system (6.48). Theorem 6.7 bounds V̇ of the functional (6.54)
V = xᵀPx + ∫_{−h}^0 ∫_{t+β}^t ẋᵀQẋ dα dβ, using only d(t) ≤ h (no derivative of d, so
the non-differentiable sawtooth is covered), with the free matrices S_i of the
Newton–Leibniz identity (6.55). Theorem 6.8 is its congruence by J1, J2 with P̄ = P⁻¹,
K̄ = K P̄, Q̄ = P̄ Q P̄, S̄_i = J3 S_i P̄. With g = γ², ζ̄ = [x; x(t − d); w] and on every
vertex i of the polytope (6.43) (common P̄, Q̄, K̄; a free (2n + m) × n matrix S̄_i each):

(6.68) [[Ψ̄1i + He(S̄_i [I, −I, 0]) + Ψ5,  √h Φ̄1iᵀ,        √h S̄_i,  Φ̄2iᵀ],
        [*,                                ε²Q̄ − 2εP̄,    0,        0    ],
        [*,                                *,              −Q̄,      0    ],
        [*,                                *,              *,        −I   ]] < 0,

    Ψ̄1i = [[A_iP̄ + P̄A_iᵀ, B_iK̄, Bw_i], [*, 0, 0], [*, *, 0]],  Ψ5 = diag(0, 0, −g I),
    Φ̄1i = [A_iP̄, B_iK̄, Bw_i],  Φ̄2i = [C1iP̄, D1iK̄, 0];

(6.69) [[−I, √ρ {C2i}_j P̄], [*, −P̄]] < 0 (each row of C2 divided by its limit, so
{z2,max}_j = 1), j = 1, 2; (6.70) [[−I, √ρ K̄], [*, −umax² P̄]] < 0; P̄, Q̄ > 0.
Then K = K̄ P̄⁻¹ (6.72), ‖z1‖₂ < γ‖w‖₂ and the constraints (6.46) hold for ‖w‖₂² ≤ ρ/γ².

Our reading of the print:

- The (2, 2) block −Q⁻¹ of (6.49) becomes −P̄Q̄⁻¹P̄ in barred variables, and the text
  bounds it by "Q̄ − 2P̄", which is (P̄ − εQ̄)Q̄⁻¹(P̄ − εQ̄) ⪰ 0 at ε = 1. Q has the units of
  P in (6.54), so ε is dimensionless and the book's choice ε = 1 holds in any time unit;
  it is a tuning scalar all the same (any ε > 0 gives a sufficient condition), exposed as
  a list of candidates whose best γ is kept, every candidate recorded (``search``). The
  default [1] is the printed inequality.
- "S̄_i > 0" in Remark 6.9 cannot be meant: S̄_i is (2n + m) × n. It is a free matrix.
- A(λ), B(λ), … are rational in the masses, so the "four-vertex polytopic system" is the
  convex hull of the plants at the corners of the mass box; the design's ``polytope``
  names those ranges, and the vertex plants are the vehicle with each corner's values.
  C2 changes with the masses through the static tire load (ms + mu)g/kt; each vertex
  has its own. The vertices share P̄, so they are solved in one scaling (the nominal
  plant's): a common P̃ in per-vertex scalings would be no common P̄ at all.
- A gain certifiable only with a large γ can make the direct solve fail; _bisect then
  finds its γ (the book's printed nominal gain is such a case: see
  experiments/ch6_2_sampled_data.yaml).

With a gain given (``fixed_gain``), K̄ = K P̄ makes (6.68)–(6.70) linear in (P̄, Q̄, S̄_i, g):
their minimum is the γ that K certifies at the same h, ε and polytope.

The artifact carries, besides the LMI margins in original coordinates, the true sampled
loop at period h (suspctl.evaluation.sampled_stability) on the nominal plant and on each
vertex: the spectral radius of Φ(h) + Γ(h)K and an L2-gain lower bound, which must not
exceed the guaranteed γ on the plants the LMIs cover.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import replace
from itertools import product
from typing import Literal

import numpy as np
from pydantic import Field, field_validator, model_validator

from suspctl import conic
from suspctl.section import Name, Positive
from suspctl.limits import Limits
from suspctl.controllers.linear import LinearController
from suspctl.actuators.sampled import SampledSpec
from suspctl.artifacts.design import Design, LmiRecord, Status
from suspctl.errors import ExperimentError
from suspctl.evaluation.sampled_stability import sampled_certificate
from suspctl.synthesis.base import given_once
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.design import LmiDesignSpec, lmi_margins
from suspctl.synthesis.kept import Kept
from suspctl.synthesis.lmi.problem_data import DesignData, design_data
from suspctl.synthesis.lmi.program import LmiProgram, Outcome
from suspctl.vehicles.linear_plant import LinearPlant
from suspctl.vehicles.plant_family import PlantFamily

MAX_EPSILON = 16
"""The most ε candidates one synthesis may solve."""
GAMMA_MIN, GAMMA_MAX = 1e-3, 1e4
"""The γ interval of the bisection fallback (_bisect)."""
BISECTION_RTOL = 1e-4
"""Relative width at which the bisection stops (γ then within 1e-4 of the smallest)."""
KEPT_PROGRAMS = 8
"""Compiled programs a process keeps (:func:`compiled_program`)."""
_KEPT = Kept(KEPT_PROGRAMS)


def _he(M):
    return M + M.T


def vertex_blocks(d: DesignData, v: dict, S, root_h, eps: float, rho: float, bmat) -> dict:
    """(6.68) and (6.69) at one vertex (each matrix must be < 0); ``root_h`` is √h, a
    number or a cvxpy Parameter."""
    n, m, p = d.A.shape[0], d.Bw.shape[1], d.C1.shape[0]
    Z = np.zeros
    P, Q, Kb, g = v["P"], v["Q"], v["Kb"], v["g"]
    AP, BK = d.A @ P, d.B @ Kb
    psi = bmat([[_he(AP), BK, d.Bw],
                [BK.T, Z((n, n)), Z((n, m))],
                [d.Bw.T, Z((m, n)), -g * np.eye(m)]])
    split = np.hstack([np.eye(n), -np.eye(n), Z((n, m))])
    phi1 = bmat([[AP, BK, d.Bw]])
    phi2 = bmat([[d.C1 @ P, d.D1 @ Kb, Z((p, m))]])
    r = root_h
    out = {"performance_6_68": bmat([
        [psi + S @ split + split.T @ S.T, r * phi1.T, r * S, phi2.T],
        [r * phi1, eps**2 * Q - 2 * eps * P, Z((n, n)), Z((n, p))],
        [r * S.T, Z((n, n)), -Q, Z((n, p))],
        [phi2, Z((p, n)), Z((p, n)), -np.eye(p)],
    ])}
    for j, row in enumerate(d.C2):
        c = row[None, :]
        out[f"constraint_z2_{j + 1}_6_69"] = bmat([[-np.eye(1), np.sqrt(rho) * c @ P],
                                                   [np.sqrt(rho) * P @ c.T, -P]])
    return out


def blocks(vertices: dict[str, DesignData], v: dict, root_h, eps: float, rho: float,
           bmat) -> dict:
    """All inequalities of Theorem 6.8 (``root_h`` = √h); ``v["S"]`` holds S̄_i by vertex
    name. ``bmat`` is cp.bmat for the solve and np.block for the check in original
    coordinates."""
    out = {}
    for name, d in vertices.items():
        for key, M in vertex_blocks(d, v, v["S"][name], root_h, eps, rho, bmat).items():
            out[key if len(vertices) == 1 else f"{key}[{name}]"] = M
    d = next(iter(vertices.values()))
    Kb = v["Kb"]
    out["constraint_u_6_70"] = bmat([[-np.eye(Kb.shape[0]), np.sqrt(rho) * Kb],
                                     [np.sqrt(rho) * Kb.T, -d.umax**2 * v["P"]]])
    out["P_positive"] = -v["P"]
    out["Q_positive"] = -v["Q"]
    return out


def in_scaling(raw: DesignData, ref: DesignData) -> DesignData:
    """A vertex's unscaled data in the scaled coordinates of ``ref`` (problem_data's
    x = Tx x̃, u = su ũ): the vertices share P̄, so they must share the scaling."""
    Tx, su = ref.Tx, ref.su
    Ti = np.linalg.inv(Tx)
    return replace(raw, A=Ti @ raw.A @ Tx, B=Ti @ raw.B * su, Bw=Ti @ raw.Bw,
                   C1=raw.C1 @ Tx, D1=raw.D1 * su, C2=raw.C2 @ Tx, umax=raw.umax / su,
                   Tx=Tx, su=su)


def _bisect(prog: LmiProgram, g: cp.Variable, failed: Outcome) -> Outcome:
    """The fallback when the direct minimisation fails (Clarabel does on gains that the
    LMIs certify only with a large γ): bisection on γ ∈ [GAMMA_MIN, GAMMA_MAX] of the bounded
    problem "maximise the common margin t of M ⪯ −t·I, t ≤ 1, g ≤ γ²", which always has a
    solution; γ is certified when t > 0. It stops at a relative width of BISECTION_RTOL,
    leaving the variables at the centred solution of the smallest certified γ."""
    t, G = cp.Variable(), cp.Parameter(nonneg=True)
    constraints = [M << -t * np.eye(M.shape[0]) for M, _ in prog.blocks.values()]
    problem = cp.Problem(cp.Maximize(t), constraints + [g <= G, t <= 1])
    start = time.perf_counter()

    def certified(gamma: float) -> bool:
        G.value = gamma**2
        try:
            conic.solve(problem, failed.solver)
        except cp.error.SolverError:
            return False
        return problem.status in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) and t.value > 0

    if not certified(GAMMA_MAX):
        return Outcome("infeasible", None, failed.solver, time.perf_counter() - start,
                       f"no certificate for any γ ≤ {GAMMA_MAX:g} (direct solve: "
                       f"{failed.message})")
    lo, hi = GAMMA_MIN, GAMMA_MAX
    while hi / lo > 1 + BISECTION_RTOL:
        mid = np.sqrt(lo * hi)
        lo, hi = (lo, mid) if certified(mid) else (mid, hi)
    certified(hi)
    out = Outcome("optimal", float(g.value), failed.solver,
                  failed.solve_time + time.perf_counter() - start,
                  f"by bisection on γ to {BISECTION_RTOL:g} (the direct solve failed)")
    out.margins = prog.margins()
    return out


def compiled_program(vertices: dict[str, DesignData], ref: DesignData, eps: float,
                     rho: float, K_fixed) -> tuple[LmiProgram, dict, cp.Parameter]:
    """Theorem 6.8's program for these vertices, ε, ρ and fixed gain, with √h a cvxpy
    Parameter: (program, variables, √h). Built once per process and kept (the last
    KEPT_PROGRAMS), so the designs of a sweep over h are canonicalised once; each solve
    applies its √h to the same canonical form, so a design's numbers do not depend on
    whether its program was built for it or kept from another."""
    def build():
        n, m_u, m_w = ref.A.shape[0], ref.B.shape[1], ref.Bw.shape[1]
        P = cp.Variable((n, n), symmetric=True)
        v = {"P": P, "Q": cp.Variable((n, n), symmetric=True), "g": cp.Variable(nonneg=True),
             "Kb": (cp.Variable((m_u, n)) if K_fixed is None else ref.scaled_gain(K_fixed) @ P),
             "S": {k: cp.Variable((2 * n + m_w, n)) for k in vertices}}
        root_h = cp.Parameter(nonneg=True)
        prog = LmiProgram(keep=True)
        for name, M in blocks(vertices, v, root_h, eps, rho, cp.bmat).items():
            prog.negative(name, M)
        return prog, v, root_h

    return _KEPT.get({"vertices": {k: dataclasses.asdict(d) for k, d in vertices.items()},
                      "epsilon": eps, "rho": rho, "fixed_gain": K_fixed}, build)


class SampledDataHinfSpec(LmiDesignSpec):
    type: Literal["sampled_data_hinf"]
    label: str = "Sampled-data H∞"
    period: Positive | None = None
    """h (s): the bound of every sampling interval t_{k+1} − t_k (Assumption 1); by
    default the period of the controller's sampled actuator, which it must equal when both
    are given."""
    rho: Positive
    """ρ of (6.69)–(6.70) (Sect. 6.2.3: 1)."""
    epsilon: list[Positive] = Field(default=[1.0], min_length=1, max_length=MAX_EPSILON)
    """Candidate ε of the bound −P̄Q̄⁻¹P̄ ⪯ ε²Q̄ − 2εP̄ (printed: ε = 1); the best is kept."""
    polytope: dict[Name, list[Positive]] = {}
    """Vehicle parameters → [low, high]: the vertices are the corners of this box (Sect.
    6.2.3: ms: [873, 1073], mu: [104, 124]); empty: the nominal plant only."""
    fixed_gain: list[float] | None = Field(default=None, min_length=1)
    """Certify this K instead of designing one (the smallest γ it certifies)."""

    @model_validator(mode="after")
    def _period_once(self) -> "SampledDataHinfSpec":
        given_once(self, "period", SampledSpec, "period")
        return self

    @field_validator("polytope")
    @classmethod
    def _ranges(cls, v: dict[str, list[float]]) -> dict[str, list[float]]:
        for name, r in v.items():
            if len(r) != 2 or r[0] >= r[1]:
                raise ValueError(f"{name} must be [low, high] with low < high")
        return v

    # -- the design points --------------------------------------------------------------
    def vertex_plants(self, plants: PlantFamily) -> dict[str, LinearPlant]:
        """The plants the LMIs are imposed on, by name ("nominal", or e.g. "ms=873,mu=104")."""
        if not self.polytope:
            return {"nominal": plants.nominal}
        names = list(self.polytope)
        for name in names:
            try:
                lo, hi = (plants.vary(**{name: x}) for x in self.polytope[name])
            except ExperimentError as e:
                raise ExperimentError(e.reason, key=f"polytope.{name}") from None
            if all(np.array_equal(getattr(lo, M), getattr(hi, M)) for M in ("A", "B", "Bw")):
                raise ExperimentError(f"{name} does not change the plant",
                                      key=f"polytope.{name}")
        out = {}
        for corner in product(*(self.polytope[k] for k in names)):
            values = dict(zip(names, corner))
            out[",".join(f"{k}={x:g}" for k, x in values.items())] = plants.vary(**values)
        return out

    # -- synthesis ----------------------------------------------------------------------
    def design(self, family: PlantFamily, limits: Limits, **_) -> Design:
        plant = family.nominal
        plants = self.vertex_plants(family)
        ref = design_data(plant, limits, self.scale)
        raw = {k: design_data(p, limits, scale=False) for k, p in plants.items()}
        scaled = {k: in_scaling(r, ref) for k, r in raw.items()}
        K_fixed = (None if self.fixed_gain is None
                   else np.atleast_2d(np.asarray(self.fixed_gain, dtype=float)))
        if K_fixed is not None and K_fixed.shape != (plant.n_inputs, plant.n_states):
            raise ExperimentError(f"fixed_gain has shape {K_fixed.shape}, the plant needs "
                                  f"{(plant.n_inputs, plant.n_states)}", key="fixed_gain")
        search, best, elapsed = [], None, 0.0
        for eps in self.epsilon:
            outcome, values = self._solve_at(scaled, ref, eps, K_fixed)
            elapsed += outcome.solve_time
            search.append({"epsilon": eps, "status": outcome.status, "message": outcome.message,
                           "gamma": float(np.sqrt(values["g"])) if values else None})
            if values and (best is None or values["g"] < best[1]["g"]):
                best = (outcome, values)
        if best is not None:
            outcome, values = best
        extras = {"search": search, "search_labels": {"epsilon": "ε (–)"},
                  "period": self.period, "vertices": list(plants)}
        if best is None:
            return Design(self.type, Status(outcome.status), bound=self.bound(),
                          lmi=LmiRecord(outcome.solver, elapsed, outcome.message,
                                        outcome.margins), extras=extras)
        K = ref.gain(values["K"]) if K_fixed is None else K_fixed
        gamma = float(np.sqrt(values["g"]))
        margins = lmi_margins(self.original_blocks(raw, ref, values))
        lmi = LmiRecord(outcome.solver, elapsed, outcome.message, outcome.margins,
                        margins=margins, holds=bool(all(x < 0 for x in margins.values())))
        covered = {"nominal": plant, **plants}
        sampled = {k: sampled_certificate(p, K, self.period, gamma if k in plants else None)
                   for k, p in covered.items()}
        return Design(self.type, Status.OPTIMAL if K_fixed is None else Status.CERTIFIED,
                      gamma=gamma, bound=self.bound(), law=LinearController.static(K).law(),
                      gain=K, lmi=lmi, extras={**extras, "scalars": {"epsilon": values["epsilon"]},
                                               "sampled_loop": sampled})

    def _solve_at(self, vertices: dict[str, DesignData], ref: DesignData, eps: float,
                  K_fixed) -> tuple[Outcome, dict]:
        prog, v, root_h = compiled_program(vertices, ref, eps, self.rho, K_fixed)
        root_h.value = np.sqrt(self.period)
        outcome = prog.solve(v["g"], self.solver_name)
        if outcome.status == "solver_failed":
            outcome = _bisect(prog, v["g"], outcome)
        if outcome.status != "optimal":
            return outcome, {}
        values = {k: np.asarray(v[k].value, dtype=float).reshape(v[k].shape)
                  for k in ("P", "Q", "Kb")}
        values["S"] = {k: np.asarray(S.value, dtype=float) for k, S in v["S"].items()}
        values["g"] = float(v["g"].value)
        values["K"] = values["Kb"] @ np.linalg.inv(values["P"])
        values["epsilon"] = eps
        return outcome, values

    def original_blocks(self, raw: dict[str, DesignData], d: DesignData, values: dict) -> dict:
        """The inequalities in the original coordinates: P̄ = Tx P̃ Txᵀ (Q̄ alike),
        K̄ = su K̃̄ Txᵀ, S̄_i = diag(Tx, Tx, I) S̃_i Txᵀ."""
        Tx = d.Tx
        m_w = d.Bw.shape[1]
        J = np.block([[Tx, np.zeros_like(Tx), np.zeros((Tx.shape[0], m_w))],
                      [np.zeros_like(Tx), Tx, np.zeros((Tx.shape[0], m_w))],
                      [np.zeros((m_w, 2 * Tx.shape[0])), np.eye(m_w)]])
        v = {"P": Tx @ values["P"] @ Tx.T, "Q": Tx @ values["Q"] @ Tx.T,
             "Kb": d.su * values["Kb"] @ Tx.T, "g": values["g"],
             "S": {k: J @ S @ Tx.T for k, S in values["S"].items()}}
        return blocks(raw, v, np.sqrt(self.period), values["epsilon"], self.rho, np.block)
