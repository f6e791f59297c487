"""The PD baseline of Sect. 4.1.3 on the quarter-car bench, in the two structures the book
leaves open (docs/scenarios.md, Sect. 4.1); the laws are
:mod:`suspctl.controllers.nonlinear.pd_bench`: ``plain``, u = −(kp·zs + kd·żs) (kp in N/m,
kd in N·s/m), and ``cancelling``, Remark 4.11's limit of the terminal sliding mode,
u = −φ − ms0(kd·żs + kp·zs) (kp in 1/s², kd in 1/s)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import model_validator

from suspctl.section import Positive
from suspctl.synthesis.nonlinear.model_law import BENCH_FORCES, ModelLawSpec


class PdBenchSpec(ModelLawSpec):
    type: Literal["pd_bench"]
    label: str = "PD"
    structure: Literal["plain", "cancelling"]
    kp: Positive
    """P-gain: N/m (plain) or 1/s² (cancelling)."""
    kd: Positive
    """D-gain: N·s/m (plain) or 1/s (cancelling)."""
    ms0: Positive | None = None
    """Nominal sprung mass (kg) of the cancelling structure."""

    vehicle_model: ClassVar[str] = "quarter_car_nonlinear"
    force_parameters: ClassVar[frozenset[str]] = BENCH_FORCES

    @model_validator(mode="after")
    def _structure(self) -> "PdBenchSpec":
        if self.structure == "cancelling" and self.ms0 is None:
            raise ValueError("the cancelling structure needs ms0")
        if self.structure == "plain" and (self.ms0 is not None or self.model_params):
            raise ValueError("the plain structure has no model: give neither ms0 nor "
                             "model_params")
        return self

    @property
    def law_kind(self) -> str:
        return f"{self.structure}_pd"

    def law_parameters(self, initial_state: dict[str, float]) -> dict:
        extra = {"ms0": self.ms0} if self.structure == "cancelling" else {}
        return {"kp": self.kp, "kd": self.kd, **extra}
