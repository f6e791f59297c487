"""What the body-loop designs of Sects. 4.2 and 5.1 share: the unknown mass and inertia
they adapt (θ1 = 1/M, θ2 = 1/I with projection sets and initial estimates, Tables 4.3 and
5.2) and the loop gains k1…k4 of the half car's heave and pitch loops."""

from __future__ import annotations

from typing import ClassVar

from suspctl.section import Positive
from suspctl.synthesis.nonlinear.estimate import PositiveEstimate
from suspctl.synthesis.nonlinear.model_law import HALF_CAR_FORCES, ModelLawSpec


class BodyLoopSpec(ModelLawSpec):
    """A heave and a pitch loop with adapted 1/M and 1/I (no ``type``: not an entry)."""

    mass: PositiveEstimate
    """M (kg) as the law knows it: θ1 = 1/M ∈ [1/range[1], 1/range[0]], θ̂1(0) = 1/initial,
    the gain r of Proj(r·τ) (Tables 4.3 and 5.2: M ∈ [1000, 1300] kg, r = 0.001)."""
    inertia: PositiveEstimate
    """I (kg·m²) likewise: θ2 = 1/I (Tables 4.3 and 5.2: I ∈ [500, 700] kg·m²)."""
    k1: Positive
    """Heave position gain."""
    k2: Positive
    """Heave velocity gain."""
    k3: Positive
    """Pitch position gain."""
    k4: Positive
    """Pitch velocity gain."""

    vehicle_model: ClassVar[str] = "half_car"
    force_parameters: ClassVar[frozenset[str]] = HALF_CAR_FORCES

    def law_parameters(self, initial_state: dict[str, float]) -> dict:
        return {"k_position": [self.k1, self.k3], "k_velocity": [self.k2, self.k4],
                "rate": [self.mass.rate, self.inertia.rate],
                "initial_estimate": [1 / self.mass.initial, 1 / self.inertia.initial],
                "lower": [1 / self.mass.range[1], 1 / self.inertia.range[1]],
                "upper": [1 / self.mass.range[0], 1 / self.inertia.range[0]],
                **self.loop_parameters(initial_state)}

    def loop_parameters(self, initial_state: dict[str, float]) -> dict:
        """Each design's own entries of its law."""
        raise NotImplementedError
