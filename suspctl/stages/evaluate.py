"""The evaluate stage: every controller's design summary and certificate (with what its
actuators certify of the loop), every run's metrics, the curves the figures draw, derived
quantities and the published-vs-reproduced rows."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from suspctl.actuators.capabilities import LoopCertificate, LoopMetrics, LoopResponse, RunAccount
from suspctl.artifacts.certificate import Certificate
from suspctl.artifacts.design import Design
from suspctl.artifacts.evaluation import (ClaimCheckResult, ClaimResult, Comparison,
                                          ControllerResult, Curves, Derived, Evaluation,
                                          PsdCurve, SignalInfo, WeightedPsd)
from suspctl.artifacts.run import Run
from suspctl.artifacts.study import Study
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.law import build, shown
from suspctl.controllers.linear import LinearController
from suspctl.errors import ExperimentError
from suspctl.evaluation.certificate import certify
from suspctl.evaluation.claims import check_claims
from suspctl.evaluation.frequency import band_norm, response, sigma_of
from suspctl.evaluation.iso2631 import weighted_acceleration
from suspctl.evaluation.metrics.run import actuator_use, run_metrics
from suspctl.evaluation.metrics.settling import settling_time
from suspctl.evaluation.pooled import pooled
from suspctl.evaluation.psd import analytic_psd, estimated_psd
from suspctl.evaluation.published import comparisons, derived_ratios
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.vehicles.signals import Kind, as_ratios

TRANSMITTED = (Kind.STROKE, Kind.TIRE_DEFLECTION, Kind.TIRE_LOAD)
"""The kinds of signal whose frequency response from w is drawn beside w → z1."""


@dataclass(frozen=True)
class EvaluationInputs:
    """The parts of an experiment the evaluate stage reads."""

    vehicle: object
    variants: dict[str, dict[str, float]]
    limits: object
    actuators: dict[str, list]
    """Each controller's actuator chain."""
    inputs: dict[str, object]
    evaluation: object
    published: list
    dt: float
    claims: list = dataclasses.field(default_factory=list)


