"""The ``vehicle:`` entry of an experiment file: a model, one of the book's parameter
presets, parameter overrides and g.

A vehicle model is a frozen dataclass whose parameters are declared once, with the book's
names, by :func:`parameter` (description, unit, lower bound). :func:`vehicle_spec` makes
from it the experiment's entry: ``model`` (the name it registers under), ``preset`` (one of
its presets, by name), ``params`` (every parameter optional, validated against its bound)
and whatever the decorated class adds (g, external forces); ``build()`` returns the model.
"""

from __future__ import annotations

import dataclasses
from typing import Annotated, Any, ClassVar, Literal, Optional

from pydantic import Field, create_model, model_validator

from suspctl.section import Positive, Section


def parameter(description: str, unit: str, *, zero_allowed: bool = False):
    """A model parameter (a dataclass field): what it is, its SI unit, and whether 0 is
    allowed (a damping or cubic coefficient) or it must be positive (a mass)."""
    return dataclasses.field(metadata={"parameter": description, "unit": unit,
                                       "zero_allowed": zero_allowed})


def parameters(vehicle: type) -> list[dataclasses.Field]:
    """The declared parameters of a model, in order."""
    return [f for f in dataclasses.fields(vehicle) if "parameter" in f.metadata]


class VehicleSpec(Section):
    """The base of every vehicle entry (see :func:`vehicle_spec`)."""

    vehicle: ClassVar[type]
    presets: ClassVar[dict[str, dict[str, float]]]
    model: str
    """The model's name (a Literal in each registered entry)."""
    preset: str | None = None
    """One of the model's presets, by name."""
    params: Section = Section()
    """Parameters overriding the preset's (each model's own Section)."""
    g: Positive = 9.81
    """Gravity (m/s²) for the static tire loads; 9.8 reproduces the book's numbers."""

    @model_validator(mode="after")
    def _complete(self):
        values = self.resolved()
        missing = [p.name for p in parameters(self.vehicle) if values.get(p.name) is None]
        if missing:
            raise ValueError(f"params.{missing[0]} is required (no preset gives it)")
        return self

    def resolved(self) -> dict[str, float]:
        """The preset's parameters with the given params on top."""
        values = dict(self.presets[self.preset]) if self.preset else {}
        values.update({k: v for k, v in self.params.model_dump().items() if v is not None})
        return values

    def with_params(self, overrides: dict[str, float]) -> "VehicleSpec":
        """This entry with some parameters overridden (variants, polytope vertices)."""
        return self.model_copy(update={"params": self.params.model_copy(update=overrides)})

    def build(self):
        own = {k: getattr(self, k) for k in type(self).model_fields
               if k not in ("model", "preset", "params")}
        return self.vehicle(**own, **self.resolved())


def _params_section(vehicle: type) -> type[Section]:
    fields: dict[str, Any] = {}
    for p in parameters(vehicle):
        bound = Field(ge=0) if p.metadata["zero_allowed"] else Field(gt=0)
        fields[p.name] = (Optional[Annotated[float, bound]],
                          Field(None, description=f"{p.metadata['parameter']} "
                                                  f"({p.metadata['unit']})"))
    return create_model(f"{vehicle.__name__}Params", __base__=Section, **fields)


def vehicle_spec(model: str, vehicle: type, presets: dict[str, dict[str, float]]):
    """Class decorator: the experiment entry of ``vehicle``, registered as ``model``."""
    params = _params_section(vehicle)

    def make(cls: type[VehicleSpec]) -> type[VehicleSpec]:
        spec = create_model(cls.__name__, __base__=cls, __module__=cls.__module__,
                            __doc__=cls.__doc__,
                            model=(Literal[model], ...),
                            preset=(Optional[Literal[tuple(presets)]], None),
                            params=(params, params()))
        spec.vehicle, spec.presets = vehicle, presets
        return spec

    return make
