"""The self-powered criterion (8.11)–(8.13), its sign map, and the mode variable (8.14)."""

from __future__ import annotations

import numpy as np
import pytest

from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.evaluation.self_powered import (BRAKE, DRIVE, MODES, REGENERATION, Mode,
                                             charging_bound, criterion, iso_road_psd,
                                             mode_code, mode_times, power_balance_bound,
                                             sign_map, white_noise_criterion,
                                             white_noise_powers)
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.roads.profile import time_grid
from suspctl.simulation.linear import simulate
from suspctl.vehicles.quarter_car import QuarterCarSpec

K_2_44 = LinearController.static([[10098.0, 49655.0, -1896.0, 909.0]])
TB3810 = (16.06, 88.0)
"""R (Ω), ki (N/A) of the experiment's motor: ki²/R ≈ 482 N·s/m, too weak for (2.44)."""
STRONG = (2.0, 100.0)
"""A hypothetical motor with ki²/R = 5000 N·s/m."""


def quarter_car(**params):
    spec = QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8)
    if params:
        spec = spec.model_copy(update={"params": spec.params.model_copy(update=params)})
    return spec.build()


@pytest.fixture(scope="module")
def plant():
    return quarter_car().linear_plant(Limits())


def test_the_mode_variable_finds_the_zones_of_fig_8_6():
    R, ki = 2.0, 4.0
    gammas = np.array([2.0, 0.5, 0.0, -0.25, -0.75, -1.0, -1.5, -4.0])
    expected = [DRIVE, DRIVE, DRIVE, REGENERATION, REGENERATION, BRAKE, BRAKE, BRAKE]
    for v in (0.5, -0.5):
        i = gammas * ki * v / R  # γ = (R/ki)(i/v), exact in binary
        codes = np.array([mode_code(R, ki, x, v) for x in i])
        assert codes.tolist() == expected
        pa, ps = ki * v * i, R * i**2 + ki * v * i  # (8.4), (8.5)
        zone_i, zone_ii = (pa >= 0) & (ps >= 0), (pa < 0) & (ps >= 0)
        zone_iii = (pa < 0) & (ps < 0)
        assert np.array_equal(codes == DRIVE, zone_i)
        assert np.array_equal(codes == BRAKE, zone_ii)
        assert np.array_equal(codes == REGENERATION, zone_iii)
    assert [mode_code(R, ki, x, 0.0) for x in (3.0, -3.0, 0.0)] == [DRIVE] * 3  # at rest
    assert MODES[BRAKE] is Mode.BRAKE


def test_mode_times_count_steps():
    codes = np.array([DRIVE, DRIVE, BRAKE, REGENERATION, REGENERATION, REGENERATION])
    assert mode_times(codes, 0.5) == {"drive": 1.0, "brake": 0.5, "regeneration": 1.5}


@pytest.mark.parametrize("motor", [TB3810, STRONG])
def test_white_noise_criterion_two_ways(plant, motor):
    cl = close_loop(plant, K_2_44)
    r = white_noise_criterion(cl, *motor)
    assert r["rel_diff"] < 1e-3
    assert (r["gramian"] < 0) == (motor is STRONG)


@pytest.mark.parametrize("motor", [TB3810, STRONG])
def test_criterion_is_the_mean_source_power_of_a_long_random_road(plant, motor):
    """Ē_s (8.11) with the ISO road's G0 against (1/T)∫(R·i² + ki·v·i) dt of the ideal
    active suspension, i = u/ki (8.3), (8.5)."""
    R, ki = motor
    road = Iso8608Spec(type="iso8608", road_class="C", speed=12.5, duration=60.0, seed=4)
    dt = 2e-3
    profile = road.profile(time_grid(road.duration, dt), np.zeros(1))
    cl = close_loop(plant, K_2_44)
    z = simulate(cl.A, cl.Bw, profile.zdot, dt)
    i = (cl.C["force"] @ z)[0] / ki
    v = (cl.C["stroke_velocity"] @ z)[0]
    mean_power = np.mean(R * i**2 + ki * v * i)
    level, band = iso_road_psd(road)
    expected = criterion(cl, R, ki, level=level, band=band)
    assert mean_power == pytest.approx(expected, rel=0.03)


def test_sign_map_agrees_with_the_criterion_and_its_threshold(plant):
    R = np.array([1.0, 4.0, 16.06])
    ki = np.array([40.0, 88.0, 200.0])
    scales = np.array([0.25, 1.0])
    m = sign_map(plant, K_2_44, R, ki, scales, n=20000)
    for a_idx, a in enumerate(scales):
        scaled = LinearController.static(a * K_2_44.Dc)
        for r_idx, ki_idx in [(0, 1), (2, 1), (1, 2)]:
            direct = criterion(close_loop(plant, scaled), R[r_idx], ki[ki_idx], n=20000)
            assert m["average_power"][a_idx, r_idx, ki_idx] == pytest.approx(direct, rel=1e-9)
    damping = ki[None, :] ** 2 / R[:, None]
    assert np.array_equal(m["self_powered"],
                          damping[None] > m["threshold_damping"][:, None, None])
    # The motor of the experiment cannot self-power (2.44) but can a quarter of it.
    assert m["threshold_damping"][1] > TB3810[1] ** 2 / TB3810[0] > m["threshold_damping"][0]


