"""What every LMI design shares: the solver, scaling, and turning a solve into an artifact
with its a-posteriori LMI certificate.

A design module defines ``solve(d) -> (info, values)`` on scaled :class:`DesignData`
(values hold the scaled variables, ``K`` the scaled gain and ``g`` = γ²) and
``original_blocks(raw, d, values)``: its inequalities rebuilt with numpy in the original
coordinates, whose eigenvalues are the reported margins (negative: satisfied).
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from suspctl.config.limits import Limits
from suspctl.controllers.linear import LinearController
from suspctl.errors import SynthesisFailed
from suspctl.synthesis.base import ControllerSpec
from suspctl.synthesis.lmi.problem_data import DesignData, design_data
from suspctl.vehicles.linear_plant import LinearPlant

SOLVERS = {"clarabel": "CLARABEL", "scs": "SCS"}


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

    def guaranteed_norm(self) -> dict:
        """Which norm γ bounds: {"gamma_norm": "hinf"} or, for a finite-frequency design,
        {"gamma_norm": "band", "band_hz": [f1, f2]}."""
        return {"gamma_norm": "hinf"}

    def solve(self, d: DesignData) -> tuple[dict, dict]:
        raise NotImplementedError

    def original_blocks(self, raw: DesignData, d: DesignData, values: dict) -> dict:
        raise NotImplementedError

    def scaled_fixed_gain(self, d: DesignData) -> np.ndarray:
        """The design's ``fixed_gain`` K in the scaled coordinates of ``d``."""
        K = np.atleast_2d(np.asarray(self.fixed_gain, dtype=float))
        if K.shape != d.B.shape[::-1]:
            raise SynthesisFailed(f"fixed_gain has shape {K.shape}, the plant needs "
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

    def synthesize(self, plant: LinearPlant, limits: Limits, vary=None) -> dict:
        d = self.design_data(plant, limits, self.scale)
        info, values = self.solve(d)
        outcome = info.pop("outcome")
        lmi = {"solver": outcome.solver, "solve_time": outcome.solve_time,
               "message": outcome.message, "margins_scaled": outcome.margins}
        if outcome.optimum is not None:
            lmi["optimum_gamma"] = float(np.sqrt(outcome.optimum))
        artifact = {"lmi": lmi, **self.guaranteed_norm(), **info}
        if outcome.status != "optimal":
            return {**artifact, "status": outcome.status, "gamma": None, "gain": None,
                    "matrices": None}
        law = self.law(d, values)
        raw = self.design_data(plant, limits, scale=False)
        blocks = self.original_blocks(raw, d, values)
        lmi["margins"] = lmi_margins(blocks)
        lmi["holds"] = bool(all(v < 0 for v in lmi["margins"].values()))
        status = "certified" if getattr(self, "fixed_gain", None) is not None else "optimal"
        static = law.n_states == 0
        return {**artifact, "status": status, "gamma": float(np.sqrt(values["g"])),
                "gain": law.Dc if static else None, "matrices": law.matrices()}
