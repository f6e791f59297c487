"""Chattering-free terminal sliding-mode control of Sect. 4.1 (Theorem 4.8, (4.11)–(4.32))
on the quarter-car bench, with sig(y)^α = sgn(y)·|y|^α.

The bench in the book's form (4.5): x1 = zs (body displacement), x2 = żs (body velocity),
x3 = zu, x4 = żu, and

    ẋ1 = x2,  ms0·ẋ2 = φ(x) + u + FΔ,  φ = −Fd − Fs,  FΔ = fΔ − (ms − ms0)·ẋ2,

so only the body loop (x1, x2) is controlled; (x3, x4) are the zero dynamics (4.35). The
sliding variable (4.11) is built from x1, x2 and ẋ2:

    s = ẋ2 + c2·sig(x2)^α2 + c1·sig(x1)^α1.                                         (4.11)

Because the switching term enters through a filter (4.20), u̇n is the control's rate and
the error system the law acts on is third order, (x1, x2, ẋ2) — hence the book's
"switching surface for third-order systems": s has relative degree one with respect to v.
On s = 0 the body obeys (4.13), ẍ1 = −c2·sig(ẋ1)^α2 − c1·sig(x1)^α1, homogeneous of degree
α2 − 1 < 0 with weights (2/(1 + α1), 1): finite-time stable (Proposition 4.6).

(4.12) asks α2 = α, α1 = α/(2 − α) with α ∈ (0, 1) (equivalently α2 = 2α1/(1 + α1),
(4.16)). The book's α2 = 9/16 gives α/(2 − α) = (9/16)/(23/16) = 9/23 = α1 exactly: the
printed pair satisfies (4.12). c1 = 6, c2 = 5 make p² + 5p + 6 = (p + 2)(p + 3) Hurwitz.
(The book's aside "sig(y)^α = |y|^α for α = p1/p2 with odd p1, p2" is wrong: for odd p1,
p2 it is the real root y^(p1/p2) that equals sig(y)^α; |y|^α is even. 9/16 is not such a
ratio anyway.)

The control (4.18)–(4.21):

    u = ms0·(ueq + un),                                                              (4.18)
    ueq = −φ(x)/ms0 − c2·sig(x2)^α2 − c1·sig(x1)^α1,                                 (4.19)
    u̇n + Tf·un = v,  un(0) = 0,                                                     (4.20)
    v = −η·sgn(s),                                                                   (4.21)

with the book's remark that kd + kT + η "can be treated as one parameter η" (so η here is
the whole switching gain; Theorem 4.8 needs it to exceed kd + kT with kT ≥ Tf·ld (4.22)).
Then ms0·s = FΔ + ms0·un (4.24).

Decisions:
- **Tf is the filter's bandwidth (1/s), not a time constant.** (4.20) reads u̇n + Tf·un = v
  and (4.30) un/v = 1/(p + Tf), "the bandwidth of the low pass filter is equal to the
  parameter Tf"; the book's Tf = 0.1 is therefore a pole at 0.1 rad/s (DC gain 1/Tf = 10 s)
  — nearly the pure integrator (4.31) — not a 0.1 s time constant.
- **sgn(s) from h of (4.32).** s holds ẋ2, which the bench does not measure; the book
  integrates it, h(t) = x2 + ∫(c2·sig(x2)^α2 + c1·sig(x1)^α1)dt, and takes
  sgn(s) = sgn(h(t) − h(t − τ0)) with τ0 the sample time. A pure delay is no ODE state, so
  the difference over the window τ0 becomes a first-order lag of the same time scale:
  p follows h by ṗ = (h − p)/τ0 and ŝ = (h − p)/τ0 = s/(τ0·p + 1) — an exponentially
  weighted average of s over ~τ0 instead of the book's flat average over τ0; its sign is
  the estimate. With m = q − p (q the integral in h) one state suffices:

      ṁ = c2·sig(x2)^α2 + c1·sig(x1)^α1 − ŝ,   ŝ = (x2 + m)/τ0.

  m(0) = 0 is the lag at rest, exact for the bench's zero initial state; a start with
  x2(0) ≠ 0 gives a spurious ŝ(0) = x2(0)/τ0 that dies out within a few τ0. RK4 integrates
  the lag stably only for steps below 2.78·τ0.
- **The law's model.** φ uses the spring and damper coefficients (ks1, kn1, be, bc) of the
  ``model`` the law is given, and ms0 its own nominal mass; the simulated plant may be
  another instance (a mismatch run). With exact coefficients and no external force the
  body obeys ẍ1 = (ms0/ms)·(un − c2·sig(x2)^α2 − c1·sig(x1)^α1) whatever ms0 and the road
  are: starting at rest it never moves, so a mismatch run must perturb the coefficients or
  add a force fΔ (a wrong ms0 alone changes nothing).

Controller state ξ = [un, m].
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from suspctl.controllers.law import RuntimeLaw
from suspctl.controllers.nonlinear.bench import bench_suspension, law_model, model_parameters
from suspctl.kernels import Kernel, compiled, jitable, vector
from suspctl.vehicles.quarter_car_nonlinear import QuarterCarNonlinear

# The kernels' parameters: [ms0, c1, c2, α1, α2, Tf, η, τ0, the model (bench.py)].
_MODEL = 8


@jitable
def sig(y, alpha):
    """sig(y)^α = sgn(y)·|y|^α (Sect. 4.1.2), elementwise."""
    return np.sign(y) * np.abs(y) ** alpha


@jitable
def _reaching(p, x):
    """c2·sig(x2)^α2 + c1·sig(x1)^α1, the part of (4.11) besides ẋ2, at a state x (4,) or
    along a trajectory (4, N)."""
    return p[2] * sig(x[1], p[4]) + p[1] * sig(x[0], p[3])


@jitable
def _sliding_estimate(p, x, xi):
    """ŝ = (x2 + m)/τ0 of (4.32) at a state or along a trajectory."""
    return (x[1] + xi[1]) / p[7]


def _output(p, t, xi, x, measured):
    """u = −φ − ms0·(c2·sig(x2)^α2 + c1·sig(x1)^α1) + ms0·un, (4.18)–(4.19)."""
    return np.array([-bench_suspension(p[_MODEL:], x) + p[0] * (xi[0] - _reaching(p, x))])


def _derivative(p, t, xi, x, commanded, applied):
    """[u̇n, ṁ]: u̇n = −Tf·un − η·sgn(ŝ) (4.20)–(4.21), ṁ = reaching − ŝ."""
    s_hat = _sliding_estimate(p, x, xi)
    return np.array([-p[5] * xi[0] - p[6] * np.sign(s_hat), _reaching(p, x) - s_hat])


@dataclass(frozen=True)
class TerminalSlidingMode(RuntimeLaw):
    kind = "terminal_sliding_mode"
    shown_as = "law"

    model: QuarterCarNonlinear
    """The law's model of the suspension force: only ks1, kn1, be, bc are used."""
    ms0: float
    """Nominal sprung mass (kg)."""
    c1: float
    """Gain of sig(x1)^α1 (m^(1−α1)/s²)."""
    c2: float
    """Gain of sig(x2)^α2 (m^(1−α2)·s^(α2−2))."""
    alpha1: float
    alpha2: float
    Tf: float
    """Bandwidth of the switching filter (4.20) (1/s)."""
    eta: float
    """Switching gain kd + kT + η of (4.21), lumped as the book does (m/s³)."""
    tau0: float
    """Window of the sign estimate (4.32), the book's sample time (s)."""

    n_states = 2

    @classmethod
    def from_parameters(cls, parameters: dict, vehicle) -> "TerminalSlidingMode":
        p = parameters
        return cls(law_model(vehicle, p["model_params"]), p["ms0"], p["c1"], p["c2"],
                   p["alpha1"], p["alpha2"], p["Tf"], p["eta"], p["tau0"])

    def traces(self, t, xi, x, signals) -> dict:
        """The sliding variable s of (4.11) (from the run's z̈s) and the law's estimate ŝ."""
        return {"s": ("sliding variable s (m/s²)",
                      self.sliding_variable(x, signals["body_acc"])),
                "s_estimate": ("its estimate ŝ of (4.32) (m/s²)",
                               self.sliding_estimate(x, xi))}

    def initial_state(self) -> np.ndarray:
        """un(0) = 0 (4.20); the sign estimate's lag at rest, m(0) = 0."""
        return np.zeros(2)

    @cached_property
    def _parameters(self) -> np.ndarray:
        return np.concatenate([[self.ms0, self.c1, self.c2, self.alpha1, self.alpha2, self.Tf,
                                self.eta, self.tau0], model_parameters(self.model)]).astype(float)

    def kernel(self) -> Kernel:
        return Kernel({"output": _output, "derivative": _derivative}, self._parameters)

    def reaching(self, x: np.ndarray) -> np.ndarray:
        """c2·sig(x2)^α2 + c1·sig(x1)^α1, the part of (4.11) besides ẋ2; x (4,) or (4, N)."""
        return _reaching(self._parameters, np.asarray(x, dtype=float))

    def sliding_variable(self, x: np.ndarray, x2_dot: np.ndarray) -> np.ndarray:
        """s of (4.11) from the state and the body acceleration ẋ2 (e.g. the run's z̈s);
        x (4,) or (4, N)."""
        return np.asarray(x2_dot, dtype=float) + self.reaching(x)

    def sliding_estimate(self, x: np.ndarray, xi: np.ndarray) -> np.ndarray:
        """ŝ = (h − p)/τ0 = s/(τ0·p + 1), the law's view of s through (4.32); x (4,) or
        (4, N) with xi (2,) or (2, N)."""
        return _sliding_estimate(self._parameters, np.asarray(x, dtype=float),
                                 np.asarray(xi, dtype=float))

    def output(self, t: float, xi: np.ndarray, x: np.ndarray) -> np.ndarray:
        return compiled(_output)(self._parameters, float(t), vector(xi), vector(x), np.zeros(0))

    def derivative(self, t: float, xi: np.ndarray, x: np.ndarray, commanded: np.ndarray,
                   applied: np.ndarray) -> np.ndarray:
        return compiled(_derivative)(self._parameters, float(t), vector(xi), vector(x),
                                     vector(commanded), vector(applied))
