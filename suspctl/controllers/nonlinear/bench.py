"""The quarter-car bench as the laws of Sects. 4.1 and 5.2 see it, (4.5) and (5.26):
x1 = zs, x2 = żs, x3 = zu, x4 = żu with ms·ẋ2 = φ(x) + u + fΔ, φ = −Fd − Fs (ψ of (5.26)),
and the model the laws compensate φ with: the vehicle's own spring and damper
coefficients, or others (a model error) given by the design."""

from __future__ import annotations

import dataclasses

import numpy as np

from suspctl.errors import ExperimentError
from suspctl.vehicles.corners import cubic_spring, piecewise_damper
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear

def suspension_force(model: QuarterCarNonlinear, x: np.ndarray) -> np.ndarray:
    """φ = −Fd − Fs of (4.5) (ψ of (5.26)) with ``model``'s ks1, kn1, be, bc, for a state
    x = [zs, żs, zu, żu] (4,) or a trajectory (4, N)."""
    x = np.asarray(x, dtype=float)
    return -(cubic_spring(model.ks1, model.kn1, x[0] - x[2])
             + piecewise_damper(model.be, model.bc, x[1] - x[3]))


def law_model(vehicle, model_params: dict[str, float]) -> QuarterCarNonlinear:
    """The bench a law compensates: the vehicle with ``model_params`` in place of its own."""
    if not isinstance(vehicle, QuarterCarNonlinear):
        raise ExperimentError("this law is written for the quarter-car bench (vehicle.model: "
                              "quarter_car_nonlinear)", key="type")
    return dataclasses.replace(vehicle, **model_params)
