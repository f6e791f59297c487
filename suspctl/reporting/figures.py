"""The report's figures, drawn as the book draws them: responses to each input with the
constraint limits, σ̄ of w → body acceleration with the 4–8 Hz band, PSDs on ISO roads,
and the metric plots an experiment declares (metrics against a swept quantity).

Every figure follows the same rules: one colour per controller (its vehicle variants a
shaded band around its nominal line, or a line style of its colour); at most
MAX_PER_PANEL controllers in one axes, more drawn as small multiples; legends outside the
axes; y limits from the record after its start-up when a start-up spike would flatten the
rest (the spike's extreme is then written in the panel); a unit on every axis; tick
labels that are the values themselves (no "+1.5e3" offset above the axis); a y label
longer than its panel broken into lines.

Each function returns PNG bytes; PNGs carry no date, so the same data give the same bytes.
"""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
from matplotlib.transforms import ScaledTranslation  # noqa: E402
import numpy as np  # noqa: E402

from suspctl.evaluation.iso2631 import wk_response  # noqa: E402
from suspctl.reporting import ticks  # noqa: E402
from suspctl.reporting.coincidence import references  # noqa: E402
from suspctl.vehicles.signals import Kind, Signal, as_ratios  # noqa: E402

if TYPE_CHECKING:
    from suspctl.reporting.metric_plots import ResolvedPlot

ticks.register()

_STYLE = {"figure.dpi": 110, "figure.facecolor": "white", "savefig.facecolor": "white",
          "savefig.transparent": False, "font.size": 9, "axes.grid": True, "grid.alpha": 0.3,
          "lines.linewidth": 1.2, "legend.fontsize": 8, "svg.hashsalt": "suspctl",
          "axes.formatter.useoffset": False}


def _png(fig, laid_out: bool = False) -> bytes:
    """The figure's PNG, 8-bit RGB (the figure is opaque white, :data:`_STYLE`: its alpha
    would hold nothing, and an RGB PNG goes into the PDF as it stands, :mod:`pdf_png`),
    cropped to what it draws (``bbox_inches="tight"``), or, when tight_layout has fitted
    it (``laid_out``, legends included: :func:`_legend_below`) and its titles fit too
    (:func:`fits`), as it stands, which saves the cropping's two layout passes over every
    axes (a report's figures: 14–35 % of their time)."""
    from PIL import Image  # matplotlib's own PNG writer

    if laid_out and fits(fig):
        fig.set_layout_engine(None)  # tight_layout leaves a placeholder, which lays out again
        fig.canvas.draw()
        rgba = np.asarray(fig.canvas.buffer_rgba())
    else:
        buf = io.BytesIO()
        fig.savefig(buf, format="png", bbox_inches="tight")
        rgba = np.asarray(Image.open(buf))
    dpi = fig.dpi
    plt.close(fig)
    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgba[..., :3])).save(out, format="png", dpi=(dpi, dpi))
    return out.getvalue()


def fits(fig) -> bool:
    """Whether every title (the axes' and the figure's texts, the suptitle among them)
    lies within the figure: tight_layout fits a title by its height only."""
    renderer = fig.canvas.get_renderer()
    for text in [ax.title for ax in fig.axes] + list(fig.texts):
        if text.get_visible() and text.get_text():
            box = text.get_window_extent(renderer)
            if box.x0 < 0 or box.x1 > fig.bbox.width or box.y1 > fig.bbox.height:
                return False
    return True


def _panels(meta: dict[str, Signal]) -> list[list[str]]:
    """Signals drawn together: each unlimited signal alone (accelerations, displacements),
    the limited ones of one kind together (all strokes, all tire loads, all forces) as
    ratios to their limits — x1/x1max, x2/x2max, u/umax — so ±1 is the constraint."""
    panels: dict[str, list[str]] = {}
    for name, s in meta.items():
        if s.kind is Kind.STROKE_VELOCITY:
            continue
        panels.setdefault(s.kind.value if s.kind in _PER_CORNER else name, []).append(name)
    return list(panels.values())


_PER_CORNER = (Kind.STROKE, Kind.TIRE_DEFLECTION, Kind.TIRE_LOAD, Kind.FORCE)


_LINE_STYLES = ("-", "--", ":", "-.")
"""Told apart in order: the corners of a response panel, the series of a metric plot."""

_MARKERS = ("o", "x", "^", "s")
"""The series of a metric plot, in order (with the line styles)."""

MAX_PER_PANEL = 8
"""Controllers one axes draws; more are split over small multiples."""

_COLOURS = ("C0", "C1", "C2", "C3", "C4", "C5", "C6", "C8", "C9", "C7")
"""One per controller of a panel (grey, C7, last: it is the passive's colour nowhere)."""

START_UP = 0.02
"""The fraction of a record's duration taken as its start-up."""

SPIKE = 1.5
"""A start-up whose extreme goes this many times beyond the range of the rest of the
record is a spike: the y limits are then those of the rest."""


