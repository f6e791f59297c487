"""The passive suspension: no actuator force (u = 0), the baseline of every comparison."""

from __future__ import annotations

from typing import Literal

import numpy as np

from suspctl.artifacts.design import Design, Status
from suspctl.controllers.linear import LinearController
from suspctl.synthesis.base import ControllerSpec


class PassiveSpec(ControllerSpec):
    type: Literal["passive"]
    label: str = "Passive"

    def design(self, plants, limits, **_) -> Design:
        plant = plants.nominal
        k = LinearController.static(np.zeros((plant.n_inputs, plant.n_states)))
        return Design(self.type, Status.NOT_APPLICABLE, law=k.law())
