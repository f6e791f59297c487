"""An unknown parameter as an adaptive law knows it: the set it lies in, the initial
estimate and the adaptation gain of its projection-type law (Tables 4.3, 5.2, 5.4, 6.3).
What the value means (the mass itself, or θ = 1/M of the body loops) is the law's."""

from __future__ import annotations

from pydantic import Field, model_validator

from suspctl.section import Positive, Section


class Estimate(Section):
    range: list[float] = Field(min_length=2, max_length=2)
    """[smallest, largest] value (the projection set)."""
    initial: float
    """The initial estimate, inside the range."""
    rate: Positive
    """The adaptation gain (r, rm, γ of the law)."""

    @model_validator(mode="after")
    def _inside(self) -> "Estimate":
        low, high = self.range
        if not low < high:
            raise ValueError("range must be [smallest, largest] with smallest < largest")
        if not low <= self.initial <= high:
            raise ValueError(f"initial {self.initial} is outside the range {self.range}")
        return self


class PositiveEstimate(Estimate):
    """An estimate of a positive quantity (a mass, an inertia, an effectiveness)."""

    @model_validator(mode="after")
    def _positive(self) -> "PositiveEstimate":
        if not self.range[0] > 0:
            raise ValueError("the range must lie above 0")
        return self
