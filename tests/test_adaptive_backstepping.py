"""Sect. 4.2: the quartic reference, the exact-cancellation property, the constraints the
book claims and the step-size independence of the reported RMS values."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

import suspctl
from conftest import REPO
from suspctl.controllers.nonlinear.reference import QuarticReference

EXPERIMENT = REPO / "experiments" / "ch4_2_adaptive_backstepping.yaml"


def experiment(duration: float, controllers: tuple[str, ...]) -> dict:
    data = yaml.safe_load(EXPERIMENT.read_text())
    data["controllers"] = {c: data["controllers"][c] for c in controllers}
    data["inputs"]["sine"]["duration"] = duration
    data["published"] = []
    return data


@pytest.mark.parametrize("x0, v0, Tr", [(0.03, 0.0, 0.5), (0.03, 0.0, 2.0), (-0.02, 0.1, 1.0)])
def test_reference_reaches_zero_at_Tr_with_zero_velocity(x0, v0, Tr):
    ref = QuarticReference([x0], [v0], Tr)
    x, v, a = ref(0.0)
    assert (x[0], v[0]) == pytest.approx((x0, v0))
    for t in (Tr, Tr + 0.3):
        assert np.abs(np.concatenate(ref(t))).max() < 1e-12
    # ẋ_r and ẍ_r are the derivatives of x_r (central differences)
    h = 1e-6
    for t in np.linspace(0.05, 0.95, 7) * Tr:
        (x_minus, v_minus, _), (x_plus, v_plus, _) = ref(t - h), ref(t + h)
        assert ref(t)[1][0] == pytest.approx((x_plus[0] - x_minus[0]) / (2 * h), rel=1e-6)
        assert ref(t)[2][0] == pytest.approx((v_plus[0] - v_minus[0]) / (2 * h), rel=1e-5)
    if v0 == 0:
        s = 0.4
        assert ref(s * Tr)[0][0] == pytest.approx(x0 * (1 - s) ** 3 * (1 + 3 * s))


def test_the_reference_over_a_record_is_the_reference_at_each_time():
    """QuarticReference.over, one call for a run's samples (the law signals' tracking
    errors), gives x_r at each time to the last bit, before, at and after Tr."""
    ref = QuarticReference([0.03, -0.02], [0.0, 0.1], 1.0)
    t = np.arange(2401) * 5e-4  # 0 … 1.2 s
    np.testing.assert_array_equal(ref.over(t), np.column_stack([ref(tk)[0] for tk in t]))


def test_exact_estimates_make_the_body_follow_the_reference(write_experiment):
    """θ̂ = θ: the acceleration is the reference's own, whatever the road does."""
    data = experiment(2.0, ("abs_tr1",))
    data["controllers"]["abs_tr1"]["mass"] = {"range": [1000.0, 1300.0], "initial": 1200.0, "rate": 0.001}
    data["controllers"]["abs_tr1"]["inertia"] = {"range": [500.0, 700.0], "initial": 600.0, "rate": 0.001}
    run = suspctl.simulate(write_experiment(data))["abs_tr1"]["sine"]
    ref = QuarticReference([0.03, 0.03], [0.0, 0.0], 1.0)
    acc = np.array([ref(t)[2] for t in run.t]).T
    for k, name in enumerate(("body_acc", "pitch_acc")):
        assert np.abs(run.signals[name] - acc[k]).max() < 2e-3 * np.abs(acc[k]).max()


def test_constraint_ratios_stay_below_one(write_experiment):
    """Sect. 4.2.3: strokes below 0.1 m, forces below 5000 N, dynamic tire loads below the
    static loads (4.50)–(4.53), for every Tr."""
    metrics = suspctl.evaluate(write_experiment(experiment(2.5, ("abs_tr05", "abs_tr1",
                                                                 "abs_tr2"))))
    for name, runs in metrics.runs.items():
        run = runs["sine"]
        for signal in ("stroke_front", "stroke_rear", "force_front", "force_rear",
                       "tire_load_front", "tire_load_rear"):
            assert run[signal]["peak_ratio"] < 1, (name, signal)
    assert metrics.runs["abs_tr2"]["sine"]["stroke_front"]["peak_ratio"] > 0.9  # not vacuous


def test_halving_the_step_changes_the_rms_by_less_than_half_a_percent(write_experiment):
    data = experiment(2.0, ("passive", "abs_tr05"))
    coarse = suspctl.evaluate(write_experiment(data, "coarse.yaml"))
    data["simulation"]["dt"] = 0.0005
    fine = suspctl.evaluate(write_experiment(data, "fine.yaml"))
    for c in ("passive", "abs_tr05"):
        for signal in ("body_acc", "pitch_acc"):
            a, b = (m.runs[c]["sine"][signal]["rms"] for m in (coarse, fine))
            assert abs(a - b) < 0.005 * b, (c, signal)
