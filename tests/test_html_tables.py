"""HTML tables: a long identifier (a quantity's path, an experiment's name) may break
after its separators, so its column does not push the table past the page; everything
stays escaped."""

from __future__ import annotations

from suspctl.reporting import document as d
from suspctl.reporting.html import breakable, render_html


def test_long_identifiers_break_after_their_separators_only():
    out = str(breakable("runs.passive.sine.heave.rms"))
    assert out == "runs.<wbr>passive.<wbr>sine.<wbr>heave.<wbr>rms"
    assert str(breakable("controllers.entire.gain.0.1")) == (
        "controllers.<wbr>entire.<wbr>gain.0.1")
    assert str(breakable("ch2_1_entire_hinf")) == "ch2_1_<wbr>entire_<wbr>hinf"
    assert str(breakable("2026-12-16T13:02:19+00:00")) == "2026-12-16T13:02:19+00:00"
    assert str(breakable("short_name 1.25e-05 a.b")) == "short_name 1.25e-05 a.b"


def test_table_cells_are_escaped_and_breakable():
    doc = d.Document("t")
    doc.add(d.Table(["quantity_of_the_experiment", "value"],
                    [["controllers.k244.lmi.margins<x>", d.Styled("not_a_verdict_at_all", "red")]]))
    html = render_html(doc)
    assert "controllers.<wbr>k244.<wbr>lmi.<wbr>margins&lt;x&gt;" in html
    assert "<x>" not in html
    assert "quantity_<wbr>of_<wbr>the_<wbr>experiment" in html
    assert "not_<wbr>a_<wbr>verdict_<wbr>at_<wbr>all" in html
