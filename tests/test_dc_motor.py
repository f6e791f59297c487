"""The linear DC motor and its energy-regeneration circuit (8.1)–(8.9), (8.17)–(8.24)."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError
from scipy.integrate import trapezoid

from suspctl.actuators.dc_motor import RegenerativeMotor
from suspctl.actuators.dc_motor_spec import DCMotorRegenerativeSpec
from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.evaluation.self_powered import (BRAKE, DRIVE, REGENERATION, run_energy,
                                             white_noise_criterion)
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.roads.profile import time_grid
from suspctl.simulation.linear import simulate as simulate_exact
from suspctl.simulation.nonlinear import simulate
from suspctl.vehicles.linear_adapter import LinearVehicle
from suspctl.vehicles.quarter_car import QuarterCarSpec

LIMITS = Limits()
K_2_44 = LinearController.static([[10098.0, 49655.0, -1896.0, 909.0]])
R, KI = 2.0, 100.0


def motor(capacitance=1.0, initial_voltage=20.0) -> RegenerativeMotor:
    return RegenerativeMotor(lambda x: np.array([x[2] - x[3]]), R, KI, capacitance,
                             initial_voltage)


def quarter_car(**params):
    spec = QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8)
    if params:
        spec = spec.model_copy(update={"params": spec.params.model_copy(update=params)})
    return spec.build()


def road(duration=2.0, dt=1e-3):
    spec = Iso8608Spec(type="iso8608", road_class="C", speed=12.5, duration=duration, seed=2)
    return spec.profile(time_grid(duration, dt), np.zeros(1))


def test_each_mode_closes_the_loop_equation_and_picks_the_book_s_switches():
    m = motor()
    v = 0.2  # back EMF ki·v = 20 V
    cases = {  # (ec, i*): expected current, polarity, mode
        "drive": ((60.0, 0.5), 0.5, 1.0, DRIVE),
        "drive short of voltage": ((22.0, 5.0), (22.0 - 20.0) / R, 1.0, DRIVE),
        "drive below the back EMF": ((15.0, 0.5), 0.0, 0.0, DRIVE),
        "brake": ((10.0, -12.0), -12.0, -1.0, BRAKE),
        "brake beyond the capacitor": ((10.0, -40.0), -(10.0 + 20.0) / R, -1.0, BRAKE),
        "brake, empty capacitor": ((0.0, -40.0), -20.0 / R, 0.0, BRAKE),
        "regeneration, charging": ((12.0, -2.0), -2.0, 1.0, REGENERATION),
        "regeneration, shorted": ((19.0, -2.0), -2.0, 0.0, REGENERATION),
        "regeneration above the back EMF": ((30.0, -2.0), -2.0, 0.0, REGENERATION),
    }
    for name, ((ec, i_star), current, polarity, mode) in cases.items():
        for sign in (1.0, -1.0):  # the mirror image: v and i* reversed
            c = m.circuit(ec, sign * i_star, sign * v)
            assert c.current == pytest.approx(sign * current, abs=1e-12), name
            assert c.polarity == sign * polarity and c.mode == mode, name
            if np.isfinite(c.resistor):
                assert c.resistor >= 0, name
                # p·ec = (R + Rvar)·i + ki·v: (8.17), (8.20), (8.22)
                assert c.polarity * ec == pytest.approx(
                    (R + c.resistor) * c.current + KI * sign * v, abs=1e-9), name
            else:
                assert name == "drive below the back EMF"


def test_power_balance_closes_on_a_random_road():
    """½C·ec² + Q + ∫F·v dt stays at ½C·ec(0)²: stored + resistive + mechanical energy."""
    m = motor(capacitance=0.05, initial_voltage=20.0)
    model = LinearVehicle.of(quarter_car(), LIMITS)
    dt = 1e-3
    traj = simulate(model, K_2_44, road(dt=dt), dt, actuator=m)
    ec, heat = traj.xa
    v = traj.signals["stroke_velocity"]
    mechanical = trapezoid(traj.applied[0] * v, dx=dt)
    stored = 0.5 * m.capacitance * (ec[-1] ** 2 - ec[0] ** 2)
    assert stored == pytest.approx(-m.capacitor_work(ec[-1]))
    throughput = heat[-1] + abs(mechanical)
    assert abs(stored + heat[-1] + mechanical) < 1e-3 * throughput
    # The run exercised the circuit: it charged and discharged, and drove and braked.
    c = m.circuit(ec, traj.commanded[0] / KI, v)
    assert {DRIVE, BRAKE, REGENERATION} <= set(c.mode.tolist())
    assert np.any(c.polarity * c.current < 0) and np.any(c.polarity * c.current > 0)
    assert np.any(np.diff(ec) > 0) and np.any(np.diff(ec) < 0)
    account = run_energy(m, traj.xa, traj.commanded, v[None], dt)
    assert account["capacitor_work"] == pytest.approx(
        account["resistive_heat"] + account["mechanical_work"], abs=1e-3 * throughput)
    assert account["mechanical_work"] == pytest.approx(mechanical, rel=1e-12)
    assert sum(account["mode_time"].values()) == pytest.approx(traj.t[-1])
    assert sum(account["circuit_time"].values()) == pytest.approx(traj.t[-1])
    assert 0 < account["charging_time"] < account["circuit_time"]["capacitor"]


def test_cut_supply_and_shorted_motor_is_the_damper_of_8_9():
    """Empty capacitor, a command beyond the motor's own braking: F = ceq·v, ceq = −ki²/R,
    and the car is the passive one with cs + ki²/R."""
    m = motor(initial_voltage=0.0)
    assert m.shorted_damping == -KI**2 / R
    hard = LinearController.static([[0.0, 0.0, -50 * KI**2 / R, 50 * KI**2 / R]])
    car = quarter_car()
    dt = 1e-3
    profile = road(dt=dt)
    traj = simulate(LinearVehicle.of(car, LIMITS), hard, profile, dt, actuator=m)
    v = traj.signals["stroke_velocity"]
    np.testing.assert_allclose(traj.applied[0], m.shorted_damping * v, rtol=1e-12, atol=1e-12)
    np.testing.assert_array_equal(traj.xa[0], 0.0)
    damper = quarter_car(cs=car.cs + KI**2 / R).linear_plant(LIMITS)
    cl = close_loop(damper, LinearController.static(np.zeros((1, 4))))
    z = simulate_exact(cl.A, cl.Bw, profile.zdot, dt)
    scale = np.abs(z).max(axis=1, keepdims=True)  # RK4 against the exact discretisation
    assert np.all(np.abs(traj.x - z) < 1e-4 * scale)


def test_spec_builds_the_motor_on_the_vehicle_stroke_velocity():
    spec = DCMotorRegenerativeSpec.model_validate(
        {"type": "dc_motor_regenerative", "resistance": 16.06, "force_constant": 88.0,
         "capacitance": 165.0, "initial_voltage": 48.0})
    m = spec.build(LIMITS, LinearVehicle.of(quarter_car(), LIMITS))
    assert m.stroke_velocity(np.array([0.1, 0.2, 0.7, 0.3])) == pytest.approx([0.4])
    assert m.capacitor_work(48.0) == 0.0
    with pytest.raises(ValidationError):
        DCMotorRegenerativeSpec.model_validate(
            {"type": "dc_motor_regenerative", "resistance": 0.0, "force_constant": 88.0,
             "capacitance": 165.0, "initial_voltage": 48.0})


def test_the_capacitor_takes_no_more_than_the_circuit_floor_allows():
    """A capacitor large enough to hold its voltage: W_C ≥ its charging part ≥ the floor for
    this motor at the best constant voltage ≥ the floor for any motor; and a run started at
    that best voltage takes about the floor while charging (the floor is the circuit's, not
    a loose bound)."""
    model = LinearVehicle.of(quarter_car(), LIMITS)
    dt = 1e-3
    profile = road(duration=4.0, dt=dt)

    def account(voltage):
        m = motor(capacitance=500.0, initial_voltage=voltage)
        traj = simulate(model, K_2_44, profile, dt, actuator=m)
        return run_energy(m, traj.xa, traj.commanded, traj.signals["stroke_velocity"][None],
                          dt)

    a = account(5.0)
    assert a["capacitor_work"] >= a["mechanical_work"]
    assert a["capacitor_work"] >= a["capacitor_work_charging"]
    assert a["capacitor_work_charging"] >= a["capacitor_work_floor"]
    assert a["capacitor_work_floor"] >= a["capacitor_work_floor_any_motor"]
    assert a["capacitor_work_charging"] < 0 and a["initial_voltage"] == 5.0
    best = a["capacitor_work_floor_voltage"][0]
    at_best = account(best)
    assert at_best["capacitor_work_charging"] == pytest.approx(at_best["capacitor_work_floor"],
                                                               rel=0.03)


def test_loop_metrics_give_the_criterion_over_motors_and_both_road_conventions():
    spec = DCMotorRegenerativeSpec.model_validate(
        {"type": "dc_motor_regenerative", "resistance": 16.06, "force_constant": 88.0,
         "capacitance": 165.0, "initial_voltage": 12.0})
    plant = quarter_car().linear_plant(LIMITS)
    cl = close_loop(plant, K_2_44)
    one = Iso8608Spec(type="iso8608", road_class="C", speed=12.5, duration=8.0, seed=1)
    two = one.model_copy(update={"convention": "two_sided"})
    out = spec.loop_metrics(cl, {"one": one, "two": two}, plant, K_2_44)
    assert out["motor_damping"] == pytest.approx(88.0**2 / 16.06)
    assert out["self_powered"] is False and out["white_noise"]["gramian"] > 0
    assert out["threshold_damping"] > out["motor_damping"]
    grid = out["over_motor_damping"]
    middle = len(grid["motor_damping"]) // 2
    assert grid["motor_damping"][middle] == pytest.approx(out["threshold_damping"])
    assert grid["white_noise"][middle] == pytest.approx(0.0, abs=1e-6 * out["force_power"])
    for c, e_s in zip(grid["motor_damping"][::4], grid["white_noise"][::4]):
        # A motor with this ki²/R: ki = 88 N/A, R = ki²/c.
        direct = white_noise_criterion(cl, 88.0**2 / c, 88.0)["gramian"]
        assert e_s == pytest.approx(direct, rel=1e-9, abs=1e-9 * out["force_power"])
    assert out["two"]["average_power"] == pytest.approx(2 * out["one"]["average_power"])
    assert out["one"]["energy_over_duration"] == pytest.approx(8.0 * out["one"]["average_power"])
    assert np.allclose(grid["two"], 2 * np.array(grid["one"]))
    assert 0.5 < out["one"]["band_share_force_power"] < 1
    assert out["white_noise"]["frequency_integral"] >= out["force_velocity_power"] \
        >= out["power_balance_bound"]
