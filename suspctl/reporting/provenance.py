"""Where a result came from: suspctl version and code fingerprint, library versions, the
CPU and the linear algebra kernels it computed with, experiment hash, date."""

from __future__ import annotations

import datetime
import os
from importlib import metadata

from suspctl.fingerprint import code_fingerprint, digest, library_versions
from suspctl.simd import NUMPY, OPENBLAS

LABELS = {"suspctl_version": "suspctl version", "code_fingerprint": "code fingerprint",
          "cpu": "CPU", "kernels": "linear algebra kernels",
          "experiment_hash": "experiment hash", "date": "date (UTC)"}
"""The items as the report's Provenance table names them (the packages follow, each by
its version)."""


def cpu() -> str:
    """The CPU's model name as Linux gives it, else "unknown"."""
    try:
        with open("/proc/cpuinfo", encoding="ascii", errors="replace") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.partition(":")[2].strip()
    except OSError:
        pass
    return "unknown"


def kernels() -> str:
    """The variables that chose OpenBLAS's and numpy's kernels (:mod:`suspctl.simd`), or
    that the CPU chose them."""
    chosen = [f"{name}={os.environ[name]}" for name, _ in (OPENBLAS, NUMPY)
              if os.environ.get(name)]
    return ", ".join(chosen) or "the CPU's own"


def provenance(experiment_dump: dict) -> dict:
    try:
        version = metadata.version("suspctl")
    except metadata.PackageNotFoundError:
        version = "unknown"
    return {
        "suspctl_version": version,
        "code_fingerprint": code_fingerprint(),
        "packages": library_versions(),
        "cpu": cpu(),
        "kernels": kernels(),
        "experiment_hash": digest(experiment_dump),
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
    }
