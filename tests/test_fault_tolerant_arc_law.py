"""Sect. 6.3: the fault-tolerant ARC law (6.74)–(6.83) against its equations — the printed
control and adaptation laws, the designed error dynamics, the Lyapunov rate (6.85), the
projection, continuity, system C — and on short runs under fault 2 (rear actuator at 60 %
effectiveness, here from t = 0.5 s instead of 6 s)."""

from __future__ import annotations

import numpy as np
import pytest

from suspctl.actuators.faulty import Faulty
from suspctl.controllers.nonlinear.body_axes import BodyAxes
from suspctl.controllers.nonlinear.fault_tolerant_arc import FaultTolerantArc
from suspctl.controllers.nonlinear.projection import Projection
from suspctl.controllers.nonlinear.reference import QuarticReference
from suspctl.errors import SimulationDiverged
from suspctl.roads.profile import RoadProfile, time_grid
from suspctl.simulation.nonlinear import simulate
from suspctl.vehicles.corners import SineForce
from suspctl.vehicles.half_car import HalfCar

A, B = 1.2, 1.5
CAR = dict(M=1200.0, I=600.0, mf=100.0, mr=100.0, kf1=15000.0, kr1=15000.0, knf1=1000.0,
           knr1=1000.0, kf2=200000.0, kr2=150000.0, bf2=1500.0, br2=2000.0, be=1500.0,
           bc=1200.0, a=A, b=B, g=9.8)
FRICTION = SineForce(amplitude=50.0, frequency=3.0)
LOWER = np.array([1000.0, 500.0, 0.5, 0.5, 0.0, 0.0])
UPPER = np.array([1500.0, 800.0, 1.0, 1.0, 500.0, 500.0])
KZ, KPHI, KPZ, KPPHI = 100.0, 10.0, 1000.0, 1000.0
RATE = np.array([1000.0, 66.0, 1.0, 1.0, 1.0, 1.0])
DELTA = np.array([50.0, 50.0])
EPS = 10.0
"""ε1a = ε1b = ε2a = ε2b (W), the value the step sizes below are measured for."""
DT = 0.001
Z0 = 0.06
TR = 2.0
FAULT_TIME = 0.5
FAULT_2 = Faulty(time=FAULT_TIME, effectiveness=(1.0, 0.6))


def car(friction: bool = True, **changes) -> HalfCar:
    return HalfCar(**{**CAR, **changes},
                   friction_heave=FRICTION if friction else None,
                   friction_pitch=FRICTION if friction else None)


def law(vehicle: HalfCar | None = None, *, fault_compensation: bool = True,
        epsilon: float = EPS, initial=(1500.0, 500.0, 1.0, 1.0, 0.0, 0.0), lower=LOWER,
        upper=UPPER, rate=RATE) -> FaultTolerantArc:
    return FaultTolerantArc(
        body=BodyAxes(vehicle or car()),
        reference=QuarticReference([Z0, 0.0], [0.0, 0.0], TR),
        k_error=np.array([KZ, KPHI]), k_feedback=np.array([KPZ, KPPHI]),
        rate=np.asarray(rate, dtype=float), initial_estimate=np.array(initial),
        projection=Projection(np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)),
        friction_bound=DELTA, epsilon_a=np.full(2, epsilon), epsilon_b=np.full(2, epsilon),
        fault_compensation=fault_compensation)


def sine_road(duration: float, dt: float) -> RoadProfile:
    """zo = 0.03·sin(6πt) on both wheels, no wheelbase delay."""
    t = time_grid(duration, dt)
    w = 6 * np.pi
    z, zd = 0.03 * np.sin(w * t), 0.03 * w * np.cos(w * t)
    return RoadProfile(t, np.vstack([z, z]), np.vstack([zd, zd]))


def x_start() -> np.ndarray:
    x0 = np.zeros(8)
    x0[0] = Z0
    return x0


def run(controller: FaultTolerantArc, duration: float, dt: float = DT, actuator=None):
    kw = {} if actuator is None else {"actuator": actuator}
    return simulate(car(), controller, sine_road(duration, dt), dt, x0=x_start(), **kw)


def random_state(rng) -> np.ndarray:
    """[zc, żc, φ, φ̇, z1, ż1, z2, ż2] of suspension-sized magnitudes."""
    return rng.normal(size=8) * np.array([0.05, 0.3, 0.03, 0.3, 0.02, 0.5, 0.02, 0.5])


