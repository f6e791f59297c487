"""Δẏ, the stroke velocity across each actuator at a plant state, for kernels that need it
(the electro-hydraulic actuator (7.3) and the valve laws of Ch. 7): the vehicle's own
equation over the array its ``stroke_parameters`` give, one of

- [:data:`LINEAR`, n_a, Cv (n_a × n, row-major)]: a linear plant's stroke-velocity rows,
  Δẏ = Cv x;
- [:data:`.corners.STROKES`, the corner model's kernel parameters]: (★)'s Δẏ = T q̃̇
  (:func:`.corners.strokes`, the array of ``CornerModel.stroke_parameters``).
"""

from __future__ import annotations

import numpy as np

from suspctl.kernels import dot, jitable
from suspctl.vehicles.corners import STROKES, strokes


LINEAR = 0.0
"""What marks an array of linear rows."""


def linear_strokes(rows: np.ndarray) -> np.ndarray:
    """The array of Δẏ = Cv x for the rows Cv (n_a, n)."""
    return np.concatenate([[LINEAR, rows.shape[0]], np.ravel(rows)]).astype(float)


@jitable
def stroke_velocity(q, x):
    """Δẏ (n_a,) (m/s) at the state x."""
    if q[0] != STROKES:
        n_a = int(q[1])
        return dot(q[2:2 + n_a * x.size].reshape(n_a, x.size), x)
    vehicle = q[1:]
    n_c = int(vehicle[1])
    dy, dyd = np.empty(n_c), np.empty(n_c)
    strokes(vehicle, x, dy, dyd)
    return dyd
