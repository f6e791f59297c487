"""The quartic reference of (4.73)–(4.74): x_r(t) = a0 + a1 t + a2 t² + a3 t³ + a4 t⁴ for
t < Tr, 0 afterwards, with x_r(0) = x(0), ẋ_r(0) = ẋ(0), x_r(Tr) = ẋ_r(Tr) = ẍ_r(Tr) = 0.

The five conditions give, with s = t/Tr,

    x_r = (1 − s)³ (x0 + (3 x0 + v0 Tr) s),

which for a body at rest (v0 = 0) is x0 (1 − s)³ (1 + 3s). So e(0) = ė(0) = 0 and the
reference is twice continuously differentiable; its third derivative jumps at Tr (by
6(4x0 + v0 Tr)/Tr³), although the book calls it C³. Arrays of starts give one reference
per axis.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspctl.kernels import jitable


@jitable
def quartic(start, start_rate, settling_time, t):
    """(x_r, ẋ_r, ẍ_r) at t for x0, v0 per axis and Tr; from Python also at a column of
    times (one row a time, one column an axis)."""
    T = settling_time
    s = np.minimum(t / T, 1.0)
    c = 3 * start + start_rate * T
    q, w = start + c * s, 1.0 - s
    return w**3 * q, (-3 * w**2 * q + w**3 * c) / T, (6 * w * q - 6 * w**2 * c) / T**2


@dataclass(frozen=True)
class QuarticReference:
    start: np.ndarray
    """x0 = x(0) per axis (m, rad)."""
    start_rate: np.ndarray
    """v0 = ẋ(0) per axis (m/s, rad/s)."""
    settling_time: float
    """Tr (s)."""

    def __post_init__(self):
        object.__setattr__(self, "start", np.asarray(self.start, dtype=float))
        object.__setattr__(self, "start_rate", np.asarray(self.start_rate, dtype=float))

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x_r, ẋ_r, ẍ_r) at t."""
        return quartic(self.start, self.start_rate, self.settling_time, t)

    def over(self, t: np.ndarray) -> np.ndarray:
        """x_r at each of the times t (s), one row an axis."""
        column = np.asarray(t, dtype=float)[:, None]
        return quartic(self.start, self.start_rate, self.settling_time, column)[0].T

    @property
    def parameters(self) -> np.ndarray:
        """[x0; v0; Tr] for the laws' kernels."""
        return np.concatenate([self.start, self.start_rate, [self.settling_time]])
