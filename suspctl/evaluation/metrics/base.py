"""The protocol of a run metric: the signals it applies to and the numbers it computes
from one of them (with the run's other signals, for a power)."""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from suspctl.vehicles.signals import Signal


class RunMetric:
    kind: ClassVar[str]
    """The metric's name in the registry."""

    @staticmethod
    def applies(signal: Signal) -> bool:
        raise NotImplementedError

    @staticmethod
    def compute(x: np.ndarray, dt: float, signal: Signal,
                signals: dict[str, np.ndarray]) -> dict[str, float]:
        """Named values (SI units) of the signal ``x`` sampled at ``dt``."""
        raise NotImplementedError
