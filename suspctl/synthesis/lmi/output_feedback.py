"""Sect. 3.2: constrained H∞ control by full-order dynamic output feedback (3.36),
η̇ = A_K η + B_K y, u = C_K η + D_K y, from the sensors y = C x of ``measured``.

Finite frequency (``finite_frequency_output_feedback``): the inequalities of Theorem 3.5,
(3.28)–(3.31) with the band inequality (3.29), written for the closed loop (3.39) with
its slack F̄ (2n×2n) and made linear by the change of variables of change_of_variables.py
(F̄ Π2 = Π1, the "multiplier expansion" of the text); γ bounds σ̄ of w → z̈s over the band.

Entire frequency (``entire_frequency_output_feedback``), Theorem 3.8: with
P̄c = [[X, I], [I, Y]] and Āe = Π2ᵀ A_cl Π1, B̄e = Π2ᵀ B_cl, C̄e1 = C_cl Π1, C̄e2 = C2_cl Π1,

    (3.47)  [[[Āe]s, B̄e, C̄e1ᵀ], [*, −γ² I, 0], [*, *, −I]] < 0,
    (3.48)  [[−I, √ρ {C̄e2}_i], [*, −P̄c]] < 0   for each constrained row i,

the congruence by Π1 of the bounded-real inequality for V = ξᵀ P_cl ξ (P_cl Π1 = Π2):
V̇ + |z1|² − γ²|w|² < 0, so the loop is stable, ‖T‖∞ < γ and V(t) < V(0) + γ²‖w‖₂²;
from rest |{z2}_i| < 1 while ‖w‖₂² ≤ ρ/γ² (the text's wmax = (ρ − V(0))/γ²). The printed
(3.48) bounds the rows of z2 together (‖z2‖ < 1); row by row, as (3.31) does, is less
conservative and still gives each |{z2}_i| < 1. ``force_constraint`` adds the row of u
against umax as (3.30) (Sect. 3.2 constrains only stroke and tire deflection).

The certificate in the original coordinates re-checks the reconstructed controller, not
the linearised variables: (3.49) gives A_K … D_K, the loop (3.39) is formed with them, and
the same inequalities are evaluated on it with the slack F̄ = Π1 Π2⁻¹ (for Theorem 3.8,
P_cl⁻¹ = Π1 Π2⁻¹: the bounded-real inequality under the congruence diag(P_cl⁻¹, I, I))
and each Lyapunov matrix P = Π2⁻ᵀ P̃ Π2⁻¹, mapped to x = Tx x̃ by T = diag(Tx, I).
"""

from __future__ import annotations

from dataclasses import replace
from typing import ClassVar, Literal

import numpy as np
from pydantic import Field
from scipy.linalg import block_diag

from suspctl.section import Positive, Section
from suspctl.limits import Limits
from suspctl.controllers.linear import LinearController
from suspctl.errors import ExperimentError
from suspctl.synthesis.lmi import change_of_variables as cov
from suspctl.artifacts.design import Design
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.design import LmiDesignSpec, Solution
from suspctl.synthesis.lmi.finite_frequency import (BandPerformance, SlackHinfDesign,
                                                    SlackTerms)
from suspctl.synthesis.lmi.problem_data import DesignData, design_data
from suspctl.synthesis.lmi.program import solve_blocks
from suspctl.vehicles.linear_plant import LinearPlant

_LYAPUNOV = ("P1", "P", "Q", "P3", "P4")
"""The free matrices of Theorem 3.5 on the closed loop, each P̃ = Π2ᵀ P Π2 in the solve."""


def _in_original_coordinates(d: DesignData, r: cov.Reconstruction) -> LinearController:
    """The controller (3.49) of the scaled design ``d``: u = su·ũ, y unscaled."""
    return LinearController(r.Ak, r.Bk, d.su * r.Ck, d.su * r.Dk, d.Cy @ np.linalg.inv(d.Tx))


