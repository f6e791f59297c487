"""The simulate stage: one controller on one road input, on one vehicle (a variant's)."""

from __future__ import annotations

from suspctl.artifacts.design import Design
from suspctl.artifacts.run import Run
from suspctl.controllers.law import build
from suspctl.errors import ExperimentError
from suspctl.roads.wheels import road_profile
from suspctl.simulation.closed_loop_run import run_closed_loop


def simulate(vehicle, limits, actuator: list, design: Design, road, simulation) -> Run | None:
    """The run, or None for a design with no law to run (an infeasible one, a result)."""
    if not design.usable:
        return None
    model = vehicle.build()
    try:
        profile = road_profile(road, model.wheel_positions, simulation.dt)
    except ExperimentError as e:
        e.key = f"road.{e.key}"
        raise
    return run_closed_loop(model, limits, build(design.law, model), actuator, profile,
                           simulation)
