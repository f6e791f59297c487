"""Multi-objective load-dependent state feedback, Sect. 2.2 ((2.85)–(2.104)).

The body mass ms = 320 + λ, |λ| ≤ λ̄, enters A, B, C1, D1 affinely in 1/ms, so the plant
is the two-vertex polytope Σ αi (Ai, Bi, Bw, C1i, D1i, Cli, Dli) with the weights α of
(2.106) (vertex 1: ms1 = 320 − λ̄, vertex 2: ms2 = 320 + λ̄), each vertex built by
``vary(ms=msi)``. The tire row's limit (ms + mu)g/kt is taken at each vertex's own mass;
it is not affine in 1/ms, so between the vertices the LMIs bound the tire deflection
against a limit slightly below the true one — the check on a grid of loads uses the true
one. The road velocity w = żr is white noise: Bw is multiplied by ``disturbance_scale``
= 2π·n0·√(G0·V), i.e. a two-sided spectral density 4π²G0n0²V, twice the power of the ISO
road of (1.12) whose one-sided PSD is 4π²G0n0²V (the scaling that reproduces Table 2.3
and the printed P̄i; simulated RMS values on that road are 1/√2 of the norms).

With P̄(α) = Σ αi P̄i, K̄(α) = Σ αi K̄i, S(α) = Σ αi Si (2.85), the conditions for one ms:

    Tr S < γ1²                                                       trace_S   (2.69)
    [[sym(A P̄ + B K̄), Bw], [*, −I]] < 0                             gramian   (2.78)
    [[−S, C1 P̄ + D1 K̄], [*, −P̄]] < 0                                h2        (2.79)
    [[−γl² I, Cl P̄ + Dl K̄], [*, −P̄]] < 0, γl = 1                   peak_*    (2.80)
    sym((A − μI) P̄ + B K̄) < 0                                        strip_right (2.82)
    −sym((A − υI) P̄ + B K̄) < 0                                       strip_left  (2.83)
    or [[−P̄, (A − ηI) P̄ + B K̄], [*, −ρ² P̄]] < 0                     disk      (2.81)

with l over the rows of DesignData.C2 (stroke/zmax, tire deflection/static deflection;
Dl = 0) and u/umax (Cl = 0, Dl = 1/umax). They give P̄ > W (the Gramian), so
‖T1‖2² ≤ Tr S < γ1², ‖Tl‖G² ≤ Cl P̄ Clᵀ < 1, and the poles of A + B K(ms) in the region
for K(ms) = K̄(α) P̄(α)⁻¹ (2.104). Each block X(α) is the quadratic form
Σi Σj αi αj Xij of (2.87): Xij takes the bilinear products as (vertex j's data) × (P̄i,
K̄i) and homogenises the terms linear in α with Σ αj = 1 (P̄ → (P̄i + P̄j)/2,
S → (Si + Sj)/2, constants as they are), so X12 + X21 is the cross term of (2.88)
(sym(A2 P̄1 + B2 K̄1 + A1 P̄2 + B1 K̄2), Bw1 + Bw2, −2I, −S1 − S2, −P̄1 − P̄2, …). Our
reading of the relaxation (2.88)–(2.102): per block family, slacks X̃11, X̃22
(symmetric) and X̃12 (general) of the block's size with

    Xii − X̃ii < 0, i = 1, 2                        (2.88), (2.90), (2.92), (2.95), (2.97), (2.100)
    X12 + X21 − X̃12 − X̃12ᵀ ≤ 0                     the second line of each
    [[X̃11, X̃12], [X̃12ᵀ, X̃22]] < 0                 (2.89), (2.91), (2.94), (2.96), (2.99), (2.102)

so that X(α) = Σ αi² Xii + α1α2 (X12 + X21) < (α ⊗ I)ᵀ X̃ (α ⊗ I) < 0 on the whole
simplex. "≤ 0" is posed strictly like every block (the centring of LmiProgram makes all
margins negative anyway). The printed (2.98) has υ where μ belongs and (2.100) a flipped
sign on K̄ᵀBᵀ: read as the slips they are. Tr S < γ1² and P̄ > 0 are affine in α, so
vertex conditions. γ1² is minimised in coordinates scaled as problem_data.py scales the
nominal plant (the same Tx, su at both vertices, so P̄(α) stays affine); every block is
then rebuilt in the original coordinates (slacks by the congruence of their layout) for
the margins, and the closed loop with K(ms) is checked on a grid of loads.

A given controller (the book's P̄i, K̄i): the same LMIs are linear in (S, X̃, γ1²); their
minimum is the γ1 the given matrices certify, if any.

:class:`PolytopicH2Spec` is what this design shares with the constant-gain design of
Chen, Sun and Guo (constant_gain_h2.py): the vertices, the blocks Xij, the solve and the
checks; the subclasses differ in their variables and in how the blocks are imposed.
"""