def psi(x: np.ndarray) -> tuple[float, float]:
    """Ψ1, Ψ2 of (1.6) from (4.44)–(4.48), written out."""
    zc, vc, phi, vphi, z1, v1, z2, v2 = x
    dyf, dyr = zc + A * np.sin(phi) - z1, zc - B * np.sin(phi) - z2
    vf, vr = vc + A * vphi * np.cos(phi) - v1, vc - B * vphi * np.cos(phi) - v2
    fsf, fsr = 15000 * dyf + 1000 * dyf**3, 15000 * dyr + 1000 * dyr**3
    fdf, fdr = (1500 if vf > 0 else 1200) * vf, (1500 if vr > 0 else 1200) * vr
    return -fdf - fdr - fsf - fsr, -A * (fdf + fsf) + B * (fdr + fsr)


def errors(controller: FaultTolerantArc, t: float, x: np.ndarray):
    """(pz, pφ, Az, Aφ, ėz, ėφ): pi = ėi + ki·ei, Ai = r̈i − ki·ėi."""
    r, dr, ddr = controller.reference(t)
    ez, ephi = x[0] - r[0], x[2] - r[1]
    dez, dephi = x[1] - dr[0], x[3] - dr[1]
    return (dez + KZ * ez, dephi + KPHI * ephi, ddr[0] - KZ * dez, ddr[1] - KPHI * dephi,
            dez, dephi)


def tracking_errors(trajectory, reference: QuarticReference) -> np.ndarray:
    r = np.array([reference(t)[0] for t in trajectory.t]).T
    return trajectory.x[[0, 2]] - r


# -- the equations ------------------------------------------------------------------------

def test_control_and_adaptation_are_those_printed_in_6_78_to_6_82():
    """ua* of (6.79)–(6.80), us* after (6.82), the gradients γ·τ of (6.81)–(6.82), with
    estimates inside the sets (ξ = [M̂, Î, α̂1, α̂2, β̂1, β̂2])."""
    rng = np.random.default_rng(1)
    ctrl = law()
    for _ in range(20):
        x, t = random_state(rng), rng.uniform(0, 3)
        M, I, a1, a2, b1, b2 = xi = LOWER + rng.uniform(0.05, 0.95, 6) * (UPPER - LOWER)
        pz, pphi, Az, Aphi, _, _ = errors(ctrl, t, x)
        psi1, psi2 = psi(x)
        u1a = (-B * psi1 - (A + B) * b1 + I * Aphi - psi2 + B * M * Az - B * KPZ * pz
               - KPPHI * pphi) / ((A + B) * a1)
        u2a = (-A * psi1 - (A + B) * b2 - I * Aphi + psi2 + A * M * Az - A * KPZ * pz
               + KPPHI * pphi) / ((A + B) * a2)
        h1 = (1000 + 500 * abs(Az) + 0.5 * (abs(u1a) + abs(u2a)))**2 / EPS + 50**2 / EPS
        h2 = (A * (0.5 * abs(u1a) + 500) + B * (0.5 * abs(u2a) + 500)
              + 300 * abs(Aphi))**2 / EPS + 50**2 / EPS
        u1 = u1a - B * h1 * pz / (4 * (A + B) * 0.5) - h2 * pphi / (4 * (A + B) * 0.5)
        u2 = u2a - A * h1 * pz / (4 * (A + B) * 0.5) + h2 * pphi / (4 * (A + B) * 0.5)
        u, u_a, h = ctrl.law(t, xi, x)
        np.testing.assert_allclose(u_a, [u1a, u2a], rtol=1e-10)
        np.testing.assert_allclose(h, [h1, h2], rtol=1e-10)
        np.testing.assert_allclose(u, [u1, u2], rtol=1e-10, atol=1e-9)
        tau = [-pz * Az, -pphi * Aphi, (pz + A * pphi) * u1, (pz - B * pphi) * u2,
               pz + A * pphi, pz - B * pphi]
        np.testing.assert_allclose(ctrl.derivative(t, xi, x, u, u), RATE * tau, rtol=1e-9,
                                   atol=1e-12)


