"""The two-way norm computations of evaluation/frequency.py on loops that defeat a naive
one: a pole far above the suspension's (the H2 quadrature must reach past it) and state
scales of 1e10 (SLICOT is given the balanced realisation)."""

from __future__ import annotations

from types import SimpleNamespace

import control
import numpy as np
import pytest
from scipy.linalg import solve_continuous_lyapunov

import suspctl.evaluation.frequency as frequency
from suspctl.evaluation.frequency import balanced, fastest_pole_hz, hinf_two_ways


def sigma_of_system(system):
    def sigma(f_hz):
        G = system.frequency_response(2 * np.pi * np.asarray(f_hz), squeeze=False).complex
        return np.linalg.svd(np.moveaxis(G, -1, 0), compute_uv=False)[:, 0]
    return sigma


def ill_scaled() -> control.StateSpace:
    """A lightly damped 4.4 Hz mode seen through states scaled by 1e-5 and 1e5."""
    w, zeta = 2 * np.pi * 4.4, 0.02
    A = np.array([[0.0, 1.0], [-w**2, -2 * zeta * w]])
    T = np.diag([1e-5, 1e5])
    Ti = np.linalg.inv(T)
    return control.ss(Ti @ A @ T, Ti @ np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]) @ T,
                      [[0.0]])


def test_the_response_in_chunks_is_the_response_at_each_frequency():
    """evaluation.frequency.response solves RESPONSE_CHUNK frequencies at a time: over
    several chunks it is G(j2πf) = C (j2πf I − A)⁻¹ Bw + F at every f."""
    rng = np.random.default_rng(0)
    A = rng.normal(size=(5, 5)) - 5 * np.eye(5)
    Bw, C, F = rng.normal(size=(5, 2)), rng.normal(size=(3, 5)), rng.normal(size=(3, 2))
    cl = SimpleNamespace(A=A, Bw=Bw, C={"y": C}, F={"y": F})  # what response reads
    f = np.geomspace(1e-2, 1e3, 2 * frequency.RESPONSE_CHUNK + 7)
    G = frequency.response(cl, "y", f)
    assert G.shape == (f.size, 3, 2)
    for i in (0, frequency.RESPONSE_CHUNK - 1, frequency.RESPONSE_CHUNK, f.size - 1):
        expected = C @ np.linalg.solve(2j * np.pi * f[i] * np.eye(5) - A, Bw) + F
        np.testing.assert_allclose(G[i], expected, rtol=1e-12)


def test_balancing_keeps_the_frequency_response():
    system = ill_scaled()
    f = np.geomspace(0.1, 100, 50)
    a = sigma_of_system(system)(f)
    b = sigma_of_system(balanced(system))(f)
    np.testing.assert_allclose(b, a, rtol=1e-12)
    assert np.linalg.cond(balanced(system).A) < 1e-3 * np.linalg.cond(system.A)


def test_peak_two_ways_agree_on_an_ill_scaled_loop():
    system = ill_scaled()
    out = hinf_two_ways(sigma_of_system(system), system, (0.1, 100.0), 2000)
    exact = 1 / (2 * 0.02 * np.sqrt(1 - 0.02**2) * (2 * np.pi * 4.4) ** 2)
    assert out["sweep"] == pytest.approx(exact, rel=1e-7)
    assert out["rel_diff"] < 1e-6


@pytest.mark.parametrize("second", [0.5, 1.001], ids=["first_higher", "second_higher"])
def test_refined_peak_finds_the_higher_of_two_peaks_between_grid_points(second):
    """Peaks of heights 1 (at 3.3, narrow) and ``second`` (at 71.7, wide) between the
    points of a coarse grid: the higher one's value and point as SciPy's bounded search
    finds them, in a few batched calls of the function (not one a point)."""
    calls = []

    def g(x):
        calls.append(x.size)
        return 1 / (1 + ((x - 3.3) / 0.2) ** 2) + second / (1 + ((x - 71.7) / 2.0) ** 2)

    from scipy.optimize import minimize_scalar

    x0 = 3.3 if second < 1 else 71.7
    exact = minimize_scalar(lambda x: -g(np.array([x]))[0], bounds=(x0 - 0.1, x0 + 0.1),
                            method="bounded", options={"xatol": 1e-12})
    calls.clear()
    peak, at = frequency.refined_peak(g, np.geomspace(1.0, 100.0, 60))
    assert peak == pytest.approx(-exact.fun, rel=1e-14)
    assert at == pytest.approx(exact.x, rel=1e-6)
    assert len(calls) <= 12


