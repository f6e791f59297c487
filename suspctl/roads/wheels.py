"""A road input under every wheel of a vehicle: each wheel meets the road its distance
behind the front axle divided by the speed later (the rear by (a + b)/V), unless the input
switches that off, and each input may be scaled per wheel."""

from __future__ import annotations

import numpy as np

from suspctl.errors import ExperimentError
from suspctl.roads.profile import RoadProfile, time_grid


def road_profile(spec, wheel_positions, dt: float) -> RoadProfile:
    """The input ``spec`` (a :class:`~suspctl.roads.base.RoadSpec`) on the step grid of
    ``dt`` under wheels at ``wheel_positions`` ((longitudinal, lateral) per wheel, m)."""
    positions = np.array([p[0] for p in wheel_positions])
    if not spec.wheelbase_delay:
        positions = np.zeros_like(positions)
    if np.any(positions) and getattr(spec, "speed", None) is None:
        raise ExperimentError("the vehicle has several axles: give a speed to delay the "
                              "rear wheels (or wheelbase_delay: false)", key="speed")
    if spec.wheel_scale is not None and len(spec.wheel_scale) != positions.size:
        raise ExperimentError(f"needs one scale per wheel ({positions.size})",
                              key="wheel_scale")
    delays = positions / spec.speed if np.any(positions) else np.zeros(positions.size)
    return spec.scaled(spec.profile(time_grid(spec.duration, dt), delays))
