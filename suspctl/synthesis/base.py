"""What every ``controllers:`` entry has: a label for reports, the actuator chain between
its command and the plant, and the design it makes (:meth:`ControllerSpec.design`).

A controller type is a module of this package with a ControllerSpec subclass that declares
its ``type`` (:data:`suspctl.registry.CONTROLLERS`); its run-time law is a
:class:`~suspctl.controllers.law.RuntimeLaw` the design names."""

from __future__ import annotations

from typing import ClassVar

from suspctl.artifacts.design import Design
from suspctl.limits import Limits
from suspctl.registry import ACTUATORS
from suspctl.section import Section
from suspctl.vehicles.plant_family import PlantFamily


class ControllerSpec(Section):
    label: str = ""
    """The name figures and tables give it (as the book does: "Passive", "Controller I")."""
    actuator: list[ACTUATORS.union()] = []
    """Actuator models in series (delay, sampling, saturation, faults); empty: ideal."""
    allow_infeasible: bool = False
    """Report an infeasible or failed design as a result (the book's constant-gain design
    at λ̄ = 144) instead of stopping with an error."""

    reads_initial_state: ClassVar[bool] = False
    """The design depends on the simulation's initial state (a reference that starts
    there, (4.74)): the synthesize stage then receives simulation.initial_state."""

    def upstream(self) -> list[tuple[str, str]]:
        """(experiment file, controller) pairs whose designs this one is built from."""
        return []

    def design_part(self) -> "ControllerSpec":
        """The entry less what its design does not read (label, actuator chain), so that
        relabelling or re-actuating a controller keeps its design."""
        return self.model_copy(update={"label": "", "actuator": []})

    def design(self, plants: PlantFamily, limits: Limits, *, upstream: tuple[Design, ...] = (),
               initial_state: dict[str, float] | None = None) -> Design:
        raise NotImplementedError


def given_once(spec: ControllerSpec, name: str, actuator: type, attribute: str) -> None:
    """Resolve a design value that the controller's actuator chain also states (the delay
    of an input-delay design, the period of a sampled-data one), so it is written once:
    from the chain's ``actuator`` when the design omits it; when both give it they must
    agree. Raises ValueError (a configuration error) otherwise."""
    found = [getattr(a, attribute) for a in spec.actuator if isinstance(a, actuator)]
    own = getattr(spec, name)
    kind = actuator.model_fields["type"].annotation.__args__[0]
    if len(found) > 1:
        raise ValueError(f"the actuator chain has {len(found)} {kind} actuators; the design "
                         "needs one")
    if own is None and not found:
        raise ValueError(f"give {name}, or a {kind} actuator in the chain (actuator: "
                         f"[{{type: {kind}, {attribute}: …}}])")
    if own is not None and found and abs(found[0] - own) > 1e-12 * abs(own):
        raise ValueError(f"{name} = {own:g} but the {kind} actuator has {attribute} = "
                         f"{found[0]:g}; give it once, in the actuator")
    if own is None:
        object.__setattr__(spec, name, found[0])
