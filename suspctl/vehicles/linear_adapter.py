"""A linear plant as a VehicleModel, so the nonlinear engine can simulate it too (with a
saturated, delayed, faulty or hydraulic actuator, or a controller with internal state):

    ẋ = A x + B u + Bw w,   w = disturbance(zr, żr),   s = Cs x + Ds u + Fs w,

e.g. the linear quarter car (2.1)–(2.2), where w = żr.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.limits import Limits
from suspctl.roads.profile import RoadProfile
from suspctl.vehicles.linear_plant import LinearPlant
from suspctl.vehicles.signals import Kind, Signal


@dataclass(frozen=True)
class LinearVehicle:
    plant: LinearPlant
    disturbance: Callable[[np.ndarray, np.ndarray], np.ndarray]
    """zr, żr per wheel → w: (n_wheels,) → (m,) at one time and (n_wheels, N) → (m, N)."""
    wheel_positions: tuple[tuple[float, float], ...]

    @classmethod
    def of(cls, vehicle, limits: Limits) -> "LinearVehicle":
        """A linear vehicle (``linear_plant(limits)``, ``disturbance(RoadProfile)``,
        ``wheel_positions``) with its plant built for these limits."""
        def disturbance(z: np.ndarray, zdot: np.ndarray) -> np.ndarray:
            # The vehicles' disturbance maps read the road's z and żr only, not its grid.
            return vehicle.disturbance(RoadProfile(np.empty(0), z, zdot))

        return cls(vehicle.linear_plant(limits), disturbance, vehicle.wheel_positions)

    is_linear = True

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.plant.state_names

    @property
    def actuator_names(self) -> tuple[str, ...]:
        m = self.plant.n_inputs
        return ("u",) if m == 1 else tuple(f"u{i + 1}" for i in range(m))

    def signal_meta(self, limits: Limits) -> dict[str, Signal]:
        """The plant's signals, with the limits the plant was built with."""
        return {o.signal.name: o.signal for o in self.plant.outputs}

    def stroke_velocity(self, x: np.ndarray) -> np.ndarray:
        """The plant's stroke-velocity signals (m/s), one per actuator, at the state x."""
        return self._stroke_rows @ np.asarray(x, dtype=float)

    @cached_property
    def _stroke_rows(self) -> np.ndarray:
        return np.vstack([o.C for o in self.plant.outputs
                          if o.signal.kind is Kind.STROKE_VELOCITY])

    def rhs(self, t: float, x: np.ndarray, u: np.ndarray, zr: np.ndarray,
            zr_dot: np.ndarray) -> np.ndarray:
        p = self.plant
        return p.A @ x + p.B @ u + p.Bw @ self.disturbance(zr, zr_dot)

    def signals(self, x: np.ndarray, u: np.ndarray, zr: np.ndarray, zr_dot: np.ndarray,
                t: np.ndarray | None = None) -> dict[str, np.ndarray]:
        w = self.disturbance(zr, zr_dot)
        return {o.signal.name: (o.C @ x + o.D @ u + o.F @ w)[0] for o in self.plant.outputs}

    def linear_plant(self, limits: Limits) -> LinearPlant:
        """The wrapped plant (built with its own limits)."""
        return self.plant
