"""What every LMI design shares: the solver, scaling, and turning a solve into an artifact
with its a-posteriori LMI certificate.

A design module defines ``solve(d) -> Solution`` on scaled :class:`DesignData` (its
values hold the scaled variables, ``K`` the scaled gain and ``g`` = γ²) and
``original_blocks(raw, d, values)``: its inequalities rebuilt with numpy in the original
coordinates, whose eigenvalues are the reported margins (negative: satisfied).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from suspctl.artifacts.design import Bound, Design, LmiRecord, Status, Table
from suspctl.controllers.linear import LinearController
from suspctl.errors import ExperimentError
from suspctl.limits import Limits
from suspctl.synthesis.base import ControllerSpec
from suspctl.synthesis.lmi.problem_data import DesignData, design_data
from suspctl.synthesis.lmi.program import Outcome
from suspctl.vehicles.linear_plant import LinearPlant

SOLVERS = {"clarabel": "CLARABEL", "scs": "SCS"}


@dataclass(frozen=True)
class Solution:
    """One design's solve: the solver's outcome, the variables' values (empty unless
    optimal), the report tables and what else the design keeps (searched scalars…)."""

    outcome: Outcome
    values: dict = field(default_factory=dict)
    tables: list[Table] = field(default_factory=list)
    extras: dict = field(default_factory=dict)


def lmi_record(outcome: Outcome, **more) -> LmiRecord:
    """The solve's record (margins in the solver's coordinates, phase 1's optimum)."""
    optimum = None if outcome.optimum is None else float(np.sqrt(outcome.optimum))
    return LmiRecord(outcome.solver, outcome.solve_time, outcome.message, outcome.margins,
                     optimum_gamma=optimum, **more)


def lmi_margins(blocks: dict) -> dict[str, float]:
    """λmax of each block (negative: the inequality holds)."""
    return {k: float(np.max(np.linalg.eigvalsh((M + M.T) / 2))) for k, M in blocks.items()}


class LmiDesignSpec(ControllerSpec):
    solver: Literal["clarabel", "scs"] = "clarabel"
    """The SDP solver. Clarabel by default; SCS is offered only to show how it fails."""
    scale: bool = True
    """Solve in scaled coordinates (Clarabel fails on some of these LMIs in raw ones)."""

    @property
    def solver_name(self) -> str:
        return SOLVERS[self.solver]

    def bound(self) -> Bound:
        """What γ bounds: the entire-frequency H∞ norm, unless the design says otherwise."""
        return Bound()

    def solve(self, d: DesignData) -> Solution:
        raise NotImplementedError

    def original_blocks(self, raw: DesignData, d: DesignData, values: dict) -> dict:
        raise NotImplementedError

    def scaled_fixed_gain(self, d: DesignData) -> np.ndarray:
        """The design's ``fixed_gain`` K in the scaled coordinates of ``d``."""
        K = np.atleast_2d(np.asarray(self.fixed_gain, dtype=float))
        if K.shape != d.B.shape[::-1]:
            raise ExperimentError(f"fixed_gain has shape {K.shape}, the plant needs "
                                  f"{d.B.shape[::-1]}", key="fixed_gain")
        return d.scaled_gain(K)

    def design_data(self, plant: LinearPlant, limits: Limits, scale: bool) -> DesignData:
        """What the inequalities read from the plant (output feedback adds its sensors)."""
        return design_data(plant, limits, scale)

    def law(self, d: DesignData, values: dict) -> LinearController:
        """The designed controller in the original coordinates; by default the static gain
        ``fixed_gain`` or the scaled ``values["K"]``."""
        fixed = getattr(self, "fixed_gain", None)
        K = d.gain(values["K"]) if fixed is None else np.atleast_2d(np.asarray(fixed, float))
        return LinearController.static(K)

    def design(self, plants, limits: Limits, **_) -> Design:
        plant = plants.nominal
        d = self.design_data(plant, limits, self.scale)
        solution = self.solve(d)
        outcome, values = solution.outcome, solution.values
        common = {"bound": self.bound(), "tables": solution.tables, "extras": solution.extras}
        if outcome.status != "optimal":
            return Design(self.type, Status(outcome.status), lmi=lmi_record(outcome), **common)
        law = self.law(d, values)
        raw = self.design_data(plant, limits, scale=False)
        margins = lmi_margins(self.original_blocks(raw, d, values))
        lmi = lmi_record(outcome, margins=margins, holds=bool(all(v < 0 for v in margins.values())))
        status = Status.CERTIFIED if getattr(self, "fixed_gain", None) is not None else Status.OPTIMAL
        return Design(self.type, status, gamma=float(np.sqrt(values["g"])), law=law.law(),
                      gain=law.Dc if law.n_states == 0 else None, lmi=lmi, **common)
