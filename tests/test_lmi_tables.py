"""The report's LMI tables do not depend on whether a design came from the cache (its
dicts' keys sorted) or was just computed (in the order the LMIs list them), and name each
block in words, not by its key in metrics.json."""

from __future__ import annotations

import json
from types import SimpleNamespace

import pytest

from conftest import REPO
from suspctl.reporting.content import _lmi_tables
from suspctl.reporting.lmi_blocks import block_name


def _evaluation(margins: dict) -> SimpleNamespace:
    lmi = SimpleNamespace(solver="CLARABEL", message="", holds=True, margins=margins)
    return SimpleNamespace(controllers={"k": SimpleNamespace(lmi=lmi)})


def test_lmi_blocks_are_listed_alike_fresh_and_cached():
    fresh = {"P_positive": -3e-4, "force_2": -1.8e-4, "force_10": -1.7e-4, "H_inf": -2e-5}
    cached = dict(sorted(fresh.items()))
    assert list(fresh) != list(cached)
    tables = [_lmi_tables(_evaluation(m), {"k": "designed"}, {})[1] for m in (fresh, cached)]
    assert tables[0].rows == tables[1].rows
    assert [row[1] for row in tables[0].rows] == ["H_inf", "P > 0", "|u2| ≤ umax",
                                                  "|u10| ≤ umax"]


@pytest.mark.parametrize("key, words", [
    ("constraint_z2_1_6_69[ms=873,mu=104]", "|z2,1| ≤ 1 (6.69), at ms = 873 kg, mu = 104 kg"),
    ("stroke_7_34_3", "|stroke 3| ≤ limit (7.34)"),
    ("bounded_real_3_47", "bounded real lemma (3.47)"),
    ("peak_z2_2_12", "|z2,2| ≤ 1, vertex pairs 1–2 and 2–1"),
    ("peak_u_1", "|u| ≤ umax, vertex 1"),
    ("strip_left_slack", "poles right of the strip's left edge, the relaxation's slack"),
    ("trace_S2", "Tr S2 < γ²"),
    ("Q_positive", "Q > 0"),
])
def test_a_block_is_named_by_what_it_imposes(key, words):
    assert block_name(key, {"ms": "kg", "mu": "kg"}) == words


def _margin_keys(tree) -> set[str]:
    if isinstance(tree, dict):
        return set().union(*(set(v) if k == "margins" and isinstance(v, dict)
                             else _margin_keys(v) for k, v in tree.items()))
    if isinstance(tree, list):
        return set().union(*(_margin_keys(v) for v in tree))
    return set()


def test_every_block_the_shipped_experiments_certify_has_words():
    keys = set().union(*(_margin_keys(json.loads(p.read_text()))
                         for p in (REPO / "reports" / "golden").glob("*/metrics.json")))
    assert len(keys) > 50
    unnamed = {k for k in keys if "_" in block_name(k, {})}
    assert not unnamed
