"""The robustness stage: one controller's nominal design on one road input, run on a batch of
Monte Carlo vehicles (the design fixed, the plant varied). Linear loops that the exact
engine runs — a linear law with an ideal actuator, or a static gain behind a hold — are
simulated for the whole batch in one vectorised call; any other loop (or a batch in which
a run becomes non-finite) runs sample after sample on the engine it would take alone."""

from __future__ import annotations

import numpy as np

from suspctl.actuators.capabilities import LoopResponse
from suspctl.artifacts.design import Design
from suspctl.artifacts.study import SampleBatch
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.law import build
from suspctl.controllers.linear import LinearController
from suspctl.errors import SimulationDiverged
from suspctl.evaluation.frequency import response, sigma_of
from suspctl.evaluation.metrics.run import run_metrics
from suspctl.roads.wheels import road_profile
from suspctl.simulation.closed_loop_run import engine_for, run_closed_loop
from suspctl.simulation.batch import run_batch

N_FREQUENCIES = 200
"""Points of the frequency grid of the σ̄ envelopes (log-spaced over the evaluation's range)."""


def robustness(vehicle, limits, actuator: list, design: Design, road, simulation, evaluation,
               samples: list[dict[str, float]]) -> SampleBatch | None:
    """The batch's results, or None for a design with no law to run."""
    if not design.usable:
        return None
    models = [vehicle.with_params(s).build() for s in samples]
    laws = [build(design.law, m) for m in models]
    profile = road_profile(road, models[0].wheel_positions, simulation.dt)
    engine = engine_for(simulation.engine, models[0], laws[0], actuator)
    batched = engine == "exact"
    if batched:
        try:
            signals, peaks = run_batch(models, limits, laws, actuator, profile, simulation)
            engine = "exact (batched)"
        except SimulationDiverged:  # a sample's run became non-finite: judge each alone
            batched = False
    if not batched:
        signals, peaks = _one_by_one(models, limits, laws, actuator, profile, simulation)
    plants = [m.linear_plant(limits) for m in models]
    meta = {o.signal.name: o.signal for o in plants[0].outputs}
    diverged = [not np.isfinite(p) or p > simulation.divergence_bound for p in peaks]
    metrics = [{} if bad else run_metrics(s, meta, simulation.dt)
               for s, bad in zip(signals, diverged)]
    linear = isinstance(laws[0], LinearController)
    f = f_sigma = None
    poles: list[float | None] = [None] * len(models)
    if linear:
        loops = [close_loop(p, law) for p, law in zip(plants, laws)]
        poles = [float(np.max(cl.poles().real)) for cl in loops]
        f = np.geomspace(*evaluation.frequency_range_hz, N_FREQUENCIES)
        in_loop = [a for a in actuator if isinstance(a, LoopResponse)]
        perf = plants[0].performance
        f_sigma = np.stack([
            sigma_of(in_loop[0].loop_response(p, law, perf, f) if in_loop
                     else response(cl, perf, f))
            for p, law, cl in zip(plants, laws, loops)])
    return SampleBatch(parameters=[dict(s) for s in samples], max_real_part=poles,
                       diverged=diverged, metrics=metrics, engine=engine, f_hz=f,
                       sigma=f_sigma)


def _one_by_one(models, limits, laws, chain, profile, sim) -> tuple[list[dict], list[float]]:
    """Each sample's run on the engine it takes alone; a diverging run is a result."""
    signals, peaks = [], []
    for model, law in zip(models, laws):
        try:
            run = run_closed_loop(model, limits, law, chain, profile, sim)
        except SimulationDiverged:
            signals.append({})
            peaks.append(float("inf"))
            continue
        signals.append(run.signals)
        peaks.append(float(np.max(np.abs(run.state))))
    return signals, peaks
