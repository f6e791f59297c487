"""A posteriori checks of a loop closed through an actuator input delay, Sect. 6.1:

    ż = A z + B u(t − d) + Bw w,   u = K z,   s = C z + D u(t − d) + F w   for every signal s,

(z = [x; η] with the controller's state, so a static gain is (6.2)). Independent of any
LMI, each quantity computed two ways:

- Stability: the rightmost roots of det(sI − A − BK e^{−sd}) = 0, (a) as eigenvalues of
  the Chebyshev collocation of the delay equation's infinitesimal generator on [−d, 0]
  (Breda, Maset and Vermiglio, 2005), each polished by Newton's method on the
  characteristic equation (s ← s − 1/tr(T(s)⁻¹T′(s)), T(s) = sI − A − BK e^{−sd}, with
  its relative residual σmin(T(s))); (b) as poles of the rational loop in which e^{−sd} is a
  cascade of [2/2] Padé sections of delay d/N each. The rightmost roots must agree.
- Frequency response G(jω) = (C + D K e^{−jωd})(jωI − A − BK e^{−jωd})⁻¹Bw + F and its
  largest singular value; the entire-frequency H∞ norm (a) by a dense logarithmic sweep of
  the exact G refined around the peaks, (b) python-control's
  ``linfnorm`` of the Padé loop; the band norm over [f1, f2] (a) by the same sweep,
  (b) the Padé loop on a dense uniform grid.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from suspctl.controllers.linear import LinearController
from suspctl.evaluation.frequency import band_two_ways, hinf_two_ways
from suspctl.vehicles.linear_plant import LinearPlant

if TYPE_CHECKING:
    import control

PADE_SECTIONS = 16
"""N: [2/2] sections of the Padé cascade (phase error < 1e-6 rad below f = N/(10 d))."""
NODES = 24
"""Chebyshev collocation nodes on [−d, 0]."""


@dataclass(frozen=True)
class DelayedLoop:
    A: np.ndarray
    B: np.ndarray
    K: np.ndarray
    Bw: np.ndarray
    C: dict[str, np.ndarray]
    D: dict[str, np.ndarray]
    F: dict[str, np.ndarray]
    delay: float
    performance: str

    @property
    def A1(self) -> np.ndarray:
        """The delayed term of ż = A z + A1 z(t − d)."""
        return self.B @ self.K


def delayed_loop(plant: LinearPlant, k: LinearController, delay: float) -> DelayedLoop:
    """The plant closed by ``k`` through the delay: u = Cc η + Dc Cy x reaches it d late."""
    n_eta = k.Ac.shape[0]
    A = np.block([[plant.A, np.zeros((plant.n_states, n_eta))], [k.Bc @ k.Cy, k.Ac]])
    B = np.vstack([plant.B, np.zeros((n_eta, plant.n_inputs))])
    Bw = np.vstack([plant.Bw, np.zeros((n_eta, plant.Bw.shape[1]))])
    K = np.hstack([k.Dc @ k.Cy, k.Cc])
    C = {o.signal.name: np.hstack([o.C, np.zeros((o.C.shape[0], n_eta))]) for o in plant.outputs}
    D = {o.signal.name: o.D for o in plant.outputs}
    F = {o.signal.name: o.F for o in plant.outputs}
    return DelayedLoop(A, B, K, Bw, C, D, F, delay, plant.performance)


# -- stability -----------------------------------------------------------------------------
def _chebyshev(N: int) -> tuple[np.ndarray, np.ndarray]:
    """Nodes t_i = cos(iπ/N) on [−1, 1] and the differentiation matrix (Trefethen)."""
    t = np.cos(np.pi * np.arange(N + 1) / N)
    c = np.r_[2.0, np.ones(N - 1), 2.0] * (-1.0) ** np.arange(N + 1)
    dt = t[:, None] - t[None, :]
    Dm = np.outer(c, 1 / c) / (dt + np.eye(N + 1))
    return t, Dm - np.diag(Dm.sum(axis=1))


def spectral_roots(loop: DelayedLoop, nodes: int = NODES) -> np.ndarray:
    """Eigenvalues of the collocated generator, rightmost first: the state is z on the
    nodes θ_i = d(t_i − 1)/2; row 0 is ż(0) = A z(0) + A1 z(−d), rows 1…N are d/dθ."""
    n = loop.A.shape[0]
    _, Dm = _chebyshev(nodes)
    G = np.kron(2 / loop.delay * Dm, np.eye(n))
    G[:n] = 0.0
    G[:n, :n] = loop.A
    G[:n, -n:] = loop.A1
    lam = np.linalg.eigvals(G)
    return lam[np.argsort(-lam.real)]


def _T(loop: DelayedLoop, s: complex) -> np.ndarray:
    return s * np.eye(loop.A.shape[0]) - loop.A - loop.A1 * np.exp(-s * loop.delay)


def newton_root(loop: DelayedLoop, s: complex, steps: int = 30) -> tuple[complex, float]:
    """A root of det T(s) = 0 from ``s``, and the residual σmin(T(s)) there relative to
    max(|s|, ‖A‖, ‖BK‖, 1)."""
    n = loop.A.shape[0]
    for _ in range(steps):
        dT = np.eye(n) + loop.delay * loop.A1 * np.exp(-s * loop.delay)
        try:
            step = 1 / np.trace(np.linalg.solve(_T(loop, s), dT))
        except np.linalg.LinAlgError:  # T(s) exactly singular: s is a root
            break
        s = s - step
        if abs(step) <= 1e-14 * max(abs(s), 1.0):
            break
    scale = max(abs(s), np.linalg.norm(loop.A, 2), np.linalg.norm(loop.A1, 2), 1.0)
    return complex(s), float(np.linalg.svd(_T(loop, s), compute_uv=False)[-1] / scale)


def _pade_section(tau: float) -> tuple[np.ndarray, ...]:
    """e^{−sτ} ≈ (1 − sτ/2 + s²τ²/12)/(1 + sτ/2 + s²τ²/12) = 1 − 2a1 s/(s² + a1 s + a0),
    a1 = 6/τ, a0 = 12/τ², in a balanced companion form (first state scaled by √a0)."""
    a1, w = 6 / tau, np.sqrt(12) / tau
    Ap = np.array([[0.0, w], [-w, -a1]])
    return Ap, np.array([[0.0], [1.0]]), np.array([[0.0, -2 * a1]]), np.eye(1)


def pade_delay(delay: float, m: int, sections: int = PADE_SECTIONS) -> control.StateSpace:
    """e^{−sd} on each of m channels as N [2/2] sections of delay d/N in series."""
    import control  # on first use (module doc of evaluation/frequency.py)

    one = control.ss(*_pade_section(delay / sections))
    chain = one
    for _ in range(sections - 1):
        chain = control.series(chain, one)
    return control.append(*([chain] * m)) if m > 1 else chain


def pade_loop(loop: DelayedLoop, output: str, sections: int = PADE_SECTIONS) -> control.StateSpace:
    """The rational loop w → output with the delay replaced by the Padé cascade."""
    import control  # on first use (module doc of evaluation/frequency.py)

    m = loop.B.shape[1]
    P = pade_delay(loop.delay, m, sections)
    Ap, Bp, Cp, Dp = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (P.A, P.B, P.C, P.D))
    BK = Bp @ loop.K
    A = np.block([[loop.A + loop.B @ Dp @ loop.K, loop.B @ Cp], [BK, Ap]])
    Bw = np.vstack([loop.Bw, np.zeros((Ap.shape[0], loop.Bw.shape[1]))])
    D = loop.D[output]
    C = np.hstack([loop.C[output] + D @ Dp @ loop.K, D @ Cp])
    return control.ss(A, Bw, C, loop.F[output])


def stability(loop: DelayedLoop, nodes: int = NODES, sections: int = PADE_SECTIONS,
              count: int = 4) -> dict:
    """The ``count`` rightmost roots by both methods, the spectral ones Newton-polished."""
    spectral = spectral_roots(loop, nodes)
    polished = [newton_root(loop, s) for s in spectral[:count]]
    pade = np.linalg.eigvals(pade_loop(loop, loop.performance, sections).A)
    pade = pade[np.argsort(-pade.real)][:count]
    roots = np.array([r for r, _ in polished])
    rightmost = roots[np.argmax(roots.real)]
    pade_rightmost = pade[np.argmax(pade.real)]
    return {
        "delay": loop.delay, "nodes": nodes, "pade_sections": sections,
        "spectral_real": spectral[:count].real, "spectral_imag": spectral[:count].imag,
        "newton_real": roots.real, "newton_imag": roots.imag,
        "newton_residual": max(r for _, r in polished),
        "pade_real": pade.real, "pade_imag": pade.imag,
        "max_real_part": float(rightmost.real),
        "pade_max_real_part": float(pade_rightmost.real),
        "rightmost_abs_diff": float(abs(abs(rightmost.imag) - abs(pade_rightmost.imag))
                                    + abs(rightmost.real - pade_rightmost.real)),
        "stable": bool(rightmost.real < 0 and pade_rightmost.real < 0),
    }


# -- frequency response and norms ---------------------------------------------------------
def response(loop: DelayedLoop, output: str, f_hz: np.ndarray) -> np.ndarray:
    """G(j2πf) of w → output with the delay, shape (F, n_out, n_w)."""
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    delay = np.exp(-s * loop.delay)[:, None, None]
    n = loop.A.shape[0]
    T = s[:, None, None] * np.eye(n) - loop.A - delay * loop.A1
    X = np.linalg.solve(T, np.broadcast_to(loop.Bw, (s.size,) + loop.Bw.shape))
    return (loop.C[output] + delay * (loop.D[output] @ loop.K)) @ X + loop.F[output]


def sigma_max(loop: DelayedLoop, output: str, f_hz: np.ndarray) -> np.ndarray:
    return np.linalg.svd(response(loop, output, f_hz), compute_uv=False)[:, 0]


def hinf_norm(loop: DelayedLoop, output: str, f_range: tuple[float, float], n: int) -> dict:
    """Entire-frequency H∞ norm of w → output with the delay, two ways: the exact G swept,
    SLICOT on the Padé loop."""
    return hinf_two_ways(lambda f: sigma_max(loop, output, f), pade_loop(loop, output),
                         f_range, n, second="pade_slicot")


def band_norm(loop: DelayedLoop, output: str, band: tuple[float, float], n: int) -> dict:
    """H∞ norm of w → output with the delay over f1 ≤ f ≤ f2, two ways: the exact G swept,
    the Padé loop on a dense uniform grid."""
    return band_two_ways(lambda f: sigma_max(loop, output, f), pade_loop(loop, output), band,
                         n, second="pade_uniform_grid")


def certify_delayed(loop: DelayedLoop, gamma: float | None, band_hz: tuple[float, float] | None,
                    n: int = 2000) -> dict:
    """The certificate of a delayed loop: stability both ways, the entire and band norms of
    w → z1 with the delay, and whether the norm the design guarantees (the band one when
    ``band_hz`` is given) respects γ."""
    cert = stability(loop)
    if not cert["stable"]:
        return cert
    cert["hinf"] = hinf_norm(loop, loop.performance, (1e-3, 1e3), n)
    if band_hz is not None:
        cert["band_hinf"] = {"band_hz": list(band_hz),
                             **band_norm(loop, loop.performance, band_hz, n)}
    if gamma is not None:
        achieved = (cert["band_hinf"] if band_hz is not None else cert["hinf"])["sweep"]
        cert["achieved_within_gamma"] = bool(achieved <= gamma * (1 + 1e-6))
    return cert
