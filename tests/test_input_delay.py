"""Sect. 6.1: Theorem 6.4 with actuator input delay, and the delay-aware a-posteriori
checks of evaluation/delay_stability.py (spectral roots vs Padé, exact G(jω) vs Padé)."""

from __future__ import annotations

from dataclasses import replace

import cvxpy as cp
import numpy as np
import pytest
from scipy.special import lambertw

from conftest import design, law_of
from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.evaluation import delay_stability as ds
from suspctl.evaluation.frequency import response as undelayed_response
from suspctl.synthesis.lmi.input_delay import InputDelayHinfSpec, blocks
from suspctl.synthesis.lmi.problem_data import design_data
from suspctl.synthesis.lmi.program import LmiProgram
from suspctl.vehicles.quarter_car import QuarterCarSpec

LIMITS = Limits(stroke_max=0.1, force_max=2500)
K_FINITE = [16985.0, 5127.0, 180.0, -654.0]
"""The book's finite-frequency gain for d = 5 ms (Sect. 6.1.3)."""
POINT = {"alpha": [10.0], "beta2": [10.0], "delay": 0.005, "rho": 0.01}
"""One well-conditioned (α, β2) for the single-point tests, Sect. 6.1.3's d and ρ."""
CAR = QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8)


@pytest.fixture(scope="module")
def plant():
    return CAR.build().linear_plant(LIMITS)


def _design(plant, **kw):
    return design(InputDelayHinfSpec(type="input_delay_hinf", **{**POINT, **kw}), CAR, LIMITS)


@pytest.fixture(scope="module")
def finite(plant):
    return _design(plant)


@pytest.fixture(scope="module")
def entire(plant):
    return _design(plant, frequency="entire", beta2=[30.0])


def _loop(plant, artifact, delay=0.005):
    return ds.delayed_loop(plant, law_of(artifact), delay)


@pytest.mark.parametrize("which", ["finite", "entire"])
def test_every_lmi_holds_in_original_coordinates(which, request):
    a = request.getfixturevalue(which)
    assert a.status == "optimal" and a.lmi.holds
    margins = a.lmi.margins
    assert all(v < 0 for v in margins.values())
    assert {"stability_6_31", "performance_6_32", "constraint_z2_1_6_33",
            "constraint_z2_2_6_33", "constraint_u_6_34", "P2_positive"} <= set(margins)


@pytest.mark.parametrize("which", ["finite", "entire"])
def test_delayed_loop_is_stable_and_both_methods_agree(which, request, plant):
    s = ds.stability(_loop(plant, request.getfixturevalue(which)))
    assert s["stable"] and s["max_real_part"] < 0 and s["pade_max_real_part"] < 0
    assert s["rightmost_abs_diff"] < 1e-6
    assert s["newton_residual"] < 1e-12
    np.testing.assert_allclose(s["spectral_real"], s["newton_real"], rtol=1e-8, atol=1e-8)


def test_spectral_roots_match_lambert_w_on_either_side_of_the_stability_limit():
    """ẋ = −k x(t − d): rightmost root W0(−kd)/d, stable iff kd < π/2."""
    d, z = 0.01, np.zeros((1, 1))
    for kd, stable in ((1.5, True), (1.6, False)):
        loop = ds.DelayedLoop(z, np.ones((1, 1)), -kd / d * np.ones((1, 1)), np.ones((1, 1)),
                              {"y": np.ones((1, 1))}, {"y": z}, {"y": z}, d, "y")
        s = ds.stability(loop)
        assert s["stable"] is stable
        assert s["max_real_part"] == pytest.approx(lambertw(-kd).real / d, rel=1e-10)
        assert s["pade_max_real_part"] == pytest.approx(s["max_real_part"], rel=1e-4)


def test_delayed_response_tends_to_the_undelayed_one(plant):
    k = LinearController.static(np.array([K_FINITE]))
    f = np.geomspace(0.1, 100, 50)
    undelayed = undelayed_response(close_loop(plant, k), "body_acc", f)
    np.testing.assert_allclose(ds.response(ds.delayed_loop(plant, k, 1e-9), "body_acc", f),
                               undelayed, rtol=1e-6)
    assert np.max(np.abs(ds.response(ds.delayed_loop(plant, k, 0.005), "body_acc", f)
                         - undelayed)) > 0.1


def test_achieved_delay_aware_norms_are_within_gamma(finite, entire, plant):
    band = ds.band_norm(_loop(plant, finite), "body_acc", (4.0, 8.0), 400)
    assert band["sweep"] <= finite.gamma and band["rel_diff"] < 1e-6
    whole = ds.hinf_norm(_loop(plant, entire), "body_acc", (1e-2, 1e3), 400)
    assert whole["sweep"] <= entire.gamma and whole["rel_diff"] < 1e-6
    assert finite.extras["delay_check"]["achieved_within_gamma"]


def test_published_gain_certifies_a_gamma_no_better_than_our_optimum(finite, plant):
    certified = _design(plant, fixed_gain=K_FINITE)
    assert certified.status == "certified" and certified.lmi.holds
    assert certified.gamma >= finite.gamma * (1 - 1e-3)
    np.testing.assert_array_equal(certified.gain, [K_FINITE])


