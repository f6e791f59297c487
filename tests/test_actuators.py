"""Actuator models on their own: saturation, faults (6.74), electro-hydraulic dynamics
(7.3) and its square-root guard, delay and hold on the step grid, chains."""

from __future__ import annotations

import numpy as np
import pytest

from suspctl.actuators.chain import Chain
from suspctl.actuators.delayed import Delayed
from suspctl.actuators.faulty import Faulty
from suspctl.actuators.hydraulic import ElectroHydraulic
from suspctl.actuators.ideal import Ideal
from suspctl.actuators.sampled import Sampled
from suspctl.actuators.saturated import Saturated
from suspctl.errors import ExperimentError

GRID = np.arange(1001) * 1e-3
X = np.zeros(4)
NONE = np.zeros(0)

# Table 7.1: A = 0.006 m², μ = 2.32e8, Ps = 5 MPa, βe = 700 MPa, Vt = 1.2e-3 m³, Ctp = 4e-13.
TABLE_7_1 = dict(area=0.006, mu=2.32e8, supply_pressure=5e6, ctp=4e-13)


def hydraulic(stroke_velocity=lambda x: x[2:] - x[:2]):
    return ElectroHydraulic.from_fluid(bulk_modulus=700e6, total_volume=1.2e-3,
                                       stroke_velocity=stroke_velocity, n_states=2,
                                       **TABLE_7_1)


def test_ideal_applies_the_command():
    u = np.array([1.0, -2.0])
    assert Ideal().for_run(GRID, 2).applied(0.0, NONE, u, X) is u


def test_saturation_clips_each_actuator_at_its_own_limit():
    run = Saturated((100.0, 50.0)).for_run(GRID, 2)
    np.testing.assert_array_equal(run.applied(0.0, NONE, np.array([-300.0, 30.0]), X),
                                  [-100.0, 30.0])
    np.testing.assert_array_equal(run.applied(0.0, NONE, np.array([80.0, 70.0]), X),
                                  [80.0, 50.0])
    with pytest.raises(ValueError, match="positive"):
        Saturated(0.0)


def test_fault_formula_6_74():
    """Front dead (σ1 = 1, ū1 = 0), rear at 60 % (η2 = 0.6), from t = 0.5 s."""
    run = Faulty(0.5, effectiveness=(1.0, 0.6), stuck=(True, False)).for_run(GRID, 2)
    u = np.array([800.0, -500.0])
    k_fault = 500
    for k in (0, k_fault - 1):
        run.begin_step(k, NONE, u, X)
        np.testing.assert_array_equal(run.applied(GRID[k] + 1e-3, NONE, u, X), u)
    for k in (k_fault, 900):
        run.begin_step(k, NONE, u, X)
        np.testing.assert_array_equal(run.applied(GRID[k], NONE, u, X), [0.0, -300.0])


def test_a_biased_actuator_adds_its_bias_and_a_stuck_one_ignores_it():
    """u = η(1 − σ)u* + σū + (1 − σ)b: 0.8·800 + 50 = 690 N; the stuck one delivers ū."""
    run = Faulty(0.0, effectiveness=0.8, stuck=(False, True), stuck_value=(0.0, 30.0),
                 bias=50.0).for_run(GRID, 2)
    u = np.array([800.0, -500.0])
    run.begin_step(0, NONE, u, X)
    np.testing.assert_allclose(run.applied(0.0, NONE, u, X), [690.0, 30.0], rtol=1e-15)


def test_stuck_actuator_delivers_its_stuck_value():
    run = Faulty(0.0, stuck=True, stuck_value=(120.0, -40.0)).for_run(GRID, 2)
    run.begin_step(0, NONE, np.array([5.0, 6.0]), X)
    np.testing.assert_array_equal(run.applied(0.0, NONE, np.array([5.0, 6.0]), X),
                                  [120.0, -40.0])


def test_hydraulic_parameters():
    eh = hydraulic()
    assert eh.alpha == pytest.approx(4 * 700e6 / 1.2e-3)
    assert eh.beta == pytest.approx(eh.alpha * 4e-13)
    np.testing.assert_array_equal(eh.initial_state(), [0.0, 0.0])


def test_hydraulic_rate_7_3_below_supply_pressure():
    eh = hydraulic()
    F, xv = np.array([6000.0, -9000.0]), np.array([2e-4, -1e-4])
    x = np.array([0.0, 0.0, 0.03, -0.02])  # Δẏ = (0.03, −0.02)
    A, PL = 0.006, F / 0.006
    expected = (-eh.beta * F - eh.alpha * A**2 * np.array([0.03, -0.02])
                + A * 2.32e8 * xv * np.sqrt(5e6 - np.sign(xv) * PL))
    np.testing.assert_allclose(eh.derivative(0.0, F, xv, x), expected, rtol=1e-12)
    np.testing.assert_array_equal(eh.applied(0.0, F, xv, x), F)


