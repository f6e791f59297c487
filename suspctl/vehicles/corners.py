"""A rigid body on suspension corners: the equations the nonlinear quarter car (4.1)–(4.5),
the half car (1.6), (4.43)–(4.49) and the full car (1.7), (7.29) share.

A corner joins a point of the body to a wheel: a stiffening spring Fs = k·Δy + kn·Δy³ and a
piece-wise linear damper Fd = be·Δẏ (Δẏ > 0, extension) or bc·Δẏ (Δẏ ≤ 0, compression),
(4.2)–(4.3), (4.44)–(4.45), in parallel with an actuator u; the wheel stands on a tire
Ft + Fb = kt (zw − zr) + bt (żw − żr), (4.4), (4.46)–(4.47). With the generalised coordinates
q = [body axes (heave, pitch, roll); wheels], their masses m, the corner arms T (Δy = T q)
and the selector P of the wheel coordinates,

    diag(m) q̈ = −Tᵀ (Fs + Fd − u) − Pᵀ (Ft + Fb) + f(t),                      (★)

where f are external forces (the lumped disturbance fΔ of (4.1), the friction Fl, Fφ of
(1.6)). (★) is (4.1) for T = [1, −1], (4.43) for T = [[1, a, −1, 0], [1, −b, 0, −1]] and
(1.7) for T = [L, −I4] of (7.29). A model may bend the deflections (the half car's
Δy = zc + a·sin φ − z1, (4.48)) while its forces keep acting through T.

Coordinates are measured from the static equilibrium, so gravity is absent from (★); the
equilibrium offset the cubic spring term would add is neglected, as the book does.

(★) is written once, at one state (:func:`_state`), and always runs compiled (see
:mod:`suspctl.kernels`): in the RK4 engine's loop as the ``rhs`` kernel, called from
Python for :meth:`CornerModel.rhs`, and along a whole trajectory for the signals.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Callable, ClassVar

import numpy as np

from suspctl.kernels import Kernel, compiled, jitable, vector
from suspctl.section import Positive, Section
from suspctl.limits import Limits
from suspctl.roads.profile import RoadProfile
from suspctl.vehicles.linear_plant import LinearPlant, OutputMap
from suspctl.vehicles.signals import Kind, Signal

ExternalForce = Callable[[np.ndarray], np.ndarray]
"""A force (N) or moment (N·m) as a function of time t (s), vectorised over t."""


@jitable
def cubic_spring(k, kn, dy):
    """Fs = k·Δy + kn·Δy³, (4.2) and (4.44)."""
    return k * dy + kn * dy**3


@jitable
def piecewise_damper(be, bc, v):
    """Fd = be·Δẏ if Δẏ > 0 (extension) else bc·Δẏ (compression), (4.3) and (4.45); the
    coefficient picked by arithmetic on the comparisons (exact: one term is a product with
    0), so scalars in a kernel stay scalars."""
    return (be * (v > 0) + bc * (v <= 0)) * v


def equivalent_damping(be, bc):
    """(be + bc)/2: the linear coefficient of the piece-wise damper in the linearisations.

    Fd = ((be + bc)/2)·Δẏ + ((be − bc)/2)·|Δẏ|, and |Δẏ| of a sinusoidal Δẏ holds only a mean
    and even harmonics, so (be + bc)/2 is the damper's describing-function gain at every
    amplitude and frequency. It is also the central-difference slope of Fd at Δẏ = 0.
    """
    return 0.5 * (np.asarray(be, dtype=float) + np.asarray(bc, dtype=float))


class SineForce(Section):
    """F(t) = amplitude·sin(2π·frequency·t) for t ≤ until (then 0): the friction
    Fl = Fφ = 50·sin(6πt) of Sect. 6.3, or Fl = sin t for 0 ≤ t ≤ 1 of Sect. 5.2
    (frequency 1/(2π) Hz, until 1)."""

    amplitude: float
    """N (heave, quarter car) or N·m (pitch)."""
    frequency: Positive
    """Hz."""
    until: Positive | None = None
    """Time after which the force vanishes (s); None: never."""

    def __call__(self, t: np.ndarray) -> np.ndarray:
        return sine_force(self.amplitude, self.frequency, self.end, np.asarray(t, dtype=float))

    @property
    def end(self) -> float:
        """``until``, inf for never."""
        return np.inf if self.until is None else float(self.until)


@jitable
def sine_force(amplitude, frequency, until, t):
    """amplitude·sin(2π·frequency·t) for t ≤ until, else 0 (:class:`SineForce`), at times t
    (an array, or one time in a kernel)."""
    return amplitude * np.sin(2 * np.pi * frequency * t) * (t <= until)


AXES: dict[str, tuple[str, Kind, str]] = {
    "heave": ("body_acc", Kind.BODY_ACCELERATION, "m"),
    "pitch": ("pitch_acc", Kind.PITCH_ACCELERATION, "rad"),
    "roll": ("roll_acc", Kind.ROLL_ACCELERATION, "rad"),
}
"""Body axis → (name of its acceleration signal, that signal's kind, displacement unit)."""

CORNER_SIGNALS = ("stroke", "tire_load", "tire_deflection", "force", "stroke_velocity")
"""The signals of each corner, in the order :meth:`CornerModel.signal_meta` lists them."""


# -- (★) at one state, over the parameter array of CornerModel.kernel -------------------------
# p = [n_q, n_c, n_forces, positions, velocities, masses (n_q each), 1 for each angle (n_q),
#      T (n_c × n_q, row-major), wheels, k, kn, be, bc, kt, bt (n_c each),
#      (index in q, amplitude, frequency, until) per external force]

@jitable
def _offsets(p):
    """n_q, n_c and where positions, velocities, masses, angles, T, wheels and k start."""
    n_q, n_c = int(p[0]), int(p[1])
    arms = 3 + 4 * n_q
    return n_q, n_c, 3, 3 + n_q, 3 + 2 * n_q, 3 + 3 * n_q, arms, arms + n_c * n_q, \
        arms + n_c * n_q + n_c


STROKES = 1.0
"""What marks a stroke-velocity array (:mod:`.stroke_rates`) as (★)'s :func:`strokes`."""


@jitable
def strokes(p, x, dy, dyd):
    """Δy = T q̃ and Δẏ = T q̃̇ (q̃ = q with sin q for the angles, q̃̇ = cos q·q̇ there) of
    each corner into dy, dyd."""
    n_q, n_c, pos, vel, _, bent, arms, _, _ = _offsets(p)
    for c in range(n_c):
        a = 0.0
        b = 0.0
        for j in range(n_q):
            q, qd = x[int(p[pos + j])], x[int(p[vel + j])]
            if p[bent + j]:
                q, qd = np.sin(q), np.cos(q) * qd
            a += p[arms + c * n_q + j] * q
            b += p[arms + c * n_q + j] * qd
        dy[c], dyd[c] = a, b


@jitable
def suspension_force(p, c, dy, dyd):
    """Fs + Fd of corner c at its deflection dy and rate dyd."""
    n_c, k = int(p[1]), _offsets(p)[8]
    return (cubic_spring(p[k + c], p[k + n_c + c], dy)
            + piecewise_damper(p[k + 2 * n_c + c], p[k + 3 * n_c + c], dyd))


@jitable
def _state(p, x, u, zr, zr_dot, external, qdd, dy, dyd, tire):
    """(★) at the state x (n,) under forces u, road zr, żr and external forces f (n_q,):
    q̈ into qdd, Δy, Δẏ and the tire forces Ft + Fb of each corner into dy, dyd, tire."""
    n_q, n_c, pos, vel, masses, _, arms, wheels, k = _offsets(p)
    strokes(p, x, dy, dyd)
    for j in range(n_q):
        qdd[j] = 0.0
    for c in range(n_c):
        suspension = suspension_force(p, c, dy[c], dyd[c]) - u[c]
        for j in range(n_q):
            qdd[j] += p[arms + c * n_q + j] * suspension
        w = int(p[wheels + c])
        tire[c] = (p[k + 4 * n_c + c] * (x[int(p[pos + w])] - zr[c])
                   + p[k + 5 * n_c + c] * (x[int(p[vel + w])] - zr_dot[c]))
    for j in range(n_q):
        qdd[j] = -qdd[j] + external[j]
    for c in range(n_c):
        qdd[int(p[wheels + c])] -= tire[c]
    for j in range(n_q):
        qdd[j] /= p[masses + j]


@jitable
def _state_rhs(p, x, u, zr, zr_dot, external):
    """ẋ at the state x: [q̇; q̈] in the model's order."""
    n_q, n_c, pos, vel = int(p[0]), int(p[1]), 3, 3 + int(p[0])
    scratch = np.empty(n_q + 3 * n_c)
    qdd = scratch[:n_q]
    _state(p, x, u, zr, zr_dot, external, qdd, scratch[n_q:n_q + n_c],
           scratch[n_q + n_c:n_q + 2 * n_c], scratch[n_q + 2 * n_c:])
    xd = np.empty(x.size)
    for j in range(n_q):
        xd[int(p[pos + j])] = x[int(p[vel + j])]
        xd[int(p[vel + j])] = qdd[j]
    return xd


def _rhs(p, t, x, u, zr, zr_dot):
    """The ``rhs`` kernel: the external forces are the :class:`SineForce` s in p."""
    n_q, n_c, n_f = int(p[0]), int(p[1]), int(p[2])
    forces = _offsets(p)[8] + 6 * n_c
    external = np.zeros(n_q)
    for f in range(n_f):
        i = forces + 4 * f
        external[int(p[i])] += sine_force(p[i + 1], p[i + 2], p[i + 3], t)
    return _state_rhs(p, x, u, zr, zr_dot, external)


def _trajectory(p, x, u, zr, zr_dot, external):
    """(★) along a trajectory, samples as rows: x (N, n), u (N, n_c), zr, żr (N, n_wheels),
    f (N, n_q) → q̈ (N, n_q), Δy, Δẏ, Ft + Fb (N, n_c)."""
    N, n_q, n_c = x.shape[0], int(p[0]), int(p[1])
    qdd, dy, dyd, tire = np.empty((N, n_q)), np.empty((N, n_c)), np.empty((N, n_c)), \
        np.empty((N, n_c))
    for i in range(N):
        _state(p, x[i], u[i], zr[i], zr_dot[i], external[i], qdd[i], dy[i], dyd[i], tire[i])
    return qdd, dy, dyd, tire


def _all_strokes(p, x):
    """Δy, Δẏ along a trajectory x (N, n) → (N, n_c) each."""
    N, n_c = x.shape[0], int(p[1])
    dy, dyd = np.empty((N, n_c)), np.empty((N, n_c))
    for i in range(N):
        strokes(p, x[i], dy[i], dyd[i])
    return dy, dyd


@dataclass(frozen=True, eq=False)
class Corners:
    """The coefficients of (★): ``masses`` over q, ``arms`` T (n_corners, n_q), the index in q
    of each corner's wheel, and per corner the spring (k, kn), damper (be, bc) and tire
    (kt, bt) coefficients."""

    masses: np.ndarray
    arms: np.ndarray
    wheels: np.ndarray
    k: np.ndarray
    kn: np.ndarray
    be: np.ndarray
    bc: np.ndarray
    kt: np.ndarray
    bt: np.ndarray

    @property
    def selector(self) -> np.ndarray:
        """P: row c picks the coordinate of wheel c."""
        return np.eye(self.masses.size)[self.wheels]

    def linear_stiffness(self) -> np.ndarray:
        """K = Tᵀ diag(k) T + Pᵀ diag(kt) P (cubic terms dropped: their slope at Δy = 0 is 0)."""
        T, P = self.arms, self.selector
        return T.T @ np.diag(self.k) @ T + P.T @ np.diag(self.kt) @ P

    def linear_damping(self) -> np.ndarray:
        """C = Tᵀ diag((be + bc)/2) T + Pᵀ diag(bt) P."""
        T, P = self.arms, self.selector
        return T.T @ np.diag(equivalent_damping(self.be, self.bc)) @ T + P.T @ np.diag(self.bt) @ P


class CornerModel:
    """:class:`~suspctl.vehicles.nonlinear_model.VehicleModel` from (★).

    A model (a frozen dataclass) defines ``g``, ``axes`` ((axis, symbol, acceleration
    symbol) per body axis, heave first), ``coordinates`` (names of q), ``corner_names``,
    ``corner_labels`` ((stroke, stroke velocity, tire load, force) symbols per corner),
    ``actuator_names``, ``wheel_positions``, ``interleaved`` (state [q1, q̇1, q2, q̇2, …]
    as in (4.5), (4.49), else [q; q̇] as in (7.29)), ``road_velocity_input`` (whether the
    linear plant's disturbance holds żr besides zr), ``corners``, and where it has them
    ``external_forces`` and ``angles``.
    """

    g: float
    axes: tuple[tuple[str, str, str], ...]
    coordinates: tuple[str, ...]
    corner_names: tuple[str, ...]
    corner_labels: tuple[tuple[str, str, str, str], ...]
    actuator_names: tuple[str, ...]
    interleaved: bool
    road_velocity_input: bool
    corners: Corners

    angles: ClassVar[tuple[int, ...]] = ()
    """Coordinates of q that enter the deflections as sin q, their rates as cos q·q̇ (the half
    car's pitch, (4.48)); the forces still act through the constant arms T."""

    def external_forces(self) -> tuple[tuple[int, ExternalForce], ...]:
        """(index in q, force) of each external force f(t) of (★); none by default."""
        return ()

    @property
    def is_linear(self) -> bool:
        """True when (★) is its own linearisation — no cubic spring terms, equal extension
        and compression damping, unbent deflections, no external forces — so the exact
        engine simulates it without approximation (the full car of (7.29))."""
        c = self.corners
        return (not np.any(c.kn) and np.array_equal(c.be, c.bc) and not self.external_forces()
                and not self.angles)

    # -- layout ----------------------------------------------------------------------------
    @property
    def n_q(self) -> int:
        return len(self.coordinates)

    @cached_property
    def _positions(self) -> np.ndarray:
        n = self.n_q
        return 2 * np.arange(n) if self.interleaved else np.arange(n)

    @cached_property
    def _velocities(self) -> np.ndarray:
        return self._positions + (1 if self.interleaved else self.n_q)

    @property
    def state_names(self) -> tuple[str, ...]:
        names = [""] * (2 * self.n_q)
        for i, name in enumerate(self.coordinates):
            names[self._positions[i]] = name
            names[self._velocities[i]] = name + "_dot"
        return tuple(names)

    def _suffix(self, c: int) -> str:
        return f"_{self.corner_names[c]}" if len(self.corner_names) > 1 else ""

    # -- the equations of motion (★) ---------------------------------------------------------
    @cached_property
    def kernel_parameters(self) -> np.ndarray:
        """The parameter array of the kernels (layout above :func:`_offsets`); its external
        forces are the :class:`SineForce` s among them."""
        c = self.corners
        forces = [(i, f) for i, f in self.external_forces() if isinstance(f, SineForce)]
        bent = np.isin(np.arange(self.n_q), self.angles)
        return np.concatenate([
            [self.n_q, len(c.wheels), len(forces)], self._positions, self._velocities,
            c.masses, bent, c.arms.ravel(), c.wheels, c.k, c.kn, c.be, c.bc, c.kt, c.bt,
            np.ravel([(i, f.amplitude, f.frequency, f.end) for i, f in forces])]).astype(float)

    def _external(self, t, n: int) -> np.ndarray:
        """The external forces f (n, n_q) at the times t (n,)."""
        f = np.zeros((n, self.n_q))
        forces = self.external_forces()
        if forces and t is None:
            raise ValueError("this model has time-dependent external forces: pass t")
        for i, force in forces:
            f[:, i] += force(np.broadcast_to(np.asarray(t, dtype=float), (n,)))
        return f

    def rhs(self, t: float, x: np.ndarray, u: np.ndarray, zr: np.ndarray,
            zr_dot: np.ndarray) -> np.ndarray:
        """ẋ of (★) for the state x (n,), forces u (n_u,), road zr, żr (n_wheels,)."""
        return compiled(_state_rhs)(self.kernel_parameters, vector(x), vector(u), vector(zr),
                                    vector(zr_dot), self._external(t, 1)[0])

    def kernel(self) -> Kernel | None:
        """The compiled ``rhs``, when every external force is a :class:`SineForce`."""
        if not all(isinstance(f, SineForce) for _, f in self.external_forces()):
            return None
        return Kernel({"rhs": _rhs}, self.kernel_parameters)

    def stroke_velocity(self, x: np.ndarray) -> np.ndarray:
        """Δẏ across each corner's actuator (m/s) at the state x (n,)."""
        return compiled(_all_strokes)(self.kernel_parameters, vector(x).reshape(1, -1))[1][0]

    @cached_property
    def stroke_parameters(self) -> np.ndarray:
        """Δẏ's array for the kernels that need it (:mod:`.stroke_rates`): [STROKES, the
        kernel parameters]."""
        return np.concatenate([[STROKES], self.kernel_parameters]).astype(float)

    # -- signals -----------------------------------------------------------------------------
    def static_tire_loads(self) -> np.ndarray:
        """The tire forces (N, compression positive) at the static equilibrium under gravity:
        K q = −g·m over the heave and wheel coordinates, load = −kt·(P q). The spring's cubic
        term is left out, as the book does when it measures coordinates from equilibrium; a
        statically determinate body (quarter car, half car) gets loads independent of the
        springs, which for the half car are (4.51)."""
        c = self.corners
        vertical = np.array([axis == "heave" for axis, *_ in self.axes]
                            + [True] * (self.n_q - len(self.axes)))
        q = np.linalg.solve(c.linear_stiffness(), -self.g * c.masses * vertical)
        return -c.kt * q[c.wheels]

    def _corner_signals(self, c: int, limits: Limits, load: float) -> dict[str, Signal]:
        s, (stroke, rate, tire, force) = self._suffix(c), self.corner_labels[c]
        return {
            "stroke": Signal("stroke" + s, stroke, "m", Kind.STROKE, limits.stroke_max),
            "tire_load": Signal("tire_load" + s, tire, "N", Kind.TIRE_LOAD, load),
            "tire_deflection": Signal("tire_deflection" + s, self._tire_deflection_label(c),
                                      "m", Kind.TIRE_DEFLECTION),
            "force": Signal("force" + s, force, "N", Kind.FORCE, limits.force_max,
                            "stroke_velocity" + s, "stroke" + s),
            "stroke_velocity": Signal("stroke_velocity" + s, rate, "m/s", Kind.STROKE_VELOCITY),
        }

    def _tire_deflection_label(self, c: int) -> str:
        wheel = self.coordinates[self.corners.wheels[c]]
        return f"{wheel}−zr" + (str(c + 1) if len(self.corner_names) > 1 else "")

    def signal_meta(self, limits: Limits) -> dict[str, Signal]:
        """Body accelerations and displacements, then per corner the stroke (limit
        ``stroke_max``), the dynamic tire load Ft + Fb (limit the static load), the tire
        deflection zw − zr (Table 4.2's "zu", Figs. 4.7, 5.13; no limit: the load carries
        it), the actuator force (limit ``force_max``) and the stroke velocity."""
        out = [Signal(AXES[axis][0], acc, AXES[axis][2] + "/s²", AXES[axis][1])
               for axis, _, acc in self.axes]
        out += [Signal(axis, sym, AXES[axis][2], Kind.DISPLACEMENT) for axis, sym, _ in self.axes]
        loads = self.static_tire_loads()
        per_corner = [self._corner_signals(c, limits, float(loads[c]))
                      for c in range(len(self.corner_names))]
        out += [signals[kind] for kind in CORNER_SIGNALS for signals in per_corner]
        return {sig.name: sig for sig in out}

    def signals(self, x: np.ndarray, u: np.ndarray, zr: np.ndarray, zr_dot: np.ndarray,
                t: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """Every signal of :meth:`signal_meta` over a trajectory: x (n, N), u (n_u, N), zr and
        żr (n_wheels, N) → (N,). ``t`` (N,) is needed only by a model with external forces,
        which enter the accelerations."""
        def rows(v):
            return np.ascontiguousarray(np.asarray(v, dtype=float).T)

        x, u = np.asarray(x, dtype=float), np.asarray(u, dtype=float)
        n_w = len(self.corners.wheels)
        qdd, dy, dyd, tire = (a.T for a in compiled(_trajectory)(
            self.kernel_parameters, rows(x), rows(u), rows(np.asarray(zr)[:n_w]),
            rows(np.asarray(zr_dot)[:n_w]), self._external(t, x.shape[1])))
        q = x[self._positions]
        out = {}
        for j, (axis, *_) in enumerate(self.axes):
            out[AXES[axis][0]] = qdd[j]
            out[axis] = q[j]
        for c in range(len(self.corner_names)):
            s = self._suffix(c)
            out.update({"stroke" + s: dy[c], "tire_load" + s: tire[c],
                        "tire_deflection" + s: q[self.corners.wheels[c]] - zr[c],
                        "force" + s: u[c], "stroke_velocity" + s: dyd[c]})
        return out

    # -- linearisation -------------------------------------------------------------------------
    @property
    def disturbance_label(self) -> str:
        return "[zr; żr] per wheel" if self.road_velocity_input else "zr per wheel"

    @property
    def disturbance_unit(self) -> str:
        """The unit of w's entries: m (zr) and m/s (żr), or m."""
        return "m, m/s" if self.road_velocity_input else "m"

    def disturbance(self, road: RoadProfile) -> np.ndarray:
        """The linear plant's w: [zr; żr] per corner, or zr alone (7.29), shape (n_w, N)."""
        n = len(self.corner_names)
        return np.vstack([road.z[:n], road.zdot[:n]]) if self.road_velocity_input else road.z[:n]

    def linear_plant(self, limits: Limits) -> LinearPlant:
        """(★) linearised about the equilibrium in the model's own state: kn → 0, sin φ → φ,
        the piece-wise damper → (be + bc)/2 (:func:`equivalent_damping`), w = [zr; żr] or zr.
        Its outputs are the signals of :meth:`signal_meta`, with the same names."""
        c = self.corners
        n_c, n = len(self.corner_names), 2 * self.n_q
        pos, vel = self._positions, self._velocities
        m_inv = np.diag(1.0 / c.masses)
        P = c.selector
        A = np.zeros((n, n))
        A[pos, vel] = 1.0
        A[np.ix_(vel, pos)] = -m_inv @ c.linear_stiffness()
        A[np.ix_(vel, vel)] = -m_inv @ c.linear_damping()
        B = np.zeros((n, n_c))
        B[vel] = m_inv @ c.arms.T
        # row c: what w contributes to the tire force of corner c, −(Ft + Fb) per unit of w
        tire_road = np.hstack([np.diag(c.kt)] + ([np.diag(c.bt)] if self.road_velocity_input
                                                 else []))
        n_w = tire_road.shape[1]
        Bw = np.zeros((n, n_w))
        Bw[vel] = m_inv @ P.T @ tire_road

        rows: dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}
        for j, (axis, *_) in enumerate(self.axes):
            rows[AXES[axis][0]] = (A[vel[j]], B[vel[j]], Bw[vel[j]])
            rows[axis] = (np.eye(n)[pos[j]], np.zeros(n_c), np.zeros(n_w))
        for k in range(n_c):
            s = self._suffix(k)
            stroke, stroke_velocity, tire = np.zeros(n), np.zeros(n), np.zeros(n)
            stroke[pos], stroke_velocity[vel] = c.arms[k], c.arms[k]
            tire[pos], tire[vel] = c.kt[k] * P[k], c.bt[k] * P[k]
            deflection = np.zeros(n)
            deflection[pos] = P[k]
            rows["stroke" + s] = (stroke, np.zeros(n_c), np.zeros(n_w))
            rows["stroke_velocity" + s] = (stroke_velocity, np.zeros(n_c), np.zeros(n_w))
            rows["tire_load" + s] = (tire, np.zeros(n_c), -tire_road[k])
            deflection_road = np.zeros(n_w)
            deflection_road[k] = -1.0  # zr of corner k is the first block of w
            rows["tire_deflection" + s] = (deflection, np.zeros(n_c), deflection_road)
            rows["force" + s] = (np.zeros(n), np.eye(n_c)[k], np.zeros(n_w))
        outputs = tuple(OutputMap(sig, *(np.atleast_2d(r).astype(float) for r in rows[name]))
                        for name, sig in self.signal_meta(limits).items())
        return LinearPlant(A=A, B=B, Bw=Bw, state_names=self.state_names, outputs=outputs)
