"""Run metrics against closed forms: the settling time of a displacement."""

from __future__ import annotations

import numpy as np
import pytest

from suspctl.evaluation.metrics.settling import settling_time


def test_an_exponential_settles_when_it_enters_two_percent_of_its_peak():
    dt = 1e-4
    t = np.arange(0, 10, dt)
    assert settling_time(0.08 * np.exp(-t), dt) == pytest.approx(np.log(50), abs=2 * dt)


def test_a_sustained_oscillation_never_settles_and_rest_settles_at_once():
    dt = 1e-3
    t = np.arange(0, 5 + dt / 2, dt)
    assert settling_time(np.sin(2 * np.pi * 3 * t), dt) == pytest.approx(5.0, abs=0.05)
    assert settling_time(np.zeros(100), dt) == 0.0
