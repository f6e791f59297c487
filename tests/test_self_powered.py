"""The self-powered criterion (8.11)–(8.13), its sign map, and the mode variable (8.14)."""

from __future__ import annotations

import numpy as np
import pytest

from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.evaluation.self_powered import (BRAKE, DRIVE, MODES, REGENERATION, Mode, classify,
                                             criterion, iso_road_psd, mode_times, sign_map,
                                             white_noise_criterion)
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.roads.profile import time_grid
from suspctl.simulation.linear import simulate
from suspctl.vehicles.quarter_car import QuarterCarSpec

K_2_44 = LinearController.static([[10098.0, 49655.0, -1896.0, 909.0]])
TB3810 = (16.06, 88.0)
"""R (Ω), ki (N/A) of the experiment's motor: ki²/R ≈ 482 N·s/m, too weak for (2.44)."""
STRONG = (2.0, 100.0)
"""A hypothetical motor with ki²/R = 5000 N·s/m."""


@pytest.fixture(scope="module")
def plant():
    return QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8).build() \
        .linear_plant(Limits())


def test_the_mode_variable_finds_the_zones_of_fig_8_6():
    R, ki = 2.0, 4.0
    gammas = np.array([2.0, 0.5, 0.0, -0.25, -0.75, -1.0, -1.5, -4.0])
    expected = [DRIVE, DRIVE, DRIVE, REGENERATION, REGENERATION, BRAKE, BRAKE, BRAKE]
    for v in (0.5, -0.5):
        i = gammas * ki * v / R  # γ = (R/ki)(i/v), exact in binary
        codes = classify(R, ki, i, v)
        assert codes.tolist() == expected
        pa, ps = ki * v * i, R * i**2 + ki * v * i  # (8.4), (8.5)
        zone_i, zone_ii = (pa >= 0) & (ps >= 0), (pa < 0) & (ps >= 0)
        zone_iii = (pa < 0) & (ps < 0)
        assert np.array_equal(codes == DRIVE, zone_i)
        assert np.array_equal(codes == BRAKE, zone_ii)
        assert np.array_equal(codes == REGENERATION, zone_iii)
    assert classify(R, ki, [3.0, -3.0, 0.0], 0.0).tolist() == [DRIVE] * 3  # at rest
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
