"""The self-powered criterion of Sect. 8.2 and the operating zones of Sect. 8.1.2 / 8.3.

A DC motor (armature resistance R, force constant ki = kE, (8.7)) between the masses makes
F = ki·i; with the back EMF kE·v of the stroke velocity v the source must supply
Us = R·i + kE·v (8.3) and so the power Ps = Us·i = R·i² + ki·v·i (8.5), of which
Pa = ki·v·i (8.4) goes into the suspension.

Criterion (8.11)–(8.13): with G_i, G_v the closed-loop frequency responses from the road
velocity to the current i = F/ki and to v, and G0 the road-velocity PSD,

    Ē_s = (1/π) ∫₀^∞ e_s(ω) G0(ω) dω,   e_s = R|G_i|² + ki|G_v||G_i| cos(φv − φi)   (8.12),

the mean power (W) the source supplies — a power, though the book calls it an energy
consumption; Ē_s < 0: the suspension regenerates more than it spends and can run from a
capacitor. G0 is the two-sided PSD per rad/s, E[w²] = (1/π)∫₀^∞ G0 dω, i.e. the noise
intensity q of a white road velocity (E[w(t)w(t + τ)] = q·δ(τ)), so G0 = 1 is the
unit-intensity white noise of (8.13) (Ē_s in W per m²/s of intensity) and an ISO 8608 road
whose road velocity has the one-sided PSD S ((m/s)²/Hz) on its band has G0 = S/2 there
(Gq̇/2 read one-sided, Gq̇ read two-sided, :mod:`suspctl.roads.iso8608`). For white noise
Ē_s is also (R/ki²)·E[F²] + E[F·v] from the controllability Gramian, the second way.

Because G_i = G_F/ki, Ē_s = (R/ki²)·P_FF + P_Fv is affine in R/ki² (P_FF = E[F²],
P_Fv = E[F·v]): a motor self-powers a law iff its shorted damping ki²/R (8.9) exceeds
c* = P_FF / (−P_Fv), which :func:`sign_map` reports per gain scale. No motor brings Ē_s
below P_Fv, and no controller brings P_Fv below the car's power-balance bound
(:func:`power_balance_bound`).

The circuit of Sect. 8.3 has no converter: it charges the capacitor only in regeneration
while the back EMF beats the capacitor and the armature drop, ki|v| ≥ ec + R|i|, which
caps what any motor can store on a road (:func:`charging_bound`) far more tightly than the
mechanical work the suspension gives up.

Mode variable (8.14) γ = (R/ki)·(i/v), v ≠ 0: Pa = (ki²/R)·γ·v² (8.15) and
Ps = (ki²/R)·γ(γ + 1)·v² (8.16) (the book writes the factor as ceq, meaning |ceq| = ki²/R
of (8.9)), so Table 8.1 reads:

    γ ≥ 0        Zone I    Pa ≥ 0, Ps ≥ 0   drive mode
    γ ≤ −1       Zone II   Pa < 0, Ps ≥ 0   brake mode
    −1 < γ < 0   Zone III  Pa < 0, Ps < 0   regeneration mode

:func:`mode_code` decides without dividing by v: i·v ≥ 0 is γ ≥ 0 (v = 0 counts as drive:
the motor is at rest and any current needs the source), R·i·v ≤ −ki·v² is γ ≤ −1.
"""

from __future__ import annotations

from enum import Enum

import numpy as np
from scipy.linalg import solve_continuous_lyapunov

from suspctl import conic
from suspctl.errors import SuspctlError
from suspctl.controllers.closed_loop import ClosedLoop, close_loop
from suspctl.controllers.linear import LinearController
from suspctl.evaluation.frequency import response
from suspctl.kernels import jitable
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.vehicles.linear_plant import LinearPlant


class Mode(str, Enum):
    """The working modes of Table 8.1, in the order of their codes from :func:`mode_code`."""

    DRIVE = "drive"
    """Zone I: the source drives the motor (Pa ≥ 0, Ps ≥ 0)."""
    BRAKE = "brake"
    """Zone II: the motor brakes and the source still supplies (Pa < 0, Ps ≥ 0)."""
    REGENERATION = "regeneration"
    """Zone III: the motor brakes and charges the source (Pa < 0, Ps < 0)."""


MODES = tuple(Mode)
DRIVE, BRAKE, REGENERATION = range(3)
"""Codes of :func:`mode_code`: MODES[code] is the mode."""

WHITE_NOISE_BAND = (1e-4, 1e5)
"""ω range (rad/s) of the white-noise frequency integral (as for the H2 norm)."""


