"""The quarter-car bench laws of Sects. 4.1 and 5.2 against their equations: sig(), the
terminal sliding surface (4.11)–(4.13), the switching filter (4.20)–(4.21) and the sign
estimate (4.32), the two PD structures, the robust terms δ1, δ2 (Figs. 5.8–5.9), and the
constrained ARC (5.29)–(5.37) with its reference (5.52)."""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction

import numpy as np
import pytest

from suspctl.actuators.saturated import Saturated
from suspctl.controllers.linear import LinearController
from suspctl.controllers.nonlinear.constrained_arc import ConstrainedArc, bench_reference
from suspctl.controllers.nonlinear.pd_bench import CancellingPd, PlainPd
from suspctl.controllers.nonlinear.projection import Projection
from suspctl.controllers.nonlinear.saturating_robust import delta1, delta2, delta2_bound
from suspctl.controllers.nonlinear.bench import bench_suspension, model_parameters
from suspctl.controllers.nonlinear.terminal_sliding_mode import TerminalSlidingMode, sig
from suspctl.roads.profile import time_grid
from suspctl.roads.raised_cosine import RaisedCosineSpec
from suspctl.roads.sine import SineSpec
from suspctl.simulation.nonlinear import simulate
from suspctl.vehicles.corners import SineForce
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear

BENCH = QuarterCarNonlinear(ms=2.45, mu=1.0, ks1=900.0, kn1=10.0, kf=2500.0, bf=5.0, be=8.0,
                            bc=7.0, g=9.81)
"""Table 4.1 (bf = 5 Ns/m, docs/scenarios.md Sect. 4.1)."""
MISMATCHED = replace(BENCH, ks1=800.0, be=6.0, bc=6.0)
PASSIVE = LinearController.static(np.zeros((1, 4)))
K11, L11, L12, M1 = 100.0, 0.01, 0.02, 1.6
K21, K22, L21, L22 = 150.0, 100.0, 0.01, 0.02
STATE = np.array([0.01, -0.02, 0.004, 0.01])
"""zs, żs, zu, żu: stroke 6 mm, stroke velocity −0.03 m/s (compression)."""
PHI = -(900 * 0.006 + 10 * 0.006**3 + 7 * (-0.03))
"""φ = −Fs − Fd at STATE, by hand from (4.2)–(4.3)."""


def tsm(model=BENCH, ms0=2.45, **changes) -> TerminalSlidingMode:
    p = dict(c1=6.0, c2=5.0, alpha1=9 / 23, alpha2=9 / 16, Tf=0.1, eta=10.0, tau0=1e-3)
    return TerminalSlidingMode(model=model, ms0=ms0, **{**p, **changes})


def arc(robust="saturating", x0=np.zeros(4), settling_time=1.0, **changes) -> ConstrainedArc:
    law = ConstrainedArc(model=BENCH, reference=bench_reference(x0, settling_time), rate=100.0,
                         initial_estimate=2.0,
                         projection=Projection(np.array([2.0]), np.array([3.0])),
                         k11=K11, L11=L11, L12=L12, M1=M1, k21=K21, k22=K22, L21=L21, L22=L22,
                         robust=robust)
    return replace(law, **changes)


def sine_road(duration, dt):
    return SineSpec(type="sine", amplitude=0.002, frequency=3.0, duration=duration).profile(
        time_grid(duration, dt), np.zeros(1))


def bump_road(duration, dt, height):
    return RaisedCosineSpec(type="raised_cosine", height=height, omega=8 * np.pi, start=0.1,
                            end=0.35, duration=duration).profile(time_grid(duration, dt),
                                                                 np.zeros(1))


def rms(v):
    return float(np.sqrt(np.mean(np.square(v))))


# -- sig and the surface (4.11)–(4.16) ---------------------------------------------------------

