"""What an experiment's report says, as a :class:`Document`. It leads with what a reader
came for — the overrides it was run with, the purpose, the published-vs-reproduced table
with its verdicts, the claims, the figures and the metrics — then the model, limits and
inputs with their units and the designs; long certificate detail (LMI blocks, searches,
the loops of actuators, per-run accounts) and the provenance close it as an appendix."""

from __future__ import annotations

import re

from suspctl.actuators.capabilities import LoopCertificate, LoopMetrics
from suspctl.evaluation.iso2631_comfort import scale_text
from suspctl.reporting.document import Bullets, Document, Figure, Heading, Paragraph, Styled, Table
from suspctl.reporting.folders import override_text
from suspctl.reporting.lmi_blocks import block_name
from suspctl.reporting.measures import common_measures
from suspctl.reporting.order import in_order
from suspctl.reporting.provenance import LABELS
from suspctl.reporting.quantities import quantity_text, quantity_unit
from suspctl.reporting.settings import fmt, percent, result_rows, section_rows
from suspctl.reporting.verdicts import COLOURS, counts, counts_text, verdict
from suspctl.vehicles.spec import parameters

_SENTENCE_END = re.compile(r"(?<=[.;])\s+(?=[A-Z(])")
_ABBREVIATIONS = ("Sect.", "Sects.", "Fig.", "Figs.", "Eq.", "Eqs.", "e.g.", "i.e.", "cf.",
                  "vs.", "Ch.", "Chs.", "p.", "pp.", "al.", "No.", "Ref.")
_LONG = 400
"""A description longer than this (characters) is shown as a list of its sentences."""


def description_blocks(text: str) -> list:
    """A short description as one paragraph; a long one as its first sentence and then
    its other sentences (the scenario's decisions, each with its reason) as a list."""
    text = " ".join(text.split())
    if len(text) <= _LONG:
        return [Paragraph(text)]
    sentences: list[str] = []
    for piece in _SENTENCE_END.split(text):
        if sentences and sentences[-1].endswith(_ABBREVIATIONS):
            sentences[-1] += " " + piece
        else:
            sentences.append(piece)
    return [Paragraph(sentences[0])] + ([Bullets(sentences[1:])] if sentences[1:] else [])


def _settings_table(rows: list[list[str]], caption: str) -> Table:
    return Table(["setting", "value", "unit"], rows, caption)


def _vehicle_table(experiment, metrics: dict) -> Table:
    """The resolved model parameters with what each is and its unit."""
    values = metrics["model_parameters"]
    rows = [[p.name, p.metadata["parameter"], fmt(values[p.name]), p.metadata["unit"]]
            for p in parameters(experiment.vehicle.vehicle) if p.name in values]
    rows += [[k, "", v, u] for k, v, u in section_rows(experiment.vehicle,
                                                         skip=("model", "preset", "params"))]
    preset = f", preset {experiment.vehicle.preset}" if experiment.vehicle.preset else ""
    return Table(["parameter", "meaning", "value", "unit"], rows,
                 f"Vehicle: {experiment.vehicle.model}{preset} (resolved parameters)")


def _inputs_table(experiment) -> Table:
    rows = []
    for name, spec in experiment.inputs.items():
        for i, (k, v, u) in enumerate(section_rows(spec, skip=("type",))):
            rows.append([name if i == 0 else "", spec.type if i == 0 else "", k, v, u])
    return Table(["input", "type", "setting", "value", "unit"], rows, "Road inputs")


def _details(experiment, evaluation, labels: dict[str, str]) -> list[Table]:
    """Tables of what actuators add (each declares it by a capability): loop certificates
    (the sampled, the delayed loop), loop metrics (the self-powered criterion) and per-run
    accounts (peak forces, time limited, energy)."""
    tables = []
    for name, result in evaluation.controllers.items():
        for a in experiment.controllers[name].actuator:
            if isinstance(a, LoopCertificate) and a.type in result.certificate.loops:
                loop = {k: v for k, v in result.certificate.loops[a.type].items()
                        if not isinstance(v, list)}
                tables.append(Table(["quantity", "value", "unit"], result_rows(loop),
                                    f"{labels[name]}: {a.certificate_title}"))
            if isinstance(a, LoopMetrics) and a.type in result.loop_metrics:
                tables.append(Table(["quantity", "value", "unit"],
                                    result_rows(result.loop_metrics[a.type]),
                                    f"{labels[name]}: {a.metrics_title}"))
    for name, by_key in evaluation.runs.items():
        for key, run in by_key.items():
            extra = {k: v for k, v in run.items() if k not in evaluation.signals
                     and k not in ("windows", "traces", "step_check") and isinstance(v, dict)}
            if extra:
                tables.append(Table(["quantity", "value", "unit"], result_rows(extra),
                                    f"{labels[name]}, input '{key}'"))
    return tables


