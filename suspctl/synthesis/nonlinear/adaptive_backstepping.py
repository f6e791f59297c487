"""Constrained adaptive backstepping of Sect. 4.2 (4.54)–(4.61) with the quartic reference
(4.73)–(4.74); the law is :mod:`suspctl.controllers.nonlinear.adaptive_backstepping`.
The experiment gives Table 4.3 (r1 = r2 = 0.001, k1…k4 = 10, θ1 ∈ [1/1300, 1/1000],
θ2 ∈ [1/700, 1/500]) and Sect. 4.2.3's θ̂1(0) = 1/1100, θ̂2(0) = 1/700."""

from __future__ import annotations

from typing import ClassVar, Literal

from suspctl.section import Positive
from suspctl.synthesis.nonlinear.body_loops import BodyLoopSpec


class AdaptiveBacksteppingSpec(BodyLoopSpec):
    type: Literal["adaptive_backstepping"]
    label: str = "Adaptive backstepping"
    settling_time: Positive
    """Tr (s) of both references (4.73): x1r, x3r reach 0 with zero velocity and
    acceleration at Tr (Sect. 4.2.3: 0.5, 1.0, 2.0 s)."""

    law_kind: ClassVar[str] = "adaptive_backstepping"
    reads_initial_state: ClassVar[bool] = True

    def loop_parameters(self, initial_state: dict[str, float]) -> dict:
        """The references start where the body does, (4.74): x_jr(0) = x_j(0),
        ẋ_jr(0) = x_{j+1}(0), from simulation.initial_state (zc, zc_dot, phi, phi_dot;
        missing ones 0)."""
        x0 = initial_state
        return {"start": [x0.get("zc", 0.0), x0.get("phi", 0.0)],
                "start_rate": [x0.get("zc_dot", 0.0), x0.get("phi_dot", 0.0)],
                "settling_time": self.settling_time}
