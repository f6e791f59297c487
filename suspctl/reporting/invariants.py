"""The invariant gate (``suspctl check REPORTS``, ``make check``): what every report must
satisfy whatever its numbers. Golden metrics only say that a number did not move; these
rules say that what the report claims is so. Over each report's metrics.json:

1. ``json``: the file is strict JSON (RFC 8259: no NaN or Infinity) holding an object.
2. ``lmi``: every design (the experiment's and each sweep point's) that comes with a
   guarantee (status ``optimal`` or ``certified``) and was solved as LMIs has
   ``lmi.holds``: each inequality, re-evaluated with numpy in the original coordinates at
   the solution, holds.
3. ``certificate``: for those designs, every ``stable`` and every
   ``achieved_within_gamma`` of the certificate and of the design's own checks is true:
   the loop is stable and the achieved norm is within γ, as designed and through the
   actuators that carry their own loop certificate (the delayed loop of Sect. 6.1, the
   sampled one of Sect. 6.2). The experiment's vehicle variants are not held to γ (a
   design guarantees nothing for a vehicle outside what it was designed for: the loads
   outside λ̄ of Sect. 2.2).
4. ``cross-check``: every two-way norm computation under ``controllers`` agrees: its
   ``rel_diff`` is at most CROSS_CHECK_CEILING for a norm found at a peak (SLICOT, or a
   Padé or a uniform grid, against a refined sweep) and QUADRATURE_CEILING for an integral
   (a Gramian against a frequency quadrature, which truncates and discretises).
5. ``published``: every published-vs-reproduced row is what it says (rel_diff is
   |reproduced − published| / |published|; the status is "for information", a row the
   experiment marks as no verdict, or else "reproduced" exactly when that is at most the
   row's rtol) and is either reproduced or carries a non-empty note saying why not.

A violation is one line naming the report, the rule, the metrics path and the numbers.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from suspctl import tree
from suspctl.config.loader import read_text
from suspctl.errors import ExperimentError

CROSS_CHECK_CEILING = 1e-6
QUADRATURE_CEILING = 1e-3
GUARANTEED = ("optimal", "certified")
MAX_BYTES = 64 * 2**20


@dataclass(frozen=True)
class Violation:
    report: str
    rule: str
    path: str
    detail: str

    def __str__(self) -> str:
        return f"{self.report}: {self.rule}: {self.path}: {self.detail}"


def _strict_json(text: str) -> Any:
    def refuse(constant: str):
        raise ValueError(f"{constant} is not JSON")

    return json.loads(text, parse_constant=refuse)


def report_files(path: Path) -> list[Path]:
    """The metrics.json of a report folder, of each report folder in a folder, or a file."""
    path = Path(path)
    if path.is_file():
        return [path]
    if (path / "metrics.json").is_file():
        return [path / "metrics.json"]
    found = sorted(path.glob("*/metrics.json"))
    if not found:
        raise ExperimentError("no report here (no metrics.json, nor */metrics.json)",
                              file=str(path))
    return found


def guarantee_flags(controller: dict, variants: set[str]) -> list[tuple[str, Any]]:
    """(path, value) of what a guaranteed design's checks must find true: ``lmi.holds`` of
    a design solved as LMIs, and every ``stable`` and ``achieved_within_gamma`` outside the
    experiment's ``variants``."""
    flags = [("lmi.holds", controller["lmi"].get("holds"))] if "lmi" in controller else []
    for path, value in tree.leaves(controller):
        parts = path.split(".")
        if parts[-1] in ("stable", "achieved_within_gamma") and not variants & set(parts):
            flags.append((path, value))
    return flags


def _certificate_flags(where: str, controller: dict, variants: set[str]) -> list[Violation]:
    out = []
    for path, value in guarantee_flags(controller, variants):
        if value is True:
            continue
        if path == "lmi.holds":
            bad = {k: v for k, v in (controller["lmi"].get("margins") or {}).items()
                   if v >= 0}
            out.append(Violation("", "lmi", f"{where}.{path}",
                                 f"is {value!r} (λmax ≥ 0: {bad})"))
        else:
            out.append(Violation("", "certificate", f"{where}.{path}", f"is {value!r}"))
    return out


