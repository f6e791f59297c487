"""An LMI program: named matrix inequalities over cvxpy variables, solved by a named
solver, with each inequality's margin evaluated after the solve.

Strict inequalities M < 0 are posed as M ⪯ −ε·I. An interior-point solver stops on the
boundary within its tolerance, so an optimum may violate a tight inequality by ~1e-8. The
solve therefore has phases: (1) minimise γ²; (2) with γ² relaxed by a relative backoff
(1e-4 first: γ moves by 5e-5 relative), maximise the common margin t of M ⪯ −t·I, which
centres the solution strictly inside every inequality. When that centring fails (the
solver reports a margin t ≤ 0 although phase 1 found a point on the boundary: Clarabel
does on the thin feasible sets of the finite-frequency and delay designs), the least larger
backoff of BACKOFFS that gives a strictly feasible centre x₁ is sought (the small ones in
turn, the large ones by bisection: see IN_TURN), and then
(3) the least γ is sought on the segment from phase 1's optimum x₀ to x₁. Every block is
affine in the variables, so on x(λ) = (1 − λ)x₀ + λx₁ each block is the same combination
of its values at the ends, γ² is affine in λ and the largest eigenvalue over the blocks is
a convex function of λ: the least λ at which every block has its margin (MARGIN, see
there) is found by bisection on numpy eigenvalues alone, with no further solve. γ² is then
as close to the optimum as that margin allows (Sect. 3.1's finite-frequency design: γ
2e-4 above phase 1's optimum, against 1.5 % at the backoff of 3e-2 alone); the message
gives that distance and the margin reached (the blocks' margins are margins_scaled of
every design). After the solve, :meth:`margins` gives λmax of each M (negative:
satisfied), the first part of every design's certificate; infeasibility and solver
failure are results (:class:`Outcome`).
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from suspctl import conic
from suspctl.synthesis.lmi import lazy_cvxpy as cp

EPS = 1e-9
MARGIN = 1e-7
RELATIVE_MARGIN = 1e-11
"""The margin a point of phase (3) must give every block, in the solver's coordinates:
λmax(M) ≤ −max(MARGIN, RELATIVE_MARGIN·‖M‖₂). MARGIN is a hundred times EPS and a
twentieth of the smallest margin the designs centred at the first backoff reach (2e-6);
the relative part keeps the margin far above the rounding of a block's entries (~1e-16 of
its norm) amplified by the change back to the original coordinates, where each block is
re-checked (on Sect. 3.2's Σ1, whose variables grow towards the optimum at infinity, a
relative margin of 1e-12 no longer survives that re-check; 1e-11 does)."""
BACKOFFS = (1e-4, 1e-3, 1e-2, 3e-2) + tuple(round(0.1 * 1.25**k, 4) for k in range(16))
"""Relative relaxations of γ² tried in turn for the centring phase: an optimum on several
cone boundaries at once (the finite-frequency and delay designs) may need more than the
first to give a strictly feasible centre, from which phase (3) comes back towards the
optimum. The large ones (0.1 to 2.8, ×1.25 apart) serve optima at infinity (the
finite-frequency output feedback of Sect. 3.2, whose variables grow without bound towards
the infimum): phase 1 then stops inaccurate, below what any strictly feasible point
attains, and γ is what the point phase (3) finds certifies."""
IN_TURN = 4
"""The first backoffs of BACKOFFS, tried one after the other (a design that needs one
needs one of the first few); the least of the rest that centres is found by bisection.
The largest common margin t is nondecreasing in the backoff (a larger bound on γ² only
enlarges the feasible set), so bisection finds the backoff a scan in order finds, in
about log2 of the solves: Sect. 3.2's Σ1 centres at 0.596, the 13th backoff, after 8
solves of about 0.9 s instead of 13. A backoff whose solve fails (a solver error) counts
as one that does not centre."""
BISECTION_RTOL = 1e-3
"""Phase (3) locates λ to this relative width (γ² to a thousandth of its distance from
the optimum)."""


@dataclass
class Outcome:
    status: str
    """'optimal', 'infeasible' or 'solver_failed'."""
    objective: float | None
    solver: str
    solve_time: float
    message: str = ""
    margins: dict[str, float] = field(default_factory=dict)
    optimum: float | None = None
    """Phase 1's minimum of the objective, before centring relaxed it."""


def sym(M):
    return (M + M.T) / 2


