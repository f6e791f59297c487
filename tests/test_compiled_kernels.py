"""The RK4 engine's two ways to run one loop — compiled over the parts' kernels, or Python
over their protocol methods — give the same trajectories, for every shipped kind of law and
the actuators that have kernels; a part without a kernel (a Python law, a force the
kernels do not know) still runs."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from conftest import REPO, cached_design
from suspctl.actuators.chain import Chain
from suspctl.actuators.delayed import Delayed
from suspctl.actuators.faulty import Faulty
from suspctl.actuators.ideal import Ideal
from suspctl.actuators.sampled import Sampled
from suspctl.actuators.saturated import Saturated
from suspctl.config.loader import load_experiment
from suspctl.controllers.law import build
from suspctl.controllers.linear import LinearController
from suspctl.evaluation.self_powered import BRAKE, DRIVE, REGENERATION
from suspctl.roads.wheels import road_profile
from suspctl.simulation.closed_loop_run import initial_state
from suspctl.simulation.nonlinear import simulate
from suspctl.vehicles.linear_adapter import LinearVehicle


class Uncompiled:
    """A part with its kernel hidden: the engine falls back to its protocol methods."""

    def __init__(self, part):
        self._part = part

    def __getattr__(self, name):
        return getattr(self._part, name)

    def kernel(self):
        return None


class UncompiledActuator:
    def __init__(self, actuator):
        self.actuator = actuator

    def for_run(self, t, n_inputs):
        return Uncompiled(self.actuator.for_run(t, n_inputs))


def _loop(experiment: str, controller: str, tmp_path, duration: float = 0.6,
          overrides: tuple[str, ...] = ()):
    exp = load_experiment(REPO / "experiments" / experiment,
                          [f"inputs.{name}.duration={duration}" for name in
                           load_experiment(REPO / "experiments" / experiment).inputs]
                          + list(overrides))
    design = cached_design(exp, controller, tmp_path)
    car = exp.vehicle.build()
    if not hasattr(car, "rhs"):  # a linear vehicle, as the engine runs it
        car = LinearVehicle.of(car, exp.limits)
    name, spec = next(iter(exp.inputs.items()))
    road = road_profile(spec, car.wheel_positions, exp.simulation.dt)
    return (car, build(design.law, car), road, exp.simulation.dt,
            initial_state(car.state_names, exp.simulation.initial_state))


ACTUATORS = {
    "ideal": Ideal(),
    "saturated": Saturated(1500.0),
    "fault, delay, saturated": Chain(Faulty(0.2, effectiveness=(0.6, 1.0)), Delayed(0.001),
                                     Saturated(1500.0)),
    "sampled, saturated": Chain(Sampled(0.004), Saturated((800.0, 1200.0))),
    # Sect. 6.3's chain, one faulty actuator: fault 1 (the front one dead) from 0.2 s
    # instead of 6 s (a partial loss is in the chain above).
    "front stuck at 0 N": Faulty(0.2, stuck=(True, False), stuck_value=(0.0, 0.0)),
}


@pytest.mark.parametrize("actuator", ACTUATORS, ids=list(ACTUATORS))
@pytest.mark.parametrize(("experiment", "controller"), [
    ("ch4_2_adaptive_backstepping.yaml", "passive"),
    ("ch4_2_adaptive_backstepping.yaml", "abs_tr05"),
    ("ch5_1_saturated_arc.yaml", "s1"),  # friction forces, filtered reference, compensator
    ("ch6_3_fault_1.yaml", "a"),  # fault-tolerant ARC: α, β adapted
    ("ch6_3_fault_1.yaml", "c"),  # its traditional ARC: the fault sets collapsed
])
def test_compiled_and_python_runs_agree(experiment, controller, actuator, tmp_path):
    car, law, road, dt, x0 = _loop(experiment, controller, tmp_path)
    chain = ACTUATORS[actuator]
    compiled = simulate(car, law, road, dt, actuator=chain, x0=x0)
    python = simulate(Uncompiled(car), Uncompiled(law), road, dt,
                      actuator=UncompiledActuator(chain), x0=x0)
    for field in ("x", "xi", "commanded", "applied"):
        a, b = getattr(compiled, field), getattr(python, field)
        scale = np.max(np.abs(b), initial=1.0)
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12 * scale, err_msg=field)
    assert np.ptp(compiled.x[0]) > 1e-3  # the body moved
    if controller != "passive":
        assert np.ptp(compiled.xi) > 0  # the law's state moved


EARLY_BUMP = ("inputs.bump.start=0.02", "inputs.bump.end=0.27")
"""The raised-cosine bump of Ch. 7 moved into the shortened run."""


@pytest.mark.parametrize(("experiment", "controller"), [
    ("ch7_1_linear_through_eh.yaml", "k_eh_prop_1000"),  # linear plant, force loops
    ("ch7_1_linear_through_eh.yaml", "k_eh_comp_300"),
    ("ch7_1_hydraulic_backstepping.yaml", "s2_forces"),  # (7.6)-(7.7) through a force loop
    ("ch7_1_hydraulic_backstepping.yaml", "s3_filtered"),  # (7.9)-(7.10) on the valve
    ("ch7_2_bump.yaml", "arc"),  # (7.35)-(7.40), with the force-rate disturbance d0
    ("ch7_2_bump.yaml", "backstepping"),
])
def test_compiled_and_python_runs_agree_through_the_experiments_actuators(
        experiment, controller, shared_cache):
    """The actuator chain the experiment gives the controller (the electro-hydraulic one of
    (7.3), which reads the vehicle's stroke velocity), on the model the engine runs."""
    exp = load_experiment(REPO / "experiments" / experiment)
    early = EARLY_BUMP if exp.inputs["bump"].type == "raised_cosine" else ()
    compiled, _ = _agree_through_the_actuators(experiment, controller, shared_cache, 0.3,
                                               early)
    assert np.ptp(compiled.xa) > 1.0  # the hydraulic force moved (N)


@pytest.mark.parametrize("controller", ["tb3810_k_2_44", "self_powered_k_2_44"])
def test_compiled_and_python_runs_agree_through_the_regeneration_circuit(controller,
                                                                       shared_cache):
    """The DC motor and circuit of Sect. 8.3 (8.17)-(8.24) on the quarter car, for 1 s of
    ch8's ISO road: every mode of Table 8.1 and every switch state occur."""
    compiled, chain = _agree_through_the_actuators("ch8_self_powered.yaml", controller,
                                                   shared_cache, 1.0)
    motor, = chain.actuators
    n = compiled.commanded.shape[0]
    c = motor.circuit(compiled.xa[:n], compiled.commanded / motor.force_constant,
                      compiled.signals["stroke_velocity"][None])
    assert set(c.mode.ravel().tolist()) == {DRIVE, BRAKE, REGENERATION}
    assert np.any(c.polarity != 0) and np.any(~np.isfinite(c.resistor))
    assert np.any(np.isfinite(c.resistor) & (c.polarity == 0))  # shorted
    assert compiled.xa[n:, -1].min() > 0  # heat in R + Rvar (J)


def _agree_through_the_actuators(experiment, controller, cache, duration, overrides=()):
    """The run of ``controller`` through the experiment's actuator chain, compiled, and the
    chain, after checking that the run is compiled and agrees with the Python run."""
    exp = load_experiment(REPO / "experiments" / experiment)
    model, law, road, dt, x0 = _loop(experiment, controller, cache, duration=duration,
                                     overrides=overrides)
    chain = Chain(*(spec.build(exp.limits, model)
                    for spec in exp.controllers[controller].actuator))
    assert model.kernel() is not None and all(
        r.kernel() is not None for r in chain.for_run(road.t, len(model.actuator_names)).runs)
    compiled = simulate(model, law, road, dt, actuator=chain, x0=x0)
    python = simulate(Uncompiled(model), Uncompiled(law), road, dt,
                      actuator=UncompiledActuator(chain), x0=x0)
    for field in ("x", "xi", "xa", "commanded", "applied"):
        a, b = getattr(compiled, field), getattr(python, field)
        scale = np.max(np.abs(b), initial=1.0)
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12 * scale, err_msg=field)
    return compiled, chain