def _step_check_table(evaluation, labels: dict[str, str]) -> list[Table]:
    """The half-step check (simulation.step_check) of every run that had one, one row a
    run: the signal whose RMS moved most when dt was halved, and by how much (per cent)."""
    rows = [[labels[name], key, _signal_words(evaluation.signals[run["step_check"]["signal"]]),
             fmt(100 * run["step_check"]["change"])]
            for name, by_key in evaluation.runs.items() for key, run in by_key.items()
            if "step_check" in run]
    if not rows:
        return []
    return [Table(["controller", "input", "signal whose RMS moved most",
                   "its change when dt is halved (%)"], rows,
                  "Half-step check: each run simulated again with half the step")]


def _signal_words(signal) -> str:
    """A signal for a table: its kind in words and its symbol, "tire load, kt3(y3−yo3)"."""
    return f"{signal.kind.replace('_', ' ')}, {signal.label}"


def _spread(s: dict) -> str:
    """"mean ± std (min–max)" of a pooled metric."""
    return f"{fmt(s['mean'])} ± {fmt(s['std'])} ({fmt(s['min'])}–{fmt(s['max'])})"


def _check_text(check, labels: dict[str, str], signals: dict) -> str:
    """"RMS of z̈s (A, input 'bump') = 0.12 m/s² ≤ 1.1 × 0.11 m/s², RMS of z̈s (B, input
    'bump')": a check with its numbers and units, its quantities in words."""
    said = lambda path: quantity_text(path, labels, signals)  # noqa: E731
    valued = lambda value, path: " ".join(  # noqa: E731
        x for x in (fmt(value), quantity_unit(path, signals)) if x)
    right = (valued(check.right_value, check.right) + f", {said(check.right)}" if check.right
             else fmt(check.right_value))
    scale = "" if check.scale == 1 else f"{fmt(check.scale)} × "
    ops = {"<": "<", "<=": "≤", ">": ">", ">=": "≥"}
    return (f"{said(check.left)} = {valued(check.left_value, check.left)} {ops[check.op]} "
            f"{scale}{right}" + ("" if check.holds else " (fails)"))


def _gain_rows(evaluation, labels: dict[str, str]) -> list[list[str]]:
    """Each controller's gain K (its first row), or its law's structure; a table of its
    own, as a half car's gain of 16 entries does not fit a column of the designs'."""
    rows = []
    for name, c in evaluation.controllers.items():
        gain = c.gain
        if gain is not None:
            rows.append([labels[name], "[" + ", ".join(
                fmt(g, 5) for g in (gain[0] if hasattr(gain[0], "__len__") else gain)) + "]"])
        elif c.structure is not None:
            rows.append([labels[name], c.structure])
    return rows


def _design_rows(evaluation, labels: dict[str, str]) -> list[list[str]]:
    rows = []
    for name, c in evaluation.controllers.items():
        cert = c.certificate
        rows.append([
            labels[name], c.type, c.status.value.replace("_", " "), fmt(c.gamma),
            fmt(cert.stable), fmt(cert.max_real_part),
            fmt((cert.hinf or {}).get("slicot")), fmt((cert.hinf or {}).get("rel_diff"), 2),
            fmt((cert.band_hinf or {}).get("sweep")), fmt((cert.h2 or {}).get("gramian")),
            fmt(cert.achieved_within_gamma) + (f" ({cert.gamma_norm})"
                                               if cert.gamma_norm else ""),
        ])
    return rows


def _comparisons(metrics: dict) -> list:
    """The published-vs-reproduced table and its verdict count, or a sentence."""
    rows = metrics.get("comparisons", [])
    if not rows:
        return [Paragraph("The book publishes no number for this experiment.")]
    return [Table(["quantity", "source", "published", "reproduced", "rel. diff", "tolerance",
                   "verdict", "note"],
                  [[r["quantity"], r["source"], fmt(r["published"], 6), fmt(r["reproduced"], 6),
                    percent(r["rel_diff"]), percent(r["rtol"], "g"),
                    Styled(verdict(r), COLOURS[verdict(r)]), r["note"]] for r in rows],
                  counts_text(counts(rows)))]


