"""Every conic solve through suspctl.conic: Clarabel's result does not depend on the size
of the thread pool the machine would give it."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np

from conftest import REPO


def _solution() -> np.ndarray:
    """Maximise t with nI + Σ xᵢFᵢ − tI ⪰ 0 on six PSD cones of the orders of Sect. 3.2's
    Σ1 centring problem, |xᵢ| ≤ 1: on its default pool Clarabel returns other last bits
    with 8 threads than with 1."""
    from suspctl import conic
    from suspctl.synthesis.lmi import lazy_cvxpy as cp

    rng = np.random.default_rng(0)
    x, t = cp.Variable(40), cp.Variable()
    blocks = []
    for n in (25, 36, 16, 9, 9, 8):
        F = rng.normal(size=(40, n, n))
        F = (F + F.transpose(0, 2, 1)) / 2
        M = n * np.eye(n) + cp.reshape(F.reshape(40, n * n).T @ x, (n, n), order="C")
        blocks.append((M + M.T) / 2 - t * np.eye(n) >> 0)
    problem = cp.Problem(cp.Maximize(t), blocks + [cp.abs(x) <= 1])
    conic.solve(problem, "CLARABEL")
    return np.append(x.value, t.value)


def test_a_solve_is_the_same_to_the_last_bit_whatever_pool_the_environment_asks_for():
    """Here (a pool of one, or as this process's environment says) and in a process whose
    environment asks for eight threads."""
    env = {**os.environ, "RAYON_NUM_THREADS": "8", "PYTHONPATH": str(REPO)}
    code = ("import sys; sys.path.insert(0, 'tests'); from test_conic import _solution; "
            "print(_solution().tobytes().hex())")
    there = subprocess.run([sys.executable, "-c", code], env=env, cwd=REPO,
                           capture_output=True, text=True, check=True).stdout.strip()
    here = _solution()
    assert here.tobytes().hex() == there
    assert here[-1] > 0 and np.all(np.abs(here[:-1]) <= 1 + 1e-6)
