"""A linear plant as a VehicleModel, so the nonlinear engine can simulate it too (with a
saturated, delayed, faulty or hydraulic actuator, or a controller with internal state):

    ẋ = A x + B u + Bw w,   w = disturbance(zr, żr),   s = Cs x + Ds u + Fs w,

e.g. the linear quarter car (2.1)–(2.2), where w = żr. w is linear in the road (a
selection of zr and żr in every vehicle), so the engine's kernel carries Bw's part as
Bz zr + Bż żr.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.kernels import Kernel, compiled, dot, jitable, vector
from suspctl.limits import Limits
from suspctl.roads.profile import RoadProfile
from suspctl.vehicles.linear_plant import LinearPlant
from suspctl.vehicles.signals import Kind, Signal
from suspctl.vehicles.stroke_rates import linear_strokes, stroke_velocity


@jitable
def _matrices(p):
    """A, B, Bz, Bż from the kernel's parameters [n, m, n_wheels, A, B, Bz, Bż
    (row-major)]."""
    n, m, n_w = int(p[0]), int(p[1]), int(p[2])
    a, b = 3 + n * n, 3 + n * n + n * m
    return (p[3:a].reshape(n, n), p[a:b].reshape(n, m), p[b:b + n * n_w].reshape(n, n_w),
            p[b + n * n_w:b + 2 * n * n_w].reshape(n, n_w))


def _rhs(p, t, x, u, zr, zr_dot):
    A, B, Bz, Bzd = _matrices(p)
    return dot(A, x) + dot(B, u) + dot(Bz, zr) + dot(Bzd, zr_dot)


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
        return compiled(stroke_velocity)(self.stroke_parameters, vector(x))

    @cached_property
    def stroke_parameters(self) -> np.ndarray:
        """Δẏ's array for the kernels that need it (:mod:`.stroke_rates`)."""
        return linear_strokes(np.vstack([o.C for o in self.plant.outputs
                                         if o.signal.kind is Kind.STROKE_VELOCITY]))

    @cached_property
    def kernel_parameters(self) -> np.ndarray:
        """[n, m, n_wheels, A, B, Bz, Bż] (row-major), Bz = Bw·∂w/∂zr, Bż = Bw·∂w/∂żr."""
        p, n_w = self.plant, len(self.wheel_positions)
        eye, zero = np.eye(n_w), np.zeros((n_w, n_w))
        road = [p.Bw @ np.asarray(self.disturbance(*z), dtype=float).reshape(-1, n_w)
                for z in ((eye, zero), (zero, eye))]
        return np.concatenate([[p.A.shape[0], p.B.shape[1], n_w]]
                              + [np.ravel(m) for m in (p.A, p.B, *road)]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"rhs": _rhs}, self.kernel_parameters)

    def rhs(self, t: float, x: np.ndarray, u: np.ndarray, zr: np.ndarray,
            zr_dot: np.ndarray) -> np.ndarray:
        return compiled(_rhs)(self.kernel_parameters, float(t), vector(x), vector(u),
                              vector(zr), vector(zr_dot))

    def signals(self, x: np.ndarray, u: np.ndarray, zr: np.ndarray, zr_dot: np.ndarray,
                t: np.ndarray | None = None) -> dict[str, np.ndarray]:
        w = self.disturbance(zr, zr_dot)
        return {o.signal.name: (o.C @ x + o.D @ u + o.F @ w)[0] for o in self.plant.outputs}

    def linear_plant(self, limits: Limits) -> LinearPlant:
        """The wrapped plant (built with its own limits)."""
        return self.plant
