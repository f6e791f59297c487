"""Full car, 7 DOF, (1.7) and (7.29): heave z, pitch θ, roll φ, unsprung y1…y4.

Wheels i = 1 front left, 2 front right, 3 rear left, 4 rear right. a, b: front and rear
axles to the centre of mass; c, d: its distance to the left and to the right wheels
((1.7) weighs the wheels i = 1, 3 with c and i = 2, 4 with d). Small angles:

    M z̈    = −Σ (Fdi + Fsi) + Σ ui,
    Iy θ̈   = −(a Σ_{1,2} (Fdi + Fsi − ui) − b Σ_{3,4} (Fdi + Fsi − ui)),
    Ix φ̈   = −(d Σ_{2,4} (Fdi + Fsi − ui) − c Σ_{1,3} (Fdi + Fsi − ui)),
    mi ÿi  = Fdi + Fsi − kti (yi − yoi) − ui,

Fsi = ki·Δyi, Fdi = bi·Δẏi, Δy = L [z, θ, φ]ᵀ − y with the rows of L (7.29)
(1, a, −c), (1, a, d), (1, −b, −c), (1, −b, d): θ > 0 lifts the front, φ > 0 lifts the right
side and lowers the left. Tires have no damping. States x = [z, θ, φ, y1…y4, ż, θ̇, φ̇,
ẏ1…ẏ4] and disturbance w = [yo1…yo4] as in (7.29), from the static equilibrium; the
model is linear, so the linear plant is (7.29) itself, A_p, B_p, B_w.

The static tire loads (the limits of the tire-load signals) are the tire forces of the
static equilibrium under gravity. Four wheels under a rigid body make them depend on the
springs; for Sect. 7.2 (g = 9.81) they are 3599.3, 3230.0, 3365.8, 2950.3 N, against
3625.9, 3203.3, 3339.2, 2977.0 N from the lever rule (body weight split b:a front/rear and
d:c left/right, the four-wheel reading of (4.51)).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.vehicles.corners import CornerModel, Corners
from suspctl.vehicles.spec import VehicleSpec, parameter, vehicle_spec

WHEELS = ("fl", "fr", "rl", "rr")

PRESETS: dict[str, dict[str, float]] = {
    # Sect. 7.2.3.
    "sect_7_2": dict(M=1200.0, Ix=550.0, Iy=1848.0, m1=25.0, m2=25.0, m3=45.0, m4=45.0,
                     k1=15000.0, k2=15000.0, k3=17000.0, k4=17000.0, b1=1500.0, b2=1500.0,
                     b3=1500.0, b4=1500.0, kt1=250000.0, kt2=250000.0, kt3=250000.0,
                     kt4=250000.0, a=1.2, b=1.4, c=0.7, d=0.8),
}


@dataclass(frozen=True)
class FullCar(CornerModel):
    M: float = parameter("body mass", "kg")
    Ix: float = parameter("roll moment of inertia", "kg·m²")
    Iy: float = parameter("pitch moment of inertia", "kg·m²")
    m1: float = parameter("unsprung mass, front left", "kg")
    m2: float = parameter("unsprung mass, front right", "kg")
    m3: float = parameter("unsprung mass, rear left", "kg")
    m4: float = parameter("unsprung mass, rear right", "kg")
    k1: float = parameter("suspension stiffness, front left", "N/m")
    k2: float = parameter("suspension stiffness, front right", "N/m")
    k3: float = parameter("suspension stiffness, rear left", "N/m")
    k4: float = parameter("suspension stiffness, rear right", "N/m")
    b1: float = parameter("suspension damping, front left", "N·s/m")
    b2: float = parameter("suspension damping, front right", "N·s/m")
    b3: float = parameter("suspension damping, rear left", "N·s/m")
    b4: float = parameter("suspension damping, rear right", "N·s/m")
    kt1: float = parameter("tire stiffness, front left", "N/m")
    kt2: float = parameter("tire stiffness, front right", "N/m")
    kt3: float = parameter("tire stiffness, rear left", "N/m")
    kt4: float = parameter("tire stiffness, rear right", "N/m")
    a: float = parameter("front axle to centre of mass", "m")
    b: float = parameter("rear axle to centre of mass", "m")
    c: float = parameter("centre of mass to the left wheels", "m")
    d: float = parameter("centre of mass to the right wheels", "m")
    g: float

    axes = (("heave", "z", "z̈"), ("pitch", "θ", "θ̈"), ("roll", "φ", "φ̈"))
    coordinates = ("z", "theta", "phi", "y1", "y2", "y3", "y4")
    corner_names = WHEELS
    corner_labels = tuple((f"Δy{i}", f"Δẏ{i}", f"kt{i}(y{i}−yo{i})", f"u{i}") for i in range(1, 5))
    actuator_names = ("u1", "u2", "u3", "u4")
    interleaved = False
    road_velocity_input = False

    @property
    def wheel_positions(self) -> tuple[tuple[float, float], ...]:
        """(behind the front axle, left of the centre of mass) of wheels 1…4 (m)."""
        ab = self.a + self.b
        return ((0.0, self.c), (0.0, -self.d), (ab, self.c), (ab, -self.d))

    def _per_wheel(self, symbol: str) -> np.ndarray:
        return np.array([getattr(self, f"{symbol}{i}") for i in range(1, 5)])

    @cached_property
    def corners(self) -> Corners:
        """(1.7) as (★): q = [z, θ, φ, y1…y4], T = [L, −I4] of (7.29)."""
        L = np.array([[1.0, self.a, -self.c], [1.0, self.a, self.d],
                      [1.0, -self.b, -self.c], [1.0, -self.b, self.d]])
        return Corners(
            masses=np.concatenate([[self.M, self.Iy, self.Ix], self._per_wheel("m")]),
            arms=np.hstack([L, -np.eye(4)]), wheels=np.arange(3, 7),
            k=self._per_wheel("k"), kn=np.zeros(4),
            be=self._per_wheel("b"), bc=self._per_wheel("b"),  # linear dampers Fdi = bi·Δẏi
            kt=self._per_wheel("kt"), bt=np.zeros(4),
        )


@vehicle_spec("full_car", FullCar, PRESETS)
class FullCarSpec(VehicleSpec):
    """``vehicle:`` of a full-car experiment: a preset and/or explicit params."""
