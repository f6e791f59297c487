"""The invariant gate (suspctl check): each rule passes on a report that keeps it and
fails, naming the report, the rule and the path, on one that breaks it."""

from __future__ import annotations

import copy
import json

import pytest
from typer.testing import CliRunner

from suspctl.cli import app
from suspctl.reporting.invariants import (CROSS_CHECK_CEILING, QUADRATURE_CEILING,
                                          check_file, check_metrics)

runner = CliRunner()
METRICS = {
    "experiment": "x",
    "controllers": {
        "k": {"type": "entire_hinf", "status": "optimal", "gamma": 2.0,
              "lmi": {"holds": True, "margins": {"a": -1e-6}},
              "certificate": {
                  "stable": True, "achieved_within_gamma": True,
                  "hinf": {"slicot": 1.9, "sweep": 1.9, "rel_diff": 1e-12},
                  "h2": {"gramian": 3.0, "frequency_integral": 3.0003, "rel_diff": 1e-4},
                  "delayed": {"nominal": {"stable": True, "achieved_within_gamma": True}},
                  "variants": {"light": {"stable": True, "achieved_within_gamma": False}}}},
        "passive": {"type": "passive", "status": "not_applicable", "gamma": None,
                    "certificate": {"stable": True,
                                    "hinf": {"slicot": 5.0, "sweep": 5.0, "rel_diff": 0.0}}},
    },
    "comparisons": [
        {"quantity": "controllers.k.gamma", "published": 2.0, "reproduced": 2.01,
         "rel_diff": 0.005, "rtol": 0.01, "status": "reproduced", "note": ""},
        {"quantity": "controllers.passive.gamma", "published": 1.0, "reproduced": 2.0,
         "rel_diff": 1.0, "rtol": 0.05, "status": "not reproduced",
         "note": "the book's data differ"},
    ],
}


def _broken(change) -> list:
    m = copy.deepcopy(METRICS)
    change(m)
    return [(v.rule, v.path) for v in check_metrics(m)]


def test_a_report_that_keeps_every_rule_passes():
    """A variant outside what a design was made for is not held to its γ."""
    assert check_metrics(METRICS) == []


K = "controllers.k"


@pytest.mark.parametrize("change, rule, path", [
    (lambda m: m["controllers"]["k"]["lmi"].update(holds=False), "lmi", f"{K}.lmi.holds"),
    (lambda m: m["controllers"]["k"]["certificate"].update(stable=False), "certificate",
     f"{K}.certificate.stable"),
    (lambda m: m["controllers"]["k"]["certificate"].update(achieved_within_gamma=False),
     "certificate", f"{K}.certificate.achieved_within_gamma"),
    (lambda m: m["controllers"]["k"]["certificate"]["delayed"]["nominal"].update(
        achieved_within_gamma=False), "certificate",
     f"{K}.certificate.delayed.nominal.achieved_within_gamma"),
    (lambda m: m["controllers"]["k"]["certificate"]["hinf"].update(
        rel_diff=2 * CROSS_CHECK_CEILING), "cross-check", f"{K}.certificate.hinf.rel_diff"),
    (lambda m: m["controllers"]["k"]["certificate"]["h2"].update(
        rel_diff=2 * QUADRATURE_CEILING), "cross-check", f"{K}.certificate.h2.rel_diff"),
    (lambda m: m["controllers"]["passive"]["certificate"]["hinf"].update(rel_diff=1e-3),
     "cross-check", "controllers.passive.certificate.hinf.rel_diff"),
    (lambda m: m["comparisons"][1].update(note=" "), "published",
     "comparisons.1 (controllers.passive.gamma)"),
    (lambda m: m["comparisons"][0].update(status="not reproduced", note="x"), "published",
     "comparisons.0 (controllers.k.gamma)"),
    (lambda m: m["comparisons"][0].update(rel_diff=0.001), "published",
     "comparisons.0 (controllers.k.gamma)"),
])
def test_each_rule_fails_when_broken(change, rule, path):
    assert (rule, path) in _broken(change)


def _with_point(m: dict) -> dict:
    """The metrics with a sweep point h=0p02 holding a copy of design k."""
    m["sweep"] = {"points": {"h=0p02": {"values": {"h": 0.02}, "controllers": {
        "k": copy.deepcopy(m["controllers"]["k"])}, "runs": {"k": {}}}}}
    return m["sweep"]["points"]["h=0p02"]["controllers"]["k"]


P = "sweep.points.h=0p02.controllers.k"


@pytest.mark.parametrize("change, rule, path", [
    (lambda k: k["lmi"].update(holds=False), "lmi", f"{P}.lmi.holds"),
    (lambda k: k["certificate"]["delayed"]["nominal"].update(stable=False), "certificate",
     f"{P}.certificate.delayed.nominal.stable"),
    (lambda k: k["certificate"]["hinf"].update(rel_diff=1.0), "cross-check",
     f"{P}.certificate.hinf.rel_diff"),
])
def test_a_sweep_points_designs_are_held_to_the_same_rules(change, rule, path):
    assert _broken(lambda m: _with_point(m)) == []
    assert _broken(lambda m: change(_with_point(m))) == [(rule, path)]


def test_a_design_without_a_guarantee_is_not_held_to_one():
    assert _broken(lambda m: m["controllers"]["k"].update(status="given")
                   or m["controllers"]["k"]["lmi"].update(holds=False)) == []


def test_metrics_that_are_not_strict_json_fail(tmp_path):
    path = tmp_path / "r" / "metrics.json"
    path.parent.mkdir()
    path.write_text(json.dumps({**METRICS, "derived": {"d": {"value": float("nan")}}}))
    (violation,) = check_file(path)
    assert (violation.report, violation.rule) == ("r", "json") and "NaN" in violation.detail


def test_cli_exit_codes(tmp_path):
    """0 when every rule holds, 1 naming each violation, 2 when there is no report."""
    for name, holds in (("good", True), ("bad", False)):
        m = copy.deepcopy(METRICS)
        m["controllers"]["k"]["lmi"]["holds"] = holds
        (tmp_path / name / name).mkdir(parents=True)
        (tmp_path / name / name / "metrics.json").write_text(json.dumps(m))
    ok = runner.invoke(app, ["check", str(tmp_path / "good")])
    assert ok.exit_code == 0 and "1 reports checked: 0 violations" in ok.stdout
    bad = runner.invoke(app, ["check", str(tmp_path / "bad")])
    assert bad.exit_code == 1
    assert bad.stdout.startswith("bad: lmi: controllers.k.lmi.holds: is False")
    assert runner.invoke(app, ["check", str(tmp_path / "nothing")]).exit_code == 2
