"""CI's report-diff: golden metrics, per-quantity tolerances, the cross-experiment index
(metrics and pages: the figures are drawn as one pixel, quick_figures.py)."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from conftest import REPO
from quick_figures import quick_figures  # noqa: F401 (fixture)
from suspctl.cli import app

runner = CliRunner()


def test_golden_diff_catches_a_perturbed_metric(small_file):
    exps = Path("exps")
    exps.mkdir()
    (exps / "small.yaml").write_text(small_file.read_text())
    assert runner.invoke(app, ["reproduce-all", "--experiments", "exps", "--out", "r"]).exit_code == 0
    assert runner.invoke(app, ["golden", "r", "g"]).exit_code == 0
    golden = Path("g/small/metrics.json")
    assert "provenance" not in json.loads(golden.read_text())
    tolerances = REPO / "reports" / "golden" / "tolerances.yaml"
    ok = runner.invoke(app, ["diff", "g", "r", "--tolerances", str(tolerances)])
    assert ok.exit_code == 0, ok.stdout
    m = json.loads(golden.read_text())
    m["runs"]["passive"]["bump"]["stroke"]["peak_ratio"] *= 1 + 1e-4
    golden.write_text(json.dumps(m))
    bad = runner.invoke(app, ["diff", "g", "r", "--tolerances", str(tolerances)])
    assert bad.exit_code == 1
    assert "small.runs.passive.bump.stroke.peak_ratio" in bad.stdout


def test_a_new_experiment_without_golden_metrics_is_a_difference(small_file):
    exps = Path("exps")
    exps.mkdir()
    (exps / "small.yaml").write_text(small_file.read_text())
    runner.invoke(app, ["reproduce-all", "--experiments", "exps", "--out", "r"])
    Path("g").mkdir()
    (Path("g") / "other").mkdir()
    (Path("g") / "other" / "metrics.json").write_text("{}")
    result = runner.invoke(app, ["diff", "g", "r"])
    assert result.exit_code == 1 and "(absent)" in result.stdout


def test_every_experiment_has_golden_metrics():
    names = {p.stem for p in (REPO / "experiments").glob("*.yaml")}
    golden = {p.parent.name for p in (REPO / "reports" / "golden").glob("*/metrics.json")}
    assert names == golden


def test_index_links_every_report_and_summarises(small_file):
    exps = Path("exps")
    exps.mkdir()
    (exps / "small.yaml").write_text(small_file.read_text())
    runner.invoke(app, ["reproduce-all", "--experiments", "exps", "--out", "r"])
    html = Path("r/index.html").read_text()
    assert '<a href="small/index.html">' in html and "Suspensions compared" in html
    assert Path("r/report.pdf").read_bytes().startswith(b"%PDF")


def test_tolerances_may_ignore_timings(tmp_path):
    from suspctl.reporting.diff import diff, load_tolerances

    path = tmp_path / "tol.yaml"
    path.write_text('"*": {rtol: 1.0e-6}\n"*.solve_time": ignore\n')  # last match wins
    tol = load_tolerances(path)
    a = {"x": {"solve_time": 1.0, "gamma": 2.0}}
    assert diff(a, {"x": {"solve_time": 5.0, "gamma": 2.0}}, tolerances=tol) == []
    assert [d.path for d in diff(a, {"x": {"solve_time": 5.0, "gamma": 2.1}},
                                 tolerances=tol)] == ["x.gamma"]
