"""Constrained H∞ state feedback over the entire frequency range, Sect. 2.1 (after Chen
and Guo, 2005; Theorem 2.2, truncated in the text).

With Q = P⁻¹ > 0, Y = K Q and g = γ², minimise g subject to

    [[He(A Q + B Y), Bw, Q C1ᵀ + Yᵀ D1ᵀ], [*, −g I, 0], [*, *, −I]] < 0     (bounded real)
    [[−I, √ρ·C2_i Q], [*, −Q]] < 0, i = 1, 2                                 (|{z2}_i| ≤ 1)
    [[−I, √ρ·Y], [*, −umax²·Q]] < 0                                          (|u| ≤ umax)

so that ‖T_{w→z1}‖∞ < γ and, on the reachable set xᵀQ⁻¹x ≤ ρ, the constraints (2.10)
hold. The bounded-real inequality gives V(t) ≤ γ²‖w‖₂², so the constraints are guaranteed
for road disturbances with ‖w‖₂² ≤ ρ/γ². K = Y Q⁻¹.

With a gain K given (``fixed_gain``), Y = K Q makes the same inequalities linear in
(Q, g): their minimum is the smallest γ that K certifies — how a reader learns whether a
published gain is optimal, merely feasible, or inconsistent with the stated constraints.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from suspctl.section import Positive
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.design import LmiDesignSpec, Solution
from suspctl.synthesis.lmi.problem_data import DesignData
from suspctl.synthesis.lmi.program import Outcome, solve_blocks


def blocks(d: DesignData, Q, Y, g, rho: float, bmat) -> dict:
    """The inequalities' matrices (each must be < 0); ``bmat`` is cp.bmat for the solve and
    np.block for the a-posteriori check in the original coordinates."""
    m = d.Bw.shape[1]
    p = d.C1.shape[0]
    AQ = d.A @ Q + d.B @ Y
    out = {"bounded_real": bmat([
        [AQ + AQ.T, d.Bw, Q @ d.C1.T + Y.T @ d.D1.T],
        [d.Bw.T, -g * np.eye(m), np.zeros((m, p))],
        [d.C1 @ Q + d.D1 @ Y, np.zeros((p, m)), -np.eye(p)],
    ])}
    r = np.sqrt(rho)
    for i, row in enumerate(d.C2):
        c = row[None, :]
        out[f"constraint_z2_{i + 1}"] = bmat([[-np.eye(1), r * c @ Q], [r * Q @ c.T, -Q]])
    out["constraint_u"] = bmat([[-np.eye(Y.shape[0]), r * Y], [r * Y.T, -d.umax**2 * Q]])
    out["Q_positive"] = -Q
    return out


class EntireHinfSpec(LmiDesignSpec):
    type: Literal["entire_hinf"]
    label: str = "Entire-frequency H∞"
    rho: Positive
    """ρ, the bound of the reachable set xᵀPx ≤ ρ (Table 3.1: 0.9)."""
    fixed_gain: list[float] | None = Field(default=None, min_length=1)
    """Certify this K instead of designing one (the smallest γ it certifies)."""

    def solve(self, d: DesignData) -> Solution:
        n, m_u = d.A.shape[0], d.B.shape[1]
        if self.fixed_gain is not None:
            poles = np.linalg.eigvals(d.A + d.B @ self.scaled_fixed_gain(d))
            if np.max(poles.real) >= 0:
                return Solution(Outcome("infeasible", None, self.solver_name, 0.0,
                                        "A + B·K is not Hurwitz: no Lyapunov certificate "
                                        "exists"))
        Q = cp.Variable((n, n), symmetric=True)
        v = {"Q": Q, "g": cp.Variable(nonneg=True),
             "Y": (self.scaled_fixed_gain(d) @ Q if self.fixed_gain is not None
                   else cp.Variable((m_u, n)))}
        outcome, values = solve_blocks(blocks(d, Q, v["Y"], v["g"], self.rho, cp.bmat), v,
                                       self.solver_name)
        if values:
            values["K"] = values["Y"] @ np.linalg.inv(values["Q"])
        return Solution(outcome, values)

    def original_blocks(self, raw: DesignData, d: DesignData, values: dict) -> dict:
        """The same inequalities in the original coordinates (Q = Tx Q̃ Txᵀ, Y = su Ỹ Txᵀ)."""
        Q = d.Tx @ values["Q"] @ d.Tx.T
        Y = d.su * values["Y"] @ d.Tx.T
        return blocks(raw, Q, Y, values["g"], self.rho, np.block)

