"""Importing suspctl sets OpenBLAS's kernels and numpy's loops to AVX2's on an x86-64 CPU
that has AVX2 and FMA, before numpy loads, unless the environment already says otherwise."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from conftest import REPO
from suspctl.simd import NUMPY, OPENBLAS, has_avx2_and_fma, supported

NAMES = (OPENBLAS[0], NUMPY[0])
SHOW = ("import sys, suspctl, os; print(repr([os.environ.get(v) for v in sys.argv[1:]])); "
        "from numpy._core._multiarray_umath import __cpu_features__ as f; "
        "print(f['X86_V3'], f['X86_V4'])")

CORES = """
import ctypes, suspctl, numpy, scipy.linalg
libraries = sorted({line.split()[-1] for line in open("/proc/self/maps")
                    if "openblas" in line.rsplit("/", 1)[-1].lower()})
for path in libraries:
    library = ctypes.CDLL(path)
    for name in ("openblas_get_corename", "scipy_openblas_get_corename",
                 "scipy_openblas_get_corename64_"):
        if hasattr(library, name):
            function = getattr(library, name)
            function.restype = ctypes.c_char_p
            print(path.rsplit("/", 1)[-1], function().decode())
"""
"""Each OpenBLAS loaded (numpy's and SciPy's; Clarabel calls SciPy's LAPACK) and the
kernels it runs, as it names them."""


def _after_import(*, program: str = SHOW, **preset: str) -> list[str]:
    env = {k: v for k, v in os.environ.items() if k not in NAMES}
    env.update(preset, PYTHONPATH=str(REPO))
    return subprocess.run([sys.executable, "-c", program, *NAMES], env=env, check=True,
                          capture_output=True, text=True).stdout.splitlines()


def test_the_flags_line_decides():
    zen = "processor\t: 0\nflags\t\t: fpu sse2 avx fma avx2 bmi2\n"
    assert has_avx2_and_fma(zen.splitlines())
    assert not has_avx2_and_fma("flags\t: fpu sse2 avx avx2\n".splitlines())  # no FMA
    assert not has_avx2_and_fma("flags\t: fpu sse2 avx fma\n".splitlines())  # no AVX2
    assert not has_avx2_and_fma("flags\t: fpu avx2x fmax\n".splitlines())  # words, not parts
    assert not has_avx2_and_fma(["processor\t: 0"])  # no flags line (not an x86 CPU)


@pytest.mark.skipif(not supported(), reason="not a Linux x86-64 CPU with AVX2 and FMA")
def test_avx2_kernels_unless_the_environment_says_otherwise():
    names, numpy_features = _after_import()
    assert names == repr([OPENBLAS[1], NUMPY[1]])
    assert numpy_features == "True False"  # X86_V3 dispatched, X86_V4 (AVX-512) not
    names, _ = _after_import(OPENBLAS_CORETYPE="Sandybridge")
    assert names == repr(["Sandybridge", NUMPY[1]])


@pytest.mark.skipif(not supported(), reason="not a Linux x86-64 CPU with AVX2 and FMA")
def test_every_openblas_loaded_runs_the_haswell_kernels():
    """What OpenBLAS itself says, not the variable: numpy's and SciPy's (under Clarabel's
    LAPACK calls) run Haswell's kernels, and the reading follows the variable."""
    cores = [line.split() for line in _after_import(program=CORES)]
    names = " ".join(library for library, _ in cores)
    assert "scipy_openblas64_" in names and "scipy_openblas-" in names  # numpy's, SciPy's
    assert {core for _, core in cores} == {"Haswell"}
    forced = [line.split() for line in _after_import(program=CORES,
                                                     OPENBLAS_CORETYPE="Sandybridge")]
    assert {core for _, core in forced} == {"Sandybridge"}
