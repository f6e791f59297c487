"""Metrics paths in words, for the reader of a report: ``runs.s1.bump.heave.rms`` reads
"RMS of zc (S1, input 'bump')", with the controller's label and the signal's symbol, and
its SI unit (m). Paths of another shape read as their parts in words, their unit by the
words they name (:func:`suspctl.reporting.settings.result_unit`)."""

from __future__ import annotations

from suspctl.reporting.settings import result_unit

METRICS = {"rms": "RMS", "peak": "peak", "peak_ratio": "peak / limit",
           "iso2631_weighted_rms": "ISO 2631 a_w", "iso2631_vdv": "VDV",
           "settling_time": "settling time", "mean": "mean", "std": "standard deviation"}
"""Run and pooled metrics by their keys in metrics.json."""
UNITS = {"peak_ratio": "", "iso2631_weighted_rms": "m/s²", "iso2631_vdv": "m/s^1.75",
         "settling_time": "s"}
"""Units of the run metrics not in their signal's unit (a ratio has none)."""


def _words(parts: list[str]) -> str:
    return " ".join(METRICS.get(p, p.replace("_", " ")) for p in parts)


def _signal(name: str, signals: dict) -> str:
    s = signals.get(name)
    return name.replace("_", " ") if s is None else f"{s['label']}"


def quantity_text(path: str, labels: dict[str, str], signals: dict) -> str:
    """``path`` (a metrics.json path) in words; ``labels`` the controllers' labels,
    ``signals`` metrics.json's signals (name → label, unit)."""
    parts = path.split(".")
    if parts[0] == "runs" and len(parts) >= 5:
        c, key, rest = parts[1], parts[2], parts[3:]
        where = f"input '{key}'"
        if rest[0] == "windows" and len(rest) >= 4:
            where += f", window '{rest[1]}'"
            rest = rest[2:]
        what = (f"{METRICS.get(rest[1], rest[1].replace('_', ' '))} of "
                f"{_signal(rest[0], signals)}" if len(rest) == 2 and rest[0] in signals
                else _words(rest))
        return f"{what} ({labels.get(c, c)}, {where})"
    if parts[0] == "pooled" and len(parts) == 6:
        group, c, signal, metric, stat = parts[1:]
        return (f"{METRICS.get(stat, stat)} over '{group}' of the {METRICS.get(metric, metric)} "
                f"of {_signal(signal, signals)} ({labels.get(c, c)})")
    if parts[0] == "controllers" and len(parts) >= 3:
        return f"{_words(parts[2:])} ({labels.get(parts[1], parts[1])})"
    return path


def quantity_unit(path: str, signals: dict) -> str:
    """The SI unit of the quantity at ``path`` ("" when it has none, or none is known)."""
    parts = path.split(".")
    if parts[0] in ("runs", "pooled"):
        signal, metric = parts[-3:-1] if parts[0] == "pooled" else parts[-2:]
        if signal in signals:  # a statistic over records has its metric's unit
            return UNITS.get(metric, signals[signal]["unit"])
    unit = result_unit(path)
    return "" if unit == "–" else unit