def test_exact_estimates_give_the_designed_error_dynamics():
    """M̂ = M, Î = I, α̂ = α = 1, β̂ = β = 0, no friction: by (6.76)–(6.80)
    M ṗz = −kpz·pz + Σ αi·uis* and with αimin = 0.5 the robust forces are −h1·pz/2,
    −h2·pφ/2, so M ṗz = −(kpz + h1/2)·pz, I ṗφ = −(kpφ + h2/2)·pφ whatever the road does;
    with ε → ∞ (h → 0) the designed M ṗz = −kpz·pz, I ṗφ = −kpφ·pφ."""
    rng = np.random.default_rng(2)
    plant = car(friction=False)
    exact = np.array([1200.0, 600.0, 1.0, 1.0, 0.0, 0.0])
    for epsilon in (EPS, 1e15):
        ctrl = law(plant, epsilon=epsilon, initial=exact)
        for _ in range(20):
            x, t = random_state(rng), rng.uniform(0, 3)
            zr, zr_dot = rng.normal(0, 0.03, 2), rng.normal(0, 0.5, 2)
            u, _, h = ctrl.law(t, exact, x)
            xd = plant.rhs(t, x, u, zr, zr_dot)
            pz, pphi, _, _, dez, dephi = errors(ctrl, t, x)
            r_dd = ctrl.reference(t)[2]
            dpz = xd[1] - r_dd[0] + KZ * dez
            dpphi = xd[3] - r_dd[1] + KPHI * dephi
            assert 1200 * dpz == pytest.approx(-(KPZ + h[0] / 2) * pz, rel=1e-7, abs=1e-6)
            assert 600 * dpphi == pytest.approx(-(KPPHI + h[1] / 2) * pphi, rel=1e-7, abs=1e-6)
            if epsilon > 1e10:
                assert 1200 * dpz == pytest.approx(-KPZ * pz, rel=1e-6, abs=1e-6)


def v_dot(plant: HalfCar, ctrl: FaultTolerantArc, t: float, xi, x, alpha, beta):
    """(V̇, pz, pφ) of V = ½M·pz² + ½I·pφ² (6.84) on the plant, the actuators delivering
    αi·ui* + βi (6.75)."""
    u = ctrl.output(t, xi, x)
    xd = plant.rhs(t, x, alpha * u + beta, np.zeros(2), np.zeros(2))
    pz, pphi, _, _, dez, dephi = errors(ctrl, t, x)
    r_dd = ctrl.reference(t)[2]
    return (plant.M * pz * (xd[1] - r_dd[0] + KZ * dez)
            + plant.I * pphi * (xd[3] - r_dd[1] + KPHI * dephi)), pz, pphi


def test_lyapunov_rate_obeys_6_85_when_the_effectiveness_ratios_are_equal():
    """Theorem 6.11 A, (6.85) with kpz, kpφ: V̇ ≤ −kpz·pz² − kpφ·pφ² + ε1 + ε2
    (εi = εia + εib) for any true M, I, β in their sets, friction within δ and any estimates
    in the sets — for the printed robust terms when α1/α1min = α2/α2min."""
    rng = np.random.default_rng(3)
    for _ in range(300):
        M, I = rng.uniform(LOWER[:2], UPPER[:2])
        plant = car(M=M, I=I)
        ctrl = law(plant, epsilon=0.01)
        x = random_state(rng) * 10 ** rng.uniform(-4, 0)
        rate, pz, pphi = v_dot(plant, ctrl, rng.uniform(0, 3), rng.uniform(LOWER, UPPER), x,
                               rng.uniform(0.5, 1.0), rng.uniform(0.0, 500.0, 2))
        assert rate <= -KPZ * pz**2 - KPPHI * pphi**2 + 4 * 0.01


