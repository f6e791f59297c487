"""ISO 8608 random road, (1.10)–(1.12) and Table 1.1.

Gq(n) = Gq(n0)·(n/n0)^−2 with n0 = 0.1 m⁻¹ (the book calls the standard "ISO 2631"; it is
ISO 8608). The road is synthesised as a sum of harmonics with seeded random phases and the
class's amplitudes on the band n_min ≤ n ≤ n_max (Table 1.1's band 0.011–2.83 m⁻¹):
z(t) = Σ_k √(2·G_t(f_k)·Δf)·cos(2πf_k t + φ_k), G_t(f) = Gq(f/V)/V, computed by one inverse
FFT. The velocity żr is the exact derivative of the same sum, so the road velocity has the
flat PSD 4π²·Gq(n0)·n0²·V of (1.12) over the band; a wheel delay τ is an exact phase shift.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import model_validator

from suspctl.section import Positive
from suspctl.roads.base import RoadSpec
from suspctl.roads.profile import RoadProfile

N0 = 0.1
"""Reference spatial frequency n0 (m⁻¹)."""

CLASS_ROUGHNESS = {c: 16e-6 * 4**i for i, c in enumerate("ABCDEFGH")}
"""Table 1.1: Gq(n0) (m³), geometric mean of each class: A 16e−6 … H 262144e−6."""


class Iso8608Spec(RoadSpec):
    type: Literal["iso8608"]
    road_class: Literal["A", "B", "C", "D", "E", "F", "G", "H"] | None = None
    roughness: Positive | None = None
    """Gq(n0) (m³), instead of a class letter."""
    speed: Positive
    """Vehicle speed V (m/s)."""
    seed: int = 0
    n_min: Positive = 0.011
    n_max: Positive = 2.83
    """Spatial band (m⁻¹) the road's harmonics cover."""

    @model_validator(mode="after")
    def _one_roughness(self) -> "Iso8608Spec":
        if (self.road_class is None) == (self.roughness is None):
            raise ValueError("give exactly one of road_class and roughness")
        if self.n_max <= self.n_min:
            raise ValueError("n_max must exceed n_min")
        return self

    @property
    def gq_n0(self) -> float:
        return self.roughness if self.roughness is not None else CLASS_ROUGHNESS[self.road_class]

    def velocity_psd(self) -> float:
        """One-sided PSD of żr in time, 4π²·Gq(n0)·n0²·V ((m/s)²/Hz), (1.12)."""
        return 4 * np.pi**2 * self.gq_n0 * N0**2 * self.speed

    def displacement_sigma(self) -> float:
        """RMS of zr over the band: √(Gq(n0)·n0²·(1/n_min − 1/n_max)) (Table 1.1's σ)."""
        return float(np.sqrt(self.gq_n0 * N0**2 * (1 / self.n_min - 1 / self.n_max)))

    def profile(self, t: np.ndarray, delays: np.ndarray) -> RoadProfile:
        n_samples = t.size
        dt = t[1] - t[0]
        period = n_samples * dt
        f = np.fft.rfftfreq(n_samples, dt)
        n = f / self.speed
        band = (n >= self.n_min) & (n <= self.n_max)
        g_t = np.zeros_like(f)
        g_t[band] = self.gq_n0 * (n[band] / N0) ** -2 / self.speed
        amplitude = np.sqrt(2 * g_t / period)
        phase = np.random.default_rng(self.seed).uniform(0, 2 * np.pi, f.size)
        shift = np.exp(-2j * np.pi * f[None, :] * np.asarray(delays, dtype=float)[:, None])
        spectrum = 0.5 * n_samples * amplitude * np.exp(1j * phase) * shift
        z = np.fft.irfft(spectrum, n_samples, axis=-1)
        zdot = np.fft.irfft(2j * np.pi * f * spectrum, n_samples, axis=-1)
        return RoadProfile(t, z, zdot)