def _cross_checks(where: str, controller: dict) -> list[Violation]:
    out = []
    for path, value in tree.leaves(controller):
        if not path.endswith("rel_diff"):
            continue
        parent = path.rpartition(".")[0]
        siblings = tree.get(controller, parent) if parent else controller
        ceiling = QUADRATURE_CEILING if "gramian" in siblings else CROSS_CHECK_CEILING
        if not (isinstance(value, (int, float)) and value <= ceiling):
            out.append(Violation("", "cross-check", f"{where}.{path}",
                                 f"{value!r} above the ceiling {ceiling:g}"))
    return out


def _published(rows: list) -> list[Violation]:
    out = []
    for i, row in enumerate(rows):
        where = f"comparisons.{i} ({row.get('quantity')})"
        published, reproduced = row.get("published"), row.get("reproduced")
        rel, rtol, status = row.get("rel_diff"), row.get("rtol"), row.get("status")
        expected = (abs(reproduced - published) / abs(published) if published
                    else abs(reproduced))
        if not math.isclose(rel, expected, rel_tol=1e-9, abs_tol=1e-15):
            out.append(Violation("", "published", where,
                                 f"rel_diff {rel!r} is not |reproduced − published| / "
                                 f"|published| = {expected!r}"))
        if status != "for information" and (status == "reproduced") != (rel <= rtol):
            out.append(Violation("", "published", where,
                                 f"status {status!r} with rel_diff {rel:.4g} and rtol {rtol:g}"))
        if status != "reproduced" and not str(row.get("note", "")).strip():
            out.append(Violation("", "published", where,
                                 f"not reproduced (published {published:.6g}, reproduced "
                                 f"{reproduced:.6g}, {100 * rel:.3g} % against rtol "
                                 f"{100 * rtol:g} %) and no note says why"))
    return out


def designs(metrics: dict) -> list[tuple[str, dict]]:
    """(metrics path, controller entry) of every design of a metrics tree: the
    experiment's and each sweep point's."""
    out = [(f"controllers.{n}", c) for n, c in metrics.get("controllers", {}).items()]
    for p, point in (metrics.get("sweep") or {}).get("points", {}).items():
        out += [(f"sweep.points.{p}.controllers.{n}", c)
                for n, c in point["controllers"].items()]
    return out


def variants_of(controllers) -> set[str]:
    """The vehicle variants the controllers' certificates were evaluated on."""
    return {v for c in controllers for v in (c.get("certificate", {}).get("variants") or {})}


def check_metrics(metrics: dict) -> list[Violation]:
    """Rules 2–5 on one metrics tree (rule 1 is :func:`check_file`'s)."""
    found = designs(metrics)
    variants = variants_of(c for _, c in found)
    out = []
    for where, c in found:
        if c.get("status") in GUARANTEED:
            out += _certificate_flags(where, c, variants)
        out += _cross_checks(where, c)
    out += _published(metrics.get("comparisons", []))
    return out


def check_file(path: Path) -> list[Violation]:
    """Every rule on one report's metrics.json, each violation naming the report."""
    report = path.parent.name
    try:
        metrics = _strict_json(read_text(path, MAX_BYTES))
    except (ValueError, RecursionError) as e:  # JSONDecodeError is a ValueError
        return [Violation(report, "json", str(path), str(e) or "nested too deeply")]
    except ExperimentError as e:
        return [Violation(report, "json", str(path), e.reason)]
    if not isinstance(metrics, dict):
        return [Violation(report, "json", str(path), "does not hold a JSON object")]
    try:
        found = check_metrics(metrics)
    except (KeyError, TypeError, AttributeError) as e:
        return [Violation(report, "json", str(path), f"not a suspctl metrics file ({e!r})")]
    return [Violation(report, v.rule, v.path, v.detail) for v in found]