def evaluate(spec: EvaluationInputs, designs: dict[str, Design],
             runs: dict[str, dict[str, Run | None]], study: Study | None = None) -> Evaluation:
    """``runs``: controller → run key (input, or input@variant) → run (None: no law);
    ``study``: the experiment's sweep and Monte Carlo results, if it has them (published
    values and claims may read them)."""
    ev, dt = spec.evaluation, spec.dt
    vehicles = {None: spec.vehicle.build(),
                **{v: spec.vehicle.with_params(p).build() for v, p in spec.variants.items()}}
    plants = {v: m.linear_plant(spec.limits) for v, m in vehicles.items()}
    plant = plants[None]
    meta = {o.signal.name: o.signal for o in plant.outputs}
    perf = plant.performance
    f = np.geomspace(*ev.frequency_range_hz, ev.n_frequencies)
    transmitted = _transmitted(meta)
    body = next((n for n, s in meta.items() if s.kind is Kind.BODY_ACCELERATION), None)
    controllers, run_table, freq, psd, weighted = {}, {}, {}, {}, {}
    trans: dict[str, dict] = {kind: {} for kind in transmitted}
    for name, design in designs.items():
        chain = spec.actuators[name]
        updates: dict = {}
        loop_metrics: dict = {}
        done = {r: run for r, run in runs.get(name, {}).items() if run is not None}
        if done:
            run_table[name] = {r: _run_metrics(run, chain, meta, spec.limits, dt,
                                               ev.windows)
                               for r, run in done.items()}
            updates["simulated_peak_ratios"] = {
                s: max(m[s]["peak_ratio"] for m in run_table[name].values())
                for s in meta if all("peak_ratio" in m.get(s, {})
                                     for m in run_table[name].values())}
            if body is not None:
                weighted[name] = {r: WeightedPsd(*estimated_psd(
                    weighted_acceleration(done[r].signals[body], dt), dt, ev.psd_segment))
                    for r, road in spec.inputs.items() if road.stationary and r in done}
        laws = ({v: build(design.law, m) for v, m in vehicles.items()} if design.usable
                else {})
        certificate = design.certificate or Certificate()
        if laws and isinstance(laws[None], LinearController):
            law = laws[None]
            cl = close_loop(plant, law)
            loops = {a.type: {v or "nominal": a.loop_certificate(plants[v], laws[v],
                                                                 design.gamma, design.bound)
                              for v in plants}
                     for a in chain if isinstance(a, LoopCertificate)}
            loop_metrics = {a.type: a.loop_metrics(cl, spec.inputs, plant, law)
                            for a in chain if isinstance(a, LoopMetrics)}
            in_loop = [a for a in chain if isinstance(a, LoopResponse)]

            def response_of(v, f_hz, output=perf):
                """w → output (z1) of the loop as it runs: through the delay where there
                is one."""
                if in_loop:
                    return in_loop[0].loop_response(plants[v], laws[v], output, f_hz)
                return response(close_loop(plants[v], laws[v]), output, f_hz)

            if certificate.stable and not in_loop:
                updates["band_hinf"] = {"band_hz": list(ev.band_hz),
                                        **band_norm(cl, perf, tuple(ev.band_hz),
                                                    ev.n_frequencies)}
            freq[name] = sigma_of(response_of(None, f))
            if spec.variants:
                updates["variants"] = {v: certify(close_loop(plants[v], laws[v]), design.gamma,
                                                  design.bound) for v in spec.variants}
            for v in spec.variants:
                freq[f"{name}@{v}"] = sigma_of(response_of(v, f))
            for kind, scaled in transmitted.items():
                for v in [None, *spec.variants]:
                    trans[kind][name if v is None else f"{name}@{v}"] = sigma_of(
                        np.concatenate([k * response_of(v, f, n) for n, k in scaled], axis=1))
            psd[name] = {}
            for r, road in spec.inputs.items():
                if isinstance(road, Iso8608Spec) and r in done:
                    fe, pe = estimated_psd(done[r].signals[perf], dt, ev.psd_segment)
                    psd[name][r] = PsdCurve(fe, pe, analytic_psd(response_of(None, fe),
                                                                 road.velocity_psd()))
            updates["loops"] = loops
        controllers[name] = ControllerResult(
            type=design.type, status=design.status, gamma=design.gamma, gain=design.gain,
            certificate=dataclasses.replace(certificate, **updates),
            design={**design.extras, **(design.bound.metrics() if design.bound else {}),
                    **shown(design.law)},
            lmi=design.lmi, tables=design.tables, source=design.source,
            structure=design.structure, loop_metrics=loop_metrics)
    for name, (t0, t1) in ev.windows.items():
        if not any(name in m.get("windows", {}) for runs_ in run_table.values()
                   for m in runs_.values()):
            raise ExperimentError(f"no run reaches into the window [{t0:g}, {t1:g}] s with "
                                  "two samples or more", key=f"evaluation.windows.{name}")
    signals = {n: SignalInfo(s.label, s.unit, s.kind.value, s.limit) for n, s in meta.items()}
    groups = {g: {c: pooled([by_key[r] for r in names], meta)
                  for c, by_key in run_table.items() if all(r in by_key for r in names)}
              for g, names in ev.pooled.items()}
    curves = Curves(f, freq, psd, {k: c for k, c in trans.items() if c},
                    {c: by_road for c, by_road in weighted.items() if by_road})
    partial = Evaluation(signals, controllers, run_table, {}, [], curves, pooled=groups,
                         study=study)
    derived = {n: Derived(**d) for n, d in derived_ratios(partial.metrics(), ev.derived).items()}
    partial = dataclasses.replace(partial, derived=derived)
    rows = [Comparison(**row) for row in comparisons(partial.metrics(), spec.published)]
    partial = dataclasses.replace(partial, comparisons=rows)
    claims = [ClaimResult(**{**c, "checks": [ClaimCheckResult(**k) for k in c["checks"]]})
              for c in check_claims(partial.metrics(), spec.claims)]
    return dataclasses.replace(partial, claims=claims)


def _transmitted(meta: dict) -> dict[str, list[tuple[str, float]]]:
    """Kind → (signal, scale) of each kind of TRANSMITTED the model has: its signals
    divided by their limits where every one has a limit (:func:`as_ratios`)."""
    out = {}
    for kind in TRANSMITTED:
        group = [s for s in meta.values() if s.kind is kind]
        if group:
            ratio = as_ratios(group)
            out[kind.value] = [(s.name, 1 / s.limit if ratio else 1.0) for s in group]
    return out


def _trace_metrics(traces: dict[str, np.ndarray], dt: float) -> dict:
    """RMS, peak and settling time of each signal a law reports (its errors, estimates)."""
    return {n: {"rms": float(np.sqrt(np.mean(v**2))), "peak": float(np.max(np.abs(v))),
                "settling_time": settling_time(v, dt)} for n, v in traces.items()}


def _run_metrics(run: Run, chain: list, meta: dict, limits, dt: float,
                 windows: dict[str, list[float]]) -> dict:
    out = {"engine": run.engine, **run_metrics(run.signals, meta, dt)}
    if run.traces:
        out["traces"] = _trace_metrics(run.traces, dt)
    for name, (t0, t1) in windows.items():  # those the run reaches into
        inside = (run.t >= t0 - 1e-9 * dt) & (run.t <= t1 + 1e-9 * dt)
        if inside.sum() >= 2:
            window = run_metrics({n: x[inside] for n, x in run.signals.items()}, meta, dt)
            if run.traces:
                window["traces"] = _trace_metrics(
                    {n: v[inside] for n, v in run.traces.items()}, dt)
            out.setdefault("windows", {})[name] = window
    if run.step_check:
        out["step_check"] = dict(run.step_check)
    if chain and run.commanded is not None and chain[0].takes_force:
        out["actuator"] = actuator_use(run.commanded, run.applied, dt)
    for a in chain:
        if isinstance(a, RunAccount):
            out[a.type] = a.run_metrics(run, meta, limits, dt)
    return out