@pytest.mark.parametrize("convention", ["one_sided", "two_sided"])
def test_criterion_on_either_road_convention_is_the_mean_source_power(plant, convention):
    """G0 of the road follows its convention: the two-sided road doubles Ē_s (8.11), and
    each matches the mean source power of a long run on that road."""
    R, ki = STRONG
    road = Iso8608Spec(type="iso8608", road_class="C", speed=12.5, duration=60.0, seed=4,
                       convention=convention)
    dt = 2e-3
    cl = close_loop(plant, K_2_44)
    z = simulate(cl.A, cl.Bw, road.profile(time_grid(road.duration, dt), np.zeros(1)).zdot, dt)
    i = (cl.C["force"] @ z)[0] / ki
    v = (cl.C["stroke_velocity"] @ z)[0]
    level, band = iso_road_psd(road)
    one_sided = iso_road_psd(road.model_copy(update={"convention": "one_sided"}))[0]
    assert level == pytest.approx(one_sided * (2 if convention == "two_sided" else 1))
    assert np.mean(R * i**2 + ki * v * i) == pytest.approx(
        criterion(cl, R, ki, level=level, band=band), rel=0.03)


def test_power_balance_bound_is_the_tire_spring_power_without_tire_damping():
    """With ct = 0 the road feeds the car kt/2 per unit intensity whatever the law (Itô on the
    tire deflection), all of which a locked suspension could take: the bound is −kt/2."""
    car = quarter_car(ct=0.0)
    assert power_balance_bound(car.linear_plant(Limits())) == pytest.approx(-car.kt / 2,
                                                                            rel=1e-6)


def test_power_balance_bound_lies_between_the_mechanical_energy_and_a_stiff_absorber(plant):
    """The car's mechanical energy is one storage: the bound is no lower than
    −(kt + ct²/mu)/2. A law absorbing through a stiff damper, F = (cs − c)·v with c = 1e5
    N·s/m (near the best damper), reaches E[F·v] close above it, and (2.44) and its
    scalings stay above it."""
    car = quarter_car()
    bound = power_balance_bound(plant)
    assert bound >= -(car.kt + car.ct**2 / car.mu) / 2 * (1 + 1e-9)
    c_v = plant.output("stroke_velocity").C
    absorber = LinearController.static((car.cs - 1e5) * c_v)
    _, p_fv = white_noise_powers(close_loop(plant, absorber))
    assert bound <= p_fv <= 0.995 * bound
    m = sign_map(plant, K_2_44, [2.0], [100.0], [0.25, 1.0, 4.0], n=20000)
    assert np.all(m["force_velocity_power"] > bound)


def test_white_noise_powers_are_the_criterion_s_affine_parts(plant):
    cl = close_loop(plant, K_2_44)
    p_ff, p_fv = white_noise_powers(cl)
    for R, ki in (TB3810, STRONG):
        assert white_noise_criterion(cl, R, ki)["gramian"] == pytest.approx(
            R / ki**2 * p_ff + p_fv, rel=1e-12)
    assert p_ff > 0 > p_fv


def test_charging_bound_by_hand():
    """Steps (the last sample closes the grid): F*·v < 0 on the first four, with |v| 0.5, 0.4,
    0.3, 0.1 and |F*| 1, 1, 2, 4: u·Σ|F*| is 0.5, 0.8, 1.2, 0.8 at u = |v|, best at
    u = 0.3 m/s; the fifth step (F*·v > 0, driving) never charges."""
    force = np.array([[-1.0, -1.0, 2.0, 4.0, 5.0, 0.0]])
    velocity = np.array([[0.5, 0.4, -0.3, -0.1, 2.0, 9.0]])
    energy, speed = charging_bound(force, velocity, 0.5)
    assert energy == pytest.approx([1.2 * 0.5]) and speed == pytest.approx([0.3])
    # R/ki² = 0.05: w = |v| − 0.05|F*| = 0.45, 0.35, 0.2, −0.1 → 0.45, 0.7, 0.8: best 0.2.
    energy, speed = charging_bound(force, velocity, 0.5, resistance_ratio=0.05)
    assert energy == pytest.approx([0.8 * 0.5]) and speed == pytest.approx([0.2])
    # Forces along the velocities drive: nothing to charge.
    assert charging_bound(np.abs(force), np.abs(velocity), 1.0)[0] == pytest.approx([0.0])


def test_charging_bound_is_the_best_constant_voltage():
    """Against a direct search over capacitor voltages: for each u, the energy u·|F*| summed
    over the steps that can charge, |v| − (R/ki²)|F*| ≥ u and F*·v < 0."""
    rng = np.random.default_rng(3)
    force, velocity = rng.normal(0, 300, (2, 1001)), rng.normal(0, 0.2, (2, 1001))
    ratio, dt = 2.0 / 88.0**2, 1e-3
    energy, speed = charging_bound(force, velocity, dt, ratio)
    for row in range(2):
        f, v = force[row, :-1], velocity[row, :-1]
        w = np.abs(v) - ratio * np.abs(f)
        can = f * v < 0
        direct = [u * np.sum(np.abs(f)[can & (w >= u)]) * dt for u in np.linspace(0, 0.8, 4001)]
        assert max(direct) <= energy[row] * (1 + 1e-12)
        assert max(direct) == pytest.approx(energy[row], rel=2e-3)
        at = speed[row] * np.sum(np.abs(f)[can & (w >= speed[row])]) * dt
        assert at == pytest.approx(energy[row], rel=1e-12)