def test_sig_is_signed_power():
    np.testing.assert_allclose(sig([-8.0, 4.0, 0.0, -0.25, 2.0], 0.5),
                               [-np.sqrt(8), 2.0, 0.0, -0.5, np.sqrt(2)])
    assert sig(-8.0, 1 / 3) == pytest.approx(-2.0)
    assert sig(-3.0, 1.0) == -3.0


def test_book_exponents_satisfy_4_12():
    """(4.12): α2 = α, α1 = α/(2 − α), α ∈ (0, 1); equivalently α2 = 2α1/(1 + α1) (4.16)."""
    a1, a2 = Fraction(9, 23), Fraction(9, 16)
    assert 0 < a2 < 1
    assert a2 / (2 - a2) == a1
    assert 2 * a1 / (1 + a1) == a2


def _reduced_rk4(law, x, h):
    """One RK4 step of the sliding dynamics (4.13): ẋ1 = x2, ẋ2 = −c2·sig(x2)^α2 −
    c1·sig(x1)^α1 (s = 0 in (4.11)); x (2,) or (2, N)."""
    def f(y):
        return np.array([y[1], -law.reaching(y)])
    k1 = f(x)
    k2 = f(x + h / 2 * k1)
    k3 = f(x + h / 2 * k2)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + f(x + h * k3))


def test_sliding_dynamics_reach_zero_in_finite_time_and_the_linear_ones_do_not():
    """(4.13) is homogeneous of degree τ = α2 − 1 < 0 for the weights (r1, 1),
    r1 = 2/(1 + α1), with the homogeneous norm ρ = |x1|^(1/r1) + |x2|. Dilating a start by
    ε scales its hitting times by ε^(−τ), so if every start on ρ = 1 halves ρ within T½,
    a start ρ0 reaches 0 by T½·ρ0^(1−α2)/(1 − 2^(α2−1)). T½ is measured over the unit
    sphere (10 % margin); the trajectory from zs = 1 cm must be at ~0 by that bound, while
    the exponential law (α1 = α2 = 1, roots −2, −3) has barely decayed."""
    law = tsm()
    r1 = 2 / (1 + law.alpha1)

    def rho(x):
        return np.abs(x[0]) ** (1 / r1) + np.abs(x[1])

    a = np.linspace(0.0, 1.0, 201)
    x = np.hstack([[a**r1, 1 - a], [a**r1, a - 1]])  # the half sphere ρ = 1 (the system is odd)
    halved, t = np.full(x.shape[1], np.inf), 0.0
    while np.isinf(halved).any():
        x, t = _reduced_rk4(law, x, 1e-3), t + 1e-3
        halved[np.isinf(halved) & (rho(x) <= 0.5)] = t
    x0 = np.array([0.01, 0.0])
    bound = 1.1 * halved.max() * rho(x0) ** (1 - law.alpha2) / (1 - 2 ** (law.alpha2 - 1))

    h = 1e-4
    finite, linear = x0.copy(), x0.copy()
    exponential = tsm(alpha1=1.0, alpha2=1.0)
    for _ in range(int(bound / h)):
        finite = _reduced_rk4(law, finite, h)
        linear = _reduced_rk4(exponential, linear, h)
    assert rho(finite) < 1e-6 * rho(x0)
    assert rho(linear) > 0.1 * rho(x0)


# -- the switching filter (4.20)–(4.21) and the sign estimate (4.32) ---------------------------

def test_filter_state_follows_4_20_4_21():
    law = tsm()
    rng = np.random.default_rng(1)
    for _ in range(20):
        x, xi = rng.normal(scale=0.01, size=4), rng.normal(scale=0.01, size=2)
        s_hat = (x[1] + xi[1]) / law.tau0
        d = law.derivative(0.0, xi, x, np.zeros(1), np.zeros(1))
        assert d[0] == pytest.approx(-law.Tf * xi[0] - law.eta * np.sign(s_hat))


