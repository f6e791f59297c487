"""The cross-experiment report a reader starts from (reports/index.html and report.pdf):
every experiment linked with the count of its verdicts, the variants and copies, a
summary comparing the suspensions on common measures, and every published number with
its verdict and tolerance."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from suspctl.cache import Cache
from suspctl.errors import WriteFailed
from suspctl.evaluation.iso2631_comfort import scale_text
from suspctl.fingerprint import digest, stage_key
from suspctl.reporting.settings import fmt, percent
from suspctl.reporting.document import Document, Heading, Link, Paragraph, Styled, Table
from suspctl.reporting.folders import ReportFolder, book_reports, override_text
from suspctl.reporting.html import render_html
from suspctl.reporting.measures import common_measures
from suspctl.reporting.order import in_order
from suspctl.reporting.suspension_kinds import COLUMNS as KIND_COLUMNS, kinds_rows
from suspctl.reporting.verdicts import COLOURS, VERDICTS, counts, counts_text, verdict


def stationary_inputs(m: dict, experiments: dict) -> frozenset[str]:
    """The inputs of the report ``m`` (a metrics.json tree) that are stationary random
    roads, read from the experiment it was run from: ``experiments`` maps names to loaded
    experiments, taken only when its hash is the one in m's provenance (the same file and
    overrides). None are known without it: metrics.json does not record its inputs'
    kinds."""
    e = experiments.get(m["experiment"])
    if e is None or digest(e.model_dump(mode="json")) != m.get("provenance", {}).get(
            "experiment_hash"):
        return frozenset()
    return frozenset(name for name, road in e.inputs.items() if road.stationary)


def _summary_table(m: dict, stationary: frozenset[str]) -> Table | None:
    """One row per run on the experiment's nominal vehicle (the variants' are in its own
    report), the columns that have a value in some row; the comfort class only on a
    stationary random road, as in the experiment's own report."""
    measured = []
    for c, by_key in in_order(m["runs"]):
        for key, run in in_order(by_key):
            if "@" not in key:
                measured.append((m["controllers"][c]["label"], key,
                                 common_measures(run, m["signals"], key in stationary)))
    if not measured:
        return None
    columns = [label for label in _COLUMNS if any(x[label] is not None for *_, x in measured)]
    return Table(["suspension", "input"] + columns,
                 [[c, key] + [fmt(x[label]) for label in columns] for c, key, x in measured],
                 m.get("title", ""))


_COLUMNS = ["RMS z̈ (m/s²)", "ISO 2631 a_w (m/s²)", "comfort (ISO 2631-1 Annex C)",
            "stroke ratio", "tire ratio", "force ratio", "drive energy (J)"]


def _controllers(m: dict, shown: int = 6) -> str:
    """The controllers' labels, the first few of a long list and how many more."""
    labels = [c["label"] for _, c in in_order(m["controllers"])]
    more = len(labels) - shown
    return ", ".join(labels[:shown]) + (f" and {more} more" if more > 0 else "")


def _verdict_cells(rows: list[dict]) -> list:
    """The count of each verdict, coloured where not zero."""
    tally = counts(rows)
    return [Styled(str(tally[v]), COLOURS[v]) if tally[v] else "0" for v in VERDICTS]


def _href(folder: ReportFolder, reports: Path, file: str) -> str:
    return (folder.path.relative_to(reports) / file).as_posix()


