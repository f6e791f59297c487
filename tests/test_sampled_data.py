"""Sect. 6.2: the sampled-data H∞ design of Theorem 6.8 (nominal and polytopic), the
certification of the book's gains, and the true sampled loop it is judged by."""

from __future__ import annotations

import numpy as np
import pytest

import suspctl
from conftest import design as design_of, published
from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.errors import ExperimentError
from suspctl.evaluation.frequency import hinf_norm
from suspctl.evaluation.sampled_stability import discretised, lifted_gain, spectral_radius
from suspctl.synthesis.lmi.sampled_data import SampledDataHinfSpec
from suspctl.vehicles.quarter_car import QuarterCarSpec

LIMITS = Limits(stroke_max=0.08, force_max=1500)
VEHICLE = QuarterCarSpec(model="quarter_car", preset="table_6_1")
POLYTOPE = {"ms": [873.0, 1073.0], "mu": [104.0, 124.0]}
K_NOMINAL = [764.6, 3636.2, -5329.2, -543.8]
K_ROBUST = [1330.8, 3956.4, -5581.9, 543.8]
K_CONTINUOUS = [-89220.0, -1447.0, -36650.0, 1491.0]
PERIODS = (0.005, 0.01, 0.02)


def vary(**params):
    return VEHICLE.with_params(params).build().linear_plant(LIMITS)


NOMINAL = vary()
VERTICES = [vary(ms=ms, mu=mu) for ms in POLYTOPE["ms"] for mu in POLYTOPE["mu"]]


def design(**kw):
    return design_of(SampledDataHinfSpec(type="sampled_data_hinf", **{"rho": 1.0, **kw}),
                     VEHICLE, LIMITS)


@pytest.fixture(scope="module")
def nominal() -> dict[float, dict]:
    return {h: design(period=h) for h in PERIODS}


@pytest.fixture(scope="module")
def robust() -> dict:
    return design(period=0.01, polytope=POLYTOPE)


def test_lmi_margins_are_negative_in_original_coordinates(nominal, robust):
    for a in [*nominal.values(), robust]:
        assert a.status == "optimal" and a.lmi.holds
        assert all(v < 0 for v in a.lmi.margins.values())
    assert sum(k.startswith("performance_6_68[") for k in robust.lmi.margins) == 4


def test_gamma_grows_with_the_sampling_period(nominal):
    gammas = [nominal[h].gamma for h in PERIODS]
    assert all(a < b for a, b in zip(gammas, gammas[1:]))


def test_published_gammas_are_reproduced_within_the_solver_tolerance(nominal, robust):
    """Table 6.2 and the uncertain case; the LMI toolbox's mincx stops within ~1e-2."""
    for h, a in nominal.items():
        point = f"h={h!r}".replace(".", "p")
        book, rtol = published("ch6_2_sampled_data", f"sweep.points.{point}.controllers.sd.gamma")
        assert a.gamma == pytest.approx(book, rel=rtol)
    book, rtol = published("ch6_2_sampled_data", "controllers.sd_robust.gamma")
    assert robust.gamma == pytest.approx(book, rel=rtol)


def test_robust_design_pays_for_the_polytope(nominal, robust):
    assert robust.gamma > nominal[0.01].gamma
    assert robust.extras["vertices"] == ["ms=873,mu=104", "ms=873,mu=124", "ms=1073,mu=104",
                                  "ms=1073,mu=124"]


def test_sampled_loop_is_stable_at_the_nominal_plant_and_every_vertex(nominal, robust):
    for h, a in [*nominal.items(), (0.01, robust)]:
        for plant in [NOMINAL, *VERTICES]:
            assert spectral_radius(plant, a.gain, h) < 1
        assert all(c["stable"] and c["stable_for_all_periods"]
                   for c in a.extras["sampled_loop"].values())


def test_lifted_gain_lower_bound_stays_below_the_guaranteed_gamma(nominal, robust):
    for a in [*nominal.values(), robust]:
        guaranteed = [c for c in a.extras["sampled_loop"].values() if "l2_gain_within_gamma" in c]
        assert guaranteed and all(c["l2_gain_within_gamma"] for c in guaranteed)
    assert len(robust.extras["sampled_loop"]) == 5  # the nominal plant and four vertices


