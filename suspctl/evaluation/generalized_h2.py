"""The H2 and generalised-H2 (energy-to-peak) norms of a closed loop from one Gramian, for
the multi-objective designs of Sect. 2.2.

With the controllability Gramian W of (A, Bw), A W + W Aᵀ + Bw Bwᵀ = 0 (A Hurwitz),

    ‖T‖2²  = tr(C W Cᵀ)          (the variance of z under unit white noise w)
    ‖T‖G²  = λmax(C W Cᵀ)        (sup over t and ‖w‖2 ≤ 1 of ‖z(t)‖, Rotea 1993)

for T = (A, Bw, C, 0). The LMIs (2.69), (2.78)–(2.80) bound the same quantities through
P̄ ≥ W. For a single-output T the two norms coincide; they are kept apart because they
bound different things: the mean-square body acceleration (γ1) and the peak of each
constrained signal per unit road energy (‖Tl‖G ≤ 1).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_continuous_lyapunov

from suspctl.controllers.closed_loop import ClosedLoop


def gramian(cl: ClosedLoop, disturbance_scale: float = 1.0) -> np.ndarray:
    """W of the closed loop driven by w·disturbance_scale (the road model's white-noise
    intensity, Sect. 2.2); raises ValueError when the loop is not Hurwitz."""
    if np.max(cl.poles().real) >= 0:
        raise ValueError("the closed loop is not Hurwitz: its Gramian does not exist")
    Bw = cl.Bw * disturbance_scale
    return solve_continuous_lyapunov(cl.A, -Bw @ Bw.T)


def _output_covariance(cl: ClosedLoop, output: str, W: np.ndarray) -> np.ndarray:
    if np.any(cl.F[output]):
        raise ValueError(f"w feeds {output} directly: its H2 norms are infinite")
    C = cl.C[output]
    return C @ W @ C.T


def h2_norm(cl: ClosedLoop, output: str, W: np.ndarray) -> float:
    """‖T_{w→output}‖2 = √tr(C W Cᵀ)."""
    return float(np.sqrt(max(np.trace(_output_covariance(cl, output, W)), 0.0)))


def generalized_h2_norm(cl: ClosedLoop, output: str, W: np.ndarray) -> float:
    """‖T_{w→output}‖G = √λmax(C W Cᵀ)."""
    return float(np.sqrt(max(np.linalg.eigvalsh(_output_covariance(cl, output, W))[-1], 0.0)))
