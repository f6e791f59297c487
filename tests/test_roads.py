"""Road inputs: formulas, consistency of z and ż, wheel delays, and the ISO 8608 PSD."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid
from scipy.signal import welch

from suspctl.roads.bump import BumpSpec
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.roads.profile import time_grid
from suspctl.roads.raised_cosine import RaisedCosineSpec
from suspctl.roads.sine import SineSpec
from suspctl.roads.velocity_pulse import VelocityPulseSpec

DT = 1e-4
T = time_grid(2.0, DT)
SPECS = [
    BumpSpec(type="bump", amplitude=0.06, length=5, speed=12.5, duration=2),
    VelocityPulseSpec(type="velocity_pulse", amplitude=0.5, frequency=5, duration=2),
    RaisedCosineSpec(type="raised_cosine", height=0.02, omega=8 * np.pi, duration=2),
    SineSpec(type="sine", amplitude=0.03, frequency=3, duration=2),
]


@pytest.mark.parametrize("spec", SPECS, ids=lambda s: s.type)
def test_velocity_is_the_derivative_of_displacement(spec):
    r = spec.profile(T, np.zeros(1))
    z = r.z[0, 0] + cumulative_trapezoid(r.zdot[0], T, initial=0)
    assert np.max(np.abs(z - r.z[0])) < 1e-6 * max(np.max(np.abs(r.z)), 1e-3)


def test_bump_formula_1_8():
    spec = SPECS[0]
    r = spec.profile(T, np.zeros(1))
    half = spec.length / spec.speed / 2
    assert r.z[0, int(round(half / DT))] == pytest.approx(spec.amplitude)
    assert np.all(r.z[0, T > spec.length / spec.speed + DT] == 0)


def test_velocity_pulse_lasts_one_period_3_32():
    spec = SPECS[1]
    r = spec.profile(T, np.zeros(1))
    assert np.max(r.zdot) == pytest.approx(0.5, rel=1e-6)
    assert np.all(r.zdot[0, T > 1 / spec.frequency + DT] == 0)


def test_raised_cosine_sits_between_start_and_end_5_24():
    r = SPECS[2].profile(T, np.zeros(1))
    on = np.nonzero(r.z[0])[0]
    assert T[on[0]] > 1.0 and T[on[-1]] < 1.25
    assert np.max(r.z) == pytest.approx(0.02, rel=1e-6)


@pytest.mark.parametrize("spec", SPECS[:3], ids=lambda s: s.type)
def test_rear_wheel_sees_the_front_input_delayed(spec):
    delay = 0.1
    r = spec.profile(T, np.array([0.0, delay]))
    shift = int(round(delay / DT))
    np.testing.assert_allclose(r.z[1, shift:], r.z[0, :-shift], atol=1e-12)


def test_iso_road_delay_is_an_exact_shift():
    spec = Iso8608Spec(type="iso8608", road_class="C", speed=12.5, duration=20, seed=4)
    t = time_grid(20, 1e-3)
    r = spec.profile(t, np.array([0.0, 0.216]))
    np.testing.assert_allclose(r.z[1, 216:], r.z[0, :-216], atol=1e-12)


def test_iso_road_is_seeded():
    spec = Iso8608Spec(type="iso8608", road_class="B", speed=20, duration=5, seed=7)
    t = time_grid(5, 1e-3)
    a, b = spec.profile(t, np.zeros(1)), spec.profile(t, np.zeros(1))
    np.testing.assert_array_equal(a.z, b.z)
    other = spec.model_copy(update={"seed": 8}).profile(t, np.zeros(1))
    assert not np.allclose(a.z, other.z)


# Table 1.1: σ (1e-3 m) of each class over 0.011 < n < 2.83 m⁻¹ (geometric mean).
TABLE_1_1_SIGMA = {"A": 3.81, "B": 7.61, "C": 15.23, "D": 30.45, "E": 60.90, "F": 121.80,
                   "G": 243.61, "H": 487.22}


@pytest.mark.parametrize("road_class", list("ABCDEFGH"))
def test_band_sigma_matches_table_1_1(road_class):
    spec = Iso8608Spec(type="iso8608", road_class=road_class, speed=20, duration=10)
    assert spec.displacement_sigma() * 1e3 == pytest.approx(TABLE_1_1_SIGMA[road_class], rel=2e-3)


@pytest.mark.parametrize("road_class", ["A", "C", "H"])
def test_long_realisation_has_the_class_psd_and_sigma(road_class):
    """Welch estimate of the displacement PSD, averaged over octave bands of 0.011–2.83 m⁻¹,
    within ±15 % of Gq(n0)(n/n0)^−2; the realisation's RMS within 5 % of Table 1.1's σ."""
    V, dt, duration = 20.0, 0.005, 3000.0
    spec = Iso8608Spec(type="iso8608", road_class=road_class, speed=V, duration=duration, seed=11)
    z = spec.profile(time_grid(duration, dt), np.zeros(1)).z[0]
    f, g_t = welch(z, fs=1 / dt, nperseg=int(400 / dt), window="hann", detrend=False)
    n, g_n = f / V, g_t * V  # temporal → spatial PSD
    gq = spec.gq_n0
    edges = 0.011 * 2.0 ** np.arange(0, 9)
    edges = edges[edges <= 2.83]
    for lo, hi in zip(edges[:-1], edges[1:]):
        band = (n >= lo) & (n < hi)
        expected = np.mean(gq * (n[band] / 0.1) ** -2)
        assert np.mean(g_n[band]) == pytest.approx(expected, rel=0.15), (lo, hi)
    assert np.std(z) * 1e3 == pytest.approx(TABLE_1_1_SIGMA[road_class], rel=0.05)


def test_road_velocity_psd_is_flat_1_12():
    V, dt = 12.5, 1e-3
    spec = Iso8608Spec(type="iso8608", road_class="C", speed=V, duration=400, seed=2)
    zdot = spec.profile(time_grid(400, dt), np.zeros(1)).zdot[0]
    f, g = welch(zdot, fs=1 / dt, nperseg=int(20 / dt))
    band = (f > 0.5) & (f < 30)
    assert np.mean(g[band]) == pytest.approx(spec.velocity_psd(), rel=0.05)


def test_one_roughness_only():
    with pytest.raises(ValueError):
        Iso8608Spec(type="iso8608", road_class="C", roughness=1e-6, speed=1, duration=1)


def test_iso_road_reads_one_sided_by_default():
    """ISO 8608's one-sided PSD is the default, so experiments that do not say keep their road."""
    spec = Iso8608Spec(type="iso8608", road_class="C", speed=12.5, duration=4, seed=3)
    assert spec.convention == "one_sided"
    t = time_grid(4, 1e-3)
    explicit = spec.model_copy(update={"convention": "one_sided"})
    np.testing.assert_array_equal(spec.profile(t, np.zeros(1)).z,
                                  explicit.profile(t, np.zeros(1)).z)


