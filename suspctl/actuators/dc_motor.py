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
(8.14) (:func:`suspctl.evaluation.self_powered.mode_code`); σ = sgn v (sgn i* at v = 0):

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

The circuit and the states' rates are the functions below, which the engine runs compiled
when the motor knows the vehicle's stroke-velocity array (``strokes``) and the methods
call otherwise.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from suspctl.actuators.protocol import no_begin
from suspctl.evaluation.self_powered import BRAKE, DRIVE, REGENERATION, mode_code
from suspctl.kernels import Kernel, compiled, jitable, vector
from suspctl.vehicles.stroke_rates import stroke_velocity

# The kernels' parameters: [R, ki, C, the vehicle's stroke-velocity array
# (:mod:`suspctl.vehicles.stroke_rates`)].
_STROKES = 3


@jitable
def switches(R, ki, ec, i_star, v):
    """Current i (A), polarity p, Rvar (Ω) and mode (:class:`Circuit`) of one motor with
    resistance R (Ω) and force constant ki (N/A) at capacitor voltage ec (V), desired
    current i* (A) and stroke velocity v (m/s): (8.17)–(8.24), see the module docstring.
    The switches put p·ec in the loop, whose voltage p·ec − ki·v drives i through
    R + Rvar; Rvar = (p·ec − ki·v)/i* − R makes i = i* wherever that is not negative, and
    elsewhere Rvar = 0 and the current falls short."""
    mode = mode_code(R, ki, i_star, v)
    sigma = np.sign(v) if v != 0 else np.sign(i_star)
    emf, need = ki * abs(v), abs(i_star)
    drive = mode == DRIVE
    closed = not drive or (ec > emf and need > 0)  # S opens in drive below the back EMF
    if (drive and closed) or (mode == REGENERATION and emf - ec >= R * need):
        polarity = sigma  # driving (8.18), or charging (8.23)
    elif mode == BRAKE and ec > 0:
        polarity = -sigma  # (8.21)
    else:
        polarity = 0.0  # S open (8.19), or shorted: empty capacitor, (8.24)
    if not closed:
        return 0.0, polarity, np.inf, mode
    loop = polarity * ec - ki * v
    needed = loop / i_star  # closed: i* ≠ 0 (brake and regeneration have i·v < 0)
    if needed >= R:  # R + Rvar for i = i*
        return i_star, polarity, needed - R, mode
    return loop / R, polarity, 0.0, mode


@jitable
def circuit_state(R, ki, ec, i_star, v):
    """:func:`switches` of each motor, for float arrays (one size) of ec, i* and v."""
    n = ec.size
    current, polarity, resistor = np.empty(n), np.empty(n), np.empty(n)
    mode = np.empty(n, np.int64)
    for j in range(n):
        current[j], polarity[j], resistor[j], mode[j] = switches(R, ki, ec[j], i_star[j],
                                                                  v[j])
    return current, polarity, resistor, mode


@jitable
def state_rate(resistance, capacitance, current, polarity, resistor):
    """[ėc; Q̇] of the motors: C·ėc = −p·i, Q̇ = (R + Rvar)·i² (no heat with S open)."""
    rvar = np.where(np.isfinite(resistor), resistor, 0.0)
    heat = (resistance + rvar) * current**2
    return np.concatenate((-polarity * current / capacitance, heat))


@jitable
def _kernel_circuit(p, xa, commanded, x):
    """The circuit at a stage: ec = xa[:n], i* = F*/ki, v from the strokes array."""
    ki = p[1]
    return circuit_state(p[0], ki, xa[:commanded.size], commanded / ki,
                         stroke_velocity(p[_STROKES:], x))


def _applied(p, t, xa, commanded, x):
    """F = ki·i."""
    return p[1] * _kernel_circuit(p, xa, commanded, x)[0]


def _rate(p, t, xa, commanded, x):
    current, polarity, resistor, _ = _kernel_circuit(p, xa, commanded, x)
    return state_rate(p[0], p[2], current, polarity, resistor)


class Circuit(NamedTuple):
    """The circuit of each motor at one instant."""

    current: np.ndarray
    """i (A); F = ki·i."""
    polarity: np.ndarray
    """p: the capacitor in the loop with voltage p·ec (±1), or 0 (shorted or open)."""
    resistor: np.ndarray
    """Rvar (Ω); inf when switch S is open."""
    mode: np.ndarray
    """Codes of :func:`suspctl.evaluation.self_powered.mode_code` for i*."""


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
    strokes: np.ndarray | None = field(default=None, compare=False)
    """The vehicle's stroke-velocity array (:mod:`suspctl.vehicles.stroke_rates`), which
    the compiled run needs; None: the motor runs in Python only."""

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
        i* (A) and stroke velocities v (m/s) (:func:`switches`)."""
        arrays = np.broadcast_arrays(*(np.asarray(a, dtype=float)
                                       for a in (voltage, desired_current, velocity)))
        state = compiled(circuit_state)(self.resistance, self.force_constant,
                                        *(vector(a.ravel()) for a in arrays))
        return Circuit(*(a.reshape(arrays[0].shape) for a in state))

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

    def kernel(self) -> Kernel | None:
        m = self.motor
        if m.strokes is None:
            return None
        params = np.concatenate([[m.resistance, m.force_constant, m.capacitance],
                                 m.strokes]).astype(float)
        return Kernel({"begin": no_begin, "applied": _applied, "rate": _rate}, params)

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
        return state_rate(self.motor.resistance, self.motor.capacitance, c.current,
                          c.polarity, c.resistor)
