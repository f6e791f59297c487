"""A state-feedback gain given in the experiment file, u = K x (e.g. a gain the book
publishes, such as (2.44)); it is certified like any synthesised design."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from suspctl.artifacts.design import Design, Status
from suspctl.controllers.linear import LinearController
from suspctl.errors import ExperimentError
from suspctl.synthesis.base import ControllerSpec


class GivenGainSpec(ControllerSpec):
    type: Literal["given_gain"]
    label: str = "Given gain"
    gain: list[float] | list[list[float]] = Field(min_length=1)
    """K (N/m, N·s/m per state), one row per actuator."""

    def design(self, plants, limits, **_) -> Design:
        plant = plants.nominal
        K = np.atleast_2d(np.asarray(self.gain, dtype=float))
        if K.shape != (plant.n_inputs, plant.n_states):
            raise ExperimentError(
                f"gain has shape {K.shape}, the plant needs {(plant.n_inputs, plant.n_states)}",
                key="gain")
        return Design(self.type, Status.GIVEN, gain=K, law=LinearController.static(K).law())
