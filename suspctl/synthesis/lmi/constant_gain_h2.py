"""The constant-gain multi-objective design Sect. 2.2 compares with (Chen, Sun and Guo,
2003; Table 2.3, second row): one P̄, K̄ and S for the whole load range, so u = K x with
K = K̄ P̄⁻¹ and the quadratic Lyapunov function xᵀP̄⁻¹x common to every ms.

With the variables constant, each block of (2.69), (2.78)–(2.83) is affine in α, so it
holds on the polytope iff it holds at the two vertices: the blocks Xii of
load_dependent.py with P̄i = P̄, K̄i = K̄, Si = S, imposed at ms1 and ms2 (no relaxation
needed). The same objective (min γ1 = ‖T1‖2 bound), constraints (‖Tl‖G < 1) and pole
region as the load-dependent design, so the two rows of Table 2.3 compare the Lyapunov
functions alone. At λ̄ = 144 the book finds it infeasible; that is a result
(allow_infeasible). The a-posteriori check on the grid of loads is the load-dependent
design's (``lmi.over_load_range``: norms, poles and the gain at each load, here the same
K at every load).
"""

from __future__ import annotations

from typing import ClassVar, Literal

from suspctl.synthesis.lmi.load_dependent import PolytopicH2Spec, pair_blocks


class ConstantGainH2Spec(PolytopicH2Spec):
    type: Literal["constant_gain_h2"]
    label: str = "Constant gain (Chen et al.)"
    parameter_dependent: ClassVar[bool] = False

    def imposed(self, vertices, P, K, S, slack, bmat) -> dict:
        """Every family at each vertex with the common P̄, K̄, S."""
        (P,), (K,), (S,) = P, K, S
        return {f"{name}_{i + 1}": M
                for i, v in enumerate(vertices)
                for name, (M, _) in pair_blocks(v, P, K, P, S, self.pole_region, bmat).items()}
