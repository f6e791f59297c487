"""An experiment's report says things for people: no empty appendix heading when no design
has certificate detail, design statuses and signals in words, no heading repeated as its
table's caption. The figures are drawn as one pixel (quick_figures.py): no test here reads them."""

from __future__ import annotations

from pathlib import Path

from quick_figures import quick_figures  # noqa: F401 (fixture)
from suspctl.pipeline import api


def test_no_empty_appendix_and_statuses_in_words(small_file):
    html = (Path(api.run(small_file, out="reports/small")) / "index.html").read_text()
    # passive and a given gain: no LMI, no design table, no actuator detail
    assert "Appendix" not in html
    assert "not applicable" in html and "not_applicable" not in html
    assert "<caption>Provenance</caption>" not in html and "<h2>Provenance</h2>" in html
    # the gain in a table of its own, not a column squeezed among the designs' twelve
    designs = html.split("<caption>Designs</caption>")[1].split("</table>")[0]
    gains = html.split("<caption>Gains</caption>")[1].split("</table>")[0]
    assert "gain K" not in designs and "[10098, 49655, -1896, 909]" in gains
    # the constrained signals by kind and symbol, not by their keys
    ratios = html.split("Constraint ratios seen in simulation")[1].split("</table>")[0]
    assert "tire deflection, " in ratios and "tire_deflection" not in ratios


def test_an_lmi_design_has_its_appendix(small_file, small_data, write_experiment):
    small_data["controllers"]["active"] = {"type": "entire_hinf", "label": "H∞", "rho": 0.9}
    html = (Path(api.run(write_experiment(small_data, "lmi.yaml"), out="reports/lmi"))
            / "index.html").read_text()
    assert html.count("Appendix: certificate detail") == 1
    appendix = html.split("Appendix: certificate detail")[1].split("<h2>Provenance")[0]
    assert "LMI solves" in appendix
