"""The fixed-step RK4 engine: agreement with exact discretisation and solve_ivp, order of
convergence, controller states, actuators in the loop, divergence."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid, solve_ivp
from scipy.linalg import expm

from suspctl.actuators.chain import Chain
from suspctl.actuators.delayed import Delayed
from suspctl.actuators.faulty import Faulty
from suspctl.actuators.hydraulic import ElectroHydraulic
from suspctl.actuators.sampled import Sampled
from suspctl.actuators.saturated import Saturated
from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.errors import ExperimentError, SimulationDiverged
from suspctl.roads.bump import BumpSpec
from suspctl.roads.profile import RoadProfile, time_grid
from suspctl.simulation.linear import discretize
from suspctl.simulation.linear import simulate as simulate_linear
from suspctl.simulation.nonlinear import simulate
from suspctl.vehicles.linear_adapter import LinearVehicle
from suspctl.vehicles.quarter_car import QuarterCarSpec

K = 1e4 * np.array([[1.0098, 4.9655, -0.1896, 0.0909]])  # Sect. 2.1, u = K x
CAR = QuarterCarSpec(model="quarter_car", preset="sect_2_1").build()
MODEL = LinearVehicle.of(CAR, Limits())
PLANT = MODEL.plant
BUMP = BumpSpec(type="bump", amplitude=0.06, length=5.0, speed=12.5, start=0.1, duration=1.5)
X0 = np.array([0.02, -0.005, 0.1, -0.3])


class StateFeedback:
    """u = K x, no internal state."""

    n_states = 0

    def __init__(self, gain: np.ndarray = K):
        self.gain = gain

    def initial_state(self):
        return np.zeros(0)

    def output(self, t, xi, x):
        return self.gain @ x

    def derivative(self, t, xi, x, commanded, applied):
        return xi


class Integrator:
    """ξ̇ = x1, u = K x − k ξ."""

    n_states = 1
    k = 2e4

    def initial_state(self):
        return np.array([0.01])

    def output(self, t, xi, x):
        return K @ x - self.k * xi

    def derivative(self, t, xi, x, commanded, applied):
        return x[:1]


class WindupMeter(StateFeedback):
    """u = K x with ξ̇ = commanded − applied: ξ integrates the Δu anti-windup laws see."""

    n_states = 1

    def initial_state(self):
        return np.zeros(1)

    def derivative(self, t, xi, x, commanded, applied):
        return commanded - applied


def bump(dt: float, spec: BumpSpec = BUMP) -> RoadProfile:
    return spec.profile(time_grid(spec.duration, dt), np.zeros(1))


def bump_velocity(t: float) -> float:
    return BUMP.profile(np.array([t]), np.zeros(1)).zdot[0, 0]


def peak_error(x: np.ndarray, reference: np.ndarray) -> float:
    return np.max(np.abs(x - reference)) / np.max(np.abs(reference))


def test_agrees_with_exact_discretisation_on_a_bump():
    dt = 1e-4
    road = bump(dt)
    run = simulate(MODEL, StateFeedback(), road, dt)
    cl = close_loop(PLANT, LinearController.static(K))
    w = CAR.disturbance(road)
    z = simulate_linear(cl.A, cl.Bw, w, dt)
    assert peak_error(run.x, z) < 1e-10
    body_acc = (cl.C["body_acc"] @ z + cl.F["body_acc"] @ w)[0]
    assert peak_error(run.signals["body_acc"], body_acc) < 1e-9
    # u = K x to rounding: relative to the terms' magnitude |K| |x|, since near a zero
    # crossing of u the sum cancels and its rounding depends on the order of summation.
    assert np.all(np.abs(run.applied - K @ run.x) <= 1e-12 * (np.abs(K) @ np.abs(run.x)))


def test_agrees_with_solve_ivp_on_a_bump():
    dt = 1e-4
    road = bump(dt)
    run = simulate(MODEL, StateFeedback(), road, dt)
    Acl = PLANT.A + PLANT.B @ K
    ref = solve_ivp(lambda t, x: Acl @ x + PLANT.Bw[:, 0] * bump_velocity(t),
                    (0, road.t[-1]), np.zeros(4), t_eval=road.t, rtol=1e-10, atol=1e-14,
                    max_step=0.01, method="DOP853")
    assert peak_error(run.x, ref.y) < 1e-5


def _free_response_error(dt: float) -> float:
    road = RoadProfile(time_grid(1.0, dt), np.zeros((1, round(1.0 / dt) + 1)),
                       np.zeros((1, round(1.0 / dt) + 1)))
    run = simulate(MODEL, StateFeedback(), road, dt, x0=X0)
    Acl = PLANT.A + PLANT.B @ K
    exact = np.stack([expm(Acl * t) @ X0 for t in road.t], axis=1)
    return peak_error(run.x, exact)


def _bump_error(dt: float) -> float:
    road = bump(dt)
    run = simulate(MODEL, StateFeedback(), road, dt)
    cl = close_loop(PLANT, LinearController.static(K))
    return peak_error(run.x, simulate_linear(cl.A, cl.Bw, CAR.disturbance(road), dt))


@pytest.mark.parametrize("error", [_free_response_error, _bump_error],
                         ids=["free response", "bump vs first-order hold"])
def test_fourth_order_convergence(error):
    ratio = error(4e-3) / error(2e-3)
    assert 13 < ratio < 19, ratio


def test_controller_state_is_integrated():
    dt = 1e-4
    road = bump(dt)
    c = Integrator()
    run = simulate(MODEL, c, road, dt, x0=X0)
    A, B, E = PLANT.A, PLANT.B[:, 0], PLANT.Bw[:, 0]

    def f(t, z):
        x, xi = z[:4], z[4]
        u = (K @ x)[0] - c.k * xi
        return np.concatenate([A @ x + B * u + E * bump_velocity(t), x[:1]])

    ref = solve_ivp(f, (0, road.t[-1]), np.concatenate([X0, c.initial_state()]),
                    t_eval=road.t, rtol=1e-10, atol=1e-14, max_step=0.01, method="DOP853")
    assert peak_error(run.x, ref.y[:4]) < 1e-5
    assert peak_error(run.xi, ref.y[4:]) < 1e-5
    assert np.ptp(run.xi) > 1e-3  # the state did move


def test_saturation_clips_the_applied_force_and_reports_the_difference():
    dt = 1e-4
    road = bump(dt)
    umax = 300.0
    run = simulate(MODEL, WindupMeter(), road, dt, actuator=Saturated(umax))
    assert np.max(np.abs(run.applied)) <= umax
    assert np.max(np.abs(run.commanded)) > 1.5 * umax
    np.testing.assert_array_equal(run.applied, np.clip(run.commanded, -umax, umax))
    assert np.max(np.abs(run.signals["force"])) <= umax
    # ξ = ∫(commanded − applied) dt: derivative() saw Δu ≠ 0.
    integral = cumulative_trapezoid(run.commanded[0] - run.applied[0], run.t, initial=0)
    assert np.max(np.abs(run.xi)) > 1.0
    np.testing.assert_allclose(run.xi[0], integral, atol=1e-3 * np.max(np.abs(integral)))
    assert np.all(simulate(MODEL, WindupMeter(), road, dt).xi == 0)


@pytest.mark.parametrize(("fault", "expected"), [
    (Faulty(0.5, effectiveness=0.6), lambda u: 0.6 * u),
    (Faulty(0.5, stuck=True, stuck_value=150.0), lambda u: np.full_like(u, 150.0)),
], ids=["loss of effectiveness", "stuck"])
def test_fault_switches_on_at_its_time(fault, expected):
    dt = 1e-3
    road = bump(dt)
    run = simulate(MODEL, StateFeedback(), road, dt, actuator=fault)
    before = run.t < 0.5 - 1e-12
    np.testing.assert_array_equal(run.applied[:, before], run.commanded[:, before])
    np.testing.assert_allclose(run.applied[:, ~before], expected(run.commanded[:, ~before]),
                               rtol=1e-15)
    assert np.any(run.applied[:, ~before] != run.commanded[:, ~before])


def test_delay_applies_the_command_of_d_earlier():
    dt, d = 1e-3, 5e-3
    m = round(d / dt)
    run = simulate(MODEL, StateFeedback(), bump(dt), dt, actuator=Delayed(d))
    np.testing.assert_array_equal(run.applied[:, :m], 0.0)
    np.testing.assert_array_equal(run.applied[:, m:], run.commanded[:, :-m])
    assert np.max(np.abs(run.commanded)) > 100  # the comparison is not of zeros


def test_delayed_then_saturated_chain():
    dt, d, umax = 1e-3, 2e-2, 300.0
    m = round(d / dt)
    run = simulate(MODEL, StateFeedback(), bump(dt), dt,
                   actuator=Chain(Delayed(d), Saturated(umax)))
    np.testing.assert_array_equal(run.applied[:, m:], np.clip(run.commanded[:, :-m], -umax, umax))
    assert np.max(np.abs(run.commanded)) > umax


def test_sample_and_hold_is_piecewise_constant_over_each_period():
    dt, h = 1e-3, 1e-2
    p = round(h / dt)
    run = simulate(MODEL, StateFeedback(), bump(dt), dt, actuator=Sampled(h))
    k = np.arange(run.t.size)
    np.testing.assert_array_equal(run.applied, run.commanded[:, (k // p) * p])
    assert np.any(np.diff(run.applied[0]) != 0)


def test_sample_and_hold_matches_the_exact_zero_order_hold():
    """u = K x(t_j) held over [t_j, t_j + h): x_{j+1} = Φ x_j + Γ0 K x_j exactly."""
    dt, h = 2.5e-4, 1e-2
    p = round(h / dt)
    N = 100 * p + 1
    road = RoadProfile(np.arange(N) * dt, np.zeros((1, N)), np.zeros((1, N)))
    run = simulate(MODEL, StateFeedback(), road, dt, actuator=Sampled(h), x0=X0)
    Phi, G0, _ = discretize(PLANT.A, PLANT.B, h)
    x = [X0]
    for _ in range(100):
        x.append((Phi + G0 @ K) @ x[-1])
    assert peak_error(run.x[:, ::p], np.array(x).T) < 1e-8


def test_hydraulic_force_decays_with_the_valve_closed():
    """x_v = 0 and Δẏ = 0 in (7.3): Ḟ = −βF."""
    dt = 1e-3
    eh = ElectroHydraulic.from_fluid(
        bulk_modulus=700e6, total_volume=1.2e-3, stroke_velocity=lambda x: np.zeros(1),
        n_states=1, area=0.006, mu=2.32e8, supply_pressure=5e6, ctp=4e-13,
        initial_force=1000.0)
    closed = StateFeedback(np.zeros((1, 4)))
    run = simulate(MODEL, closed, bump(dt), dt, actuator=eh)
    np.testing.assert_array_equal(run.commanded, 0.0)
    np.testing.assert_allclose(run.xa[0], 1000.0 * np.exp(-eh.beta * run.t), rtol=1e-10)
    np.testing.assert_array_equal(run.applied, run.xa)
    assert run.xa[0, -1] < 0.5 * run.xa[0, 0]  # β ≈ 0.93 1/s: it did decay


class ForceReader:
    """Commands a closed valve and records, at every stage, the force it is shown."""

    n_states = 0
    reads_actuator = True

    def __init__(self):
        self.seen = []

    def initial_state(self):
        return np.zeros(0)

    def output(self, t, xi, x, measured):
        self.seen.append((t, measured.copy()))
        return np.zeros(1)

    def derivative(self, t, xi, x, commanded, applied):
        return xi


def test_a_law_that_reads_the_actuator_sees_the_force_state_through_the_chain():
    """The measured force is the hydraulic state F, then scaled by a fault after it."""
    dt = 1e-3
    eh = ElectroHydraulic.from_fluid(
        bulk_modulus=700e6, total_volume=1.2e-3, stroke_velocity=lambda x: np.zeros(1),
        n_states=1, area=0.006, mu=2.32e8, supply_pressure=5e6, ctp=4e-13,
        initial_force=1000.0)
    reader = ForceReader()
    run = simulate(MODEL, reader, bump(dt), dt, actuator=Chain(eh, Faulty(0.0, 0.5)))
    stages = dict(reader.seen)  # the last read at each stage time
    assert stages[dt] == pytest.approx(0.5 * run.xa[:, 1])
    last_t, last = reader.seen[-1]
    assert last_t == run.t[-1] and last == pytest.approx(0.5 * run.xa[:, -1])
    with pytest.raises(ValueError, match="does not measure"):
        simulate(MODEL, ForceReader(), bump(dt), dt, actuator=Saturated(100.0))


def test_delay_off_the_step_grid_is_rejected():
    with pytest.raises(ExperimentError, match="whole number"):
        simulate(MODEL, StateFeedback(), bump(1e-3), 1e-3, actuator=Delayed(2.5e-3))


def test_road_off_the_step_grid_is_rejected():
    with pytest.raises(ValueError, match="step grid"):
        simulate(MODEL, StateFeedback(), bump(1e-3), 2e-3)


def test_unstable_loop_diverges_naming_the_time():
    with pytest.raises(SimulationDiverged, match=r"exceeded the bound 1 by t = 0\.\d+ s"):
        simulate(MODEL, StateFeedback(-K), bump(1e-3), 1e-3, bound=1.0)


def test_non_finite_state_diverges_naming_the_time():
    class Breaks(StateFeedback):
        def output(self, t, xi, x):
            return np.full(1, np.nan) if t >= 0.3 else self.gain @ x

    with pytest.raises(SimulationDiverged, match=r"non-finite by t = 0\.3 s"):
        simulate(MODEL, Breaks(), bump(1e-3), 1e-3)
