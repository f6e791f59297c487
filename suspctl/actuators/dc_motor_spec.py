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
from suspctl.evaluation.self_powered import (iso_road_psd, power_balance_bound, run_energy,
                                             sign_map, white_noise_criterion,
                                             white_noise_powers)
from suspctl.roads.iso8608 import Iso8608Spec
from suspctl.vehicles.signals import Kind

MOTOR_DAMPING_SPAN = 4.0
"""The loop metrics give Ē_s of other motors for ki²/R from the law's threshold divided by
this to the threshold times it (17 points, evenly on a log scale, the threshold the
middle one)."""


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
        """One motor per actuator of ``model``, across its stroke velocity (in the compiled
        run: the array ``stroke_parameters`` of :mod:`suspctl.vehicles.stroke_rates`)."""
        return self._motor(model.stroke_velocity, getattr(model, "stroke_parameters", None))

    def _motor(self, stroke_velocity, strokes=None) -> RegenerativeMotor:
        return RegenerativeMotor(stroke_velocity, self.resistance, self.force_constant,
                                 self.capacitance, self.initial_voltage, strokes)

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
        """Ē_s of (8.11)–(8.13) (W) for the ideal closed loop with this motor; negative:
        self-powered. Ē_s = (R/ki²)·E[F²] + E[F·v] for unit-intensity white road velocity,
        so the law is self-powered by a motor exactly when its shorted damping ki²/R
        (motor_damping) exceeds E[F²]/(−E[F·v]) (threshold_damping); power_balance_bound
        is the least E[F·v] any law reaches on this car, so Ē_s ≥ E[F·v] ≥ it.
        over_motor_damping: Ē_s of other motors (ki²/R on a grid) for the same law, for
        white noise and on each road; sign_map: the law scaled. Each ISO road of the
        experiment: Ē_s with its G0 and band (average_power, W), that times the input's
        duration (energy_over_duration, J: what the source would supply over the run for
        the law's exact force with no series resistor), and the shares of the white-noise
        E[F²] and E[F·v] that the road's band holds."""
        R, ki = self.resistance, self.force_constant
        p_ff, p_fv = white_noise_powers(cl)
        threshold = p_ff / -p_fv if p_fv < 0 else float("inf")
        centre = threshold if np.isfinite(threshold) else ki**2 / R
        damping = centre * np.geomspace(1 / MOTOR_DAMPING_SPAN, MOTOR_DAMPING_SPAN, 17)
        scales = [0.25, 0.5, 0.75, 1.0, 1.5]
        m = sign_map(plant, law, [R], [ki], scales)
        white = white_noise_criterion(cl, R, ki)
        out = {"motor_damping": ki**2 / R,
               "white_noise": white,
               "self_powered": bool(white["frequency_integral"] < 0),
               "force_power": p_ff, "force_velocity_power": p_fv,
               "threshold_damping": threshold,
               "power_balance_bound": power_balance_bound(plant),
               "over_motor_damping": {"motor_damping": damping.tolist(),
                                      "white_noise": (p_ff / damping + p_fv).tolist()},
               "sign_map": {"gain_scale": scales,
                            "threshold_damping": m["threshold_damping"].tolist(),
                            "self_powered": m["self_powered"][:, 0, 0].tolist()}}
        for name, spec in inputs.items():
            if isinstance(spec, Iso8608Spec):
                level, band = iso_road_psd(spec)
                road = sign_map(plant, law, [R], [ki], [1.0], level=level, band=band)
                ff, fv = road["force_power"][0], road["force_velocity_power"][0]
                power = float(road["average_power"][0, 0, 0])
                out[name] = {"average_power": power,
                             "energy_over_duration": power * spec.duration,
                             "band_share_force_power": ff / (level * p_ff),
                             "band_share_force_velocity_power": fv / (level * p_fv)}
                out["over_motor_damping"][name] = (ff / damping + fv).tolist()
        return out
