"""Benchmark of reproduce-all on two worker processes against one after another (run:
make benchmark). Not a timed test: it reports.

The folder is every shipped experiment shortened as the command-line tests shorten them
(tests/shortened.py: inputs cut to 0.3 s, LMI designs replaced by a given gain, a sweep
kept to two values a parameter, a Monte Carlo run to four samples), so that it runs in
minutes; each run starts from an empty cache. The measure is wall time (the CPU time of
the calling process leaves out its workers'); the CPU seconds of the process and its
workers are reported beside it, which tells a machine without a free core from a pool
that does not divide the work. The pool runs first, so that compiling the kernels, when
they are not in their on-disk cache yet, counts against it. The goal, "about half" the
serial wall time, is 1.8× faster: two processes, less the longest experiment's tail; it is
met only on a machine with its second core free.
"""

from __future__ import annotations

import resource
import sys
import time
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from suspctl.cli import app

REPO = Path(__file__).parents[1]
sys.path.insert(0, str(REPO / "tests"))
from shortened import shortened  # noqa: E402 (the tests' shortening, shared)

WALL: dict[str, float] = {}
CPU: dict[str, float] = {}


def _cpu() -> float:
    """CPU seconds of this process and of its children that have ended (the workers)."""
    return sum(r.ru_utime + r.ru_stime for r in (resource.getrusage(resource.RUSAGE_SELF),
                                                 resource.getrusage(resource.RUSAGE_CHILDREN)))


@pytest.fixture(scope="module")
def folder(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("experiments")
    for experiment in sorted((REPO / "experiments").glob("*.yaml")):
        (path / experiment.name).write_text(yaml.safe_dump(
            shortened(experiment), sort_keys=False, allow_unicode=True))
    return path


def _reproduce_all(benchmark, folder: Path, name: str, *options: str) -> None:
    out = folder.parent / name

    def run():
        t0, c0 = time.perf_counter(), _cpu()
        result = CliRunner().invoke(app, ["reproduce-all", "--experiments", str(folder),
                                          "--out", str(out / "reports"), "--cache-dir",
                                          str(out / "cache"), "--quiet", *options])
        WALL[name], CPU[name] = time.perf_counter() - t0, _cpu() - c0
        assert result.exit_code == 0, result.stdout + result.stderr

    benchmark.pedantic(run, rounds=1, iterations=1)


def test_reproduce_all_on_two_processes(benchmark, folder):
    _reproduce_all(benchmark, folder, "jobs2", "--executor", "processes", "--jobs", "2")


def test_reproduce_all_serially(benchmark, folder, targets):
    _reproduce_all(benchmark, folder, "serial")
    if "jobs2" in WALL:
        targets.ratio("reproduce-all of the shortened experiments, --jobs 2, wall time "
                      f"(CPU {CPU['jobs2']:.0f} s against {CPU['serial']:.0f} s)",
                      goal=1.8, ours=WALL["jobs2"], peer=WALL["serial"],
                      peer_name="serial")
