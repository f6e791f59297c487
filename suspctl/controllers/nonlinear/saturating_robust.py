"""The saturating robust terms δ1 (Fig. 5.8, after (5.32)) and δ2 (Fig. 5.9, after (5.37))
of Sect. 5.2's constrained ARC. Both are odd and nondecreasing; the book lists their
properties but not their formulas.

δ1(z1), the robust part of the virtual control α1 = ẏd − δ1(z1) (5.31)–(5.32). The book
asks: δ1 = k11·z1 for |z1| ≤ L11; z1·δ1 > 0 for z1 ≠ 0; |δ1| ≤ M1; 0 ≤ ∂δ1/∂z1 ≤ k11
for |z1| ≤ L12 and ∂δ1/∂z1 = 0 beyond; smooth (∂δ1/∂z1 enters the control (5.35)). So
δ1 = ±M1 for |z1| ≥ L12, and between L11 and L12 a cubic Hermite arc joins the line
(value k11·L11, slope k11) to the plateau (value M1, slope 0). With w = L12 − L11,
σ = (|z1| − L11)/w ∈ [0, 1], ρ = (M1 − k11·L11)/(k11·w) and β = 6ρ − 3:

    δ1 = sgn(z1)·[k11·L11 + k11·w·(σ + (β − 1)σ²/2 − βσ³/3)],
    ∂δ1/∂z1 = k11·(1 − σ)·(1 + βσ),

which is continuous with a continuous slope (C¹; the curvature jumps at ±L11, ±L12),
and whose slope stays in [0, k11] exactly when 1/3 ≤ ρ ≤ 2/3 (a C¹ join needs
0 < ρ < 1 at all; the cubic covers the middle third). Table 5.4 (k11 = 100, L11 = 0.01,
L12 = 0.02, M1 = 1.6) gives ρ = 0.6. (A slope falling linearly from k11 to 0 — a
quadratic arc — would need M1 = k11·(L11 + L12)/2 = 1.5, not the printed 1.6.)

δ2(z2), the robust part of the control u = ua − δ2(z2) (5.34)–(5.36). The book asks:
δ2 = k21·z2 for |z2| ≤ L21; "δ2 = k22·z2" for L21 ≤ |z2| ≤ L22; |δ2| ≤ M2;
∂δ2/∂z2 = 0 for |z2| ≥ L22; k21 ≤ k22. Read literally the middle piece jumps at L21
unless k21 = k22, so it is taken as the continuous piece of slope k22:

    δ2 = sgn(z2)·[k21·min(|z2|, L21) + k22·clip(|z2| − L21, 0, L22 − L21)],

continuous (C⁰; its slope jumps k21 → k22 at ±L21 and k22 → 0 at ±L22), with slopes k21,
k22, 0 on the three pieces and the bound M2 = k21·L21 + k22·(L22 − L21) reached for
|z2| ≥ L22 — continuity fixes M2, which Table 5.4 does not give. Table 5.4 has
k21 = 150 > k22 = 100 against the printed k21 ≤ k22; the formula does not need it.
"""

from __future__ import annotations

import numpy as np

from suspctl.kernels import jitable


def check_delta1(k11: float, L11: float, L12: float, M1: float) -> None:
    """Raises ValueError unless 0 < L11 < L12 and 1/3 ≤ ρ ≤ 2/3 (see the module
    docstring)."""
    if not 0 < L11 < L12:
        raise ValueError(f"need 0 < L11 < L12, got L11 = {L11}, L12 = {L12}")
    rho = _rho(k11, L11, L12, M1)
    if not 1 / 3 <= rho <= 2 / 3:
        raise ValueError(f"(M1 − k11·L11)/(k11·(L12 − L11)) = {rho:.4g} is outside [1/3, 2/3]: "
                         "no C¹ cubic join with slope in [0, k11]")


def check_delta2(L21: float, L22: float) -> None:
    """Raises ValueError unless 0 < L21 < L22."""
    if not 0 < L21 < L22:
        raise ValueError(f"need 0 < L21 < L22, got L21 = {L21}, L22 = {L22}")


@jitable
def _rho(k11, L11, L12, M1):
    """ρ = (M1 − k11·L11)/(k11·(L12 − L11))."""
    return (M1 - k11 * L11) / (k11 * (L12 - L11))


@jitable
def checked_delta1(z, k11, L11, L12, M1):
    """(δ1(z1), ∂δ1/∂z1) for an array z and parameters :func:`check_delta1` accepts: the
    line, arc and plateau as one expression, σ = 0 on the line (so the arc's terms vanish
    there exactly, and the slope is k11)."""
    w = L12 - L11
    a = np.abs(z)
    beta = 6 * _rho(k11, L11, L12, M1) - 3
    sigma = np.minimum(np.maximum((a - L11) / w, 0.0), 1.0)
    value = np.sign(z) * (k11 * np.minimum(a, L11)
                          + k11 * w * (sigma + (beta - 1) * sigma**2 / 2 - beta * sigma**3 / 3))
    return value, k11 * (1 - sigma) * (1 + beta * sigma)


@jitable
def checked_delta2(z, k21, k22, L21, L22):
    """δ2(z2) for an array z and parameters :func:`check_delta2` accepts."""
    a = np.abs(z)
    return np.sign(z) * (k21 * np.minimum(a, L21)
                         + k22 * np.minimum(np.maximum(a - L21, 0.0), L22 - L21))


def delta1(z, k11: float, L11: float, L12: float, M1: float) -> tuple[np.ndarray, np.ndarray]:
    """(δ1(z1), ∂δ1/∂z1), elementwise; raises ValueError unless 0 < L11 < L12 and
    1/3 ≤ ρ = (M1 − k11·L11)/(k11·(L12 − L11)) ≤ 2/3 (see the module docstring)."""
    check_delta1(k11, L11, L12, M1)
    return checked_delta1(np.asarray(z, dtype=float), k11, L11, L12, M1)


def delta2(z, k21: float, k22: float, L21: float, L22: float) -> np.ndarray:
    """δ2(z2), elementwise (see the module docstring); needs 0 < L21 < L22."""
    check_delta2(L21, L22)
    return checked_delta2(np.asarray(z, dtype=float), k21, k22, L21, L22)


def delta2_bound(k21: float, k22: float, L21: float, L22: float) -> float:
    """M2 = k21·L21 + k22·(L22 − L21), the plateau of δ2 (|δ2| ≤ M2)."""
    return k21 * L21 + k22 * (L22 - L21)
