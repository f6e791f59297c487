"""Nonlinear quarter car, (4.1)–(4.5) and (5.25)–(5.26): the bench of Sects. 4.1 and 5.2.

    ms z̈s = −Fd − Fs + u + fΔ(t),
    mu z̈u =  Fd + Fs − Ft − Fb − u,

Fs = ks1·Δ + kn1·Δ³ and Fd = be·Δ̇ (Δ̇ > 0) or bc·Δ̇ (Δ̇ ≤ 0), Δ = zs − zu (4.2)–(4.3),
Ft = kf (zu − zr), Fb = bf (żu − żr) (4.4). States x1 = zs, x2 = żs, x3 = zu, x4 = żu (4.5),
measured from the static equilibrium (the cubic term's equilibrium offset is neglected, as
the book does). The plant carries the true sprung mass ms; the nominal ms0 of (4.5) belongs
to the controller. fΔ is an optional external force (Fl of (5.25)), none by default.

The linear plant keeps these states, with w = [zr, żr], kn1 → 0 and the damper's
describing-function coefficient (be + bc)/2; with kn1 = 0 and be = bc it is the linear
quarter car (2.1) of ``quarter_car.py`` written in (zs, żs, zu, żu).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.vehicles.corners import CornerModel, Corners, ExternalForce, SineForce
from suspctl.vehicles.spec import VehicleSpec, parameter, vehicle_spec

_TABLE_4_1 = dict(ms=2.45, mu=1.0, ks1=900.0, kn1=10.0, kf=2500.0, bf=5.0, be=8.0, bc=7.0)
PRESETS: dict[str, dict[str, float]] = {
    # Table 4.1 (Sect. 4.1 bench). bf is printed 1000 Ns/m; Table 5.3 gives 5 Ns/m for the
    # same bench, and docs/scenarios.md (Sect. 4.1) decides 5.
    "table_4_1": _TABLE_4_1,
    # Table 5.3 (Sect. 5.2): the same bench, but only ms ∈ [2, 3] kg is given and mu not at
    # all; the true ms is taken as Table 4.1's 2.45 kg (inside the range) and mu = 1 kg
    # (docs/scenarios.md, Sect. 5.2). The controller's initial estimate of 2 kg is its own.
    "table_5_3": _TABLE_4_1,
}


@dataclass(frozen=True)
class QuarterCarNonlinear(CornerModel):
    ms: float = parameter("sprung mass", "kg")
    mu: float = parameter("unsprung mass", "kg")
    ks1: float = parameter("linear spring coefficient", "N/m")
    kn1: float = parameter("cubic spring coefficient (the book prints N/m)", "N/m³",
                           zero_allowed=True)
    kf: float = parameter("tire stiffness", "N/m")
    bf: float = parameter("tire damping", "N·s/m", zero_allowed=True)
    be: float = parameter("damping in extension, Δ̇ > 0", "N·s/m")
    bc: float = parameter("damping in compression, Δ̇ ≤ 0", "N·s/m")
    g: float
    disturbance_force: ExternalForce | None = None

    axes = (("heave", "zs", "z̈s"),)
    coordinates = ("zs", "zu")
    corner_names = ("",)
    corner_labels = (("zs−zu", "żs−żu", "Ft+Fb", "u"),)
    actuator_names = ("u",)
    interleaved = True
    road_velocity_input = True
    wheel_positions = ((0.0, 0.0),)
    """(longitudinal, lateral) position of the wheel (m)."""

    @cached_property
    def corners(self) -> Corners:
        """(4.1) as (★): q = [zs, zu], T = [1, −1]."""
        def one(v):
            return np.array([v], dtype=float)

        return Corners(masses=np.array([self.ms, self.mu]), arms=np.array([[1.0, -1.0]]),
                       wheels=np.array([1]), k=one(self.ks1), kn=one(self.kn1), be=one(self.be),
                       bc=one(self.bc), kt=one(self.kf), bt=one(self.bf))

    def external_forces(self) -> tuple[tuple[int, ExternalForce], ...]:
        """fΔ(t) on zs, if given."""
        return () if self.disturbance_force is None else ((0, self.disturbance_force),)


@vehicle_spec("quarter_car_nonlinear", QuarterCarNonlinear, PRESETS)
class QuarterCarNonlinearSpec(VehicleSpec):
    """``vehicle:`` of a nonlinear quarter-car experiment: a preset and/or explicit params."""

    disturbance_force: SineForce | None = None
    """fΔ of (4.1) / Fl of (5.25) on the sprung mass (N); None: no external force."""
