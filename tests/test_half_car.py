"""Nonlinear half car (1.6), (4.43)–(4.51): loads, signs, linearisation, energy, decoupling."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from suspctl.limits import Limits
from suspctl.roads.profile import RoadProfile
from suspctl.vehicles.half_car import HalfCar, HalfCarSpec
from suspctl.vehicles.corners import SineForce
from suspctl.vehicles.quarter_car import QuarterCar

LIMITS = Limits(stroke_max=0.1, force_max=5000.0)
ZERO2 = np.zeros(2)


def car(preset: str = "sect_4_2", g: float = 9.81, **changes) -> HalfCar:
    return dataclasses.replace(HalfCarSpec(model="half_car", preset=preset, g=g).build(), **changes)


def decoupled(**changes) -> HalfCar:
    """Linear springs, equal dampers, I = M·a·b: two independent quarter cars."""
    base = car(knf1=0.0, knr1=0.0, bc=1500.0)
    return dataclasses.replace(base, I=base.M * base.a * base.b, **changes)


def quarter_cars(model: HalfCar) -> tuple[QuarterCar, QuarterCar]:
    """Front and rear quarter cars with sprung masses M·b/(a+b) and M·a/(a+b)."""
    ab = model.a + model.b
    front = QuarterCar(ms=model.M * model.b / ab, mu=model.mf, ks=model.kf1, cs=model.be,
                       kt=model.kf2, ct=model.bf2, g=model.g)
    rear = QuarterCar(ms=model.M * model.a / ab, mu=model.mr, ks=model.kr1, cs=model.be,
                      kt=model.kr2, ct=model.br2, g=model.g)
    return front, rear


def test_presets():
    m = car("table_7_1")
    assert (m.be, m.bc, m.bf2, m.br2, m.kf2, m.kr2) == (2500.0, 2500.0, 1000.0, 1000.0,
                                                        200000.0, 200000.0)
    m = car()
    assert (m.M, m.I, m.kf2, m.kr2, m.bf2, m.br2, m.be, m.bc) == (
        1200.0, 600.0, 200000.0, 150000.0, 1500.0, 2000.0, 1500.0, 1200.0)
    assert m.wheel_positions == ((0.0, 0.0), (2.7, 0.0))


def test_static_equilibrium_and_static_tire_loads():
    m = car(g=9.8)
    assert np.array_equal(m.rhs(0.0, np.zeros(8), ZERO2, ZERO2, ZERO2), np.zeros(8))
    ff, fr = m.static_tire_loads()
    g, ab = 9.8, m.a + m.b
    assert ff + fr == pytest.approx((m.M + m.mf + m.mr) * g, rel=1e-12)
    assert ff * ab == pytest.approx(m.M * g * m.b + m.mf * g * ab, rel=1e-12)  # (4.51)
    assert (ff, fr) == pytest.approx((7513.3, 6206.7), abs=0.05)  # as printed, with g = 9.8
    meta = m.signal_meta(LIMITS)
    assert (meta["tire_load_front"].limit, meta["tire_load_rear"].limit) == (ff, fr)


def test_actuator_split_round_trip():
    m = car()
    u1, u2 = 1234.0, -567.0
    uz, u_phi = m.heave_pitch_forces(u1, u2)
    assert (uz, u_phi) == pytest.approx((u1 + u2, m.a * u1 - m.b * u2))
    assert m.corner_forces(uz, u_phi) == pytest.approx((u1, u2), rel=1e-12)


def test_signs_of_the_equations_of_motion():
    m = car()
    xd = m.rhs(0.0, np.zeros(8), [1000.0, 0.0], ZERO2, ZERO2)  # front actuator pushes apart
    assert xd[1] > 0 and xd[3] > 0 and xd[5] < 0 and xd[7] == 0
    assert xd[3] == pytest.approx(m.a * 1000.0 / m.I)
    xd = m.rhs(0.0, [0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0], ZERO2, ZERO2, ZERO2)  # nose up
    assert xd[3] < 0  # the springs pull the pitch back
    assert xd[5] > 0 > xd[7]  # front spring extended lifts z1, rear compressed pushes z2 down


def test_friction_forces_of_sect_6_3():
    f = SineForce(amplitude=50.0, frequency=3.0)  # 50·sin(6πt) N
    m = car(friction_heave=f, friction_pitch=f)
    t = 1 / 12  # sin(6πt) = 1
    xd = m.rhs(t, np.zeros(8), ZERO2, ZERO2, ZERO2)
    assert (xd[1], xd[3]) == pytest.approx((50.0 / m.M, 50.0 / m.I), rel=1e-12)
    assert xd[5] == xd[7] == 0.0


def test_eigenvalues_decouple_into_two_quarter_cars_when_I_is_Mab():
    m = decoupled()
    half = np.linalg.eigvals(m.linear_plant(LIMITS).A)
    quarter = np.concatenate([np.linalg.eigvals(q.linear_plant(LIMITS).A) for q in quarter_cars(m)])
    assert half.size == quarter.size
    for lam in quarter:
        assert np.min(np.abs(half - lam)) < 1e-9 * abs(lam)
    for lam in half:
        assert np.min(np.abs(quarter - lam)) < 1e-9 * abs(lam)


def test_heave_and_pitch_decouple_into_two_quarter_cars_in_simulation():
    m = decoupled()
    height, duration = 1e-3, 1.0  # small: sin φ ≈ φ to 1e-7

    def road(t):
        on = 0.1 <= t <= 0.35
        return (0.5 * height * (1 - np.cos(8 * np.pi * (t - 0.1))) if on else 0.0,
                4 * np.pi * height * np.sin(8 * np.pi * (t - 0.1)) if on else 0.0)

    def half(t, x):
        zr, vr = road(t)
        return m.rhs(t, x, ZERO2, [zr, zr], [vr, vr])  # identical, undelayed inputs

    t = np.linspace(0.0, duration, 1001)
    opts = dict(method="DOP853", rtol=1e-10, atol=1e-14, max_step=0.005, t_eval=t)
    x = solve_ivp(half, (0.0, duration), np.zeros(8), **opts).y
    zr, vr = np.array([road(ti) for ti in t]).T
    s = m.signals(x, np.zeros((2, t.size)), np.vstack([zr, zr]), np.vstack([vr, vr]))
    corner_acc = (s["body_acc"] + m.a * s["pitch_acc"], s["body_acc"] - m.b * s["pitch_acc"])
    for q, acc, stroke in zip(quarter_cars(m), corner_acc, (s["stroke_front"], s["stroke_rear"])):
        plant = q.linear_plant(LIMITS)
        z = solve_ivp(lambda t, x: plant.A @ x + plant.Bw[:, 0] * road(t)[1], (0.0, duration),
                      np.zeros(4), **opts).y
        expected_acc = plant.output("body_acc").C @ z
        assert np.max(np.abs(acc - expected_acc[0])) < 1e-5 * np.max(np.abs(expected_acc))
        assert np.max(np.abs(stroke - z[0])) < 1e-5 * np.max(np.abs(z[0]))


def test_linear_plant_is_the_central_difference_jacobian_of_rhs():
    m = car()  # cubic springs and be ≠ bc: slopes at 0 are k and (be + bc)/2
    plant = m.linear_plant(LIMITS)
    h = 1e-7

    def f(x=np.zeros(8), u=ZERO2, w=np.zeros(4)):
        return m.rhs(0.0, x, u, w[:2], w[2:])

    def jac(arg, n):
        return np.column_stack([(f(**{arg: h * e}) - f(**{arg: -h * e})) / (2 * h)
                                for e in np.eye(n)])

    assert jac("x", 8) == pytest.approx(plant.A, rel=1e-6, abs=1e-4)
    assert jac("u", 2) == pytest.approx(plant.B, rel=1e-6, abs=1e-10)
    assert jac("w", 4) == pytest.approx(plant.Bw, rel=1e-6, abs=1e-4)
    assert plant.A[1, 1] == pytest.approx(-2 * (1500.0 + 1200.0) / 2 / 1200.0)


def test_rhs_with_sin_phi_agrees_with_the_linear_plant_for_small_states():
    m = car(bc=1500.0)  # one damping rate, so the only nonlinearities are sin φ and cubes
    plant = m.linear_plant(LIMITS)
    rng = np.random.default_rng(2)
    for eps in (1e-2, 1e-3):  # the neglected terms (φ³/6, kn·Δy³) are second order
        x, u, w = eps * rng.normal(size=8), 1e4 * eps * rng.normal(size=2), eps * rng.normal(size=4)
        nonlinear = m.rhs(0.0, x, u, w[:2], w[2:])
        linear = plant.A @ x + plant.B @ u + plant.Bw @ w
        assert np.max(np.abs(nonlinear - linear)) < 0.1 * eps**2 * np.max(np.abs(linear))


def test_linear_outputs_match_the_signals_for_small_states():
    m = car(bc=1500.0, knf1=0.0, knr1=0.0)
    plant = m.linear_plant(LIMITS)
    rng = np.random.default_rng(3)
    n = 40
    x = 1e-5 * rng.normal(size=(8, n))
    u = rng.normal(size=(2, n))
    zr, vr = 1e-5 * rng.normal(size=(2, n)), 1e-5 * rng.normal(size=(2, n))
    signals = m.signals(x, u, zr, vr)
    w = m.disturbance(RoadProfile(np.arange(n) * 1e-3, zr, vr))
    assert set(signals) == {o.signal.name for o in plant.outputs}
    for o in plant.outputs:
        expected = (o.C @ x + o.D @ u + o.F @ w)[0]
        assert signals[o.signal.name] == pytest.approx(expected, rel=1e-8, abs=1e-9 * np.max(
            np.abs(expected)))
    assert plant.output("force_rear").signal.velocity == "stroke_velocity_rear"


def test_undamped_energy_balance():
    """With no damping the energy changes only by the work of the book's constant arms:
    dE/dt = −φ̇ (1 − cos φ)(a·Fsf − b·Fsr) (see the module docstring)."""
    m = car(be=0.0, bc=0.0, bf2=0.0, br2=0.0)
    x0 = np.array([0.03, 0.0, 0.2, 0.0, 0.01, 0.0, 0.01, 0.5])  # a large pitch, 0.2 rad

    def springs(x):
        zc, phi, z1, z2 = x[0], x[2], x[4], x[6]
        dyf, dyr = zc + m.a * np.sin(phi) - z1, zc - m.b * np.sin(phi) - z2
        return dyf, dyr, m.kf1 * dyf + m.knf1 * dyf**3, m.kr1 * dyr + m.knr1 * dyr**3

    def energy(x):
        dyf, dyr, _, _ = springs(x)
        kinetic = 0.5 * (m.M * x[1]**2 + m.I * x[3]**2 + m.mf * x[5]**2 + m.mr * x[7]**2)
        return (kinetic + 0.5 * m.kf1 * dyf**2 + 0.25 * m.knf1 * dyf**4 + 0.5 * m.kr1 * dyr**2
                + 0.25 * m.knr1 * dyr**4 + 0.5 * m.kf2 * x[4]**2 + 0.5 * m.kr2 * x[6]**2)

    def augmented(t, y):
        x = y[:8]
        _, _, fsf, fsr = springs(x)
        work = -x[3] * (1 - np.cos(x[2])) * (m.a * fsf - m.b * fsr)
        return np.append(m.rhs(t, x, ZERO2, ZERO2, ZERO2), work)

    sol = solve_ivp(augmented, (0.0, 2.0), np.append(x0, 0.0), method="DOP853", rtol=1e-10,
                    atol=1e-13, dense_output=True)
    y = sol.sol(np.linspace(0.0, 2.0, 2001))
    e0 = energy(x0)
    assert np.max(np.abs(energy(y[:8]) - e0 - y[8])) < 1e-6 * e0
    assert np.max(np.abs(y[8])) > 1e-3 * e0  # at 0.2 rad the arms do real work (0.9 % of E)


def test_stroke_velocity_is_the_rate_of_the_stroke_at_large_pitch():
    m = car()
    x = np.array([0.01, 0.2, 0.4, -1.5, 0.005, -0.3, -0.004, 0.1])  # φ = 0.4 rad
    rates = x[1::2]
    h = 1e-6

    def at(positions):
        state = x.copy()
        state[::2] = positions
        return m.signals(state[:, None], np.zeros((2, 1)), np.zeros((2, 1)), np.zeros((2, 1)))

    s = at(x[::2])
    ahead, behind = at(x[::2] + h * rates), at(x[::2] - h * rates)
    for corner in ("front", "rear"):
        rate = (ahead[f"stroke_{corner}"] - behind[f"stroke_{corner}"]) / (2 * h)
        assert s[f"stroke_velocity_{corner}"] == pytest.approx(rate, rel=1e-8)
