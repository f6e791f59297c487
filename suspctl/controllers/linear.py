"""A linear controller: η̇ = Ac η + Bc y, u = Cc η + Dc y, y = Cy x.

Static state feedback u = K x (Chs. 2, 3.1, 6) is Dc = K, Cy = I with no η; the dynamic
output feedback of (3.36) fills all four; the passive suspension is Dc = 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspctl.artifacts.design import Law
from suspctl.controllers.law import RuntimeLaw


@dataclass(frozen=True)
class LinearController(RuntimeLaw):
    kind = "linear"

    Ac: np.ndarray
    Bc: np.ndarray
    Cc: np.ndarray
    Dc: np.ndarray
    Cy: np.ndarray

    @classmethod
    def static(cls, K: np.ndarray) -> "LinearController":
        """u = K x."""
        K = np.atleast_2d(np.asarray(K, dtype=float))
        n_u, n_x = K.shape
        return cls(np.zeros((0, 0)), np.zeros((0, n_x)), np.zeros((n_u, 0)), K, np.eye(n_x))

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle=None) -> "LinearController":
        """The controller stored by :meth:`matrices` (shapes kept, (0, 0) included); the
        same on every vehicle."""
        return cls(*(np.asarray(parameters[k], dtype=float)
                     for k in ("Ac", "Bc", "Cc", "Dc", "Cy")))

    def law(self) -> Law:
        """As a design hands it over."""
        return Law(self.kind, self.matrices())

    # -- the Controller protocol of the nonlinear engine ------------------------------------
    @property
    def n_states(self) -> int:
        return self.Ac.shape[0]

    def initial_state(self) -> np.ndarray:
        return np.zeros(self.n_states)

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        return self.Cc @ xi + self.Dc @ (self.Cy @ x)

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        return self.Ac @ xi + self.Bc @ (self.Cy @ x)

    def matrices(self) -> dict[str, np.ndarray]:
        return {"Ac": self.Ac, "Bc": self.Bc, "Cc": self.Cc, "Dc": self.Dc, "Cy": self.Cy}
