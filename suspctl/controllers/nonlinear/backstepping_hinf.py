"""The baseline of Sect. 7.2.3: the backstepping force loop of Ma and Chen (2011) as the
book prints it, tracking the same virtual force Fa = H x as the ARC law.

With the force dynamics (7.27) as Ḟ = −β F − α A² ż2 + η, η = A·μ·x_v·g(·) the valve's
flow term (N/s), β = α Ctp and α known (the baseline is not adaptive),

    η = β F + (α A² C2 + H)(A_p x + B_p F) − Mᵀ M e1 − Π e1,   e1 = F − H x,
    (α A² C2 + H) B_w = 2 Mᵀ N,

so that ė1 = −(MᵀM + Π) e1 − H B_w w (C2 B_w = 0): the term −MᵀM e1 dominates the road's
entry 2MᵀN w into e1ᵀė1 (2e1ᵀMᵀNw ≤ |M e1|² + |N w|²) at the price of the weight N on w.

The book gives neither Π nor N: both are parameters (docs/scenarios.md, Sect. 7.2,
decision 3). With N invertible M = ½ N⁻ᵀ ((α A² C2 + H) B_w)ᵀ; without N (N → ∞) M = 0.
The valve opening inverts the orifice law with the flow gain μ (:mod:`.valve`). The
equations are the kernel functions below, which the engine runs compiled and the methods call.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.law import StaticLaw, no_rate
from suspctl.controllers.nonlinear.force_loop import (ForceLoop, force_error, loop_opening,
                                                      nominal_rate)
from suspctl.kernels import Kernel, compiled, dot, jitable, vector

# The kernels' parameters: [μ, β = α Ctp, n_u, n, α A² C2 + H (n_u × n), MᵀM + Π (n_u × n_u),
# row-major, the loop (force_loop.py)].


@jitable
def _flow(p, x, F):
    """η (N/s)."""
    n_u, n = int(p[2]), int(p[3])
    gain = p[4:4 + n_u * n].reshape(n_u, n)
    damping = p[4 + n_u * n:4 + n_u * (n + n_u)].reshape(n_u, n_u)
    q = p[4 + n_u * (n + n_u):]
    return p[1] * F + dot(gain, nominal_rate(q, x, F)) - dot(damping, force_error(q, x, F))


def _output(p, t, xi, x, measured):
    """The valve opening for η."""
    n_u, n = int(p[2]), int(p[3])
    return loop_opening(p[4 + n_u * (n + n_u):], _flow(p, x, measured), measured, p[0])


@dataclass(frozen=True)
class BacksteppingHinf(StaticLaw):
    kind = "backstepping_hinf"

    loop: ForceLoop
    """The virtual force tracked and the nominal body (7.29)."""
    Bw: np.ndarray
    """B_w of (7.29)."""
    alpha: float
    """α = 4βe/Vt (N/m⁵), known."""
    ctp: float
    """Ctp (m⁵/(N·s)); β = α Ctp."""
    mu: float
    """The valve flow gain μ of (7.27)."""
    feedback: np.ndarray
    """Π (1/s), (n_u, n_u)."""
    n_weight: np.ndarray | None
    """N of (α A² C2 + H) B_w = 2MᵀN, (n_u, n_u), invertible; None: M = 0."""

    reads_actuator = True

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "BacksteppingHinf":
        p = parameters
        n = p["n_weight"]
        return cls(loop=ForceLoop.from_parameters(p), Bw=np.asarray(p["Bw"], dtype=float),
                   alpha=p["alpha"], ctp=p["ctp"], mu=p["mu"],
                   feedback=np.asarray(p["feedback"], dtype=float),
                   n_weight=None if n is None else np.asarray(n, dtype=float))

    @cached_property
    def m(self) -> np.ndarray:
        """M = ½ N⁻ᵀ ((α A² C2 + H) B_w)ᵀ, or 0 without N."""
        coupling = self._gain @ self.Bw
        if self.n_weight is None:
            return np.zeros_like(coupling)
        return 0.5 * np.linalg.solve(self.n_weight.T, coupling.T)

    @cached_property
    def _gain(self) -> np.ndarray:
        """α A² C2 + H."""
        lp = self.loop
        return self.alpha * lp.area**2 * lp.C2 + lp.H

    @cached_property
    def _parameters(self) -> np.ndarray:
        return np.concatenate([[self.mu, self.alpha * self.ctp, *self._gain.shape],
                               np.ravel(self._gain), np.ravel(self.m.T @ self.m + self.feedback),
                               self.loop.parameters]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _output, "derivative": no_rate}, self._parameters)

    def flow(self, x: np.ndarray, F: np.ndarray) -> np.ndarray:
        """η (N/s)."""
        return compiled(_flow)(self._parameters, vector(x), vector(F))

    def output(self, t: float, xi: np.ndarray, x: np.ndarray, F: np.ndarray) -> np.ndarray:
        return compiled(_output)(self._parameters, float(t), vector(xi), vector(x), vector(F))

    def traces(self, t, xi, x, signals) -> dict:
        """The force errors e1 = F − H x and the valve openings."""
        return self.loop.traces(self.kernel(), t, xi, x, signals)
