"""Frequency responses and system norms of a closed loop, each computed two ways.

- Maximum singular value σ̄(G(j2πf)) of w → output on a grid (Figs. 3.1, 6.1, 6.4).
- Entire-frequency H∞ norm: (a) a dense logarithmic sweep refined around the peak
  (:func:`refined_peak`); (b) python-control's ``linfnorm`` (SLICOT AB13DD, Hamiltonian
  bisection). Their relative difference is part of the certificate.
- Band-limited H∞ norm over [f1, f2] (the finite-frequency index of Theorem 3.5):
  (a) logarithmic sweep + refinement; (b) the largest σ̄ on a dense uniform grid, that and
  the sweep's peak checked against python-control's ``frequency_response`` (SLICOT TB05AD)
  at their frequencies (``python_control_rel_diff``).
- H2 norm: (a) controllability Gramian, ‖G‖2² = tr(C W Cᵀ), A W + W Aᵀ + Bw Bwᵀ = 0;
  (b) the frequency integral (1/π)∫₀^∞ ‖G(jω)‖F² dω, the trapezoid rule in ln ω with a
  step set by the poles' damping (:func:`squared_norm_integral`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from scipy.linalg import matrix_balance, solve_continuous_lyapunov

from suspctl.controllers.closed_loop import ClosedLoop

if TYPE_CHECKING:
    import control


BATCHED_STATES = 20
"""The most states for which :func:`band_two_ways` solves its uniform grid in batches:
the batched dense solve costs about n³ a frequency, SLICOT's Hessenberg form (one call a
frequency, through Python) about the same at any size up to 40; 40 000 frequencies took
0.12 / 0.26 s at 8 states, 0.27 / 0.29 s at 20, 1.17 / 0.35 s at 36 (the Padé loop of a
delayed actuator)."""

RESPONSE_CHUNK = 1024
"""Frequencies solved at once by :func:`response`: the H2 integral's 50 000 would need
arrays of 50 000 n×n complex matrices (157 MB at n = 14), whose allocation costs more than
the solves; each frequency's solve is the same in a chunk as in one batch."""


def response(cl: ClosedLoop, output: str, f_hz: np.ndarray) -> np.ndarray:
    """G(j2πf) of w → output, shape (F, n_out, n_w)."""
    return state_space_response(cl.A, cl.Bw, cl.C[output], cl.F[output], f_hz)


def state_space_response(A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray,
                         f_hz: np.ndarray) -> np.ndarray:
    """C (j2πf I − A)⁻¹ B + D, shape (F, n_out, n_in)."""
    n = A.shape[0]
    f_hz = np.asarray(f_hz, dtype=float)
    G = np.empty((f_hz.size, C.shape[0], B.shape[1]), dtype=complex)
    for i in range(0, f_hz.size, RESPONSE_CHUNK):
        s = 2j * np.pi * f_hz[i:i + RESPONSE_CHUNK]
        X = np.linalg.solve(s[:, None, None] * np.eye(n) - A,
                            np.broadcast_to(B, (s.size,) + B.shape))
        G[i:i + RESPONSE_CHUNK] = C @ X + D
    return G


def sigma_max(cl: ClosedLoop, output: str, f_hz: np.ndarray) -> np.ndarray:
    return sigma_of(response(cl, output, f_hz))


def sigma_of(G: np.ndarray) -> np.ndarray:
    """σ̄ of each G (F, n_out, n_w)."""
    if G.shape[1] == 1 or G.shape[2] == 1:
        return np.linalg.norm(G.reshape(G.shape[0], -1), axis=1)
    return np.linalg.svd(G, compute_uv=False)[:, 0]


ZOOM_POINTS = 17
"""Points a bracket of :func:`refined_peak` is sampled at each round: it narrows to the
two sample intervals about its highest, an eighth of itself."""


def refined_peak(sigma: Callable[[np.ndarray], np.ndarray], f: np.ndarray,
                 rtol: float = 1e-9) -> tuple[float, float]:
    """The largest value of ``sigma`` (a function of an increasing array of points, σ̄
    at frequencies or a gain at angles) on the increasing grid f, refined around its three
    highest grid points: each bracket [f_{i−1}, f_{i+1}] is sampled at :data:`ZOOM_POINTS`
    points and narrowed to the neighbours of its highest, the three in one call of
    ``sigma`` a round, until each is narrower than ``rtol`` of where it lies: (peak, point).
    (SciPy's bounded scalar search took one call a point, some 30 a bracket: three
    quarters of a norm's time went to calling.)"""
    s = sigma(f)
    best_i = int(np.argmax(s))
    best, best_f = float(s[best_i]), float(f[best_i])
    top = np.argsort(s)[-3:]
    lo, hi = f[np.maximum(top - 1, 0)], f[np.minimum(top + 1, f.size - 1)]
    rows = np.arange(top.size)
    while np.any(hi - lo > rtol * np.abs(hi)):
        x = np.linspace(lo, hi, ZOOM_POINTS, axis=1)
        order = np.argsort(x, axis=None)  # increasing, as python-control's response sorts
        v = np.empty(x.size)
        v[order] = sigma(x.ravel()[order])
        v = v.reshape(x.shape)
        j = np.argmax(v, axis=1)
        k = int(np.argmax(v[rows, j]))
        if v[k, j[k]] > best:
            best, best_f = float(v[k, j[k]]), float(x[k, j[k]])
        lo = x[rows, np.maximum(j - 1, 0)]
        hi = x[rows, np.minimum(j + 1, ZOOM_POINTS - 1)]
    return best, best_f


