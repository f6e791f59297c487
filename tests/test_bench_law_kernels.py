"""The quarter-car bench laws of Sects. 4.1 and 5.2 — the two PD structures, terminal sliding
mode (4.18)–(4.21), (4.32) and both robust variants of the constrained ARC (5.29)–(5.37) —
run by the RK4 engine compiled over their kernels and as Python over their protocol
methods, through the experiments' actuator chains, give the same trajectories."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import REPO
from suspctl.actuators.chain import Chain
from suspctl.actuators.ideal import Ideal
from suspctl.config.loader import load_experiment
from suspctl.simulation.nonlinear import simulate
from test_compiled_kernels import Uncompiled, UncompiledActuator, _loop

EARLY_BUMP = ("inputs.bump.start=0.05", "inputs.bump.end=0.3")
"""Sect. 5.2's raised-cosine bump (at 1 s) moved into the shortened run."""


def _runs(experiment: str, controller: str, cache, overrides: tuple[str, ...]):
    """The law and its run for 0.4 s through the experiment's actuator chain (the ideal
    actuator when it has none, as the pipeline runs it), compiled and as Python."""
    car, law, road, dt, x0 = _loop(experiment, controller, cache, 0.4, overrides)
    exp = load_experiment(REPO / "experiments" / experiment)
    specs = exp.controllers[controller].actuator
    actuator = Chain(*(spec.build(exp.limits, car) for spec in specs)) if specs else Ideal()
    compiled = simulate(car, law, road, dt, actuator=actuator, x0=x0)
    python = simulate(Uncompiled(car), Uncompiled(law), road, dt,
                      actuator=UncompiledActuator(actuator), x0=x0)
    return law, compiled, python


@pytest.mark.parametrize(("experiment", "controller", "overrides"), [
    ("ch4_1_model_mismatch.yaml", "pd", ()),  # PlainPd
    ("ch4_1_model_mismatch.yaml", "pd_cancelling", ()),  # CancellingPd, a model error
    ("ch4_1_model_mismatch.yaml", "tsm", ()),  # from zs(0) = 5 mm, off the surface
    ("ch5_2_printed_bump.yaml", "s2", EARLY_BUMP),  # linear δ1, δ2, saturated at 4 N
    ("ch5_2_printed_bump.yaml", "s3", EARLY_BUMP),  # saturating δ1, δ2, saturated at 4 N
    ("ch5_2_settling_time.yaml", "tr_1_0", ()),  # from zs(0) = 7.5 cm: δ1, δ2 on plateaus
])
def test_compiled_and_python_bench_runs_agree(experiment, controller, overrides,
                                              shared_cache):
    law, compiled, python = _runs(experiment, controller, shared_cache, overrides)
    assert law.kernel() is not None  # else both runs would be Python
    for field in ("x", "xi", "xa", "commanded", "applied"):
        a, b = getattr(compiled, field), getattr(python, field)
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-12 * np.max(np.abs(b), initial=1.0),
                                   err_msg=field)
    assert np.ptp(compiled.x[0]) > 1e-4  # the body moved (m)
    assert np.ptp(compiled.commanded) > 0.1  # and the law pushed (N)
    if law.n_states:
        assert np.ptp(compiled.xi, axis=1).min() > 0  # every state of the law moved
    if overrides:
        assert np.abs(compiled.commanded).max() > np.abs(compiled.applied).max()  # clipped
