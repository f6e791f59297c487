"""An LMI program: named matrix inequalities over cvxpy variables, solved by a named
solver, with each inequality's margin evaluated after the solve.

Strict inequalities M < 0 are posed as M ⪯ −ε·I. An interior-point solver stops on the
boundary within its tolerance, so an optimum may violate a tight inequality by ~1e-8. The
solve therefore has two phases: (1) minimise γ²; (2) with γ² relaxed by a relative
backoff (1e-4 first: γ moves by 5e-5 relative; larger ones of BACKOFFS if needed),
maximise the common margin t of M ⪯ −t·I, which centres the solution strictly inside
every inequality. After the solve,
:meth:`margins` gives λmax of each M (negative: satisfied), the first part of every
design's certificate; infeasibility and solver failure are results (:class:`Outcome`).
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass, field

import cvxpy as cp
import numpy as np

EPS = 1e-9
BACKOFFS = (1e-4, 1e-3, 1e-2, 3e-2) + tuple(round(0.1 * 1.25**k, 4) for k in range(16))
"""Relative relaxations of γ² tried in turn for the centring phase: an optimum on several
cone boundaries at once (the finite-frequency and delay designs) may need more than the
first; the message then says which one was used (γ² within it of the optimum). The large
ones (0.1 to 2.8, ×1.25 apart) serve optima at infinity (the finite-frequency output feedback of Sect. 3.2, whose
variables grow without bound towards the infimum): phase 1 then stops inaccurate, below
what any strictly feasible point attains, and γ is what the centred point certifies."""
OPTIMAL_INACCURATE = cp.OPTIMAL_INACCURATE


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
    def __init__(self):
        self.constraints: list = []
        self.blocks: dict[str, tuple[cp.Expression, int]] = {}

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

    def solve(self, objective: cp.Variable, solver: str = "CLARABEL",
              backoffs: tuple[float, ...] = BACKOFFS) -> Outcome:
        """Minimise ``objective`` (a scalar variable, γ²), then centre (see module doc),
        with the backoffs in turn until the centring finds a strictly feasible point."""
        start = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # cvxpy's "may be inaccurate"
            try:
                first = cp.Problem(cp.Minimize(objective), self.constraints)
                first.solve(solver=solver)
                if first.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE):
                    status = ("infeasible" if first.status in (cp.INFEASIBLE,
                                                               cp.INFEASIBLE_INACCURATE)
                              else "solver_failed")
                    return Outcome(status, None, solver, time.perf_counter() - start,
                                   str(first.status))
                best = float(objective.value)
                for backoff in backoffs:
                    second, t = self._centre(objective, best, backoff, solver)
                    if second.status in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) and t.value > 0:
                        break
            except cp.error.SolverError as e:
                return Outcome("solver_failed", None, solver, time.perf_counter() - start,
                               str(e))
        elapsed = time.perf_counter() - start
        if second.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) or t.value <= 0:
            return Outcome("solver_failed", None, solver, elapsed,
                           f"no strictly feasible point within {backoffs[-1]:g} of the optimum "
                           f"({second.status})")
        notes = ["inaccurate"] if OPTIMAL_INACCURATE in (first.status, second.status) else []
        if backoff != backoffs[0]:
            notes.append(f"centred within a backoff of {backoff:g} of the optimal γ²")
        out = Outcome("optimal", float(objective.value), solver, elapsed, ", ".join(notes),
                      optimum=best)
        out.margins = self.margins()
        return out

    def _centre(self, objective, best: float, backoff: float, solver: str):
        """Maximise the common margin t with γ² ≤ best·(1 + backoff)."""
        t = cp.Variable()
        centred = [M << -t * np.eye(M.shape[0]) if sign < 0 else M >> t * np.eye(M.shape[0])
                   for M, sign in self.blocks.values()]
        problem = cp.Problem(cp.Maximize(t), centred + [objective <= best * (1 + backoff),
                                                        t <= 1])
        problem.solve(solver=solver)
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
    values = {k: np.asarray(x.value).reshape(x.shape) for k, x in variables.items()}
    values["g"] = float(values["g"])
    return outcome, values