def test_lifted_gain_tends_to_the_continuous_norm_as_h_vanishes(nominal):
    K = nominal[0.01].gain
    cl = close_loop(NOMINAL, LinearController.static(K))
    continuous = hinf_norm(cl, "body_acc", (1e-2, 1e3), 2000)["slicot"]
    assert lifted_gain(NOMINAL, K, 1e-4)["lower_bound"] == pytest.approx(continuous, rel=1e-4)
    at_h = lifted_gain(NOMINAL, K, 0.01)
    assert at_h["lower_bound"] > continuous
    assert at_h["lower_bound"] == pytest.approx(at_h["lower_bound_coarse"], rel=1e-4)


def test_hold_of_the_engine_matches_the_discretised_loop(write_experiment):
    """The RK4 engine with the sampled actuator, from x(0) = x0 on a flat road, visits
    x_k = (Φ(h) + Γ(h)K)^k x0 at the sampling instants."""
    h, K = 0.01, np.array([K_ROBUST])
    data = {"name": "hold", "title": "hold", "vehicle": VEHICLE.model_dump(exclude_none=True),
            "limits": {"stroke_max": 0.08, "force_max": 1500},
            "controllers": {"k": {"type": "given_gain", "gain": K_ROBUST,
                                  "actuator": [{"type": "sampled", "period": h}]}},
            "inputs": {"flat": {"type": "bump", "amplitude": 0.01, "length": 5.0,
                                "speed": 12.5, "start": 5.0, "duration": 0.5}},
            "simulation": {"dt": 0.001, "initial_state": {"x1": 0.02, "x3": 0.1}}}
    run = suspctl.simulate(write_experiment(data))["k"]["flat"]
    Phi, Gamma = discretised(NOMINAL.A, NOMINAL.B, h)
    x = np.array([0.02, 0.0, 0.1, 0.0])
    for k in range(1, 50):
        x = (Phi + Gamma @ K) @ x
        np.testing.assert_allclose(run.state[:, 10 * k], x, rtol=1e-6, atol=1e-9)


def test_book_gains_certify_no_better_than_our_optimum(nominal, robust):
    certified = design(period=0.01, polytope=POLYTOPE, fixed_gain=K_ROBUST)
    assert certified.status == "certified" and certified.lmi.holds
    assert certified.gamma >= robust.gamma * (1 - 2e-4)
    on_nominal = design(period=0.01, fixed_gain=K_ROBUST)
    assert on_nominal.gamma >= nominal[0.01].gamma * (1 - 2e-4)
    np.testing.assert_array_equal(certified.gain, [K_ROBUST])


def test_printed_nominal_gain_is_certified_only_with_a_large_gamma(nominal):
    """The direct solve fails on it; the bisection fallback finds the certified γ."""
    a = design(period=0.01, fixed_gain=K_NOMINAL)
    assert a.status == "certified" and a.lmi.holds
    assert "bisection" in a.lmi.message
    assert a.gamma > 10 * nominal[0.01].gamma


def test_unreachable_period_is_reported_infeasible():
    a = design(period=0.04)
    assert a.status == "infeasible" and a.law is None


def test_epsilon_search_keeps_the_best_candidate():
    a = design(period=0.02, epsilon=[1.0, 2.0])
    gammas = {s["epsilon"]: s["gamma"] for s in a.extras["search"]}
    assert gammas[2.0] < gammas[1.0] and a.gamma == gammas[2.0]
    assert a.extras["scalars"] == {"epsilon": 2.0}
    assert a.extras["search_labels"] == {"epsilon": "ε (–)"}  # the figure's axis label


def test_polytope_of_an_unknown_parameter_is_an_error():
    with pytest.raises(ExperimentError, match="mass"):
        design(period=0.01, polytope={"mass": [1.0, 2.0]})
    with pytest.raises(ValueError, match="low < high"):
        design(period=0.01, polytope={"ms": [1073.0, 873.0]})


def test_continuous_gain_exceeds_the_force_limit_on_the_bump(write_experiment):
    data = {"name": "kc", "title": "K_c on the bump",
            "vehicle": VEHICLE.model_dump(exclude_none=True),
            "limits": {"stroke_max": 0.08, "force_max": 1500},
            "controllers": {
                "kc": {"type": "given_gain", "gain": K_CONTINUOUS},
                "sd": {"type": "sampled_data_hinf", "rho": 1.0,
                       "actuator": [{"type": "sampled", "period": 0.01}]}},
            "inputs": {"bump": {"type": "bump", "amplitude": 0.06, "length": 5.0,
                                "speed": 12.5, "duration": 2.5}},
            "simulation": {"dt": 0.001}}
    runs = suspctl.simulate(write_experiment(data))
    assert np.max(np.abs(runs["kc"]["bump"].signals["force"])) > 1500
    assert np.max(np.abs(runs["sd"]["bump"].applied)) < 1500
