"""The study stage: a sweep's points (each the evaluation of its own experiment) and the
Monte Carlo batches gathered into tidy tables (CSV: one row per point and controller, one
per sample), their summaries for metrics.json (min, max, quantiles; the fractions of
samples stable and within each limit) and the samples' curves for the figures."""

from __future__ import annotations

import csv
import io
from numbers import Real

import numpy as np

from suspctl import tree
from suspctl.artifacts.evaluation import Evaluation
from suspctl.artifacts.study import SampleBatch, Study, achieved

QUANTILES = {"q05": 0.05, "q25": 0.25, "median": 0.5, "q75": 0.75, "q95": 0.95}


def spread(values: list) -> dict:
    """min, max and the QUANTILES of the numbers among ``values`` (None skipped), and how
    many there were."""
    x = np.array([v for v in values if v is not None], dtype=float)
    if x.size == 0:
        return {"count": 0}
    return {"count": int(x.size), "min": float(x.min()), "max": float(x.max()),
            **{k: float(np.quantile(x, q)) for k, q in QUANTILES.items()}}


def numbers(node, prefix: str) -> dict[str, float]:
    """The numeric leaves (not booleans) of a metrics tree, by dotted path."""
    return {path: float(v) for path, v in tree.leaves(node, prefix, into_lists=False)
            if isinstance(v, Real) and not isinstance(v, bool)}


def csv_text(rows: list[dict]) -> str:
    """Rows as CSV, the columns in order of first appearance; missing cells empty."""
    columns: dict[str, None] = {}
    for row in rows:
        columns.update(dict.fromkeys(row))
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(columns), lineterminator="\n")
    writer.writeheader()
    writer.writerows({k: ("" if v is None else v) for k, v in row.items()} for row in rows)
    return out.getvalue()


def _point(evaluation: Evaluation, values: dict) -> dict:
    """A point's part of metrics.json, laid out as an experiment's: the swept values, every
    controller's design and certificate (as under ``controllers``) and its runs' metrics."""
    m = evaluation.metrics()
    return {"values": values, "controllers": m["controllers"],
            "runs": {c: m["runs"].get(c, {}) for c in m["controllers"]}}


def _sweep(spec, points: dict[str, Evaluation]) -> tuple[dict, list[dict]]:
    by_name = {p.name: p for p in spec.points()}
    tree_points, rows = {}, []
    for name, evaluation in points.items():
        point = tree_points[name] = _point(evaluation, by_name[name].values)
        for c, r in point["controllers"].items():
            rows.append({"point": name, **by_name[name].values, "controller": c,
                         "status": r["status"], "gamma": r["gamma"],
                         "achieved": achieved(r),
                         "stable": r["certificate"].get("stable"),
                         **numbers(point["runs"][c], ""),
                         **numbers(r["certificate"], "certificate")})
    summary: dict[str, dict] = {}
    for c in dict.fromkeys(row["controller"] for row in rows):
        mine = [row for row in rows if row["controller"] == c]
        columns = dict.fromkeys(k for row in mine for k in row
                                if k not in ("point", "controller", "status", "stable")
                                and not k.startswith("certificate.")
                                and k not in by_name[mine[0]["point"]].values)
        summary[c] = {k: spread([row.get(k) for row in mine]) for k in columns}
    parameters = [{"name": p.name, "key": p.key, "label": p.label or p.name, "unit": p.unit,
                   "values": p.taken()} for p in spec.parameters]
    return {"grid": spec.grid, "parameters": parameters, "points": tree_points,
            "summary": summary}, rows


def _joined(batches: list[SampleBatch]) -> SampleBatch:
    first = batches[0]
    joined = {f: sum((getattr(b, f) for b in batches), [])
              for f in ("parameters", "max_real_part", "diverged", "metrics")}
    sigma = None if first.sigma is None else np.concatenate([b.sigma for b in batches])
    return SampleBatch(**joined, engine=first.engine, f_hz=first.f_hz, sigma=sigma)


def _monte_carlo(spec, batches: dict[str, dict[str, list[SampleBatch | None]]]):
    samples: dict[str, dict[str, SampleBatch]] = {}
    results: dict[str, dict] = {}
    rows = []
    for c, by_input in batches.items():
        for r, parts in by_input.items():
            if any(b is None for b in parts):
                continue
            s = samples.setdefault(c, {})[r] = _joined(parts)
            n = len(s.parameters)
            ok = [not d for d in s.diverged]
            limited = sorted({sig for m in s.metrics for sig, v in m.items()
                              if "peak_ratio" in v})
            per_sample = [numbers(m, "") for m in s.metrics]
            columns = dict.fromkeys(k for m in per_sample for k in m)
            results.setdefault(c, {})[r] = {
                "samples": n, "engine": s.engine, "diverged": n - sum(ok),
                "stable_fraction": (None if s.max_real_part[0] is None else
                                    float(np.mean([p < 0 for p in s.max_real_part]))),
                "within_limits": {sig: float(np.mean([
                    ok[i] and s.metrics[i][sig]["peak_ratio"] <= 1 for i in range(n)]))
                    for sig in limited},
                "metrics": {k: spread([m.get(k) for m in per_sample]) for k in columns},
                **({"peak_gain": spread(list(s.sigma.max(axis=1)))} if s.sigma is not None
                   else {}),
            }
            for i in range(n):
                rows.append({"controller": c, "input": r, "sample": i, **s.parameters[i],
                             "max_real_part": s.max_real_part[i], "diverged": s.diverged[i],
                             **per_sample[i]})
    summary = {"samples": spec.samples, "seed": spec.seed,
               "parameters": {k: d.model_dump() for k, d in spec.parameters.items()},
               "controllers": results}
    return summary, samples, rows


def study(sweep, monte_carlo, points: dict[str, Evaluation],
          batches: dict[str, dict[str, list[SampleBatch | None]]]) -> Study:
    """``sweep``/``monte_carlo`` the experiment's specs (or None), ``points`` the sweep
    points' evaluations by point name, ``batches`` controller → input → its batches."""
    out: dict = {"tables": {}}
    if sweep is not None:
        out["sweep"], rows = _sweep(sweep, points)
        out["tables"]["sweep.csv"] = csv_text(rows)
    if monte_carlo is not None:
        out["monte_carlo"], out["samples"], rows = _monte_carlo(monte_carlo, batches)
        out["tables"]["monte_carlo.csv"] = csv_text(rows)
    return Study(**out)