def test_filtered_switching_term_solves_its_ode():
    """The body held at x1 = 0, x2 = 1 cm/s: ŝ falls from x2/τ0 to c2·x2^α2 > 0 and keeps
    its sign, so (4.20)–(4.21) give un = un0·e^(−Tf t) − (η/Tf)(1 − e^(−Tf t))."""
    law = tsm()
    x, xi, h = np.array([0.0, 0.01, 0.0, 0.0]), np.array([0.5, 0.0]), 1e-3

    def f(y):
        return law.derivative(0.0, y, x, np.zeros(1), np.zeros(1))
    for _ in range(2000):
        k1 = f(xi)
        k2 = f(xi + h / 2 * k1)
        k3 = f(xi + h / 2 * k2)
        xi = xi + h / 6 * (k1 + 2 * k2 + 2 * k3 + f(xi + h * k3))
    decay = np.exp(-law.Tf * 2.0)
    assert law.sliding_estimate(x, xi) > 0
    assert xi[0] == pytest.approx(0.5 * decay - law.eta / law.Tf * (1 - decay), rel=1e-9)


def test_sign_estimate_is_s_through_a_first_order_lag():
    """τ0·dŝ/dt = s − ŝ for any acceleration ẋ2: ŝ = s/(τ0 p + 1)."""
    law = tsm()
    rng = np.random.default_rng(2)
    for _ in range(20):
        x, xi, x2_dot = rng.normal(scale=0.01, size=4), rng.normal(scale=0.01, size=2), \
            rng.normal()
        m_dot = law.derivative(0.0, xi, x, np.zeros(1), np.zeros(1))[1]
        s_hat_dot = (x2_dot + m_dot) / law.tau0
        s = law.sliding_variable(x, x2_dot)
        assert s_hat_dot == pytest.approx((s - law.sliding_estimate(x, xi)) / law.tau0)


def test_tsm_force_is_4_18_4_19():
    law = tsm(ms0=2.2)
    un = 0.3
    reach = 5 * -(0.02 ** (9 / 16)) + 6 * 0.01 ** (9 / 23)
    u = law.output(0.0, np.array([un, 0.0]), STATE)
    assert u[0] == pytest.approx(-PHI - 2.2 * reach + 2.2 * un)
    assert bench_suspension(model_parameters(BENCH), STATE) == pytest.approx(PHI)


# -- the PD baselines -----------------------------------------------------------------------

def test_plain_pd_force():
    assert PlainPd(6.0, 5.0).output(0.0, np.zeros(0), STATE)[0] == pytest.approx(
        -(6 * 0.01 + 5 * -0.02))


def test_cancelling_pd_force_and_extension_damping():
    law = CancellingPd(BENCH, 2.2, 6.0, 5.0)
    assert law.output(0.0, np.zeros(0), STATE)[0] == pytest.approx(
        -PHI - 2.2 * (5 * -0.02 + 6 * 0.01))
    extending = np.array([0.01, 0.02, 0.004, 0.0])  # Δ̇ = 0.02 > 0: be
    phi = -(900 * 0.006 + 10 * 0.006**3 + 8 * 0.02)
    assert law.output(0.0, np.zeros(0), extending)[0] == pytest.approx(
        -phi - 2.2 * (5 * 0.02 + 6 * 0.01))


def test_cancelling_pd_is_the_tsm_law_at_alpha_1_without_un():
    """Remark 4.11: α1 → 1 (α2 → 1) and ms0·un dropped from (4.18)."""
    pd, limit = CancellingPd(BENCH, 2.2, 6.0, 5.0), tsm(ms0=2.2, alpha1=1.0, alpha2=1.0)
    rng = np.random.default_rng(3)
    for x in rng.normal(scale=0.01, size=(10, 4)):
        assert pd.output(0.0, np.zeros(0), x)[0] == pytest.approx(
            limit.output(0.0, np.array([0.0, 0.3]), x)[0])


# -- δ1, δ2 -------------------------------------------------------------------------------

def _check_slope_is_derivative(z, value, slope, atol):
    np.testing.assert_allclose(np.gradient(value, z), slope, atol=atol)