def test_fastest_pole_in_hz():
    assert fastest_pole_hz(np.diag([-3.0, -2 * np.pi * 1e4])) == pytest.approx(1e4)


class _Loop:
    """The closed-loop fields h2_norm reads, of a state-space triple."""

    def __init__(self, A, B, C):
        self.A, self.Bw = np.asarray(A, dtype=float), np.asarray(B, dtype=float)
        self.C = {"y": np.asarray(C, dtype=float)}
        self.F = {"y": np.zeros((self.C["y"].shape[0], self.Bw.shape[1]))}


def _gramian_norm(loop: _Loop) -> float:
    W = solve_continuous_lyapunov(loop.A, -loop.Bw @ loop.Bw.T)
    return float(np.sqrt(np.trace(loop.C["y"] @ W @ loop.C["y"].T)))


def test_h2_quadrature_takes_the_tails_of_a_lag_past_its_pole():
    """A first-order lag at 1e6 rad/s, G(0) = 1: its |G|² is 1 below the quadrature's
    range and 1e12/ω² above it; either tail left out costs 1e-8 of the norm²."""
    loop = _Loop([[-1e6]], [[1e6]], [[1.0]])
    out = frequency.h2_norm(loop, "y")
    assert out["gramian"] == pytest.approx(np.sqrt(1e6 / 2), rel=1e-12)
    assert out["rel_diff"] < 1e-10


@pytest.mark.parametrize("zeta", [0.5, 0.02, 0.002])
def test_h2_quadrature_resolves_a_lightly_damped_mode(zeta):
    """Two modes, at 1.2 Hz and 11 Hz, the second of damping ζ, through two outputs: the
    step follows the least damping, so the integral agrees with the Gramian to 1e-10 at
    every ζ (a fixed step fit for ζ = 0.5 misses ζ = 0.002's resonance)."""
    A = np.zeros((4, 4))
    for k, (f, z) in enumerate([(1.2, 0.3), (11.0, zeta)]):
        w = 2 * np.pi * f
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[0, 1], [-w**2, -2 * z * w]]
    loop = _Loop(A, [[0.0], [1.0], [0.0], [3.0]], [[1.0, 0.2, 0.5, 0.0], [0.0, 0.0, 1.0, 0.1]])
    out = frequency.h2_norm(loop, "y")
    assert out["gramian"] == pytest.approx(_gramian_norm(loop), rel=1e-14)
    assert out["rel_diff"] < 1e-10


@pytest.mark.parametrize("modes", [1, 11], ids=["batched", "slicot_grid"])
def test_band_norm_grid_is_python_controls_grid_and_checked_against_it(modes):
    """Lightly damped modes about 4.4 Hz with feedthrough, two outputs, over 4–8 Hz (2
    states: the grid solved in batches; 22, beyond BATCHED_STATES: by python-control): the
    uniform grid's peak is python-control's on the same grid (its frequency too), and
    python_control_rel_diff is at rounding level; a grid that dropped D would not be."""
    A = np.zeros((2 * modes, 2 * modes))
    for k in range(modes):
        w, zeta = 2 * np.pi * (4.4 + 0.05 * k), 0.02
        A[2 * k:2 * k + 2, 2 * k:2 * k + 2] = [[0.0, 1.0], [-w**2, -2 * zeta * w]]
    B = np.tile([[0.0], [1.0]], (modes, 1)) / modes
    C = np.vstack([np.tile([1.0, 0.0], modes), np.tile([0.0, 1.0], modes)])
    assert (2 * modes <= frequency.BATCHED_STATES) == (modes == 1)
    system = control.ss(A, B, C, [[0.0], [0.3]])
    out = frequency.band_two_ways(sigma_of_system(system), system, (4.0, 8.0), 200)
    f = np.linspace(4.0, 8.0, 20 * 200)
    theirs = sigma_of_system(system)(f)
    assert out["uniform_grid"] == pytest.approx(np.max(theirs), rel=1e-12)
    assert out["uniform_grid_f_hz"] == f[np.argmax(theirs)]
    assert out["python_control_rel_diff"] < 1e-12 and out["rel_diff"] < 1e-6
    no_feedthrough = control.ss(system.A, system.B, system.C, np.zeros((2, 1)))
    wrong = frequency.band_two_ways(sigma_of_system(system), no_feedthrough, (4.0, 8.0), 200)
    assert wrong["rel_diff"] > 1e-3
