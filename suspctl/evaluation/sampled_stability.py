"""The true sampled-data loop of Sect. 6.2, u(t) = K x(t_k) held over t_k ≤ t < t_{k+1}
(6.44), judged without the input-delay model (6.48) that the LMIs of Theorem 6.8 use.

Stability. Over one period h the plant is exactly discretised with the held force:
x_{k+1} = (Φ(h) + Γ(h) K) x_k, Φ(h) = e^{Ah}, Γ(h) = ∫₀ʰ e^{As} ds B; the periodic loop is
stable iff the spectral radius of Φ(h) + Γ(h)K is below 1. Theorem 6.8 claims more
(stability for every sampling sequence with t_{k+1} − t_k ≤ h), of which constant periods
s ≤ h are a necessary part: the largest spectral radius over s = h/M, 2h/M, …, h is
reported too.

L2 gain w → z1 (a sound lower bound). Restrict w to functions constant on the N
sub-intervals of length δ = h/N of every period (breakpoints at the sampling instants) and
lift: with v_k = [x_k; √δ w_{k,1}; …; √δ w_{k,N}] (so Σ|v_k|² over the w part is ‖w‖₂²),

    x_{k+1} = Ad x_k + Bd W_k,     ∫_{t_k}^{t_{k+1}} |z1|² dt = v_kᵀ M v_k  (exactly),

where z1 = C1 x + D1 K x_k and M = Σ_j S_jᵀ G S_j is assembled from the Gramian
G = ∫₀^δ e^{Fᵀs} Hᵀ H e^{Fs} ds of the augmented sub-interval dynamics ξ = [x; u; w],
ξ̇ = F ξ, z1 = H ξ (Van Loan's exponential), S_j mapping v_k to ξ at the start of
sub-interval j. On this input subspace the induced gain is the discrete H∞ norm
sup_θ λmax([T(θ); I]ᴴ M [T(θ); I])^½ with T(θ) = (e^{jθ} I − Ad)⁻¹ Bd, evaluated on a
θ-grid refined around its peaks. Every step keeps it a lower bound of the sampled loop's
L2 gain (a subspace of inputs, exact output energy, a grid of frequencies), so it may never
exceed a γ that Theorem 6.8 guarantees; it converges as δ → 0 (the value at 2δ is reported
as well, to show how far from converged it is).
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm

from suspctl.evaluation.frequency import refined_peak
from suspctl.vehicles.linear_plant import LinearPlant

SUBSTEP = 1e-3
"""The longest sub-interval δ (s) of the lifted L2-gain estimate."""
PERIODS = 20
"""M: how many constant periods s ∈ (0, h] the aperiodic stability check tries."""
N_THETA = 600
"""θ-grid of the lifted frequency response (geometric on (0, π], then refined)."""


def discretised(A: np.ndarray, B: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray]:
    """Φ(h) = e^{Ah} and Γ(h) = ∫₀ʰ e^{As} ds B (zero-order hold), from one exponential."""
    n, m = B.shape
    E = expm(np.block([[A, B], [np.zeros((m, n + m))]]) * h)
    return E[:n, :n], E[:n, n:]


def spectral_radius(plant: LinearPlant, K: np.ndarray, h: float) -> float:
    """ρ(Φ(h) + Γ(h) K): the sampled loop with period h is stable iff it is below 1."""
    Phi, Gamma = discretised(plant.A, plant.B, h)
    return float(np.max(np.abs(np.linalg.eigvals(Phi + Gamma @ K))))


def _lifted(plant: LinearPlant, K: np.ndarray, h: float, N: int):
    """(Ad, Bd, M) of the lifted loop with N sub-intervals (module doc)."""
    perf = plant.output(plant.performance)
    n, m_u, m_w = plant.n_states, plant.n_inputs, plant.Bw.shape[1]
    delta = h / N
    k = n + m_u + m_w
    F = np.zeros((k, k))
    F[:n, :n], F[:n, n:n + m_u], F[:n, n + m_u:] = plant.A, plant.B, plant.Bw
    H = np.hstack([perf.C, perf.D, perf.F])
    vl = expm(np.block([[-F.T, H.T @ H], [np.zeros((k, k)), F]]) * delta)
    step = vl[k:, k:]
    gram = step.T @ vl[:k, k:]
    dim = n + N * m_w
    X = np.eye(n, dim)
    U = K @ X
    M = np.zeros((dim, dim))
    for j in range(N):
        Wj = np.zeros((m_w, dim))
        Wj[:, n + j * m_w:n + (j + 1) * m_w] = np.eye(m_w) / np.sqrt(delta)
        S = np.vstack([X, U, Wj])
        M += S.T @ gram @ S
        X = step[:n] @ S
    return X[:, :n], X[:, n:], (M + M.T) / 2


def _gains(Ad, Bd, M, theta: np.ndarray) -> np.ndarray:
    """λmax([T; I]ᴴ M [T; I])^½ at each θ, T = (e^{jθ} I − Ad)⁻¹ Bd."""
    n = Ad.shape[0]
    z = np.exp(1j * np.asarray(theta, dtype=float))[:, None, None]
    T = np.linalg.solve(z * np.eye(n) - Ad, np.broadcast_to(Bd, (z.shape[0],) + Bd.shape))
    Mxx, Mxw, Mww = M[:n, :n], M[:n, n:], M[n:, n:]
    Th = np.conj(np.swapaxes(T, 1, 2))
    H = Mww + Th @ (Mxx @ T + Mxw) + Mxw.T @ T
    return np.sqrt(np.maximum(np.linalg.eigvalsh(H)[:, -1], 0.0))


def lifted_gain(plant: LinearPlant, K: np.ndarray, h: float) -> dict:
    """The lower bound of the sampled loop's L2 gain w → z1 (module doc), at δ ≤ SUBSTEP
    and at twice that δ; inf if the loop is unstable."""
    N = max(2, 2 * int(np.ceil(h / (2 * SUBSTEP))))
    out = {"substeps": N}
    for key, n_sub in (("lower_bound", N), ("lower_bound_coarse", N // 2)):
        Ad, Bd, M = _lifted(plant, K, h, n_sub)
        if np.max(np.abs(np.linalg.eigvals(Ad))) >= 1:
            return {**out, "lower_bound": float("inf"), "lower_bound_coarse": float("inf"),
                    "f_peak_hz": None}
        out[key], theta = refined_peak(lambda t: _gains(Ad, Bd, M, t),
                                      np.geomspace(1e-5, np.pi, N_THETA))
        if key == "lower_bound":
            out["f_peak_hz"] = theta / (2 * np.pi * h)
    return out


def sampled_certificate(plant: LinearPlant, K, h: float, gamma: float | None = None) -> dict:
    """Stability and the L2-gain lower bound of the sampled loop with period h; with a
    guaranteed γ, whether the lower bound respects it."""
    K = np.atleast_2d(np.asarray(K, dtype=float))
    radius = spectral_radius(plant, K, h)
    worst = max(spectral_radius(plant, K, h * i / PERIODS) for i in range(1, PERIODS + 1))
    cert = {"period": h, "spectral_radius": radius, "stable": bool(radius < 1),
            "spectral_radius_max_over_periods": worst,
            "stable_for_all_periods": bool(worst < 1)}
    if cert["stable"]:
        cert["l2_gain"] = lifted_gain(plant, K, h)
        if gamma is not None:
            cert["l2_gain_within_gamma"] = bool(cert["l2_gain"]["lower_bound"]
                                                <= gamma * (1 + 1e-6))
    return cert
