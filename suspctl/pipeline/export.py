"""Results to take elsewhere: every run's time series (SI units, one column per signal) as
CSV or MATLAB .mat, and every linear design's closed loop as a python-control
``StateSpace`` (the plant of the linear model closed by the controller, w → every output
signal, without the actuators' dynamics: the delay of Sect. 6.1 and the sampler of
Sect. 6.2 are not in it), written as .npz or .mat."""

from __future__ import annotations

import csv
import io
import re
from pathlib import Path

import control
import numpy as np
import scipy.io

from suspctl.artifacts.run import Run
from suspctl.controllers.closed_loop import close_loop
from suspctl.controllers.law import build
from suspctl.controllers.linear import LinearController
from suspctl.config.loader import load_experiment
from suspctl.config.schema import Experiment
from suspctl.errors import WriteFailed
from suspctl.pipeline import api

FORMATS = ("csv", "mat")


def columns(run: Run, signals: dict) -> dict[str, np.ndarray]:
    """A run's time series by column header ("name (unit)"): the time, the road under each
    wheel, every output signal, the forces applied and commanded."""
    out = {"t (s)": run.t}
    wheels = run.road_z.shape[0]
    for i in range(wheels):
        tag = "" if wheels == 1 else str(i + 1)
        out[f"road_z{tag} (m)"] = run.road_z[i]
        out[f"road_zdot{tag} (m/s)"] = run.road_zdot[i]
    for name, values in run.signals.items():
        unit = signals[name].unit if name in signals else ""
        out[f"{name} ({unit})" if unit else name] = values
    for kind, forces in (("applied", run.applied), ("commanded", run.commanded)):
        if forces is not None:
            for i, row in enumerate(np.atleast_2d(forces)):
                out[f"{kind}_force{i + 1} (N)"] = row
    return out


def closed_loops(experiment, *, cache_dir=None, overrides=None, notify=None,
                 progress=None) -> dict[str, control.StateSpace]:
    """Every linear design's closed loop on the nominal vehicle, by controller (the designs
    from the cache or computed): states the plant's and then the controller's, inputs the
    road input w of the linear model, outputs every signal of the plant by name."""
    designs = api.synthesize(experiment, cache_dir=cache_dir, overrides=overrides,
                             notify=notify, progress=progress)
    e = _loaded(experiment, overrides)
    vehicle = e.vehicle.build()
    plant = vehicle.linear_plant(e.limits)
    out = {}
    for name, design in designs.items():
        law = build(design.law, vehicle) if design.usable else None
        if not isinstance(law, LinearController):
            continue
        cl = close_loop(plant, law)
        names = list(cl.C)
        m = cl.Bw.shape[1]
        states = list(plant.state_names) + [f"eta{i + 1}"
                                            for i in range(cl.A.shape[0] - cl.n_plant)]
        out[name] = control.ss(cl.A, cl.Bw, np.vstack([cl.C[n] for n in names]),
                               np.vstack([cl.F[n] for n in names]),
                               inputs=["w"] if m == 1 else [f"w{i + 1}" for i in range(m)],
                               outputs=names, states=states, name=name)
    return out


def _loaded(experiment, overrides) -> Experiment:
    return (experiment if isinstance(experiment, Experiment)
            else load_experiment(experiment, overrides))


def _field(name: str) -> str:
    """A MATLAB field name: letters, digits and underscores, starting with a letter."""
    text = re.sub(r"\W", "_", name.split(" (")[0])
    return text if text[:1].isalpha() else f"x_{text}"


def _csv(table: dict[str, np.ndarray]) -> str:
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(table)
    writer.writerows(zip(*(np.asarray(v).tolist() for v in table.values())))
    return out.getvalue()


def export(experiment, out: str | Path, fmt: str = "csv", *, cache_dir=None, force=False,
           overrides=None, notify=None, progress=None) -> list[Path]:
    """Write the experiment's runs and closed loops to ``out`` (``fmt`` csv: a CSV per run,
    runs/<controller>__<input>[__<variant>].csv, and closed_loops/<controller>.npz; mat:
    runs.mat, a struct per run with a field per column and a struct of their units, and
    closed_loops.mat). The results come from the cache or are computed; returns the files
    written."""
    kw = dict(cache_dir=cache_dir, overrides=overrides, notify=notify, progress=progress)
    runs = api.simulate(experiment, force=force, **kw)
    loops = closed_loops(experiment, **kw)
    e = _loaded(experiment, overrides)
    plant = e.vehicle.build().linear_plant(e.limits)
    signals = {o.signal.name: o.signal for o in plant.outputs}
    tables = {f"{c}@{key}": columns(run, signals)
              for c, by_key in runs.items() for key, run in by_key.items()}
    matrices = {c: {"A": s.A, "B": s.B, "C": s.C, "D": s.D,
                    "inputs": np.array(s.input_labels), "outputs": np.array(s.output_labels),
                    "states": np.array(s.state_labels)} for c, s in loops.items()}
    out = Path(out)
    files: dict[Path, bytes] = {}
    if fmt == "csv":
        for name, table in tables.items():
            files[out / "runs" / f"{name.replace('@', '__')}.csv"] = _csv(table).encode()
        for c, mats in matrices.items():
            buffer = io.BytesIO()
            np.savez(buffer, **mats)
            files[out / "closed_loops" / f"{c}.npz"] = buffer.getvalue()
    else:
        runs_mat = {_field(n.replace("@", "__")): {
            **{_field(h): v for h, v in t.items()},
            "units": {_field(h): h.partition(" (")[2].rstrip(")") for h in t}}
            for n, t in tables.items()}
        cells = {c: {k: v.astype(object) if v.dtype.kind == "U" else v for k, v in m.items()}
                 for c, m in matrices.items()}  # names as cell arrays, not padded chars
        for target, content in (("runs.mat", runs_mat), ("closed_loops.mat", {
                _field(c): m for c, m in cells.items()})):
            buffer = io.BytesIO()
            scipy.io.savemat(buffer, content, long_field_names=True, do_compression=True)
            files[out / target] = buffer.getvalue()
    try:
        for path, data in files.items():
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)
    except OSError as e:
        raise WriteFailed(f"cannot write: {e.strerror}", file=str(e.filename or out)) from None
    return list(files)
