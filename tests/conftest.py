"""Shared fixtures: a small, fast experiment file and an isolated cache per test. suspctl
is imported first, so that the linear algebra runs on one thread as on the command line
(suspctl/threads.py) whatever a test imports."""

from __future__ import annotations

import suspctl  # noqa: F401 (first: it sets the thread pools before numpy is imported)

from pathlib import Path

import pytest
import yaml

from small import SMALL  # noqa: F401 (the tests import it from here)

REPO = Path(__file__).resolve().parents[1]



@pytest.fixture(scope="session")
def shared_cache(tmp_path_factory) -> Path:
    """One artifact cache for the tests that design shipped experiments' controllers: the
    cache keys are content hashes, so what two tests design alike is synthesised once."""
    return tmp_path_factory.mktemp("shared_cache")


@pytest.fixture
def small_data() -> dict:
    import copy

    return copy.deepcopy(SMALL)


@pytest.fixture
def write_experiment(tmp_path):
    def write(data: dict, name: str = "exp.yaml") -> Path:
        path = tmp_path / name
        path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True))
        return path

    return write


@pytest.fixture
def small_file(write_experiment, small_data) -> Path:
    return write_experiment(small_data)


def design(spec, vehicle, limits, **kw):
    """The design ``spec`` makes for the vehicle entry ``vehicle`` (a VehicleSpec)."""
    from suspctl.vehicles.plant_family import PlantFamily

    return spec.design(PlantFamily(vehicle, limits), limits, **kw)


def cached_design(experiment, controller: str, cache_dir):
    """The design of ``controller`` alone (not every controller of ``experiment``, a file
    or a loaded Experiment), through the artifact cache at ``cache_dir``."""
    from suspctl.pipeline.api import session

    tasks, runner = session(experiment, cache_dir)
    design = runner.get(tasks.design(controller))
    runner.commit()
    return design


def published(experiment: str, quantity: str) -> tuple[float, float]:
    """The book's number for ``quantity`` and its tolerance, from the ``published:`` block
    of ``experiments/<experiment>.yaml`` (the one place the book's numbers live)."""
    data = yaml.safe_load((REPO / "experiments" / f"{experiment}.yaml").read_text())
    (row,) = [p for p in data["published"] if p["quantity"] == quantity]
    return float(row["value"]), float(row.get("rtol") or 0.0)


def law_of(design_):
    """A linear design's controller."""
    from suspctl.controllers.linear import LinearController

    return LinearController.from_parameters(design_.law.parameters)


@pytest.fixture(autouse=True)
def isolated(tmp_path, monkeypatch):
    """Each test works in its own folder with its own cache."""
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("SUSPCTL_CACHE", str(tmp_path / "cache"))
