"""The quarter-car bench as the laws of Sects. 4.1 and 5.2 see it, (4.5) and (5.26):
x1 = zs, x2 = żs, x3 = zu, x4 = żu with ms·ẋ2 = φ(x) + u + fΔ, φ = −Fd − Fs (ψ of (5.26)),
and the model the laws compensate φ with: the vehicle's own spring and damper
coefficients, or others (a model error) given by the design. The laws' kernels read the
model through the array [ks1, kn1, be, bc] (:func:`model_parameters`)."""

from __future__ import annotations

import dataclasses

import numpy as np

from suspctl.errors import ExperimentError
from suspctl.kernels import jitable
from suspctl.vehicles.corners import cubic_spring, piecewise_damper
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear


@jitable
def bench_suspension(model, x):
    """φ = −Fd − Fs of (4.5) (ψ of (5.26)) for the model [ks1, kn1, be, bc] at a state
    x = [zs, żs, zu, żu] (4,) (in a kernel) or along a trajectory (4, N)."""
    return -(cubic_spring(model[0], model[1], x[0] - x[2])
             + piecewise_damper(model[2], model[3], x[1] - x[3]))


def model_parameters(model: QuarterCarNonlinear) -> np.ndarray:
    """[ks1, kn1, be, bc] of ``model``, the law's model in its kernels."""
    return np.array([model.ks1, model.kn1, model.be, model.bc], dtype=float)


def law_model(vehicle, model_params: dict[str, float]) -> QuarterCarNonlinear:
    """The bench a law compensates: the vehicle with ``model_params`` in place of its own."""
    if not isinstance(vehicle, QuarterCarNonlinear):
        raise ExperimentError("this law is written for the quarter-car bench (vehicle.model: "
                              "quarter_car_nonlinear)", key="type")
    return dataclasses.replace(vehicle, **model_params)
