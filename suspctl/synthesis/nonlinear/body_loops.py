"""What the body-loop designs of Sects. 4.2 and 5.1 share: the unknown mass and inertia
they adapt (θ1 = 1/M, θ2 = 1/I with projection sets and initial estimates, Tables 4.3 and
5.2), the loop gains k1…k4, the spring and damper model the compensation uses, the check
that the plant is the half car, and a design whose law holds these parameters (the RK4
engine runs it; there is no linear certificate)."""

from __future__ import annotations

from typing import ClassVar

from pydantic import Field, field_validator, model_validator

from suspctl.artifacts.design import Design, Law, Status
from suspctl.errors import ExperimentError
from suspctl.section import Positive, Section
from suspctl.synthesis.base import ControllerSpec


class AdaptiveParameter(Section):
    """M (kg) or I (kg·m²) as the law knows it: θ = 1/value ∈ [1/range[1], 1/range[0]],
    estimate θ̂(0) = 1/initial, adaptation gain r of Proj(r·τ)."""

    range: list[Positive] = Field(min_length=2, max_length=2)
    """[smallest, largest] value; Tables 4.3 and 5.2: M ∈ [1000, 1300] kg,
    I ∈ [500, 700] kg·m²."""
    initial: Positive
    """The value of the initial estimate (θ̂(0) = 1/initial)."""
    rate: Positive
    """r (r1 = r2 = 0.001 in Tables 4.3 and 5.2)."""

    @model_validator(mode="after")
    def _inside(self) -> "AdaptiveParameter":
        low, high = self.range
        if not low < high:
            raise ValueError("range must be [smallest, largest] with smallest < largest")
        if not low <= self.initial <= high:
            raise ValueError(f"initial {self.initial} is outside the range {self.range}")
        return self


MODEL_PARAMS = {"kf1", "kr1", "knf1", "knr1", "be", "bc"}
"""The half-car parameters that enter only the suspension forces (4.44)–(4.45)."""


class BodyLoopSpec(ControllerSpec):
    """A heave and a pitch loop with adapted 1/M and 1/I (no ``type``: not an entry)."""

    mass: AdaptiveParameter
    inertia: AdaptiveParameter
    k1: Positive
    """Heave position gain."""
    k2: Positive
    """Heave velocity gain."""
    k3: Positive
    """Pitch position gain."""
    k4: Positive
    """Pitch velocity gain."""
    model_params: dict[str, float] = {}
    """Spring and damper coefficients (kf1, kr1, knf1, knr1, be, bc) the compensation of Fz,
    Fφ assumes instead of the vehicle's own: a model error. Empty: the law knows them
    exactly, as Sects. 4.2 and 5.1 assume (the law runs with each variant's vehicle)."""

    law_kind: ClassVar[str]
    """The :class:`~suspctl.controllers.law.RuntimeLaw` that runs the design."""

    @field_validator("model_params")
    @classmethod
    def _force_coefficients(cls, v: dict[str, float]) -> dict[str, float]:
        unknown = set(v) - MODEL_PARAMS
        if unknown:
            raise ValueError(f"{sorted(unknown)[0]} is not one of "
                             f"{', '.join(sorted(MODEL_PARAMS))}")
        return v

    def design(self, plants, limits, *, initial_state=None, **_) -> Design:
        if not {"zc", "phi"} <= set(plants.nominal.state_names):
            raise ExperimentError("this law is written for the half car (vehicle.model: "
                                  "half_car)", key="type")
        law = {"k_position": [self.k1, self.k3], "k_velocity": [self.k2, self.k4],
               "rate": [self.mass.rate, self.inertia.rate],
               "initial_estimate": [1 / self.mass.initial, 1 / self.inertia.initial],
               "lower": [1 / self.mass.range[1], 1 / self.inertia.range[1]],
               "upper": [1 / self.mass.range[0], 1 / self.inertia.range[0]],
               "model_params": dict(self.model_params),
               **self.law_parameters(initial_state or {})}
        return Design(self.type, Status.CONFIGURED, law=Law(self.law_kind, law))

    def law_parameters(self, initial_state: dict[str, float]) -> dict:
        """The design's own entries of its law (each design defines them)."""
        raise NotImplementedError
