"""Sect. 7.2: the virtual force of Lemma 7.7 (printed and with the force bound), the ARC
force loop (7.35)–(7.40), the backstepping baseline, the force-rate disturbance, the
white-sample road and a shortened copy of ch7_2_bump through the pipeline."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from pydantic import ValidationError

import suspctl
from conftest import REPO, cached_design
from suspctl.actuators.force_rate_disturbance import ForceRateDisturbance
from suspctl.actuators.hydraulic import ElectroHydraulic
from suspctl.controllers.law import build
from suspctl.controllers.nonlinear.valve import valve_opening
from suspctl.evaluation.pooled import pooled
from suspctl.kernels import outputs
from suspctl.limits import Limits
from suspctl.roads.white_samples import WhiteSamplesSpec
from suspctl.stages.synthesize import synthesize
from suspctl.synthesis.lmi.virtual_force import VirtualForceHinfSpec, magnitudes
from suspctl.synthesis.nonlinear.arc_hinf import ArcHinfSpec
from suspctl.synthesis.nonlinear.backstepping_hinf import BacksteppingHinfSpec
from suspctl.vehicles.full_car import FullCarSpec

BUMP = REPO / "experiments" / "ch7_2_bump.yaml"
EXPERIMENT = yaml.safe_load(BUMP.read_text())
VEHICLE = FullCarSpec(model="full_car", preset="sect_7_2", g=9.81)
CAR = VEHICLE.build()
LIMITS = Limits(stroke_max=0.1)
PLANT = CAR.linear_plant(LIMITS)
A, B, BW = PLANT.A, PLANT.B, PLANT.Bw
N = A.shape[0]
C1 = np.vstack([PLANT.output(n).C for n in ("heave", "pitch", "roll")])
EH = EXPERIMENT["controllers"]["arc"]["actuator"][0]
ALPHA = 4 * EH["bulk_modulus"] / EH["total_volume"]
AREA, MU, PS, CTP = EH["area"], EH["flow_gain"], EH["supply_pressure"], EH["leakage"]


def spec(name: str, **changes):
    """A controller of ch7_2_bump as the experiment states it (with changes)."""
    entry = {**EXPERIMENT["controllers"][name], **changes}
    entry.pop("label", None)
    return {"virtual_force_hinf": VirtualForceHinfSpec, "arc_hinf": ArcHinfSpec,
            "backstepping_hinf": BacksteppingHinfSpec}[entry["type"]].model_validate(entry)


def hydraulic(alpha: float = ALPHA) -> ElectroHydraulic:
    """The four actuators (7.27) with μ = α·(μ/α): the valve constant is that of the book
    whatever the bulk modulus."""
    return ElectroHydraulic(stroke_velocity=CAR.stroke_velocity, n_states=4, area=AREA,
                            mu=alpha * MU / ALPHA, supply_pressure=PS, alpha=alpha, ctp=CTP)


def hamiltonian_certifies(Acl: np.ndarray, G: np.ndarray, C: np.ndarray, gamma: float) -> bool:
    """‖C (sI − Acl)⁻¹ G‖∞ < γ for a Hurwitz Acl iff [[Acl, G Gᵀ/γ²], [−CᵀC, −Aclᵀ]] has
    no eigenvalue on the imaginary axis."""
    ham = np.block([[Acl, G @ G.T / gamma**2], [-C.T @ C, -Acl.T]])
    eig = np.linalg.eigvals(ham)
    return bool(np.min(np.abs(eig.real) / np.maximum(np.abs(eig), 1.0)) > 1e-9)


@pytest.fixture(scope="module")
def regularised(shared_cache):
    """ch7_2_bump's design, once a session (the shortened bump below and the command line
    tests design it too)."""
    return cached_design(BUMP, "virtual_force", shared_cache)


@pytest.fixture(scope="module")
def printed(shared_cache):
    return cached_design(BUMP, "virtual_force_printed", shared_cache)


def hand_built(seed: int):
    """A state (positions ~1 cm, velocities ~0.1 m/s), forces F, road w and random H, P:
    the law's relations hold for any gain and Lyapunov matrix."""
    rng = np.random.default_rng(seed)
    x = np.concatenate([1e-2 * rng.normal(size=N // 2), 1e-1 * rng.normal(size=N // 2)])
    F, w = 500.0 * rng.normal(size=4), 1e-2 * rng.normal(size=4)
    H = 1e4 * rng.normal(size=(4, N))
    R = rng.normal(size=(N, N))
    return x, F, w, H, R @ R.T + N * np.eye(N)


@pytest.fixture(scope="module")
def law_with(shared_cache):
    """law_with(kind, H, P=None, **parameters): the run-time law of ch7_2_bump's ``kind``
    controller (designed once a session, in the shared cache) with the gain H, P and other
    law parameters replaced."""
    def law_of(kind: str, H: np.ndarray, P: np.ndarray | None = None, **parameters):
        law = cached_design(BUMP, kind, shared_cache).law
        changed = {**law.parameters, **parameters, "H": H,
                   **({"P": P} if P is not None else {})}
        return build(type(law)(law.kind, changed), CAR)

    return law_of


# -- Step 1 ----------------------------------------------------------------------------------

def test_the_regularised_virtual_force_is_certified(regularised):
    d = regularised
    assert d.status.value == "optimal" and d.lmi.holds
    assert {"bounded_real_7_33", "stroke_7_34_4", "force_4", "P_positive"} <= set(d.lmi.margins)
    assert max(d.lmi.margins.values()) < 0
    c = d.certificate
    assert c.stable and c.achieved_within_gamma
    assert c.bound_hinf["slicot"] <= d.gamma and c.bound_hinf["rel_diff"] < 1e-6
    Acl = A + B @ d.gain
    # independently of the certificate: Δ (every state) → (z, θ, φ) is below γ, and its
    # norm is what the certificate says
    assert hamiltonian_certifies(Acl, np.eye(N), C1, d.gamma)
    peak = c.bound_hinf["slicot"]
    assert hamiltonian_certifies(Acl, np.eye(N), C1, 1.001 * peak)
    assert not hamiltonian_certifies(Acl, np.eye(N), C1, 0.999 * peak)
    P = d.extras["lyapunov_P"]
    assert np.linalg.eigvalsh(Acl.T @ P + P @ Acl).max() < 0


def test_both_force_tracking_laws_share_one_step1_with_the_virtual_force_design(regularised):
    """Step 1 is kept in the process (synthesis/kept.py): the ARC and backstepping designs
    solve the virtual-force LMIs once between them, and give the H that design gives."""
    from suspctl.synthesis.nonlinear import force_tracking

    force_tracking._STEP1.clear()
    arc = synthesize(VEHICLE, LIMITS, spec("arc"))
    assert len(force_tracking._STEP1) == 1
    backstepping = synthesize(VEHICLE, LIMITS, spec("backstepping"))
    assert len(force_tracking._STEP1) == 1
    for d in (arc, backstepping):
        assert d.gamma == regularised.gamma
        np.testing.assert_array_equal(d.law.parameters["H"], regularised.gain)
        assert d.certificate.hinf == regularised.certificate.hinf


def test_the_bounds_hold_on_the_reachable_set(regularised):
    """On xᵀPx ≤ σ: max |Δy_i| = √(σ c_i P⁻¹ c_iᵀ) ≤ y_max (7.32), max |H_j x| ≤ umax (F)."""
    d = regularised
    Pi = np.linalg.inv(d.extras["lyapunov_P"])
    strokes = np.vstack([PLANT.output(f"stroke_{w}").C for w in ("fl", "fr", "rl", "rr")])
    assert np.sqrt(np.einsum("ij,jk,ik->i", strokes, Pi, strokes)).max() <= 0.1 * (1 + 1e-6)
    assert np.sqrt(np.einsum("ij,jk,ik->i", d.gain, Pi, d.gain)).max() <= 3000 * (1 + 1e-6)


def test_the_printed_lmis_give_huge_gains_that_amplify_the_road(printed, regularised):
    """(7.33)–(7.34) alone bound nothing on H: the solver stops at gains of 1e9 N/m and
    more, and the loop passes the road to the body more than the passive car does; the
    force bound restores a moderate gain that attenuates it (Fig. 7.8)."""
    assert printed.lmi.holds and "force_1" not in printed.lmi.margins
    assert printed.gamma < regularised.gamma  # fewer constraints, smaller minimum
    big, moderate = np.abs(printed.gain).max(), np.abs(regularised.gain).max()
    assert big > 1e8 and big > 1e3 * moderate
    omega = np.geomspace(1.0, 1e4, 2000)
    open_loop = magnitudes(A, BW, C1, omega).max()
    assert magnitudes(A + B @ printed.gain, BW, C1, omega).max() > open_loop
    assert magnitudes(A + B @ regularised.gain, BW, C1, omega).max() < open_loop


# -- Step 2: the ARC force loop at hand-built states ------------------------------------------

@pytest.mark.parametrize("estimate", [ALPHA, 0.67e12, 2.68e12])
def test_the_arc_error_dynamics_are_the_designed_ones(estimate, law_with):
    """With (7.40) applied to (7.27) of true θ1 = α:
    ė1 = (θ1/θ̂1)(H(A_p x + B_p F) − 2B_pᵀPx − ε1e1) − θ1 h e1/(4θ1m) − H ẋ; for θ̂1 = θ1
    the road's H B_w w is all that is left besides −2B_pᵀPx − ε1 e1 − θ1 h e1/(4θ1m)."""
    x, F, w, H, P = hand_built(1)
    law = law_with("arc", H, P, initial_estimate=estimate)
    xi = law.initial_state()
    u = law.output(0.0, xi, x, F)
    e1 = F - H @ x
    xdot = CAR.rhs(0.0, x, F, w, np.zeros(4))
    de1 = hydraulic().derivative(0.0, F, u, x) - H @ xdot
    nominal = A @ x + B @ F
    robust = ALPHA * 1000.0 * e1 / (4 * 0.67e12)
    expected = ALPHA / estimate * (H @ nominal - 2 * B.T @ P @ x - 100.0 * e1) - robust - H @ xdot
    scale = np.abs(H @ xdot).max()
    np.testing.assert_allclose(de1, expected, rtol=1e-9, atol=1e-6 * scale)
    if estimate == ALPHA:
        designed = -2 * B.T @ P @ x - 100.0 * e1 - robust - H @ BW @ w
        np.testing.assert_allclose(de1, designed, rtol=1e-9, atol=1e-6 * scale)


def test_the_robust_term_opposes_the_error_and_the_adaptation_is_the_printed_tau(law_with):
    """Condition 2 of (7.38), e1ᵀθ̂1ηs ≤ 0, and ρ̇ = r·e1ᵀ(−Ctp F − A²C2(A_p x + B_p F) + η)
    inside the set (7.37)."""
    for seed in range(4):
        x, F, _, H, P = hand_built(10 + seed)
        law = law_with("arc", H, P, initial_estimate=1.5e12)
        xi = law.initial_state()
        e1, eta_a, eta_s = law.terms(xi, x, F)
        assert e1 @ eta_s < 0
        np.testing.assert_allclose(eta_s, -1000.0 * e1 / (4 * 0.67e12))
        strokes = law.loop.C2 @ (A @ x + B @ F)
        tau = e1 @ (-CTP * F - AREA**2 * strokes + eta_a + eta_s)
        rate = law.derivative(0.0, xi, x, law.output(0.0, xi, x, F), F)
        np.testing.assert_allclose(rate, [10.0 * tau], rtol=1e-12)


def test_projection_keeps_theta_within_its_set(law_with):
    """A gradient pushing out of [θ1m, θ1M] is stopped at the bound, one pushing in is
    not; the estimate the law uses is the clipped integrator."""
    x, F, _, H, P = hand_built(5)
    law = law_with("arc", H, P)
    upper, lower = np.array([2.68e12]), np.array([0.67e12])
    e1, eta_a, eta_s = law.terms(upper, x, F)
    bracket = -CTP * F - AREA**2 * (law.loop.C2 @ (A @ x + B @ F)) + eta_a + eta_s
    outward = law.projection.rate(upper, np.array([abs(10.0 * e1 @ bracket)]))
    assert outward[0] == 0.0
    assert law.projection.rate(upper, np.array([-1.0]))[0] == -1.0
    assert law.projection.rate(lower, np.array([-1.0]))[0] == 0.0
    beyond = np.array([3.0e12])
    assert law.projection.estimate(beyond)[0] == 2.68e12
    assert law.projection.rate(beyond, np.array([0.0]))[0] < 0  # returns into the set


def test_the_valve_inverts_the_orifice_with_and_against_the_load(law_with):
    """Whatever the signs of η_i and F_i, the actuator's flow A μ x_v g returns θ1·η_i."""
    x, _, _, H, P = hand_built(4)
    F = np.array([2.0e4, -2.0e4, 1.0e4, -1.0e4])  # load pressures up to 3.3 of Ps = 5 MPa
    law = law_with("arc", H, P)
    xi = law.initial_state()
    eh = hydraulic()
    signs = []
    for s in (1.0, -1.0):
        u = law.output(0.0, xi, s * x, F)
        flow = eh.derivative(0.0, F, u, s * x) - eh.derivative(0.0, F, np.zeros(4), s * x)
        eta = law.flow(xi, s * x, F)
        np.testing.assert_allclose(flow, ALPHA * eta, rtol=1e-10)
        signs.append(np.sign(eta) * np.sign(F))
    assert np.all(np.ptp(signs, axis=0) == 2)  # each valve both with and against its load


@pytest.mark.parametrize("kind", ["arc", "backstepping"])
def test_the_openings_of_a_run_are_its_laws_sample_by_sample_to_the_last_bit(kind, law_with):
    """The law signals' valve openings, computed in one compiled loop over a run's samples
    (suspctl.kernels.outputs), are the law's output at each sample."""
    samples = [hand_built(20 + k) for k in range(6)]
    law = law_with(kind, samples[0][3], samples[0][4], **(
        {"initial_estimate": 1.5e12} if kind == "arc" else {}))
    t = np.linspace(0.0, 0.5, len(samples))
    x = np.column_stack([s[0] for s in samples])
    F = np.column_stack([s[1] for s in samples])
    xi = np.vstack([law.initial_state()] * len(samples)).T
    xi[:, 1::2] *= 1.3  # estimates that move (ARC's θ̂1; the backstepping law has none)
    one_by_one = np.column_stack([law.output(t[k], xi[:, k], x[:, k], F[:, k])
                                  for k in range(t.size)])
    np.testing.assert_array_equal(outputs(law.kernel(), t, xi, x, F, 4), one_by_one)


def test_the_valve_floors_a_vanishing_pressure_drop():
    F = np.array([1.2 * AREA * PS, -1.2 * AREA * PS, 0.5 * AREA * PS])
    flow = np.array([1.0, -1.0, 1.0])
    got = valve_opening(flow, F, area=AREA, valve_constant=MU, supply_pressure=PS,
                        min_drop=0.01)
    np.testing.assert_allclose(got, flow / (AREA * MU * np.sqrt([0.01 * PS, 0.01 * PS,
                                                                 0.5 * PS])), rtol=1e-12)


# -- the backstepping baseline ---------------------------------------------------------------

@pytest.mark.parametrize("n_weight", [None, 2.0e5])
def test_backstepping_error_dynamics_and_m(n_weight, law_with):
    """ė1 = −(MᵀM + Π)e1 − H B_w w with (αA²C2 + H)B_w = 2MᵀN; N → ∞ gives M = 0."""
    x, F, w, H, _ = hand_built(3)
    Pi = np.diag([80.0, 90.0, 100.0, 110.0])
    law = law_with("backstepping", H, feedback=Pi,
                   n_weight=None if n_weight is None else n_weight * np.eye(4))
    if n_weight is None:
        assert not law.m.any()
    else:
        np.testing.assert_allclose(2 * law.m.T @ (n_weight * np.eye(4)),
                                   (ALPHA * AREA**2 * law.loop.C2 + H) @ BW, rtol=1e-10)
        assert np.abs(law.m).max() > 0
    u = law.output(0.0, np.zeros(0), x, F)
    xdot = CAR.rhs(0.0, x, F, w, np.zeros(4))
    de1 = hydraulic().derivative(0.0, F, u, x) - H @ xdot
    e1 = F - H @ x
    np.testing.assert_allclose(de1, -(law.m.T @ law.m + Pi) @ e1 - H @ BW @ w, rtol=1e-9,
                               atol=1e-6 * np.abs(H @ xdot).max())


def test_a_force_loop_needs_its_electro_hydraulic_actuator():
    entry = {k: v for k, v in EXPERIMENT["controllers"]["arc"].items() if k != "actuator"}
    with pytest.raises(ValidationError, match="electro_hydraulic"):
        ArcHinfSpec.model_validate({**entry, "actuator": [{"type": "saturated",
                                                           "force_max": 3000.0}]})


# -- disturbance, road, pooled summaries -------------------------------------------------------

def test_the_force_rate_disturbance_is_the_printed_square_wave():
    d = ForceRateDisturbance(1.0, 4)
    assert [d.rate(t) for t in (0.2, 0.9, 1.4, 1.6, 2.2)] == [1.0, -1.0, -1.0, 1.0, 1.0]
    np.testing.assert_array_equal(d.applied(0.0, np.full(4, 0.25), np.arange(4.0), None),
                                  np.arange(4.0) + 0.25)
    np.testing.assert_array_equal(d.derivative(1.0, np.zeros(4), np.zeros(4), None),
                                  -np.ones(4))


def test_white_samples_have_the_printed_spread_and_are_held_linearly():
    road = WhiteSamplesSpec(type="white_samples", roughness=256e-6, speed=20.0,
                            sample_time=1e-3, duration=20.0, wheelbase_delay=False, seed=3)
    assert road.sigma == pytest.approx(2 * np.pi * 0.1 * np.sqrt(256e-6 * 20.0))
    t = np.arange(0.0, 20.0 + 1e-9, 5e-4)
    profile = road.profile(t, np.zeros(4))
    samples = profile.z[0, ::2]
    assert np.std(samples) == pytest.approx(road.sigma, rel=0.02)
    np.testing.assert_allclose(profile.z[:, 1::2][0], 0.5 * (samples[:-1] + samples[1:]))
    np.testing.assert_allclose(profile.zdot[0, ::2][:-1], np.diff(samples) / 1e-3)
    assert np.array_equal(profile.z[0], profile.z[3])  # one sequence under every wheel
    delayed = road.profile(t, np.array([0.0, 0.0, 0.13, 0.13]))
    np.testing.assert_allclose(delayed.z[2, 260:], delayed.z[0, :-260], atol=1e-15)


def test_pooled_summaries_are_over_the_runs():
    runs = [{"heave": {"rms": v, "peak": 2 * v}, "engine": "rk4"} for v in (1.0, 2.0, 4.0)]
    got = pooled(runs, ["heave"])
    assert got["heave"]["rms"] == {"mean": 7 / 3, "std": pytest.approx(np.std([1, 2, 4],
                                                                              ddof=1)),
                                   "min": 1.0, "max": 4.0, "n": 3}
    assert got["heave"]["peak"]["max"] == 8.0


# -- through the pipeline --------------------------------------------------------------------

def test_a_shortened_bump_runs_with_bounded_strokes_and_theta(write_experiment, shared_cache):
    """ch7_2_bump for 1.4 s (the bump and its first rebound), ARC and passive: the ARC
    strokes stay within y_max, the estimate within its set, the law's signals and the
    Fig. 7.8 responses reach metrics.json."""
    data = yaml.safe_load(BUMP.read_text())
    data["inputs"]["bump"]["duration"] = 1.4
    data["controllers"] = {c: data["controllers"][c] for c in ("passive", "virtual_force",
                                                                "arc")}
    data["variants"], data["claims"], data["published"] = {}, [], []
    data["report"]["figure_controllers"] = ["passive", "arc"]
    data["simulation"].pop("step_check")
    path = write_experiment(data)
    evaluation = suspctl.evaluate(path, cache_dir=shared_cache)  # the designs: once a session
    m = evaluation.metrics()
    arc = m["runs"]["arc"]["bump"]
    assert arc["engine"] == "rk4"
    assert max(arc[f"stroke_{w}"]["peak_ratio"] for w in ("fl", "fr", "rl", "rr")) < 1
    assert arc["heave"]["peak"] < m["runs"]["passive"]["bump"]["heave"]["peak"]
    theta = arc["traces"]["theta1_estimate"]
    assert 0.67e12 <= theta["peak"] <= 2.68e12
    assert set(arc["traces"]) >= {"e1_fl", "valve_rr", "theta1_estimate"}
    response = m["controllers"]["virtual_force"]["design"]["frequency_response"]
    assert len(response["closed_loop"]["roll"]["w4"]) == len(response["omega_rad_s"])
