"""Filter-based adaptive backstepping of the half car with electro-hydraulic actuators,
Sect. 7.1, (7.6)–(7.10): system S3 of Sect. 7.1.3.

Steps 1–2: the virtual forces [F1d, F2d] of (7.6)–(7.7) with the adaptation of M̂, Î
(:mod:`.virtual_forces`). Step 3, per actuator i, the first-order filter of Fid and the
valve law, on the measured force Fi (the law ``reads_actuator``; Remark 7.5: all the signals
are measured):

    τi·F̄̇id + F̄id = Fid,  F̄id(0) = Fid(0),   yFi = F̄id − Fid,  eFi = Fi − F̄id,
    Qi = (−ci − yFi/τi − kei·eFi)/β̂ei + (4Ctp/Vt)·Fi + (4A²/Vt)·Δẏi,                 (7.9)
    c1 = pz + a·pφ,  c2 = pz − b·pφ,
    Θi = −(4Ctp/Vt)·Fi − (4A²/Vt)·Δẏi + Qi,   β̂̇ei = ri·Θi·eFi,                       (7.9)
    x_vi = Vt·Qi / (4·A·kq·√(Ps − sgn(x_vi)·Fi/A)),   kq = Cd·ω/√ρ,                     (7.10)

with the valve gain k_v = 1 (docs/scenarios.md: the command is x_v itself). Since (7.3)'s
μ = α·Cd·ω/√ρ = 4βe·kq/Vt, the flow term A·μ·x_v·g is βe·Qi, so (7.8) reads
ėFi = βei·Θi + yFi/τi = −ci − kei·eFi − (β̂ei − βei)·Θi, the closed loop after (7.10):
leakage and oil-column stiffness are cancelled whatever β̂e is (their terms in Qi are not
divided by β̂ei). sgn(x_v) = sgn(Qi), which makes (7.10) explicit. Where the load pressure
reaches the supply in the flow's direction the orifice drop Ps − sgn(Qi)·Fi/A vanishes
and (7.10) has no finite answer; the law inverts a drop of at least ``min_drop``·Ps there
(the valve cannot deliver more flow anyway).

The units of the rates. Table 7.2 prints r1 = r2 = 0.01; in SI, β̂̇e (Pa/s) = r·Θ (m²/s)·eF
(N), so with Θ ≈ 4A²/Vt·Δẏ ≈ 0.01 m²/s and eF of some newtons β̂e moves by well under 1 Pa
over a run: the SI reading leaves β̂e at its initial 800 MPa, which the experiment shows.

Controller state ξ = [ρM, ρI, F̄1d, F̄2d, ρβ1, ρβ2], the ρ projected (:mod:`.projection`).
The equations are the kernel functions below (the engine runs them compiled).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.law import RuntimeLaw
from suspctl.controllers.nonlinear.body_loop import common
from suspctl.controllers.nonlinear.projection import Projection, estimate, rate
from suspctl.controllers.nonlinear.valve import valve_opening
from suspctl.controllers.nonlinear.virtual_forces import (VirtualForceBackstepping,
                                                          adaptation, law_body,
                                                          virtual_forces)
from suspctl.kernels import Kernel, compiled, jitable, vector
from suspctl.vehicles.corners import strokes

# The kernels' parameters: [4Ctp/Vt, 4A²/Vt, A, 4kq/Vt, Ps, min_drop, ke (2), τ (2), r (2),
# β̂e's min (2) and max (2), its κ, the virtual forces' (virtual_forces.py)].
_FORCES = 17


@jitable
def _tracking(p, xi, x, forces):
    """Q of (7.9), Θ = (−c − yF/τ − ke·eF)/β̂e, eF and [F1d, F2d]."""
    vf = p[_FORCES:]
    desired, pp = virtual_forces(vf, xi[:2], x)
    body = law_body(vf)
    a, b = body[0], body[1]
    coupling = np.array([pp[0] + a * pp[1], pp[0] - b * pp[1]])
    y, e = xi[2:4] - desired, forces - xi[2:4]
    beta = estimate(xi[4:], p[12:14], p[14:16])
    theta = (-coupling - y / p[8:10] - p[6:8] * e) / beta
    dy, dyd = np.empty(2), np.empty(2)
    strokes(body[2:], x, dy, dyd)  # the body's vehicle (body_axes.py)
    q = theta + p[0] * forces + p[1] * dyd
    return q, theta, e, desired


def _output(p, t, xi, x, measured):
    """x_v of (7.10), Vt·Q/(4·A·kq·√(Ps − sgn(Q)·F/A)), sgn(x_v) = sgn(Q) (:mod:`.valve`)."""
    return valve_opening(_tracking(p, xi, x, measured)[0], measured, p[2], p[3], p[4], p[5])


def _derivative(p, t, xi, x, commanded, applied):
    """[Proj of (7.6)–(7.7) | (Fid − F̄id)/τi | Proj(ri·Θi·eFi) of (7.9)]."""
    _, theta, e, desired = _tracking(p, xi, x, applied)
    out = np.empty(6)
    out[:2] = adaptation(p[_FORCES:], xi[:2], x)
    out[2:4] = (desired - xi[2:4]) / p[8:10]
    out[4:] = rate(xi[4:], p[10:12] * theta * e, p[12:14], p[14:16], p[16])
    return out


@dataclass(frozen=True)
class HydraulicConstants:
    """What the law knows of the actuators (7.3): every constant but βe."""

    area: float
    """Piston area A (m²)."""
    total_volume: float
    """Vt (m³)."""
    leakage: float
    """Ctp (m⁵/(N·s))."""
    valve_coefficient: float
    """kq = Cd·ω/√ρ (m²/(s·√Pa)): μ·Vt/(4βe) of (7.3), the valve's whatever βe is."""
    supply_pressure: float
    """Ps (Pa)."""
    min_drop: float
    """The smallest orifice drop (7.10) inverts, as a fraction of Ps."""

    @property
    def leakage_gain(self) -> float:
        """4Ctp/Vt of (7.8) (m²/(N·s))."""
        return 4.0 * self.leakage / self.total_volume

    @property
    def stroke_gain(self) -> float:
        """4A²/Vt of (7.8) (m); βe times it is the oil-column stiffness (N/m)."""
        return 4.0 * self.area**2 / self.total_volume

    @property
    def parameters(self) -> np.ndarray:
        """[4Ctp/Vt, 4A²/Vt, A, 4kq/Vt, Ps, min_drop] for the law's kernels: (7.10) is the
        valve's inverse with the constant 4kq/Vt."""
        return np.array([self.leakage_gain, self.stroke_gain, self.area,
                         4.0 * self.valve_coefficient / self.total_volume,
                         self.supply_pressure, self.min_drop])


