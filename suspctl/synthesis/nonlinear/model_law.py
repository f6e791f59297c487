"""What every nonlinear design shares (Sects. 4.1, 4.2, 5.1, 5.2, 6.3): its law cancels the
suspension forces with a model of them — the vehicle's own spring and damper coefficients,
or others (``model_params``, a model-mismatch run) — so it is written for one vehicle
model; it is configured, not synthesised, and hands its law's parameters to the engine
(the RK4 engine runs it; there is no linear certificate)."""

from __future__ import annotations

from typing import ClassVar

from pydantic import field_validator

from suspctl.artifacts.design import Design, Law, Status
from suspctl.errors import ExperimentError
from suspctl.synthesis.base import ControllerSpec

HALF_CAR_FORCES = frozenset({"kf1", "kr1", "knf1", "knr1", "be", "bc"})
"""The half-car parameters that enter only the suspension forces (4.44)–(4.45)."""
BENCH_FORCES = frozenset({"ks1", "kn1", "be", "bc"})
"""The bench parameters that enter only φ = −Fd − Fs (4.2)–(4.3)."""


class ModelLawSpec(ControllerSpec):
    """A law that compensates the suspension forces (no ``type``: not an entry)."""

    model_params: dict[str, float] = {}
    """Spring and damper coefficients the compensation assumes instead of the vehicle's
    own: a model error. Empty: the law knows them exactly, as the book assumes (the law
    runs with each variant's vehicle)."""

    vehicle_model: ClassVar[str]
    """The vehicle model the law is written for."""
    force_parameters: ClassVar[frozenset[str]]
    """The vehicle parameters ``model_params`` may set."""
    law_kind: ClassVar[str]
    """The :class:`~suspctl.controllers.law.RuntimeLaw` that runs the design."""

    @field_validator("model_params")
    @classmethod
    def _force_coefficients(cls, v: dict[str, float]) -> dict[str, float]:
        unknown = set(v) - cls.force_parameters
        if unknown:
            raise ValueError(f"{sorted(unknown)[0]} is not one of "
                             f"{', '.join(sorted(cls.force_parameters))}")
        return v

    def design(self, plants, limits, *, initial_state=None, **_) -> Design:
        if plants.spec.model != self.vehicle_model:
            raise ExperimentError(f"this law is written for vehicle.model: "
                                  f"{self.vehicle_model}, not {plants.spec.model}", key="type")
        parameters = {"model_params": dict(self.model_params),
                      **self.law_parameters(initial_state or {})}
        return Design(self.type, Status.CONFIGURED, law=Law(self.law_kind, parameters),
                      extras=self.checks())

    def law_parameters(self, initial_state: dict[str, float]) -> dict:
        """The design's own entries of its law (each design defines them)."""
        raise NotImplementedError

    def checks(self) -> dict:
        """What the design verifies of its own parameters (shown with the design)."""
        return {}
