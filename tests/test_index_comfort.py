"""The index's comparison of suspensions gives, beside each run's a_w, the comfort class
of ISO 2631-1 Annex C from that same a_w — on a stationary random road only, as each
experiment's own report does, and only when the experiment file says which inputs are.
The figures are drawn as one pixel (quick_figures.py): no test here reads them."""

from __future__ import annotations

import json
from pathlib import Path

from suspctl.config.loader import load_experiment
from suspctl.evaluation.iso2631_comfort import comfort_class
from quick_figures import quick_figures  # noqa: F401 (fixture)
from suspctl.pipeline import api
from suspctl.reporting.document import Table
from suspctl.reporting.index import index_document

COMFORT = "comfort (ISO 2631-1 Annex C)"


def _compared(doc) -> tuple[list[str], list[list]]:
    """The header and rows of the experiment's table under "Suspensions compared"."""
    (table,) = [b for b in doc.blocks
                if isinstance(b, Table) and b.header[:2] == ["suspension", "input"]]
    return table.header, table.rows


def test_comfort_class_beside_a_w_on_stationary_roads_only(small_file):
    folder = api.run(small_file, out="reports/small")
    m = json.loads((Path(folder) / "metrics.json").read_text())
    experiment = load_experiment(small_file)
    header, rows = _compared(index_document(Path("reports"), {"small": experiment}))
    col, a_w_col = header.index(COMFORT), header.index("ISO 2631 a_w (m/s²)")
    assert col == a_w_col + 1
    seen = set()
    for row in rows:
        label, key = row[0], row[1]
        (c,) = [c for c, t in m["controllers"].items() if t["label"] == label]
        a_w = m["runs"][c][key]["body_acc"]["iso2631_weighted_rms"]
        assert row[a_w_col] != "—"  # a_w is defined on both inputs
        expected = comfort_class(a_w) if key == "road" else "—"
        assert row[col] == expected, (label, key, row[col])
        seen.add(key)
    assert seen == {"bump", "road"}
    assert all(r[col] != "—" for r in rows if r[1] == "road")

    # Without the experiment file (or with another one) the index cannot know the kinds
    # of the inputs: no class rather than a guessed one (a column of none is left out).
    header, _ = _compared(index_document(Path("reports")))
    assert COMFORT not in header and "ISO 2631 a_w (m/s²)" in header
    other = load_experiment(small_file, ["inputs.road.seed=4"])
    header, _ = _compared(index_document(Path("reports"), {"small": other}))
    assert COMFORT not in header


def test_one_table_per_experiment_of_its_nominal_vehicle_runs(write_experiment, small_data):
    small_data["variants"] = {"heavy": {"ms": 400.0}}
    api.run(write_experiment(small_data), out="reports/small")
    doc = index_document(Path("reports"))
    headings = [b.text for b in doc.blocks if getattr(b, "level", None) == 3]
    assert "small (Sect. test)" in headings
    header, rows = _compared(doc)
    assert header[:2] == ["suspension", "input"] and "experiment" not in header
    assert {r[1] for r in rows} == {"bump", "road"}  # not bump@heavy: in the report itself
