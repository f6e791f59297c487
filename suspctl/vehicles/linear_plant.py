"""A vehicle model in linear state-space form, with its output signals as linear maps.

ẋ = A x + B u + Bw w,   s = Cs x + Ds u + Fs w  for every named signal s,

where u are the actuator forces and w the model's disturbance (the book's road
velocity żr for the quarter car, (2.1)–(2.2)).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from suspctl.vehicles.signals import Signal


@dataclass(frozen=True)
class OutputMap:
    """The rows producing one signal from (x, u, w)."""

    signal: Signal
    C: np.ndarray
    D: np.ndarray
    F: np.ndarray


@dataclass(frozen=True)
class LinearPlant:
    A: np.ndarray
    B: np.ndarray
    Bw: np.ndarray
    state_names: tuple[str, ...]
    outputs: tuple[OutputMap, ...] = field(default_factory=tuple)
    performance: str = "body_acc"
    """Name of the output whose w→output norm the designs minimise (the book's z1)."""

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    @property
    def n_inputs(self) -> int:
        return self.B.shape[1]

    def output(self, name: str) -> OutputMap:
        for o in self.outputs:
            if o.signal.name == name:
                return o
        raise KeyError(name)
