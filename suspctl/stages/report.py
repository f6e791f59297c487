"""The report stage: figures, metrics.json, index.html and report.pdf, as one artifact
(relative path → bytes), cached like every other stage and written out by
:mod:`suspctl.reporting.write`."""

from __future__ import annotations

import json
from dataclasses import asdict, replace

import numpy as np

from suspctl.actuators.capabilities import DrawnStates
from suspctl.artifacts.evaluation import Evaluation
from suspctl.artifacts.report import ReportFiles
from suspctl.artifacts.run import Run
from suspctl.errors import ExperimentError
from suspctl.reporting import figures
from suspctl.reporting.coincidence import COINCIDE
from suspctl.reporting.content import experiment_document
from suspctl.reporting.html import render_html
from suspctl.reporting.metric_plots import resolve_plot
from suspctl.reporting.pdf import render_pdf
from suspctl.reporting.provenance import provenance
from suspctl.reporting.document import Heading
from suspctl.reporting.study_tables import study_blocks
from suspctl.reporting.sweep_figures import monte_carlo_figures, sweep_figures
from suspctl.evaluation.iso2631_comfort import comfort_class
from suspctl.vehicles.signals import Kind, as_ratios


def metrics_json(metrics: dict) -> str:
    def plain(x):
        if isinstance(x, np.ndarray):
            return x.tolist()
        if isinstance(x, np.generic):
            return x.item()
        raise TypeError(type(x))

    return json.dumps(metrics, indent=2, sort_keys=True, default=plain) + "\n"


def _with_commanded(runs: dict[str, Run], meta: dict,
                    not_forces: frozenset[str] = frozenset()) -> tuple[dict, dict]:
    """Each run's signals, plus the commanded forces u* where an actuator stands between
    command and plant (drawn beside the applied ones: saturation, the circuit's limit);
    not for the controllers ``not_forces``, whose command is no force (a valve opening)."""
    forces = [n for n, s in meta.items() if s.kind is Kind.FORCE]
    out, extra = {}, {}
    for c, run in runs.items():
        out[c] = dict(run.signals)
        if (c not in not_forces and run.commanded is not None
                and not np.array_equal(run.commanded, run.applied)):
            for i, name in enumerate(forces):
                out[c][name + "*"] = run.commanded[i]
                s = meta[name]
                extra[name + "*"] = replace(s, name=name + "*", label=s.label + "* (commanded)")
    for c in out:  # a run without an actuator commands what it applies
        for name in extra:
            out[c].setdefault(name, out[c][name[:-1]])
    return out, {**meta, **extra}


def _searched(points: list[dict]) -> list[str]:
    """The scalars a design's search varied (numbers other than its γs, "gamma" and
    "certified_gamma", taking more than one value), at most two; none for a search of
    fewer than three points."""
    if len(points) < 3:
        return []
    keys = [k for k, v in points[0].items() if not k.endswith("gamma")
            and isinstance(v, (int, float))
            and not isinstance(v, bool) and len({p.get(k) for p in points}) > 1]
    return keys[:2]


def _transmissibility(kind: str, sigma: dict[str, np.ndarray], f_hz: np.ndarray,
                      labels: dict[str, str], meta: dict, band: list[float],
                      vehicle) -> tuple[str, bytes, str]:
    """The figure of σ̄(w → the signals of one kind: the strokes, the tire deflections or
    loads), as ratios to their limits where each has one (:func:`as_ratios`)."""
    group = [s for s in meta.values() if s.kind.value == kind]
    ratio = as_ratios(group)
    symbol = group[0].label if len(group) == 1 else "[" + ", ".join(s.label for s in group) + "]"
    what = kind.replace("_", " ")
    path = f"figures/frequency_response_{kind}.png"
    png = figures.frequency_responses(
        f_hz, sigma, labels, band, f"{symbol} / limit" if ratio else symbol,
        "–" if ratio else group[0].unit, vehicle.disturbance_label, vehicle.disturbance_unit,
        title=f"{what.capitalize()} transmissibility")
    limits = (" as ratios to their limits" if len(group) > 1 else " as a ratio to its limit"
              ) if ratio else ""
    static = (" (the tire's limit is its static deflection or load, so the ratio is the "
              "dynamic-to-static tire load ratio)" if ratio and kind != "stroke" else "")
    return path, png, (f"Maximum singular value of the road disturbance w → {what} "
                       f"({symbol}){limits}{static} of the linear(ised) closed loop: how much "
                       f"of each unit of road velocity reaches the {what}; the "
                       f"{band[0]:g}–{band[1]:g} Hz band shaded.")


