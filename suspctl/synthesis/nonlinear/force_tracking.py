"""What the two force-tracking designs of Sect. 7.2 share (the ARC law and the backstepping
baseline): Step 1, the virtual force Fa = H x of Lemma 7.7
(:mod:`suspctl.synthesis.lmi.virtual_force`), solved and certified as that design is —
every LMI re-evaluated in the original coordinates, the loop with F = Fa certified
independently (poles, the H∞ norm of Δ → (z, θ, φ) two ways against γ) — and the
electro-hydraulic data the laws use, read from the controller's ``electro_hydraulic``
actuator (its chain must hold exactly one): piston area, leakage, supply pressure and the
valve's flow gain (each law says what else it knows). A design hands its law the nominal
plant's A_p, B_p, C2 with H.

No type: not an entry."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from pydantic import model_validator

from suspctl.actuators.hydraulic_spec import ElectroHydraulicSpec
from suspctl.artifacts.certificate import Certificate
from suspctl.artifacts.design import Design, Law
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.linear import LinearController
from suspctl.evaluation.certificate import certify
from suspctl.section import Positive
from suspctl.synthesis.base import ControllerSpec
from suspctl.synthesis.kept import Kept
from suspctl.synthesis.lmi.virtual_force import VirtualForceHinfSpec
from suspctl.vehicles.signals import Kind

_STEP1 = Kept(4)
"""Step-1 designs a process keeps (:meth:`ForceTrackingSpec.step1`)."""


class ForceTrackingSpec(ControllerSpec):
    sigma: Positive
    """σ of (7.32) (Sect. 7.2.3: 1)."""
    force_bound: Positive | None
    """umax (N) of the force bound added to Step 1's LMIs; null: the LMIs as printed."""
    min_drop: Positive = 0.01
    """Least pressure drop under the valve's root, as a fraction of Ps."""

    law_kind: ClassVar[str]

    @model_validator(mode="after")
    def _one_hydraulic_actuator(self) -> "ForceTrackingSpec":
        found = [a for a in self.actuator if isinstance(a, ElectroHydraulicSpec)]
        if len(found) != 1 or found[0].command != "valve_opening":
            raise ValueError("this law commands the valves of electro-hydraulic actuators: "
                             "its actuator chain needs one electro_hydraulic entry with "
                             "command: valve_opening")
        return self

    @property
    def hydraulic(self) -> ElectroHydraulicSpec:
        """The electro-hydraulic actuator the law drives."""
        return next(a for a in self.actuator if isinstance(a, ElectroHydraulicSpec))

    def design_part(self) -> "ForceTrackingSpec":
        """Less the label and the chain's other entries: the law reads the actuator's data."""
        return self.model_copy(update={"label": "", "actuator": [self.hydraulic]})

    def law_parameters(self, plant, step1: Design) -> dict:
        """The law's own entries besides the force loop's, from the nominal plant and the
        Step-1 design (each design defines them)."""
        raise NotImplementedError

    def step1(self, plants, limits) -> tuple[Design, Certificate | None]:
        """Step 1's design and the certificate of its loop with F = Fa = H x, kept
        (synthesis/kept.py): both laws of an experiment share them."""
        spec = VirtualForceHinfSpec(type="virtual_force_hinf", sigma=self.sigma,
                                    force_bound=self.force_bound)

        def build():
            step1 = spec.design(plants, limits)
            if not step1.usable:
                return step1, None
            loop = close_loop(plants.nominal, LinearController.static(step1.gain))
            return step1, certify(loop, step1.gamma, step1.bound)

        return _STEP1.get({"step1": spec.model_dump(mode="json"),
                           "vehicle": plants.spec.model_dump(mode="json"),
                           "limits": limits.model_dump(mode="json")}, build)

    def design(self, plants, limits, **kw) -> Design:
        step1, certificate = self.step1(plants, limits)
        if not step1.usable:
            return Design(self.type, step1.status, bound=step1.bound, lmi=step1.lmi)
        plant = plants.nominal
        H = step1.gain
        C2 = np.vstack([o.C for o in plant.outputs if o.signal.kind is Kind.STROKE])
        eh = self.hydraulic
        loop = {"H": H, "A": plant.A, "B": plant.B, "C2": C2, "area": eh.area,
                "supply_pressure": eh.supply_pressure, "min_drop": self.min_drop}
        parameters = {**loop, **self.law_parameters(plant, step1)}
        extras = {k: v for k, v in step1.extras.items() if k != "frequency_response"}
        return Design(self.type, step1.status, gamma=step1.gamma, bound=step1.bound,
                      law=Law(self.law_kind, parameters), lmi=step1.lmi,
                      certificate=certificate, extras={"virtual_force_gain": H, **extras},
                      structure=f"{self.law_kind} valve law tracking Fa = H x")
