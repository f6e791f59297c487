"""What the force-tracking laws of Sect. 7.2 share (the ARC law (7.35)–(7.40) and the
backstepping baseline of Ma and Chen): the virtual force Fa = H x of Step 1 they track,
the nominal car body (7.29) they predict ẋ with, A_p x + B_p F (the road term B_w w is
what they cannot see), the stroke rows C2 of ż2 = C2 ẋ and the actuators' piston area and
supply pressure.

The matrices are the nominal plant's, handed over by the design, so a law runs unchanged
on a vehicle variant (the body masses 1100 and 1300 kg of Fig. 7.13). The laws' kernels read
the loop through the array :attr:`ForceLoop.parameters` (the functions below)."""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.nonlinear.valve import valve_opening
from suspctl.kernels import Kernel, dot, jitable, outputs

FORCES = ("force_fl", "force_fr", "force_rl", "force_rr")
"""The full car's actuator force signals, in the order of F."""


# The loop's array: [n_u, n, A, Ps, min_drop, H (n_u × n), A_p (n × n), B_p (n × n_u),
# C2 (n_u × n), row-major].

@jitable
def loop_matrices(q):
    """H, A_p, B_p, C2."""
    n_u, n = int(q[0]), int(q[1])
    h = 5 + n_u * n
    a = h + n * n
    b = a + n * n_u
    return (q[5:h].reshape(n_u, n), q[h:a].reshape(n, n), q[a:b].reshape(n, n_u),
            q[b:b + n_u * n].reshape(n_u, n))


@jitable
def force_error(q, x, F):
    """e1 = F − H x (N)."""
    return F - dot(loop_matrices(q)[0], x)


@jitable
def nominal_rate(q, x, F):
    """A_p x + B_p F: ẋ without the road."""
    _, A, B, _ = loop_matrices(q)
    return dot(A, x) + dot(B, F)


@jitable
def loop_opening(q, flow, F, valve_constant):
    """x_v of (7.40) for the flow terms η at the forces F (:mod:`.valve`)."""
    return valve_opening(flow, F, q[2], valve_constant, q[3], q[4])


@dataclass(frozen=True)
class ForceLoop:
    H: np.ndarray
    """Fa = H x, (n_u, n) (N per unit of each state)."""
    A: np.ndarray
    """A_p of (7.29)."""
    B: np.ndarray
    """B_p of (7.29)."""
    C2: np.ndarray
    """The stroke rows C2 = [T, 0] of (7.29) (Δy = C2 x, m)."""
    area: float
    """Piston area A (m²)."""
    supply_pressure: float
    """Ps (Pa)."""
    min_drop: float
    """Least pressure drop under the valve's root, as a fraction of Ps (:mod:`.valve`)."""

    @classmethod
    def from_parameters(cls, p: dict) -> "ForceLoop":
        return cls(H=np.asarray(p["H"], dtype=float), A=np.asarray(p["A"], dtype=float),
                   B=np.asarray(p["B"], dtype=float), C2=np.asarray(p["C2"], dtype=float),
                   area=p["area"], supply_pressure=p["supply_pressure"],
                   min_drop=p["min_drop"])

    @cached_property
    def parameters(self) -> np.ndarray:
        """The loop in the laws' kernels (layout above :func:`loop_matrices`)."""
        return np.concatenate([[*self.H.shape, self.area, self.supply_pressure, self.min_drop]]
                              + [np.ravel(m) for m in (self.H, self.A, self.B, self.C2)]
                              ).astype(float)

    def traces(self, law: Kernel, t: np.ndarray, xi: np.ndarray, x: np.ndarray,
               signals: dict) -> dict:
        """e1 and the valve openings u_i over a run: the ``law``'s output at every sample
        for the forces delivered (:func:`~suspctl.kernels.outputs`)."""
        F = np.vstack([signals[name] for name in FORCES])
        e1 = F - self.H @ x
        u = outputs(law, t, xi, x, F, len(FORCES))
        out = {}
        for i, name in enumerate(FORCES):
            out[f"e1_{name[6:]}"] = (f"force error e1,{i + 1} = F{i + 1} − Fa{i + 1} (N)", e1[i])
        for i, name in enumerate(FORCES):
            out[f"valve_{name[6:]}"] = (f"valve opening u{i + 1} = xv{i + 1} (m)", u[i])
        return out
