"""Fault-tolerant adaptive robust control of the half car, Sect. 6.3 (6.74)–(6.83); the law
is :mod:`suspctl.controllers.nonlinear.fault_tolerant_arc`. The experiment gives Sect.
6.3.3's sets and initial estimates (M ∈ [1000, 1500] kg from 1500, I ∈ [500, 800] kg·m²
from 500, αi ∈ [0.5, 1] from 1, βi ∈ [0, 500] N from 0), Table 6.3's gains as read in
docs/scenarios.md (Sect. 6.3), the settling time Tr of the heave reference (6.83) (the
pitch reference is zero), the friction bounds δ of Assumption 4 and the constants ε of
the robust terms, which the book does not give. ``fault_compensation: false`` is system C,
the traditional ARC (the fault sets collapsed to α = 1, β = 0)."""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field

from suspctl.section import Positive
from suspctl.synthesis.nonlinear.estimate import Estimate, PositiveEstimate
from suspctl.synthesis.nonlinear.model_law import HALF_CAR_FORCES, ModelLawSpec

Pair = list[Positive]


class FaultTolerantArcSpec(ModelLawSpec):
    type: Literal["fault_tolerant_arc"]
    label: str = "Fault-tolerant ARC"
    mass: PositiveEstimate
    """M̂ (kg), γM (kg·s²/m²)."""
    inertia: PositiveEstimate
    """Î (kg·m²), γI (kg·m²·s²/rad²)."""
    effectiveness: PositiveEstimate
    """α̂1, α̂2 of (6.75) (–), γα (1/J), both actuators alike."""
    bias: Estimate
    """β̂1, β̂2 of (6.75) (N), γβ (N/m), both actuators alike."""
    kz: Positive
    """Heave error filter pz = ėz + kz·ez (1/s)."""
    kphi: Positive
    """Pitch error filter pφ = ėφ + kφ·eφ (1/s)."""
    kpz: Positive
    """Heave feedback gain of (6.79)–(6.80) (N·s/m)."""
    kpphi: Positive
    """Pitch feedback gain (N·m·s/rad)."""
    settling_time: Positive
    """Tr (s) of the heave reference (6.83) (Sect. 6.3.3: 0.5, 1.0, 2.0)."""
    friction_bound: Pair = Field(min_length=2, max_length=2)
    """[δ1, δ2] of Assumption 4 (N, N·m): bounds of the friction the law does not model."""
    epsilon_a: Pair = Field(min_length=2, max_length=2)
    """[ε1a, ε2a] of the robust terms h1, h2 (W); not given by the book."""
    epsilon_b: Pair = Field(min_length=2, max_length=2)
    """[ε1b, ε2b] (W); not given by the book."""
    fault_compensation: bool
    """True: system A (and B on healthy actuators); false: system C."""

    vehicle_model: ClassVar[str] = "half_car"
    force_parameters: ClassVar[frozenset[str]] = HALF_CAR_FORCES
    law_kind: ClassVar[str] = "fault_tolerant_arc"
    reads_initial_state: ClassVar[bool] = True

    def law_parameters(self, initial_state: dict[str, float]) -> dict:
        """The heave reference starts at zc(0), żc(0) (6.83); the pitch reference is 0."""
        sets = (self.mass, self.inertia, self.effectiveness, self.effectiveness, self.bias,
                self.bias)
        return {"start": [initial_state.get("zc", 0.0), 0.0],
                "start_rate": [initial_state.get("zc_dot", 0.0), 0.0],
                "settling_time": self.settling_time,
                "k_error": [self.kz, self.kphi], "k_feedback": [self.kpz, self.kpphi],
                "rate": [s.rate for s in sets], "initial_estimate": [s.initial for s in sets],
                "lower": [s.range[0] for s in sets], "upper": [s.range[1] for s in sets],
                "friction_bound": list(self.friction_bound),
                "epsilon_a": list(self.epsilon_a), "epsilon_b": list(self.epsilon_b),
                "fault_compensation": self.fault_compensation}
