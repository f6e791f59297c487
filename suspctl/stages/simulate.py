"""The simulate stage: one controller on one road input, on one vehicle (a variant's)."""

from __future__ import annotations

import dataclasses

import numpy as np

from suspctl.artifacts.design import Design
from suspctl.artifacts.run import Run
from suspctl.controllers.law import build
from suspctl.errors import ExperimentError, SimulationDiverged
from suspctl.roads.wheels import road_profile
from suspctl.simulation.closed_loop_run import run_closed_loop

TIE_RTOL = 1e-9
"""Changes this close (relative) to the largest count as ties (see :func:`most_changed`)."""


def simulate(vehicle, limits, actuator: list, design: Design, road, simulation) -> Run | None:
    """The run, or None for a design with no law to run (an infeasible one, a result)."""
    if not design.usable:
        return None
    model = vehicle.build()
    law = build(design.law, model)
    try:
        profile = road_profile(road, model.wheel_positions, simulation.dt)
    except ExperimentError as e:
        e.key = f"road.{e.key}"
        raise
    run = run_closed_loop(model, limits, law, actuator, profile, simulation)
    if simulation.step_check is None:
        return run
    half = simulation.model_copy(update={"dt": simulation.dt / 2})
    fine = run_closed_loop(model, limits, law, actuator,
                           road_profile(road, model.wheel_positions, half.dt), half)
    name, change = most_changed({n: _rms_change(x, fine.signals[n][::2])
                                 for n, x in run.signals.items()})
    if change > simulation.step_check:
        raise SimulationDiverged(
            f"the step dt = {simulation.dt:g} s is too large for this law: halving it moves "
            f"the RMS of {name} by {change:.2%}, more than simulation.step_check = "
            f"{simulation.step_check:.2%}; make simulation.dt smaller")
    return dataclasses.replace(run, step_check={"signal": name, "change": change})


def most_changed(changes: dict[str, float]) -> tuple[str, float]:
    """The signal whose RMS the half step moves most, and that change. Signals proportional
    to one another (a tire's load and its deflection, F = kt·x) change by the same fraction
    up to rounding: the first of them in the run's order is named, not the one the rounding
    favours, so that the name does not follow the last bits of a design."""
    change = max(changes.values())
    return next(n for n, c in changes.items() if c >= change * (1 - TIE_RTOL)), change


def _rms_change(coarse: np.ndarray, fine: np.ndarray) -> float:
    """|RMS(coarse) − RMS(fine)| / RMS(fine), on the coarse grid; 0 for two zero signals."""
    a, b = (float(np.sqrt(np.mean(x**2))) for x in (coarse, fine))
    return abs(a - b) / b if b > 0 else (0.0 if a == 0 else float("inf"))
