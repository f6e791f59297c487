"""The PD baseline of Sect. 4.1.3 on the quarter-car bench ("conventional PD controller …
kp = 6, ki = 5, which denote the P-gain and D-gain"), in the two structures the book
leaves open (docs/scenarios.md, Sect. 4.1). States x1 = zs, x2 = żs, x3 = zu, x4 = żu (4.5).

- :class:`PlainPd`, the textbook position loop on the body:

      u = −(kp·x1 + kd·x2),       kp in N/m, kd in N·s/m.

  With the book's numbers kp = 6 N/m is 0.7 % of ks1 = 900 N/m and kd = 5 N·s/m a
  skyhook damper of the size of the passive one (be, bc = 8, 7 N·s/m).

- :class:`CancellingPd`, Remark 4.11's limit of the TSM law (4.18)–(4.19): α1 → 1 (so
  α2 = 2α1/(1 + α1) → 1 by (4.16)) and the second term of (4.18), ms0·un, neglected:

      u = ms0·ueq = −φ(x) − ms0·(kd·x2 + kp·x1),   φ = −Fd − Fs,

  kp ↔ c1 (1/s²), kd ↔ c2 (1/s), which is why the book's PD gains 6, 5 equal its c1, c2.
  −φ = Fs + Fd cancels the suspension force with the law's model, so the body obeys
  ms·ẍ1 = −ms0·(kd·ẋ1 + kp·x1) + modelling errors: a linear, exponentially (not finite-time)
  stable loop (Remark 4.3).

Two classes rather than one with a ``structure`` option: the structures differ in their
parameters (the plain loop has no model and no ms0) and in the units of kp, kd, so one
class would carry fields that one structure ignores and gains whose units depend on a flag.
Both are static laws (no controller state).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.law import StaticLaw, no_rate
from suspctl.controllers.nonlinear.bench import bench_suspension, law_model, model_parameters
from suspctl.kernels import Kernel, compiled, vector
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear


# The plain loop's kernel parameters: [kp, kd].
def _plain_output(p, t, xi, x, measured):
    """u = −(kp·zs + kd·żs)."""
    return np.array([-(p[0] * x[0] + p[1] * x[1])])


# The cancelling loop's kernel parameters: [ms0, kp, kd, the model (bench.py)].
def _cancelling_output(p, t, xi, x, measured):
    """u = −φ − ms0·(kd·x2 + kp·x1) (Remark 4.11)."""
    return np.array([-bench_suspension(p[3:], x) - p[0] * (p[2] * x[1] + p[1] * x[0])])


@dataclass(frozen=True)
class PlainPd(StaticLaw):
    kind = "plain_pd"
    shown_as = "law"

    kp: float
    """P-gain (N/m)."""
    kd: float
    """D-gain (N·s/m)."""

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "PlainPd":
        return cls(parameters["kp"], parameters["kd"])

    @cached_property
    def _parameters(self) -> np.ndarray:
        return np.array([self.kp, self.kd], dtype=float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _plain_output, "derivative": no_rate}, self._parameters)

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        """u = −(kp·zs + kd·żs)."""
        return compiled(_plain_output)(self._parameters, float(t), vector(xi), vector(x),
                                       np.zeros(0))


@dataclass(frozen=True)
class CancellingPd(StaticLaw):
    kind = "cancelling_pd"
    shown_as = "law"

    model: QuarterCarNonlinear
    """The law's model of the suspension force: only ks1, kn1, be, bc are used."""
    ms0: float
    """Nominal sprung mass (kg)."""
    kp: float
    """P-gain (1/s²), c1 of (4.19) at α1 = 1."""
    kd: float
    """D-gain (1/s), c2 of (4.19) at α2 = 1."""

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "CancellingPd":
        p = parameters
        return cls(law_model(vehicle, p["model_params"]), p["ms0"], p["kp"], p["kd"])

    @cached_property
    def _parameters(self) -> np.ndarray:
        return np.concatenate([[self.ms0, self.kp, self.kd],
                               model_parameters(self.model)]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _cancelling_output, "derivative": no_rate},
                      self._parameters)

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        """u = −φ − ms0·(kd·x2 + kp·x1) (Remark 4.11)."""
        return compiled(_cancelling_output)(self._parameters, float(t), vector(xi), vector(x),
                                            np.zeros(0))
