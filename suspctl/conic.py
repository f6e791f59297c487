"""Conic programs solved one way: every cvxpy solve of suspctl (the LMI designs of
Chapters 2–7, the power-balance bound of Chapter 8) goes through :func:`solve`, which
passes the solver's OPTIONS.

Clarabel runs on one thread, so that a design is the same on every machine. On its
default it splits its work over a pool of a thread per core, and the order of the
floating-point sums, hence the iterates, follows the pool's size: Sect. 3.2's Σ1, whose
optimum lies at infinity, moved in 178 of its golden quantities, by up to 1.6 %, on a pool
of 8 threads, and one centring solve of it gave four different results on pools of 1, 2, 4
and 8 even with the solve itself held to one thread (``max_threads``). The pool takes its
size from RAYON_NUM_THREADS when it first starts, which importing this module sets to 1,
before any solve. One thread is also the cheaper: that centring solve (PSD cones of order
25, 36, 16, 9, 9, 8) took 0.93–1.0 s of CPU on the default on the two-core machine and
0.53 s on one thread, in less wall time too.
"""

from __future__ import annotations

import os
from typing import Any

os.environ["RAYON_NUM_THREADS"] = "1"

OPTIONS: dict[str, dict[str, Any]] = {"CLARABEL": {"max_threads": 1}}
"""Solver settings by cvxpy solver name (none for the others)."""


def solve(problem, solver: str) -> None:
    """``problem.solve`` by ``solver`` with its OPTIONS; the status is the problem's."""
    problem.solve(solver=solver, **OPTIONS.get(solver, {}))
