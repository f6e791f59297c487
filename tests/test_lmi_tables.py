"""The report's LMI tables do not depend on whether a design came from the cache (its
dicts' keys sorted) or was just computed (in the order the LMIs list them)."""

from __future__ import annotations

from types import SimpleNamespace

from suspctl.reporting.content import _lmi_tables


def _evaluation(margins: dict) -> SimpleNamespace:
    lmi = SimpleNamespace(solver="CLARABEL", message="", holds=True, margins=margins)
    return SimpleNamespace(controllers={"k": SimpleNamespace(lmi=lmi)})


def test_lmi_blocks_are_listed_alike_fresh_and_cached():
    fresh = {"P_positive": -3e-4, "force_2": -1.8e-4, "force_10": -1.7e-4, "H_inf": -2e-5}
    cached = dict(sorted(fresh.items()))
    assert list(fresh) != list(cached)
    tables = [_lmi_tables(_evaluation(m), {"k": "designed"})[1] for m in (fresh, cached)]
    assert tables[0].rows == tables[1].rows
    assert [row[1] for row in tables[0].rows] == ["H_inf", "P_positive", "force_2", "force_10"]
