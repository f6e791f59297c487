"""Sect. 2.1: the constrained entire-frequency H∞ design and the certification of a gain."""

from __future__ import annotations

import numpy as np
import pytest

import suspctl
from conftest import design, law_of
from quick_figures import one_pixel_figures  # noqa: F401 (fixture)
from suspctl.controllers.closed_loop import close_loop
from suspctl.errors import ExperimentError, SynthesisFailed
from suspctl.evaluation.frequency import hinf_norm
from suspctl.limits import Limits
from suspctl.synthesis.lmi.entire_hinf import EntireHinfSpec
from suspctl.vehicles.quarter_car import QuarterCarSpec

LIMITS = Limits(stroke_max=0.1, force_max=2500)
K_2_44 = [10098.0, 49655.0, -1896.0, 909.0]


CAR = QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8)


@pytest.fixture(scope="module")
def plant():
    return CAR.build().linear_plant(LIMITS)


def _design(plant, **kw):
    return design(EntireHinfSpec(type="entire_hinf", rho=0.9, **kw), CAR, LIMITS)


def test_design_is_certified_a_posteriori(plant):
    a = _design(plant)
    assert a.status == "optimal"
    assert a.lmi.holds and all(v < 0 for v in a.lmi.margins.values())
    cl = close_loop(plant, law_of(a))
    assert np.max(cl.poles().real) < 0
    achieved = hinf_norm(cl, "body_acc", (1e-2, 1e3), 2000)
    assert achieved["slicot"] <= a.gamma * (1 + 1e-6)
    assert achieved["rel_diff"] < 1e-6


def test_optimum_sits_at_the_tire_hop_invariant_frequency(plant):
    """γ* is pinned where the closed loop barely depends on K: f = √(kt/mu)/(2π)."""
    a = _design(plant)
    cl = close_loop(plant, law_of(a))
    f_peak = hinf_norm(cl, "body_acc", (1e-2, 1e3), 2000)["slicot_f_hz"]
    assert f_peak == pytest.approx(np.sqrt(200000 / 40) / (2 * np.pi), rel=0.01)


def test_published_gain_certifies_a_gamma_no_better_than_the_optimum(plant):
    best = _design(plant).gamma
    certified = _design(plant, fixed_gain=K_2_44)
    assert certified.status == "certified" and certified.lmi.holds
    assert certified.gamma >= best * (1 - 1e-6)
    np.testing.assert_array_equal(certified.gain, [K_2_44])


def test_destabilising_gain_is_reported_infeasible(plant):
    a = _design(plant, fixed_gain=[1e5, 0, 0, 0])
    assert a.status == "infeasible" and a.law is None
    assert "Hurwitz" in a.lmi.message


def test_raw_coordinates_need_a_larger_centring_backoff_and_agree(plant):
    """In raw SI coordinates the first centring backoff finds no strictly feasible point
    (scaled, it does); a larger one does, and the point found between it and the optimum
    certifies the same γ."""
    scaled = _design(plant)
    raw = _design(plant, scale=False)
    assert scaled.status == "optimal" and scaled.lmi.message == ""
    assert raw.status == "optimal" and raw.lmi.holds
    assert "backoff" in raw.lmi.message
    assert raw.lmi.optimum_gamma == pytest.approx(scaled.lmi.optimum_gamma, rel=1e-4)
    assert raw.gamma == pytest.approx(scaled.gamma, rel=1e-4)


@pytest.mark.usefixtures("one_pixel_figures")  # the page is what is read
def test_pipeline_stops_on_an_infeasible_design_unless_allowed(write_experiment, small_data):
    small_data["controllers"]["active"] = {"type": "entire_hinf", "rho": 0.9,
                                           "fixed_gain": [1e5, 0, 0, 0]}
    with pytest.raises(SynthesisFailed) as e:
        suspctl.evaluate(write_experiment(small_data))
    assert e.value.key == "controllers.active" and "infeasible" in e.value.reason
    small_data["controllers"]["active"]["allow_infeasible"] = True
    path = write_experiment(small_data)
    evaluation = suspctl.evaluate(path)
    assert evaluation.controllers["active"].status == "infeasible"
    assert "active" not in evaluation.runs
    folder = suspctl.report(path, out="with_infeasible")
    assert "infeasible" in (folder / "index.html").read_text()


def test_a_design_chained_from_another_experiment_follows_it(write_experiment, small_data):
    import copy

    upstream = copy.deepcopy(small_data)
    upstream["name"] = "upstream"
    upstream["controllers"] = {"designed": {"type": "entire_hinf", "rho": 0.9}}
    write_experiment(upstream, "upstream.yaml")
    small_data["controllers"]["active"] = {"type": "from_experiment",
                                           "experiment": "upstream.yaml", "controller": "designed"}
    path = write_experiment(small_data)
    designs = suspctl.synthesize(path)
    direct = suspctl.synthesize(write_experiment(upstream, "upstream.yaml"))
    np.testing.assert_array_equal(designs["active"].gain, direct["designed"].gain)
    assert designs["active"].certificate.stable
    upstream["controllers"]["designed"]["rho"] = 0.5
    write_experiment(upstream, "upstream.yaml")
    changed = suspctl.synthesize(path)
    assert not np.allclose(changed["active"].gain, designs["active"].gain)
    small_data["controllers"]["active"]["controller"] = "nope"
    with pytest.raises(ExperimentError, match="no controller"):
        suspctl.synthesize(write_experiment(small_data))
