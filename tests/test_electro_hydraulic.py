"""The electro-hydraulic actuator (7.3)/(7.27) as an experiment's actuator: its spec, its
static force balance, the hydraulic natural frequency, the orifice root at both valve
signs, the force loop for force-commanding laws and the step it needs."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from suspctl.actuators.hydraulic_spec import STEP_PER_RATE, ElectroHydraulicSpec, fastest_rate
from suspctl.errors import ExperimentError

FLUID = dict(area=0.006, flow_gain=2.32e8, supply_pressure=5e6, bulk_modulus=700e6,
             total_volume=1.2e-3, leakage=4e-13)


def spec(**kw) -> ElectroHydraulicSpec:
    return ElectroHydraulicSpec(type="electro_hydraulic", **{**FLUID, **kw})


class OnGround:
    """A mass M on one actuator against fixed ground: x = [z, ż], Δẏ = ż, M z̈ = F."""

    state_names = ("z", "z_dot")
    actuator_names = ("u",)
    wheel_positions = ((0.0, 0.0),)

    def __init__(self, mass: float):
        self.mass = mass

    def stroke_velocity(self, x):
        return x[1:2]

    def rhs(self, t, x, u, zr, zr_dot):
        return np.array([x[1], u[0] / self.mass])


def test_static_force_balance_leakage_against_valve_flow():
    """At rest with x_v held, Ḟ = 0 where βF = Aμx_v√(Ps − F/A): squared,
    β²F² + (Aμx_v)²F/A − (Aμx_v)²Ps = 0, the positive root; the force is pulled back to it
    from either side."""
    eh = spec(command="valve_opening").build(None, OnGround(1200.0))
    xv = np.array([2e-7])
    k = eh.area * eh.mu * xv[0]
    a, b, c = eh.beta**2, k**2 / eh.area, -(k**2) * eh.supply_pressure
    F = (-b + np.sqrt(b * b - 4 * a * c)) / (2 * a)
    assert 0 < F / eh.area < eh.supply_pressure
    rest = np.zeros(2)
    assert abs(eh.derivative(0.0, np.array([F]), xv, rest)[0]) < 1e-9 * eh.beta * F
    assert eh.derivative(0.0, np.array([0.9 * F]), xv, rest)[0] > 0
    assert eh.derivative(0.0, np.array([1.1 * F]), xv, rest)[0] < 0


@pytest.mark.parametrize("mass", [1200.0, 100.0, 25.0])
def test_hydraulic_natural_frequency_is_the_oil_column_on_the_mass(mass):
    """Valve closed: M z̈ = F, Ḟ = −βF − αA²ż, so λ² + βλ + αA²/M = 0 and
    |λ| = √(αA²/M) = √(4βe·A²/(Vt·M))."""
    model = OnGround(mass)
    eh = spec(command="valve_opening").build(None, model)
    expected = np.sqrt(4 * 700e6 * 0.006**2 / (1.2e-3 * mass))
    assert fastest_rate(model, eh) == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("sign", [1.0, -1.0])
@pytest.mark.parametrize("load", [2e6, -3e6])
def test_orifice_square_root_at_both_valve_signs(sign, load):
    """Aμx_v√(Ps − sgn(x_v)·P_L): an opening valve sees Ps − P_L, a closing one Ps + P_L."""
    eh = spec(command="valve_opening").build(None, OnGround(1200.0))
    F, xv = np.array([load * 0.006]), np.array([sign * 1e-4])
    flow = eh.derivative(0.0, F, xv, np.zeros(2)) + eh.beta * F
    expected = 0.006 * 2.32e8 * xv * np.sqrt(5e6 - sign * load)
    np.testing.assert_allclose(flow, expected, rtol=1e-12)


def test_force_loop_tracks_with_its_bandwidth_at_zero_load():
    """command: force: x_v = ωf(F* − F)/(Aμ√Ps), so at P_L = 0, Δẏ = 0 the force moves at
    ωf·F* (plus nothing from leakage) and the valve opening is the formula's."""
    eh = spec(command="force", force_loop="proportional", force_loop_bandwidth=300.0).build(None, OnGround(1200.0))
    rate = eh.derivative(0.0, np.zeros(1), np.array([1000.0]), np.zeros(2))
    assert rate[0] == pytest.approx(300.0 * 1000.0, rel=1e-12)
    assert eh.valve_opening(np.array([1000.0]), np.array([400.0]), np.zeros(2))[0] == pytest.approx(
        300.0 * 600.0 / (0.006 * 2.32e8 * np.sqrt(5e6)), rel=1e-12)


