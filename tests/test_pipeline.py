"""End to end: stages, caching granularity, outputs, failure leaves state untouched. The
tests that read no figure draw each as one pixel (quick_figures.py)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import suspctl
from suspctl.cli import app
from quick_figures import one_pixel_figures  # noqa: F401 (fixture)
from suspctl.errors import EXIT_BAD_INPUT, EXIT_COMPUTATION_FAILED, ExperimentError

runner = CliRunner()


def _run(*args):
    result = runner.invoke(app, list(args))
    return result


def _stages(stderr: str) -> dict[str, str]:
    """'stage item' → 'computed' | 'cached' from the CLI's stage lines."""
    out = {}
    for line in stderr.splitlines():
        m = re.match(r"\s+(\w+)\s+(.+): (computed|cached)(?: in .+)?$", line)
        if m:
            out[f"{m[1]} {m[2]}"] = m[3]
    return out


@pytest.mark.usefixtures("one_pixel_figures")  # drawn for real, and compared, below
def test_run_writes_the_four_outputs_and_second_run_computes_nothing(small_file):
    first = _run("run", str(small_file))
    assert first.exit_code == 0, first.stderr
    folder = Path("reports/small")
    for name in ("index.html", "report.pdf", "metrics.json"):
        assert (folder / name).stat().st_size > 0
    assert len(list((folder / "figures").glob("*.png"))) >= 4
    assert set(_stages(first.stderr).values()) == {"computed"}
    second = _run("run", str(small_file))
    assert second.exit_code == 0
    assert _stages(second.stderr) == {"report small": "cached"}  # upstream not even read


@pytest.mark.usefixtures("one_pixel_figures")
@pytest.mark.parametrize("override, recomputed", [
    ("inputs.bump.amplitude=0.05", {"simulate passive × bump", "simulate active × bump",
                                    "evaluate small", "report small"}),
    ("controllers.active.gain=[10000, 49655, -1896, 909]",
     {"synthesize active", "simulate active × bump", "simulate active × road",
      "evaluate small", "report small"}),
    ("evaluation.band_hz=[4, 9]", {"evaluate small", "report small"}),
    ("title=Another title", {"report small"}),
    ("controllers.active.label=Renamed", {"report small"}),
])
def test_set_recomputes_exactly_the_dependent_stages(small_file, override, recomputed):
    assert _run("run", str(small_file)).exit_code == 0
    result = _run("run", str(small_file), "--set", override, "--out", "reports/other")
    assert result.exit_code == 0, result.stderr
    stages = _stages(result.stderr)
    assert {k for k, v in stages.items() if v == "computed"} == recomputed


@pytest.mark.usefixtures("one_pixel_figures")
def test_a_set_variant_is_written_beside_the_book_report_and_records_its_overrides(small_file):
    assert _run("run", str(small_file)).exit_code == 0
    book = Path("reports/small/metrics.json").read_bytes()
    result = _run("run", str(small_file), "--set", "controllers.active.label=Renamed")
    assert result.exit_code == 0
    assert Path("reports/small/metrics.json").read_bytes() == book
    folder = Path(result.stdout.split("report: ")[1].strip())
    assert folder == Path("reports/variants/small/controllers.active.label=Renamed")
    m = json.loads((folder / "metrics.json").read_text())
    assert m["controllers"]["active"]["label"] == "Renamed"
    assert m["overrides"] == [{"key": "controllers.active.label", "value": "Renamed"}]
    html = (folder / "index.html").read_text()
    assert "Renamed" in html and "--set controllers.active.label = Renamed" in html
    assert "overrides" not in json.loads(book)


@pytest.mark.usefixtures("one_pixel_figures")
def test_vehicle_parameter_recomputes_everything(small_file):
    _run("run", str(small_file))
    stages = _stages(_run("run", str(small_file), "--set", "vehicle.params.ms=400").stderr)
    assert set(stages.values()) == {"computed"}


def test_stage_commands_and_force(small_file):
    result = _run("synthesize", str(small_file))
    assert result.exit_code == 0 and "active: given" in result.stdout
    result = _run("simulate", str(small_file))
    assert _stages(result.stderr)["synthesize active"] == "cached"
    result = _run("evaluate", str(small_file))
    assert "RMS z̈ (m/s²)" in result.stdout
    assert _stages(result.stderr)["simulate active × road"] == "cached"
    result = _run("evaluate", str(small_file), "--force")
    assert set(_stages(result.stderr).values()) == {"computed"}


def _strip_date(data: bytes) -> bytes:
    return re.sub(rb"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\+00:00", b"DATE", data)