from __future__ import annotations

from typing import Annotated, ClassVar, Literal, Union

import numpy as np
from pydantic import Field, field_validator, model_validator
from scipy.linalg import block_diag

from suspctl.section import Positive, Section
from suspctl.limits import Limits
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.load_dependent import LoadDependentGain
from suspctl.artifacts.design import Bound, Design, LmiRecord, Status
from suspctl.errors import ExperimentError, SynthesisFailed
from suspctl.evaluation.generalized_h2 import generalized_h2_norm, gramian, h2_norm
from suspctl.synthesis.lmi import lazy_cvxpy as cp
from suspctl.synthesis.lmi.design import LmiDesignSpec, lmi_margins
from suspctl.synthesis.lmi.problem_data import DesignData, design_data, in_coordinates
from suspctl.synthesis.lmi.program import LmiProgram, Outcome
from suspctl.vehicles.plant_family import PlantFamily
from suspctl.vehicles.signals import Kind

PEAK_KINDS = (Kind.STROKE, Kind.TIRE_DEFLECTION, Kind.TIRE_LOAD, Kind.FORCE)
"""The signals whose generalised-H2 norm relative to their limit is constrained (l = 2…4)."""


class StripRegion(Section):
    """℘(υ, μ): υ < Re(s) < μ (the book's example: ℘(−38, −2))."""

    kind: Literal["strip"] = "strip"
    left: float = -38.0
    """υ (1/s)."""
    right: float = -2.0
    """μ (1/s)."""

    @model_validator(mode="after")
    def _ordered(self):
        if self.left >= self.right:
            raise ValueError("left must be below right")
        return self

    def blocks(self, AP, Pm, bmat) -> dict:
        """(2.82)–(2.83) with A P̄ + B K̄ = AP and the homogenised P̄ = Pm."""
        return {"strip_right": (AP + AP.T - 2 * self.right * Pm, ("x",)),
                "strip_left": (-(AP + AP.T) + 2 * self.left * Pm, ("x",))}

    def contains(self, poles: np.ndarray) -> bool:
        return bool(np.all((poles.real > self.left) & (poles.real < self.right)))


class DiskRegion(Section):
    """The disk |s − η| < ρ of (2.81)."""

    kind: Literal["disk"]
    center: float
    """η (1/s)."""
    radius: Positive
    """ρ (1/s)."""

    def blocks(self, AP, Pm, bmat) -> dict:
        M = AP - self.center * Pm
        return {"disk": (bmat([[-Pm, M], [M.T, -self.radius**2 * Pm]]), ("x", "x"))}

    def contains(self, poles: np.ndarray) -> bool:
        return bool(np.all(np.abs(poles - self.center) < self.radius))


PoleRegion = Annotated[Union[StripRegion, DiskRegion], Field(discriminator="kind")]


def pair_blocks(v: DesignData, P, K, Pm, Sm, region, bmat) -> dict:
    """Xij of every block family, (2.87): v is vertex j's data, (P, K) = (P̄i, K̄i),
    Pm = (P̄i + P̄j)/2, Sm = (Si + Sj)/2 (z1 scalar). Each entry is (matrix, row layout),
    the layout ('x': a state block, an int: that many unscaled rows) giving the
    congruence to the original coordinates."""
    m = v.Bw.shape[1]
    AP = v.A @ P + v.B @ K
    Z1 = v.C1 @ P + v.D1 @ K
    out = {"gramian": (bmat([[AP + AP.T, v.Bw], [v.Bw.T, -np.eye(m)]]), ("x", m)),
           "h2": (bmat([[-Sm, Z1], [Z1.T, -Pm]]), (1, "x"))}
    peaks = [(f"z2_{k + 1}", row[None, :] @ P) for k, row in enumerate(v.C2)]
    peaks.append(("u", K / v.umax))
    for name, Z in peaks:
        out[f"peak_{name}"] = (bmat([[-np.eye(1), Z], [Z.T, -Pm]]), (1, "x"))
    out.update(region.blocks(AP, Pm, bmat))
    return out


def congruence(layout: tuple, Tx: np.ndarray) -> np.ndarray:
    """T with (original block) = T (scaled block) Tᵀ for a block of this row layout."""
    return block_diag(*[Tx if kind == "x" else np.eye(kind) for kind in layout])


