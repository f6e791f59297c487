"""The ``monte_carlo:`` entry of an experiment: vehicle parameters drawn from distributions,
``samples`` vehicles in all, on which every controller's design — computed once, on the
nominal vehicle — runs every input: the robustness check that polytopic designs (Sects.
2.2, 6.2) invite, the plant varied and the design held fixed.

Sample i draws each parameter by the inverse of its distribution function at a uniform
number of its own stream, ``numpy.random.default_rng([seed, i, crc32(name)])``: a sample
does not depend on how many samples there are, nor on the other parameters drawn, so 400
samples begin with the 200 of a smaller run, and any executor draws the same vehicles.
"""

from __future__ import annotations

import zlib
from typing import Annotated, Literal, Union

import numpy as np
from pydantic import Field, model_validator

from suspctl.section import Name, Positive, Section

MAX_SAMPLES = 100_000


class _Interval(Section):
    """A distribution on [low, high]."""

    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self) -> "_Interval":
        if self.low >= self.high:
            raise ValueError("needs low < high")
        return self


class Uniform(_Interval):
    distribution: Literal["uniform"]

    def quantile(self, u: np.ndarray) -> np.ndarray:
        return self.low + u * (self.high - self.low)


class Normal(Section):
    distribution: Literal["normal"]
    mean: float
    std: Positive

    def quantile(self, u: np.ndarray) -> np.ndarray:
        from scipy.stats import norm

        return norm.ppf(u, loc=self.mean, scale=self.std)


class TruncatedNormal(_Interval):
    """A normal distribution restricted to [low, high] (the masses of a load range)."""

    distribution: Literal["truncated_normal"]
    mean: float
    std: Positive

    def quantile(self, u: np.ndarray) -> np.ndarray:
        from scipy.stats import truncnorm

        a, b = (self.low - self.mean) / self.std, (self.high - self.mean) / self.std
        return np.clip(truncnorm.ppf(u, a, b, loc=self.mean, scale=self.std),
                       self.low, self.high)


Distribution = Annotated[Union[Uniform, Normal, TruncatedNormal],
                         Field(discriminator="distribution")]


class MonteCarloSpec(Section):
    samples: int = Field(ge=2, le=MAX_SAMPLES)
    seed: int = Field(ge=0)
    parameters: dict[Name, Distribution] = Field(min_length=1)
    """Vehicle parameter (of vehicle.params) → its distribution."""
    controllers: list[Name] | None = None
    """The controllers evaluated on the samples (None: every one with a law)."""
    batch: int = Field(default=50, ge=1, le=10_000)
    """Samples per cache entry: the samples of a batch are simulated in one vectorised
    call (linear loops) and stored together; a larger sweep reuses the batches of a
    smaller one with the same seed."""

    def drawn(self, start: int, stop: int) -> list[dict[str, float]]:
        """The parameters of samples start to stop − 1 (see the module doc), each
        distribution's quantile taken at all their uniform numbers in one call."""
        columns = {}
        for name, dist in self.parameters.items():
            u = [np.random.default_rng([self.seed, i, zlib.crc32(name.encode())]).random()
                 for i in range(start, stop)]
            columns[name] = dist.quantile(np.array(u)).tolist()
        return [dict(zip(columns, values)) for values in zip(*columns.values())]

    def batches(self) -> list[list[dict[str, float]]]:
        """The samples' parameters, in batches of ``batch``."""
        return [self.drawn(start, min(start + self.batch, self.samples))
                for start in range(0, self.samples, self.batch)]
