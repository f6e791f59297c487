"""Two experiments side by side (``suspctl compare A B``): what differs in their inputs,
and every metric that differs, with B's relative difference from A. A and B are two
experiment files (their inputs as written, with their ``--set`` overrides applied; their
metrics from the cache or computed) or two reports (report folders or metrics.json files:
their inputs as a report records them, the experiment's name and model parameters and the
overrides of a variant). An experiment's inputs are compared as validated: a preset's
parameters and the defaults filled in, so a changed default or preset shows too."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from suspctl.config.loader import load_experiment
from suspctl.errors import ExperimentError
from suspctl.pipeline import api
from suspctl.reporting.diff import Difference, diff, flatten, load_side

RECORDED_INPUTS = ("experiment", "title", "book_section", "model_parameters", "overrides")
"""What a report's metrics.json records of the experiment it ran."""


@dataclass(frozen=True)
class Comparison:
    inputs: list[Difference]
    metrics: list[Difference]
    compared: int
    """How many quantities the metrics comparison looked at."""


def _is_experiment(path: Path) -> bool:
    return path.suffix in (".yaml", ".yml")


def _report(path: Path) -> dict:
    side = load_side(path)
    if side.collection:
        raise ExperimentError("is a folder of reports: compare two reports (or experiment "
                              "files); suspctl diff compares folders of reports",
                              file=str(path))
    return side.metrics


def compare(a: str | Path, b: str | Path, *, rtol: float = 0.0, cache_dir=None,
            overrides_a=None, overrides_b=None, notify=None, progress=None) -> Comparison:
    """The inputs and the metrics of A and B that differ (metrics whose relative difference
    is at most ``rtol`` count as equal)."""
    a, b = Path(a), Path(b)
    if _is_experiment(a) != _is_experiment(b):
        raise ExperimentError("compare two experiment files, or two reports, not one of each",
                              file=str(b if _is_experiment(a) else a))
    if _is_experiment(a):
        inputs = [load_experiment(p, o).model_dump(mode="json")
                  for p, o in ((a, overrides_a), (b, overrides_b))]
        metrics = [api.evaluate(p, cache_dir=cache_dir, overrides=o, notify=notify,
                                progress=progress).metrics()
                   for p, o in ((a, overrides_a), (b, overrides_b))]
    else:
        metrics = [_report(a), _report(b)]
        inputs = [{k: m.get(k) for k in RECORDED_INPUTS if k in m} for m in metrics]
        metrics = [{k: v for k, v in m.items() if k not in RECORDED_INPUTS} for m in metrics]
    compared = len(set(flatten(metrics[0])) | set(flatten(metrics[1])))
    return Comparison(diff(*inputs, rtol=0.0, atol=0.0), diff(*metrics, rtol=rtol, atol=0.0),
                      compared)
