"""The linear algebra's thread pools: one thread unless the environment says otherwise,
set when suspctl is imported, before numpy loads OpenBLAS (the command line, its process
pool's and dask's workers, and a program that imports suspctl before numpy).

suspctl's matrices are small (states of a car and its controller, n ≤ 40) and its
parallelism is whole processes, one per experiment, sweep point or Monte Carlo batch
(``--jobs``, a dask cluster), as dask's own workers are configured. A BLAS pool of a
thread per core then only adds threads that spin: a cold ``reproduce-all`` of six heavy
experiments (ch1_full_car, ch2_2, ch3_1, ch6_2_sampled_data, ch7_2_random_road,
ch8_self_powered_sweep) took 80.8 s of CPU on the two-core machine with OpenBLAS's
default pool and 73.1 s on one thread, in the same wall time (two pairs run in turn). A
variable already set is kept. (Clarabel's pool is set apart, always to one thread: see
:mod:`suspctl.conic`.)
"""

from __future__ import annotations

import os

VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def one_thread_by_default() -> None:
    """Each of VARIABLES set to 1 where the environment does not set it."""
    for name in VARIABLES:
        os.environ.setdefault(name, "1")