@dataclass(frozen=True)
class HydraulicBackstepping(RuntimeLaw):
    kind = "hydraulic_backstepping"
    shown_as = "law"
    reads_actuator = True

    forces: VirtualForceBackstepping
    """Steps 1–2."""
    hydraulics: HydraulicConstants
    k_force: np.ndarray
    """[ke1, ke2] (1/s)."""
    time_constant: np.ndarray
    """[τ1, τ2] (s)."""
    bulk_rate: np.ndarray
    """[r1, r2] of (7.9), SI (see the module docstring)."""
    bulk_initial: np.ndarray
    """[β̂e1(0), β̂e2(0)] (Pa)."""
    bulk_projection: Projection
    """Assumption 7's set of each βei (Pa)."""
    start: np.ndarray
    """The plant's x(0), for F̄id(0) = Fid(0)."""

    n_states = 6

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "HydraulicBackstepping":
        p = parameters
        start = np.array([p["initial_state"].get(n, 0.0) for n in vehicle.state_names])
        arrays = {k: np.asarray(p[k], dtype=float)
                  for k in ("k_force", "time_constant", "bulk_rate", "bulk_initial")}
        sets = Projection(*(np.asarray(p[k], dtype=float) for k in ("bulk_lower", "bulk_upper")))
        return cls(forces=VirtualForceBackstepping(**common(p, vehicle)),
                   hydraulics=HydraulicConstants(**p["hydraulics"]), bulk_projection=sets,
                   start=start, **arrays)

    def initial_state(self) -> np.ndarray:
        body = self.forces.initial_state()
        desired = self.forces.virtual_forces(body, self.start)[0]
        return np.concatenate([body, desired,
                               self.bulk_projection.estimate(self.bulk_initial)])

    @cached_property
    def _parameters(self) -> np.ndarray:
        bulk = self.bulk_projection
        return np.concatenate([self.hydraulics.parameters, self.k_force, self.time_constant,
                               self.bulk_rate, bulk.lower, bulk.upper, [bulk.return_rate],
                               self.forces.parameters]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _output, "derivative": _derivative}, self._parameters)

    def tracking(self, xi: np.ndarray, x: np.ndarray, forces: np.ndarray):
        """Q of (7.9), Θ = (−c − yF/τ − ke·eF)/β̂e, eF and [F1d, F2d]."""
        return compiled(_tracking)(self._parameters, vector(xi), vector(x), vector(forces))

    def output(self, t: float, xi: np.ndarray, x: np.ndarray,
               measured: np.ndarray) -> np.ndarray:
        """[x_v1, x_v2] (m) of (7.10)."""
        return compiled(_output)(self._parameters, float(t), vector(xi), vector(x),
                                 vector(measured))

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        """[Proj of (7.6)–(7.7) | (Fid − F̄id)/τi | Proj(ri·Θi·eFi)], with the delivered
        force ``applied`` = Fi."""
        return compiled(_derivative)(self._parameters, float(t), vector(xi), vector(x),
                                     vector(commanded), vector(applied))

    def traces(self, t, xi, x, signals) -> dict:
        """The force errors eFi = Fi − F̄id and the estimates M̂, Î, β̂ei."""
        forces = np.vstack([signals["force_front"], signals["force_rear"]])
        bulk = self.bulk_projection.estimate(xi[4:].T).T
        return {**self.forces.traces(t, xi[:2], x, signals),
                "force_error_front": ("force error eF1 = F1 − F̄1d (N)", forces[0] - xi[2]),
                "force_error_rear": ("force error eF2 = F2 − F̄2d (N)", forces[1] - xi[3]),
                "bulk_modulus_front": ("estimate β̂e1 (MPa)", bulk[0] / 1e6),
                "bulk_modulus_rear": ("estimate β̂e2 (MPa)", bulk[1] / 1e6)}
