"""Benchmarks of the whole: a cold and a warm ``reproduce-all`` of every shipped experiment,
the test suite, and the start-up of ``import suspctl`` and ``suspctl --help`` (run: make
benchmark; the cold run and the suite take minutes). Not timed tests: they report.

The cold run starts from an empty cache and reports folder, in this process (the table's
CPU seconds are its own); the compiled kernels come from their on-disk cache
(``~/.cache/suspctl``) when an earlier run filled it, as after the install step. The
others run as child processes: the warm run and the start-up measured by wall time, which
is what their targets name, the suite by the CPU seconds the operating system charges it
(``RUSAGE_CHILDREN``, user + system); the table's rows for these are the parent's CPU
(near zero), the closing section has their figures.
"""

from __future__ import annotations

import resource
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).parents[1]
BIN = Path(sys.executable).parent


def _child_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _run(*command: str) -> tuple[float, float]:
    """(wall, CPU) seconds of one child process, which must succeed."""
    t0, c0 = time.perf_counter(), _child_cpu()
    done = subprocess.run(command, cwd=REPO, capture_output=True, text=True)
    wall, cpu = time.perf_counter() - t0, _child_cpu() - c0
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return wall, cpu


@pytest.fixture(scope="module")
def out(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("whole")


def _reproduce_all(out: Path) -> list[str]:
    return ["reproduce-all", "--out", str(out / "reports"), "--cache-dir", str(out / "cache"),
            "--quiet"]


def test_cold_reproduce_all(benchmark, out, targets):
    """In this process, so that the table's CPU seconds are the run's."""
    from typer.testing import CliRunner

    from suspctl.cli import app

    timing = {}

    def run():
        t0, c0 = time.perf_counter(), time.process_time()
        result = CliRunner().invoke(app, _reproduce_all(out))
        timing["wall"], timing["cpu"] = time.perf_counter() - t0, time.process_time() - c0
        assert result.exit_code == 0, result.stdout[-3000:]

    benchmark.pedantic(run, rounds=1, iterations=1)
    targets.at_most(f"cold reproduce-all of every experiment, CPU (wall {timing['wall']:.0f} s)",
                    goal_seconds=60, ours=timing["cpu"])


def test_warm_reproduce_all(benchmark, out, targets):
    """A new process on the cold run's cache: its wall time includes the start-up."""
    if not (out / "cache").exists():
        pytest.skip("needs the cold run's cache (test_cold_reproduce_all)")
    walls = []
    benchmark.pedantic(lambda: walls.append(_run(str(BIN / "suspctl"), *_reproduce_all(out))[0]),
                       rounds=3, iterations=1)
    targets.at_most("warm reproduce-all (every stage cached), wall (median of 3)",
                    goal_seconds=3, ours=sorted(walls)[1])


def test_the_test_suite(benchmark, targets):
    timing = {}
    benchmark.pedantic(lambda: timing.update(zip(("wall", "cpu"), _run(
        sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "tests"))),
        rounds=1, iterations=1)
    targets.at_most(f"make test, CPU (wall {timing['wall']:.0f} s)", goal_seconds=90,
                    ours=timing["cpu"])


@pytest.mark.parametrize("command", [("python", "-c", "import suspctl"),
                                     ("suspctl", "--help")], ids=["import", "help"])
def test_start_up(benchmark, command, targets):
    argv = ((sys.executable, *command[1:]) if command[0] == "python"
            else (str(BIN / "suspctl"), *command[1:]))
    walls = []
    benchmark.pedantic(lambda: walls.append(_run(*argv)[0]), rounds=5, iterations=1)
    targets.at_most(f"{' '.join(command)}, wall (median of 5)", goal_seconds=0.5,
                    ours=sorted(walls)[2])
