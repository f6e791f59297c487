"""How report figures are drawn: log axes labelled in plain text ("10⁻²", "2×10⁰"), not
mathtext; long records through their envelope."""

import numpy as np

from suspctl.reporting.figures import plt


def test_log_axes_label_decades_and_subdecades_in_plain_text():
    fig, (wide, narrow) = plt.subplots(1, 2)
    wide.loglog(np.geomspace(1e-2, 1e2, 50), np.geomspace(1, 10, 50))
    narrow.semilogx(np.geomspace(2, 8, 20), np.arange(20))
    fig.canvas.draw()
    majors = [t.get_text() for t in wide.get_xticklabels()]
    minors = [t.get_text() for t in narrow.get_xticklabels(minor=True) if t.get_text()]
    plt.close(fig)
    assert {"10⁻²", "10⁻¹", "10⁰", "10¹", "10²"} <= set(majors)
    assert "2×10⁰" in minors and "6×10⁰" in minors
    assert not any("$" in label for label in majors + minors)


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