@jitable
def mode_code(resistance, force_constant, current, velocity):
    """Table 8.1 by the mode variable γ = (R/ki)(i/v) (8.14): the code (DRIVE, BRAKE,
    REGENERATION) of one (i, v) pair (A, m/s), as the circuit of Sect. 8.3
    (:mod:`suspctl.actuators.dc_motor`) calls it, compiled or not."""
    iv = current * velocity
    if iv >= 0:
        return DRIVE
    if resistance * iv <= -force_constant * (velocity * velocity):
        return BRAKE
    return REGENERATION


def mode_times(codes: np.ndarray, dt: float) -> dict[str, float]:
    """Time (s) spent in each mode: dt for each code of :func:`mode_code`, one per step."""
    counts = np.bincount(np.asarray(codes).ravel(), minlength=len(MODES))
    return {m.value: float(c * dt) for m, c in zip(MODES, counts)}


def run_energy(motor, actuator_state: np.ndarray, commanded: np.ndarray,
               velocity: np.ndarray, dt: float) -> dict:
    """The energy account of a run through the regeneration circuit (a
    :class:`~suspctl.actuators.dc_motor.RegenerativeMotor`, the only actuator of its chain,
    so its states are the run's ``actuator_state`` [ec; Q] and ``commanded`` is F*): with
    n motors, arrays (n, N) on the step grid; energies (J) and times (s) summed over motors.

    capacitor_work: W_C = ∫ p·ec·i dt of (8.26), negative when the capacitor gained;
    resistive_heat: Q in R + Rvar; mechanical_work: ∫F·v dt into the suspension (trapezoid;
    W_C = Q + ∫F·v ≥ ∫F·v); initial_voltage, final_voltage: ec(0) and ec at the end (V);
    mode_time: Table 8.1's modes of the desired current; circuit_time: capacitor connected,
    motor shorted, switch S open; charging_time: the capacitor taking energy;
    capacitor_work_charging: the part of W_C while it charges (≤ 0, and ≤ W_C);
    capacitor_work_floor, capacitor_work_floor_voltage: the least W_C the circuit allows
    this motor on the run's desired forces and stroke velocities, with the capacitor held at
    the best voltage (and that voltage), −:func:`charging_bound`;
    capacitor_work_floor_any_motor: the same for R/ki² → 0, any motor;
    force_shortfall_rms: RMS of the applied minus the desired force (N)."""
    n = commanded.shape[0]
    ec, heat = actuator_state[:n], actuator_state[n:2 * n]
    c = motor.circuit(ec, commanded / motor.force_constant, velocity)
    force = motor.force_constant * c.current
    # Each step from t[k] to t[k + 1] counts in the state at t[k].
    p, closed = c.polarity[:, :-1], np.isfinite(c.resistor[:, :-1])
    delivered = p * ec[:, :-1] * c.current[:, :-1]  # the capacitor's power (W)
    ratio = motor.resistance / motor.force_constant**2
    bound, speed = charging_bound(commanded, velocity, dt, ratio)
    return {
        "capacitor_work": float(np.sum(motor.capacitor_work(ec[:, -1]))),
        "resistive_heat": float(np.sum(heat[:, -1])),
        "mechanical_work": float(np.sum(np.trapezoid(force * velocity, dx=dt, axis=-1))),
        "initial_voltage": float(motor.initial_voltage),
        "final_voltage": ec[:, -1].tolist(),
        "mode_time": mode_times(c.mode[:, :-1], dt),
        "circuit_time": {"capacitor": float(np.sum(p != 0) * dt),
                         "shorted": float(np.sum(closed & (p == 0)) * dt),
                         "open": float(np.sum(~closed) * dt)},
        "charging_time": float(np.sum(p * c.current[:, :-1] < 0) * dt),
        "capacitor_work_charging": float(np.sum(np.minimum(delivered, 0.0)) * dt),
        "capacitor_work_floor": -float(np.sum(bound)),
        "capacitor_work_floor_voltage": (motor.force_constant * speed).tolist(),
        "capacitor_work_floor_any_motor": -float(np.sum(charging_bound(commanded, velocity,
                                                                       dt)[0])),
        "force_shortfall_rms": float(np.sqrt(np.mean((force - commanded) ** 2))),
    }


