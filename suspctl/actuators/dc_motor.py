"""Linear DC motor with the energy-regeneration circuit of Sect. 8.3 (Fig. 8.7).

Motor (8.1)–(8.9), inductance neglected: force F = ki·i, back EMF kE·v with kE = ki (8.7)
and v the stroke velocity, so the loop through a source Us obeys Us = R·i + ki·v (8.3);
shorted (Us = 0), F = −(ki²/R)·v, the damper ceq = −ki²/R of (8.9).

Circuit: a storage capacitor C at voltage ec takes the place of the source; a variable
resistor Rvar in series sets the current; switch group B connects the capacitor with
either polarity, group A connects it or shorts the motor, switch S opens the loop. With
the capacitor's voltage p·ec in the loop (p = ±1, or 0 when shorted),

    i = (p·ec − ki·v) / (R + Rvar)                                 (8.17), (8.20), (8.22)

and the desired current i* = F*/ki (F* the controller's force) picks the mode by γ of
(8.14) (:func:`suspctl.evaluation.self_powered.classify`); σ = sgn v (sgn i* at v = 0):

- drive, γ ≥ 0: p = σ, Rvar = (ec − ki|v|)/|i*| − R (8.18), set to 0 when negative (the
  capacitor cannot make i*: the force falls short); S opens (i = 0) when ec ≤ ki|v|
  (8.19);
- brake, γ ≤ −1: p = −σ, Rvar = (ec + ki|v|)/|i*| − R (8.21), 0 when negative; with an
  empty capacitor (ec ≤ 0) the motor is shorted with Rvar = 0;
- regeneration, −1 < γ < 0: p = σ (charging), Rvar = (ki|v| − ec)/|i*| − R (8.23); when
  that is negative — the back EMF cannot beat ec + R|i*|, including ec > ki|v| — the motor
  is shorted with Rvar = ki|v|/|i*| − R (8.24) > 0 and the energy goes to heat. Both
  make i = i* exactly.

σ's sign is garbled in the extracted (8.18); the drive mode needs the current along v,
which fixes σ = sgn v. The states of each motor are ec (V), with C·ėc = −p·i (the
capacitor delivers p·ec·i), and the heat Q (J) of R + Rvar, Q̇ = (R + Rvar)·i², so that
½C·ec² + Q + ∫F·v dt is conserved. The capacitor's energy W_C = ∫ p·ec·i dt of (8.26)
is ½C(ec(0)² − ec²) (:meth:`RegenerativeMotor.capacitor_work`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from suspctl.evaluation.self_powered import BRAKE, DRIVE, REGENERATION, classify


class Circuit(NamedTuple):
    """The circuit of each motor at one instant."""

    current: np.ndarray
    """i (A); F = ki·i."""
    polarity: np.ndarray
    """p: the capacitor in the loop with voltage p·ec (±1), or 0 (shorted or open)."""
    resistor: np.ndarray
    """Rvar (Ω); inf when switch S is open."""
    mode: np.ndarray
    """Codes of :func:`suspctl.evaluation.self_powered.classify` for i*."""


@dataclass(frozen=True)
class RegenerativeMotor:
    stroke_velocity: Callable[[np.ndarray], np.ndarray] | None
    """Plant state x (n,) → v across each motor (n_motors,) (m/s); None for the circuit
    alone (the energy account of a finished run)."""
    resistance: float
    """Armature resistance R (Ω)."""
    force_constant: float
    """ki = kE (N/A = V·s/m)."""
    capacitance: float
    """Storage capacitor C (F), one per motor."""
    initial_voltage: float
    """ec(0) (V)."""

    def __post_init__(self):
        for name in ("resistance", "force_constant", "capacitance"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be positive, got {getattr(self, name)}")
        if self.initial_voltage < 0:
            raise ValueError(f"initial_voltage must be non-negative, got {self.initial_voltage}")

    @property
    def shorted_damping(self) -> float:
        """ceq = −ki²/R (N·s/m), (8.9)."""
        return -self.force_constant**2 / self.resistance

    def for_run(self, t: np.ndarray, n_inputs: int) -> "_MotorRun":
        return _MotorRun(self, n_inputs)

    def circuit(self, voltage, desired_current, velocity) -> Circuit:
        """Mode, switches, Rvar and current for capacitor voltages ec (V), desired currents
        i* (A) and stroke velocities v (m/s) (see the module docstring). The switches put
        p·ec in the loop, whose voltage p·ec − ki·v drives i through R + Rvar; Rvar =
        (p·ec − ki·v)/i* − R makes i = i* wherever that is not negative, and elsewhere
        Rvar = 0 and the current falls short."""
        R, ki = self.resistance, self.force_constant
        ec, i_star, v = (np.asarray(a, dtype=float) for a in (voltage, desired_current, velocity))
        mode = classify(R, ki, i_star, v)
        sigma = np.where(v != 0, np.sign(v), np.sign(i_star))
        emf, need = ki * np.abs(v), np.abs(i_star)
        drive = mode == DRIVE
        closed = ~drive | ((ec > emf) & (need > 0))  # S opens in drive below the back EMF
        charging = (mode == REGENERATION) & (emf - ec >= R * need)
        polarity = np.where((drive & closed) | charging, sigma,
                            np.where((mode == BRAKE) & (ec > 0), -sigma, 0.0))
        loop = polarity * ec - ki * v
        # Closed, i* ≠ 0 (brake and regeneration have i·v < 0): R + Rvar for i = i*.
        needed = np.divide(loop, i_star, out=np.zeros_like(loop), where=closed)
        exact = closed & (needed >= R)
        resistor = np.where(exact, needed - R, np.where(closed, 0.0, np.inf))
        current = np.where(exact, i_star, np.where(closed, loop / R, 0.0))
        return Circuit(current, polarity, resistor, mode)

    def capacitor_work(self, voltage) -> np.ndarray:
        """W_C = ∫ p·ec·i dt of (8.26) from t = 0 (J): ½C(ec(0)² − ec²); negative when the
        capacitor has gained energy."""
        return 0.5 * self.capacitance * (self.initial_voltage**2 - np.asarray(voltage) ** 2)


class _MotorRun:
    """n motors; state [ec (n); Q (n)]. The engine asks for the applied force and then for
    the derivative at the same stage, so the stage's circuit is kept for the second call
    (it is most of the run's time)."""

    def __init__(self, motor: RegenerativeMotor, n: int):
        self.motor, self.n = motor, n
        self.n_states = 2 * n
        self._stage: tuple[bytes, Circuit] | None = None

    def initial_state(self) -> np.ndarray:
        return np.concatenate([np.full(self.n, float(self.motor.initial_voltage)),
                               np.zeros(self.n)])

    def begin_step(self, k: int, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> None:
        pass

    def _circuit(self, xa: np.ndarray, commanded: np.ndarray, x: np.ndarray) -> Circuit:
        ec = xa[:self.n]
        key = ec.tobytes() + np.asarray(commanded).tobytes() + x.tobytes()
        if self._stage is None or self._stage[0] != key:
            m = self.motor
            self._stage = key, m.circuit(ec, commanded / m.force_constant, m.stroke_velocity(x))
        return self._stage[1]

    def applied(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                x: np.ndarray) -> np.ndarray:
        return self.motor.force_constant * self._circuit(xa, commanded, x).current

    def derivative(self, t: float, xa: np.ndarray, commanded: np.ndarray,
                   x: np.ndarray) -> np.ndarray:
        c = self._circuit(xa, commanded, x)
        rvar = np.where(np.isfinite(c.resistor), c.resistor, 0.0)  # open: i = 0, no heat
        heat = (self.motor.resistance + rvar) * c.current**2
        return np.concatenate([-c.polarity * c.current / self.motor.capacitance, heat])
