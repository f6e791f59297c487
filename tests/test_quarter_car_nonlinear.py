"""Nonlinear quarter car (4.1)–(4.5): equilibrium, linearisation, energy, the linear limit."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from pydantic import ValidationError
from scipy.integrate import solve_ivp

from suspctl.limits import Limits
from suspctl.roads.profile import RoadProfile
from suspctl.vehicles.corners import SineForce
from suspctl.vehicles.quarter_car import QuarterCar
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear, QuarterCarNonlinearSpec

LIMITS = Limits(stroke_max=0.038, force_max=4.0)


def bench(**changes) -> QuarterCarNonlinear:
    model = QuarterCarNonlinearSpec(model="quarter_car_nonlinear", preset="table_4_1").build()
    return dataclasses.replace(model, **changes)


def test_presets_and_params():
    spec = QuarterCarNonlinearSpec(model="quarter_car_nonlinear", preset="table_5_3",
                                   params={"ms": 3.0})
    model = spec.build()
    assert (model.ms, model.mu, model.ks1, model.kn1) == (3.0, 1.0, 900.0, 10.0)
    assert (model.kf, model.bf, model.be, model.bc) == (2500.0, 5.0, 8.0, 7.0)
    with pytest.raises(ValidationError, match="params.ms is required"):
        QuarterCarNonlinearSpec(model="quarter_car_nonlinear", params={"mu": 1.0})


def test_static_equilibrium():
    model = bench()
    assert np.array_equal(model.rhs(0.0, np.zeros(4), [0.0], [0.0], [0.0]), np.zeros(4))
    assert model.static_tire_loads() == pytest.approx([(2.45 + 1.0) * 9.81], rel=1e-12)
    assert model.signal_meta(LIMITS)["tire_load"].limit == pytest.approx(3.45 * 9.81)


def test_damper_switches_between_extension_and_compression():
    model = bench(kn1=0.0)
    v = 0.1
    extension = model.rhs(0.0, [0.0, v, 0.0, 0.0], [0.0], [0.0], [0.0])
    compression = model.rhs(0.0, [0.0, -v, 0.0, 0.0], [0.0], [0.0], [0.0])
    assert extension[1] == pytest.approx(-model.be * v / model.ms, rel=1e-12)
    assert compression[1] == pytest.approx(model.bc * v / model.ms, rel=1e-12)


def test_undamped_natural_frequencies_match_the_two_mass_quadratic():
    model = bench(be=0.0, bc=0.0, bf=0.0)
    ms, mu, ks, kt = model.ms, model.mu, model.ks1, model.kf
    # ω⁴ − (ks/ms + (ks + kt)/mu) ω² + ks·kt/(ms·mu) = 0
    w2 = np.roots([1.0, -(ks / ms + (ks + kt) / mu), ks * kt / (ms * mu)])
    eig = np.linalg.eigvals(model.linear_plant(LIMITS).A)
    assert np.max(np.abs(eig.real)) < 1e-9 * np.max(np.abs(eig))
    assert np.sort(np.abs(eig.imag))[::2] == pytest.approx(np.sort(np.sqrt(w2)), rel=1e-10)


def test_undamped_free_response_conserves_energy_with_the_quartic_term():
    model = bench(be=0.0, bc=0.0, bf=0.0, kn1=2.0e6)
    x0 = np.array([0.03, 0.0, -0.002, 0.1])

    def energy(x):
        zs, vs, zu, vu = x
        d = zs - zu
        return (0.5 * model.ms * vs**2 + 0.5 * model.mu * vu**2 + 0.5 * model.ks1 * d**2
                + 0.25 * model.kn1 * d**4 + 0.5 * model.kf * zu**2)

    quartic0 = 0.25 * model.kn1 * (x0[0] - x0[2]) ** 4
    assert quartic0 > 0.3 * energy(x0)  # the cubic spring carries a real share
    sol = solve_ivp(lambda t, x: model.rhs(t, x, [0.0], [0.0], [0.0]), (0.0, 2.0), x0,
                    method="DOP853", rtol=1e-10, atol=1e-13, dense_output=True)
    e = energy(sol.sol(np.linspace(0.0, 2.0, 2001)))
    assert np.max(np.abs(e - energy(x0))) < 1e-6 * energy(x0)


def linear_equivalent(model: QuarterCarNonlinear) -> QuarterCar:
    return QuarterCar(ms=model.ms, mu=model.mu, ks=model.ks1, cs=model.be, kt=model.kf,
                      ct=model.bf, g=model.g)


def test_agrees_with_the_linear_quarter_car_when_kn1_is_0_and_be_equals_bc():
    model = bench(kn1=0.0, bc=8.0)
    linear = linear_equivalent(model).linear_plant(LIMITS)
    rng = np.random.default_rng(0)
    for _ in range(20):
        zs, vs, zu, vu, zr, vr, u = rng.normal(scale=[0.02, 0.3, 0.01, 0.5, 0.01, 0.2, 3.0])
        xd = model.rhs(0.0, [zs, vs, zu, vu], [u], [zr], [vr])
        # (2.1) in x1 = zs − zu, x2 = zu − zr, x3 = żs, x4 = żu, w = żr
        x = np.array([zs - zu, zu - zr, vs, vu])
        expected = linear.A @ x + linear.B[:, 0] * u + linear.Bw[:, 0] * vr
        assert [xd[0] - xd[2], xd[2] - vr, xd[1], xd[3]] == pytest.approx(expected, rel=1e-12,
                                                                           abs=1e-12)
        acc = linear.output("body_acc")
        s = model.signals(np.array([[zs], [vs], [zu], [vu]]), np.array([[u]]), np.array([[zr]]),
                          np.array([[vr]]))
        expected_acc = (acc.C @ x + acc.D[:, 0] * u + acc.F[:, 0] * vr)[0]
        assert s["body_acc"][0] == pytest.approx(expected_acc, rel=1e-12)


def test_linear_plant_is_the_central_difference_jacobian_of_rhs():
    model = bench()  # be ≠ bc: the central difference of the damper at 0 is (be + bc)/2
    plant = model.linear_plant(LIMITS)
    h = 1e-6

    def f(x, u, zr, vr):
        return model.rhs(0.0, x, [u], [zr], [vr])

    jac_x = np.column_stack([(f(h * e, 0, 0, 0) - f(-h * e, 0, 0, 0)) / (2 * h) for e in np.eye(4)])
    jac_u = (f(np.zeros(4), h, 0, 0) - f(np.zeros(4), -h, 0, 0)) / (2 * h)
    jac_w = np.column_stack([(f(np.zeros(4), 0, h, 0) - f(np.zeros(4), 0, -h, 0)) / (2 * h),
                             (f(np.zeros(4), 0, 0, h) - f(np.zeros(4), 0, 0, -h)) / (2 * h)])
    assert jac_x == pytest.approx(plant.A, rel=1e-6, abs=1e-6)
    assert jac_u == pytest.approx(plant.B[:, 0], rel=1e-6)
    assert jac_w == pytest.approx(plant.Bw, rel=1e-6, abs=1e-6)
    assert plant.A[1, 1] == pytest.approx(-(8.0 + 7.0) / 2 / 2.45)


def test_linear_outputs_match_the_signals_in_the_linear_limit():
    model = bench(kn1=0.0, bc=8.0)
    plant = model.linear_plant(LIMITS)
    rng = np.random.default_rng(1)
    x, u, zr, vr = (rng.normal(size=(4, 50)), rng.normal(size=(1, 50)),
                    rng.normal(size=(1, 50)), rng.normal(size=(1, 50)))
    signals = model.signals(x, u, zr, vr)
    w = model.disturbance(RoadProfile(np.arange(50) * 1e-3, zr, vr))
    assert set(signals) == {o.signal.name for o in plant.outputs}
    for o in plant.outputs:
        assert signals[o.signal.name] == pytest.approx((o.C @ x + o.D @ u + o.F @ w)[0],
                                                       rel=1e-10, abs=1e-12)


def test_disturbance_force_acts_on_the_sprung_mass():
    force = SineForce(amplitude=1.0, frequency=1 / (2 * np.pi), until=1.0)  # Fl = sin t, (5.25)
    model = bench(disturbance_force=force)
    assert model.rhs(0.5, np.zeros(4), [0.0], [0.0], [0.0])[1] == pytest.approx(
        np.sin(0.5) / model.ms, rel=1e-12)
    assert model.rhs(1.5, np.zeros(4), [0.0], [0.0], [0.0])[1] == 0.0
    t = np.array([0.5, 1.5])
    zero = np.zeros((1, 2))
    acc = model.signals(np.zeros((4, 2)), zero, zero, zero, t=t)["body_acc"]
    assert acc == pytest.approx([np.sin(0.5) / model.ms, 0.0])
    with pytest.raises(ValueError, match="pass t"):
        model.signals(np.zeros((4, 2)), zero, zero, zero)
