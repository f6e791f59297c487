"""The linearising change of variables of Sect. 3.2 for the full-order dynamic output
feedback (3.36), η̇ = A_K η + B_K y, u = C_K η + D_K y with y = C x (after Scherer,
Gahinet and Chilali, IEEE TAC 42(7), 1997), and its inverse (3.49).

The closed loop (3.39) on [x; η] is

    A_cl = [[A + B D_K C, B C_K], [B_K C, A_K]],   B_cl = [Bw; 0],
    C_cl = [C1 + D1 D_K C, D1 C_K] (z1),  U_cl = [D_K C, C_K] (u),  C2_cl = [C2, 0] (z2).

With X, Y (n×n), invertible N, M such that N Mᵀ = I − Y X (Remark 3.9), Π1 = [[X, I],
[Mᵀ, 0]] and Π2 = [[I, Yᵀ], [0, Nᵀ]]:

    Π2ᵀ A_cl Π1 = [[A X + B Ĉ, A + B D̂ C], [Â, Y A + B̂ C]],   Π2ᵀ B_cl = [Bw; Y Bw],
    C_cl Π1 = [C1 X + D1 Ĉ, C1 + D1 D̂ C],  U_cl Π1 = [Ĉ, D̂ C],  C2_cl Π1 = [C2 X, C2],
    Π2ᵀ Π1 = [[X, I], [I, Y]],

    Â = Y (A + B D_K C) X + N B_K C X + Y B C_K Mᵀ + N A_K Mᵀ,   B̂ = Y B D_K + N B_K,
    Ĉ = D_K C X + C_K Mᵀ,   D̂ = D_K:

every term is linear in (X, Y, Â, B̂, Ĉ, D̂), and (3.49) recovers A_K … D_K from them.

Two uses. Theorem 3.8 (entire frequency) has the Lyapunov matrix P_cl with P_cl Π1 = Π2:
X, Y symmetric and Π1ᵀ P_cl Π1 = Π2ᵀ Π1 = P̄c. The finite-frequency design has the slack
F̄ of Theorem 3.5 in place of P_cl⁻¹ (F̄ Π2 = Π1, general X and Y): under the congruence
by Π2, Ā F̄ → Π2ᵀ A_cl Π1, F̄ → Π2ᵀ Π1, C̄ F̄ → C_cl Π1, and each free Lyapunov matrix
P → Π2ᵀ P Π2, which is again free.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspctl.errors import SynthesisFailed
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.finite_frequency import SlackTerms
from suspctl.synthesis.lmi.problem_data import DesignData

NAMES = ("X", "Y", "Ah", "Bh", "Ch", "Dh")
"""The variables X, Y, Â, B̂, Ĉ, D̂."""


def variables(d: DesignData, symmetric: bool) -> dict:
    """X, Y (symmetric for Theorem 3.8) and the general Â, B̂, Ĉ, D̂."""
    n, m, p = d.A.shape[0], d.B.shape[1], d.Cy.shape[0]
    return {"X": cp.Variable((n, n), symmetric=symmetric),
            "Y": cp.Variable((n, n), symmetric=symmetric),
            "Ah": cp.Variable((n, n)), "Bh": cp.Variable((n, p)),
            "Ch": cp.Variable((m, n)), "Dh": cp.Variable((m, p))}


def linearised_terms(d: DesignData, v: dict) -> SlackTerms:
    """(Π2ᵀ A_cl Π1, Π2ᵀ B_cl, C_cl Π1, U_cl Π1, C2_cl Π1, Π2ᵀ Π1) in the variables."""
    A, B, C = d.A, d.B, d.Cy
    X, Y, Ah, Bh, Ch, Dh = (v[k] for k in NAMES)
    eye, bmat = np.eye(A.shape[0]), cp.bmat
    return SlackTerms(
        AF=bmat([[A @ X + B @ Ch, A + B @ Dh @ C], [Ah, Y @ A + Bh @ C]]),
        Bw=bmat([[d.Bw], [Y @ d.Bw]]),
        CF=bmat([[d.C1 @ X + d.D1 @ Ch, d.C1 + d.D1 @ Dh @ C]]),
        UF=bmat([[Ch, Dh @ C]]),
        C2F=bmat([[d.C2 @ X, d.C2]]),
        F=bmat([[X, eye], [eye, Y]]),
    )


@dataclass(frozen=True)
class Reconstruction:
    """The controller (3.36) and the factors Π1, Π2 of one solution."""

    Ak: np.ndarray
    Bk: np.ndarray
    Ck: np.ndarray
    Dk: np.ndarray
    Pi1: np.ndarray
    Pi2: np.ndarray


def reconstruct(d: DesignData, values: dict) -> Reconstruction:
    """(3.49), with N and Mᵀ from the singular value decomposition of I − Y X (Remark 3.9)
    split evenly, N = U Σ^½ and Mᵀ = Σ^½ Vᵀ."""
    A, B, C = d.A, d.B, d.Cy
    X, Y, Ah, Bh, Ch, Dh = (np.real(np.asarray(values[k], dtype=complex)) for k in NAMES)
    n = A.shape[0]
    U, s, Vt = np.linalg.svd(np.eye(n) - Y @ X)
    if s[-1] <= 1e-12 * s[0]:
        raise SynthesisFailed("I − Y X is singular: the change of variables (3.49) has no "
                              "inverse at this solution")
    N, Mt = U * np.sqrt(s), np.sqrt(s)[:, None] * Vt
    Ni, Mti = np.linalg.inv(N), np.linalg.inv(Mt)
    Dk = Dh
    Ck = (Ch - Dh @ C @ X) @ Mti
    Bk = Ni @ (Bh - Y @ B @ Dh)
    Ak = Ni @ (Ah - Y @ A @ X - Y @ B @ Dh @ C @ X - N @ Bk @ C @ X - Y @ B @ Ck @ Mt) @ Mti
    Z = np.zeros((n, n))
    Pi1 = np.block([[X, np.eye(n)], [Mt, Z]])
    Pi2 = np.block([[np.eye(n), Y.T], [Z, N.T]])
    return Reconstruction(Ak, Bk, Ck, Dk, Pi1, Pi2)


@dataclass(frozen=True)
class ClosedLoopMatrices:
    """(3.39): the plant of ``d`` closed by (3.36)."""

    A: np.ndarray
    Bw: np.ndarray
    C1: np.ndarray
    U: np.ndarray
    C2: np.ndarray

    def slack_terms(self, F: np.ndarray) -> SlackTerms:
        """The terms of Theorem 3.5 for this loop and a slack F̄ (the check in the original
        coordinates, before any congruence)."""
        return SlackTerms(self.A @ F, self.Bw, self.C1 @ F, self.U @ F, self.C2 @ F, F)


def closed_loop(d: DesignData, Ak, Bk, Ck, Dk) -> ClosedLoopMatrices:
    C, order = d.Cy, Ak.shape[0]
    return ClosedLoopMatrices(
        A=np.block([[d.A + d.B @ Dk @ C, d.B @ Ck], [Bk @ C, Ak]]),
        Bw=np.vstack([d.Bw, np.zeros((order, d.Bw.shape[1]))]),
        C1=np.hstack([d.C1 + d.D1 @ Dk @ C, d.D1 @ Ck]),
        U=np.hstack([Dk @ C, Ck]),
        C2=np.hstack([d.C2, np.zeros((d.C2.shape[0], order))]),
    )
