"""Full car, 7 DOF (1.7), (7.29): the state-space form, static loads, modes, roll."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from suspctl.limits import Limits
from suspctl.roads.profile import RoadProfile
from suspctl.vehicles.full_car import FullCar, FullCarSpec
from suspctl.vehicles.quarter_car import QuarterCar

LIMITS = Limits(stroke_max=0.1, force_max=3000.0)
ZERO4 = np.zeros(4)


def car(**changes) -> FullCar:
    return dataclasses.replace(FullCarSpec(model="full_car", preset="sect_7_2").build(), **changes)


def symmetric(**changes) -> FullCar:
    """The Sect. 7.2 car with its centre of mass moved to the middle track, c = d."""
    return car(c=0.75, d=0.75, **changes)


def test_preset_and_wheel_positions():
    m = car()
    assert (m.M, m.Ix, m.Iy, m.m1, m.m3, m.k1, m.k3, m.b2, m.kt4) == (
        1200.0, 550.0, 1848.0, 25.0, 45.0, 15000.0, 17000.0, 1500.0, 250000.0)
    assert np.array(m.wheel_positions) == pytest.approx(
        np.array([(0.0, 0.7), (0.0, -0.8), (2.6, 0.7), (2.6, -0.8)]), rel=1e-15)


def test_linear_plant_is_7_29():
    m = car()
    E = np.diag([m.M, m.Iy, m.Ix, m.m1, m.m2, m.m3, m.m4])
    L = np.array([[1, 1, 1, 1], [m.a, m.a, -m.b, -m.b], [-m.c, m.d, -m.c, m.d]]).T
    T = np.hstack([L, -np.eye(4)])
    K, B, Kt = np.diag([m.k1, m.k2, m.k3, m.k4]), np.diag([m.b1, m.b2, m.b3, m.b4]), np.diag(
        [m.kt1, m.kt2, m.kt3, m.kt4])
    F1, F2 = np.vstack([np.zeros((3, 4)), Kt]), np.vstack([L.T, -np.eye(4)])
    G1 = -F2 @ K @ T - np.hstack([np.zeros((7, 3)), F1])
    G2 = -F2 @ B @ T
    Ei = np.linalg.inv(E)
    Ap = np.block([[np.zeros((7, 7)), np.eye(7)], [Ei @ G1, Ei @ G2]])
    Bw = np.vstack([np.zeros((7, 4)), Ei @ F1])
    Bp = np.vstack([np.zeros((7, 4)), Ei @ F2])
    plant = m.linear_plant(LIMITS)
    assert plant.A == pytest.approx(Ap, rel=1e-12, abs=1e-12)
    assert plant.Bw == pytest.approx(Bw, rel=1e-12, abs=1e-12)
    assert plant.B == pytest.approx(Bp, rel=1e-12, abs=1e-12)
    C2 = np.hstack([T, np.zeros((4, 7))])
    strokes = np.vstack([plant.output(f"stroke_{w}").C for w in ("fl", "fr", "rl", "rr")])
    assert strokes == pytest.approx(C2)


def test_rhs_is_the_linear_plant():
    m = car()
    plant = m.linear_plant(LIMITS)
    rng = np.random.default_rng(4)
    x, u, zr, vr = rng.normal(size=14), 1e3 * rng.normal(size=4), rng.normal(size=4), rng.normal(
        size=4)
    assert m.rhs(0.0, x, u, zr, vr) == pytest.approx(plant.A @ x + plant.B @ u + plant.Bw @ zr,
                                                     rel=1e-12, abs=1e-9)


def test_linear_outputs_match_the_signals():
    m = car()
    plant = m.linear_plant(LIMITS)
    rng = np.random.default_rng(5)
    n = 30
    x, u, zr, vr = (rng.normal(size=(14, n)), rng.normal(size=(4, n)), rng.normal(size=(4, n)),
                    rng.normal(size=(4, n)))
    signals = m.signals(x, u, zr, vr)
    w = m.disturbance(RoadProfile(np.arange(n) * 1e-3, zr, vr))
    assert w.shape == (4, n)
    assert set(signals) == {o.signal.name for o in plant.outputs}
    for o in plant.outputs:
        assert signals[o.signal.name] == pytest.approx((o.C @ x + o.D @ u + o.F @ w)[0],
                                                       rel=1e-10, abs=1e-9)
    assert plant.output("force_rl").signal.velocity == "stroke_velocity_rl"


def test_static_equilibrium_and_static_tire_loads():
    m = car()
    assert np.array_equal(m.rhs(0.0, np.zeros(14), ZERO4, ZERO4, ZERO4), np.zeros(14))
    loads = m.static_tire_loads()
    unsprung = np.array([m.m1, m.m2, m.m3, m.m4])
    assert loads.sum() == pytest.approx((m.M + unsprung.sum()) * m.g, rel=1e-12)
    body = loads - unsprung * m.g  # what each corner carries of the body
    assert m.a * body[:2].sum() == pytest.approx(m.b * body[2:].sum(), rel=1e-10)  # pitch
    assert m.c * body[[0, 2]].sum() == pytest.approx(m.d * body[[1, 3]].sum(), rel=1e-10)  # roll
    meta = m.signal_meta(LIMITS)
    assert [meta[f"tire_load_{w}"].limit for w in ("fl", "fr", "rl", "rr")] == list(loads)


def test_eigenvalues_contain_the_quarter_cars_when_symmetric_and_Iy_is_Mab():
    m = symmetric()
    m = dataclasses.replace(m, Iy=m.M * m.a * m.b)
    full = np.linalg.eigvals(m.linear_plant(LIMITS).A)
    ab = m.a + m.b
    # In-phase left/right motion with Iy = M·a·b: one quarter car per corner carrying half
    # of the axle's share of the body, M·b/(a+b)/2 in front and M·a/(a+b)/2 behind.
    front = QuarterCar(ms=m.M * m.b / ab / 2, mu=m.m1, ks=m.k1, cs=m.b1, kt=m.kt1, ct=0.0, g=m.g)
    rear = QuarterCar(ms=m.M * m.a / ab / 2, mu=m.m3, ks=m.k3, cs=m.b3, kt=m.kt3, ct=0.0, g=m.g)
    for q in (front, rear):
        for lam in np.linalg.eigvals(q.linear_plant(LIMITS).A):
            assert np.min(np.abs(full - lam)) < 1e-9 * abs(lam)


def test_undamped_free_response_conserves_energy():
    m = car(b1=0.0, b2=0.0, b3=0.0, b4=0.0)
    x0 = np.zeros(14)
    x0[:7] = [0.02, 0.01, -0.015, 0.005, -0.004, 0.0, 0.006]
    x0[7:] = [0.1, -0.05, 0.2, 0.3, -0.2, 0.1, 0.0]
    masses = np.array([m.M, m.Iy, m.Ix, m.m1, m.m2, m.m3, m.m4])
    k = np.array([m.k1, m.k2, m.k3, m.k4])
    kt = np.array([m.kt1, m.kt2, m.kt3, m.kt4])

    def energy(x):
        z, th, ph, y = x[0], x[1], x[2], x[3:7]
        dy = np.array([z + m.a * th - m.c * ph, z + m.a * th + m.d * ph,
                       z - m.b * th - m.c * ph, z - m.b * th + m.d * ph]) - y
        return 0.5 * (masses @ x[7:] ** 2 + k @ dy**2 + kt @ y**2)

    sol = solve_ivp(lambda t, x: m.rhs(t, x, ZERO4, ZERO4, ZERO4), (0.0, 2.0), x0,
                    method="DOP853", rtol=1e-10, atol=1e-13, dense_output=True)
    e = energy(sol.sol(np.linspace(0.0, 2.0, 2001)))
    assert np.max(np.abs(e - energy(x0))) < 1e-6 * energy(x0)


def bump_response(m: FullCar, wheels: np.ndarray) -> np.ndarray:
    """Heave, pitch, roll over 2 s on a 3 cm raised-cosine bump (ω = 8π, 1 ≤ t ≤ 1.25 s)
    under the given wheels, all at the same time."""
    def road(t):
        on = 1.0 <= t <= 1.25
        z = 0.015 * (1 - np.cos(8 * np.pi * (t - 1.0))) if on else 0.0
        return wheels * z

    sol = solve_ivp(lambda t, x: m.rhs(t, x, ZERO4, road(t), ZERO4), (0.0, 2.0), np.zeros(14),
                    method="DOP853", rtol=1e-9, atol=1e-12, max_step=0.005,
                    t_eval=np.linspace(0.0, 2.0, 401))
    return sol.y[:3]


def test_symmetric_input_excites_no_roll_and_a_left_input_does():
    m = symmetric()
    heave, pitch, roll = bump_response(m, np.ones(4))
    assert np.max(np.abs(heave)) > 0.01
    assert np.max(np.abs(roll)) <= 1e-12 * np.max(np.abs(heave))
    heave, pitch, roll = bump_response(m, np.array([1.0, 0.0, 1.0, 0.0]))  # left wheels only
    assert np.max(np.abs(roll)) > 0.005  # rad
    assert roll[np.argmax(np.abs(roll))] < 0  # lifting the left side is φ < 0 in (1.7)


def test_offset_centre_of_mass_couples_heave_and_roll():
    """With the book's c = 0.7 ≠ d = 0.8 and equal springs left and right, an equal input
    under all four wheels rolls the body too (c·F_left ≠ d·F_right): a symmetric road is
    roll-free only for a laterally symmetric car."""
    heave, pitch, roll = bump_response(car(), np.ones(4))
    assert np.max(np.abs(roll)) > 1e-3  # rad; about 1.8e-3 against 21 mm of heave