class PolytopicH2Spec(LmiDesignSpec):
    """The shared part of the Sect. 2.2 designs (no ``type``: not an entry of its own)."""

    parameter_dependent: ClassVar[bool]
    """True: P̄i, K̄i, Si per vertex; False: one P̄, K̄, S for the whole polytope."""

    load_range: Positive
    """λ̄ (kg): ms ranges over the vehicle's ms ± λ̄ (the book: ms = 320 + λ kg)."""
    road_roughness: Positive
    """G0 = Gq(n0) (m³) of the white road velocity the design assumes (Sect. 2.2: 512e−6)."""
    reference_frequency: Positive = 0.1
    """n0 (1/m), the reference spatial frequency of ISO 8608."""
    speed: Positive
    """V (m/s) of that road (Sect. 2.2: 30 m/s)."""
    pole_region: PoleRegion
    """Where the closed-loop poles must lie (Sect. 2.2: the strip ℘(−38, −2))."""
    check_points: int = Field(default=9, ge=2)
    """Loads λ on [−λ̄, λ̄] at which the closed loop is checked a posteriori."""

    @property
    def disturbance_scale(self) -> float:
        """2π·n0·√(G0·V): w = żr as white noise of two-sided density 4π²G0n0²V (module doc)."""
        return float(2 * np.pi * self.reference_frequency
                     * np.sqrt(self.road_roughness * self.speed))

    def vertex_ms(self, ms: float) -> tuple[float, float]:
        """The vertices ms ∓ λ̄ about the vehicle's body mass ms."""
        if self.load_range >= ms:
            raise ExperimentError(f"load_range must be below the vehicle's ms = {ms:g} kg",
                                  key="load_range")
        return (ms - self.load_range, ms + self.load_range)

    # -- what a subclass changes ------------------------------------------------------------
    def imposed(self, vertices: list[DesignData], P, K, S, slack, bmat) -> dict:
        """The block families imposed over the polytope (each must be < 0)."""
        raise NotImplementedError

    def variables(self, d: DesignData) -> tuple[list, list, list]:
        """P̄, K̄ and S per vertex in scaled coordinates (one set if not parameter dependent)."""
        n, m = d.A.shape[0], d.B.shape[1]
        count = 2 if self.parameter_dependent else 1
        return ([cp.Variable((n, n), symmetric=True) for _ in range(count)],
                [cp.Variable((m, n)) for _ in range(count)],
                [cp.Variable((1, 1), symmetric=True) for _ in range(count)])

    @property
    def is_given(self) -> bool:
        """P̄i, K̄i given: the LMIs certify them instead of designing them."""
        return False

    def precheck(self) -> Outcome | None:
        """An outcome that makes the solve pointless, or None."""
        return None

    # -- shared ----------------------------------------------------------------------------
    def lmis(self, vertices, P, K, S, g, slack, bmat) -> dict:
        out = {}
        for i in range(len(P)):
            out[f"P{i + 1}_positive"] = -P[i]
            out[f"trace_S{i + 1}"] = S[i] - g * np.eye(1)
        out.update(self.imposed(vertices, P, K, S, slack, bmat))
        return out

    def vertices(self, plants: PlantFamily, vertex_ms, Tx: np.ndarray,
                 su: float) -> list[DesignData]:
        """Each vertex's data in the coordinates (Tx, su)."""
        return [in_coordinates(design_data(plants.vary(ms=m), plants.limits, scale=False), Tx,
                               su, self.disturbance_scale) for m in vertex_ms]

    def design(self, plants: PlantFamily, limits: Limits, **_) -> Design:
        plant = plants.nominal
        if not hasattr(plants.vehicle, "ms"):
            raise ExperimentError("the load-dependent designs are written for the quarter car",
                                  key="type")
        ms = plants.vehicle.ms
        vertex_ms = self.vertex_ms(ms)
        d = design_data(plant, limits, self.scale)
        if d.C1.shape[0] != 1:
            raise SynthesisFailed("the H2 objective (2.69) is posed for a scalar z1")
        P, K, S = self.variables(d)
        g = cp.Variable(nonneg=True)
        slacks: dict[str, tuple] = {}

        def new_slack(name, layout, size):
            slacks[name] = (cp.Variable((size, size), symmetric=True),
                            cp.Variable((size, size), symmetric=True), cp.Variable((size, size)))
            return slacks[name]

        outcome = self.precheck()
        if outcome is None:
            prog = LmiProgram()
            scaled = self.vertices(plants, vertex_ms, d.Tx, d.su)
            for name, M in self.lmis(scaled, P, K, S, g, new_slack, cp.bmat).items():
                prog.negative(name, M)
            outcome = prog.solve(g, self.solver_name)
        bound = Bound("h2", w_scale=self.disturbance_scale)
        solved = outcome.status == "optimal"
        if not solved and not self.is_given:
            return Design(self.type, Status(outcome.status), bound=bound,
                          lmi=LmiRecord(outcome.solver, outcome.solve_time, outcome.message,
                                        outcome.margins))
        Pv = [d.Tx @ _value(Pi) @ d.Tx.T for Pi in P]
        Kv = [d.su * _value(Ki) @ d.Tx.T for Ki in K]
        raw = self.vertices(plants, vertex_ms, np.eye(d.A.shape[0]), 1.0)
        gamma = float(np.sqrt(g.value)) if solved else None
        margins = None
        if solved:
            def original_slack(name, layout, size):
                T = congruence(layout, d.Tx)
                return tuple(T @ _value(X) @ T.T for X in slacks[name])

            blocks = self.lmis(raw, Pv, Kv, [_value(Si) for Si in S], gamma**2,
                               original_slack, np.block)
            margins = lmi_margins(blocks)
        law = LoadDependentGain((Pv[0], Pv[-1]), (Kv[0], Kv[-1]), vertex_ms)
        lmi = LmiRecord(outcome.solver, outcome.solve_time, outcome.message, outcome.margins,
                        margins=margins,
                        holds=None if margins is None else bool(all(v < 0 for v in
                                                                    margins.values())),
                        checks={"vertex_margins": self.vertex_lmi_margins(raw, law),
                                "over_load_range": self.check(law, plants, ms, gamma)})
        status = (Status.OPTIMAL if solved and not self.is_given
                  else Status.CERTIFIED if solved else Status.GIVEN)
        return Design(self.type, status, gamma=gamma, bound=bound, law=law.law(),
                      gain=law.gain(ms), lmi=lmi)

    def vertex_lmi_margins(self, raw: list[DesignData], law: LoadDependentGain) -> dict:
        """The unrelaxed blocks Xii at each vertex with its own P̄i, K̄i (original
        coordinates): necessary conditions, so a given design that fails the LMIs shows
        where. The h2 block (2.79) is left out: it holds for a large enough Si when P̄i > 0."""
        out = {}
        for i, (v, P, K) in enumerate(zip(raw, law.P_bar, law.K_bar)):
            blocks = pair_blocks(v, P, K, P, np.zeros((1, 1)), self.pole_region, np.block)
            out.update({f"{name}_{i + 1}": M for name, (M, _) in blocks.items() if name != "h2"})
        return lmi_margins(out)

    def check(self, law: LoadDependentGain, plants: PlantFamily, ms: float,
              gamma: float | None) -> dict:
        """The closed loop with K(ms) at each load of a grid over [−λ̄, λ̄], independently
        of the LMIs: ‖T1‖2 (≤ γ1 guaranteed), ‖Tl‖G / limit (≤ 1), the poles (in the region).

        Per load (lists in the order of ``load``, kg): ``gain``, the gain K(ms) of (2.104)
        the loop runs (m × n, like the artifact's ``gain``; constant for the constant-gain
        design), and ``poles_real``, ``poles_imag`` (1/s), all poles of A + B K(ms) in
        numpy's sort_complex order, so that the lists do not depend on the eigensolver's."""
        loads = np.linspace(-self.load_range, self.load_range, self.check_points)
        out = {"load": loads, "h2": [], "peak_ratio": {}, "max_real_part": [],
               "min_real_part": [], "in_region": [], "gain": [], "poles_real": [],
               "poles_imag": []}
        for lam in loads:
            plant = plants.vary(ms=ms + lam)
            controller = law.at(ms + lam)
            cl = close_loop(plant, controller)
            poles = np.sort_complex(cl.poles())
            out["gain"].append(controller.Dc)
            out["poles_real"].append(poles.real)
            out["poles_imag"].append(poles.imag)
            out["max_real_part"].append(float(np.max(poles.real)))
            out["min_real_part"].append(float(np.min(poles.real)))
            out["in_region"].append(self.pole_region.contains(poles))
            W = gramian(cl, self.disturbance_scale) if np.max(poles.real) < 0 else None
            out["h2"].append(np.inf if W is None else h2_norm(cl, plant.performance, W))
            for o in plant.outputs:
                if o.signal.kind in PEAK_KINDS and o.signal.limit is not None:
                    out["peak_ratio"].setdefault(o.signal.name, []).append(
                        np.inf if W is None
                        else generalized_h2_norm(cl, o.signal.name, W) / o.signal.limit)
        out["h2_max"] = float(np.max(out["h2"]))
        out["peak_ratio_max"] = {k: float(np.max(v)) for k, v in out["peak_ratio"].items()}
        out["all_in_region"] = bool(all(out["in_region"]))
        out["h2_within_gamma"] = None if gamma is None else bool(
            out["h2_max"] <= gamma * (1 + 1e-6))
        out["peaks_within_limits"] = bool(all(v <= 1 + 1e-6
                                              for v in out["peak_ratio_max"].values()))
        return out


