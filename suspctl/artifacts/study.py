"""The artifacts of sweeps and Monte Carlo runs: a batch of Monte Carlo samples of one
controller on one input, and the study that gathers a sweep's points and every batch into
tables, summaries and the curves the figures draw."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from suspctl.artifacts.record import Record


@dataclass(frozen=True)
class SampleBatch(Record):
    """Samples of the vehicle parameters, one controller's nominal design run on each."""

    parameters: list[dict[str, float]]
    max_real_part: list[float | None]
    """Largest real part of the poles of the linear closed loop (None: a nonlinear loop)."""
    diverged: list[bool]
    """The run left simulation.divergence_bound or became non-finite."""
    metrics: list[dict]
    """Each sample's run metrics (signal → metric → value; empty when it diverged)."""
    engine: str
    """"exact (batched)" or the engine each run took one after another."""
    f_hz: np.ndarray | None = None
    sigma: np.ndarray | None = None
    """σ̄ of w → z1 of each sample's linear closed loop, shape (samples, frequencies)."""


@dataclass(frozen=True)
class Study(Record):
    """What an experiment's sweep and Monte Carlo runs found."""

    sweep: dict = field(default_factory=dict)
    """The sweep's part of metrics.json: parameters, points, summary."""
    monte_carlo: dict = field(default_factory=dict)
    """The Monte Carlo part of metrics.json: the distributions and, per controller and
    input, the fractions stable and within each limit and the metrics' spreads."""
    samples: dict[str, dict[str, SampleBatch]] = field(default_factory=dict)
    """controller → input → all samples (the batches joined), for the figures."""
    tables: dict[str, str] = field(default_factory=dict)
    """File name → CSV text: one row per sweep point and controller, one per sample."""

    def metrics(self) -> dict:
        return {k: v for k, v in (("sweep", self.sweep), ("monte_carlo", self.monte_carlo))
                if v}


def achieved(controller: dict) -> float | None:
    """The achieved value of the norm a sweep point's γ bounds (its certificate's
    gamma_norm: H∞, H2 or band), computed for its closed loop independently of the design
    (None: a design without a guarantee)."""
    return controller["certificate"].get("achieved_for_gamma")