def balanced(system: control.StateSpace) -> control.StateSpace:
    """The same system with A balanced by a diagonal similarity (scipy's matrix_balance,
    LAPACK gebal): the norm is unchanged and SLICOT's iteration is spared the state scales
    of a loop with gains of 1e10 (the printed design of Sect. 7.2)."""
    import control  # on first use: python-control (and scipy.signal) take 0.7 s to import

    _, (scale, _) = matrix_balance(system.A, permute=False, separate=True)
    return control.ss(system.A * (1 / scale)[:, None] * scale[None, :],
                      system.B / scale[:, None], system.C * scale[None, :], system.D)


def fastest_pole_hz(A: np.ndarray) -> float:
    """The largest |λ| of A, in Hz: where a frequency sweep must reach past."""
    return float(np.max(np.abs(np.linalg.eigvals(A)), initial=0.0)) / (2 * np.pi)


def _ss(cl: ClosedLoop, output: str) -> control.StateSpace:
    import control

    return control.ss(cl.A, cl.Bw, cl.C[output], cl.F[output])


def hinf_two_ways(sigma: Callable[[np.ndarray], np.ndarray], system: control.StateSpace,
                  f_range: tuple[float, float], n: int, second: str = "slicot") -> dict:
    """The entire-frequency H∞ norm of one loop two ways: ``sigma`` (σ̄ at frequencies in Hz)
    swept densely and refined, and ``system``'s norm by python-control's ``linfnorm``
    (SLICOT AB13DD), reported as ``second``."""
    f_top = max(f_range[1], 1e3, 10 * fastest_pole_hz(system.A))
    sweep, f_sweep = refined_peak(sigma, np.geomspace(min(f_range[0], 1e-3), f_top, 4 * n))
    import control

    peak, w_peak = control.linfnorm(balanced(system))
    return {"sweep": sweep, "sweep_f_hz": f_sweep, second: float(peak),
            f"{second}_f_hz": float(w_peak) / (2 * np.pi), "rel_diff": _rel(sweep, float(peak))}


def band_two_ways(sigma: Callable[[np.ndarray], np.ndarray], system: control.StateSpace,
                  band: tuple[float, float], n: int, second: str = "uniform_grid") -> dict:
    """The H∞ norm over f1 ≤ f ≤ f2 two ways: ``sigma`` swept and refined, and the
    largest σ̄ of ``system`` on a dense uniform grid of 20 n points, reported as ``second``,
    solved in batches up to BATCHED_STATES states and by python-control's frequency
    response (SLICOT TB05AD) beyond; ``system``'s σ̄ at the grid's peak and at the sweep's
    by both is checked: ``python_control_rel_diff``, the larger relative difference.
    (python-control on every grid, one SLICOT call a frequency, took 0.2–0.3 s a loop: of
    the order of 30 s in a reproduce-all, for its 134 band norms.)"""
    sweep, f_sweep = refined_peak(sigma, np.geomspace(band[0], band[1], n))
    f = np.linspace(band[0], band[1], 20 * n)
    A, B, C, D = (np.asarray(M, dtype=float) for M in (system.A, system.B, system.C, system.D))
    grid = (sigma_of(state_space_response(A, B, C, D, f)) if A.shape[0] <= BATCHED_STATES
            else _python_control_sigma(system, f))
    f_grid = float(f[np.argmax(grid)])
    at = np.sort([f_grid, f_sweep])
    ours = sigma_of(state_space_response(A, B, C, D, at))
    theirs = _python_control_sigma(system, at)
    return {"sweep": sweep, "sweep_f_hz": f_sweep, second: float(np.max(grid)),
            f"{second}_f_hz": f_grid, "rel_diff": _rel(sweep, float(np.max(grid))),
            "python_control_rel_diff": float(max(_rel(a, b) for a, b in zip(ours, theirs)))}