def test_two_sided_road_is_the_one_sided_road_scaled_by_root_two():
    spec = Iso8608Spec(type="iso8608", road_class="D", speed=20, duration=5, seed=5)
    two = spec.model_copy(update={"convention": "two_sided"})
    t = time_grid(5, 1e-3)
    a, b = spec.profile(t, np.zeros(1)), two.profile(t, np.zeros(1))
    np.testing.assert_allclose(b.z, np.sqrt(2) * a.z, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(b.zdot, np.sqrt(2) * a.zdot, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("convention, sides", [("one_sided", 1), ("two_sided", 2)])
def test_iso_road_variance_is_the_closed_form_of_its_convention(convention, sides):
    """σz² = s·Gq(n0)·n0²·(1/n_min − 1/n_max) and σż² = s·4π²·Gq(n0)·n0²·V²·(n_max − n_min)
    (s = 1 one-sided, ISO 8608; s = 2 two-sided, the book's (1.14)/(1.16)), written out here
    independently of the spec's methods; the realisation's mean squares over the record."""
    gq, n0, V, n_min, n_max = 256e-6, 0.1, 12.5, 0.011, 2.83
    spec = Iso8608Spec(type="iso8608", road_class="C", speed=V, duration=800, seed=9,
                       convention=convention)
    r = spec.profile(time_grid(800, 2e-3), np.zeros(1))
    var_z = sides * gq * n0**2 * (1 / n_min - 1 / n_max)
    var_zdot = sides * 4 * np.pi**2 * gq * n0**2 * V**2 * (n_max - n_min)
    assert np.mean(r.z[0] ** 2) == pytest.approx(var_z, rel=0.01)
    assert np.mean(r.zdot[0] ** 2) == pytest.approx(var_zdot, rel=0.01)
    assert spec.displacement_sigma() ** 2 == pytest.approx(var_z, rel=1e-12)
    assert spec.velocity_psd() * V * (n_max - n_min) == pytest.approx(var_zdot, rel=1e-12)


def test_unknown_convention_is_rejected():
    with pytest.raises(ValueError, match="convention"):
        Iso8608Spec(type="iso8608", road_class="C", speed=1, duration=1, convention="both")
