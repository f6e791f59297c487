"""The ``dc_motor_regenerative`` entry of a controller's ``actuator:`` list: the linear DC
motor and energy-regeneration circuit of Sect. 8.3 (:mod:`suspctl.actuators.dc_motor`).
The book gives no motor; R, ki and the capacitor are settings, with the datasheet they
come from stated in the experiment file."""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np

from suspctl.actuators.capabilities import DrawnStates, LoopMetrics, RunAccount
from suspctl.actuators.dc_motor import RegenerativeMotor
from suspctl.actuators.spec import ActuatorSpec
from suspctl.limits import Limits
from suspctl.section import NonNegative, Positive
from suspctl.evaluation.self_powered import (criterion, iso_road_psd, run_energy, sign_map,
                                             white_noise_criterion)
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.vehicles.signals import Kind


class DCMotorRegenerativeSpec(ActuatorSpec, LoopMetrics, RunAccount, DrawnStates):
    type: Literal["dc_motor_regenerative"]
    resistance: Positive
    """Armature resistance R (Ω)."""
    force_constant: Positive
    """ki = kE (N/A), (8.7)."""
    capacitance: Positive
    """Storage capacitor C (F)."""
    initial_voltage: NonNegative
    """Capacitor voltage ec(0) (V)."""

    metrics_title: ClassVar[str] = "the self-powered criterion (8.11)–(8.13)"
    account_title: ClassVar[str] = "energy through the regeneration circuit"
    states_caption: ClassVar[str] = "the capacitor voltage of the regeneration circuit"

    def build(self, limits: Limits, model) -> RegenerativeMotor:
        """One motor per actuator of ``model``, across its stroke velocity."""
        return self._motor(model.stroke_velocity)

    def _motor(self, stroke_velocity) -> RegenerativeMotor:
        return RegenerativeMotor(stroke_velocity, self.resistance, self.force_constant,
                                 self.capacitance, self.initial_voltage)

    def run_metrics(self, run, signals: dict, limits: Limits, dt: float) -> dict:
        """The run's energy account through the circuit (capacitor work W_C of (8.26),
        heat, mechanical work, time per mode of Table 8.1)."""
        velocity = np.vstack([run.signals[s.velocity] for s in signals.values()
                              if s.kind is Kind.FORCE])
        return run_energy(self._motor(None), run.actuator_state, run.commanded,
                          velocity, dt)

    def state_signals(self, run) -> dict[str, np.ndarray]:
        """The capacitor voltage of each motor (V)."""
        n = np.atleast_2d(run.commanded).shape[0]
        return {f"capacitor voltage ec{i + 1 if n > 1 else ''} (V)": run.actuator_state[i]
                for i in range(n)}

    def loop_metrics(self, cl, inputs: dict, plant, law) -> dict:
        """Ē_s of (8.11)–(8.13) for the ideal closed loop with this motor: white noise (two
        ways) and each ISO road of the experiment; negative: self-powered. And the sign
        map's summary: Ē_s = (R/ki²)·E[F²] + E[F·v], so the law scaled by α is self-powered
        by a motor exactly when its shorted damping ki²/R exceeds E[F²]/(−E[F·v])."""
        scales = [0.25, 0.5, 0.75, 1.0, 1.5]
        m = sign_map(plant, law, [self.resistance], [self.force_constant], scales)
        out = {"white_noise": white_noise_criterion(cl, self.resistance, self.force_constant),
               "sign_map": {"motor_damping": self.force_constant**2 / self.resistance,
                            "gain_scale": scales,
                            "threshold_damping": m["threshold_damping"].tolist(),
                            "self_powered": m["self_powered"][:, 0, 0].tolist()}}
        for name, spec in inputs.items():
            if isinstance(spec, Iso8608Spec):
                level, band = iso_road_psd(spec)
                out[name] = criterion(cl, self.resistance, self.force_constant, level=level,
                                      band=band)
        return out