def test_delta1_properties():
    z = np.linspace(-0.03, 0.03, 60001)
    d, slope = delta1(z, K11, L11, L12, M1)
    inner, outer = np.abs(z) <= L11, np.abs(z) >= L12
    np.testing.assert_allclose(d[inner], K11 * z[inner], rtol=1e-12)
    np.testing.assert_allclose(np.abs(d[outer]), M1, rtol=1e-12)
    np.testing.assert_array_equal(slope[outer], 0.0)
    assert np.all(z[z != 0] * d[z != 0] > 0)
    assert np.all(np.abs(d) <= M1 + 1e-12)
    assert np.all((slope >= 0) & (slope <= K11 + 1e-9))
    assert np.all(np.diff(d) >= 0)
    np.testing.assert_allclose(d, -d[::-1], atol=1e-12)
    _check_slope_is_derivative(z, d, slope, atol=0.02)
    for b in (L11, L12, -L11, -L12):  # C¹: value and slope continuous at the breakpoints
        (lo, hi), (slo, shi) = delta1(np.array([b - 1e-9, b + 1e-9]), K11, L11, L12, M1)
        assert abs(hi - lo) < 1e-6
        assert abs(shi - slo) < 1e-6 * K11


def test_delta1_rejects_a_plateau_no_cubic_join_reaches():
    with pytest.raises(ValueError):
        delta1(0.0, K11, L11, L12, 1.1)  # ρ = 0.1
    with pytest.raises(ValueError):
        delta1(0.0, K11, L12, L11, M1)


def test_delta2_properties():
    M2 = delta2_bound(K21, K22, L21, L22)
    assert M2 == pytest.approx(K21 * L21 + K22 * (L22 - L21))
    z = np.linspace(-0.04, 0.04, 80001)
    d = delta2(z, K21, K22, L21, L22)
    slope = np.gradient(d, z)
    a = np.abs(z)
    for piece, k in (((a < L21 - 1e-5)), K21), ((a > L21 + 1e-5) & (a < L22 - 1e-5), K22), \
            ((a > L22 + 1e-5), 0.0):
        np.testing.assert_allclose(slope[piece], k, atol=1e-6)
    np.testing.assert_allclose(np.abs(d[a >= L22]), M2, rtol=1e-12)
    assert np.all(np.abs(d) <= M2 + 1e-12)
    assert np.all(z[z != 0] * d[z != 0] > 0)
    np.testing.assert_allclose(d, -d[::-1], atol=1e-12)
    for b in (L21, L22, -L21, -L22):
        lo, hi = delta2(np.array([b - 1e-9, b + 1e-9]), K21, K22, L21, L22)
        assert hi - lo == pytest.approx(0.0, abs=1e-6)


# -- constrained ARC --------------------------------------------------------------------

def test_reference_from_rest_is_identically_zero():
    t = np.linspace(0.0, 3.0, 301)
    for settling_time in (1.0, 1.5, 2.0):
        ref = bench_reference(np.zeros(4), settling_time)
        assert all(np.all(np.concatenate(ref(ti)) == 0.0) for ti in t)


def test_arc_force_inside_the_linear_region_is_5_34_5_36():
    """yd = 0, |z1| ≤ L11, |z2| ≤ L21: δ1 = k11·z1, ∂δ1/∂z1 = k11, δ2 = k21·z2."""
    x = np.array([0.004, -0.395, 0.001, 0.0])
    z1 = x[0]
    z2 = x[1] + K11 * z1
    a = -K11 * (z2 - K11 * z1)
    psi = -(900 * 0.003 + 10 * 0.003**3 + 7 * -0.395)
    expected = -psi + 2.3 * a - K21 * z2
    for robust in ("saturating", "linear"):
        law = arc(robust)
        assert law.output(0.0, np.array([2.3]), x)[0] == pytest.approx(expected)
        assert law.derivative(0.0, np.array([2.3]), x, np.zeros(1), np.zeros(1))[0] == \
            pytest.approx(100.0 * -a * z2)