def _value(X) -> np.ndarray:
    """A solved cvxpy expression's value, or a constant, as a 2-D array."""
    return np.atleast_2d(np.asarray(X.value if isinstance(X, cp.Expression) else X,
                                    dtype=float))


class GivenMatrices(Section):
    """P̄1, P̄2, K̄1, K̄2 as published (vertex 1: ms − λ̄)."""

    P_bar: list[list[list[float]]] = Field(min_length=2, max_length=2)
    K_bar: list[list[float]] = Field(min_length=2, max_length=2)

    @field_validator("P_bar")
    @classmethod
    def _symmetric(cls, v):
        for i, P in enumerate(v):
            A = np.asarray(P, dtype=float)
            if A.ndim != 2 or A.shape[0] != A.shape[1] or not np.allclose(A, A.T):
                raise ValueError(f"P_bar[{i}] must be a symmetric square matrix")
        return v


class LoadDependentH2Spec(PolytopicH2Spec):
    type: Literal["load_dependent_h2"]
    label: str = "Load-dependent"
    parameter_dependent: ClassVar[bool] = True
    given: GivenMatrices | None = None
    """Evaluate these P̄i, K̄i (e.g. the book's for λ̄ = 64) instead of designing."""

    def imposed(self, vertices, P, K, S, slack, bmat) -> dict:
        """The relaxation (2.88)–(2.102) of every family (module docstring)."""
        X = {(i, j): pair_blocks(vertices[j], P[i], K[i], (P[i] + P[j]) / 2,
                                 (S[i] + S[j]) / 2, self.pole_region, bmat)
             for i in range(2) for j in range(2)}
        out = {}
        for name, (M11, layout) in X[0, 0].items():
            T11, T22, T12 = slack(name, layout, M11.shape[0])
            out[f"{name}_11"] = M11 - T11
            out[f"{name}_22"] = X[1, 1][name][0] - T22
            out[f"{name}_12"] = X[0, 1][name][0] + X[1, 0][name][0] - T12 - T12.T
            out[f"{name}_slack"] = bmat([[T11, T12], [T12.T, T22]])
        return out

    @property
    def is_given(self) -> bool:
        return self.given is not None

    def _given(self) -> tuple[list, list]:
        return ([np.asarray(P, dtype=float) for P in self.given.P_bar],
                [np.atleast_2d(np.asarray(K, dtype=float)) for K in self.given.K_bar])

    def variables(self, d: DesignData) -> tuple[list, list, list]:
        """The given P̄i, K̄i (scaled: P̃ = Tx⁻¹ P̄ Tx⁻ᵀ, K̃ = K̄ Tx⁻ᵀ / su) are constants."""
        P, K, S = super().variables(d)
        if self.given is None:
            return P, K, S
        Pg, Kg = self._given()
        if any(Pi.shape != P[0].shape for Pi in Pg) or any(Ki.shape != K[0].shape for Ki in Kg):
            raise ExperimentError(f"P̄i must be {P[0].shape}, K̄i {K[0].shape}", key="given")
        Ti = np.linalg.inv(d.Tx)
        return ([cp.Constant(Ti @ Pi @ Ti.T) for Pi in Pg],
                [cp.Constant(Ki @ Ti.T / d.su) for Ki in Kg], S)

    def precheck(self) -> Outcome | None:
        """A given P̄i that is not positive definite certifies nothing (no LMI solve)."""
        if self.given is None:
            return None
        lowest = [float(np.linalg.eigvalsh(Pi)[0]) for Pi in self._given()[0]]
        bad = [f"P̄{i + 1} (λmin = {v:.3g})" for i, v in enumerate(lowest) if v <= 0]
        if not bad:
            return None
        return Outcome("infeasible", None, self.solver_name, 0.0,
                       f"{', '.join(bad)} not positive definite: no Lyapunov certificate")
