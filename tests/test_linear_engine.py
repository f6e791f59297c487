"""Exact discretisation against solve_ivp, batches, and the quarter car's physics."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.errors import SimulationDiverged
from suspctl.roads.bump import BumpSpec
from suspctl.roads.profile import time_grid
from suspctl.simulation.linear import simulate
from suspctl.vehicles.quarter_car import QuarterCarSpec

K_244 = 1e4 * np.array([[1.0098, 4.9655, -0.1896, 0.0909]])


def _car(**params):
    return QuarterCarSpec(model="quarter_car", preset="sect_2_1", params=params, g=9.8).build()


def _bump():
    return BumpSpec(type="bump", amplitude=0.06, length=5, speed=12.5, duration=2)


@pytest.mark.parametrize("K", [np.zeros((1, 4)), K_244], ids=["passive", "K(2.44)"])
def test_exact_discretisation_agrees_with_solve_ivp(K):
    plant = _car().linear_plant(Limits())
    cl = close_loop(plant, LinearController.static(K))
    dt = 1e-4
    t = time_grid(1.0, dt)  # the bump (0.4 s) and the response's largest swings after it
    bump = _bump()
    w = bump.profile(t, np.zeros(1)).zdot[:1]
    z = simulate(cl.A, cl.Bw, w, dt)

    def rhs(tt, x):
        return cl.A @ x + cl.Bw[:, 0] * bump.profile(np.array([tt]), np.zeros(1)).zdot[0, 0]

    ref = solve_ivp(rhs, (0, 1), np.zeros(4), t_eval=t, rtol=1e-11, atol=1e-13, max_step=dt)
    assert np.max(np.abs(z - ref.y)) < 1e-6 * np.max(np.abs(ref.y))


def test_batch_of_parameter_variants_equals_single_runs():
    dt = 1e-3
    t = time_grid(1.0, dt)
    w = _bump().profile(t, np.zeros(1)).zdot[:1]
    masses = np.linspace(250, 450, 7)
    plants = [_car(ms=float(m)).linear_plant(Limits()) for m in masses]
    A = np.stack([p.A for p in plants])
    E = np.stack([p.Bw for p in plants])
    batch = simulate(A, E, w, dt)
    for i, p in enumerate(plants):
        np.testing.assert_allclose(batch[i], simulate(p.A, p.Bw, w, dt), rtol=0, atol=1e-14)


def test_zero_input_stays_at_equilibrium():
    p = _car().linear_plant(Limits())
    z = simulate(p.A, p.Bw, np.zeros((1, 100)), 1e-3)
    assert np.all(z == 0)


def test_passive_natural_frequencies_match_the_two_mass_formula():
    """Undamped (cs = ct = 0): ω² are the roots of
    ms·mu·ω⁴ − (ks·mu + (ks + kt)·ms)·ω² + ks·kt = 0."""
    car = _car(cs=1e-12, ct=0.0)
    ms, mu, ks, kt = car.ms, car.mu, car.ks, car.kt
    roots = np.sort(np.roots([ms * mu, -(ks * mu + (ks + kt) * ms), ks * kt]).real)
    eig = np.linalg.eigvals(car.linear_plant(Limits()).A)
    omegas = np.sort(np.abs(eig.imag[eig.imag > 0]))
    np.testing.assert_allclose(omegas, np.sqrt(roots), rtol=1e-8)


def test_static_tire_deflection_is_the_tire_limit():
    car = _car()
    plant = car.linear_plant(Limits())
    assert plant.output("tire_deflection").signal.limit == pytest.approx(360 * 9.8 / 200000)


def test_divergence_is_reported_with_time():
    A = np.array([[1.0]])
    with pytest.raises(SimulationDiverged, match="by t ="):
        simulate(A, np.zeros((1, 1)), np.zeros((1, 20001)), 1e-3, z0=np.ones(1), bound=1e3)


def _held_problem():
    plant = _car().linear_plant(Limits())
    dt = 1e-3
    t = time_grid(1.0, dt)
    w = _bump().profile(t, np.zeros(1)).zdot[:1]
    return plant, dt, t, w


def test_held_feedback_matches_the_rk4_engine_for_sampling_and_delay():
    from suspctl.actuators.delayed import Delayed
    from suspctl.actuators.sampled import Sampled
    from suspctl.roads.profile import RoadProfile
    from suspctl.simulation.linear import simulate_held
    from suspctl.simulation.nonlinear import simulate as rk4
    from suspctl.vehicles.linear_adapter import LinearVehicle

    plant, dt, t, w = _held_problem()
    car = _car()
    model = LinearVehicle.of(car, Limits())
    road = RoadProfile(t, np.zeros((1, t.size)), w)
    law = LinearController.static(K_244)
    for actuator, kw in ((Sampled(0.01), {"hold_steps": 10}), (Delayed(0.005), {"delay_steps": 5})):
        x, u = simulate_held(plant.A, plant.B, plant.Bw, K_244, w, dt, **kw)
        ref = rk4(model, law, road, dt, actuator=actuator)
        scale = np.max(np.abs(ref.x))
        tol = 1e-6 if isinstance(actuator, Sampled) else 2e-3  # delay: held vs interpolated
        assert np.max(np.abs(x - ref.x)) < tol * scale, actuator
        assert np.max(np.abs(u - ref.applied)) < tol * 50 * np.max(np.abs(ref.applied))


def test_held_input_is_piecewise_constant_over_the_period():
    from suspctl.simulation.linear import simulate_held

    plant, dt, t, w = _held_problem()
    _, u = simulate_held(plant.A, plant.B, plant.Bw, K_244, w, dt, hold_steps=20)
    blocks = u[0, : (t.size // 20) * 20].reshape(-1, 20)
    assert np.all(blocks == blocks[:, :1])
    _, ud = simulate_held(plant.A, plant.B, plant.Bw, K_244, w, dt, delay_steps=7)
    assert np.all(ud[0, :7] == 0)
