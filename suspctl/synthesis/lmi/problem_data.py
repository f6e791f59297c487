"""What the constrained H∞ designs read from a linear plant, in scaled coordinates.

The performance output z1 = C1 x + D1 u (body acceleration), the constrained outputs
z2 = C2 x (each row a limited stroke or tire signal divided by its limit, so |z2_i| ≤ 1
is the constraint (2.10)), the force limit umax, the disturbance input Bw (the book
writes B1 in Chs. 3 and 6), and for an output feedback the measured outputs y = Cy x
(Sect. 3.2, (3.35)).

Scaling (x = Tx·x̃, u = su·ũ, w and z1 unscaled, so every H∞ bound γ is unchanged): the
state is scaled by the limits of the signals that measure it and the force by umax. The
solver works with entries of similar size; gains and margins are mapped back to the
original coordinates (K = su·K̃·Tx⁻¹).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspctl.limits import Limits
from suspctl.errors import ExperimentError, SynthesisFailed
from suspctl.vehicles.linear_plant import LinearPlant
from suspctl.vehicles.signals import Kind

_CONSTRAINED = (Kind.STROKE, Kind.TIRE_DEFLECTION, Kind.TIRE_LOAD)


@dataclass(frozen=True)
class DesignData:
    A: np.ndarray
    B: np.ndarray
    Bw: np.ndarray
    C1: np.ndarray
    D1: np.ndarray
    C2: np.ndarray
    umax: float
    Tx: np.ndarray
    su: float
    Cy: np.ndarray | None = None
    """y = Cy x, the sensors of an output feedback (y unscaled); None for state feedback."""

    def gain(self, K_scaled: np.ndarray) -> np.ndarray:
        """K in the original coordinates."""
        return self.su * K_scaled @ np.linalg.inv(self.Tx)

    def scaled_gain(self, K: np.ndarray) -> np.ndarray:
        return K @ self.Tx / self.su


def design_data(plant: LinearPlant, limits: Limits, scale: bool = True,
                Cy: np.ndarray | None = None) -> DesignData:
    perf = plant.output(plant.performance)
    if np.any(perf.F):
        raise SynthesisFailed("the performance output has a direct feedthrough from w")
    rows = [o.C / o.signal.limit for o in plant.outputs
            if o.signal.kind in _CONSTRAINED and o.signal.limit is not None]
    if limits.force_max is None:
        raise ExperimentError("the constrained designs need the actuator limit umax",
                              key="limits.force_max")
    umax = float(limits.force_max)
    C2 = np.vstack(rows)
    n = plant.n_states
    if scale:
        # the state a constrained row measures most is scaled by that row's limit
        t = np.ones(n)
        for r in C2:
            j = int(np.argmax(np.abs(r)))
            t[j] = min(t[j], 1.0 / abs(r[j]))
        Tx, su = np.diag(t), umax
    else:
        Tx, su = np.eye(n), 1.0
    raw = DesignData(A=plant.A, B=plant.B, Bw=plant.Bw, C1=perf.C, D1=perf.D, C2=C2,
                     umax=umax, Tx=np.eye(n), su=1.0, Cy=Cy)
    return in_coordinates(raw, Tx, su)


def in_coordinates(raw: DesignData, Tx: np.ndarray, su: float, w_scale: float = 1.0) -> DesignData:
    """``raw`` (original coordinates) in x = Tx·x̃, u = su·ũ, with Bw scaled by w_scale."""
    Ti = np.linalg.inv(Tx)
    return DesignData(A=Ti @ raw.A @ Tx, B=Ti @ raw.B * su, Bw=Ti @ raw.Bw * w_scale,
                      C1=raw.C1 @ Tx, D1=raw.D1 * su, C2=raw.C2 @ Tx, umax=raw.umax / su,
                      Tx=Tx, su=su, Cy=None if raw.Cy is None else raw.Cy @ Tx)
