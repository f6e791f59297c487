"""Linear closed loops by exact discretisation.

ż = A z + Bw w with w linear between samples (first-order hold) is exact at the samples:
with M = [[A, Bw, 0], [0, 0, I], [0, 0, 0]]·dt and expm(M) = [[Φ, Γ0, Γ1], …],
z_{k+1} = Φ z_k + Γ0 w_k + Γ1 (w_{k+1} − w_k)/dt. A piecewise-constant w (zero-order
hold, Γ1 = 0) is the special case used for sample-and-hold inputs. Batches: A and Bw may
carry leading batch dimensions, w too; they broadcast.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm

from suspctl.errors import SimulationDiverged


def discretize(A: np.ndarray, Bw: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Φ, Γ0, Γ1 (batched over leading dimensions of A and Bw)."""
    batch = np.broadcast_shapes(A.shape[:-2], Bw.shape[:-2])
    n, m = A.shape[-1], Bw.shape[-1]
    M = np.zeros(batch + (n + 2 * m, n + 2 * m))
    M[..., :n, :n] = A
    M[..., :n, n:n + m] = Bw
    M[..., n:n + m, n + m:] = np.eye(m)
    P = expm(M * dt)
    return P[..., :n, :n], P[..., :n, n:n + m], P[..., :n, n + m:] / dt


def simulate(A: np.ndarray, Bw: np.ndarray, w: np.ndarray, dt: float,
             z0: np.ndarray | None = None, bound: float = np.inf) -> np.ndarray:
    """States z (…, n, N) at the samples of w (…, m, N); stops with
    :class:`SimulationDiverged` when a state is non-finite or beyond ``bound``."""
    Phi, G0, G1 = discretize(A, Bw, dt)
    n, N = A.shape[-1], w.shape[-1]
    drive = np.einsum("...ij,...jk->...ik", G0, w[..., :-1]) + np.einsum(
        "...ij,...jk->...ik", G1, np.diff(w, axis=-1))
    batch = np.broadcast_shapes(Phi.shape[:-2], drive.shape[:-2])
    z = np.zeros(batch + (n, N))
    if z0 is not None:
        z[..., :, 0] = z0
    drive = np.broadcast_to(drive, batch + drive.shape[-2:])
    for k in range(N - 1):
        z[..., :, k + 1] = np.einsum("...ij,...j->...i", Phi, z[..., :, k]) + drive[..., :, k]
        if k % 256 == 0 or k == N - 2:
            _check(z[..., :, k + 1], bound, (k + 1) * dt)
    return z


def _check(z: np.ndarray, bound: float, t: float) -> None:
    if not np.all(np.isfinite(z)):
        raise SimulationDiverged(f"state became non-finite by t = {t:.4g} s")
    peak = np.max(np.abs(z))
    if peak > bound:
        raise SimulationDiverged(
            f"state magnitude {peak:.3g} exceeded the bound {bound:.3g} by t = {t:.4g} s "
            "(simulation.divergence_bound)")


def simulate_held(A: np.ndarray, B: np.ndarray, Bw: np.ndarray, K: np.ndarray, w: np.ndarray,
                  dt: float, delay_steps: int = 0, hold_steps: int = 1,
                  x0: np.ndarray | None = None, bound: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """ẋ = A x + B u + Bw w with u = K x held over each step, taken from a delayed or
    sampled state: over [t_k, t_k+1), u_k = K x(t_j), j = p·⌊(k − m)/p⌋ for a delay of
    m steps (Sect. 6.1, d = m·dt) or a sampling period of p steps (Sect. 6.2, h = p·dt,
    zero-order hold), u = 0 before the first sample (the zero initial function). Exact at
    the samples for the sampled loop; for the delayed continuous loop u(t) = K x(t − d) the
    input is held over each step (first order in dt). Returns the states (n, N) and the
    applied inputs (m_u, N)."""
    n, m_u, N = A.shape[0], B.shape[1], w.shape[-1]
    Phi, G0, G1 = discretize(A, np.hstack([B, Bw]), dt)
    Gu = G0[:, :m_u]
    drive = G0[:, m_u:] @ w[:, :-1] + G1[:, m_u:] @ np.diff(w, axis=-1)
    x = np.zeros((n, N))
    u = np.zeros((m_u, N))
    if x0 is not None:
        x[:, 0] = x0
    for k in range(N):
        j = k - delay_steps
        if j >= 0:
            u[:, k] = K @ x[:, hold_steps * (j // hold_steps)]
        if k == N - 1:
            break
        x[:, k + 1] = Phi @ x[:, k] + Gu @ u[:, k] + drive[:, k]
        if k % 256 == 0 or k == N - 2:
            _check(x[:, k + 1], bound, (k + 1) * dt)
    return x, u
