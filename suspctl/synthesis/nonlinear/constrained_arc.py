"""Constrained adaptive robust control of the quarter-car bench with input saturation,
Sect. 5.2 (5.29)–(5.37); the law is :mod:`suspctl.controllers.nonlinear.constrained_arc`.
The experiment gives Table 5.4 (rm = 100, k11 = 100, k21 = 150, k22 = 100, L11 = 0.01,
L12 = 0.02, L21 = 0.01, L22 = 0.02, M1 = 1.6), ms ∈ [2, 3] kg with m̂s(0) = 2 kg, and the
settling time Tr of the reference (5.52), which starts at simulation.initial_state. The
saturation is the controller entry's actuator chain ({type: saturated, force_max: 4})."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import model_validator

from suspctl.controllers.nonlinear.saturating_robust import delta1
from suspctl.section import Positive
from suspctl.synthesis.nonlinear.model_law import BENCH_FORCES, ModelLawSpec
from suspctl.synthesis.nonlinear.estimate import PositiveEstimate


class ConstrainedArcSpec(ModelLawSpec):
    type: Literal["constrained_arc"]
    label: str = "Constrained ARC"
    mass: PositiveEstimate
    """ms as the law adapts it (kg): Table 5.3's [2, 3], m̂s(0) = 2, rm = 100 (kg·s²/m²)."""
    settling_time: Positive
    """Tr (s) of the reference (5.52) (Sect. 5.2.3: 1.0, 1.5, 2.0)."""
    robust: Literal["saturating", "linear"]
    """The book's δ1, δ2 (Figs. 5.8–5.9: the saturated ARC, S3) or δ1 = k11·z1,
    δ2 = k21·z2 (the standard ARC, S2; docs/scenarios.md, Sect. 5.2)."""
    k11: Positive
    L11: Positive
    L12: Positive
    M1: Positive
    k21: Positive
    k22: Positive
    L21: Positive
    L22: Positive

    vehicle_model: ClassVar[str] = "quarter_car_nonlinear"
    force_parameters: ClassVar[frozenset[str]] = BENCH_FORCES
    law_kind: ClassVar[str] = "constrained_arc"
    reads_initial_state: ClassVar[bool] = True

    @model_validator(mode="after")
    def _robust_terms(self) -> "ConstrainedArcSpec":
        if self.robust == "saturating":
            delta1(0.0, self.k11, self.L11, self.L12, self.M1)  # raises if no C¹ join
            if not self.L21 < self.L22:
                raise ValueError("need L21 < L22")
        return self

    def law_parameters(self, initial_state: dict[str, float]) -> dict:
        """The reference starts where the body does (5.52): yd(0) = zs(0), ẏd(0) = żs(0)."""
        p = {k: getattr(self, k) for k in ("settling_time", "robust", "k11", "L11", "L12",
                                           "M1", "k21", "k22", "L21", "L22")}
        return {**p, "start": [initial_state.get("zs", 0.0)],
                "start_rate": [initial_state.get("zs_dot", 0.0)],
                "rate": self.mass.rate, "initial_estimate": self.mass.initial,
                "lower": self.mass.range[0], "upper": self.mass.range[1]}

    def checks(self) -> dict:
        """The printed conditions the parameters meet or not (the module docstring of the
        law explains each)."""
        M2 = self.k21 * self.L21 + self.k22 * (self.L22 - self.L21)
        return {"printed_conditions": {"k21_le_k22": bool(self.k21 <= self.k22),
                                       "delta2_bound_M2": M2}}
