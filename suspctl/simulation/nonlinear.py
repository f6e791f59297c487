"""Nonlinear closed loops by fixed-step classical Runge–Kutta (RK4).

The augmented state z = [x; ξ; xa] — plant, controller (Controller protocol) and actuator
(ActuatorRun) — is integrated together, so adaptive laws, projections, sliding modes,
anti-windup and actuator dynamics need no special case. At every stage the controller
commands u* = output(t, ξ, x), the actuator applies u, and

    ẋ = model.rhs(t, x, u, zr, żr),  ξ̇ = controller.derivative(t, ξ, x, u*, u),
    ẋa = actuator.derivative(t, xa, u*, x).

The road is given on the step grid and interpolated linearly at the stage times (the
mid-stages read the mean of two samples), the first-order hold of the linear engine, so
for a linear plant both engines solve the same ODE. Delays and sample-and-hold live in
the actuator's run (see :mod:`suspctl.actuators.protocol`). Fixed steps because switching
terms stall variable-step integrators (Sect. 4.1).

A law that measures the actuator's force (the electro-hydraulic laws of Ch. 7 need F, the
actuator's state) declares ``reads_actuator = True``; its ``output(t, ξ, x, measured)``
then also receives the force the actuator chain delivers irrespective of the command
(``measured`` of :class:`~suspctl.actuators.protocol.ActuatorRun`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspctl.actuators.ideal import Ideal
from suspctl.actuators.protocol import Actuator
from suspctl.controllers.protocol import Controller
from suspctl.errors import SimulationDiverged
from suspctl.roads.profile import RoadProfile
from suspctl.vehicles.nonlinear_model import VehicleModel


@dataclass(frozen=True)
class Trajectory:
    """One run on the grid t (N,): states and forces as (dimension, N) arrays."""

    t: np.ndarray
    x: np.ndarray
    """Plant state."""
    xi: np.ndarray
    """Controller state ξ."""
    xa: np.ndarray
    """Actuator state."""
    commanded: np.ndarray
    """u*, the controller's output."""
    applied: np.ndarray
    """u, the force the actuator delivered."""
    signals: dict[str, np.ndarray]
    """model.signals of the run, with the applied forces."""


def simulate(model: VehicleModel, controller: Controller, road: RoadProfile, dt: float, *,
             actuator: Actuator = Ideal(), x0: np.ndarray | None = None,
             bound: float = np.inf) -> Trajectory:
    """RK4 with step dt over the road's grid road.t (which must have spacing dt); stops
    with :class:`SimulationDiverged` when any state is non-finite or a plant state is
    beyond ``bound`` (controller and actuator states — estimates of βe ≈ 1e9 Pa,
    hydraulic forces — have their own scales, so only x is bounded)."""
    t = road.t
    if t.size < 2 or not np.allclose(np.diff(t), dt, rtol=1e-9, atol=0.0):
        raise ValueError(f"the road must be given on the step grid of dt = {dt:.6g} s")
    n, n_xi = len(model.state_names), controller.n_states
    run = actuator.for_run(t, len(model.actuator_names))
    x_ = slice(0, n)
    xi_ = slice(n, n + n_xi)
    xa_ = slice(n + n_xi, n + n_xi + run.n_states)
    x0 = np.zeros(n) if x0 is None else np.asarray(x0, dtype=float)
    if x0.shape != (n,):
        raise ValueError(f"x0 has shape {x0.shape}, the model has {n} states")
    z = np.concatenate([x0, controller.initial_state(), run.initial_state()])
    if getattr(controller, "reads_actuator", False):
        if not hasattr(run, "measured"):
            raise ValueError("this law reads the actuator's force, which this actuator "
                             "chain does not measure")

        def output(tau, xi, x, xa):
            return controller.output(tau, xi, x, run.measured(tau, xa, x))
    else:
        def output(tau, xi, x, xa):
            return controller.output(tau, xi, x)

    def command(k: int, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The step's first stage: command, latch in the actuator, apply."""
        x, xa = z[x_], z[xa_]
        commanded = output(t[k], z[xi_], x, xa)
        run.begin_step(k, xa, commanded, x)
        return commanded, run.applied(t[k], xa, commanded, x)

    def derivative(tau: float, z: np.ndarray, commanded: np.ndarray, applied: np.ndarray,
                   r: np.ndarray, r_dot: np.ndarray, out: np.ndarray) -> np.ndarray:
        x, xi, xa = z[x_], z[xi_], z[xa_]
        out[x_] = model.rhs(tau, x, applied, r, r_dot)
        out[xi_] = controller.derivative(tau, xi, x, commanded, applied)
        out[xa_] = run.derivative(tau, xa, commanded, x)
        return out

    def stage(tau: float, z: np.ndarray, r: np.ndarray, r_dot: np.ndarray,
              out: np.ndarray) -> np.ndarray:
        x, xa = z[x_], z[xa_]
        commanded = output(tau, z[xi_], x, xa)
        return derivative(tau, z, commanded, run.applied(tau, xa, commanded, x), r, r_dot,
                          out)

    N = t.size
    Z = np.empty((N, z.size))
    cmd = np.empty((N, len(model.actuator_names)))
    app = np.empty_like(cmd)
    road_z, road_zdot = np.ascontiguousarray(road.z.T), np.ascontiguousarray(road.zdot.T)
    mid_z, mid_zdot = 0.5 * (road_z[1:] + road_z[:-1]), 0.5 * (road_zdot[1:] + road_zdot[:-1])
    k1, k2, k3, k4 = (np.empty(z.size) for _ in range(4))
    h2, h6 = dt / 2, dt / 6
    for k in range(N - 1):
        Z[k] = z
        cmd[k], app[k] = command(k, z)
        tk, tm = t[k], t[k] + h2
        derivative(tk, z, cmd[k], app[k], road_z[k], road_zdot[k], k1)
        stage(tm, z + h2 * k1, mid_z[k], mid_zdot[k], k2)
        stage(tm, z + h2 * k2, mid_z[k], mid_zdot[k], k3)
        stage(tk + dt, z + dt * k3, road_z[k + 1], road_zdot[k + 1], k4)
        z = z + h6 * (k1 + 2 * (k2 + k3) + k4)
        if not (np.isfinite(z).all() and np.abs(z[x_]).max() <= bound):
            raise _diverged(z, z[x_], bound, t[k + 1])
    Z[-1] = z
    cmd[-1], app[-1] = command(N - 1, z)
    x = Z[:, x_].T.copy()
    applied = app.T.copy()
    return Trajectory(t, x, Z[:, xi_].T.copy(), Z[:, xa_].T.copy(), cmd.T.copy(), applied,
                      model.signals(x, applied, road.z, road.zdot, t=t))


def _diverged(z: np.ndarray, x: np.ndarray, bound: float, t: float) -> SimulationDiverged:
    if not np.isfinite(z).all():
        return SimulationDiverged(f"state became non-finite by t = {t:.4g} s")
    return SimulationDiverged(
        f"state magnitude {np.max(np.abs(x)):.3g} exceeded the bound {bound:.3g} by "
        f"t = {t:.4g} s (simulation.divergence_bound)")
