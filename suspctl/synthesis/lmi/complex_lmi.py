"""A complex Hermitian matrix inequality in real variables, Remark 3.6.

For H = S1 + j·S2 Hermitian (S1 symmetric, S2 skew-symmetric) and x = u + j·v,
x*Hx = [u; v]ᵀ [[S1, −S2], [S2, S1]] [u; v], so H < 0 ⟺ [[S1, −S2], [S2, S1]] < 0: the
real form has every eigenvalue of H twice, so its λmax is the margin of H itself. (The
book prints the equivalent [[S1, S2], [−S2, S1]], the same matrix for a skew S2.)
"""

from __future__ import annotations

import numpy as np

from suspctl.synthesis.lmi import lazy_cvxpy as cp


def real_form(H):
    """[[Re H, −Im H], [Im H, Re H]] of a cvxpy expression or a numpy array."""
    if isinstance(H, cp.Expression):
        re, im, bmat = cp.real(H), cp.imag(H), cp.bmat
    else:
        re, im, bmat = np.real(H), np.imag(H), np.block
    return bmat([[re, -im], [im, re]])