def _python_control_sigma(system: control.StateSpace, f_hz: np.ndarray) -> np.ndarray:
    """σ̄ of ``system`` at the increasing frequencies ``f_hz`` by python-control's frequency
    response (SLICOT TB05AD), which sorts the frequencies it is given."""
    G = system.frequency_response(2 * np.pi * f_hz, squeeze=False).complex
    return sigma_of(np.moveaxis(G, -1, 0))


def hinf_norm(cl: ClosedLoop, output: str, f_range: tuple[float, float], n: int) -> dict:
    """Entire-frequency H∞ norm of w → output, two ways (see module docstring); the loop
    must be stable (the norm of an unstable loop is infinite)."""
    if np.max(cl.poles().real) >= 0:
        raise ValueError("the closed loop is not Hurwitz: its H∞ norm is infinite")
    return hinf_two_ways(lambda f: sigma_max(cl, output, f), _ss(cl, output), f_range, n)


def band_norm(cl: ClosedLoop, output: str, band: tuple[float, float], n: int) -> dict:
    """H∞ norm of w → output restricted to f1 ≤ f ≤ f2, two ways."""
    return band_two_ways(lambda f: sigma_max(cl, output, f), _ss(cl, output), band, n)


def h2_norm(cl: ClosedLoop, output: str) -> dict:
    """H2 norm of w → output, two ways; infinite when w feeds the output directly."""
    if np.any(cl.F[output]):
        return {"gramian": float("inf"), "frequency_integral": float("inf"), "rel_diff": 0.0}
    C = cl.C[output]
    W = solve_continuous_lyapunov(cl.A, -cl.Bw @ cl.Bw.T)
    gram = float(np.sqrt(max(np.trace(C @ W @ C.T), 0.0)))
    integral = float(np.sqrt(max(squared_norm_integral(cl.A, cl.Bw, C), 0.0)))
    return {"gramian": gram, "frequency_integral": integral, "rel_diff": _rel(gram, integral)}


STEPS_PER_STRIP = 4
"""Steps of ln ω in the distance of the integrand's nearest singularity from the real
axis: the trapezoid rule's error falls as exp(−2π·STEPS_PER_STRIP), about 1e-11."""
DECADES_PAST_POLES = 8
"""How far below the slowest pole and above the fastest the quadrature runs (decades);
the rest is the tails' leading terms."""
MAX_QUADRATURE_POINTS = 200_000
"""A loop whose poles are all but undamped gets a coarser step, not unbounded memory (its
``rel_diff`` against the Gramian says what that cost)."""


def squared_norm_integral(A: np.ndarray, B: np.ndarray, C: np.ndarray) -> float:
    """‖G‖2² = (1/π)∫₀^∞ ‖G(jω)‖F² dω of the stable, strictly proper G = C(sI − A)⁻¹B,
    by the trapezoid rule in u = ln ω, ∫ ‖G(je^u)‖F² e^u du, which converges exponentially
    for an integrand analytic in a strip about the real axis: a pole λ of G puts
    singularities at u = ln(±jλ), arg(−jλ) ∈ (0, π) away from it (asin ζ for a mode of
    damping ζ), and the step is a :data:`STEPS_PER_STRIP`-th of the least. Below ω_lo and
    above ω_hi, :data:`DECADES_PAST_POLES` from the poles, the integrand is ‖G(0)‖F² and
    ‖CB‖F²/ω² to O(ω²) and O(ω⁻⁴), which add ‖G(0)‖F² ω_lo and ‖CB‖F²/ω_hi. (A geometric
    grid of 50 000 frequencies under numpy's trapezoid, which takes the grid as linear in
    ω, agreed with the Gramian to 3e-5 at 20 times the cost; this agrees to 1e-11.)"""
    poles = np.linalg.eigvals(A)
    angle = np.angle(-1j * poles)
    strip = float(np.min(np.minimum(angle, np.pi - angle)))
    magnitude = np.abs(poles)
    lo = np.log(magnitude.min()) - DECADES_PAST_POLES * np.log(10)
    hi = np.log(magnitude.max()) + DECADES_PAST_POLES * np.log(10)
    points = min(int(np.ceil((hi - lo) * STEPS_PER_STRIP / strip)) + 1, MAX_QUADRATURE_POINTS)
    u, step = np.linspace(lo, hi, points, retstep=True)
    w = np.exp(u)
    G = state_space_response(A, B, C, np.zeros((C.shape[0], B.shape[1])), w / (2 * np.pi))
    g = np.sum(np.abs(G) ** 2, axis=(1, 2)) * w
    body = step * (np.sum(g) - (g[0] + g[-1]) / 2)
    tails = np.sum(np.abs(C @ np.linalg.solve(A, B)) ** 2) * w[0] + np.sum((C @ B) ** 2) / w[-1]
    return float((body + tails) / np.pi)


def _rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(a), abs(b), 1e-300)