def test_search_records_gamma_at_every_scalar(plant):
    a = _design(plant, alpha=[3.0, 10.0], beta2=[3.0, 10.0])
    tried = a.extras["search"]
    assert [(r["alpha"], r["beta2"]) for r in tried] == [(3, 3), (3, 10), (10, 3), (10, 10)]
    assert all(r["gamma"] is not None for r in tried)  # the LMI optimum at every point
    certified = [r for r in tried if r["certified_gamma"] is not None]
    chosen = min(certified, key=lambda r: r["certified_gamma"])
    assert a.gamma == chosen["certified_gamma"]
    assert (a.extras["scalars"]["alpha"], a.extras["scalars"]["beta2"]) == (
        chosen["alpha"], chosen["beta2"])
    assert all(r["gamma"] <= r["certified_gamma"] for r in certified)  # centring raises γ
    assert all(r["gamma"] > a.gamma for r in tried if r["certified_gamma"] is None)
    # the least certified γ of the grid, as if every point had been certified
    spec = InputDelayHinfSpec(type="input_delay_hinf", **{**POINT, "alpha": [3.0, 10.0],
                                                          "beta2": [3.0, 10.0]})
    d = spec.design_data(plant, LIMITS, spec.scale)
    every = [spec._solve_at(d, r["time_unit"], r["alpha"], r["beta2"])[1]["g"] for r in tried]
    assert a.gamma == np.sqrt(min(every))
    assert len(a.tables[0].rows) == 4
    numbers = {k for k, v in tried[0].items() if isinstance(v, float)
               and not k.endswith("gamma")}
    assert numbers <= set(a.extras["search_labels"])  # every scalar named, with its unit
    assert all(label.endswith(")") for label in a.extras["search_labels"].values())


def test_a_kept_program_gives_the_design_a_fresh_one_does(plant):
    """The (α, β2) grid shares one compiled program per time unit (αT0, β2T0 Parameters):
    a point solved on the kept program is the one its own program gives, to the last bit."""
    from suspctl.synthesis.lmi import input_delay

    input_delay._KEPT.clear()
    kept = _design(plant, beta2=[3.0, 10.0])
    assert len(input_delay._KEPT) == 1
    input_delay._KEPT.clear()
    fresh = _design(plant, beta2=[10.0])
    assert kept.extras["search"][1]["gamma"] == fresh.extras["search"][0]["gamma"]
    assert kept.extras["search"][0]["gamma"] != fresh.extras["search"][0]["gamma"]
    assert kept.gamma == fresh.gamma  # β2 = 10 certified on the kept program, to the last bit


def test_only_the_ratio_of_beta2_to_beta1_matters(finite, plant):
    """Compared at phase 1's optimum: the centring may relax the two by different backoffs."""
    scaled = _design(plant, beta1=10.0, beta2=[100.0])
    assert scaled.lmi.optimum_gamma == pytest.approx(finite.lmi.optimum_gamma,
                                                           rel=1e-3)


def test_a_larger_delay_gives_no_smaller_gamma(finite, plant):
    larger = _design(plant, delay=0.02).lmi.optimum_gamma
    assert larger >= finite.lmi.optimum_gamma * (1 - 1e-3)


def test_printed_constraints_bind_nothing_in_the_finite_frequency_theorem(finite, entire,
                                                                          plant):
    """The literal (6.32)–(6.34), P̄2 a variable beside P̄ in (6.32), give the γ of the
    solve without P̄2; in the entire-frequency version ρ does bind."""
    spec = InputDelayHinfSpec(type="input_delay_hinf", **POINT)
    T0 = spec.time_units[0]
    d = design_data(plant, LIMITS)
    d = replace(d, A=T0 * d.A, B=T0 * d.B, Bw=T0 * d.Bw)
    v = {k: cp.Variable((4, 4), symmetric=True) for k in ("P1", "R1", "S1", "R2", "S2", "P2",
                                                          "P", "Q")}
    v.update(Yb=cp.Variable((4, 4)), Kb=cp.Variable((1, 4)), g=cp.Variable(nonneg=True))
    v["Ps"] = v["P2"] + v.pop("P")
    prog = LmiProgram()
    for name, M in blocks(d, v, bmat=cp.bmat, alpha=10.0 * T0, beta2=10.0 * T0,
                          **spec._in_time_unit(T0)).items():
        prog.negative(name, M)
    outcome = prog.solve(v["g"], "CLARABEL")
    assert outcome.status == "optimal"
    assert np.sqrt(outcome.objective) == pytest.approx(finite.gamma, rel=1e-3)
    loose = _design(plant, frequency="entire", beta2=[30.0], rho=10.0)
    assert loose.gamma > 1.5 * entire.gamma


def test_the_dissipation_inequality_costs_gamma_and_makes_the_constraints_bind(finite, plant):
    repaired = _design(plant, reachable_set="dissipative")
    assert repaired.lmi.holds and "dissipation" in repaired.lmi.margins
    assert repaired.gamma >= finite.gamma * (1 - 1e-3)
    assert _design(plant, reachable_set="dissipative", rho=10.0).gamma > repaired.gamma


def test_entire_frequency_with_the_added_inequality_is_rejected():
    with pytest.raises(ValueError, match="dissipation"):
        InputDelayHinfSpec(type="input_delay_hinf", frequency="entire",
                           reachable_set="dissipative", delay=0.005, rho=0.01)


def test_the_delay_is_given_once_or_the_same_twice():
    """The design's delay defaults to its delayed actuator's; two different ones are a
    configuration error."""
    chain = [{"type": "delayed", "delay": 0.02}]
    spec = InputDelayHinfSpec.model_validate({"type": "input_delay_hinf", "rho": 0.01,
                                              "actuator": chain})
    assert spec.delay == 0.02
    with pytest.raises(ValueError, match="give it once"):
        InputDelayHinfSpec.model_validate({"type": "input_delay_hinf", "rho": 0.01,
                                           "delay": 0.005, "actuator": chain})
    with pytest.raises(ValueError, match="delayed actuator in the chain"):
        InputDelayHinfSpec.model_validate({"type": "input_delay_hinf", "rho": 0.01})
