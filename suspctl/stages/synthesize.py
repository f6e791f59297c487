"""The synthesize stage: one controller's design, certified a posteriori where its law is
linear (closed-loop poles, norms two ways, γ against the norm it bounds)."""

from __future__ import annotations

import dataclasses

from suspctl.artifacts.design import Design
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.law import build
from suspctl.controllers.linear import LinearController
from suspctl.errors import SynthesisFailed
from suspctl.evaluation.certificate import certify
from suspctl.vehicles.plant_family import PlantFamily


def synthesize(vehicle, limits, controller, upstream: tuple[Design, ...] = (),
               initial_state: dict[str, float] | None = None) -> Design:
    """``controller`` the entry's design part (:meth:`ControllerSpec.design_part`);
    ``initial_state`` only for designs that read it."""
    plants = PlantFamily(vehicle, limits)
    design = controller.design(plants, limits, upstream=tuple(upstream),
                               initial_state=initial_state)
    if not design.usable:
        if not controller.allow_infeasible:
            message = design.lmi.message if design.lmi is not None else ""
            raise SynthesisFailed(f"the design is {design.status.value}"
                                  + (f" ({message})" if message else "")
                                  + "; set allow_infeasible: true to report it as a result")
        return design
    law = build(design.law, plants.vehicle)
    if not isinstance(law, LinearController):
        return design
    return dataclasses.replace(design, certificate=certify(close_loop(plants.nominal, law),
                                                           design.gamma, design.bound))
