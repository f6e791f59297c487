"""Sect. 2.2: the load-dependent design (2.85)–(2.106), the constant-gain design it is
compared with, and their a-posteriori checks, each recomputed here from scratch."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError
from scipy.linalg import solve_continuous_lyapunov

import suspctl
from conftest import design as design_of, published
from suspctl.controllers.law import build
from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.load_dependent import LoadDependentGain
from suspctl.evaluation.frequency import h2_norm as h2_two_ways
from suspctl.evaluation.generalized_h2 import generalized_h2_norm, gramian, h2_norm
from suspctl.synthesis.lmi.constant_gain_h2 import ConstantGainH2Spec
from suspctl.synthesis.lmi.load_dependent import LoadDependentH2Spec
from suspctl.vehicles.quarter_car import QuarterCarSpec

LIMITS = Limits(stroke_max=0.08, force_max=1000)
VEHICLE = QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8, params={"ct": 0.0})
SCALE = 2 * np.pi * 0.1 * np.sqrt(512e-6 * 30)
BOOK_64 = {
    "P_bar": [[[0.0030, -0.0002, -0.0095, -0.0034], [-0.0002, 0.0002, 0.0006, -0.0030],
               [-0.0095, 0.0006, 0.0311, 0.0038], [-0.0034, -0.0030, 0.0038, 1.0027]],
              [[0.0046, -0.0001, -0.0141, -0.0026], [-0.0001, 0.0002, 0.0008, -0.0032],
               [-0.0141, 0.0008, 0.1038, 0.0027], [-0.0026, -0.0032, 0.0027, 0.9664]]],
    "K_bar": [[51.2114, -1.5133, -160.3566, -393.0366],
              [58.1277, -0.6991, -243.2434, -263.5746]],
}


SECT_2_2 = {"road_roughness": 512e-6, "speed": 30.0,
            "pole_region": {"kind": "strip", "left": -38.0, "right": -2.0}}
"""Sect. 2.2's white road velocity and pole strip."""


def vary(**params):
    return VEHICLE.with_params(params).build().linear_plant(LIMITS)


def design(cls, load_range, **kw):
    kind = "load_dependent_h2" if cls is LoadDependentH2Spec else "constant_gain_h2"
    spec = cls.model_validate({"type": kind, "load_range": load_range, **SECT_2_2, **kw})
    return design_of(spec, VEHICLE, LIMITS)


@pytest.fixture(scope="module")
def ld64():
    return design(LoadDependentH2Spec, 64)


@pytest.fixture(scope="module")
def cg64():
    return design(ConstantGainH2Spec, 64)


def gain_2_104(artifact, ms):
    """K(ms) = (Σ αi K̄i)(Σ αi P̄i)⁻¹ with α of (2.106), written out again."""
    P1, P2 = artifact.law.parameters["P_bar"]
    K1, K2 = artifact.law.parameters["K_bar"]
    lo, hi = 320.0 - 64, 320.0 + 64
    a1 = (1 / ms - 1 / hi) / (1 / lo - 1 / hi)
    return (a1 * K1 + (1 - a1) * K2) @ np.linalg.inv(a1 * P1 + (1 - a1) * P2)


def closed_loop_norms(K, ms):
    """‖T1‖2, the three ‖Tl‖G / limit and the poles, straight from the Lyapunov equation."""
    p = vary(ms=ms)
    A = p.A + p.B @ K
    E = p.Bw * SCALE
    W = solve_continuous_lyapunov(A, -E @ E.T)
    rows = {o.signal.name: (o.C + o.D @ K, o.signal.limit) for o in p.outputs}
    h2 = float(np.sqrt((rows["body_acc"][0] @ W @ rows["body_acc"][0].T).item()))
    peaks = [float(np.sqrt((C @ W @ C.T).item())) / lim for name, (C, lim) in rows.items()
             if name in ("stroke", "tire_deflection", "force")]
    return h2, peaks, np.linalg.eigvals(A)


@pytest.mark.parametrize("fixture", ["ld64", "cg64"])
def test_every_lmi_holds_in_original_coordinates(fixture, request):
    a = request.getfixturevalue(fixture)
    assert a.status == "optimal" and a.lmi.holds
    assert all(v < 0 for v in a.lmi.margins.values())
    assert all(v < 0 for v in a.lmi.checks["vertex_margins"].values())


@pytest.mark.parametrize("lam", np.linspace(-64, 64, 9))
def test_load_dependent_gain_meets_every_objective_over_the_range(ld64, lam):
    h2, peaks, poles = closed_loop_norms(gain_2_104(ld64, 320.0 + lam), 320.0 + lam)
    assert h2 <= ld64.gamma
    assert max(peaks) <= 1.0
    assert np.all((poles.real > -38) & (poles.real < -2))


def test_design_check_agrees_with_the_independent_one(ld64):
    check = ld64.lmi.checks["over_load_range"]
    lam = check["load"][0]
    h2, peaks, _ = closed_loop_norms(gain_2_104(ld64, 320.0 + lam), 320.0 + lam)
    assert check["h2"][0] == pytest.approx(h2, rel=1e-9)
    assert check["h2_within_gamma"] and check["peaks_within_limits"] and check["all_in_region"]


def test_parameter_dependent_lyapunov_function_is_less_conservative(ld64, cg64):
    assert ld64.gamma < cg64.gamma
    book, rtol = published("ch2_2_load_dependent", "sweep.points.lbar=64.controllers.ld.gamma")
    assert ld64.gamma == pytest.approx(book, rel=rtol)