def test_reports_are_deterministic_apart_from_the_date(small_file, tmp_path):
    """Also when one is drawn from the cache entries of its stages (``evaluate``, then
    ``run``) and the other with them: the store keeps the controllers' order (passive,
    then active, against the alphabet), so their colours and rows do not change."""
    _run("run", str(small_file), "--out", "a", "--cache-dir", str(tmp_path / "c1"))
    _run("evaluate", str(small_file), "--cache-dir", str(tmp_path / "c2"))
    _run("run", str(small_file), "--out", "b", "--cache-dir", str(tmp_path / "c2"))
    files = sorted(p.relative_to("a") for p in Path("a").rglob("*") if p.is_file())
    assert files == sorted(p.relative_to("b") for p in Path("b").rglob("*") if p.is_file())
    for rel in files:
        a, b = (Path("a") / rel).read_bytes(), (Path("b") / rel).read_bytes()
        if rel.suffix == ".pdf":  # the date sits in a compressed stream: compare its text
            a, b = _pdf_text(a), _pdf_text(b)
        assert _strip_date(a) == _strip_date(b), rel


def _pdf_text(data: bytes) -> bytes:
    """The PDF's streams decoded: Flate, binary or under ASCII85 (the end of line before
    ``endstream`` is left over after the compressed data, not stripped from it: a binary
    stream may end in bytes that look like white space)."""
    import base64
    import zlib

    out = b""
    for m in re.finditer(rb"stream\r?\n(.*?)endstream", data, re.S):
        raw = m[1]
        if raw.rstrip().endswith(b"~>"):
            raw = base64.a85decode(raw.rstrip()[:-2])
        try:
            out += zlib.decompressobj().decompress(raw)
        except zlib.error:
            out += raw
    return out


@pytest.mark.usefixtures("one_pixel_figures")
def test_metrics_json_contract(small_file):
    _run("run", str(small_file))
    m = json.loads(Path("reports/small/metrics.json").read_text())
    assert m["experiment"] == "small"
    assert {"suspctl_version", "code_fingerprint", "packages", "cpu", "kernels",
            "experiment_hash", "date"} <= set(m["provenance"])
    active = m["controllers"]["active"]
    assert active["type"] == "given_gain" and active["status"] == "given"
    cert = active["certificate"]
    assert cert["stable"] is True
    assert cert["hinf"]["rel_diff"] < 1e-6
    assert cert["h2"]["rel_diff"] < 1e-3
    assert set(m["runs"]) == {"passive", "active"}
    assert set(m["runs"]["active"]) == {"bump", "road"}
    assert m["runs"]["passive"]["bump"]["force"]["peak"] == 0.0
    assert m["comparisons"] == []


def test_published_rows_are_paired_with_reproduced(write_experiment, small_data):
    small_data["published"] = [
        {"quantity": "controllers.active.certificate.hinf.slicot", "value": 8.79,
         "source": "made up for the test", "rtol": 0.01},
        {"quantity": "runs.passive.bump.stroke.peak_ratio", "value": 10.0},
    ]
    metrics = suspctl.evaluate(write_experiment(small_data))
    first, second = metrics.comparisons
    assert first.status == "reproduced" and first.rel_diff < 0.01
    assert second.status == "not reproduced"
    assert second.reproduced == pytest.approx(
        metrics.runs["passive"]["bump"]["stroke"]["peak_ratio"])


def test_derived_ratio_of_two_metrics(write_experiment, small_data):
    small_data["evaluation"]["derived"] = [
        {"name": "delta", "numerator": "runs.active.bump.force.force_stroke_mean",
         "denominator": "runs.active.road.force.force_stroke_mean", "note": "test"}]
    small_data["published"] = [{"quantity": "derived.delta.value", "value": 1.0}]
    metrics = suspctl.evaluate(write_experiment(small_data))
    d = metrics.derived["delta"]
    bump = metrics.runs["active"]["bump"]["force"]["force_stroke_mean"]
    road = metrics.runs["active"]["road"]["force"]["force_stroke_mean"]
    assert bump != road
    assert (d.numerator, d.denominator) == (bump, road)
    assert d.value == pytest.approx(bump / road)
    assert metrics.comparisons[0].reproduced == pytest.approx(d.value)
    small_data["evaluation"]["derived"][0]["denominator"] = "runs.nothing"
    with pytest.raises(ExperimentError) as e:
        suspctl.evaluate(write_experiment(small_data))
    assert e.value.key == "evaluation.derived.0.denominator"


