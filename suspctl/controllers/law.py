"""Run-time control laws as designs hand them over: a :class:`~suspctl.artifacts.design.Law`
names its kind and carries the parameters; the :class:`RuntimeLaw` of that kind builds
the law on the vehicle it runs on (a load-dependent gain reads the vehicle's mass). A law
kind registers by subclassing :class:`RuntimeLaw` with a ``kind`` in a module of
``suspctl.controllers`` (:data:`suspctl.registry.LAWS`)."""

from __future__ import annotations

from typing import ClassVar

import numpy as np


class RuntimeLaw:
    kind: ClassVar[str]
    """The name designs give it."""
    shown_as: ClassVar[str | None] = None
    """The key under which metrics.json shows the parameters (controllers.<c>.design.<key>);
    None: not shown (a linear law's matrices, shown as the gain)."""

    # A law may also define ``traces(t, xi, x, signals) -> {name: (label, values)}``: its
    # own signals over a finished run (a sliding variable, tracking errors, estimates),
    # with the label the report draws them under (unit included).

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle):
        """The law (the :class:`~suspctl.controllers.protocol.Controller` the engines run)
        on ``vehicle``."""
        raise NotImplementedError


class StaticLaw(RuntimeLaw):
    """A law without states of its own: u = output(t, x)."""

    n_states = 0

    def initial_state(self) -> np.ndarray:
        return np.zeros(0)

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        return np.zeros(0)


def no_rate(p, t, xi, x, commanded, applied):
    """The ``derivative`` kernel of a :class:`StaticLaw` (see :mod:`suspctl.kernels`): its
    state is empty, and so is ξ̇."""
    return xi


def build(law, vehicle):
    """The law of a design (:class:`~suspctl.artifacts.design.Law`) on ``vehicle``."""
    from suspctl.registry import LAWS

    return LAWS.get(law.kind).from_parameters(law.parameters, vehicle)


def shown(law) -> dict:
    """The law's parameters as metrics.json shows them beside the design."""
    from suspctl.registry import LAWS

    key = LAWS.get(law.kind).shown_as if law is not None else None
    return {key: law.parameters} if key else {}
