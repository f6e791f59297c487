"""The pipeline's two engines agree where both apply, and the RK4 path carries nonlinear
models, initial states, actuator chains and per-wheel road scales."""

from __future__ import annotations

import numpy as np
import pytest

import suspctl
from quick_figures import one_pixel_figures  # noqa: F401 (fixture)
from suspctl.errors import ExperimentError
from suspctl.reporting.diff import diff

FULL_CAR = {
    "name": "fc", "title": "full car",
    "vehicle": {"model": "full_car", "preset": "sect_7_2"},
    "controllers": {"passive": {"type": "passive"}},
    "inputs": {"bump": {"type": "raised_cosine", "height": 0.04, "omega": 25.132741228718345,
                        "speed": 20.0, "duration": 2.0, "wheel_scale": [1, 0.75, 1, 0.75]}},
    "evaluation": {"n_frequencies": 200},
}


def test_exact_and_rk4_agree_on_the_linear_full_car(write_experiment):
    path = write_experiment(FULL_CAR)
    exact = suspctl.evaluate(path)
    rk4 = suspctl.evaluate(path, overrides=["simulation.engine=rk4"])
    differences = diff({"runs": exact.runs}, {"runs": rk4.runs}, rtol=1e-5, atol=1e-9)
    assert [d.path for d in differences] == ["runs.passive.bump.engine"]
    roll = exact.runs["passive"]["bump"]["roll_acc"]["rms"]
    assert roll > 0  # the left bump is higher: the body rolls


def test_half_car_runs_on_rk4_from_an_initial_state(write_experiment):
    data = {**FULL_CAR, "vehicle": {"model": "half_car", "preset": "sect_4_2", "g": 9.8},
            "simulation": {"initial_state": {"zc": 0.03, "phi": 0.03}}}
    data["inputs"] = {"sine": {"type": "sine", "amplitude": 0.03, "frequency": 3,
                               "duration": 1.0, "speed": 20.0}}
    runs = suspctl.simulate(write_experiment(data))
    run = runs["passive"]["sine"]
    assert run.engine == "rk4"
    assert run.state[0, 0] == pytest.approx(0.03)


def test_unknown_initial_state_names_the_key(write_experiment):
    data = {**FULL_CAR, "simulation": {"initial_state": {"zz": 1.0}}}
    with pytest.raises(ExperimentError) as e:
        suspctl.simulate(write_experiment(data))
    assert e.value.key == "simulation.initial_state.zz"


def test_saturated_actuator_clips_the_applied_force(write_experiment, small_data):
    small_data["controllers"]["active"]["actuator"] = [{"type": "saturated", "force_max": 500}]
    runs = suspctl.simulate(write_experiment(small_data))
    run = runs["active"]["bump"]
    assert run.engine == "rk4" and runs["passive"]["bump"].engine == "exact"
    assert abs(run.applied).max() <= 500 + 1e-9
    assert abs(run.commanded).max() > 500


def test_wheel_scale_needs_one_entry_per_wheel(write_experiment):
    data = {**FULL_CAR}
    data["inputs"] = {"bump": {**FULL_CAR["inputs"]["bump"], "wheel_scale": [1, 1]}}
    with pytest.raises(ExperimentError) as e:
        suspctl.simulate(write_experiment(data))
    assert e.value.key == "inputs.bump.wheel_scale"


@pytest.mark.usefixtures("one_pixel_figures")  # the figure's name is what is checked
def test_variants_run_every_controller_on_each_vehicle(write_experiment, small_data):
    small_data["variants"] = {"heavy": {"ms": 384.0}, "light": {"ms": 256.0}}
    path = write_experiment(small_data)
    metrics = suspctl.evaluate(path)
    runs = metrics.runs["passive"]
    assert set(runs) == {"bump", "road", "bump@heavy", "bump@light", "road@heavy", "road@light"}
    assert runs["bump@heavy"]["body_acc"]["rms"] != runs["bump"]["body_acc"]["rms"]
    variants = metrics.controllers["active"].certificate.variants
    assert set(variants) == {"heavy", "light"} and variants["heavy"].stable
    folder = suspctl.report(path, out="variants")
    assert (folder / "figures" / "response_bump_at_heavy.png").exists()


def test_variant_of_an_unknown_parameter_is_a_config_error(write_experiment, small_data):
    small_data["variants"] = {"heavy": {"mass": 384.0}}
    with pytest.raises(ExperimentError, match="variants.heavy.mass"):
        suspctl.evaluate(write_experiment(small_data))
    small_data["variants"] = {"heavy": {"ms": -1.0}}
    with pytest.raises(ExperimentError, match="variants.heavy.ms"):
        suspctl.evaluate(write_experiment(small_data))


def test_wheelbase_delay_can_be_switched_off(write_experiment):
    data = {**FULL_CAR, "vehicle": {"model": "half_car", "preset": "sect_4_2", "g": 9.8}}
    data["inputs"] = {"sine": {"type": "sine", "amplitude": 0.03, "frequency": 3,
                               "duration": 0.5, "wheelbase_delay": False}}
    run = suspctl.simulate(write_experiment(data))["passive"]["sine"]
    assert (run.road_z[0] == run.road_z[1]).all()
    data["inputs"]["sine"]["wheelbase_delay"] = True
    with pytest.raises(ExperimentError, match="speed"):
        suspctl.simulate(write_experiment(data))


@pytest.mark.parametrize("actuator", [{"type": "sampled", "period": 0.01},
                                      {"type": "delayed", "delay": 0.004}])
def test_held_actuators_run_exactly_and_agree_with_rk4(write_experiment, small_data, actuator):
    small_data["controllers"]["active"]["actuator"] = [actuator]
    small_data["simulation"]["dt"] = 0.001
    path = write_experiment(small_data)
    exact = suspctl.simulate(path)["active"]["bump"]
    rk4 = suspctl.simulate(path, overrides=["simulation.engine=rk4"])["active"]["bump"]
    assert exact.engine == "exact" and rk4.engine == "rk4"
    acc = exact.signals["body_acc"]
    tol = 1e-5 if actuator["type"] == "sampled" else 5e-3
    assert np.max(np.abs(acc - rk4.signals["body_acc"])) < tol * np.max(np.abs(acc))
