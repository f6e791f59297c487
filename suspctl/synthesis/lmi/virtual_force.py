"""Step 1 of the ARC-based H∞ design of Sect. 7.2: the virtual force Fa = H x of Lemma 7.7.

For the car body (7.30) with e1 = F − Fa = 0, ẋ = (A_p + B_p H) x + Δ, z1 = C1 x (heave,
pitch, roll), z2 = C2 x (the strokes Δy1…Δy4), Lemma 7.7 asks for P > 0 and H with

    [[He(P A_p + P B_p H), P, C1ᵀ], [*, −γ² I, 0], [*, *, −I]] < 0,                 (7.31)
    [[−I, √σ·{C2}_i], [*, −y_imax²·P]] < 0,  i = 1…4,                               (7.32)

so that ‖z1‖₂ < γ‖Δ‖₂ — the lumped disturbance Δ = B_w w enters every state, hence the
identity input of the bounded-real block — and |Δy_i| ≤ y_imax on the reachable set
xᵀPx ≤ σ. The congruences by diag(P⁻¹, I, I) and diag(I, P⁻¹), P̄ = P⁻¹, H̄ = H P̄, give

    [[He(A_p P̄ + B_p H̄), I, P̄ C1ᵀ], [*, −γ² I, 0], [*, *, −I]] < 0,                (7.33)
    [[−I, √σ·{C2}_i P̄], [*, −y_imax²·P̄]] < 0,                                       (7.34)

and H = H̄ P̄⁻¹; with g = γ² they are LMIs and γ is minimised.

As printed, (7.33)–(7.34) bound nothing on H: γ decreases without end as the gains grow,
and the solver stops at gains of 1e9–1e11 N/m whose loop amplifies the road more than the
passive car does. docs/scenarios.md (Sect. 7.2, decision 2) therefore adds the force
bound of Sect. 2.1 per actuator j,

    [[−1, √σ·H̄_j], [*, −umax²·P̄]] < 0,                                               (F)

i.e. σ·H_j P̄ H_jᵀ < umax², so |Fa_j| = |H_j x| < umax on the same reachable set on which
(7.32) bounds the strokes. ``force_bound: null`` solves the printed form.

The stroke rows are those of the plant's stroke signals divided by their limit y_imax
(the stroke limit of the experiment), which turns (7.34) into [[−1, √σ·c̄_i P̄], [*, −P̄]].
The solve runs in x = Tx·x̃ (the stroke limit on the positions, 1 on the velocities) and
F = su·F̃ (su = umax), and every inequality is re-evaluated in the original coordinates.
"""

from __future__ import annotations

import dataclasses
from typing import Literal

import numpy as np

from suspctl.artifacts.design import Bound
from suspctl.errors import ExperimentError
from suspctl.limits import Limits
from suspctl.section import Positive
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.design import LmiDesignSpec, Solution
from suspctl.synthesis.lmi.problem_data import DesignData, in_coordinates
from suspctl.synthesis.lmi.program import solve_blocks
from suspctl.vehicles.linear_plant import LinearPlant
from suspctl.vehicles.signals import Kind

BODY = ("heave", "pitch", "roll")
"""z1 of (7.29)."""

RESPONSE_RAD_S = (1.0, 1e5, 61)
"""The frequency grid of Fig. 7.8 (rad/s): first, last, number of points (logarithmic)."""


def body_outputs(plant: LinearPlant) -> list[str]:
    """The body displacements z1 of (7.29) the plant has (heave, pitch, roll)."""
    names = [o.signal.name for o in plant.outputs if o.signal.kind is Kind.DISPLACEMENT]
    return [n for n in BODY if n in names]


def blocks(d: DesignData, Pb, Hb, g, sigma: float, force_bound: bool, bmat) -> dict:
    """The matrices of (7.33), (7.34) and, with ``force_bound``, (F), each required < 0,
    and −P̄ (P̄ > 0); ``bmat`` is cp.bmat for the solve and np.block for the check."""
    m, p = d.Bw.shape[1], d.C1.shape[0]
    AP = d.A @ Pb + d.B @ Hb
    out = {"bounded_real_7_33": bmat([
        [AP + AP.T, d.Bw, Pb @ d.C1.T],
        [d.Bw.T, -g * np.eye(m), np.zeros((m, p))],
        [d.C1 @ Pb, np.zeros((p, m)), -np.eye(p)],
    ])}
    r = np.sqrt(sigma)
    for i, row in enumerate(d.C2):
        c = row[None, :]
        out[f"stroke_7_34_{i + 1}"] = bmat([[-np.eye(1), r * c @ Pb], [r * Pb @ c.T, -Pb]])
    if force_bound:
        for j in range(d.B.shape[1]):
            h = Hb[j:j + 1, :]
            out[f"force_{j + 1}"] = bmat([[-np.eye(1), r * h], [r * h.T, -d.umax**2 * Pb]])
    out["P_positive"] = -Pb
    return out