def _metrics_tables(experiment, evaluation, metrics: dict, labels: dict[str, str]) -> list:
    tables = []
    signals = metrics["signals"]
    keys = list(dict.fromkeys(k for by_key in evaluation.runs.values() for k in by_key))
    for key in keys:
        stationary = experiment.inputs[key.split("@")[0]].stationary
        table = {c: common_measures(by_key[key], signals, stationary)
                 for c, by_key in evaluation.runs.items() if key in by_key}
        cols = [label for label in next(iter(table.values()))
                if any(m[label] is not None for m in table.values())]
        tables.append(Table(["controller"] + cols,
                            [[labels[c]] + [fmt(m[label]) for label in cols]
                             for c, m in table.items()], f"Input '{key}'"))
        for window, (t0, t1) in experiment.evaluation.windows.items():
            table = {c: common_measures(by_key[key]["windows"][window], signals, stationary)
                     for c, by_key in evaluation.runs.items()
                     if window in by_key.get(key, {}).get("windows", {})}
            if table:
                tables.append(Table(["controller"] + cols,
                                    [[labels[c]] + [fmt(m[label]) for label in cols]
                                     for c, m in table.items()],
                                    f"Input '{key}', window '{window}' ({t0:g}–{t1:g} s)"))
    return tables


def _pooled_tables(experiment, evaluation, metrics: dict, labels: dict[str, str]) -> list:
    """Each displacement's RMS over a group of inputs (records of one random road with
    different seeds): mean ± standard deviation and the range."""
    signals = metrics["signals"]
    shown = [n for n, s in signals.items() if s["kind"] == "displacement"]
    return [Table(["controller"] + [f"RMS {signals[n]['label']} ({signals[n]['unit']}): "
                                    "mean ± std (min–max)" for n in shown],
                  [[labels[c]] + [_spread(m[n]["rms"]) if "rms" in m.get(n, {}) else "—"
                                  for n in shown]
                   for c, m in by_controller.items()],
                  f"Over the inputs {', '.join(experiment.evaluation.pooled[group])} "
                  f"({len(experiment.evaluation.pooled[group])} records)")
            for group, by_controller in evaluation.pooled.items()]


def _lmi_tables(evaluation, labels: dict[str, str], units: dict[str, str]) -> list[Table]:
    """Each LMI design's solve, and every block of its inequalities re-evaluated, the blocks
    in natural order of their keys (a cached design's come back sorted, a fresh one's as
    the LMIs list them: the report must not depend on which), named in words
    (:func:`block_name`, the vehicle parameters' ``units``)."""
    solved = {n: c for n, c in evaluation.controllers.items() if c.lmi is not None}
    if not solved:
        return []
    out = [Table(["controller", "solver", "solver note", "all LMIs hold"],
                 [[labels[n], c.lmi.solver, c.lmi.message or "—", fmt(c.lmi.holds)]
                  for n, c in solved.items()],
                 "LMI solves: every inequality re-evaluated with numpy at the solution")]
    blocks = [[labels[n], block_name(block, units), f"{margin:.3g}",
               "yes" if margin < 0 else "no"]
              for n, c in solved.items() for block, margin in in_order(c.lmi.margins or {})]
    if blocks:
        out.append(Table(["controller", "LMI block", "λmax (original coordinates)", "holds (λmax < 0)"],
                         blocks, "The largest eigenvalue of each LMI block: below 0, it holds"))
    return out


