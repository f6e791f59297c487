"""Fixtures for tests about the pipeline's mechanics (faults, bad input, caching), not its
figures: every figure is a one-pixel PNG, which makes each run several times quicker.
``quick_figures`` for every test of the module that imports it, ``one_pixel_figures``
for the tests that ask for it, ``one_pixel_workers`` for the workers of an executor (a
process pool's or dask's) that compute a folder's reports, which a patch of this process
does not reach, and ``python -m quick_figures ARGS`` for the command line in a process of
its own."""

from __future__ import annotations

import struct
import zlib
from contextlib import contextmanager

import pytest


def one_pixel_png() -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data)))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\x00\x00")) + chunk(b"IEND", b""))


@contextmanager
def _one_pixel():
    from suspctl.reporting import figures, sweep_figures

    png = one_pixel_png()

    def saved(fig) -> bytes:  # the sweep's and Monte Carlo figures: laid out, not drawn
        figures.plt.close(fig)
        return png

    with pytest.MonkeyPatch.context() as patch:
        for name in ("time_responses", "states", "frequency_responses", "psds",
                     "weighted_psds", "differences", "metric_plot"):
            patch.setattr(figures, name, lambda *args, **kwargs: png)
        patch.setattr(sweep_figures, "_png", saved)
        yield


@pytest.fixture(scope="module", autouse=True)
def quick_figures():
    with _one_pixel():
        yield


@pytest.fixture
def one_pixel_figures():
    with _one_pixel():
        yield


def compute_part_in_one_pixel(*args, **kwargs):
    """:func:`suspctl.pipeline.executor.compute_part` drawing one-pixel figures: what the
    workers run under ``one_pixel_workers`` (they import this module by name)."""
    from suspctl.pipeline.executor import compute_part

    with _one_pixel():
        return compute_part(*args, **kwargs)


@pytest.fixture
def one_pixel_workers(monkeypatch):
    from suspctl.pipeline import folder

    monkeypatch.setattr(folder, "compute_part", compute_part_in_one_pixel)


if __name__ == "__main__":
    from suspctl.cli import app

    with _one_pixel():
        app(prog_name="suspctl")
