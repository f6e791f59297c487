"""Compare metrics: two metrics.json files, two report folders, or two folders of report
folders (reports/ against reports/golden/) — every leaf by path, numbers within relative
and absolute tolerances that may be set per quantity; provenance is not compared."""

from __future__ import annotations

import json
import math
from fnmatch import fnmatchcase as fnmatch
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from suspctl import tree
from suspctl.errors import ExperimentError

IGNORED = ("provenance",)


@dataclass(frozen=True)
class Difference:
    path: str
    a: Any
    b: Any

    def __str__(self) -> str:
        return f"{self.path}: {self.a!r} → {self.b!r}"


def load_metrics(path: str | Path) -> dict:
    """One metrics tree; a folder of report folders gives {experiment: metrics}."""
    path = Path(path)
    if path.is_dir() and not (path / "metrics.json").exists():
        found = sorted(path.glob("*/metrics.json"))
        if found:
            return {f.parent.name: load_metrics(f) for f in found}
    if path.is_dir():
        path = path / "metrics.json"
    try:
        return json.loads(path.read_text())
    except OSError as e:
        raise ExperimentError(f"cannot read: {e.strerror}", file=str(path)) from None
    except json.JSONDecodeError as e:
        raise ExperimentError(f"not valid JSON: {e.msg} (line {e.lineno})", file=str(path)) from None


def flatten(metrics: Any) -> dict[str, Any]:
    """Every leaf by its dotted path, provenance left out."""
    return dict(tree.leaves(metrics, skip=lambda key: key in IGNORED))


def _close(a: Any, b: Any, rtol: float, atol: float) -> bool:
    numeric = (int, float)
    if isinstance(a, bool) or isinstance(b, bool) or not (isinstance(a, numeric) and isinstance(b, numeric)):
        return a == b
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return math.isclose(a, b, rel_tol=rtol, abs_tol=atol)


def diff(a: dict, b: dict, rtol: float = 1e-6, atol: float = 1e-12,
         tolerances: dict[str, tuple[float, float]] | None = None) -> list[Difference]:
    """Quantities that differ. ``tolerances`` maps a path pattern (fnmatch, e.g.
    ``*.iso2631_vdv``) to (rtol, atol) for it; the last matching pattern wins."""
    fa, fb = flatten(a), flatten(b)
    out = []
    for path in sorted(set(fa) | set(fb)):
        r, t = rtol, atol
        for pattern, (pr, pa) in (tolerances or {}).items():
            if fnmatch(path, pattern):
                r, t = pr, pa
        if math.isinf(r):  # ignored: a measurement of the machine, not a result
            continue
        if path not in fa or path not in fb:
            out.append(Difference(path, fa.get(path, "(absent)"), fb.get(path, "(absent)")))
        elif not _close(fa[path], fb[path], r, t):
            out.append(Difference(path, fa[path], fb[path]))
    return out


def load_tolerances(path: str | Path) -> dict[str, tuple[float, float]]:
    """A YAML mapping ``pattern: {rtol: …, atol: …}`` (see reports/golden/tolerances.yaml)."""
    import yaml

    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as e:
        raise ExperimentError(f"cannot read tolerances: {e}", file=str(path)) from None
    out = {}
    for pattern, tol in data.items():
        if tol == "ignore":
            out[str(pattern)] = (math.inf, math.inf)
            continue
        if not isinstance(tol, dict) or set(tol) - {"rtol", "atol"}:
            raise ExperimentError("each entry needs rtol and/or atol, or is 'ignore'",
                                  file=str(path), key=str(pattern))
        out[str(pattern)] = (float(tol.get("rtol", 0.0)), float(tol.get("atol", 0.0)))
    return out


def write_golden(reports: Path, golden: Path,
                 tolerances: dict[str, tuple[float, float]] | None = None) -> list[Path]:
    """Copy every reports/<name>/metrics.json, less its provenance and the quantities the
    tolerances ignore (solver timings), to golden/<name>/."""
    ignored = [p for p, (r, _) in (tolerances or {}).items() if math.isinf(r)]
    written = []
    for metrics_file in sorted(Path(reports).glob("*/metrics.json")):
        if metrics_file.parent.resolve() == Path(golden).resolve():
            continue
        m = tree.prune(json.loads(metrics_file.read_text()),
                       lambda path: any(fnmatch(path, p) for p in ignored))
        m.pop("provenance", None)
        target = Path(golden) / metrics_file.parent.name / "metrics.json"
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(m, indent=2, sort_keys=True) + "\n")
        written.append(target)
    return written