def test_hydraulic_square_root_guard_reverses_the_flow_beyond_supply_pressure():
    """P_L = 7 MPa > Ps pushing against an opening valve: Ps − sgn(x_v) P_L < 0."""
    eh = hydraulic(lambda x: np.zeros(2))
    F = np.array([7e6, -7e6]) * 0.006
    xv = np.array([1e-4, -1e-4])
    with np.errstate(invalid="raise"):
        rate = eh.derivative(0.0, F, xv, X)
    flow = rate + eh.beta * F
    np.testing.assert_allclose(flow, -0.006 * 2.32e8 * xv * np.sqrt(2e6), rtol=1e-12)
    # continuous through a zero pressure drop: the flow vanishes from both sides
    at_supply = np.array([5e6, -5e6]) * 0.006
    flows = [eh.derivative(0.0, F, xv, X) + eh.beta * F
             for F in (at_supply, at_supply * (1 - 1e-12), at_supply * (1 + 1e-12))]
    np.testing.assert_array_equal(flows[0], 0.0)
    assert np.all(np.sign(flows[1]) == -np.sign(flows[2]))
    assert np.max(np.abs(flows[1:])) < 1.0  # N/s, against ≈ 3e5 N/s at zero load


def test_delay_reads_the_stored_commands_and_interpolates_between_steps():
    run = Delayed(3e-3).for_run(GRID, 1)
    for k in range(6):
        run.begin_step(k, NONE, np.array([10.0 * (k + 1)]), X)
    # step 5 (t = 5 ms): t − d = 2 ms → command of step 2 (30); mid-step: mean with step 3.
    assert run.applied(GRID[5], NONE, np.array([0.0]), X)[0] == 30.0
    assert run.applied(GRID[5] + 0.5e-3, NONE, np.array([0.0]), X)[0] == pytest.approx(35.0)
    assert run.applied(GRID[5] + 1e-3, NONE, np.array([0.0]), X)[0] == pytest.approx(40.0)
    first = Delayed(3e-3).for_run(GRID, 1)
    first.begin_step(0, NONE, np.array([10.0]), X)
    assert first.applied(0.0, NONE, np.array([10.0]), X)[0] == 0.0  # nothing before d


def test_hold_latches_at_the_sampling_instants_only():
    run = Sampled(4e-3).for_run(GRID, 1)
    applied = []
    for k in range(9):
        run.begin_step(k, NONE, np.array([float(k)]), X)
        applied.append(run.applied(GRID[k] + 1e-3, NONE, np.array([float(k)]), X)[0])
    assert applied == [0, 0, 0, 0, 4, 4, 4, 4, 8]


@pytest.mark.parametrize("actuator", [Delayed(1.5e-3), Sampled(2.5e-3), Delayed(0.0)])
def test_durations_must_be_whole_steps(actuator):
    with pytest.raises(ExperimentError, match=r"whole number \(≥ 1\) of integration steps"):
        actuator.for_run(GRID, 1)


def test_chain_passes_the_command_through_in_order_and_stacks_states():
    """Saturated valve command into the hydraulic actuator: the clipped x_v drives (7.3)."""
    eh = hydraulic(lambda x: np.zeros(2))
    run = Chain(Saturated(1e-4), eh).for_run(GRID, 2)
    assert run.n_states == 2
    F, xv = np.array([100.0, -50.0]), np.array([5e-4, -2e-5])
    np.testing.assert_array_equal(run.applied(0.0, F, xv, X), F)
    np.testing.assert_allclose(run.derivative(0.0, F, xv, X),
                               eh.derivative(0.0, F, np.array([1e-4, -2e-5]), X), rtol=1e-15)


def test_a_delay_after_a_fault_delays_the_faulty_force():
    """Chains latch each element's own input: a delay after a fault delays the faulty force."""
    run = Chain(Faulty(2e-3, effectiveness=0.5), Delayed(1e-3)).for_run(GRID, 1)
    out = []
    for k in range(5):
        u = np.array([100.0])
        run.begin_step(k, NONE, u, X)
        out.append(run.applied(GRID[k], NONE, u, X)[0])
    assert out == [0.0, 100.0, 100.0, 50.0, 50.0]
