"""The virtual forces of Sect. 7.1, steps 1–2, (7.6)–(7.7): per body axis (heave: x = zc,
gains kz, kpz, mass M; pitch: x = φ, kφ, kpφ, inertia I)

    pz = żc + kz·zc,   Fzd = φ1 − kz·M̂·żc − kpz·pz,   M̂̇ = rM·kz·żc·pz,            (7.6)
    pφ = φ̇ + kφ·φ,     Fφd = φ2 − kφ·Î·φ̇ − kpφ·pφ,    Î̇ = rI·kφ·φ̇·pφ,              (7.7)
    F1d = (b·Fzd + Fφd)/(a + b),  F2d = (a·Fzd − Fφd)/(a + b),

φ1, φ2 the heave and pitch resultants of the suspension springs and dampers of (7.2),
taken from the plant's own spring law (:meth:`.BodyAxes.suspension`, with the cubic term of
Table 7.1's kn, which the printed φ1, φ2 leave out). With F1 = F1d, F2 = F2d exactly,
M·ṗz = −kpz·pz − kz·(M̂ − M)·żc and likewise in pitch: (7.6)'s rate makes
½M·pz² + (M̂ − M)²/(2rM) non-increasing.

As a law of its own this is system S2 of Sect. 7.1.3, "standard adaptive backstepping
without consideration of the electro-hydraulic actuator dynamics", which the book does not
define; docs/scenarios.md (Sect. 7.1) decides the same virtual forces commanded as forces,
the valve driven by force-error feedback only: the experiment puts it behind an
``electro_hydraulic`` actuator with ``command: force``, whose proportional force loop
x_v = ωf·(F* − F)/(A·μ·√Ps) is that feedback. M̂, Î by projection (:mod:`.projection`).

Controller state ξ = the integrators ρ of [M̂, Î]. The equations are the kernel functions
below, which the hydraulic law of (7.8)–(7.10) calls too.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.nonlinear.body_axes import (body_position, body_suspension,
                                                     body_to_actuators, body_velocity)
from suspctl.controllers.nonlinear.body_loop import BodyLoopLaw, common
from suspctl.controllers.nonlinear.projection import estimate, rate
from suspctl.kernels import Kernel, compiled, jitable, vector

# The kernels' parameters: [kz, kφ, kpz, kpφ, rM, rI, θmin (2), θmax (2), κ, the body
# (body_axes.py)].
_BODY = 11


@jitable
def law_body(p):
    """The body's array (:mod:`.body_axes`) in the law's."""
    return p[_BODY:]


@jitable
def virtual_forces(p, xi, x):
    """[F1d, F2d] (N) and [pz, pφ] of (7.6)–(7.7) at the state x with the estimates of ξ[:2]."""
    body = law_body(p)
    v = body_velocity(body, x)
    k_position = p[0:2]
    pp = v + k_position * body_position(body, x)
    theta = estimate(xi[:2], p[6:8], p[8:10])
    axes = body_suspension(body, x) - k_position * theta * v - p[2:4] * pp
    return body_to_actuators(body, axes), pp


@jitable
def _gradient(p, x):
    """[rM·kz·żc·pz, rI·kφ·φ̇·pφ] of (7.6)–(7.7)."""
    body = law_body(p)
    v = body_velocity(body, x)
    return p[4:6] * p[0:2] * v * (v + p[0:2] * body_position(body, x))


@jitable
def adaptation(p, raw, x):
    """ρ̇ of [M̂, Î]: Proj of (7.6)–(7.7)."""
    return rate(raw, _gradient(p, x), p[6:8], p[8:10], p[10])


def _output(p, t, xi, x, measured):
    return virtual_forces(p, xi, x)[0]


def _derivative(p, t, xi, x, commanded, applied):
    return adaptation(p, xi, x)


@dataclass(frozen=True)
class VirtualForceBackstepping(BodyLoopLaw):
    kind = "virtual_force_backstepping"
    shown_as = "law"

    n_states = 2

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "VirtualForceBackstepping":
        return cls(**common(parameters, vehicle))

    def initial_state(self) -> np.ndarray:
        return self.projection.estimate(np.asarray(self.initial_estimate, dtype=float))

    @cached_property
    def parameters(self) -> np.ndarray:
        """The law in kernels (layout above :func:`virtual_forces`)."""
        return np.concatenate([self.k_position, self.k_velocity, self.rate,
                               self.projection.parameters, self.body.parameters]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _output, "derivative": _derivative}, self.parameters)

    def virtual_forces(self, xi: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """[F1d, F2d] (N) and [pz, pφ] at the state x with the estimates of ξ."""
        return compiled(virtual_forces)(self.parameters, vector(xi), vector(x))

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        return compiled(_output)(self.parameters, float(t), vector(xi), vector(x), np.zeros(0))

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        return compiled(_derivative)(self.parameters, float(t), vector(xi), vector(x),
                                     vector(commanded), vector(applied))

    def traces(self, t, xi, x, signals) -> dict:
        """The estimates M̂, Î."""
        est = self.projection.estimate(xi[:2].T).T
        return {"mass_estimate": ("estimate M̂ (kg)", est[0]),
                "inertia_estimate": ("estimate Î (kg·m²)", est[1])}