@pytest.mark.usefixtures("one_pixel_figures")
def test_claims_are_checked_and_reported(write_experiment, small_data):
    small_data["claims"] = [
        {"statement": "the active suspension lowers the body acceleration on the road",
         "source": "made up for the test",
         "checks": [{"left": "runs.active.road.body_acc.rms", "op": "<",
                     "right": "runs.passive.road.body_acc.rms"}]},
        {"statement": "it halves it", "checks": [
            {"left": "runs.active.road.body_acc.rms", "op": "<=",
             "right": "runs.passive.road.body_acc.rms", "scale": 0.5},
            {"left": "runs.active.road.stroke.peak_ratio", "op": "<", "right": 1.0}]},
    ]
    evaluation = suspctl.evaluate(write_experiment(small_data))
    first, second = evaluation.claims
    active = evaluation.runs["active"]["road"]["body_acc"]["rms"]
    passive = evaluation.runs["passive"]["road"]["body_acc"]["rms"]
    assert first.holds == (active < passive)
    assert second.checks[0].left_value == active and second.checks[0].right_value == passive
    assert second.holds == (active <= 0.5 * passive and second.checks[1].holds)
    folder = suspctl.report(write_experiment(small_data), out="claims")
    assert "Claims of the text, checked" in (folder / "index.html").read_text()
    small_data["claims"][1]["checks"][1]["left"] = "runs.active.road.nothing"
    with pytest.raises(ExperimentError) as e:
        suspctl.evaluate(write_experiment(small_data))
    assert e.value.key == "claims.1.checks.1.left"


def test_window_metrics_are_those_of_the_record_cut_to_the_window(write_experiment,
                                                                  small_data):
    small_data["evaluation"]["windows"] = {"late": [2.0, 4.0]}
    runs = suspctl.simulate(write_experiment(small_data))
    evaluation = suspctl.evaluate(write_experiment(small_data))
    run = runs["active"]["road"]
    late = (run.t >= 2.0) & (run.t <= 4.0)
    rms = np.sqrt(np.mean(run.signals["body_acc"][late] ** 2))
    window = evaluation.runs["active"]["road"]["windows"]["late"]
    assert window["body_acc"]["rms"] == pytest.approx(rms, rel=1e-12)
    assert window["body_acc"]["rms"] != evaluation.runs["active"]["road"]["body_acc"]["rms"]
    small_data["evaluation"]["windows"] = {"never": [9.0, 10.0]}
    assert "windows" not in evaluation.runs["active"]["bump"]  # 1 s long: not reached
    with pytest.raises(ExperimentError, match="no run reaches into the window"):
        suspctl.evaluate(write_experiment(small_data))