def test_the_robust_term_leaves_at_most_epsilon_of_the_worst_heave_uncertainty():
    """The worst heave case by hand: M = Mmin under M̂ = Mmax with Az > 0, α = αmin under
    α̂ = 1 with both uia* < 0, β = βmax under β̂ = 0, Fl = +δ1, pφ = 0. Then
    M ṗz = −kpz·pz + (D1 + δ1) − h1·pz/4 with D1 = ΣΔβ + ΔM·|Az| + ΣΔα·|uia*|, so at
    pz = 2(D1 + δ1)/h1: V̇ + kpz·pz² = (D1 + δ1)²/h1, positive and at most ε1a + ε1b."""
    plant = car(M=1000.0)
    ctrl = law(plant)
    xi = np.array([1500.0, 500.0, 1.0, 1.0, 0.0, 0.0])
    t = 1 / 12                                        # sin(6πt) = 1: Fl = Fφ = δ
    r, dr, _ = ctrl.reference(t)
    x = np.zeros(8)
    x[[0, 4, 6]] = r[0], r[0] + 0.1, r[0] + 0.1       # springs 0.1 m compressed
    pz = 0.0
    for _ in range(4):                                # h1 depends on pz only through ua*
        dez = -0.01                                   # Az = r̈z − kz·ėz > 0
        x[0], x[1] = r[0] + (pz - dez) / KZ, dr[0] + dez
        x[5] = x[7] = x[1]                            # no damper force
        _, u_a, h = ctrl.law(t, xi, x)
        D1 = 1000 + 500 * abs(errors(ctrl, t, x)[2]) + 0.5 * np.abs(u_a).sum()
        pz = 2 * (D1 + 50) / h[0]
    _, _, Az, _, _, _ = errors(ctrl, t, x)
    assert Az > 0 and np.all(u_a < 0)
    rate, pz_run, pphi = v_dot(plant, ctrl, t, xi, x, np.array([0.5, 0.5]),
                               np.array([500.0, 500.0]))
    assert pphi == 0.0 and pz_run == pytest.approx(pz, rel=1e-6)
    remainder = rate + KPZ * pz_run**2
    assert remainder == pytest.approx((D1 + 50) ** 2 / h[0], rel=1e-4)
    assert 0 < remainder <= 2 * EPS


def test_the_control_is_continuous_in_the_state():
    """No switching term: ‖u(x + s·d) − u(x)‖/s stays bounded as s → 0, also on the
    damper's kink (Δẏf = 0), at pz = pφ = 0 and with an estimate on its bound."""
    rng = np.random.default_rng(4)
    ctrl = law()
    xi = np.array([1500.0, 500.0, 1.0, 0.8, 0.0, 200.0])
    t = 0.3
    r, dr, _ = ctrl.reference(t)
    kink = random_state(rng)
    kink[5] = kink[1] + A * kink[3] * np.cos(kink[2])           # Δẏf = 0
    still = random_state(rng)
    still[0], still[1], still[2], still[3] = r[0], dr[0], 0.0, 0.0   # pz = pφ = 0
    for x in (random_state(rng), kink, still):
        u = ctrl.output(t, xi, x)
        for _ in range(5):
            d = rng.normal(size=8)
            slopes = [np.linalg.norm(ctrl.output(t, xi, x + s * d) - u) / s
                      for s in (1e-4, 1e-6, 1e-8)]
            assert max(slopes) < 10 * slopes[0] + 1e-6


def test_traditional_arc_is_the_law_with_alpha_1_beta_0_and_no_fault_ranges():
    """System C = A with Ωα = {1}, Ωβ = {0}: at t = 0 (α̂ = 1, β̂ = 0) A and C share the
    adaptive part and the M̂, Î rates; C's robust bounds lack the fault widths and use
    αmin = 1; C does not adapt α, β; and A given those degenerate sets with γα = γβ = 0
    is C exactly."""
    rng = np.random.default_rng(5)
    a_law, c_law = law(), law(fault_compensation=False)
    frozen = law(lower=[1000, 500, 1, 1, 0, 0], upper=[1500, 800, 1, 1, 0, 0],
                 rate=[1000.0, 66.0, 0, 0, 0, 0])
    x0 = x_start()
    xi_a, xi_c = a_law.initial_state(), c_law.initial_state()
    np.testing.assert_array_equal(xi_c, [1500, 500, 1, 1, 0, 0])
    _, ua_a, _ = a_law.law(0.0, xi_a, x0)
    u_c, ua_c, _ = c_law.law(0.0, xi_c, x0)
    np.testing.assert_allclose(ua_a, ua_c, rtol=1e-12)
    np.testing.assert_allclose(a_law.derivative(0.0, xi_a, x0, u_c, u_c)[:2],
                               c_law.derivative(0.0, xi_c, x0, u_c, u_c)[:2], rtol=1e-12)
    for _ in range(10):
        x, t = random_state(rng), rng.uniform(0, 3)
        xi = np.concatenate([rng.uniform(LOWER[:2], UPPER[:2]), [1.0, 1.0, 0.0, 0.0]])
        u_c, ua_c, h_c = c_law.law(t, xi, x)
        pz, pphi, Az, Aphi, _, _ = errors(c_law, t, x)
        h1 = (500 * Az)**2 / EPS + 50**2 / EPS
        h2 = (300 * Aphi)**2 / EPS + 50**2 / EPS
        np.testing.assert_allclose(h_c, [h1, h2], rtol=1e-10)
        np.testing.assert_allclose(
            u_c - ua_c, [-(B * h1 * pz + h2 * pphi) / (4 * (A + B)),
                         -(A * h1 * pz - h2 * pphi) / (4 * (A + B))], rtol=1e-9, atol=1e-9)
        rates = c_law.derivative(t, xi, x, u_c, u_c)
        np.testing.assert_array_equal(rates[2:], 0.0)
        np.testing.assert_allclose(c_law.output(t, xi, x), frozen.output(t, xi, x),
                                   rtol=1e-12)
        np.testing.assert_allclose(rates, frozen.derivative(t, xi, x, u_c, u_c), rtol=1e-12)


