"""The ``electro_hydraulic`` entry of a controller's ``actuator:`` list: one EH actuator
(7.3)/(7.27) per actuator of the vehicle (:mod:`suspctl.actuators.hydraulic`), across its
stroke velocity. Table 7.1 gives A, μ, Ps, βe, Vt, Ctp; ``command`` says what the law
commands: the valve opening (a law written for the valve, (7.10)) or a force, tracked by the
actuator's force loop of bandwidth ``force_loop_bandwidth``: ``proportional`` (force-error
feedback only) or ``compensated`` (Sect. 7.1's inner structure with the actuator's own
constants: a first-order lag); see :mod:`suspctl.actuators.hydraulic`.

The step. With the valve closed the oil column is a spring α·A² = 4βe·A²/Vt between body
and wheel (8.4e7 N/m with Table 7.1's values): on the body mass alone it is the ωn of
Sect. 7.2 (about 42 Hz for M = 1200 kg), between a 100 kg wheel and Table 7.1's body a
mode at 186 Hz, on a 25 kg wheel near 290 Hz. The spec finds the fastest eigenvalue λ of
the plant with the actuator at rest (its Jacobian by central differences, the force loop
included) and refuses a step above ``STEP_PER_RATE``/|λ|. RK4 is stable up to
|λ|·dt ≈ 2.83 on the imaginary axis. The measurement: the quarter car of Sect. 2.1 under
K of (2.44) through this actuator's proportional loop at ωf = 200 1/s (|λ| = 1540 1/s) on
the bump of (1.8); every signal's RMS against |λ|·dt = 0.05 moved 0.015 % at
|λ|·dt = 0.5, 0.03 % at 1, 0.07 % at 2, 0.1 % at 2.8, and the run diverged at 3. The limit
1 keeps a margin of about 3 to instability for what a law adds to the loop; the law's own
speed is the half-step check's (``simulation.step_check``).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import model_validator

from suspctl.actuators.capabilities import LoopResponse, StepLimit
from suspctl.actuators.hydraulic import ElectroHydraulic
from suspctl.actuators.hydraulic_loop import on_augmented, with_actuator
from suspctl.actuators.spec import ActuatorSpec
from suspctl.controllers.closed_loop import close_loop
from suspctl.evaluation.frequency import response
from suspctl.limits import Limits
from suspctl.section import Positive

STEP_PER_RATE = 1.0
"""The largest |λ|·dt allowed (the measurement behind it: the module docstring)."""


class ElectroHydraulicSpec(ActuatorSpec, StepLimit, LoopResponse):
    type: Literal["electro_hydraulic"]
    area: Positive
    """Piston area A (m²); Table 7.1: 0.006."""
    flow_gain: Positive
    """μ of (7.3); Table 7.1: 2.32e8."""
    supply_pressure: Positive
    """Ps (Pa); Table 7.1: 5e6."""
    bulk_modulus: Positive
    """The true effective bulk modulus βe (Pa); Table 7.1: 700e6 (range 200–800 MPa)."""
    total_volume: Positive
    """Vt (m³); Table 7.1: 1.2e-3. With βe it gives α = 4βe/Vt."""
    leakage: Positive
    """Total leakage coefficient Ctp (m⁵/(N·s)); Table 7.1: 4e-13. β = α·Ctp."""
    command: Literal["valve_opening", "force"]
    """What the law commands: x_v (m), or a force (N) the actuator's force loop tracks."""
    force_loop: Literal["proportional", "compensated"] | None = None
    """The force loop around the valve; only with command: force."""
    force_loop_bandwidth: Positive | None = None
    """ωf (1/s) of the force loop; only with command: force."""

    @model_validator(mode="after")
    def _loop(self) -> "ElectroHydraulicSpec":
        force = self.command == "force"
        if force != (self.force_loop_bandwidth is not None) or force != (
                self.force_loop is not None):
            raise ValueError("force_loop and force_loop_bandwidth are given exactly when "
                             "command: force")
        return self

    @property
    def takes_force(self) -> bool:
        return self.command == "force"

    def build(self, limits: Limits, model) -> ElectroHydraulic:
        return self.actuator(model.stroke_velocity, len(model.actuator_names),
                             getattr(model, "stroke_parameters", None))

    def actuator(self, stroke_velocity, n: int, strokes=None) -> ElectroHydraulic:
        """n actuators across the stroke velocities ``stroke_velocity(x)`` (in the compiled
        run: the array ``strokes`` of :mod:`suspctl.vehicles.stroke_rates`)."""
        return ElectroHydraulic.from_fluid(
            bulk_modulus=self.bulk_modulus, total_volume=self.total_volume,
            stroke_velocity=stroke_velocity, n_states=n, area=self.area, mu=self.flow_gain,
            supply_pressure=self.supply_pressure, ctp=self.leakage,
            force_loop=self.force_loop_bandwidth, compensated=self.force_loop == "compensated",
            strokes=strokes)

    def loop_response(self, plant, law, output: str, f_hz: np.ndarray) -> np.ndarray:
        """G(j2πf) of w → output with the actuators linearised at rest in the loop
        (:mod:`suspctl.actuators.hydraulic_loop`)."""
        m = plant.B.shape[1]
        augmented = with_actuator(plant, self.actuator(None, m))
        return response(close_loop(augmented, on_augmented(law, m)), output, f_hz)

    def max_step(self, model, actuator: ElectroHydraulic) -> tuple[float, str]:
        rate = fastest_rate(model, actuator)
        return STEP_PER_RATE / rate, (
            f"the electro-hydraulic actuator's fastest mode has |λ| = {rate:.4g} 1/s "
            f"({rate / (2 * np.pi):.4g} Hz); RK4 needs |λ|·dt ≤ {STEP_PER_RATE:g}")


def fastest_rate(model, actuator: ElectroHydraulic) -> float:
    """max |λ| of the Jacobian of [ẋ; Ḟ] at rest (x = 0, F = 0, zero command, no road),
    by central differences: the oil column on body and wheels, and the force loop."""
    n, m = len(model.state_names), actuator.n_states
    wheels = np.zeros(len(model.wheel_positions))
    zero = np.zeros(m)

    def f(z):
        x, F = z[:n], z[n:]
        return np.concatenate([model.rhs(0.0, x, F, wheels, wheels),
                               actuator.derivative(0.0, F, zero, x)])

    steps = np.concatenate([np.full(n, 1e-7), np.full(m, 1e-2)])
    J = np.column_stack([(f(h * e) - f(-h * e)) / (2 * h)
                         for h, e in zip(steps, np.eye(n + m))])
    return float(np.max(np.abs(np.linalg.eigvals(J))))