@pytest.mark.parametrize("load", [3e6, -4e6])
def test_compensated_force_loop_is_a_first_order_lag_at_any_load_and_stroke_velocity(load):
    """Sect. 7.1's inner structure with the actuator's own constants cancels leakage, oil
    column and orifice: Ḟ = ωf(F* − F) at P_L = 3 MPa or −4 MPa, Δẏ = 0.2 m/s."""
    eh = spec(command="force", force_loop="compensated",
              force_loop_bandwidth=300.0).build(None, OnGround(1200.0))
    F, x = np.array([load * 0.006]), np.array([0.0, 0.2])
    rate = eh.derivative(0.0, F, np.array([1000.0]), x)
    assert rate[0] == pytest.approx(300.0 * (1000.0 - F[0]), rel=1e-10)


def test_compensated_loop_inverts_at_most_the_floor_of_the_drop():
    """Beyond the supply pressure in the flow's direction the opening is that for
    min_drop·Ps: finite, and the force still moves towards the command."""
    eh = spec(command="force", force_loop="compensated",
              force_loop_bandwidth=300.0).build(None, OnGround(1200.0))
    F = np.array([6e6 * 0.006])
    xv = eh.valve_opening(np.array([50e3]), F, np.zeros(2))
    flow = 300.0 * (50e3 - F[0]) + eh.beta * F[0]
    assert xv[0] == pytest.approx(flow / (0.006 * 2.32e8 * np.sqrt(0.01 * 5e6)), rel=1e-12)


def test_the_force_loop_goes_with_command_force_only():
    with pytest.raises(ValueError, match="exactly when command: force"):
        spec(command="force", force_loop="proportional")
    with pytest.raises(ValueError, match="exactly when command: force"):
        spec(command="force", force_loop_bandwidth=100.0)
    with pytest.raises(ValueError, match="exactly when command: force"):
        spec(command="valve_opening", force_loop="compensated", force_loop_bandwidth=100.0)


def test_a_step_too_large_for_the_hydraulic_mode_is_refused():
    """The lightest mass sets the limit: STEP_PER_RATE/√(αA²/m) for a mass on the ground."""
    from suspctl.simulation.closed_loop_run import run_closed_loop

    model = OnGround(25.0)
    s = spec(command="force", force_loop="proportional", force_loop_bandwidth=100.0)
    largest, reason = s.max_step(model, s.build(None, model))
    rate = fastest_rate(model, s.build(None, model))
    assert largest == pytest.approx(STEP_PER_RATE / rate) and "Hz" in reason
    sim = SimpleNamespace(dt=1.01 * largest, engine="rk4", initial_state={},
                          divergence_bound=1e3)
    with pytest.raises(ExperimentError, match="too large") as err:
        run_closed_loop(model, None, None, [s], None, sim)
    assert err.value.key == "simulation.dt"


def test_experiment_runs_a_linear_gain_through_hydraulic_actuators(write_experiment,
                                                                   small_data, tmp_path):
    """The quarter car's given gain behind a force-loop EH actuator: runs on RK4 at a step
    below the limit, delivers the force state, and a coarse step is a bad input."""
    from suspctl import simulate

    small_data["controllers"]["active"]["actuator"] = [
        {"type": "electro_hydraulic", **FLUID, "command": "force",
         "force_loop": "proportional", "force_loop_bandwidth": 200.0}]
    small_data["inputs"] = {"bump": small_data["inputs"]["bump"]}
    small_data["simulation"] = {"dt": 2e-4}
    runs = simulate(write_experiment(small_data), cache_dir=tmp_path / "cache")
    run = runs["active"]["bump"]
    assert run.engine == "rk4"
    np.testing.assert_array_equal(run.applied, run.actuator_state)
    assert np.abs(run.applied).max() > 100.0  # it did push
    small_data["simulation"] = {"dt": 2e-3}
    with pytest.raises(ExperimentError, match="simulation.dt"):
        simulate(write_experiment(small_data, "coarse.yaml"), cache_dir=tmp_path / "cache")


def test_a_valve_opening_is_not_drawn_as_a_commanded_force():
    """The report draws u* beside the applied force only where the command is a force."""
    from suspctl.artifacts.run import Run
    from suspctl.stages.report import _with_commanded
    from suspctl.vehicles.signals import Kind, Signal

    t = np.arange(3.0)
    run = Run(t=t, road_z=t[None], road_zdot=t[None], engine="rk4", state=t[None],
              signals={"force": np.ones(3)}, applied=np.ones((1, 3)),
              commanded=np.full((1, 3), 1e-5))
    meta = {"force": Signal("force", "u", "N", Kind.FORCE)}
    drawn, drawn_meta = _with_commanded({"valve": run, "force": run}, meta,
                                        frozenset({"valve"}))
    assert "force*" in drawn["force"] and "force*" in drawn_meta
    np.testing.assert_array_equal(drawn["valve"]["force*"], run.signals["force"])  # as applied
    assert spec(command="valve_opening").takes_force is False
    assert spec(command="force", force_loop="compensated",
                force_loop_bandwidth=10.0).takes_force is True