def _weighted_spectra(road: str, spectra: dict, evaluation: Evaluation, labels: dict[str, str],
                      meta: dict) -> tuple[str, bytes, str]:
    """The figure of the Wk-weighted body acceleration's PSD on a stationary road, each
    controller's legend with its a_w and the comfort class of ISO 2631-1 Annex C."""
    body = next(s for s in meta.values() if s.kind is Kind.BODY_ACCELERATION)
    named = {}
    for c in spectra:
        a_w = evaluation.runs[c][road][body.name]["iso2631_weighted_rms"]
        named[c] = f"{labels[c]}\na_w = {a_w:.3g} m/s², {comfort_class(a_w)}"
    path = f"figures/psd_weighted_{road}.png"
    png = figures.weighted_psds(spectra, named, road, body.label)
    return path, png, (f"PSD of the body acceleration {body.label} weighted by Wk (ISO 2631-1, "
                       f"vertical, seated) on input '{road}', Welch estimate from the "
                       "simulation; its integral is a_w². Each legend gives a_w and the "
                       "likely reaction of ISO 2631-1 Annex C (two where its ranges overlap); "
                       "below, the weighting |Wk|.")


def report(experiment, evaluation: Evaluation, runs: dict[str, dict[str, Run | None]],
           overrides: list[dict] | None = None) -> ReportFiles:
    """``overrides``: the ``--set`` overrides ({key, value}) the experiment was run with;
    recorded in metrics.json (``overrides``, only when there are some) and stated at the
    top of the report."""
    e = experiment
    exp = e.model_dump(mode="json")
    labels = {c: spec.label for c, spec in e.controllers.items()}
    labels.update({f"{c}@{v}": f"{spec.label} ({v})" for c, spec in e.controllers.items()
                   for v in e.variants})
    vehicle = e.vehicle.build()
    measured = evaluation.metrics()
    for c, tree in measured["controllers"].items():
        tree["label"] = labels[c]
        tree["actuators"] = [a.type for a in e.controllers[c.split("@")[0]].actuator]
    metrics = {
        "experiment": e.name, "title": e.title, "book_section": e.book_section,
        "provenance": provenance(exp),
        "model_parameters": {k: v for k, v in asdict(vehicle).items()
                             if isinstance(v, (int, float))},
        **measured,
        **({"overrides": list(overrides)} if overrides else {}),
    }
    plots = [resolve_plot(metrics, spec, e.published, f"report.plots.{i}")
             for i, spec in enumerate(e.report.plots)]
    files: dict[str, bytes] = {}
    listed: list[tuple[str, str]] = []
    plant = vehicle.linear_plant(e.limits)
    meta = {o.signal.name: o.signal for o in plant.outputs}
    perf = plant.performance
    drawn_ones = e.report.figure_controllers or list(e.controllers)
    done = {c: {k: r for k, r in by_key.items() if r is not None} for c, by_key in runs.items()}
    shown = [c for c in drawn_ones if done.get(c)]
    not_forces = frozenset(c for c, spec in e.controllers.items()
                           if spec.actuator and not spec.actuator[0].takes_force)
    for road, variant, key in e.run_keys():
        if not shown:
            break
        path = f"figures/response_{key.replace('@', '_at_')}.png"
        on = "" if variant is None else f" on variant '{variant}'"
        drawn, drawn_meta = _with_commanded({c: done[c][key] for c in shown}, meta,
                                             not_forces)
        t = done[shown[0]][key].t
        files[path] = figures.time_responses(t, drawn, labels, drawn_meta,
                                             f"Responses to input '{road}'{on}")
        pairs = figures.coinciding_pairs(t, drawn, drawn_meta)
        same = figures.identical(drawn, drawn_meta, pairs)
        pairs = [(p, c, ref) for p, c, ref in pairs if (c, ref) not in same]
        listed.append((path, f"Responses to input '{road}' ({e.inputs[road].type}){on}: body "
                             "accelerations and displacements, strokes, tire loads and forces; "
                             "limited signals as ratios to their limits (dashed ±1)."
                             + "".join(f" {labels[c]}: exactly the response of {labels[ref]} "
                                       "(every signal equal), drawn under it."
                                       for c, ref in same)
                             + (" Curves that coincide here: their differences in the next "
                                "figure." if pairs else "")))
        if pairs:
            files[path.replace(".png", "_differences.png")] = figures.differences(
                t, drawn, labels, drawn_meta, f"Coinciding responses to input '{road}'{on}: "
                                              "differences", pairs)
            listed.append((path.replace(".png", "_differences.png"),
                           f"The responses to input '{road}'{on} that coincide to the eye "
                           f"(r.m.s. difference below {100 * COINCIDE:g}\u00a0% of their panel's "
                           "range, after the start-up), as differences: each controller "
                           "minus the earlier one it lies on."))
        for c in (shown if e.report.separate_responses else []):
            own = path.replace(".png", f"_{c}.png")
            alone, alone_meta = _with_commanded({c: done[c][key]}, meta, not_forces)
            files[own] = figures.time_responses(done[c][key].t, alone, labels, alone_meta,
                                                f"{labels[c] or c}: responses to input '{road}'{on}")
            listed.append((own, f"{labels[c] or c} alone on input '{road}'{on}, on its own scales."))
    for road, variant, key in e.run_keys():
        drawers = {c: [a for a in e.controllers[c].actuator if isinstance(a, DrawnStates)]
                   for c in shown}
        drawn_states = {c: {n: x for a in drawers[c]
                            for n, x in a.state_signals(done[c][key]).items()} for c in shown}
        drawn_states = {c: d for c, d in drawn_states.items() if d}
        if drawn_states:
            path = f"figures/actuator_states_{key.replace('@', '_at_')}.png"
            files[path] = figures.states(done[shown[0]][key].t, drawn_states, labels,
                                         f"Actuator states on input '{key}'")
            captions = sorted({a.states_caption for c in drawn_states for a in drawers[c]})
            listed.append((path, f"Actuator states on input '{key}': {'; '.join(captions)}."))
        traced = {c: {done[c][key].trace_labels[n]: v for n, v in done[c][key].traces.items()}
                  for c in shown if done[c][key].traces}
        if traced:
            path = f"figures/law_signals_{key.replace('@', '_at_')}.png"
            files[path] = figures.states(done[shown[0]][key].t, traced, labels,
                                         f"Signals of the control laws on input '{key}'")
            listed.append((path, f"Signals of the control laws on input '{key}' (sliding "
                                 "variables, tracking errors, estimates), each law's own; the "
                                 "legend names a law whose curve lies on another's."))
    curves = evaluation.curves
    sigma = {k: v for k, v in curves.sigma_max.items() if k.split("@")[0] in drawn_ones}
    psd = {k: v for k, v in curves.psd.items() if k in drawn_ones}
    if sigma:
        path = "figures/frequency_response.png"
        files[path] = figures.frequency_responses(
            curves.f_hz, sigma, labels, e.evaluation.band_hz, meta[perf].label,
            meta[perf].unit, vehicle.disturbance_label, vehicle.disturbance_unit)
        listed.append((path, f"Maximum singular value of the road disturbance w → "
                             f"{meta[perf].label} (w = {vehicle.disturbance_label}) of the "
                             f"linear(ised) closed loop; the {e.evaluation.band_hz[0]:g}–"
                             f"{e.evaluation.band_hz[1]:g} Hz band shaded."))
    for kind, by_key in curves.transmissibility.items():
        drawn_sigma = {k: v for k, v in by_key.items() if k.split("@")[0] in drawn_ones}
        if drawn_sigma:
            path, png, caption = _transmissibility(kind, drawn_sigma, curves.f_hz, labels,
                                                   meta, e.evaluation.band_hz, vehicle)
            files[path] = png
            listed.append((path, caption))
    for road in e.inputs:
        by_controller = {c: d[road] for c, d in psd.items() if road in d}
        if by_controller:
            path = f"figures/psd_{road}.png"
            files[path] = figures.psds(by_controller, labels, road, meta[perf].label,
                                       meta[perf].unit)
            listed.append((path, f"PSD of {meta[perf].label} on input '{road}': Welch "
                                 f"estimate from the simulation and |G|²·Gq̇ of (3.77)."))
        comfort = {c: curves.weighted_psd[c][road] for c in shown
                   if road in curves.weighted_psd.get(c, {})}
        if comfort:
            path, png, caption = _weighted_spectra(road, comfort, evaluation, labels, meta)
            files[path] = png
            listed.append((path, caption))
    for i, name in enumerate(e.report.spectra):
        if name not in meta:
            raise ExperimentError(f"the model has no signal {name!r}; its signals are "
                                  f"{', '.join(meta)}", key=f"report.spectra.{i}")
        for road, variant, key in e.run_keys():
            if not shown:
                break
            path = f"figures/spectrum_{name}_{key.replace('@', '_at_')}.png"
            files[path] = figures.amplitude_spectra(
                done[shown[0]][key].t, {c: done[c][key].signals[name] for c in shown}, labels,
                meta[name], f"Amplitude spectrum of {meta[name].label} on input '{key}'")
            listed.append((path, f"Single-sided amplitude spectrum of {meta[name].label} on "
                                 f"input '{key}' (2|X(f)|/N of the whole record)."))
    for c, tree in measured["controllers"].items():
        design = tree.get("design")
        points = design.get("search") if isinstance(design, dict) else None
        keys = _searched(points or [])
        if keys:
            path = f"figures/search_{c}.png"
            files[path] = figures.search_map(
                points, keys, design.get("scalars", {}), f"{labels[c]}: γ over the search",
                design.get("search_labels", {}),
                f"γ {figures.unit_ratio(meta[perf].unit, vehicle.disturbance_unit)}")
            named = [design.get("search_labels", {}).get(k, k).split(" (")[0] for k in keys]
            failed = sorted({p.get("status", "no γ").replace("_", " ") for p in points
                             if p.get("gamma") is None})
            bound = ("the LMI optimum γ" if "certified_gamma" in points[0]
                     else "the bound γ")  # a search that certifies only its contenders
            listed.append((path, f"{labels[c]}: {bound} at every searched value of "
                                 f"{' and '.join(named)}; the design's own "
                                 "(framed, or the dashed line)."
                                 + (f" Blank: no γ there ({', '.join(failed)})."
                                    if failed and len(keys) > 1 else "")))
    for plot in plots:
        path = f"figures/plot_{plot.spec.name}.png"
        files[path] = figures.metric_plot(plot)
        listed.append((path, plot.caption))
    if evaluation.study is not None:
        for path, png, caption in (
                sweep_figures(evaluation.study, e.published, labels, meta, perf)
                + monte_carlo_figures(evaluation.study, labels, meta, perf,
                                      e.evaluation.band_hz)):
            files[path] = png
            listed.append((path, caption))
        files.update({name: text.encode() for name, text in evaluation.study.tables.items()})
    doc = experiment_document(e, evaluation, metrics, listed)
    if evaluation.study is not None:  # results: after the metrics, before the settings
        at = next((i for i, b in enumerate(doc.blocks) if isinstance(b, Heading)
                   and b.text == "Model, limits and inputs"), len(doc.blocks))
        doc.blocks[at:at] = study_blocks(evaluation.study, labels, meta, perf)
    files["metrics.json"] = metrics_json(metrics).encode()
    back = "../../../index.html" if overrides else "../index.html"  # variants sit deeper
    files["index.html"] = render_html(doc, back=back).encode()
    files["report.pdf"] = render_pdf(doc, files)
    return ReportFiles.of(files)