class OutputFeedback(Section):
    """What both output-feedback designs share: the sensors, the variables of the change
    of variables, the reconstruction (3.49) and the check of the reconstructed loop."""

    measured: list[str] = Field(min_length=1)
    """The sensors y = C x: state names of the model (x1 … x4 of (2.9): stroke, tire
    deflection, body and wheel velocity) or its output signals that read the state only
    (stroke, tire_deflection, stroke_velocity)."""

    symmetric: ClassVar[bool] = False
    """X, Y symmetric (a Lyapunov matrix, Theorem 3.8) or general (a slack, Theorem 3.5)."""

    def sensor_matrix(self, plant: LinearPlant) -> np.ndarray:
        rows = []
        for i, name in enumerate(self.measured):
            if name in plant.state_names:
                rows.append(np.eye(plant.n_states)[[plant.state_names.index(name)]])
                continue
            signals = [o.signal.name for o in plant.outputs]
            if name not in signals:
                raise ExperimentError(
                    f"{name!r} is neither a state ({', '.join(plant.state_names)}) nor an "
                    f"output signal ({', '.join(signals)}) of the model", key=f"measured.{i}")
            o = plant.output(name)
            if np.any(o.D) or np.any(o.F):
                raise ExperimentError(f"{name!r} reads the force or the road directly; a "
                                      "sensor of (3.35) reads the state only",
                                      key=f"measured.{i}")
            rows.append(np.atleast_2d(o.C))
        return np.vstack(rows)

    def design_data(self, plant: LinearPlant, limits: Limits, scale: bool) -> DesignData:
        return design_data(plant, limits, scale, Cy=self.sensor_matrix(plant))

    def loop_order(self, d: DesignData) -> int:
        return 2 * d.A.shape[0]

    def structure_variables(self, d: DesignData) -> dict:
        return cov.variables(d, symmetric=self.symmetric)

    def terms(self, d: DesignData, v: dict) -> SlackTerms:
        return cov.linearised_terms(d, v)

    def law(self, d: DesignData, values: dict) -> LinearController:
        return _in_original_coordinates(d, cov.reconstruct(d, values))

    def original_blocks(self, raw: DesignData, d: DesignData, values: dict) -> dict:
        r = cov.reconstruct(d, values)
        k = _in_original_coordinates(d, r)
        loop = cov.closed_loop(raw, k.Ac, k.Bc, k.Cc, k.Dc)
        T = block_diag(d.Tx, np.eye(k.n_states))
        Pi2i = np.linalg.inv(r.Pi2)
        v = {name: T @ Pi2i.T @ values[name] @ Pi2i @ T.T for name in _LYAPUNOV
             if name in values}
        v.update({name: x for name, x in values.items() if np.ndim(x) == 0})
        F = T @ r.Pi1 @ Pi2i @ T.T
        return self.inequalities(loop.slack_terms(F), v, raw.umax, np.block)

    def design(self, plants, limits: Limits, **kw) -> Design:
        design = super().design(plants, limits, **kw)
        extras = {**design.extras, "sensors": {"measured": list(self.measured),
                                               "C": self.sensor_matrix(plants.nominal)}}
        if design.law is not None:
            m = design.law.parameters
            extras["controller_3_36"] = {"A_K": m["Ac"], "B_K": m["Bc"], "C_K": m["Cc"],
                                         "D_K": m["Dc"]}
        return replace(design, extras=extras,
                       structure=f"dynamic, y = ({', '.join(self.measured)})")


class FiniteFrequencyOutputFeedbackSpec(OutputFeedback, BandPerformance, SlackHinfDesign):
    """Theorem 3.5 on the loop (3.39): minimise γ, σ̄(T(jω)) < γ on the band."""

    type: Literal["finite_frequency_output_feedback"]
    label: str = "Finite-frequency H∞ output feedback"


class EntireFrequencyOutputFeedbackSpec(OutputFeedback, LmiDesignSpec):
    """Theorem 3.8, (3.47)–(3.48): minimise γ, ‖T‖∞ < γ."""

    type: Literal["entire_frequency_output_feedback"]
    label: str = "Entire-frequency H∞ output feedback"
    rho: Positive
    """ρ of (3.48): the constraints hold while V ≤ ρ, i.e. from rest for ‖w‖₂² ≤ ρ/γ²."""
    force_constraint: bool = True
    """Also constrain |u| < umax on V ≤ ρ, as (3.30)."""

    symmetric: ClassVar[bool] = True

    def inequalities(self, t: SlackTerms, v: dict, umax: float, bmat) -> dict:
        """(3.47), (3.48) and P̄c > 0, with F̄ in the role of P_cl⁻¹ (see module doc)."""
        m, p = t.Bw.shape[1], t.CF.shape[0]
        out = {"bounded_real_3_47": bmat([
            [t.AF + t.AF.T, t.Bw, t.CF.T],
            [t.Bw.T, -v["g"] * np.eye(m), np.zeros((m, p))],
            [t.CF, np.zeros((p, m)), -np.eye(p)]])}
        r = np.sqrt(self.rho)
        for i in range(t.C2F.shape[0]):
            c = t.C2F[i:i + 1, :]
            out[f"constraint_z2_{i + 1}_3_48"] = bmat([[-np.eye(1), r * c], [r * c.T, -t.F]])
        if self.force_constraint:
            out["constraint_u"] = bmat([[-np.eye(t.UF.shape[0]), r * t.UF],
                                        [r * t.UF.T, -umax**2 * t.F]])
        out["Pc_positive"] = -t.F
        return out

    def solve(self, d: DesignData) -> Solution:
        v = {"g": cp.Variable(nonneg=True), **self.structure_variables(d)}
        return Solution(*solve_blocks(self.inequalities(self.terms(d, v), v, d.umax, cp.bmat),
                                      v, self.solver_name))
