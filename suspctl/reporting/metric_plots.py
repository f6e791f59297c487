"""Metric plots (``report.plots``, :class:`suspctl.config.schema.MetricPlot`): the values
a figure draws, read from metrics.json by the dotted paths of ``published:`` entries
(:mod:`suspctl.tree`), and the caption: the spec's own words, the book's markers and
what is not drawn. A path that does not resolve is an :class:`ExperimentError` naming the plot's key;
a value that is None (an infeasible design's γ) is skipped, and so is a controller (or a
key whose paths read a sweep point's design) whose design is infeasible and lacks the path
(its checks were never run)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from numbers import Real

import numpy as np

from suspctl.config.schema import MetricPlot, PlotSeries, PublishedValue
from suspctl import tree
from suspctl.errors import ExperimentError
from suspctl.artifacts.design import Status

Leaves = list[tuple[str, float | None]]
"""(concrete path, value) of every number a path resolves to, in order."""


@dataclass(frozen=True)
class Line:
    """One drawn line (in a scatter plot, one set of markers)."""

    label: str
    x: np.ndarray
    y: np.ndarray
    colour: int
    """Its position within its series (colour C<colour>)."""
    style: int
    """Its series' position in the plot (line style and marker)."""


@dataclass(frozen=True)
class ResolvedPlot:
    """A metric plot's spec with the numbers it draws and its caption."""

    spec: MetricPlot
    lines: list[Line]
    published: list[tuple[float, float]]
    """(x, the book's y) of each published value a plotted point reads."""
    caption: str

    @property
    def x_label(self) -> str:
        """The spec's, or the first series' x path."""
        return self.spec.x_label or self.spec.series[0].x

    @property
    def y_label(self) -> str:
        """The spec's, or the first series' y path."""
        return self.spec.y_label or self.spec.series[0].y


def values(metrics: dict, path: str, key: str) -> Leaves:
    """The numbers at ``path`` (None where the metrics hold None); KeyError if it does
    not resolve, ExperimentError if it resolves to something other than numbers."""
    out = []
    for concrete in tree.expand(metrics, path):
        node = tree.get(metrics, concrete)
        found = [(concrete, node)] if isinstance(node, dict) else tree.leaves(node, concrete)
        for where, v in found:
            if v is not None and (isinstance(v, bool) or not isinstance(v, Real)):
                raise ExperimentError(f"{path!r} is not a number or an array of numbers "
                                      f"({where} is {type(v).__name__})", key=key)
            out.append((where, None if v is None else float(v)))
    return out


def _controller_leaves(metrics: dict, s: PlotSeries, c: str,
                       key: str) -> tuple[Leaves, Leaves] | str:
    """(x, y) leaves of the series for controller c, or why it is skipped."""
    if c not in metrics["controllers"]:
        field = "controllers" if s.controllers else "per_controller"
        raise ExperimentError(f"no controller {c!r}", key=f"{key}.{field}")
    return _resolved(metrics, s, key, c=c)


_DESIGN = re.compile(r"^(.*?controllers\.[^.]+)\.")


def _unusable(metrics: dict, *paths: str) -> str | None:
    """The status of the design a path reads (``controllers.c`` or a sweep point's,
    ``sweep.points.p.controllers.c``) when that design is infeasible or failed, else None."""
    for path in paths:
        m = _DESIGN.match(path)
        try:
            status = m and tree.get(metrics, m[1])["status"]
        except (tree.PathError, KeyError, TypeError):
            continue
        if status and not Status(status).usable:
            return status
    return None


def _paths(s: PlotSeries, c: str | None, k: str | None) -> tuple[str, str]:
    """The series' x and y paths, ``{c}`` replaced by controller c and ``{k}`` by the key
    k if given."""
    out = []
    for path in (s.x, s.y):
        path = path if c is None else path.replace("{c}", c)
        out.append(path if k is None else path.replace("{k}", k))
    return out[0], out[1]


def _resolved(metrics: dict, s: PlotSeries, key: str, c: str | None = None,
              k: str | None = None) -> tuple[Leaves, Leaves] | str:
    """(x, y) leaves of the series, or the status of the infeasible (or failed) design
    whose missing checks leave a path unresolved — controller c's, or the one a path
    reads: then the line is skipped."""
    try:
        return _leaves_of(metrics, s, key, c, k)
    except ExperimentError:
        status = _unusable(metrics, *_paths(s, c, k), *([f"controllers.{c}."] if c else []))
        if status is None:
            raise
        return status


