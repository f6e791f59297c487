"""The inverse of the servo-valve orifice law of (7.27)/(7.40): the spool opening that
makes valve i deliver the flow term ηi against the load pressure P_Li = Fi/A,

    x_vi = ηi / (A·k·√(Ps − sgn(ηi)·P_Li)),

with k the valve constant (Cdω√(1/ρ) in (7.40), μ in the force law (7.27)). The drop
under the root vanishes once the load pressure reaches Ps in the flow's direction, where
no opening delivers the flow; it is floored at ``min_drop``·Ps, which a force below
(1 − min_drop)·A·Ps never reaches (29.7 kN for Sect. 7.2's A and Ps at 1 %)."""

from __future__ import annotations

import numpy as np

from suspctl.kernels import jitable


@jitable
def valve_opening(flow: np.ndarray, force: np.ndarray, area: float, valve_constant: float,
                  supply_pressure: float, min_drop: float) -> np.ndarray:
    """x_v (m) for the flow terms ``flow`` at the forces ``force`` (N), one per valve."""
    drop = supply_pressure - np.sign(flow) * force / area
    return flow / (area * valve_constant * np.sqrt(np.maximum(drop, min_drop * supply_pressure)))
