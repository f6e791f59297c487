"""Every command of the command line on every shipped experiment, shortened as
tests/shortened.py says (inputs of a fraction of a second, given gains for the LMI
designs, two points a sweep parameter, four Monte Carlo samples). The experiments share
one cache: what two of them design alike (the Lemma 7.7 designs of the two Sect. 7.2
experiments) is synthesised once, as the content-hash keys of the cache intend."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from conftest import REPO
from quick_figures import quick_figures  # noqa: F401 (fixture)
from shortened import shortened
from suspctl.cli import app

EXPERIMENTS = sorted((REPO / "experiments").glob("*.yaml"))
runner = CliRunner()


def _ok(*args):
    result = runner.invoke(app, [str(a) for a in args])
    assert result.exit_code == 0, f"{args}: {result.stdout}{result.stderr}"
    return result


@pytest.mark.parametrize("path", EXPERIMENTS, ids=lambda p: p.stem)
def test_every_command_on_every_experiment(path, shared_cache, monkeypatch):
    monkeypatch.setenv("SUSPCTL_CACHE", str(shared_cache))
    data = shortened(path)
    short = Path(f"{data['name']}.yaml")
    short.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
    designs = _ok("synthesize", short).stdout
    assert all(name in designs for name in data["controllers"])
    assert _ok("simulate", short, "--quiet").stdout
    evaluated = _ok("evaluate", short, "--quiet").stdout.splitlines()
    runs = [line.split()[:2] for line in evaluated[1:]]
    assert {c for c, _ in runs} <= set(data["controllers"]) and runs
    assert "report: reports" in _ok("run", short, "--quiet").stdout
    folder = Path("reports") / data["name"]
    assert json.loads((folder / "metrics.json").read_text())["experiment"] == data["name"]
    assert "0 quantities differ" in _ok("diff", folder, folder).stdout
    assert data["name"] in _ok("cache", "ls").stdout


def test_the_whole_folder_the_listing_and_the_index(tmp_path):
    folder = Path("exps")
    folder.mkdir()
    for path in EXPERIMENTS[:3]:
        data = shortened(path)
        (folder / path.name).write_text(yaml.safe_dump(data, sort_keys=False,
                                                       allow_unicode=True))
    listing = _ok("list", "--experiments", folder).stdout.splitlines()
    assert listing[0].split() == ["file", "section", "title"]
    assert len({line.index(line.split()[1]) for line in listing[1:]}) == 1  # aligned
    done = _ok("reproduce-all", "--experiments", folder, "--out", "out", "--quiet").stdout
    assert "3 experiments: 3 computed" in done
    assert "0 published numbers" in done and "open out/index.html" in done
