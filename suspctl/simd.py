"""The instruction set the linear algebra computes with: AVX2 and FMA on every x86-64 CPU
that has them, set when suspctl is imported, before numpy loads (as
:mod:`suspctl.threads`), unless the environment says otherwise.

OpenBLAS (numpy's, and SciPy's under SciPy and Clarabel's LAPACK calls) picks its kernels
by CPU, and numpy its ufunc and sort loops. The LMI designs are ill-conditioned enough that
the last bits of those kernels move them: with the kernels each CPU picked, an AMD EPYC
(OpenBLAS's Haswell kernels, no AVX-512) disagreed with the goldens first made on another
CPU on 5946 quantities of the LMI experiments, most by under 0.01 %, up to 0.6 % in the
designs, with some searches taking other grid points; there, forcing OpenBLAS's
Sandybridge kernels moved 323 quantities of ch3_1. With Haswell's kernels and numpy's
loops up to X86_V3 (AVX2, FMA) on every CPU that has them, a design is meant to be the same
arithmetic on each; the cost is numpy's AVX-512 loops, which matrices of n ≤ 40 do not
miss.

Set only on Linux x86-64 when /proc/cpuinfo lists AVX2 and FMA (Haswell's kernels on an
older CPU would stop at the first illegal instruction); a variable already set is kept.
"""

from __future__ import annotations

import os
import sys

OPENBLAS = ("OPENBLAS_CORETYPE", "Haswell")
"""OpenBLAS's kernels for AVX2 and FMA (Intel Haswell and later, AMD Zen)."""

NUMPY = ("NPY_DISABLE_CPU_FEATURES", "X86_V4 AVX512_ICL AVX512_SPR")
"""numpy's dispatch targets above X86_V3 (AVX2, FMA) in the pinned numpy (2.4)."""


def has_avx2_and_fma(cpuinfo) -> bool:
    """Whether the first flags line of /proc/cpuinfo's lines lists both avx2 and fma."""
    for line in cpuinfo:
        if line.startswith("flags"):
            flags = set(line.partition(":")[2].split())
            return {"avx2", "fma"} <= flags
    return False


def supported() -> bool:
    """Whether this is a Linux x86-64 CPU whose /proc/cpuinfo lists AVX2 and FMA."""
    if sys.platform != "linux" or os.uname().machine != "x86_64":
        return False
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as cpuinfo:
            return has_avx2_and_fma(cpuinfo)
    except OSError:
        return False


def avx2_kernels_by_default() -> None:
    """OPENBLAS and NUMPY set where the environment does not set them, on a Linux x86-64
    CPU with AVX2 and FMA; elsewhere nothing."""
    if supported():
        for name, value in (OPENBLAS, NUMPY):
            os.environ.setdefault(name, value)