def test_constant_gain_is_infeasible_at_144_but_load_dependent_is_not():
    cg = design(ConstantGainH2Spec, 144)
    assert cg.status == "infeasible"
    assert cg.gamma is None and cg.law is None
    assert design(LoadDependentH2Spec, 144).status == "optimal"


def test_gain_at_the_vertices_is_K_bar_times_P_bar_inverse(ld64):
    law = LoadDependentGain.stored(ld64.law.parameters)
    for (P, K), ms in zip(zip(law.P_bar, law.K_bar), (256.0, 384.0)):
        np.testing.assert_allclose(law.gain(ms), K @ np.linalg.inv(P), rtol=1e-12)
    np.testing.assert_allclose(law.alpha(256.0), [1, 0], atol=1e-12)
    np.testing.assert_allclose(law.alpha(384.0), [0, 1], atol=1e-12)
    np.testing.assert_allclose(law.gain(200.0), law.gain(256.0))  # clipped outside


def test_constant_gain_is_the_same_gain_at_every_load(cg64):
    law = LoadDependentGain.stored(cg64.law.parameters)
    np.testing.assert_allclose(law.gain(256.0), law.gain(384.0), rtol=1e-12)


def test_runtime_reads_the_vehicle_mass(ld64):
    heavy = VEHICLE.with_params({"ms": 384.0}).build()
    law = build(ld64.law, heavy)
    np.testing.assert_allclose(law.Dc, gain_2_104(ld64, 384.0), rtol=1e-10)


def test_disk_region_places_the_poles_in_the_disk():
    a = design(LoadDependentH2Spec, 64,
               pole_region={"kind": "disk", "center": -60.0, "radius": 90.0})
    assert a.status == "optimal" and a.lmi.holds
    for lam in np.linspace(-64, 64, 5):
        _, _, poles = closed_loop_norms(gain_2_104(a, 320.0 + lam), 320.0 + lam)
        assert np.all(np.abs(poles + 60.0) < 90.0)


def test_book_matrices_meet_the_objectives_but_no_longer_the_lmis():
    a = design(LoadDependentH2Spec, 64, given=BOOK_64)
    assert a.status == "given" and a.gamma is None
    np.testing.assert_array_equal(a.law.parameters["K_bar"][0], [BOOK_64["K_bar"][0]])
    assert max(a.lmi.checks["vertex_margins"].values()) > 0  # rounding breaks a vertex LMI
    check = a.lmi.checks["over_load_range"]
    book, _ = published("ch2_2_load_dependent", "sweep.points.lbar=64.controllers.ld.gamma")
    assert check["h2_max"] < book and check["peaks_within_limits"] and check["all_in_region"]


def test_own_design_given_back_is_certified_at_its_gamma(ld64):
    own = {"P_bar": [P.tolist() for P in ld64.law.parameters["P_bar"]],
           "K_bar": [K[0].tolist() for K in ld64.law.parameters["K_bar"]]}
    a = design(LoadDependentH2Spec, 64, given=own)
    assert a.status == "certified" and a.lmi.holds
    assert a.gamma == pytest.approx(ld64.gamma, rel=1e-3)
    np.testing.assert_allclose(a.gain, ld64.gain, rtol=1e-9)


def test_given_matrices_must_be_symmetric():
    bad = {"P_bar": [BOOK_64["P_bar"][0], np.eye(4).tolist()], "K_bar": BOOK_64["K_bar"]}
    bad["P_bar"][1][0][1] = 0.5
    with pytest.raises(ValidationError, match="symmetric"):
        LoadDependentH2Spec(type="load_dependent_h2", load_range=64, given=bad, **SECT_2_2)


def test_generalized_h2_equals_h2_for_a_scalar_output_and_both_agree_with_frequency(ld64):
    cl = close_loop(vary(), LoadDependentGain.stored(ld64.law.parameters).at(320.0))
    W = gramian(cl)
    for name in ("body_acc", "stroke", "tire_deflection"):
        two_ways = h2_two_ways(cl, name)
        assert h2_norm(cl, name, W) == pytest.approx(two_ways["gramian"], rel=1e-10)
        assert generalized_h2_norm(cl, name, W) == pytest.approx(two_ways["frequency_integral"],
                                                                 rel=1e-3)
    assert h2_norm(cl, "body_acc", gramian(cl, 2.0)) == pytest.approx(
        2 * h2_norm(cl, "body_acc", W), rel=1e-10)


def test_pipeline_runs_the_law_at_each_variant_mass(write_experiment, small_data):
    small_data["vehicle"]["params"] = {"ct": 0.0}
    small_data["limits"] = {"stroke_max": 0.08, "force_max": 1000}
    small_data["controllers"] = {"ld": {"type": "load_dependent_h2", "load_range": 64,
                                        **SECT_2_2}}
    small_data["variants"] = {"heavy": {"ms": 384.0}}
    small_data["inputs"] = {"bump": small_data["inputs"]["bump"]}
    designs = suspctl.synthesize(write_experiment(small_data))
    metrics = suspctl.evaluate(write_experiment(small_data))
    heavy = metrics.controllers["ld"].certificate.variants["heavy"]
    p = vary(ms=384.0)
    expected = np.linalg.eigvals(p.A + p.B @ gain_2_104(designs["ld"], 384.0))
    np.testing.assert_allclose(np.sort(heavy.poles_real), np.sort(expected.real), rtol=1e-9)