def _leaves_of(metrics: dict, s: PlotSeries, key: str, c: str | None = None,
               k: str | None = None) -> tuple[Leaves, Leaves]:
    """(x, y) leaves of the series (:func:`_paths`); a path that does not resolve is an
    ExperimentError naming the key of its axis."""
    out = []
    for axis, path in zip(("x", "y"), _paths(s, c, k)):
        try:
            out.append(values(metrics, path, f"{key}.{axis}"))
        except KeyError as missing:
            raise ExperimentError(f"{path!r} is not a quantity of this experiment's metrics "
                                  f"(no {missing.args[0]!r})",
                                  key=f"{key}.{axis}") from None
    return out[0], out[1]


def _pairs(x: Leaves, y: Leaves, key: str) -> list[tuple]:
    """(x path, x, y path, y) of the points where both values exist."""
    if len(x) != len(y):
        raise ExperimentError(f"x has {len(x)} values, y {len(y)}: they are drawn pairwise",
                              key=key)
    return [(xp, xv, yp, yv) for (xp, xv), (yp, yv) in zip(x, y)
            if xv is not None and yv is not None]


def _series(metrics: dict, s: PlotSeries, key: str) -> tuple[list[tuple[str, list[tuple]]], list[str]]:
    """The series' lines as (label, points) and the controllers it skips, with why."""
    lines, skipped = [], []
    if s.controllers:
        points = []
        for c in s.controllers:
            got = _controller_leaves(metrics, s, c, key)
            if isinstance(got, str):
                skipped.append(f"{c} ({got})")
                continue
            if len(got[0]) != 1 or len(got[1]) != 1:
                raise ExperimentError(f"one point per controller needs a number at x and "
                                      f"at y; for {c} they hold {len(got[0])} and "
                                      f"{len(got[1])} values", key=key)
            found = _pairs(*got, key)
            if found:
                points += found
            else:
                skipped.append(f"{c} (no value)")
        lines += [(s.label or s.y, points)] if points else []
    elif s.per_controller:
        for c in s.per_controller:
            got = _controller_leaves(metrics, s, c, key)
            points = [] if isinstance(got, str) else _pairs(*got, key)
            if points:
                label = metrics["controllers"][c]["label"]
                lines.append(((s.label or "{label}").replace("{label}", label), points))
            else:
                skipped.append(f"{c} ({got if isinstance(got, str) else 'no value'})")
    elif s.per_key:
        for k in s.per_key:
            label = (s.label or "{k}").replace("{k}", k)
            got = _resolved(metrics, s, key, k=k)
            if isinstance(got, str):
                skipped.append(f"{label} ({got})")
                continue
            points = _pairs(*got, key)
            if points:
                lines.append((label, points))
            else:
                skipped.append(f"{label} (no value)")
    else:
        points = _pairs(*_leaves_of(metrics, s, key), key)
        if points:
            lines.append((s.label or s.y, points))
        else:
            skipped.append(f"{s.label or s.y} (no value)")
    return lines, skipped


def resolve_plot(metrics: dict, spec: MetricPlot, published: list[PublishedValue],
                 key: str) -> ResolvedPlot:
    """The numbers ``spec`` (the experiment's ``key``, e.g. report.plots.0) draws."""
    book = {p.quantity: p for p in published}
    lines, markers, sources, skipped = [], [], [], []
    for j, s in enumerate(spec.series):
        drawn, missed = _series(metrics, s, f"{key}.series.{j}")
        skipped += missed
        for i, (label, points) in enumerate(drawn):
            lines.append(Line(label, np.array([p[1] for p in points]),
                              np.array([p[3] for p in points]), i, j))
            for _, xv, yp, _ in points:
                if spec.published and yp in book:
                    markers.append((xv, book[yp].value))
                    sources.append(book[yp].source or yp)
    if spec.published and not markers:
        raise ExperimentError("no published value is the y of a plotted point",
                              key=f"{key}.published")
    caption = [spec.title + ".", spec.caption.strip()]
    if markers:
        caption.append("Markers 'published': the book's values ("
                       + "; ".join(dict.fromkeys(sources)) + ").")
    if skipped:
        caption.append("Not drawn: " + ", ".join(skipped) + ".")
    return ResolvedPlot(spec, lines, markers, " ".join(c for c in caption if c))
