"""Sect. 3.2: dynamic output feedback by the linearising change of variables — the
identities behind (3.49), the two designs' certificates, and the sensors' validation."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import design as design_of, law_of
from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.errors import ExperimentError
from suspctl.evaluation.frequency import band_norm, hinf_norm
from suspctl.synthesis.lmi import change_of_variables as cov
from suspctl.synthesis.lmi.output_feedback import (EntireFrequencyOutputFeedbackSpec,
                                                   FiniteFrequencyOutputFeedbackSpec)
from suspctl.vehicles.quarter_car import QuarterCarSpec

LIMITS = Limits(stroke_max=0.1, force_max=2500)
BAND = (4.0, 8.0)
SENSORS = ["stroke", "x3"]


def _car(**params):
    return QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8, params=params)


def _plant(**params):
    return _car(**params).build().linear_plant(LIMITS)


@pytest.fixture(scope="module")
def plant():
    return _plant()


def _entire(**kw):
    return EntireFrequencyOutputFeedbackSpec(type="entire_frequency_output_feedback",
                                             measured=SENSORS, force_constraint=False,
                                             rho=0.9, **kw)


def _finite(**kw):
    return FiniteFrequencyOutputFeedbackSpec(type="finite_frequency_output_feedback",
                                             measured=SENSORS, force_constraint=False,
                                             rho=0.9, eta=1e4, **kw)


@pytest.fixture(scope="module")
def entire(plant):
    return design_of(_entire(), _car(), LIMITS)


@pytest.fixture(scope="module")
def finite(plant):
    return design_of(_finite(), _car(), LIMITS)


def _loop(plant, artifact):
    return close_loop(plant, law_of(artifact))


@pytest.mark.parametrize("symmetric", [True, False])
def test_the_linearised_terms_are_the_closed_loop_under_the_congruence(plant, symmetric):
    """For any X, Y, Â, B̂, Ĉ, D̂ (with I − Y X invertible), the controller of (3.49) closes
    a loop (3.39) with Π2ᵀ A_cl Π1, Π2ᵀ B_cl, C_cl Π1, U_cl Π1, C2_cl Π1 and Π2ᵀ Π1 equal
    to the terms the inequalities are written in."""
    spec = _entire() if symmetric else _finite()
    d = spec.design_data(plant, LIMITS, scale=True)
    rng = np.random.default_rng(3)
    v = cov.variables(d, symmetric)
    for x in v.values():
        value = rng.normal(size=x.shape)
        x.value = (value + value.T) / 2 if x.attributes["symmetric"] else value
    values = {k: x.value for k, x in v.items()}
    terms = cov.linearised_terms(d, v)
    r = cov.reconstruct(d, values)
    loop = cov.closed_loop(d, r.Ak, r.Bk, r.Ck, r.Dk)
    for got, want in ((terms.AF, r.Pi2.T @ loop.A @ r.Pi1), (terms.Bw, r.Pi2.T @ loop.Bw),
                      (terms.CF, loop.C1 @ r.Pi1), (terms.UF, loop.U @ r.Pi1),
                      (terms.C2F, loop.C2 @ r.Pi1), (terms.F, r.Pi2.T @ r.Pi1)):
        np.testing.assert_allclose(got.value, want, rtol=1e-9, atol=1e-9)


def test_entire_frequency_design_meets_the_norm_theorem_3_8_guarantees(plant, entire):
    assert entire.status == "optimal"
    assert entire.lmi.holds and all(m < 0 for m in entire.lmi.margins.values())
    k = law_of(entire)
    assert k.n_states == 4 and k.Cy.shape == (2, 4)
    cl = _loop(plant, entire)
    assert np.max(cl.poles().real) < 0
    achieved = hinf_norm(cl, "body_acc", (1e-2, 1e3), 2000)
    assert achieved["slicot"] <= entire.gamma * (1 + 1e-6)
    assert achieved["slicot"] >= entire.gamma * 0.99  # the bound is tight here


def test_no_entire_frequency_design_goes_below_the_tire_hop_invariant_point():
    """With ct = 0, z̈s/żr at ω = √(kt/mu) is √(kt·mu)/ms whatever the controller."""
    plant = _plant(ct=0.0)
    design = design_of(_entire(), _car(ct=0.0), LIMITS)
    car = QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8,
                         params={"ct": 0.0}).build()
    invariant = np.sqrt(car.kt * car.mu) / car.ms
    cl = _loop(plant, design)
    w = np.sqrt(car.kt / car.mu)
    at = cl.C["body_acc"] @ np.linalg.solve(1j * w * np.eye(cl.A.shape[0]) - cl.A, cl.Bw)
    assert abs(at[0, 0]) == pytest.approx(invariant, rel=1e-6)
    assert design.gamma >= invariant * (1 - 1e-6)


def test_finite_frequency_design_is_certified_over_its_band(plant, finite):
    assert finite.status == "optimal" and finite.bound.norm == "band"
    assert finite.lmi.holds and all(m < 0 for m in finite.lmi.margins.values())
    cl = _loop(plant, finite)
    assert np.max(cl.poles().real) < 0
    achieved = band_norm(cl, "body_acc", BAND, 500)
    assert achieved["sweep"] <= finite.gamma * (1 + 1e-6)
    entire_norm = hinf_norm(cl, "body_acc", (1e-2, 1e3), 2000)["slicot"]
    assert achieved["sweep"] < entire_norm  # the band, not the whole axis, is attenuated


def test_the_artifact_names_the_sensors_and_the_controller(plant, finite):
    np.testing.assert_array_equal(finite.extras["sensors"]["C"], [[1, 0, 0, 0], [0, 0, 1, 0]])
    assert finite.gain is None
    np.testing.assert_array_equal(finite.extras["controller_3_36"]["D_K"], finite.law.parameters["Dc"])


@pytest.mark.parametrize("name, reason", [("wheel_speed", "neither a state"),
                                          ("force", "reads the force or the road")])
def test_a_sensor_must_be_a_state_or_a_state_output(plant, name, reason):
    spec = EntireFrequencyOutputFeedbackSpec(type="entire_frequency_output_feedback",
                                             measured=["stroke", name], rho=0.9)
    with pytest.raises(ExperimentError, match=reason) as info:
        design_of(spec, _car(), LIMITS)
    assert info.value.key == "measured.1"
