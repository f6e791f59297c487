"""PSD of an output under an ISO road: analytic (3.77)–(3.78) and estimated from a run.

(3.77)–(3.78): G_z(f) = |G(j2πf)|²·Gq̇(f), Gq̇ = 4π²·Gq(n0)·n0²·V the flat road-velocity
PSD of (1.12). The estimate is Welch's, with Hann segments of a stated length.
"""

from __future__ import annotations

import numpy as np


def analytic_psd(G: np.ndarray, velocity_psd: float) -> np.ndarray:
    """|G(j2πf)|²·Gq̇ of (3.77) from the response G (F, n_out, n_w) on the grid."""
    return np.sum(np.abs(G) ** 2, axis=(1, 2)) * velocity_psd


def estimated_psd(x: np.ndarray, dt: float, segment: float) -> tuple[np.ndarray, np.ndarray]:
    from scipy.signal import welch  # on first use: scipy.signal takes 0.4 s to import

    nper = min(x.size, int(round(segment / dt)))
    return welch(x, fs=1.0 / dt, nperseg=nper, window="hann", detrend=False)