def _chunks(names: list[str], cap: int = MAX_PER_PANEL) -> list[list[str]]:
    """The names in panels of at most ``cap``, as even as possible."""
    n = max(1, -(-len(names) // cap))
    size = -(-len(names) // n)
    return [names[i:i + size] for i in range(0, len(names), size)] or [[]]


def _by_controller(keys: list[str]) -> dict[str, list[str]]:
    """Curve keys (controller or controller@variant) grouped by controller, in order."""
    out: dict[str, list[str]] = {}
    for k in keys:
        out.setdefault(k.split("@")[0], []).append(k)
    return out


def _clip_start_up(ax, t: np.ndarray, curves: list[np.ndarray]) -> None:
    """Limit y to the record after its start-up when the start-up is a spike, and say so."""
    if t.size < 10 or not curves:
        return
    after = t >= t[0] + START_UP * (t[-1] - t[0])
    rest = np.concatenate([c[after] for c in curves])
    whole = np.concatenate(curves)
    lo, hi = float(np.min(rest)), float(np.max(rest))
    span = max(hi - lo, 1e-12)
    low_spike, high_spike = lo - np.min(whole), np.max(whole) - hi
    if max(low_spike, high_spike) <= SPIKE * span:
        return
    ax.set_ylim(lo - 0.1 * span, hi + 0.1 * span)
    extreme = float(np.min(whole) if low_spike > high_spike else np.max(whole))
    ax.text(0.99, 0.03, f"start-up off scale: {extreme:.3g} at t < {START_UP * t[-1]:.2g} s",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=7, color="0.3")


ENVELOPE_BINS = 1000
"""A time record longer than twice this many samples is drawn through its envelope: the
smallest and the largest sample of each of this many stretches, in time order. A panel is
at most about 700 pixels wide, so the eye cannot tell the envelope from the record (a
10 s random road at 1 kHz: 2 000 points for 10 000), and the peaks stay exact."""


def _envelope(t: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The samples of y drawn for it: :data:`ENVELOPE_BINS` stretches' extremes, the first
    and the last sample."""
    n = y.size
    if n <= 2 * ENVELOPE_BINS:
        return t, y
    width = -(-n // ENVELOPE_BINS)
    padded = np.concatenate([y, np.full(width * ENVELOPE_BINS - n, y[-1])])
    stretches = padded.reshape(ENVELOPE_BINS, width)
    start = np.arange(ENVELOPE_BINS) * width
    kept = np.concatenate([[0, n - 1], start + np.argmin(stretches, axis=1),
                           start + np.argmax(stretches, axis=1)])
    kept = np.unique(np.minimum(kept, n - 1))
    return t[kept], y[kept]


LEGEND_GAP = 0.1
"""The space (inches) under a legend below the axes, the margin the cropping of
:func:`_png` leaves."""


def _tight_layout(fig) -> dict:
    """``fig.tight_layout()``, and once more where the layout made an axes shorter than
    its y label (:func:`_fit_ylabels` then breaks it into lines, which need room), or
    changed the y ticks of an axes so that their labels reach further left than before:
    an axes' height decides its ticks (0.00, 0.05, 0.10 in a short panel; −0.025, 0.000,
    …, 0.100 once taller), and tight_layout, which measures the axes as it finds them,
    would leave too little room for the wider labels and the y label beyond them. The axis
    labels are pinned where matplotlib would put them before each pass and after the last
    (:func:`_pin_labels`), whose last measure of each axes' y tick labels it returns."""
    renderer = fig.canvas.get_renderer()
    _free_spines(fig)
    _fit_ylabels(fig, renderer)
    reach = _pin_labels(fig, renderer)
    fig.tight_layout()
    broke = _fit_ylabels(fig, renderer)
    after = _pin_labels(fig, renderer)
    if broke or any(after[ax] > reach[ax] + 0.5 for ax in fig.axes):
        fig.tight_layout()
        after = _pin_labels(fig, renderer)
    return after


def _free_spines(fig) -> None:
    """Each axes' spines measured without laying out their axis's ticks where the ticks
    add nothing: matplotlib measures a spine with the ticks beside it, laying them out
    each time, for every tight bounding box. The top and right spines beside no ticks
    are untied from their axis; the left and bottom spines beside tick labels, which
    reach beyond the ticks, are left out of the layout (measured by the tick labels)."""
    for ax in fig.axes:
        for axis, near, far in ((ax.xaxis, "bottom", "top"), (ax.yaxis, "left", "right")):
            first = [ticks(1)[0] for ticks in (axis.get_major_ticks, axis.get_minor_ticks)]
            # ticks share their first one's properties
            if far in ax.spines and not any(t.tick2line.get_visible() for t in first):
                ax.spines[far].register_axis(None)
            if near in ax.spines and first[0].label1.get_visible():
                ax.spines[near].set_in_layout(False)


def _pin_labels(fig, renderer) -> dict:
    """Each axes' x and y label fixed where matplotlib puts it, labelpad beyond the tick
    labels it draws (:func:`_reach`), and each empty label anywhere; the reach of every
    axes' y tick labels. matplotlib otherwise places a label anew at every layout pass and
    draw, and each placing lays out its axis's ticks twice more (for the spine's extent
    and for the tick labels'): the figures of two reports spent a third of their time
    laying out ticks, and two thirds of those layouts placed labels. A label with no tick
    labels beside it (placed beside the spine and its ticks) or on the far side is left
    to matplotlib."""
    reaches = {}
    for ax in fig.axes:
        reaches[ax] = _reach(ax, renderer, "y")
        for name, reach in (("x", _reach(ax, renderer, "x") if ax.get_xlabel() else 0.0),
                            ("y", reaches[ax])):
            axis = getattr(ax, f"{name}axis")
            if not axis.label.get_text():
                axis.set_label_coords(0.5, 0.5)
            elif reach > 0 and axis.get_label_position() in ("left", "bottom"):
                _pin_label(axis, reach)
    return reaches


def _pin_label(axis, reach: float) -> None:
    """``axis``'s label (left of the y axis, below the x axis) at ``reach`` pixels from
    the axes and labelpad beyond, fixed there relative to the axes."""
    fig = axis.axes.figure
    inches = (reach + axis.labelpad * fig.dpi / 72) / fig.dpi
    if axis.axis_name == "y":
        axis.set_label_coords(0, 0.5, transform=axis.axes.transAxes + ScaledTranslation(
            -inches, 0, fig.dpi_scale_trans))
    else:
        axis.set_label_coords(0.5, 0, transform=axis.axes.transAxes + ScaledTranslation(
            0, -inches, fig.dpi_scale_trans))


def _reach(ax, renderer, name: str) -> float:
    """How far (pixels) the tick labels beside the y axis (left of the axes) or the x axis
    (below) reach beyond the axes, as matplotlib measures them to place the axis label
    (a log axis's minor ones too); 0 without any. Every tick located is one drawn
    (:mod:`~suspctl.reporting.ticks`)."""
    axis = getattr(ax, f"{name}axis")
    labels = axis.get_majorticklabels()
    if axis.get_scale() == "log":
        labels += axis.get_minorticklabels()
    edges = [(box.x0 if name == "y" else box.y0) for box in
             (t.get_window_extent(renderer) for t in labels if t.get_visible() and t.get_text())]
    box = ax.get_window_extent(renderer)
    return max((box.x0 if name == "y" else box.y0) - min(edges), 0.0) if edges else 0.0


LABEL_ROOM = 0.95
"""The share of its axes' height a y label may take on one line."""

LABEL_MARGIN = 4.0
"""The least room (pixels) left of the y labels of a figure's first column."""


def _fit_ylabels(fig, renderer) -> bool:
    """Each y label longer than LABEL_ROOM of its axes' height broken at its spaces
    (:func:`_words`) into lines that fit ("force error e1,1 = F1 − Fa1 (N)" beside a
    short panel): a longer one runs into the labels of the panels above and below and,
    beside the top one, into the title. Whether it broke any label anew (the layout then
    has to make room for its lines)."""
    broke = False
    for ax in fig.axes:
        label = ax.yaxis.label
        room = LABEL_ROOM * ax.get_window_extent(renderer).height
        if not label.get_text() or label.get_window_extent(renderer).height <= room:
            continue
        lines = [""]
        for word in _words(label.get_text().replace("\n", " ")):
            label.set_text(f"{lines[-1]} {word}".lstrip())
            if lines[-1] and label.get_window_extent(renderer).height > room:
                lines.append(word)
            else:
                lines[-1] = label.get_text()
        label.set_text("\n".join(lines))
        broke = True
    return broke


def _words(text: str) -> list[str]:
    """The pieces of a label between its spaces, a space inside parentheses kept: a unit
    ("(1/(m, m/s))") is never broken."""
    words, depth = [""], 0
    for ch in text:
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if ch == " " and depth == 0:
            words.append("")
        else:
            words[-1] += ch
    return words


def _legend_below(ax, handles=None, labels=None, columns: int = 3) -> dict:
    """The legend under the figure's axes, outside every one, in up to ``columns``
    columns, fewer where their labels would be wider than the figure (which widens
    only for a single label wider than itself); tight_layout fits the axes, then the
    figure grows by the legend's height under them, so it needs no cropping. The reach
    of each axes' y tick labels (:func:`_tight_layout`), which the growth keeps."""
    fig = ax.figure
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return _tight_layout(fig)
    renderer = fig.canvas.get_renderer()
    width, height = fig.get_size_inches()
    for ncol in range(min(columns, len(handles)), 0, -1):
        legend = fig.legend(handles, labels, loc="lower center", ncol=ncol, frameon=False,
                            borderaxespad=0)
        box = legend.get_window_extent(renderer)
        if box.width / fig.dpi <= width - 2 * LEGEND_GAP or ncol == 1:
            break
        legend.remove()
    fig.set_size_inches(max(width, box.width / fig.dpi + 2 * LEGEND_GAP), height)
    reach = _tight_layout(fig)
    # The legend's height added under the axes, which keep their sizes and gaps: one
    # layout pass, where tight_layout(rect=...) takes two.
    below = box.height / fig.dpi + LEGEND_GAP
    params = fig.subplotpars
    fig.set_size_inches(fig.get_size_inches()[0], height + below)
    fig.subplots_adjust(bottom=(params.bottom * height + below) / (height + below),
                        top=(params.top * height + below) / (height + below))
    legend.set_bbox_to_anchor((0.5, LEGEND_GAP / (height + below)), fig.transFigure)
    return reach


def _group(run: dict[str, np.ndarray], names: list[str], meta: dict[str, Signal],
           ratio: bool) -> np.ndarray:
    """The panel's signals of one run, corners × samples, as ratios to their limits or not."""
    return np.stack([run[n] / meta[n].limit if ratio else run[n] for n in names])


def _quantity(names: list[str], meta: dict[str, Signal], ratio: bool) -> str:
    """A panel's y label: "z̈s (m/s²)", "stroke / limit (–)"."""
    first = meta[names[0]]
    symbol = first.label if len(names) == 1 else first.kind.value.replace("_", " ")
    return f"{symbol} / limit (–)" if ratio else f"{symbol} ({first.unit})"


PANEL_ROWS = 6
"""The most panels one column of a response figure stacks: a record with more signal
groups (the half and the full car) is drawn in two columns of panels, so the figure keeps
the proportions of a page and stays readable when it is scaled to one."""


def _layout(panels: list[list[str]], controllers: list[str]
            ) -> tuple[list[tuple[list[str], list[list[str]]]], bool]:
    """The columns of a response figure, each (controllers, panels), and whether they
    split the panels (then no row shares a quantity): controllers beyond MAX_PER_PANEL
    in columns of all the panels, else more than PANEL_ROWS panels in two columns."""
    chunks = _chunks(controllers)
    if len(chunks) > 1 or len(panels) <= PANEL_ROWS:
        return [(drawn, panels) for drawn in chunks], False
    half = -(-len(panels) // 2)
    return [(chunks[0], panels[:half]), (chunks[0], panels[half:])], True


GRID_TOP, GRID_BOTTOM = 0.35, 0.55
"""The margins (inches) above and below a figure of stacked panels before it is laid out,
about where tight_layout puts them, so that its panels have about their final heights
when it measures them (:func:`_tight_layout`)."""

GRID_HSPACE = 0.12
"""The gap between stacked panels before the layout (a fraction of their height), about
where tight_layout puts it."""


def _grid(layout: list[tuple[list[str], list]], split: bool) -> tuple:
    """A figure of stacked panels sharing the time axis, one column per entry of
    ``layout`` (:func:`_layout`), and each column's axes (the shorter column of a split
    without the rest), its last with the time ticks and label."""
    rows = max(len(panels) for _, panels in layout)
    height = 1.9 * rows
    fig, grid = plt.subplots(rows, len(layout), sharex=True, sharey=False if split else "row",
                             figsize=(7 * len(layout) ** 0.5, height), squeeze=False)
    fig.subplots_adjust(top=1 - GRID_TOP / height, bottom=GRID_BOTTOM / height,
                        hspace=GRID_HSPACE)
    columns = []
    for col, (_, panels) in enumerate(layout):
        for ax in grid[len(panels):, col]:
            ax.remove()
        axes = list(grid[:len(panels), col])
        axes[-1].set_xlabel("time (s)")
        axes[-1].xaxis.set_tick_params(labelbottom=True)
        columns.append(axes)
    return fig, columns


def _title(fig, columns: list, split: bool, title: str) -> None:
    """Above a split figure's two columns, else above its first panel."""
    if split:
        fig.suptitle(title, fontsize=plt.rcParams["axes.titlesize"])
    else:
        columns[0][0].set_title(title)


def _align(fig, columns: list, split: bool, reach: dict) -> None:
    """Each column's y labels one distance left of its axes, beyond the widest tick labels
    of the column: what ``fig.align_ylabels`` does, but measured once instead of at
    every layout pass and draw, where it lays out the ticks of every sibling axes. Called
    once the figure is laid out, with the ``reach`` of each axes' y tick labels that the
    layout measured last (:func:`_tight_layout`), when the axes have their final sizes
    and so their final ticks; the layout, fitting each y label where matplotlib puts it,
    beyond its own axes' tick labels, has left the room the column's widest needs."""
    renderer = fig.canvas.get_renderer()
    for axes in (columns if split else columns[:1]):
        widest = max(reach[ax] for ax in axes)
        for ax in axes:
            _pin_label(ax.yaxis, widest)
    _make_room_for_labels(fig, columns, split, renderer)


def _labels_reach(axes: list, renderer) -> float:
    """The left edge (pixels) of the leftmost y label of ``axes``."""
    return min((ax.yaxis.label.get_window_extent(renderer).x0 for ax in axes
                if ax.get_ylabel()), default=np.inf)


def _make_room_for_labels(fig, columns: list, split: bool, renderer) -> None:
    """A y label of several lines (:func:`_fit_ylabels`) beside narrower tick labels than
    its column's widest needs more room than the layout left it (which fitted each label
    beside its own axes' tick labels): the left margin widens to keep the first column's
    labels LABEL_MARGIN inside the figure, and the gap between a split figure's columns
    to keep the second's that far from the first column (its corner legends included)."""
    lack = LABEL_MARGIN - _labels_reach(columns[0], renderer)
    if lack > 0:
        fig.subplots_adjust(left=fig.subplotpars.left + lack / fig.bbox.width)
    if not split:
        return
    first = max(ax.get_tightbbox(renderer).x1 for ax in columns[0])
    lack = first + LABEL_MARGIN - _labels_reach(columns[1], renderer)
    if lack > 0:
        p = fig.subplotpars
        room = (p.right - p.left) * fig.bbox.width
        gap = p.wspace * room / (2 + p.wspace) + lack
        fig.subplots_adjust(wspace=gap / ((room - gap) / 2))


def time_responses(t: np.ndarray, runs: dict[str, dict[str, np.ndarray]],
                   labels: dict[str, str], meta: dict[str, Signal], title: str) -> bytes:
    """One panel per signal group, one colour per controller, one line style per corner;
    more than MAX_PER_PANEL controllers in columns of panels, more than PANEL_ROWS
    panels in two columns. The controllers' legend under the figure, each panel's
    corners beside it."""
    layout, split = _layout(_panels(meta), list(runs))
    with plt.rc_context(_STYLE):
        fig, columns = _grid(layout, split)
        handles = {}
        for col, ((drawn, panels), axes) in enumerate(zip(layout, columns)):
            for ax, names in zip(axes, panels):
                ratio = as_ratios([meta[n] for n in names])
                curves = []
                for i, c in enumerate(drawn):
                    for j, y in enumerate(_group(runs[c], names, meta, ratio)):
                        line, = ax.plot(*_envelope(t, y), color=_COLOURS[i % len(_COLOURS)],
                                        ls=_LINE_STYLES[j % 4])
                        curves.append(y)
                        if j == 0:
                            handles.setdefault(c, line)
                _clip_start_up(ax, t, curves)
                if ratio:
                    for lim in (-1, 1):
                        ax.axhline(lim, color="k", ls="--", lw=0.8)
                if col == 0 or split:
                    ax.set_ylabel(_quantity(names, meta, ratio))
                if len(names) > 1 and (split or col == len(layout) - 1):
                    _corner_legend(ax, [meta[n].label for n in names])
            if len(layout) > 1 and not split:
                axes[0].set_title(f"{title}: " + ", ".join(labels[c] for c in drawn),
                                  fontsize=8)
        if len(layout) == 1 or split:
            _title(fig, columns, split, title)
        reach = _legend_below(columns[0][-1], list(handles.values()), [labels[c] for c in handles])
        _align(fig, columns, split, reach)
        return _png(fig, laid_out=True)


def _corner_legend(ax, names: list[str]) -> None:
    """The line style of each corner, beside the axes."""
    corners = [plt.Line2D([], [], color="k", ls=_LINE_STYLES[j % 4]) for j in range(len(names))]
    ax.legend(corners, names, loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize=7,
              frameon=False)


def coinciding_pairs(t: np.ndarray, runs: dict[str, dict[str, np.ndarray]],
                     meta: dict[str, Signal]) -> list[tuple[int, str, str]]:
    """(panel, controller, the earlier one it lies on) for every curve of
    :func:`time_responses` that coincides with another of its column of panels
    (:mod:`~suspctl.reporting.coincidence`), judged on the record after the start-up."""
    after = t >= t[0] + START_UP * (t[-1] - t[0])
    out = []
    for p, names in enumerate(_panels(meta)):
        ratio = as_ratios([meta[n] for n in names])
        for drawn in _chunks(list(runs)):
            hidden = references({c: _group(runs[c], names, meta, ratio)[:, after]
                                 for c in drawn})
            out += [(p, c, ref) for c, ref in hidden.items()]
    return out


def identical(runs: dict[str, dict[str, np.ndarray]], meta: dict[str, Signal],
              pairs: list[tuple[int, str, str]]) -> list[tuple[str, str]]:
    """The (controller, the one it lies on) of ``pairs`` whose every drawn signal equals
    the other's sample for sample (a saturation never reached): a figure of their
    differences would be zeros, so a caption says it instead."""
    names = [n for group in _panels(meta) for n in group]
    return [(c, ref) for c, ref in dict.fromkeys((c, ref) for _, c, ref in pairs)
            if all(np.array_equal(runs[c][n], runs[ref][n]) for n in names)]


def differences(t: np.ndarray, runs: dict[str, dict[str, np.ndarray]],
                labels: dict[str, str], meta: dict[str, Signal], title: str,
                pairs: list[tuple[int, str, str]]) -> bytes:
    """The differences of the ``pairs`` of :func:`coinciding_pairs`: one panel per signal
    group that has any, one colour per pair (controller minus the one it lies on), one
    line style per corner; the pairs' legend under the figure."""
    panels = _panels(meta)
    shown = sorted({p for p, _, _ in pairs})
    order = list(dict.fromkeys((c, ref) for _, c, ref in pairs))
    layout, split = _layout([panels[p] for p in shown], ["differences"])
    with plt.rc_context(_STYLE):
        fig, columns = _grid(layout, split)
        handles = {}
        for ax, p in zip([ax for axes in columns for ax in axes], shown):
            names = panels[p]
            ratio = as_ratios([meta[n] for n in names])
            curves = []
            for c, ref in order:
                if (p, c, ref) not in pairs:
                    continue
                delta = _group(runs[c], names, meta, ratio) - _group(runs[ref], names, meta,
                                                                     ratio)
                for j, y in enumerate(delta):
                    line, = ax.plot(*_envelope(t, y),
                                    color=_COLOURS[order.index((c, ref)) % len(_COLOURS)],
                                    ls=_LINE_STYLES[j % 4])
                    curves.append(y)
                    handles.setdefault((c, ref), line)
            _clip_start_up(ax, t, curves)
            ax.axhline(0, color="k", lw=0.6)
            ax.set_ylabel("Δ " + _quantity(names, meta, ratio))
            if len(names) > 1:
                _corner_legend(ax, [meta[n].label for n in names])
        _title(fig, columns, split, title)
        reach = _legend_below(columns[0][-1], list(handles.values()),
                              [f"{labels[c]} − {labels[ref]}" for c, ref in handles], columns=1)
        _align(fig, columns, split, reach)
        return _png(fig, laid_out=True)


def states(t: np.ndarray, curves: dict[str, dict[str, np.ndarray]], labels: dict[str, str],
           title: str) -> bytes:
    """Internal states of actuators or laws over time (the capacitor voltage of Sect. 8.3,
    sliding variables, estimates): one panel per state, one colour per controller, each
    controller in the legend (whichever panels it is drawn in), and a curve that lies on
    an earlier one (:mod:`~suspctl.reporting.coincidence`) said so there
    (:func:`_lying_on`)."""
    names = list(dict.fromkeys(n for by_name in curves.values() for n in by_name))
    layout, split = _layout([[n] for n in names], ["states"])
    notes = _lying_on(curves, names, labels)
    with plt.rc_context(_STYLE):
        fig, columns = _grid(layout, split)
        handles = {}
        for ax, name in zip([ax for axes in columns for ax in axes], names):
            for i, (c, by_name) in enumerate(curves.items()):
                if name in by_name:
                    line, = ax.plot(*_envelope(t, by_name[name]), color=f"C{i}")
                    handles.setdefault(c, line)
            ax.set_ylabel(name)
        _title(fig, columns, split, title)
        reach = _legend_below(columns[0][-1], [handles[c] for c in curves if c in handles],
                              [labels[c] + (f"\n({notes[c]})" if c in notes else "")
                               for c in curves if c in handles])
        _align(fig, columns, split, reach)
        return _png(fig, laid_out=True)


NAMED_PANELS = 2
"""The most panels a legend names where a law's curve lies on another's; beyond, it
counts them (their y labels are whole sentences: "force error e1,2 = F2 − Fa2 (N)")."""


def _lying_on(curves: dict[str, dict[str, np.ndarray]], names: list[str],
              labels: dict[str, str]) -> dict[str, str]:
    """Controller → "lies on B" for each whose curve coincides with an earlier
    controller's in every panel it is drawn in; where only in some, "lies on B in x, y"
    (at most NAMED_PANELS named), else "lies on B in 7 of its 12 panels"."""
    where: dict[str, dict[str, list[str]]] = {}
    for name in names:
        drawn = {c: by_name[name] for c, by_name in curves.items() if name in by_name}
        for c, ref in references(drawn).items():
            where.setdefault(c, {}).setdefault(ref, []).append(name)
    return {c: "; ".join(f"lies on {labels[ref]}{_where(panels, len(curves[c]))}"
                         for ref, panels in refs.items())
            for c, refs in where.items()}


def _where(panels: list[str], own: int) -> str:
    """Where a curve lies on another, of the ``own`` panels it is drawn in: nothing to
    add in all of them, else the panels named or counted (:data:`NAMED_PANELS`)."""
    if len(panels) == own:
        return ""
    if len(panels) <= NAMED_PANELS:
        return " in " + ", ".join(panels)
    return f" in {len(panels)} of its {own} panels"


def unit_ratio(output_unit: str, input_unit: str) -> str:
    """"(m/s²)/(m/s)": the unit of a gain from input to output ("(1/(m/s))" for a
    dimensionless output, a ratio to a limit)."""
    if output_unit in ("", "–"):
        return f"(1/({input_unit}))"
    return f"({output_unit})/({input_unit})"


def frequency_responses(f: np.ndarray, sigma: dict[str, np.ndarray], labels: dict[str, str],
                        band: list[float], output_label: str, output_unit: str,
                        input_label: str, input_unit: str,
                        title: str = "Frequency response") -> bytes:
    """σ̄(G(j2πf)) of w → output, the band shaded, with a zoom on the band (unshaded,
    so that grey means the band only where it is one of two): one colour
    per controller, its nominal vehicle solid and its variants (keys c@variant) a band of
    its colour from their least to their largest σ̄; at most MAX_PER_PANEL controllers a
    row of axes. A nominal curve that coincides with an earlier one
    (:mod:`~suspctl.reporting.coincidence`) in both panels says so in the legend."""
    groups = _by_controller(list(sigma))
    rows = _chunks(list(groups))
    unit = unit_ratio(output_unit, input_unit)
    in_band = (f >= band[0]) & (f <= band[1])
    with plt.rc_context(_STYLE):
        fig, grid = plt.subplots(len(rows), 2, figsize=(10, 3.4 * len(rows)),
                                 width_ratios=[2, 1], squeeze=False, sharex="col")
        for (ax, zoom), drawn in zip(grid, rows):
            handles, names = [], []
            nominals = {c: sigma[c] if c in sigma else sigma[groups[c][0]] for c in drawn}
            named = {c: labels[c] if c in sigma else labels[groups[c][0]] for c in drawn}
            whole = references(nominals)
            zoomed = references({c: y[in_band] for c, y in nominals.items()})
            hidden = {c: r for c, r in whole.items() if zoomed.get(c) == r}  # hidden in both
            for i, c in enumerate(drawn):
                colour = _COLOURS[i % len(_COLOURS)]
                keys = groups[c]
                nominal = nominals[c]
                line, = ax.semilogx(f, nominal, color=colour)
                zoom.plot(f[in_band], nominal[in_band], color=colour)
                handles.append(line)
                names.append(named[c] + (f"\n(lies on {named[hidden[c]]})" if c in hidden else ""))
                variants = [sigma[k] for k in keys if k != c]
                if variants:
                    lo, hi = np.min(variants, axis=0), np.max(variants, axis=0)
                    ax.fill_between(f, lo, hi, color=colour, alpha=0.18, lw=0)
                    zoom.fill_between(f[in_band], lo[in_band], hi[in_band], color=colour,
                                      alpha=0.18, lw=0)
            if any(len(groups[c]) > 1 for c in drawn):
                handles.append(plt.Rectangle((0, 0), 1, 1, fc="none", ec="0.3", hatch="////",
                                             lw=0.6))
                names.append("band (its colour): the vehicle variants")
            ax.axvspan(*band, color="0.85", zorder=0)  # the zoom is the band: not shaded
            ax.set_ylabel(f"σ̄, w → {output_label} {unit}")
            zoom.legend(handles, names, loc="center left", bbox_to_anchor=(1.02, 0.5),
                        frameon=False)
        grid[0, 0].set_title(f"{title}, w = {input_label}")
        grid[0, 1].set_title(f"{band[0]:g}–{band[1]:g} Hz")
        for a in grid[-1]:
            a.set_xlabel("frequency (Hz)")
        _tight_layout(fig)
        return _png(fig, laid_out=True)


def psds(curves: dict, labels: dict[str, str], road: str, output_label: str,
         unit: str) -> bytes:
    """Welch estimate from the simulation (solid) and |G|²·Gq̇ of (3.77) (dashed), one
    colour per controller; at most MAX_PER_PANEL controllers an axes."""
    panels = _chunks(list(curves))
    with plt.rc_context(_STYLE):
        fig, axes = plt.subplots(len(panels), 1, figsize=(7, 3.2 * len(panels)),
                                 squeeze=False, sharex=True)
        top = max(float(np.max(d.estimated)) for d in curves.values())
        for ax, drawn in zip(axes[:, 0], panels):
            handles = []
            for i, c in enumerate(drawn):
                d, colour = curves[c], _COLOURS[i % len(_COLOURS)]
                keep = d.f_hz > 0
                line, = ax.loglog(d.f_hz[keep], d.estimated[keep], color=colour)
                ax.loglog(d.f_hz[keep], d.analytic[keep], color=colour, ls="--", lw=0.9)
                handles.append(line)
            styles = [plt.Line2D([], [], color="k"), plt.Line2D([], [], color="k", ls="--")]
            ax.legend(handles + styles, [labels[c] for c in drawn]
                      + ["simulated (Welch)", "|G|²·Gq̇, (3.77)"],
                      loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
            ax.set_xlim(0.1, 50)
            ax.set_ylim(top * 1e-5, top * 3)
            ax.set_ylabel(f"PSD of {output_label} ({unit})²/Hz")
        axes[0, 0].set_title(f"PSD of {output_label} on input '{road}'")
        axes[-1, 0].set_xlabel("frequency (Hz)")
        _tight_layout(fig)
        return _png(fig, laid_out=True)


def weighted_psds(curves: dict, labels: dict[str, str], road: str, output_label: str) -> bytes:
    """The PSD of the Wk-weighted body acceleration a_w(t) per controller (ISO 2631-1,
    log-log, one colour per controller, at most MAX_PER_PANEL an axes; ``labels`` say
    each one's a_w and comfort class), and under them |Wk(f)|, the weighting."""
    panels = _chunks(list(curves))
    with plt.rc_context(_STYLE):
        fig, axes = plt.subplots(len(panels) + 1, 1, sharex=True, squeeze=False,
                                 figsize=(10, 3.2 * len(panels) + 1.6),
                                 height_ratios=[2] * len(panels) + [1])
        top = max(float(np.max(d.psd)) for d in curves.values())
        for ax, drawn in zip(axes[:-1, 0], panels):
            for i, c in enumerate(drawn):
                d = curves[c]
                keep = d.f_hz > 0
                ax.loglog(d.f_hz[keep], d.psd[keep], color=_COLOURS[i % len(_COLOURS)],
                          label=labels[c])
            ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
            ax.set_ylim(top * 1e-4, top * 3)
            ax.set_ylabel(f"PSD of Wk-weighted {output_label} ((m/s²)²/Hz)")
        axes[0, 0].set_title(f"ISO 2631-1 weighted spectrum of {output_label} on input '{road}'")
        f = np.geomspace(0.1, 50, 400)
        wk = axes[-1, 0]
        wk.loglog(f, np.abs(wk_response(f)), color="k")
        wk.set_ylim(0.02, 2)
        wk.set_ylabel("|Wk| (–)")
        wk.set_xlim(0.1, 50)
        wk.set_xlabel("frequency (Hz)")
        _tight_layout(fig)
        return _png(fig, laid_out=True)


def amplitude_spectra(t: np.ndarray, runs: dict[str, np.ndarray], labels: dict[str, str],
                      signal: Signal, title: str) -> bytes:
    """The single-sided amplitude spectrum 2|X(f)|/N of one signal per controller (Fig. 4.4),
    log-log, the zero frequency left out."""
    with plt.rc_context(_STYLE):
        fig, ax = plt.subplots(figsize=(7, 3.2))
        dt = t[1] - t[0]
        for i, (c, x) in enumerate(runs.items()):
            f = np.fft.rfftfreq(x.size, dt)
            amplitude = 2 * np.abs(np.fft.rfft(x)) / x.size
            if amplitude[1:].any():
                ax.loglog(f[1:], amplitude[1:], color=f"C{i % 10}", label=labels[c])
        ax.set_xlabel("frequency (Hz)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        tops = [float(np.max(2 * np.abs(np.fft.rfft(x)) / x.size)) for x in runs.values()]
        top = max(tops)
        if top > 0:
            ax.set_ylim(top * 1e-7, top * 3)
        ax.set_ylabel(f"amplitude of {signal.label} ({signal.unit})")
        ax.set_title(title)
        zero = [labels[c] for c, peak in zip(runs, tops) if peak == 0]
        if zero:
            ax.text(0.01, 0.02, "zero: " + ", ".join(zero), transform=ax.transAxes,
                    fontsize=7, va="bottom")
        _legend_below(ax)
        return _png(fig, laid_out=True)


def metric_plot(plot: ResolvedPlot) -> bytes:
    """One axes: each line in colour C<its place in its series>, its line style (none in
    a scatter) and marker those of its series, the reference lines dashed, the book's
    values as hollow black diamonds labelled "published"; the legend beside the axes."""
    spec = plot.spec
    with plt.rc_context(_STYLE):
        fig, ax = plt.subplots(figsize=(7, 3.6))
        for line in plot.lines:
            ls = "none" if spec.kind == "scatter" else _LINE_STYLES[line.style % 4]
            ax.plot(line.x, line.y, color=f"C{line.colour % 10}", ls=ls,
                    marker=_MARKERS[line.style % 4], ms=4, label=line.label)
        for x in spec.x_lines:
            ax.axvline(x, color="k", ls="--", lw=0.8)
        for y in spec.y_lines:
            ax.axhline(y, color="k", ls="--", lw=0.8)
        if plot.published:
            x, y = zip(*plot.published)
            ax.scatter(x, y, marker="D", s=36, facecolors="none", edgecolors="k", zorder=3,
                       label="published")
        ax.set_xscale(spec.x_scale)
        ax.set_xlabel(plot.x_label)
        ax.set_ylabel(plot.y_label)
        ax.set_title(spec.title)
        if plot.lines or plot.published:
            ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False,
                      fontsize=7 if len(plot.lines) > 12 else 8)
        return _png(fig)


def search_map(points: list[dict], keys: list[str], chosen: dict, title: str,
               axis_labels: dict[str, str], gamma_label: str) -> bytes:
    """γ over a design's searched scalars: with two that vary, a heat map (colour γ on a
    logarithmic scale, each cell's γ written in it, a cell without a γ blank) with the
    chosen pair framed; with one, γ against it, the chosen value marked. ``axis_labels``: each scalar's
    symbol and unit ("α (1/s)"), by its key; ``gamma_label``: γ's, "γ (1/s)"."""
    with plt.rc_context(_STYLE):
        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        if len(keys) == 1:
            (k,) = keys
            drawn = sorted((p[k], p["gamma"]) for p in points if p.get("gamma") is not None)
            ax.plot(*zip(*drawn), marker="o", color="C0")
            if k in chosen:
                ax.axvline(chosen[k], color="k", ls="--", lw=0.8, label="chosen")
                ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
            ax.set_xlabel(axis_labels.get(k, k))
            ax.set_ylabel(gamma_label)
        else:
            kx, ky = keys[:2]
            xs, ys = sorted({p[kx] for p in points}), sorted({p[ky] for p in points})
            grid = np.full((len(ys), len(xs)), np.nan)
            for p in points:
                if p.get("gamma") is not None:
                    grid[ys.index(p[ky]), xs.index(p[kx])] = p["gamma"]
            solved = grid[np.isfinite(grid)]
            mesh = ax.pcolormesh(np.arange(len(xs) + 1) - 0.5, np.arange(len(ys) + 1) - 0.5,
                                 grid, cmap="viridis_r", norm=LogNorm(
                                     solved.min(), solved.max())
                                 if solved.size and solved.max() > solved.min() else None)
            for (i, j), g in np.ndenumerate(grid):
                if np.isfinite(g):
                    ax.text(j, i, f"{g:.3g}", ha="center", va="center", fontsize=7,
                            color="w" if g > np.nanmedian(grid) else "k")
            if kx in chosen and ky in chosen and chosen[kx] in xs and chosen[ky] in ys:
                ax.add_patch(plt.Rectangle((xs.index(chosen[kx]) - 0.5,
                                            ys.index(chosen[ky]) - 0.5), 1, 1, fill=False,
                                           ec="r", lw=2))
            ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
            ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
            ax.set_xlabel(axis_labels.get(kx, kx))
            ax.set_ylabel(axis_labels.get(ky, ky))
            ax.grid(False)
            if solved.size:
                bar = fig.colorbar(mesh, ax=ax, label=f"{gamma_label}, logarithmic colour scale")
                if isinstance(mesh.norm, LogNorm):
                    ticks.label_log_colorbar(bar)
        ax.set_title(title)
        return _png(fig)
