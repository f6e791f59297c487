"""Every type an experiment can name, registered one way: vehicle models, road inputs,
actuators, controllers, the run-time laws designs hand to the engines, and run metrics.

A type is a class in a module of its kind's package that subclasses the kind's base class
and declares its name — the ``model`` or ``type`` Literal field of a YAML-facing spec
(``type: Literal["entire_hinf"]``), the ``kind`` class variable otherwise. Adding a type is
adding its module: nothing else lists it. A kind's modules are imported the first time
one of its types is asked for, so ``import suspctl`` and ``suspctl --help`` import none of
them (nor cvxpy, python-control or matplotlib behind them).
"""

from __future__ import annotations

import importlib
import pkgutil
from dataclasses import dataclass
from functools import cache
from typing import Annotated, Union, get_args

from pydantic import Field


@dataclass(frozen=True)
class Registry:
    kind: str
    """What the types are, for messages ("controller")."""
    package: str
    """The package whose modules hold them."""
    base: str
    """``module:Class`` of their base class."""
    name: str
    """The field (a Literal) or class variable that holds a type's name."""

    def types(self) -> dict[str, type]:
        """Name → class, in name order."""
        return _discover(self)

    def get(self, name: str) -> type:
        found = self.types()
        if name not in found:
            raise KeyError(f"unknown {self.kind} {name!r}; known: {', '.join(found)}")
        return found[name]

    def union(self):
        """The pydantic discriminated union of the YAML-facing specs of this kind."""
        return Annotated[Union[tuple(self.types().values())], Field(discriminator=self.name)]


def _name_of(cls: type, name: str) -> str | None:
    fields = getattr(cls, "model_fields", {})
    if name in fields:
        args = get_args(fields[name].annotation)
        return args[0] if len(args) == 1 else None
    return cls.__dict__.get(name)


@cache
def _discover(registry: Registry) -> dict[str, type]:
    package = importlib.import_module(registry.package)
    for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
        importlib.import_module(info.name)
    module, _, attr = registry.base.partition(":")
    base = getattr(importlib.import_module(module), attr)
    found: dict[str, type] = {}
    stack = list(base.__subclasses__())
    while stack:
        cls = stack.pop()
        stack.extend(cls.__subclasses__())
        name = _name_of(cls, registry.name)
        if name is not None:
            if name in found and found[name] is not cls:
                raise TypeError(f"two {registry.kind} types are named {name!r}: "
                                f"{found[name].__qualname__} and {cls.__qualname__}")
            found[name] = cls
    return dict(sorted(found.items()))


VEHICLES = Registry("vehicle model", "suspctl.vehicles", "suspctl.vehicles.spec:VehicleSpec",
                    "model")
INPUTS = Registry("road input", "suspctl.roads", "suspctl.roads.base:RoadSpec", "type")
ACTUATORS = Registry("actuator", "suspctl.actuators", "suspctl.actuators.spec:ActuatorSpec",
                     "type")
CONTROLLERS = Registry("controller", "suspctl.synthesis", "suspctl.synthesis.base:ControllerSpec",
                       "type")
LAWS = Registry("control law", "suspctl.controllers", "suspctl.controllers.law:RuntimeLaw",
                "kind")
METRICS = Registry("run metric", "suspctl.evaluation.metrics",
                   "suspctl.evaluation.metrics.base:RunMetric", "kind")

ALL = (VEHICLES, INPUTS, ACTUATORS, CONTROLLERS, LAWS, METRICS)
