"""Every figure kind drawn with more controllers than one panel holds, vehicle variants
and a start-up spike: legends outside every axes, no more controllers in one axes than
the cap, one colour per controller, variants as bands, y limits not set by the spike,
and a unit on every y axis."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from suspctl.reporting import figures
from suspctl.reporting.figures import plt
from suspctl.vehicles.signals import Kind, Signal

N_CONTROLLERS = 13
CONTROLLERS = [f"c{i}" for i in range(N_CONTROLLERS)]
VARIANTS = ["light", "heavy"]
LABELS = {c: f"controller {c}" for c in CONTROLLERS}
LABELS.update({f"{c}@{v}": f"controller {c} ({v})" for c in CONTROLLERS for v in VARIANTS})
T = np.linspace(0, 5, 2001)
META = {"body_acc": Signal("body_acc", "z̈s", "m/s²", Kind.BODY_ACCELERATION),
        "stroke_front": Signal("stroke_front", "Δyf", "m", Kind.STROKE, 0.1),
        "stroke_rear": Signal("stroke_rear", "Δyr", "m", Kind.STROKE, 0.1)}


@pytest.fixture
def drawn(monkeypatch):
    """The matplotlib figure each call draws, kept open for inspection."""
    kept = []

    def keep(fig, laid_out=False):
        fig.canvas.draw()
        fig.uncropped = laid_out and figures.fits(fig)  # as _png decides
        if fig.uncropped:
            _inside(fig)
        _labels_clear_ticks(fig)  # here, in the figure's style: its ticks depend on it
        kept.append(fig)
        return b""

    monkeypatch.setattr(figures, "_png", keep)
    yield kept
    for fig in kept:
        plt.close(fig)


def _inside(fig):
    """A figure saved uncropped draws nothing beyond its edges (a pixel's tolerance)."""
    drawn = fig.get_tightbbox(fig.canvas.get_renderer())
    size = fig.get_size_inches()
    slack = 1 / fig.dpi
    assert drawn.x0 >= -slack and drawn.y0 >= -slack, "something drawn beyond the figure"
    assert drawn.x1 <= size[0] + slack and drawn.y1 <= size[1] + slack, \
        "something drawn beyond the figure"


def _labels_clear_ticks(fig):
    """No y label covers a tick label of its axes, or reaches above or below them (into
    the labels of the panels above and below it, or the title)."""
    renderer = fig.canvas.get_renderer()
    for ax in fig.axes:
        if ax.get_ylabel():
            label = ax.yaxis.label.get_window_extent(renderer)
            assert not any(label.overlaps(t.get_window_extent(renderer))
                           for t in ax.get_yticklabels() if t.get_text()), \
                f"the y label {ax.get_ylabel()!r} covers a tick label"
            box = ax.get_window_extent(renderer)
            assert box.y0 - 1 <= label.y0 and label.y1 <= box.y1 + 1, \
                f"the y label {ax.get_ylabel()!r} is longer than its axes are tall"
            assert not any(label.overlaps(other.get_window_extent(renderer))
                           for other in fig.axes if other is not ax), \
                f"the y label {ax.get_ylabel()!r} covers another axes"


def test_a_layout_that_changes_the_ticks_is_done_again():
    """Panels that the layout makes taller take finer steps (0.00, 0.05, 0.10 become
    −0.025, 0.000, …, 0.100): one tight_layout leaves their wider labels and the y labels
    beyond them too little room, and they reach beyond the figure's edge."""
    def panels(lay_out):
        with plt.rc_context(figures._STYLE):
            fig, grid = plt.subplots(4, 2, sharex=True, figsize=(9.9, 7.6))
            for ax in grid.flat:
                ax.plot([0, 5], [0.1003, -0.0257])
                ax.set_ylabel("zc (m)")
            lay_out(fig)
            fig.canvas.draw()
            left = fig.get_tightbbox(fig.canvas.get_renderer()).x0
        plt.close(fig)
        return left

    assert panels(lambda fig: fig.tight_layout()) < 0  # the case: one pass is not enough
    assert panels(figures._tight_layout) >= 0


def test_pinned_labels_and_freed_spines_draw_what_matplotlib_would():
    """The layout pins each axis label where matplotlib would place it and measures spines
    without their ticks where those add nothing: the same pixels as tight_layout leaving
    both to matplotlib, on stacked panels (the upper ones' x axes without tick labels,
    their ticks below the spine), a log axis with labelled minor ticks and a twin axis
    whose y label is on the right."""
    def drawn(lay_out):
        with plt.rc_context(figures._STYLE):
            fig, grid = plt.subplots(3, 1, sharex=True, figsize=(6, 6))
            grid[0].plot([0, 5], [0.012, 0.085])  # within a decade: minor ticks labelled
            grid[0].set_yscale("log")
            grid[0].set_ylabel("PSD (m²/Hz)")
            grid[1].plot([0, 5], [-0.1003, 0.0257])
            grid[1].set_ylabel("zc (m)")
            twin = grid[1].twinx()
            twin.plot([0, 5], [3e3, -2e3], color="C1")
            twin.set_ylabel("u (N)")
            grid[2].plot([0, 5], [12.0, -7.5])
            grid[2].set_xlabel("time (s)")
            lay_out(fig)
            fig.canvas.draw()
            pixels = np.asarray(fig.canvas.buffer_rgba()).copy()
        plt.close(fig)
        return pixels

    passes = []

    def own(fig):
        layout = fig.tight_layout
        fig.tight_layout = lambda: passes.append(layout())
        figures._tight_layout(fig)
        assert not any(axis.label.get_text() and axis._autolabelpos
                       for ax in fig.axes for axis in (ax.xaxis, ax.yaxis)
                       if axis.get_label_position() in ("left", "bottom")), "a label unpinned"

    def matplotlibs(fig):
        for _ in passes:
            fig.tight_layout()

    ours = drawn(own)
    assert len(passes) == 2  # the first pass changes the ticks, as in the reports
    np.testing.assert_array_equal(ours, drawn(matplotlibs))


def _legends(fig):
    return [a.get_legend() for a in fig.axes if a.get_legend()] + list(fig.legends)


def _check(fig, cap=figures.MAX_PER_PANEL):
    renderer = fig.canvas.get_renderer()
    boxes = [a.get_window_extent(renderer) for a in fig.axes]
    for legend in _legends(fig):
        box = legend.get_window_extent(renderer)
        assert not any(box.overlaps(b) for b in boxes), "a legend covers an axes"
    for ax in fig.axes:
        colours = {line.get_color() for line in ax.get_lines()} - {"k"}  # k: limits
        assert len(colours) <= cap
        assert ax.get_ylabel() == "" or "(" in ax.get_ylabel()  # a unit


def _response(i):
    spike = np.where(T < 0.01, -50.0, 0.0)
    return {"body_acc": np.sin(2 * np.pi * T + i) + spike,
            "stroke_front": 0.05 * np.sin(T + i), "stroke_rear": 0.04 * np.cos(T + i)}


def test_time_responses(drawn):
    runs = {c: _response(i) for i, c in enumerate(CONTROLLERS)}
    figures.time_responses(T, runs, LABELS, META, "Responses")
    (fig,) = drawn
    _check(fig)
    acc = fig.axes[0]
    assert acc.get_ylim()[0] > -5  # the start-up spike off scale, and said so
    assert any("off scale" in t.get_text() for t in acc.texts)
    (legend,) = fig.legends
    assert len(legend.get_texts()) == N_CONTROLLERS  # one entry a controller


def test_a_legend_below_too_wide_for_its_columns_takes_fewer(drawn):
    """Labels as long as Sect. 5.2's: three columns would reach beyond the figure."""
    names = ["S1: passive", "S2: standard ARC, ideal actuator",
             "S2: standard ARC, saturated at 4 N", "S3: constrained ARC, saturated at 4 N"]
    runs = {c: _response(i) for i, c in enumerate(names)}
    figures.time_responses(T, runs, {c: c for c in names}, META, "Responses")
    (fig,) = drawn  # drawn within the figure: checked by the fixture
    (legend,) = fig.legends
    assert legend._ncols < 3 and fig.get_size_inches()[0] == pytest.approx(7)
    long = {c: c * 6 for c in names}  # a label wider than the figure widens it
    figures.time_responses(T, runs, long, META, "Responses")
    assert drawn[1].get_size_inches()[0] > 7 and drawn[1].uncropped


def test_a_title_wider_than_the_figure_is_cropped_to(drawn):
    """Columns of more than MAX_PER_PANEL controllers, each titled with its controllers'
    names, wider than its axes: tight_layout ignores a title's width, the cropping
    does not."""
    runs = {c: _response(i) for i, c in enumerate(CONTROLLERS)}
    figures.time_responses(T, runs, {c: f"{c}: a long name" * 2 for c in CONTROLLERS}, META,
                           "Responses")
    assert not figures.fits(drawn[0]) and not drawn[0].uncropped
    figures.time_responses(T, {c: runs[c] for c in CONTROLLERS[:3]}, LABELS, META,
                           "Responses")
    assert figures.fits(drawn[1]) and drawn[1].uncropped


def test_many_signal_groups_go_in_two_columns_of_panels(drawn):
    """A full car's ten signal groups: two columns of five panels, each with its unit, the
    figure about as wide as tall (readable at a page's width), every axis labelled."""
    meta = {f"acc{i}": Signal(f"acc{i}", f"a{i}", "m/s²", Kind.BODY_ACCELERATION)
            for i in range(7)}
    meta.update({f"stroke{j}": Signal(f"stroke{j}", f"Δy{j}", "m", Kind.STROKE, 0.1)
                 for j in range(4)})
    meta.update({f"force{j}": Signal(f"force{j}", f"u{j}", "N", Kind.FORCE, 1000.0)
                 for j in range(4)})  # 7 + 2 groups: an odd count
    run = {n: np.sin(T + k) for k, n in enumerate(meta)}
    figures.time_responses(T, {"c0": run, "c1": run}, LABELS, meta, "Responses")
    (fig,) = drawn
    _check(fig)
    assert len(fig.axes) == 9
    columns = {round(a.get_position().x0, 2) for a in fig.axes}
    assert len(columns) == 2
    assert all(a.get_ylabel() for a in fig.axes)
    width, height = fig.get_size_inches()
    assert 0.7 < width / height < 1.6
    bottoms = [min(fig.axes, key=lambda a: a.get_position().y0 if round(
        a.get_position().x0, 2) == x else 9) for x in columns]
    assert all(a.get_xlabel() == "time (s)" for a in bottoms)
    # their differences, where two controllers coincide, the same way
    near = {n: x + 1e-4 * np.sin(40 * T) for n, x in run.items()}
    figures.differences(T, {"c0": run, "c1": near}, LABELS, meta, "Differences",
                        [(p, "c1", "c0") for p in range(9)])
    fig = drawn[-1]
    _check(fig)
    assert len(fig.axes) == 9 and len({round(a.get_position().x0, 2) for a in fig.axes}) == 2
    assert all(a.get_ylabel().startswith("Δ ") for a in fig.axes)


def test_many_law_signals_go_in_two_columns(drawn):
    curves = {c: {f"state {k} (m)": np.sin(T + k) for k in range(8)} for c in CONTROLLERS[:2]}
    figures.states(T, curves, LABELS, "Signals")
    (fig,) = drawn
    _check(fig)
    assert len(fig.axes) == 8 and len({round(a.get_position().x0, 2) for a in fig.axes}) == 2


def test_law_signals_lying_on_another_say_so_and_every_law_is_in_the_legend(drawn):
    curves = {"c0": {"s (m/s)": np.sin(T), "θ (kg)": 300 + T},
              "c1": {"s (m/s)": np.sin(T), "θ (kg)": 320 - T},
              "c2": {"s (m/s)": np.sin(T), "θ (kg)": 300 + T},
              "c3": {"e (m)": np.cos(T)}}  # drawn in a panel of its own only
    figures.states(T, curves, LABELS, "Signals")
    (fig,) = drawn
    _check(fig)
    texts = [t.get_text() for lg in _legends(fig) for t in lg.get_texts()]
    assert texts == ["controller c0", "controller c1\n(lies on controller c0 in s (m/s))",
                     "controller c2\n(lies on controller c0)", "controller c3"]


def test_a_y_label_longer_than_its_panel_is_broken_into_lines(drawn):
    curves = {"c0": {f"force error e1,{k} = F{k} − Fa{k} (N)": np.sin(T + k)
                     for k in range(1, 13)}}
    figures.states(T, curves, LABELS, "Signals")
    (fig,) = drawn
    assert all("\n" in ax.get_ylabel() for ax in fig.axes)  # and each fits: the fixture


@pytest.mark.parametrize("panels", [6, 12])
def test_a_broken_y_label_beside_narrow_ticks_stays_in_the_figure_and_off_other_axes(
        drawn, panels):
    """The column's y labels sit beyond its widest tick labels (1350.010): a label of two
    lines beside narrow ones (5.0) needs more room than the layout gave it, on the
    figure's left and, in two columns of panels, between them."""
    signals = {f"estimate M̂{k} (kg)" if k % 2 else f"force error eF{k} = F{k} − F̄{k}d (N)":
               1350 + 0.01 * np.sin(T) if k % 2 else 5 * np.sin(T + k) for k in range(panels)}
    figures.states(T, {"c0": signals}, LABELS, "Signals")
    (fig,) = drawn
    assert fig.uncropped and any("\n" in ax.get_ylabel() for ax in fig.axes)


def test_a_law_lying_on_another_in_many_panels_has_them_counted():
    panels = [f"u{k} (m)" for k in range(4)]
    curves = {"c0": {n: np.sin(T + k) for k, n in enumerate(panels)},
              "c1": {n: np.sin(T + k) + (k == 3) for k, n in enumerate(panels)}}
    assert figures._lying_on(curves, panels, LABELS) == {
        "c1": "lies on controller c0 in 3 of its 4 panels"}


def test_frequency_responses_group_variants(drawn):
    f = np.logspace(-1, 2, 200)
    sigma = {k: np.abs(np.sin(f + i)) + 1 for i, k in enumerate(
        [c for c in CONTROLLERS] + [f"{c}@{v}" for c in CONTROLLERS for v in VARIANTS])}
    figures.frequency_responses(f, sigma, LABELS, [4, 8], "z̈s", "m/s²", "żr", "m/s")
    (fig,) = drawn
    _check(fig)
    entries = sum(len(lg.get_texts()) for lg in _legends(fig))
    assert entries == N_CONTROLLERS + len(fig.axes) // 2  # controllers + "band" per row
    assert fig.axes[0].get_ylabel().endswith("(m/s²)/(m/s)")
    assert len(fig.axes[0].collections) >= figures.MAX_PER_PANEL // 2  # variant bands
    # the 4-8 Hz band shaded on the whole range only, not over the whole zoom on it
    assert len(fig.axes[0].patches) == 1 and len(fig.axes[1].patches) == 0


def test_psds(drawn):
    f = np.linspace(0, 50, 300)
    curves = {c: SimpleNamespace(f_hz=f, estimated=1 / (1 + f) + i, analytic=1 / (1 + f) + i)
              for i, c in enumerate(CONTROLLERS)}
    figures.psds(curves, LABELS, "iso", "z̈s", "m/s²")
    (fig,) = drawn
    _check(fig)


def test_chunks_are_even_and_capped():
    chunks = figures._chunks(CONTROLLERS, 8)
    assert [len(c) for c in chunks] == [7, 6]
    assert sum(chunks, []) == CONTROLLERS


def test_coinciding_responses_get_a_figure_of_their_differences(drawn):
    base = _response(0)
    near = {n: x + 0.001 * np.sin(40 * T) for n, x in base.items()}  # 0.1 % of the range
    runs = {"c0": base, "c1": _response(2), "c2": near}
    pairs = figures.coinciding_pairs(T, runs, META)
    assert pairs == [(0, "c2", "c0"), (1, "c2", "c0")]  # both panels; c1 lies on nothing
    figures.differences(T, runs, LABELS, META, "Differences", pairs)
    (fig,) = drawn
    _check(fig)
    body = fig.axes[0]
    line = body.get_lines()[0]  # the difference (through its envelope if T is long)
    np.testing.assert_allclose(line.get_ydata(), 0.001 * np.sin(40 * line.get_xdata()),
                               atol=1e-15)
    assert body.get_ylabel() == "Δ z̈s (m/s²)"
    (legend,) = fig.legends
    assert [t.get_text() for t in legend.get_texts()] == ["controller c2 − controller c0"]


def test_identical_responses_are_told_apart_from_coinciding_ones():
    base = _response(0)
    near = {n: x + 0.001 * np.sin(40 * T) for n, x in base.items()}
    runs = {"c0": base, "c1": {n: x.copy() for n, x in base.items()}, "c2": near}
    pairs = figures.coinciding_pairs(T, runs, META)
    assert {(c, ref) for _, c, ref in pairs} == {("c1", "c0"), ("c2", "c0")}
    assert figures.identical(runs, META, pairs) == [("c1", "c0")]


def test_distinct_responses_have_no_differences():
    runs = {c: _response(i) for i, c in enumerate(CONTROLLERS[:3])}
    assert figures.coinciding_pairs(T, runs, META) == []


def test_a_frequency_response_lying_on_another_says_so(drawn):
    f = np.logspace(-1, 2, 200)
    sigma = {"c0": 2 + np.sin(f), "c1": 2 + np.cos(f), "c2": 2 + np.sin(f)}
    figures.frequency_responses(f, sigma, LABELS, [4, 8], "x1 / limit", "–", "żr", "m/s")
    (fig,) = drawn
    texts = [t.get_text() for lg in _legends(fig) for t in lg.get_texts()]
    assert texts == ["controller c0", "controller c1",
                     "controller c2\n(lies on controller c0)"]
    assert fig.axes[0].get_ylabel().endswith("x1 / limit (1/(m/s))")


def test_weighted_psds(drawn):
    f = np.linspace(0, 50, 300)
    curves = {c: SimpleNamespace(f_hz=f, psd=1 / (1 + f) + i) for i, c in enumerate(CONTROLLERS)}
    figures.weighted_psds(curves, LABELS, "iso", "z̈s")
    (fig,) = drawn
    _check(fig)
    assert fig.axes[-1].get_ylabel() == "|Wk| (–)"


def test_search_map_labels_its_axes_with_units(drawn):
    points = [{"alpha": a, "beta2": b, "gamma": 1 + a * b} for a in (1, 10) for b in (1, 10, 100)]
    figures.search_map(points, ["alpha", "beta2"], {"alpha": 1, "beta2": 1}, "search",
                       {"alpha": "α (1/s)", "beta2": "β2 (1/s)"}, "γ (1/s)")
    (fig,) = drawn
    heat, bar = fig.axes
    assert (heat.get_xlabel(), heat.get_ylabel()) == ("α (1/s)", "β2 (1/s)")
    assert bar.get_ylabel().startswith("γ (1/s)")
    labels = [t.get_text() for t in bar.get_yticklabels() + bar.get_yticklabels(minor=True)
              if t.get_text()]
    assert labels and not any("$" in t for t in labels)  # plain text, not mathtext


def test_a_quiet_tail_does_not_make_distinct_transients_coincide():
    from suspctl.reporting.coincidence import references

    t = np.linspace(0, 30, 30001)  # a 1 s transient, then 29 s at rest
    pulse = np.exp(-3 * t) * np.sin(2 * np.pi * 2 * t)
    curves = {"a": pulse, "b": 1.2 * pulse, "c": pulse + 0.002 * np.exp(-3 * t)}
    # over the whole record b's r.m.s. distance from a is 0.8 % of the range; while the
    # panel moves it is 4 %: distinct. c stays within 0.2 %: it lies on a.
    assert references(curves) == {"c": "a"}


def test_a_frequency_response_apart_in_the_band_zoom_does_not_lie_on_another(drawn):
    f = np.logspace(-1, 2, 400)
    peaked = 2 + np.sin(f) + 50 * np.exp(-((f - 20) / 2) ** 2)  # the peak sets the range
    in_band = (f >= 4) & (f <= 8)
    sigma = {"c0": peaked, "c1": peaked + 0.3 * in_band}  # 0.6 % overall, 13 % in the band
    figures.frequency_responses(f, sigma, LABELS, [4, 8], "z̈s", "m/s²", "żr", "m/s")
    (fig,) = drawn
    texts = [t.get_text() for lg in _legends(fig) for t in lg.get_texts()]
    assert texts == ["controller c0", "controller c1"]

