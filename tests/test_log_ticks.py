"""Log axes of the report's figures are labelled in plain text ("10⁻²", "2×10⁰"), not mathtext."""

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