# -- short runs -----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def fault_2_runs():
    """Systems A, B (A on healthy actuators) and C over 1 s, fault 2 from 0.5 s."""
    return {"A": run(law(), 1.0, actuator=FAULT_2), "B": run(law(), 1.0),
            "C": run(law(fault_compensation=False), 1.0, actuator=FAULT_2)}


def test_projection_keeps_the_estimates_in_their_sets_under_fault_2(fault_2_runs):
    """The estimates the law uses stay in Ω at every step and the integrators leave it by
    less than 1 % of the set width (RK4 overshoot); some estimate sits on a bound while its
    gradient points outward (the projection acts); α̂2 moves from 1 to the rear actuator's
    0.6 after the fault."""
    traj = fault_2_runs["A"]
    ctrl = law()
    rho = traj.xi
    est = ctrl.sets.estimate(rho.T).T
    low, high, width = LOWER[:, None], UPPER[:, None], (UPPER - LOWER)[:, None]
    assert np.all((est >= low) & (est <= high))
    assert np.all((rho >= low - 0.01 * width) & (rho <= high + 0.01 * width))
    held = 0
    for k in range(0, traj.t.size, 10):
        g = ctrl.gradient(traj.t[k], traj.x[:, k], traj.commanded[:, k])
        held += np.any(((est[:, k] == UPPER) & (g > 0)) | ((est[:, k] == LOWER) & (g < 0)))
    assert held > 0
    after = traj.t >= FAULT_TIME + 0.1
    assert np.all(np.abs(est[3, after] - 0.6) < 0.05)


def test_fault_tolerant_law_keeps_its_tracking_after_fault_2_and_traditional_arc_does_not(
        fault_2_runs):
    """Sect. 6.3.3: after the rear actuator loses 40 %, A tracks far better than C; once
    α̂2 has adapted (0.1 s) A tracks as well as B (A on healthy actuators) and as before
    the fault, while C's errors grow. (A also tracks better than C before the fault: the
    fault widths in h1, h2 make A's robust gain much larger.)"""
    ref = law().reference
    t = fault_2_runs["A"].t
    windows = {"pre": (t >= 0.1) & (t < FAULT_TIME), "post": t >= FAULT_TIME,
               "settled": t >= FAULT_TIME + 0.1}
    rms = {(name, w): np.sqrt(np.mean(tracking_errors(traj, ref)[:, m]**2, axis=1))
           for name, traj in fault_2_runs.items() for w, m in windows.items()}
    assert np.all(rms["A", "post"] < 0.1 * rms["C", "post"])
    assert np.all(rms["A", "settled"] < 1.5 * rms["B", "settled"])
    assert np.all(rms["A", "settled"] < 1.5 * rms["A", "pre"])
    assert np.all(rms["C", "post"] > 3 * rms["C", "pre"])


def test_halving_the_step_changes_the_heave_acceleration_rms_by_less_than_half_a_percent():
    """With ε = 10 W, dt = 1 ms resolves the law (healthy actuators, 0.6 s)."""
    rms = [np.sqrt(np.mean(run(law(), 0.6, dt).signals["body_acc"]**2)) for dt in (DT, DT / 2)]
    assert abs(rms[0] - rms[1]) < 0.005 * rms[1]


def test_a_step_too_large_for_the_robust_gain_is_caught_by_the_divergence_check():
    """The robust gain grows with |uia*|²/ε: at 4 ms RK4 is unstable and the engine stops
    instead of returning numbers."""
    with pytest.raises(SimulationDiverged), np.errstate(over="ignore", invalid="ignore"):
        run(law(), 1.0, 0.004)