class LmiProgram:
    def __init__(self, keep: bool = False):
        """``keep``: keep the problem of phase 1 too (the centring's is kept in any case)
        for the next :meth:`solve`, so that a program whose blocks hold cvxpy Parameters
        is canonicalised once and solved again for other values of them (the sampling
        period of a sweep over h, Sect. 6.2; α and β2 of Sect. 6.1)."""
        self.constraints: list = []
        self.blocks: dict[str, tuple[cp.Expression, int]] = {}
        self.keep = keep
        self._kept: dict[str, Any] = {}

    def negative(self, name: str, M, eps: float = EPS) -> None:
        """M < 0 (posed as M ⪯ −εI)."""
        M = sym(M)
        self.blocks[name] = (M, -1)
        self.constraints.append(M << -eps * np.eye(M.shape[0]))

    def positive(self, name: str, M, eps: float = EPS) -> None:
        """M > 0 (posed as M ⪰ εI)."""
        M = sym(M)
        self.blocks[name] = (M, +1)
        self.constraints.append(M >> eps * np.eye(M.shape[0]))

    def minimum(self, objective: cp.Variable, solver: str = "CLARABEL") -> Outcome:
        """Phase (1) alone: the least ``objective`` (a scalar variable, γ²), not centred:
        the variables are left on the boundary, where a tight inequality may fail by
        ~1e-8. What a search over scalars compares (:meth:`solve` certifies the one it
        keeps); the message says "inaccurate" when the solver does."""
        start = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # cvxpy's "may be inaccurate"
            try:
                first = self._kept.get("first")
                if first is None:
                    first = cp.Problem(cp.Minimize(objective), self.constraints)
                    if self.keep:
                        self._kept["first"] = first
                conic.solve(first, solver)
            except cp.error.SolverError as e:
                return Outcome("solver_failed", None, solver, time.perf_counter() - start,
                               str(e))
        if first.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE):
            status = ("infeasible" if first.status in (cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE)
                      else "solver_failed")
            return Outcome(status, None, solver, time.perf_counter() - start, str(first.status))
        best = float(objective.value)
        return Outcome("optimal", best, solver, time.perf_counter() - start,
                       "inaccurate" if first.status == cp.OPTIMAL_INACCURATE else "",
                       optimum=best)

    def solve(self, objective: cp.Variable, solver: str = "CLARABEL",
              backoffs: tuple[float, ...] = BACKOFFS) -> Outcome:
        """Minimise ``objective`` (a scalar variable, γ²), then centre (see module doc) at
        the least of ``backoffs`` that gives a strictly feasible point."""
        start = time.perf_counter()
        first = self.minimum(objective, solver)
        if first.status != "optimal":
            return first
        best, optimum = first.objective, self._values()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            status, backoff = self._least_backoff(objective, best, backoffs, solver)
        if backoff is None:
            return Outcome("solver_failed", None, solver, time.perf_counter() - start,
                           f"no strictly feasible point within {backoffs[-1]:g} of the optimum "
                           f"({status})")
        inaccurate = first.message == "inaccurate" or status == cp.OPTIMAL_INACCURATE
        notes = ["inaccurate"] if inaccurate else []
        if backoff != backoffs[0]:
            margin = self._approach(optimum)
            notes.append(f"γ² {float(objective.value) / best - 1:.2g} above the optimum at a "
                         f"common margin of {margin:.2g}, on the way to the centre of "
                         f"backoff {backoff:g}")
        out = Outcome("optimal", float(objective.value), solver, time.perf_counter() - start,
                      ", ".join(notes), optimum=best)
        out.margins = self.margins()
        return out

    def _variables(self) -> list[cp.Variable]:
        return cp.Problem(cp.Minimize(0), self.constraints).variables()

    def _values(self) -> dict[int, np.ndarray]:
        """The current value of every variable, by id."""
        return {v.id: np.array(v.value) for v in self._variables()}

    def _approach(self, optimum: dict[int, np.ndarray]) -> float:
        """Phase (3): from the centre the variables hold, the point nearest phase 1's
        ``optimum`` on the segment between them whose every block has λmax ≤ −MARGIN (or
        the centre itself, if its margin is smaller). The variables are left at that
        point; returns its common margin (−max λmax over the blocks)."""
        variables = self._variables()
        centre = self._values()
        ends = []
        for values in (optimum, centre):
            for v in variables:
                v.value = values[v.id]
            ends.append([-sign * np.asarray(M.value, dtype=float)
                         for M, sign in self.blocks.values()])

        def short(lam: float) -> float:
            """How far the point at ``lam`` falls short of its margins (≤ 0: has them)."""
            out = -np.inf
            for a, b in zip(*ends):
                eig = np.linalg.eigvalsh(sym((1 - lam) * a + lam * b))
                out = max(out, eig[-1] + max(MARGIN, RELATIVE_MARGIN * np.abs(eig).max()))
            return float(out)

        lo, hi = 0.0, 1.0
        if short(lo) <= 0:
            hi = lo
        elif short(hi) <= 0:
            while hi - lo > BISECTION_RTOL * hi:
                mid = (lo + hi) / 2
                lo, hi = (lo, mid) if short(mid) <= 0 else (mid, hi)
        for v in variables:
            v.value = (1 - hi) * optimum[v.id] + hi * centre[v.id]
        return -max(self.margins().values())

    def _least_backoff(self, objective, best: float, backoffs: tuple[float, ...],
                       solver: str) -> tuple[str, float | None]:
        """The least of ``backoffs`` whose centring gives a strictly feasible point (status
        optimal, margin t > 0), sought as IN_TURN says, the variables left at that centre:
        (the solver's status there, the backoff), or (the last status, None) if none does."""
        def centred(i: int) -> tuple[str, bool]:
            try:
                problem, t = self._centre(objective, best, backoffs[i], solver)
            except cp.error.SolverError:
                return cp.SOLVER_ERROR, False
            return problem.status, (problem.status in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE)
                                    and t.value > 0)

        first = min(IN_TURN, len(backoffs))
        for i in range(first):
            status, ok = centred(i)
            if ok:
                return status, backoffs[i]
        lo, hi, found = first - 1, len(backoffs), None
        while hi - lo > 1:
            mid = (lo + hi) // 2
            status, ok = centred(mid)
            if ok:
                hi, found = mid, (status, self._values())
            else:
                lo = mid
        if found is None:
            return status, None
        status, values = found
        for v in self._variables():
            v.value = values[v.id]
        return status, backoffs[hi]

    def _centre(self, objective, best: float, backoff: float, solver: str):
        """Maximise the common margin t with γ² ≤ best·(1 + backoff). The problem, its
        bound a Parameter, is built once per program: the backoffs tried (8 on Sect. 3.2's
        Σ1, see IN_TURN) are canonicalised once."""
        if "centre" not in self._kept:
            t, bound = cp.Variable(), cp.Parameter(nonneg=True)
            centred = [M << -t * np.eye(M.shape[0]) if sign < 0
                       else M >> t * np.eye(M.shape[0]) for M, sign in self.blocks.values()]
            problem = cp.Problem(cp.Maximize(t), centred + [objective <= bound, t <= 1])
            self._kept["centre"] = (problem, t, bound)
        problem, t, bound = self._kept["centre"]
        bound.value = best * (1 + backoff)
        conic.solve(problem, solver)
        return problem, t

    def margins(self) -> dict[str, float]:
        """λmax(M) for M < 0 blocks and −λmin(M) for M > 0 blocks: negative when satisfied."""
        out = {}
        for name, (M, sign) in self.blocks.items():
            value = np.asarray(M.value, dtype=float)
            eig = np.linalg.eigvalsh(sym(value))
            out[name] = float(eig[-1] if sign < 0 else -eig[0])
        return out


def solve_blocks(blocks: dict, variables: dict, solver: str) -> tuple[Outcome, dict]:
    """Minimise g = ``variables["g"]`` (γ²) subject to every block < 0: the outcome and the
    variables' values in their shapes (g a float), or no values if the solve was not
    optimal. A variable may be an expression (K̄ = K F̄ for a given K)."""
    prog = LmiProgram()
    for name, M in blocks.items():
        prog.negative(name, M)
    outcome = prog.solve(variables["g"], solver)
    if outcome.status != "optimal":
        return outcome, {}
    return outcome, variable_values(variables)


def variable_values(variables: dict) -> dict:
    """The solved values of ``variables`` (as :func:`solve_blocks` gives them)."""
    values = {k: np.asarray(x.value).reshape(x.shape) for k, x in variables.items()}
    values["g"] = float(values["g"])
    return values
