"""Saturated adaptive robust control with anti-windup of Sect. 5.1 (Lemma 5.2,
Theorem 5.3); the law is :mod:`suspctl.controllers.nonlinear.saturated_arc`. The
saturation itself is the controller entry's actuator chain
(``actuator: [{type: saturated, force_max: 1500}]``), which yields Δu = commanded − applied.

The experiment gives Table 5.2 — r1 = r2 = 0.001, k1 = k3 = 10, k2 = k4 = 40, ko1 = ko2 =
10, ka = 39, kl = 10, m = 2, h1 = h2 = 100, c+ = 100, c− = 0.1, θ1 ∈ [1/1300, 1/1000],
θ2 ∈ [1/700, 1/500] — and Sect. 5.1.3's θ̂1(0) = 1/1250, θ̂2(0) = 1/550. ``epsilon`` and
``reference_filter`` are not in the book: they are the experiment's choices (docs/
scenarios.md, Sect. 5.1)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import model_validator

from suspctl.section import Positive
from suspctl.synthesis.nonlinear.body_loops import BodyLoopSpec


class SaturatedArcSpec(BodyLoopSpec):
    type: Literal["saturated_arc"]
    label: str = "Saturated ARC"
    h: Positive
    """h1 = h2 of the robust term (5.14), a constant bound of |θ̃(F + u) + d̄| (m/s²)."""
    epsilon: Positive
    """ε1 = ε2 of the robust term u_s = −h²e2/(4·θmin·ε) (5.4), (5.14) (m²/s³); not
    given by the book. The unconstrained command at t = 0 of Sect. 5.1.3 is
    uz(0) = M̂(0)·(−e1 − k2·e2) + Fz − h²·Mmax·e2/(4ε) (e1(0) = 0.1 m, e2(0) = k1·e1(0) =
    1 m/s), so ε sets how far it reaches. The robust term adds the velocity-error gain
    θ·h²/(4·θmin·ε) ≈ 2708/ε 1/s to k2 (RK4 at 1 kHz needs it well below ~2800)."""
    reference_filter: Positive | None
    """τ (s) of the filtered derivative giving ẍ1r of the heave reference (5.23) from its
    exact ẋ1r; not given by the book. None: ẍ1r taken as 0."""
    anti_windup: bool = True
    """The compensator (5.10)–(5.12) (S1); false: Lemma 5.2's law alone (S2, S3)."""
    ko: Positive | None = None
    """ko1 = ko2: the filter pole of (5.10) and the feed-forward gain of (5.13)."""
    ka: Positive
    """Gain reduction at saturation, k2 − v·ka (5.13); 0 < ka < k2, k4 (v = 0 without
    the compensator)."""
    kl: Positive | None = None
    """kl of (5.12), both inside sat_{0,m}(kl·|Δu|) (1/N) and as the filter's gain (1/s)."""
    m: Positive | None = None
    """The level m of sat_{0,m} in (5.12): the value ξ rises towards while saturated."""
    c_minus: Positive | None = None
    """c− of (5.12): the decay rate of ξ (1/s)."""
    c_plus: Positive | None = None
    """c+ of (5.12): the rise rate of ξ (1/s)."""

    law_kind: ClassVar[str] = "saturated_arc"

    @model_validator(mode="after")
    def _compensator(self) -> "SaturatedArcSpec":
        """The compensator's parameters are required with it and meaningless without."""
        names = ("ko", "kl", "m", "c_minus", "c_plus")
        given = [n for n in names if getattr(self, n) is not None]
        if self.anti_windup and len(given) < len(names):
            missing = next(n for n in names if getattr(self, n) is None)
            raise ValueError(f"{missing} is required with anti_windup: true")
        if not self.anti_windup and given:
            raise ValueError(f"{given[0]} belongs to the anti-windup compensator, which is "
                             "off (anti_windup: false)")
        if not self.ka < min(self.k2, self.k4):
            raise ValueError("Theorem 5.3 needs ka < k2 and ka < k4")
        return self

    def loop_parameters(self, initial_state: dict[str, float]) -> dict:
        return {"bound": [self.h, self.h], "epsilon": self.epsilon, "ka": self.ka,
                "reference_filter": self.reference_filter,
                "anti_windup": ({"ko": [self.ko, self.ko], "kl": self.kl, "m": self.m,
                                 "c_minus": self.c_minus, "c_plus": self.c_plus}
                                if self.anti_windup else None)}