def test_arc_outside_the_linear_region_uses_the_saturating_terms():
    x = np.array([0.03, 0.5, 0.0, 0.0])
    d1, s1 = delta1(0.03, K11, L11, L12, M1)
    z2 = 0.5 + d1
    expected = -bench_suspension(model_parameters(BENCH), x) + 2.0 * (-s1 * (z2 - d1)) \
        - delta2(z2, K21, K22, L21, L22)
    assert arc().output(0.0, np.array([2.0]), x)[0] == pytest.approx(float(expected))
    assert arc("linear").output(0.0, np.array([2.0]), x)[0] != pytest.approx(float(expected))


def test_saturated_arc_keeps_the_force_and_the_mass_estimate_in_bounds():
    """A 3 cm bump with Fl = sin t drives the 4 N actuator into saturation."""
    plant = replace(BENCH, disturbance_force=SineForce(amplitude=1.0, frequency=1 / (2 * np.pi),
                                                       until=1.0))
    dt = 1e-3
    run = simulate(plant, arc(), bump_road(0.6, dt, 0.03), dt, actuator=Saturated(4.0))
    assert np.abs(run.commanded).max() > 4.0
    assert np.abs(run.applied).max() <= 4.0
    estimate = arc().projection.estimate(run.xi)
    assert estimate.min() >= 2.0 and estimate.max() <= 3.0
    assert estimate.max() > estimate.min()  # it did adapt
    assert np.abs(run.xi - estimate).max() < 0.5  # the integrator returns to the set


def test_adaptation_sign_makes_v2_nonincreasing():
    """Lemma 5.10 with Fl = 0, exact ψ and no saturation: V2 = ms·z2²/2 + m̃s²/(2rm) (5.49)
    cannot grow under the stabilising sign; with the adaptation reversed it does."""
    x0, dt = np.array([0.03, 0.0, 0.0, 0.0]), 1e-3
    road = bump_road(0.6, dt, 0.003)
    for rate, grows in ((100.0, False), (-100.0, True)):
        law = arc(x0=x0, settling_time=0.3, rate=rate, initial_estimate=2.2)
        run = simulate(BENCH, law, road, dt, x0=x0)
        yd, yd_dot, _ = np.array([[r[0] for r in law.reference(t)] for t in run.t]).T
        z2 = run.x[1] - yd_dot + delta1(run.x[0] - yd, K11, L11, L12, M1)[0]
        m_tilde = law.projection.estimate(run.xi[0]) - BENCH.ms
        V2 = BENCH.ms * z2**2 / 2 + m_tilde**2 / (2 * abs(rate))
        if grows:
            assert V2[-1] > V2[0]
        else:
            assert np.diff(V2).max() < 1e-12 and V2[-1] < 0.6 * V2[0]


# -- the TSM law on the bench ---------------------------------------------------------------

def test_tsm_on_the_bench_with_an_exact_model_isolates_the_body():
    dt = 1e-3
    road = sine_road(2.0, dt)
    active = simulate(BENCH, tsm(), road, dt, bound=1.0)
    passive = simulate(BENCH, PASSIVE, road, dt)
    assert np.isfinite(active.x).all()
    assert rms(active.x[0]) < 1e-2 * rms(passive.x[0])


def test_tsm_rejects_a_model_mismatch_the_cancelling_pd_cannot():
    """ms0 = 2.2 kg and the law's ks1, be, bc off by 11–25 %: the switching term keeps the
    sliding variable small, the cancelling PD (same model, no switching term) cannot."""
    dt = 1e-3
    road = sine_road(2.0, dt)
    law = tsm(model=MISMATCHED, ms0=2.2)
    active = simulate(BENCH, law, road, dt, bound=1.0)
    pd = simulate(BENCH, CancellingPd(MISMATCHED, 2.2, 6.0, 5.0), road, dt)
    assert rms(active.x[0]) < 1e-2 * rms(pd.x[0])
    s = law.sliding_variable(active.x, active.signals["body_acc"])
    assert np.abs(s).max() < 0.1 * np.abs(pd.signals["body_acc"]).max()
