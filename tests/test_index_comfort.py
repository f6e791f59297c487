"""The index's comparison of suspensions gives, beside each run's a_w, the comfort class
of ISO 2631-1 Annex C from that same a_w — on a stationary random road only, as each
experiment's own report does, and only when the experiment file says which inputs are."""

from __future__ import annotations

import json
from pathlib import Path

from suspctl.config.loader import load_experiment
from suspctl.evaluation.iso2631_comfort import comfort_class
from suspctl.pipeline import api
from suspctl.reporting.document import Table
from suspctl.reporting.index import index_document

COMFORT = "comfort (ISO 2631-1 Annex C)"


def _compared(doc) -> tuple[list[str], list[list]]:
    (table,) = [b for b in doc.blocks if isinstance(b, Table) and COMFORT in b.header]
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
        label, key = row[1], row[2]
        (c,) = [c for c, t in m["controllers"].items() if t["label"] == label]
        a_w = m["runs"][c][key]["body_acc"]["iso2631_weighted_rms"]
        assert row[a_w_col] != "—"  # a_w is defined on both inputs
        expected = comfort_class(a_w) if key == "road" else "—"
        assert row[col] == expected, (label, key, row[col])
        seen.add(key)
    assert seen == {"bump", "road"}
    assert all(r[col] != "—" for r in rows if r[2] == "road")

    # Without the experiment file (or with another one) the index cannot know the kinds
    # of the inputs: no class rather than a guessed one.
    _, rows = _compared(index_document(Path("reports")))
    assert {r[col] for r in rows} == {"—"}
    other = load_experiment(small_file, ["inputs.road.seed=4"])
    _, rows = _compared(index_document(Path("reports"), {"small": other}))
    assert {r[col] for r in rows} == {"—"}