def index_document(reports: Path, loaded: dict | None = None) -> Document:
    """``loaded``: name → loaded experiment, the files the reports were run from
    (for the kinds of their inputs, :func:`stationary_inputs`)."""
    reports = Path(reports)
    book, others = book_reports(reports)
    folders = [book[n] for n in sorted(book)]
    experiments = [f.metrics for f in folders]
    every_row = [r for m in experiments for r in m.get("comparisons", [])]
    doc = Document("suspctl: reproduction of Sun, Gao and Shi (2020)")
    doc.add(Paragraph("Every experiment of experiments/, run by the pipeline. Each has its own "
                      "report (HTML and PDF) with figures, certificates and metrics."))
    doc.add(Paragraph(counts_text(counts(every_row)) + ". A number is reproduced when its "
                      "relative difference is within the tolerance its experiment states "
                      "(rtol, listed with each number below); 'explained': not reproduced, "
                      "with the likely reason in its note; 'for information': not a verdict "
                      "(an entry of a gain when the optimum is not unique)."))
    doc.add(Heading("Experiments"))
    doc.add(Table(["experiment", "section", "title", "controllers", *VERDICTS, "report", ""],
                  [[m["experiment"], m.get("book_section", ""), m.get("title", ""),
                    _controllers(m),
                    *_verdict_cells(m.get("comparisons", [])),
                    Link("HTML", _href(f, reports, "index.html")),
                    Link("PDF", _href(f, reports, "report.pdf"))]
                   for f, m in zip(folders, experiments)]))
    if others:
        doc.add(Heading("Variants and copies"))
        doc.add(Paragraph("Reports below this folder that are not the book's experiment as its "
                          "file states it: runs with --set overrides and copies written "
                          "elsewhere. They are not counted above."))
        doc.add(Table(["folder", "experiment", "overrides", "report", ""],
                      [[f.path.relative_to(reports).as_posix(), f.experiment,
                        override_text(f.overrides) or "none (a copy)",
                        Link("HTML", _href(f, reports, "index.html")),
                        Link("PDF", _href(f, reports, "report.pdf"))] for f in others]))
    doc.add(Heading("Reproduction of published numbers"))
    rows = [[m["experiment"], r["quantity"], r["source"], fmt(r["published"], 6),
             fmt(r["reproduced"], 6), percent(r["rel_diff"]),
             percent(r["rtol"], "g"), Styled(verdict(r), COLOURS[verdict(r)]), r["note"]]
            for m in experiments for r in m.get("comparisons", [])]
    if rows:
        doc.add(Table(["experiment", "quantity", "source", "published", "reproduced",
                       "rel. diff", "tolerance", "verdict", "note"], rows))
    else:
        doc.add(Paragraph("No experiment here compares with a published number yet."))
    doc.add(Heading("Suspension kinds"))
    doc.add(Paragraph("Every run classed by its suspension: passive, active with an ideal "
                      "actuator, or with a saturated, delayed or sampled, faulty, "
                      "electro-hydraulic (the force the actuator dynamics (7.3) deliver) or "
                      "self-powered actuator chain. Body (heave) RMS acceleration relative "
                      "to the passive run of the same experiment and input (below 1: better "
                      "than passive), and the runs whose stroke, tire and force peak ratios "
                      "all stay below 1."))
    doc.add(Table(KIND_COLUMNS, kinds_rows(experiments)))
    doc.add(Heading("Suspensions compared"))
    doc.add(Paragraph("Common measures of every run on each experiment's nominal vehicle "
                      "(the runs on its vehicle variants are in its own report), one table "
                      "per experiment: RMS and ISO 2631-1 weighted RMS of the body (heave) "
                      "acceleration, the largest peak ratios to the stroke limit, to the "
                      "static tire load and to the actuator limit (below 1: constraint met), "
                      "and the energy the actuators put in. On a stationary random road, the "
                      "likely reaction to that a_w of ISO 2631-1 Annex C (two where its "
                      "ranges overlap; " + scale_text() + ")."))
    for m in experiments:
        table = _summary_table(m, stationary_inputs(m, loaded or {}))
        if table is not None:
            section = f" (Sect. {m['book_section']})" if m.get("book_section") else ""
            doc.add(Heading(m["experiment"] + section, 3), table)
    return doc


def write_index(reports: Path, loaded: dict | None = None, cache: Cache | None = None) -> Path:
    """reports/index.html and reports/report.pdf from the metrics.json files below;
    ``loaded`` as in :func:`index_document`. The PDF is kept in ``cache`` under the hash of
    the document (and of the code and libraries that render it), so that an index whose
    reports have not changed is not laid out again (about a second for the book's 31)."""
    doc = index_document(reports, loaded)
    key = stage_key("index", repr(doc), [])
    kept = cache.get("index", key) if cache is not None else None
    if kept is None:
        from suspctl.reporting.pdf import render_pdf  # reportlab: only to lay one out

        pdf = render_pdf(doc, {})
        if cache is not None:
            try:
                cache.put("index", key, np.frombuffer(pdf, dtype=np.uint8))
                cache.label({("index", key): f"index of {reports}"})
            except WriteFailed:
                pass  # not kept: laid out again next time, the index itself is written
    else:
        pdf = kept.tobytes()
    (reports / "report.pdf").write_bytes(pdf)
    path = reports / "index.html"
    path.write_text(render_html(doc))
    return path