def experiment_document(experiment, evaluation, metrics: dict,
                        figures: list[tuple[str, str]]) -> Document:
    """``metrics``: the report's metrics.json tree; ``figures``: (path, caption) each."""
    e = experiment
    labels = {c: spec.label for c, spec in e.controllers.items()}
    doc = Document(e.title)
    doc.add(Paragraph(f"Experiment {e.name}"
                      + (f" — book section {e.book_section}" if e.book_section else "")))
    if metrics.get("overrides"):
        doc.add(Paragraph("A variant: run with --set " + override_text(metrics["overrides"])
                          + ". The description below is the experiment file's; the tables "
                          "show the values this run used."))
    if e.description:
        doc.add(*description_blocks(e.description))

    doc.add(Heading("Published vs reproduced"))
    doc.add(*_comparisons(metrics))
    if evaluation.claims:
        doc.add(Heading("Claims of the text, checked"))
        held = sum(c.holds for c in evaluation.claims)
        doc.add(Paragraph(f"{held} of {len(evaluation.claims)} statements of the text hold in "
                          "these runs."))
        doc.add(Table(["statement", "source", "measured", "holds", "note"],
                      [[c.statement, c.source,
                        "; ".join(_check_text(k, labels, metrics["signals"]) for k in c.checks),
                        Styled(fmt(c.holds), COLOURS["reproduced" if c.holds
                                                     else "not reproduced"]), c.note]
                       for c in evaluation.claims]))

    doc.add(Heading("Figures"))
    for path, caption in figures:
        doc.add(Figure(path, caption))

    doc.add(Heading("Metrics"))
    doc.add(Paragraph("Ratios are the worst corner's peak ratio to its limit (stroke limit, "
                      "static tire load or deflection, actuator limit); below 1: met. On a "
                      "stationary random road, the comfort column gives the likely reaction "
                      f"to the body's a_w by ISO 2631-1 Annex C ({scale_text()}; both "
                      "reactions where its ranges overlap), taking the vertical a_w as the "
                      "overall vibration total value; a bump's a_w depends on how long the "
                      "record runs on after it, so it has none."))
    doc.add(*_metrics_tables(e, evaluation, metrics, labels))
    doc.add(*_pooled_tables(experiment, evaluation, metrics, labels))
    if evaluation.derived:
        doc.add(Heading("Derived quantities"))
        doc.add(Table(["name", "value", "numerator", "denominator", "formed as", "note"],
                      [[n, fmt(d.value, 6), fmt(d.numerator, 6), fmt(d.denominator, 6),
                        d.of, d.note] for n, d in evaluation.derived.items()]))

    doc.add(Heading("Model, limits and inputs"))
    doc.add(_vehicle_table(e, metrics))
    doc.add(_settings_table(section_rows(e.limits), "Limits (unset: the default or "
                                                    "unconstrained)"))
    doc.add(_inputs_table(e))
    doc.add(_settings_table(section_rows(e.simulation), "Simulation"))

    doc.add(Heading("Controllers and certificates"))
    doc.add(Paragraph("Each design is checked a posteriori, independently of how it was "
                      "obtained: closed-loop poles, the entire-frequency H∞ norm of the road "
                      "disturbance to the body acceleration (SLICOT AB13DD, cross-checked by "
                      "a refined frequency sweep; 'rel. diff' is their relative difference), "
                      "the band-limited norm over the evaluation band, and the H2 norm from "
                      "the Gramian. The LMI blocks and searches are in the appendix."))
    doc.add(Table(["controller", "type", "status", "γ guaranteed", "stable",
                   "max Re(pole) (1/s)", "‖T‖∞", "rel. diff", "band ‖T‖∞", "‖T‖2",
                   "achieved ≤ γ (norm γ bounds)"],
                  _design_rows(evaluation, labels), "Designs"))
    gains = _gain_rows(evaluation, labels)
    if gains:
        doc.add(Table(["controller", "gain K (u = Kx, first row) or law"], gains, "Gains"))
    doc.add(Table(["controller", "signal", "max peak ratio over inputs (–)"],
                  [[labels[n], _signal_words(evaluation.signals[s]), fmt(r)]
                   for n, c in evaluation.controllers.items()
                   for s, r in (c.certificate.simulated_peak_ratios or {}).items()],
                  "Constraint ratios seen in simulation (below 1: constraint met)"))

    units = {p.name: p.metadata["unit"] for p in parameters(e.vehicle.vehicle)}
    appendix = _lmi_tables(evaluation, labels, units) + [
        Table(t.header, [[fmt(x) for x in row] for row in t.rows], f"{labels[n]}: {t.caption}")
        for n, c in evaluation.controllers.items() for t in c.tables]
    details = _details(e, evaluation, labels)
    if details:
        appendix += [Heading("Actuators in the loop", 3), *details]
    step_checks = _step_check_table(evaluation, labels)
    if step_checks:
        appendix += [Heading("Half-step check", 3), *step_checks]
    if appendix:  # a passive car has no certificate detail: no empty appendix
        doc.add(Heading("Appendix: certificate detail"), *appendix)

    doc.add(Heading("Provenance"))
    prov = metrics["provenance"]
    doc.add(Table(["item", "value"], [[LABELS.get(k, k), fmt(v)] for k, v in prov.items()
                                      if k != "packages"]
                  + [[f"{k} version", v] for k, v in prov["packages"].items()]))
    times = [[labels[n], f"{c.lmi.solve_time:.3g}"] for n, c in evaluation.controllers.items()
             if c.lmi is not None]
    if times:
        doc.add(Table(["controller", "LMI solve time (s)"], times,
                      "Solver wall-clock times on the machine that ran the design (a "
                      "measurement, not a result: not in metrics.json)"))
    return doc
