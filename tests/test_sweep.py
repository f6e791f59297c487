"""Sweeps and Monte Carlo samples: their validation, their determinism, the executors
(serial, a process pool, a dask LocalCluster: the same metrics and the same cache entries),
resuming a killed sweep, and two sweeps sharing points."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO
from suspctl.cache import Cache
from suspctl.config.loader import load_experiment
from suspctl.errors import ExperimentError
from suspctl.pipeline import api
from suspctl.pipeline.executor import Executor
from suspctl.stages.report import metrics_json

K = [10098.0, 49655.0, -1896.0, 909.0]


@pytest.fixture
def study_data(small_data) -> dict:
    """The small experiment with a held gain, a sweep over ms and a Monte Carlo run."""
    data = small_data
    data["inputs"] = {"bump": data["inputs"]["bump"]}
    data["controllers"]["held"] = {"type": "given_gain", "label": "K held 10 ms", "gain": K,
                                   "actuator": [{"type": "sampled", "period": 0.01}]}
    data["sweep"] = {"parameters": [{"key": "vehicle.params.ms", "name": "ms",
                                     "label": "body mass", "unit": "kg",
                                     "values": [300.0, 320.0, 340.0]}]}
    data["monte_carlo"] = {"samples": 6, "seed": 7, "batch": 3, "parameters": {
        "ms": {"distribution": "uniform", "low": 280.0, "high": 360.0},
        "mu": {"distribution": "truncated_normal", "mean": 40.0, "std": 4.0, "low": 34.0,
               "high": 46.0}}}
    return data


def _entries(root) -> set[tuple[str, str]]:
    return {(e.stage, e.key) for e in Cache(root).entries()}


def _notified():
    said = []
    return said, lambda stage, item, computed: said.append((stage, item, computed))


def test_every_executor_gives_the_same_metrics_and_cache_entries(write_experiment, study_data,
                                                                 tmp_path):
    """Two processes write the pool's parts side by side; dask's parts go through its
    scheduler to one worker of its own (a second adds only what the pool's second does)."""
    path = write_experiment(study_data)
    results = {}
    for kind, jobs in (("serial", None), ("processes", 2), ("dask", 1)):
        cache = tmp_path / f"cache_{kind}"
        ev = api.evaluate(path, cache_dir=cache, executor=Executor(kind, jobs=jobs))
        results[kind] = (metrics_json(ev.study.metrics()),
                         ev.study.tables, _entries(cache))
    assert results["serial"][0] == results["processes"][0] == results["dask"][0]
    assert results["serial"][1] == results["processes"][1] == results["dask"][1]
    assert results["serial"][2] == results["processes"][2] == results["dask"][2]
    metrics = json.loads(results["serial"][0])
    assert list(metrics["sweep"]["points"]) == ["ms=300p0", "ms=320p0", "ms=340p0"]
    assert metrics["monte_carlo"]["controllers"]["held"]["bump"]["samples"] == 6


def test_a_sample_of_the_batch_is_the_run_of_that_vehicle_alone(write_experiment, study_data,
                                                                 tmp_path):
    """The batched, vectorised runs (ideal and held actuators) against the single run of
    the experiment with the sample's parameters set."""
    path = write_experiment(study_data)
    cache = tmp_path / "cache"
    ev = api.evaluate(path, cache_dir=cache)
    for c in ("active", "held"):
        batch = ev.study.samples[c]["bump"]
        assert batch.engine == "exact (batched)"
        i = 4
        params = batch.parameters[i]
        alone = api.evaluate(path, cache_dir=cache, overrides=[
            f"vehicle.params.{k}={v!r}" for k, v in params.items()] + ["sweep=null",
                                                                    "monte_carlo=null"])
        for signal_name in ("body_acc", "stroke", "force"):
            for metric in ("rms", "peak"):
                np.testing.assert_allclose(batch.metrics[i][signal_name][metric],
                                           alone.runs[c]["bump"][signal_name][metric],
                                           rtol=1e-9, atol=1e-12)


def test_samples_do_not_depend_on_their_count(study_data, write_experiment):
    small = load_experiment(write_experiment(study_data)).monte_carlo
    study_data["monte_carlo"]["samples"] = 12
    large = load_experiment(write_experiment(study_data, "large.yaml")).monte_carlo
    assert large.drawn(0, 6) == small.drawn(0, 6)
    drawn = [s["mu"] for b in large.batches() for s in b]
    assert min(drawn) >= 34.0 and max(drawn) <= 46.0 and len(set(drawn)) == 12


def test_a_killed_sweep_resumes_without_recomputing_finished_points(write_experiment,
                                                                    study_data, tmp_path):
    study_data.pop("monte_carlo")
    path = write_experiment(study_data)
    cache = tmp_path / "cache"
    command = [os.path.join(os.path.dirname(sys.executable), "suspctl"), "evaluate", str(path),
               "--cache-dir", str(cache)]
    proc = subprocess.Popen(command, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL,
                            text=True)
    finished = None
    for line in proc.stderr:
        if "sweep point" in line and "computed" in line:
            finished = line.split("sweep point")[1].split(":")[0].strip()
            proc.send_signal(signal.SIGKILL)
            break
    proc.wait()
    assert finished == "ms=300p0" and proc.returncode == -signal.SIGKILL
    said, notify = _notified()
    api.evaluate(path, cache_dir=cache, notify=notify)
    points = {item: computed for stage, item, computed in said if item.startswith("sweep")}
    assert points.get(f"sweep point {finished}") is None  # not even read: it is cached
    assert points["sweep point ms=320p0"] and points["sweep point ms=340p0"]
    recomputed = [item for stage, item, computed in said if computed]
    assert "sweep point ms=300p0" not in recomputed


def test_two_sweeps_sharing_points_share_their_entries(write_experiment, study_data, tmp_path):
    study_data.pop("monte_carlo")
    first = write_experiment(study_data, "first.yaml")
    study_data["name"] = "other"
    study_data["sweep"]["parameters"][0]["values"] = [320.0, 340.0, 360.0]
    study_data["published"] = [{"quantity": "sweep.points.ms=360p0.controllers.active.gamma",
                                "value": 1.0}]
    second = write_experiment(study_data, "second.yaml")
    cache = tmp_path / "cache"
    api.evaluate(first, cache_dir=cache)
    before = _entries(cache)
    said, notify = _notified()
    with pytest.raises(ExperimentError):  # given_gain has no γ: the published path fails
        api.evaluate(second, cache_dir=cache, notify=notify)
    computed = {item for stage, item, c in said if c and item.startswith("sweep point")}
    assert computed == {"sweep point ms=360p0"}
    points = {k for k in _entries(cache) - before if k[0] == "evaluate"}
    assert len(points) == 1  # the new point only; ms = 320 and 340 were there


@pytest.mark.parametrize("change, key, reason", [
    (lambda d: d["sweep"]["parameters"][0].update(key="vehicle.params.mass"),
     "sweep.parameters.0.key", "unknown key"),
    (lambda d: d["sweep"]["parameters"][0].update(values=[300.0, -1.0]),
     "sweep.parameters.0.key", "greater than 0"),
    (lambda d: d["sweep"].update(grid="zip", parameters=d["sweep"]["parameters"] + [
        {"key": "limits.force_max", "name": "umax", "values": [1.0]}]),
     "sweep", "as many values"),
    (lambda d: d["sweep"].update(controllers=["held", "absent"]), "sweep.controllers",
     "no controller 'absent'"),
    (lambda d: d["sweep"].update(controllers=["active"], parameters=[
        {"key": "controllers.held.actuator.0.period", "name": "h", "values": [0.01, 0.02]}]),
     "sweep.parameters.0.key", "leaves out of the points"),
    (lambda d: d["sweep"]["parameters"][0].update(key=["vehicle.params.ms"] * 2),
     "sweep.parameters.0", "a key is given twice"),
    (lambda d: d["monte_carlo"]["parameters"].update(
        mass={"distribution": "uniform", "low": 1.0, "high": 2.0}),
     "monte_carlo.parameters.mass", "not a parameter"),
    (lambda d: d["monte_carlo"]["parameters"].update(
        mu={"distribution": "normal", "mean": 1.0, "std": 5.0}),
     "monte_carlo.parameters.mu", "truncated"),
])
def test_bad_sweeps_and_samples_name_file_key_and_reason(write_experiment, study_data, change,
                                                         key, reason):
    change(study_data)
    path = write_experiment(study_data)
    with pytest.raises(ExperimentError) as e:
        load_experiment(path)
    assert e.value.file == str(path) and e.value.key == key and reason in e.value.reason


def test_a_sweep_of_some_controllers_sets_every_key_of_a_parameter(write_experiment,
                                                                  study_data, tmp_path):
    """One value set at two keys (two designs swept together, as Table 2.3's λ̄), and points
    that design and run only the controllers the sweep names."""
    study_data.pop("monte_carlo")
    study_data["controllers"]["twin"] = {**study_data["controllers"]["held"], "label": "twin"}
    study_data["sweep"] = {"controllers": ["held", "twin"], "parameters": [
        {"key": ["controllers.held.actuator.0.period", "controllers.twin.actuator.0.period"],
         "name": "h", "unit": "s", "values": [0.004, 0.02]}]}
    ev = api.evaluate(write_experiment(study_data), cache_dir=tmp_path / "cache")
    points = ev.study.sweep["points"]
    assert list(points) == ["h=0p004", "h=0p02"]
    for point in points.values():
        assert list(point["controllers"]) == list(point["runs"]) == ["held", "twin"]
        assert point["runs"]["held"] == point["runs"]["twin"]
    rms = [points[p]["runs"]["held"]["bump"]["body_acc"]["rms"] for p in points]
    assert rms[0] != rms[1]
    assert "passive" in ev.controllers and "passive" not in points["h=0p02"]["controllers"]


def test_a_kept_sampled_data_program_gives_the_design_a_fresh_one_does():
    """Designs of a sweep over h share one compiled program (√h a Parameter): a design
    solved on the kept program is the one its own program gives, to the last bit."""
    from suspctl.synthesis.lmi import sampled_data
    from suspctl.vehicles.plant_family import PlantFamily

    path = REPO / "experiments" / "ch6_2_sampling_sweep.yaml"
    base = load_experiment(path)
    family = PlantFamily(base.vehicle, base.limits)
    specs = [load_experiment(path, [f"controllers.sd.actuator.0.period={h}"])
             .controllers["sd"] for h in (0.005, 0.02)]
    sampled_data._KEPT.clear()
    kept = [s.design(family, base.limits) for s in specs]
    assert len(sampled_data._KEPT) == 1
    sampled_data._KEPT.clear()
    fresh = specs[1].design(family, base.limits)
    assert kept[1].gamma == fresh.gamma and np.array_equal(kept[1].gain, fresh.gain)
    assert kept[0].gamma < kept[1].gamma


def test_the_sweep_tables_count_each_points_checks_and_leave_variants_to_the_csv(
        small_file):
    from suspctl.artifacts.study import Study
    from suspctl.reporting.study_tables import study_blocks

    e = load_experiment(small_file)
    plant = e.vehicle.build().linear_plant(e.limits)
    meta = {o.signal.name: o.signal for o in plant.outputs}

    def point(h: float, stable: bool) -> dict:
        run = {"body_acc": {"rms": 0.5}, "stroke": {"peak_ratio": 0.4}}
        return {"values": {"h": h}, "controllers": {"k": {
            "status": "optimal", "gamma": 2.0, "lmi": {"holds": True},
            "certificate": {"stable": stable, "achieved_within_gamma": True,
                            "gamma_norm": "h2", "achieved_for_gamma": 1.9}}},
            "runs": {"k": {"bump": run, "bump@heavy": run}}}

    sweep = {"grid": "product", "points": {"h=0p01": point(0.01, True),
                                           "h=0p02": point(0.02, False)},
             "parameters": [{"name": "h", "key": "x", "label": "period", "unit": "s",
                             "values": [0.01, 0.02]}]}
    tables = [b for b in study_blocks(Study(sweep=sweep), {"k": "K"}, meta, plant.performance)
              if hasattr(b, "rows")]
    designs, bump = tables
    assert designs.header[-1] == "checks that hold"
    assert designs.header[0] == "period (s)"
    assert [row[-2:] for row in designs.rows] == [
        ["1.9 (h2)", "3 of 3"], ["1.9 (h2)", "2 of 3 (fails: certificate.stable)"]]
    assert bump.caption == "Input 'bump' at the sweep's points" and len(bump.rows) == 2


def test_a_stored_study_keeps_its_points_in_the_sweeps_order():
    """The store keeps a mapping's order: the study read back lists λ̄ = 32 before 128."""
    from suspctl import serial
    from suspctl.artifacts.study import Study

    values = [32, 64, 128, 144]
    sweep = {"grid": "product", "parameters": [{"name": "lbar", "values": values}],
             "points": {f"lbar={v}": {"values": {"lbar": v}} for v in values}}
    stored = serial.from_bytes(serial.to_bytes(Study(sweep=sweep).to_tree()))
    assert list(Study.from_tree(stored).sweep["points"]) == [f"lbar={v}" for v in values]