def test_a_python_law_runs_with_compiled_parts_around_it(tmp_path):
    """A law without a kernel (the protocol only) on the half car."""
    car, _, road, dt, x0 = _loop("ch4_2_adaptive_backstepping.yaml", "passive", tmp_path)

    class Skyhook:
        n_states = 0

        def initial_state(self):
            return np.zeros(0)

        def output(self, t, xi, x):
            return -1000.0 * np.array([x[1], x[1]])

        def derivative(self, t, xi, x, commanded, applied):
            return xi

    run = simulate(car, Skyhook(), road, dt, x0=x0)
    gain = LinearController.static(-1000.0 * np.eye(8)[[1, 1]])
    np.testing.assert_allclose(run.x, simulate(car, gain, road, dt, x0=x0).x, rtol=1e-9,
                               atol=1e-15)


def test_an_external_force_the_kernels_do_not_know_runs_in_python(tmp_path):
    car, law, road, dt, x0 = _loop("ch4_2_adaptive_backstepping.yaml", "passive", tmp_path)
    pushed = dataclasses.replace(car, friction_heave=lambda t: 100.0 * np.ones_like(t))
    assert pushed.kernel() is None
    run = simulate(pushed, law, road, dt, x0=x0)
    still = simulate(car, law, road, dt, x0=x0)
    assert run.signals["body_acc"][0] - still.signals["body_acc"][0] == pytest.approx(
        100.0 / car.M, rel=1e-9)
