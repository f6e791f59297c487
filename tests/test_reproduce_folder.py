"""A folder of experiments through an executor: reproduce-all with a process pool writes
the metrics and the cache entries that running the experiments one by one writes, and an
experiment that fails ends alone. No test reads a figure: each is drawn as one pixel, here
and by the workers (quick_figures.py)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from conftest import REPO
from quick_figures import one_pixel_workers, quick_figures  # noqa: F401 (fixtures)
from shortened import shortened
from suspctl.cache import Cache
from suspctl.cli import app

FOLDER = ("ch1_passive", "ch2_1_entire_hinf", "ch6_2_sampling_sweep")
"""A plain experiment, one with an LMI design (shortened to a given gain) and a sweep."""
ROADS = ("bump", "iso_c")
"""The inputs each experiment keeps (those it has): one transient, one random road; each
more input adds its figures to every report and nothing to what the executors do."""
DATE = re.compile(r'"date": "[^"]*"')
pytestmark = pytest.mark.usefixtures("one_pixel_workers")


def _folder(path: Path, names=FOLDER) -> Path:
    path.mkdir()
    for name in names:
        data = shortened(REPO / "experiments" / f"{name}.yaml")
        data["inputs"] = {k: v for k, v in data["inputs"].items() if k in ROADS}
        (path / f"{name}.yaml").write_text(yaml.safe_dump(data, sort_keys=False,
                                                          allow_unicode=True))
    return path


def _reproduce(folder: Path, out: str, cache: str, *options: str):
    return CliRunner().invoke(app, ["reproduce-all", "--experiments", str(folder), "--out", out,
                                    "--cache-dir", cache, *options])


def test_a_process_pool_writes_the_metrics_and_entries_of_a_serial_run(tmp_path):
    folder = _folder(tmp_path / "exps")
    serial = _reproduce(folder, "serial", "cache_serial")
    pooled = _reproduce(folder, "pooled", "cache_pooled", "--executor", "processes",
                        "--jobs", "2")
    for result in (serial, pooled):
        assert result.exit_code == 0, result.stdout + result.stderr
        assert "3 experiments: 3 computed, 0 cached, 0 failed" in result.stdout
    for name in FOLDER:  # byte for byte, but for the date the report was written
        a = (tmp_path / "serial" / name / "metrics.json").read_text()
        b = (tmp_path / "pooled" / name / "metrics.json").read_text()
        assert DATE.sub("", a) == DATE.sub("", b), name
    assert (tmp_path / "pooled" / "index.html").is_file()
    entries = [{(e.stage, e.key) for e in Cache(tmp_path / c).entries()}
               for c in ("cache_serial", "cache_pooled")]
    assert entries[0] == entries[1]
    assert {stage for stage, _ in entries[0]} >= {"synthesize", "simulate", "evaluate",
                                                   "report"}
    again = _reproduce(folder, "pooled", "cache_pooled", "--executor", "processes",
                       "--jobs", "2")
    assert "3 experiments: 0 computed, 3 cached, 0 failed" in again.stdout


def test_a_failing_experiment_ends_alone_and_is_named(tmp_path):
    folder = _folder(tmp_path / "exps", FOLDER[:2])
    data = yaml.safe_load((folder / "ch1_passive.yaml").read_text())
    data["simulation"]["divergence_bound"] = 1e-9  # every run leaves the bound at once
    (folder / "ch1_passive.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    result = _reproduce(folder, "pooled", "cache", "--executor", "processes", "--jobs", "2")
    assert result.exit_code == 3, result.stdout + result.stderr
    assert "2 experiments: 1 computed, 0 cached, 1 failed (ch1_passive.yaml)" in result.stdout
    assert "ch1_passive.yaml" in result.stderr
    assert (tmp_path / "pooled" / "ch2_1_entire_hinf" / "metrics.json").is_file()
    assert not (tmp_path / "pooled" / "ch1_passive").exists()


def test_an_experiment_waits_for_the_one_whose_design_it_takes(tmp_path, small_data):
    """a.yaml takes b.yaml's design: b ends first and the design is computed once, though
    a comes first in the folder and two workers are free."""
    folder = tmp_path / "exps"
    folder.mkdir()
    small_data["inputs"] = {"bump": small_data["inputs"]["bump"]}
    taker = {**small_data, "name": "a",
             "controllers": {"taken": {"type": "from_experiment", "experiment": "b.yaml",
                                       "controller": "active"}}}
    for name, data in (("a", taker), ("b", {**small_data, "name": "b"})):
        (folder / f"{name}.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    result = _reproduce(folder, "pooled", "cache", "--executor", "processes", "--jobs", "2")
    assert result.exit_code == 0, result.stdout + result.stderr
    said = result.stderr.splitlines()
    assert said[0].startswith("[1/2]") and said[0].endswith("b.yaml")
    assert sum("synthesize active: computed" in " ".join(line.split())
               for line in said) == 1