def _snapshot(root: Path) -> dict[str, bytes]:
    return {str(p): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.mark.usefixtures("one_pixel_figures")
def test_failing_run_leaves_cache_and_report_untouched(write_experiment, small_data, tmp_path):
    path = write_experiment(small_data)
    assert _run("run", str(path)).exit_code == 0
    cache, report = _snapshot(tmp_path / "cache"), _snapshot(Path("reports"))
    small_data["published"] = [{"quantity": "runs.passive.bump.nothing_here", "value": 1.0}]
    small_data["inputs"]["bump"]["amplitude"] = 0.07  # new simulations would be cached
    result = _run("run", str(write_experiment(small_data)))
    assert result.exit_code == EXIT_BAD_INPUT
    assert "published.0.quantity" in result.stderr and "nothing_here" in result.stderr
    assert _snapshot(tmp_path / "cache") == cache
    assert _snapshot(Path("reports")) == report


def test_diverging_simulation_is_one_clear_error(write_experiment, small_data, tmp_path):
    small_data["controllers"]["active"]["gain"] = [0.0, 0.0, 2e5, 0.0]  # destabilising
    result = _run("run", str(write_experiment(small_data)))
    assert result.exit_code == EXIT_COMPUTATION_FAILED
    assert "Traceback" not in result.stderr
    assert "controllers.active" in result.stderr and "divergence_bound" in result.stderr
    assert not (tmp_path / "cache").exists()


@pytest.mark.usefixtures("one_pixel_figures")
def test_python_api_runs_the_stages(small_file):
    designs = suspctl.synthesize(small_file)
    assert designs["passive"].status == "not_applicable"
    runs = suspctl.simulate(small_file, overrides=["simulation.dt=0.001"])
    assert runs["active"]["bump"].t[1] == pytest.approx(0.001)
    folder = suspctl.report(small_file, out="api_report")
    assert (folder / "metrics.json").exists()


@pytest.mark.usefixtures("one_pixel_figures")
def test_diff_flags_a_changed_metric(small_file):
    _run("run", str(small_file))
    a = Path("reports/small/metrics.json")
    same = _run("diff", str(a), str(a.parent))
    assert same.exit_code == 0 and "0 quantities differ" in same.stdout
    m = json.loads(a.read_text())
    m["runs"]["active"]["bump"]["body_acc"]["rms"] *= 1.01
    m["provenance"]["date"] = "another day"
    b = Path("changed.json")
    b.write_text(json.dumps(m))
    differs = _run("diff", str(a), str(b))
    assert differs.exit_code == 1
    assert "runs.active.bump.body_acc.rms" in differs.stdout
    assert "1 quantities differ" in differs.stdout
    assert _run("diff", str(a), str(b), "--rtol", "0.02").exit_code == 0


@pytest.mark.usefixtures("one_pixel_figures")
def test_list_cache_and_reproduce_all(small_file, write_experiment, small_data, tmp_path):
    folder = Path("exps")
    folder.mkdir()
    (folder / "small.yaml").write_text(small_file.read_text())
    listing = _run("list", "--experiments", str(folder))
    assert "small" in listing.stdout and "Small test experiment" in listing.stdout
    first = _run("reproduce-all", "--experiments", str(folder), "--out", "out")
    assert first.exit_code == 0, first.stderr
    assert "1 experiments: 1 computed, 0 cached, 0 failed" in first.stdout
    assert Path("out/index.html").exists() and Path("out/small/report.pdf").exists()
    again = _run("reproduce-all", "--experiments", str(folder), "--out", "out")
    assert "1 experiments: 0 computed, 1 cached, 0 failed" in again.stdout
    ls = _run("cache", "ls")  # the experiment's 8 and the index's PDF, kept once
    assert "9 entries" in ls.stdout and "index of out" in ls.stdout
    assert "removed 9 entries" in _run("cache", "clean").stdout


@pytest.mark.usefixtures("one_pixel_figures")
def test_text_from_experiment_files_is_escaped(write_experiment, small_data):
    small_data["title"] = "<script>alert(1)</script>"
    small_data["controllers"]["active"]["label"] = "K & <b>"
    _run("run", str(write_experiment(small_data)))
    html = Path("reports/small/index.html").read_text()
    assert "<script>alert" not in html and "&lt;script&gt;" in html
    assert "K &amp; &lt;b&gt;" in html


@pytest.mark.usefixtures("one_pixel_figures")
def test_ch1_passive_runs_end_to_end():
    import yaml

    from conftest import REPO
    from shortened import shortened

    path = Path("ch1_passive.yaml")  # its inputs cut to a fraction of a second
    path.write_text(yaml.safe_dump(shortened(REPO / "experiments" / "ch1_passive.yaml"),
                                   sort_keys=False, allow_unicode=True))
    folder = suspctl.run(path, out="ch1")
    m = json.loads((folder / "metrics.json").read_text())
    bump = m["runs"]["passive"]["bump"]
    run = suspctl.simulate(path)["passive"]["bump"]  # from the cache
    p = m["model_parameters"]
    static_deflection = (p["ms"] + p["mu"]) * 9.8 / p["kt"]  # x2max's default
    assert bump["stroke"]["peak_ratio"] == pytest.approx(
        np.max(np.abs(run.signals["stroke"])) / 0.1, rel=1e-12)
    assert bump["tire_deflection"]["peak_ratio"] == pytest.approx(
        np.max(np.abs(run.signals["tire_deflection"])) / static_deflection, rel=1e-12)
    assert m["controllers"]["passive"]["certificate"]["stable"]
    assert np.isfinite(m["runs"]["passive"]["iso_c"]["body_acc"]["iso2631_weighted_rms"])


def test_two_runs_sharing_one_cache_at_the_same_time_both_succeed(small_file, tmp_path):
    import subprocess
    import sys

    import os

    # the command line drawing one-pixel figures (quick_figures.py): no figure is read here
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [str(Path(__file__).parent), *filter(None, [os.environ.get("PYTHONPATH")])])}
    cmd = [sys.executable, "-m", "quick_figures", "run", str(small_file), "--quiet"]
    procs = [subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
             for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    assert json.loads(Path("reports/small/metrics.json").read_text())["experiment"] == "small"
    again = subprocess.run(cmd[:-1], capture_output=True, text=True, timeout=300, env=env)
    assert _stages(again.stderr) == {"report small": "cached"}