def charging_bound(force: np.ndarray, velocity: np.ndarray, dt: float,
                   resistance_ratio: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """The most energy (J) the circuit of Sect. 8.3 can put into a capacitor held at one
    voltage ec over a run with desired forces F* and stroke velocities v (n, N) on the step
    grid (each step counts at its start), per motor, and the ratio u = ec/ki (m/s) that
    reaches it.

    The capacitor takes energy only in regeneration (F*·v < 0) while ki|v| ≥ ec + R|i*|
    ((8.23); otherwise the motor is shorted, (8.24)), and then at the rate ec·|i*| = u·|F*|
    (i* = F*/ki). With w = |v| − (R/ki²)|F*| (``resistance_ratio`` = R/ki²) it takes
    u·∫|F*|·[w ≥ u] dt, which is largest at one of the instants' w: sorted in decreasing
    order, the best of w_k·Σ_{j≤k}|F*_j|·dt. It depends on the motor only through R/ki²;
    R/ki² = 0 bounds every motor. It ignores what drive and brake draw from the capacitor,
    so −W_C ≤ the energy taken ≤ this bound (for a capacitor large enough to hold its
    voltage over the run: a run's account gives its final voltage)."""
    f = np.abs(np.atleast_2d(force)[:, :-1])
    v = np.atleast_2d(velocity)[:, :-1]
    w = np.where(np.atleast_2d(force)[:, :-1] * v < 0, np.abs(v) - resistance_ratio * f, 0.0)
    order = np.argsort(-w, axis=-1, kind="stable")
    w_sorted = np.take_along_axis(w, order, axis=-1)
    energy = w_sorted * np.cumsum(np.take_along_axis(f, order, axis=-1), axis=-1) * dt
    best = np.argmax(energy, axis=-1)[:, None]
    top = np.take_along_axis(energy, best, axis=-1)[:, 0]
    speed = np.take_along_axis(w_sorted, best, axis=-1)[:, 0]
    reached = top > 0
    return np.where(reached, top, 0.0), np.where(reached, speed, 0.0)


def power_transfer(resistance: float, force_constant: float, g_i: np.ndarray,
                   g_v: np.ndarray) -> np.ndarray:
    """e_s(ω) of (8.12) from the responses of the current and the stroke velocity (…, n_w):
    R|G_i|² + ki|G_v||G_i|cos(φv − φi), summed over independent unit disturbances."""
    cross = np.abs(g_v) * np.abs(g_i) * np.cos(np.angle(g_v) - np.angle(g_i))
    return np.sum(resistance * np.abs(g_i) ** 2 + force_constant * cross, axis=-1)


def iso_road_psd(spec: Iso8608Spec) -> tuple[float, tuple[float, float]]:
    """G0 of an ISO 8608 road: the level S/2 ((m/s)² per rad/s, two-sided) of the one-sided
    road-velocity PSD S of its convention (Gq̇/2 one-sided, Gq̇ two-sided) and its band
    2π·V·(n_min, n_max) (rad/s)."""
    w = 2 * np.pi * spec.speed
    return spec.velocity_psd() / 2, (w * spec.n_min, w * spec.n_max)


def criterion(cl: ClosedLoop, resistance: float, force_constant: float, *, level: float = 1.0,
              band: tuple[float, float] = WHITE_NOISE_BAND, n: int = 40000,
              force: str = "force") -> float:
    """Ē_s (8.11) (W) by the frequency integral of (8.12) on a logarithmic grid of ``band``
    (rad/s) with the flat G0 = ``level``; the defaults are the white noise of (8.13).
    ``force`` names the motor's force signal; its stroke velocity is the signal's
    ``velocity``."""
    w = np.geomspace(*band, n)
    g_f, g_v = _responses(cl, force, w)
    e_s = power_transfer(resistance, force_constant, g_f / force_constant, g_v)
    return float(level * np.trapezoid(e_s, w) / np.pi)


def white_noise_powers(cl: ClosedLoop, force: str = "force") -> tuple[float, float]:
    """P_FF = E[F²] (N²) and P_Fv = E[F·v] (W) of the closed loop on unit-intensity white
    road velocity, from the Gramian A W + W Aᵀ + Bw Bwᵀ = 0 (infinite when the road feeds
    F or v directly)."""
    c_f, c_v = cl.C[force], cl.C[cl.signals[force].velocity]
    if np.any(cl.F[force]) or np.any(cl.F[cl.signals[force].velocity]):
        return float("inf"), float("inf")
    W = solve_continuous_lyapunov(cl.A, -cl.Bw @ cl.Bw.T)
    return float(np.trace(c_f @ W @ c_f.T)), float(np.trace(c_f @ W @ c_v.T))


def white_noise_criterion(cl: ClosedLoop, resistance: float, force_constant: float,
                          force: str = "force") -> dict[str, float]:
    """Ē_s of (8.13) (W per unit intensity) two ways: the frequency integral and
    (R/ki²)·E[F²] + E[F·v] from the Gramian (:func:`white_noise_powers`)."""
    integral = criterion(cl, resistance, force_constant, force=force)
    p_ff, p_fv = white_noise_powers(cl, force)
    gram = resistance / force_constant**2 * p_ff + p_fv
    return {"frequency_integral": integral, "gramian": gram,
            "rel_diff": abs(integral - gram) / max(abs(integral), abs(gram), 1e-300)}


def power_balance_bound(plant: LinearPlant, force: str = "force") -> float:
    """The least E[F·v] (W per unit intensity) any controller can reach on this car with
    unit-intensity white road velocity: a bound on Ē_s for every motor and law.

    The car without its actuators is passive at the actuators' port: a storage ½xᵀMx with
    M ⪰ 0, AᵀM + MA ⪯ 0 and MB = Cvᵀ (so that xᵀMB·F = F·v, the actuators' power; the car's
    mechanical energy, M = diag(ks, kt, ms, mu) for the quarter car (2.1), is one). For a
    stationary closed loop, whatever the law, 0 = E[d(½xᵀMx)/dt] = E[F·v] +
    ½E[xᵀ(AᵀM + MA)x] + ½·tr(BwᵀMBw) (the last term the power the white road puts in), so
    E[F·v] ≥ −½·tr(BwᵀMBw). The bound is the best over M, a small semidefinite program
    (cvxpy, CLARABEL); the mechanical energy gives −(kt + ct²/mu)/2 for the quarter car.
    ``force`` names the actuators' force signal (u itself); v is its ``velocity``."""
    import cvxpy as cp

    velocity = plant.output(force).signal.velocity
    c_v = plant.output(velocity).C
    n = plant.n_states
    M = cp.Variable((n, n), symmetric=True)
    lyap = plant.A.T @ M + M @ plant.A
    problem = cp.Problem(cp.Minimize(cp.trace(plant.Bw.T @ M @ plant.Bw)),
                         [M >> 0, 0.5 * (lyap + lyap.T) << 0, M @ plant.B == c_v.T])
    conic.solve(problem, "CLARABEL")
    if problem.status != cp.OPTIMAL:
        raise SuspctlError(f"the power-balance bound's semidefinite program ended "
                           f"{problem.status}")
    return float(-0.5 * problem.value)


def sign_map(plant: LinearPlant, controller: LinearController, resistances, force_constants,
             scales, *, level: float = 1.0, band: tuple[float, float] = WHITE_NOISE_BAND,
             n: int = 40000, force: str = "force") -> dict:
    """Ē_s over motors (R, ki) and gain scales α (the law α·u), from P_FF = E[F²] and
    P_Fv = E[F·v] of each scaled closed loop: Ē_s = (R/ki²)·P_FF + P_Fv. Returns the axes,
    ``average_power`` (α, R, ki) in W, ``self_powered`` (Ē_s < 0) and, per α, the
    ``threshold_damping`` c* = P_FF/(−P_Fv) (N·s/m; inf when P_Fv ≥ 0) that ki²/R must
    exceed."""
    R = np.asarray(resistances, dtype=float)
    ki = np.asarray(force_constants, dtype=float)
    alpha = np.asarray(scales, dtype=float)
    w = np.geomspace(*band, n)
    p_ff, p_fv = np.empty(alpha.size), np.empty(alpha.size)
    for j, a in enumerate(alpha):
        k = controller
        cl = close_loop(plant, LinearController(k.Ac, k.Bc, a * k.Cc, a * k.Dc, k.Cy))
        g_f, g_v = _responses(cl, force, w)
        p_ff[j] = level * np.trapezoid(np.sum(np.abs(g_f) ** 2, axis=-1), w) / np.pi
        p_fv[j] = level * np.trapezoid(np.sum(np.real(g_v * np.conj(g_f)), axis=-1), w) / np.pi
    ratio = R[:, None] / ki[None, :] ** 2
    power = ratio[None, :, :] * p_ff[:, None, None] + p_fv[:, None, None]
    threshold = np.full(alpha.size, np.inf)
    threshold[p_fv < 0] = p_ff[p_fv < 0] / -p_fv[p_fv < 0]
    return {"resistance": R, "force_constant": ki, "scale": alpha, "average_power": power,
            "self_powered": power < 0, "force_power": p_ff, "force_velocity_power": p_fv,
            "threshold_damping": threshold}


def _responses(cl: ClosedLoop, force: str, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """G_F and G_v (F, n_w) of the force signal and its stroke velocity at ω = w (rad/s)."""
    f_hz = w / (2 * np.pi)
    g_f = response(cl, force, f_hz)[:, 0, :]
    g_v = response(cl, cl.signals[force].velocity, f_hz)[:, 0, :]
    return g_f, g_v
