"""How report figures are drawn: log axes labelled in plain text ("10⁻²", "2×10⁻¹"), not
mathtext, and by the numbers themselves where they span less than two decades (2, 6);
long records through their envelope."""

import numpy as np

from suspctl.reporting.figures import plt


def test_log_axes_label_decades_and_subdecades_in_plain_text():
    fig, (wide, narrow, sub) = plt.subplots(1, 3, figsize=(15, 3))
    wide.loglog(np.geomspace(1e-2, 1e2, 50), np.geomspace(1, 10, 50))
    narrow.semilogx(np.geomspace(2, 8, 20), np.arange(20))
    sub.semilogx(np.geomspace(0.15, 1e2, 20), np.arange(20))
    sub.set_xlim(0.15, 0.9)
    fig.canvas.draw()
    majors = [t.get_text() for t in wide.get_xticklabels()]
    minors = [t.get_text() for t in narrow.get_xticklabels(minor=True) if t.get_text()]
    tenths = [t.get_text() for t in sub.get_xticklabels(minor=True) if t.get_text()]
    plt.close(fig)
    assert {"10⁻²", "10⁻¹", "10⁰", "10¹", "10²"} <= set(majors)
    assert "2" in minors and "6" in minors
    assert "0.2" in tenths and not any("×" in label for label in minors + tenths)
    assert not any("$" in label for label in majors + minors + tenths)


def test_a_long_record_is_drawn_through_its_envelope_with_exact_peaks():
    from suspctl.reporting.figures import ENVELOPE_BINS, _envelope

    t = np.arange(60_001) * 1e-3
    y = np.sin(7 * t) + 0.3 * np.random.default_rng(0).standard_normal(t.size)
    te, ye = _envelope(t, y)
    assert te.size <= 2 * ENVELOPE_BINS + 2 and np.all(np.diff(te) > 0)
    assert ye.max() == y.max() and ye.min() == y.min()
    assert te[0] == t[0] and te[-1] == t[-1]
    short = t[:2 * ENVELOPE_BINS]
    assert _envelope(short, np.sin(short))[0] is short


def test_axes_build_only_the_ticks_within_their_view_and_draw_the_same():
    """matplotlib's locators give ticks beyond each end of the view (a decade each way,
    with its minor ticks, on a log axis) and it builds a tick for each; the report's
    scales give only those within the view, and the ticks drawn are matplotlib's own."""
    from matplotlib.ticker import AutoLocator, LogLocator

    def draw(own):
        fig, (lin, log) = plt.subplots(1, 2)
        lin.plot([0.13, 0.87], [-3.1, 7.7])
        log.loglog(np.geomspace(0.3, 70, 50), np.geomspace(2e-3, 5, 50))
        if not own:
            lin.xaxis.set_major_locator(AutoLocator())
            lin.yaxis.set_major_locator(AutoLocator())
            for axis in (log.xaxis, log.yaxis):
                axis.set_major_locator(LogLocator())
                axis.set_minor_locator(LogLocator(subs="auto"))
        fig.canvas.draw()
        out = []
        for ax in (lin, log):
            for axis, scale in ((ax.xaxis, ax.get_xscale()), (ax.yaxis, ax.get_yscale())):
                f = np.log10 if scale == "log" else (lambda x: x)
                lo, hi = sorted(f(np.asarray(axis.get_view_interval())))
                locs = f(np.concatenate([axis.get_majorticklocs(), axis.get_minorticklocs()]))
                inside = (locs >= lo - 1e-9 * (hi - lo)) & (locs <= hi + 1e-9 * (hi - lo))
                labels = [(t.get_position(), t.get_text()) for t in axis.get_ticklabels()
                          if lo <= f(t.get_position()[axis.axis_name == "y"]) <= hi]
                out.append((bool(inside.all()), labels))
        plt.close(fig)
        return out

    ours, matplotlibs = draw(True), draw(False)
    assert all(inside for inside, _ in ours)
    assert not all(inside for inside, _ in matplotlibs)  # the case: it gives more
    assert [labels for _, labels in ours] == [labels for _, labels in matplotlibs]
