"""suspctl compare: the inputs that differ between two experiments (or two reports), then
every metric that differs with its relative difference; mismatched kinds refused. No
test reads a figure: each is drawn as one pixel (quick_figures.py)."""

from __future__ import annotations

from typer.testing import CliRunner

from quick_figures import quick_figures  # noqa: F401 (fixture)
from suspctl.cli import app
from suspctl.errors import EXIT_BAD_INPUT
from suspctl.pipeline import api
from suspctl.pipeline.compare import compare

runner = CliRunner()


def test_two_experiments_differ_in_the_key_set_and_in_what_it_moves(small_file, tmp_path):
    cache = tmp_path / "cache"
    found = compare(small_file, small_file, cache_dir=cache,
                    overrides_b=["vehicle.params.ms=400"])
    assert [(d.path, d.b) for d in found.inputs] == [("vehicle.params.ms", 400.0)]
    moved = {d.path: d for d in found.metrics}
    rms = "runs.passive.bump.body_acc.rms"
    assert rms in moved and moved[rms].b < moved[rms].a  # a heavier body, less acceleration
    assert len(found.metrics) < found.compared
    same = compare(small_file, small_file, cache_dir=cache)
    assert same.inputs == [] and same.metrics == []


def test_two_reports_and_the_refusals(small_file, tmp_path):
    cache = tmp_path / "cache"
    one = api.report(small_file, out=tmp_path / "r" / "a", cache_dir=cache)
    two = api.report(small_file, out=tmp_path / "r" / "b", cache_dir=cache,
                     overrides=["limits.force_max=1000"])
    found = compare(one, two)
    assert [d.path for d in found.inputs] == ["overrides.0.key", "overrides.0.value"]
    assert any(d.path.endswith("force.peak_ratio") for d in found.metrics)
    done = runner.invoke(app, ["compare", str(one), str(two)])
    assert done.exit_code == 0 and "inputs: 2 differ" in done.stdout
    for a, b in ((small_file, one), (tmp_path / "r", two)):
        refused = runner.invoke(app, ["compare", str(a), str(b)])
        assert refused.exit_code == EXIT_BAD_INPUT and "compare" in refused.stderr
