"""Chattering-free terminal sliding-mode control of the quarter-car bench, Sect. 4.1
(Theorem 4.8, (4.11)–(4.32)); the law is
:mod:`suspctl.controllers.nonlinear.terminal_sliding_mode`. The experiment gives Sect.
4.1.3's c1 = 6, c2 = 5, α1 = 9/23, α2 = 9/16, Tf = 0.1, η = 10 and ms0 = 2.2 kg; τ0, the
window of the sign estimate (4.32), is the bench's sample time, which the book does not
state."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field

from suspctl.section import Positive
from suspctl.synthesis.nonlinear.model_law import BENCH_FORCES, ModelLawSpec

Exponent = Field(gt=0, lt=1)


class TerminalSlidingModeSpec(ModelLawSpec):
    type: Literal["terminal_sliding_mode"]
    label: str = "Terminal sliding mode"
    ms0: Positive
    """Nominal sprung mass of the law (kg), (4.5)."""
    c1: Positive
    """Gain of sig(x1)^α1 in (4.11)."""
    c2: Positive
    """Gain of sig(x2)^α2 in (4.11)."""
    alpha1: float = Exponent
    alpha2: float = Exponent
    Tf: Positive
    """The switching filter's bandwidth (1/s), (4.20): u̇n + Tf·un = v."""
    eta: Positive
    """The lumped switching gain kd + kT + η of (4.21) (m/s³)."""
    tau0: Positive
    """The window (s) of the sign estimate of (4.32), a first-order lag here."""

    vehicle_model: ClassVar[str] = "quarter_car_nonlinear"
    force_parameters: ClassVar[frozenset[str]] = BENCH_FORCES
    law_kind: ClassVar[str] = "terminal_sliding_mode"

    def law_parameters(self, initial_state: dict[str, float]) -> dict:
        return {k: getattr(self, k) for k in ("ms0", "c1", "c2", "alpha1", "alpha2", "Tf",
                                              "eta", "tau0")}

    def checks(self) -> dict:
        """(4.12): α2 = α and α1 = α/(2 − α) with α ∈ (0, 1), i.e. α1 = α2/(2 − α2)."""
        required = self.alpha2 / (2 - self.alpha2)
        return {"condition_4_12": {"alpha1": self.alpha1, "alpha2_over_2_minus_alpha2": required,
                                   "holds": bool(abs(self.alpha1 - required)
                                                 <= 1e-12 * required)}}
