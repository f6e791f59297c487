"""The linear(ised) plants a design may read: the experiment vehicle's, and the same
vehicle with some parameters changed (the vertices of a polytope, Sects. 2.2 and 6.2)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

from suspctl.errors import ExperimentError
from suspctl.limits import Limits
from suspctl.vehicles.linear_plant import LinearPlant
from suspctl.vehicles.spec import VehicleSpec, parameters


@dataclass(frozen=True)
class PlantFamily:
    spec: VehicleSpec
    limits: Limits

    @cached_property
    def vehicle(self):
        return self.spec.build()

    @cached_property
    def nominal(self) -> LinearPlant:
        return self.vehicle.linear_plant(self.limits)

    def vary(self, **values: float) -> LinearPlant:
        """The plant with these vehicle parameters changed."""
        known = {p.name for p in parameters(self.spec.vehicle)}
        unknown = sorted(set(values) - known)
        if unknown:
            raise ExperimentError(f"{unknown[0]!r} is not a parameter of {self.spec.model} "
                                  f"({', '.join(sorted(known))})")
        return self.spec.with_params(values).build().linear_plant(self.limits)