def magnitudes(A: np.ndarray, Bw: np.ndarray, C: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """|C (jωI − A)⁻¹ Bw| entry by entry, shape (F, n_out, n_w)."""
    n = A.shape[0]
    X = np.linalg.solve(1j * omega[:, None, None] * np.eye(n) - A,
                        np.broadcast_to(Bw, (omega.size,) + Bw.shape))
    return np.abs(C @ X)


class VirtualForceHinfSpec(LmiDesignSpec):
    type: Literal["virtual_force_hinf"]
    label: str = "Virtual force H∞ (Lemma 7.7)"
    sigma: Positive
    """σ of (7.32): the reachable set xᵀPx ≤ σ (Sect. 7.2.3: 1)."""
    force_bound: Positive | None
    """umax (N) of the added force bound (F); null: the LMIs as printed."""

    def bound(self) -> Bound:
        """γ of (7.31) bounds Δ (every state) → (heave, pitch, roll)."""
        return Bound(outputs=list(BODY), lumped=True)

    def design_data(self, plant: LinearPlant, limits: Limits, scale: bool) -> DesignData:
        if limits.stroke_max is None:
            raise ExperimentError("Lemma 7.7 bounds the strokes: give limits.stroke_max",
                                  key="limits.stroke_max")
        names = body_outputs(plant)
        if names != list(BODY):
            raise ExperimentError("Lemma 7.7 needs a body with heave, pitch and roll (the "
                                  "full car)", key="type")
        C1 = np.vstack([plant.output(n).C for n in names])
        C2 = np.vstack([o.C / o.signal.limit for o in plant.outputs
                        if o.signal.kind is Kind.STROKE])
        n = plant.n_states
        umax = 1.0 if self.force_bound is None else float(self.force_bound)
        raw = DesignData(A=plant.A, B=plant.B, Bw=np.eye(n), C1=C1,
                         D1=np.zeros((C1.shape[0], plant.n_inputs)), C2=C2, umax=umax,
                         Tx=np.eye(n), su=1.0)
        if not scale:
            return raw
        t = np.concatenate([np.full(n // 2, float(limits.stroke_max)), np.ones(n - n // 2)])
        return in_coordinates(raw, np.diag(t), umax)

    def solve(self, d: DesignData) -> Solution:
        n, m_u = d.A.shape[0], d.B.shape[1]
        Pb = cp.Variable((n, n), symmetric=True)
        v = {"Pb": Pb, "Hb": cp.Variable((m_u, n)), "g": cp.Variable(nonneg=True)}
        outcome, values = solve_blocks(
            blocks(d, Pb, v["Hb"], v["g"], self.sigma, self.force_bound is not None, cp.bmat),
            v, self.solver_name)
        if not values:
            return Solution(outcome)
        values["K"] = values["Hb"] @ np.linalg.inv(values["Pb"])
        Pbar = d.Tx @ values["Pb"] @ d.Tx.T
        H = d.gain(values["K"])
        return Solution(outcome, values, extras=self.summary(d, H, Pbar))

    def summary(self, d: DesignData, H: np.ndarray, Pbar: np.ndarray) -> dict:
        """What the report shows of the solution: P = P̄⁻¹ (the ARC law's), the largest
        gain entry, the peaks of the strokes and virtual forces on the reachable set
        xᵀPx ≤ σ (√(σ·c P̄ cᵀ), what (7.32) and (F) bound) and the responses of Fig. 7.8."""
        raw_C2 = d.C2 @ np.linalg.inv(d.Tx)
        reach = {"stroke_ratio": [float(np.sqrt(self.sigma * c @ Pbar @ c)) for c in raw_C2],
                 "force": [float(np.sqrt(self.sigma * h @ Pbar @ h)) for h in H]}
        P = np.linalg.inv(Pbar)
        return {"lyapunov_P": (P + P.T) / 2, "max_abs_gain": float(np.max(np.abs(H))),
                "reachable_set_peaks": reach}

    def original_blocks(self, raw: DesignData, d: DesignData, values: dict) -> dict:
        """The same inequalities in the original coordinates (P̄ = Tx P̃ Txᵀ, H̄ = su H̃ Txᵀ)."""
        Pb = d.Tx @ values["Pb"] @ d.Tx.T
        Hb = d.su * values["Hb"] @ d.Tx.T
        return blocks(raw, Pb, Hb, values["g"], self.sigma, self.force_bound is not None,
                      np.block)

    def design(self, plants, limits: Limits, **kw):
        """The LMI design with the responses of Fig. 7.8 beside it: |G| of each wheel input
        w_i to heave, pitch and roll, the closed loop with F = Fa = H x against the open
        one (the passive car), through the road input B_w of (7.29), and each loop's peak
        over the wheels and the grid."""
        made = super().design(plants, limits, **kw)
        if made.gain is None:
            return made
        plant = plants.nominal
        omega = np.geomspace(*RESPONSE_RAD_S[:2], RESPONSE_RAD_S[2])
        C1 = np.vstack([plant.output(n).C for n in BODY])
        loops = {"closed_loop": plant.A + plant.B @ made.gain, "open_loop": plant.A}
        response, peaks = {"omega_rad_s": omega}, {}
        for name, A in loops.items():
            G = magnitudes(A, plant.Bw, C1, omega)
            response[name] = {axis: {f"w{i + 1}": G[:, k, i] for i in range(G.shape[2])}
                              for k, axis in enumerate(BODY)}
            peaks[name] = {axis: float(G[:, k].max()) for k, axis in enumerate(BODY)}
        response["peak"] = peaks
        return dataclasses.replace(made, extras={**made.extras, "frequency_response": response})
