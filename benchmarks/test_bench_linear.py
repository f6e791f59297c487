"""Benchmarks of the linear engine (run: make benchmark). Not timed tests: they report.

The same problem — the Sect. 2.1 quarter car closed by K of (2.44) on the isolated bump,
10 s at 1 kHz — through suspctl's exact discretisation, scipy.signal.lsim and
python-control's forced_response (both also exact for a linearly interpolated input);
and a batch of 1000 parameter variants in one call against 1000 single calls.
"""

from __future__ import annotations

import control
import numpy as np
import pytest
from scipy.signal import lsim

from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.roads.bump import BumpSpec
from suspctl.roads.profile import time_grid
from suspctl.simulation.linear import simulate
from suspctl.vehicles.quarter_car import QuarterCarSpec

DT, DURATION = 1e-3, 10.0
K = 1e4 * np.array([[1.0098, 4.9655, -0.1896, 0.0909]])


def _problem(ms: float = 320.0):
    car = QuarterCarSpec(model="quarter_car", preset="sect_2_1", params={"ms": ms}, g=9.8).build()
    cl = close_loop(car.linear_plant(Limits()), LinearController.static(K))
    t = time_grid(DURATION, DT)
    bump = BumpSpec(type="bump", amplitude=0.06, length=5, speed=12.5, duration=DURATION)
    return cl, t, bump.profile(t, np.zeros(1)).zdot[:1]


@pytest.fixture(scope="module")
def problem():
    return _problem()


def test_suspctl_exact_discretisation(benchmark, problem):
    cl, t, w = problem
    z = benchmark(simulate, cl.A, cl.Bw, w, DT)
    assert z.shape == (4, t.size)


def test_scipy_lsim(benchmark, problem):
    cl, t, w = problem
    _, _, x = benchmark(lsim, (cl.A, cl.Bw, np.eye(4), np.zeros((4, 1))), w[0], t, interp=True)
    np.testing.assert_allclose(x.T, simulate(cl.A, cl.Bw, w, DT), atol=1e-9)


def test_python_control_forced_response(benchmark, problem):
    cl, t, w = problem
    sys = control.ss(cl.A, cl.Bw, np.eye(4), np.zeros((4, 1)))
    r = benchmark(control.forced_response, sys, t, w[0])
    np.testing.assert_allclose(r.states, simulate(cl.A, cl.Bw, w, DT), atol=1e-9)


@pytest.fixture(scope="module")
def variants():
    loops = [_problem(ms)[0] for ms in np.linspace(250, 450, 1000)]
    _, t, w = _problem()
    return np.stack([c.A for c in loops]), np.stack([c.Bw for c in loops]), w


def test_batch_of_1000_variants_one_call(benchmark, variants):
    A, E, w = variants
    z = benchmark.pedantic(simulate, (A, E, w, DT), rounds=3, iterations=1)
    assert z.shape == (1000, 4, w.shape[-1])


def test_batch_of_1000_variants_one_call_each(benchmark, variants):
    A, E, w = variants
    benchmark.pedantic(lambda: [simulate(A[i], E[i], w, DT) for i in range(len(A))],
                       rounds=1, iterations=1)
