"""Importing suspctl sets the linear algebra's thread pools to one thread, before numpy
loads, unless the environment already says otherwise."""

from __future__ import annotations

import os
import subprocess
import sys

from conftest import REPO
from suspctl.threads import VARIABLES

SHOW = ("import sys, suspctl, os; print(' '.join(os.environ[v] for v in sys.argv[1:]), "
        "'numpy' in sys.modules)")


def _after_import(**preset: str) -> str:
    env = {k: v for k, v in os.environ.items() if k not in VARIABLES}
    env.update(preset, PYTHONPATH=str(REPO))
    return subprocess.run([sys.executable, "-c", SHOW, *VARIABLES], env=env, check=True,
                          capture_output=True, text=True).stdout.split()


def test_one_thread_unless_the_environment_says_otherwise_and_before_numpy():
    assert _after_import() == ["1", "1", "1", "False"]
    assert _after_import(OPENBLAS_NUM_THREADS="4") == ["4", "1", "1", "False"]
