"""Electro-hydraulic actuator (7.3): the command is the servo-valve spool displacement x_v,
the applied force the actuator's state F,

    Ḟi = −β·Fi − α·A²·Δẏi + A·μ·x_vi·√(Ps − sgn(x_vi)·P_Li),   P_Li = Fi / A,

with α = 4βe/Vt and β = α·Ctp (Sect. 7.1; Sect. 7.2 gives α directly). Δẏi, the stroke
velocity across actuator i, comes from the plant state through a function given at
construction, since which states form it depends on the vehicle model.

The command is x_v itself (a law written for the valve, Sect. 7.1's (7.10)), or, for the
laws that command a force F* (every linear design, the body loops of Chs. 4–6), the
actuator closes a force loop of bandwidth ωf (1/s) around its valve, one of two:

- proportional, force-error feedback only: x_v = ωf·(F* − F) / (A·μ·√Ps), the gain that
  gives the loop the bandwidth ωf at zero load pressure and zero stroke velocity. The
  oil column α·A², the leakage and the orifice's load dependence stay in the loop: below
  ωf the actuator adds a damper α·A²/ωf across the suspension (8.4e4 N·s/m for Table
  7.1 and ωf = 1000 1/s), what a force loop alone meets in an EH actuator;
- compensated, Sect. 7.1's inner structure with the actuator's own constants (its βe
  known): x_v = (β·F + α·A²·Δẏ + ωf·(F* − F)) / (A·μ·g), g = √(Ps − sgn(x_v)·F/A) held
  at least √(min_drop·Ps), so that Ḟ = ωf·(F* − F) wherever the drop is above that floor:
  the actuator is a first-order lag of bandwidth ωf, and the supply pressure its limit.

The square root: Ps − sgn(x_v)·P_L is the pressure drop across the open valve orifice
and turns negative when the load pressure exceeds the supply in the flow's direction.
The orifice law then reverses the flow, so the root is taken as the signed root
sgn(Δp)·√|Δp| (continuous through Δp = 0) rather than clipped to zero, which would
freeze the force exactly where it is already beyond what the supply can hold.

The equations are the kernels below, which the engine runs compiled when the actuator
knows the vehicle's stroke-velocity array (``strokes``) and the methods call otherwise.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from suspctl.actuators.protocol import Memoryless, no_begin
from suspctl.kernels import Kernel, compiled, jitable, vector
from suspctl.vehicles.stroke_rates import stroke_velocity

# The kernels' parameters: [the command (0 the valve opening, 1 a force through the
# proportional loop, 2 through the compensated loop), A, μ, Ps, α, β, ωf, min_drop, the
# vehicle's stroke-velocity array (:mod:`suspctl.vehicles.stroke_rates`), if known].
_STROKES = 8


@jitable
def _opening(p, xa, commanded, dyd):
    """x_v (m): the command, or the force loop's opening for the commanded force F*; Δẏ
    = dyd."""
    if p[0] == 0.0:
        return commanded.copy()
    A, mu, ps, alpha, beta, wf, min_drop = p[1], p[2], p[3], p[4], p[5], p[6], p[7]
    rate = wf * (commanded - xa)
    if p[0] == 1.0:
        return rate / (A * mu * np.sqrt(ps))
    flow = rate + beta * xa + alpha * A * A * dyd
    drop = ps - np.sign(flow) * xa / A
    return flow / (A * mu * np.sqrt(np.maximum(drop, min_drop * ps)))


@jitable
def _force_rate(p, xa, commanded, dyd):
    """Ḟ of (7.3) at the valve opening the command asks for."""
    A, mu, ps, alpha, beta = p[1], p[2], p[3], p[4], p[5]
    xv = _opening(p, xa, commanded, dyd)
    drop = ps - np.sign(xv) * xa / A
    return -beta * xa - alpha * A * A * dyd + A * mu * xv * np.sign(drop) * np.sqrt(np.abs(drop))


def _rate(p, t, xa, commanded, x):
    return _force_rate(p, xa, commanded, stroke_velocity(p[_STROKES:], x))


def _force(p, t, xa, commanded, x):
    """The delivered force: F, the state."""
    return xa


def _measured(p, t, xa, x):
    return xa


@dataclass(frozen=True)
class ElectroHydraulic(Memoryless):
    stroke_velocity: Callable[[np.ndarray], np.ndarray]
    """Plant state x (n,) → Δẏ of each actuator (n_actuators,) (m/s)."""
    n_states: int
    """Number of actuators, one force state each."""
    area: float
    """Piston area A (m²)."""
    mu: float
    """Valve flow gain μ (Sect. 7.1: 2.32e8)."""
    supply_pressure: float
    """Ps (Pa)."""
    alpha: float
    """α = 4βe/Vt (Pa/m³)."""
    ctp: float
    """Total leakage coefficient Ctp (m⁵/(N·s)); β = α·Ctp (1/s)."""
    initial_force: float | tuple[float, ...] = 0.0
    """F(0) (N)."""
    force_loop: float | None = None
    """ωf (1/s): the command is a force F* tracked by a force loop; None: the command is
    the valve opening x_v (m)."""
    compensated: bool = False
    """The force loop is the compensated one (else proportional)."""
    min_drop: float = 0.01
    """The smallest orifice drop the compensated loop inverts, as a fraction of Ps."""

    strokes: np.ndarray | None = field(default=None, compare=False)
    """The vehicle's stroke-velocity array (:mod:`suspctl.vehicles.stroke_rates`), which
    the compiled run needs; None: the actuator runs in Python only."""

    @classmethod
    def from_fluid(cls, *, bulk_modulus: float, total_volume: float,
                   **kwargs) -> "ElectroHydraulic":
        """α = 4βe/Vt from the effective bulk modulus βe (Pa) and total volume Vt (m³)."""
        return cls(alpha=4.0 * bulk_modulus / total_volume, **kwargs)

    @property
    def beta(self) -> float:
        return self.alpha * self.ctp

    @cached_property
    def _parameters(self) -> np.ndarray:
        command = 0.0 if self.force_loop is None else (2.0 if self.compensated else 1.0)
        return np.concatenate([
            [command, self.area, self.mu, self.supply_pressure, self.alpha, self.beta,
             self.force_loop or 0.0, self.min_drop],
            () if self.strokes is None else self.strokes]).astype(float)

    def kernel(self) -> Kernel | None:
        if self.strokes is None:
            return None
        return Kernel({"begin": no_begin, "applied": _force, "rate": _rate,
                       "measured": _measured}, self._parameters)

    def initial_state(self) -> np.ndarray:
        return np.broadcast_to(np.asarray(self.initial_force, dtype=float),
                               (self.n_states,)).copy()

    def applied(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                x: np.ndarray) -> np.ndarray:
        return _force(self._parameters, t, xa, commanded, x)

    def measured(self, t: float, xa: np.ndarray, x: np.ndarray) -> np.ndarray:
        """The force F, a state: what a load cell reads, whatever the valve is doing."""
        return _measured(self._parameters, t, xa, x)

    def valve_opening(self, commanded: np.ndarray, xa: np.ndarray,
                      x: np.ndarray) -> np.ndarray:
        """x_v (m): the command, or the force loop's opening for the commanded force."""
        return compiled(_opening)(self._parameters, vector(xa), vector(commanded),
                                  self._stroke_velocity(x))

    def derivative(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> np.ndarray:
        return compiled(_force_rate)(self._parameters, vector(xa), vector(commanded),
                                     self._stroke_velocity(x))

    def _stroke_velocity(self, x: np.ndarray) -> np.ndarray:
        return vector(self.stroke_velocity(x))
