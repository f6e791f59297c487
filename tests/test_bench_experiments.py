"""Sects. 4.1 and 5.2 through the pipeline, on shortened copies of their experiments: what
the laws guarantee by construction, the design checks, the law signals and claims."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from pydantic import ValidationError

import suspctl
from conftest import REPO
from suspctl.errors import ExperimentError
from suspctl.synthesis.nonlinear.pd_bench import PdBenchSpec

TSM = REPO / "experiments" / "ch4_1_terminal_sliding_mode.yaml"
MISMATCH = REPO / "experiments" / "ch4_1_model_mismatch.yaml"
ARC = REPO / "experiments" / "ch5_2_printed_bump.yaml"


def shortened(path, duration: float, controllers=None) -> dict:
    data = yaml.safe_load(path.read_text())
    for spec in data["inputs"].values():
        spec["duration"] = duration
    if controllers:
        data["controllers"] = {c: data["controllers"][c] for c in controllers}
    data["published"], data["claims"], data["report"] = [], [], {}
    return data


def test_an_exact_model_keeps_the_body_at_rest_whatever_the_road(write_experiment):
    """ms·z̈s = ms0·(un − c2·sig(x2)^α2 − c1·sig(x1)^α1) from rest: every term stays zero."""
    runs = suspctl.simulate(write_experiment(shortened(TSM, 1.0, ("tsm", "pd_cancelling"))))
    for c in ("tsm", "pd_cancelling"):
        run = runs[c]["sine"]
        assert np.abs(run.signals["heave"]).max() == 0.0
        assert np.abs(run.signals["stroke"]).max() > 1e-4  # the wheel does follow the road


def test_the_tsm_design_records_condition_4_12_and_its_law_signals(write_experiment):
    path = write_experiment(shortened(MISMATCH, 1.0, ("tsm",)))
    design = suspctl.synthesize(path)["tsm"]
    assert design.extras["condition_4_12"]["holds"]
    run = suspctl.simulate(path)["tsm"]["sine"]
    s = run.traces["s"]
    reaching = 5.0 * np.sign(run.state[1]) * np.abs(run.state[1]) ** 0.5625 \
        + 6.0 * np.sign(run.state[0]) * np.abs(run.state[0]) ** (9 / 23)
    np.testing.assert_allclose(s, run.signals["body_acc"] + reaching, rtol=1e-9, atol=1e-12)
    evaluation = suspctl.evaluate(path)
    assert evaluation.runs["tsm"]["sine"]["traces"]["s"]["peak"] == pytest.approx(np.abs(s).max())


def test_finite_time_beats_exponential_under_a_model_error(write_experiment):
    evaluation = suspctl.evaluate(write_experiment(shortened(MISMATCH, 3.0,
                                                             ("tsm", "pd_cancelling"))))
    settle = {c: evaluation.runs[c]["sine"]["heave"]["settling_time"]
              for c in ("tsm", "pd_cancelling")}
    assert settle["tsm"] < 1.0 < settle["pd_cancelling"]


def test_the_pd_structures_take_their_own_parameters():
    plain = {"type": "pd_bench", "structure": "plain", "kp": 6.0, "kd": 5.0}
    PdBenchSpec.model_validate(plain)
    with pytest.raises(ValidationError, match="no model"):
        PdBenchSpec.model_validate({**plain, "ms0": 2.2})
    with pytest.raises(ValidationError, match="needs ms0"):
        PdBenchSpec.model_validate({**plain, "structure": "cancelling"})


def test_bench_laws_refuse_another_vehicle(write_experiment, small_data):
    small_data["controllers"]["active"] = {"type": "pd_bench", "structure": "plain",
                                           "kp": 6.0, "kd": 5.0}
    with pytest.raises(ExperimentError, match="written for vehicle.model: quarter_car_nonlinear") as e:
        suspctl.synthesize(write_experiment(small_data))
    assert e.value.key == "controllers.active.type"


def test_the_saturated_laws_keep_the_limit_and_the_mass_estimate_its_range(write_experiment):
    runs = suspctl.simulate(write_experiment(shortened(ARC, 1.6, ("s2", "s3", "s2_ideal"))))
    for c in ("s2", "s3"):
        run = runs[c]["bump"]
        assert np.abs(run.applied).max() <= 4.0 + 1e-12
        assert np.abs(run.commanded).max() > 4.0  # they do saturate on the 3 cm bump
        estimate = run.traces["mass_estimate"]
        assert estimate.min() >= 2.0 and estimate.max() <= 3.0
    assert np.abs(runs["s2_ideal"]["bump"].applied).max() > 4.0


def test_from_rest_the_reference_is_zero_so_tr_changes_nothing(write_experiment):
    data = shortened(ARC, 1.3, ("s3",))
    data["controllers"]["s3_tr2"] = {**data["controllers"]["s3"], "settling_time": 2.0}
    runs = suspctl.simulate(write_experiment(data))
    np.testing.assert_array_equal(runs["s3"]["bump"].state, runs["s3_tr2"]["bump"].state)
    np.testing.assert_array_equal(runs["s3"]["bump"].traces["z1"],
                                  runs["s3"]["bump"].state[0])  # z1 = zs − yd, yd ≡ 0