def test_separate_responses_draw_each_controller_alone(write_experiment, small_data, tmp_path):
    from suspctl import report

    small_data["inputs"] = {"bump": small_data["inputs"]["bump"]}
    small_data["report"] = {"separate_responses": True}
    out = report(write_experiment(small_data), out=tmp_path / "r", cache_dir=tmp_path / "c")
    figures = {p.name for p in (Path(out) / "figures").iterdir()}
    assert {"response_bump.png", "response_bump_passive.png",
            "response_bump_active.png"} <= figures


def quarter_car():
    from suspctl.limits import Limits
    from suspctl.vehicles.linear_adapter import LinearVehicle
    from suspctl.vehicles.quarter_car import PRESETS, QuarterCar

    limits = Limits(stroke_max=0.1, force_max=2500.0)
    return LinearVehicle.of(QuarterCar(g=9.8, **PRESETS["sect_2_1"]), limits), limits


@pytest.mark.parametrize("loop", [{"command": "valve_opening"},
                                  {"command": "force", "force_loop": "proportional",
                                   "force_loop_bandwidth": 300.0},
                                  {"command": "force", "force_loop": "compensated",
                                   "force_loop_bandwidth": 300.0}])
def test_the_linearised_loop_has_the_modes_of_the_nonlinear_actuator_at_rest(loop):
    """The augmented [x; F] matrix of hydraulic_loop against the finite-difference
    Jacobian of the model with the actuator (7.3) at rest: the same eigenvalues."""
    from suspctl.actuators.hydraulic_loop import with_actuator

    model, _ = quarter_car()
    s = spec(**loop)
    eh = s.build(None, model)
    A = with_actuator(model.plant, eh).A
    assert np.max(np.abs(np.linalg.eigvals(A))) == pytest.approx(fastest_rate(model, eh),
                                                                  rel=1e-6)


def test_a_fast_compensated_loop_responds_as_the_ideal_actuator():
    """ωf → ∞: the lag vanishes and the loop response is the ideal one; at ωf = 300 1/s
    it is not (the lag shows in the 4–8 Hz band)."""
    from suspctl.controllers.closed_loop import close_loop
    from suspctl.controllers.linear import LinearController
    from suspctl.evaluation.frequency import response

    model, _ = quarter_car()
    law = LinearController.static(np.array([[10098.0, 49655.0, -1896.0, 909.0]]))
    f = np.array([1.0, 5.0, 10.0])
    ideal = response(close_loop(model.plant, law), "body_acc", f)
    fast = spec(command="force", force_loop="compensated", force_loop_bandwidth=1e7)
    slow = spec(command="force", force_loop="compensated", force_loop_bandwidth=300.0)
    np.testing.assert_allclose(fast.loop_response(model.plant, law, "body_acc", f), ideal,
                               rtol=1e-4)
    lagged = slow.loop_response(model.plant, law, "body_acc", f)
    assert np.max(np.abs(lagged - ideal) / np.abs(ideal)) > 1e-3


def test_a_valve_opening_is_not_compared_with_the_force_it_makes():
    """The actuator account (time limited, peak commanded and applied force, N) is kept
    for a force command only: a valve opening (m) differs from the force at every step."""
    from suspctl.artifacts.run import Run
    from suspctl.stages.evaluate import _run_metrics
    from suspctl.vehicles.signals import Kind, Signal

    t = np.arange(3.0) * 1e-3
    run = Run(t=t, road_z=t[None], road_zdot=t[None], engine="rk4", state=t[None],
              signals={"force": np.ones(3)}, applied=np.ones((1, 3)),
              commanded=np.full((1, 3), 1e-5))
    meta = {"force": Signal("force", "u", "N", Kind.FORCE)}
    valve = _run_metrics(run, [spec(command="valve_opening")], meta, None, 1e-3, {})
    force = _run_metrics(run, [spec(command="force", force_loop="compensated",
                                    force_loop_bandwidth=10.0)], meta, None, 1e-3, {})
    assert "actuator" not in valve
    assert force["actuator"]["peak_commanded"] == 1e-5 and force["actuator"]["time_limited"] > 0
