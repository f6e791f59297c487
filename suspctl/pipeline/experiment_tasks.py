"""The tasks of one experiment: a design per controller, a run per controller × input ×
vehicle variant, the evaluation and the report, each receiving exactly the sections of
the experiment its stage reads (so relabelling a controller recomputes only the report,
changing an input only that input's runs and what follows). An experiment with a sweep
or Monte Carlo samples has a study besides: the evaluation of each sweep point's own
experiment and a robustness task per controller × input × batch of samples, gathered by
the study task into the experiment's evaluation."""

from __future__ import annotations

import dataclasses
from functools import cache
from pathlib import Path

from suspctl.artifacts.design import Design
from suspctl.artifacts.evaluation import Evaluation
from suspctl.artifacts.report import ReportFiles
from suspctl.artifacts.run import Run
from suspctl.artifacts.study import SampleBatch, Study
from suspctl.config.loader import load_experiment, sweep_points
from suspctl.errors import ExperimentError
from suspctl.pipeline.tasks import Task
from suspctl.stages.evaluate import EvaluationInputs, evaluate
from suspctl.stages.robustness import robustness
from suspctl.stages.simulate import simulate
from suspctl.stages.study import study
from suspctl.stages.synthesize import synthesize


class ExperimentTasks:
    def __init__(self, experiment, file: str | None = None, loading: tuple[Path, ...] = (),
                 overrides: list[dict] | None = None):
        """``loading``: the experiment files whose designs led here (from_experiment), to
        refuse a chain that comes back to one of them; ``overrides``: the ``--set``
        overrides applied to the file ({key, value} each), which the report records."""
        self.experiment, self.file = experiment, file
        self.overrides = overrides or []
        self._loading = loading + ((Path(file).resolve(),) if file else ())
        self.design = cache(self._design)
        self.run = cache(self._run)
        self.batch = cache(self._batch)
        self._samples = cache(lambda: experiment.monte_carlo.batches())
        self._points = cache(lambda: {
            name: dataclasses.replace(ExperimentTasks(point, file, loading).evaluation(),
                                      item=f"sweep point {name}")
            for name, point in sweep_points(experiment, file).items()})

    def _vehicle(self, variant: str | None):
        e = self.experiment
        return e.vehicle if variant is None else e.vehicle.with_params(e.variants[variant])

    def _design(self, name: str) -> Task:
        e = self.experiment
        spec = e.controllers[name]
        inputs = {"vehicle": e.vehicle, "limits": e.limits, "controller": spec.design_part()}
        if spec.reads_initial_state:
            inputs["initial_state"] = dict(e.simulation.initial_state)
        return Task("synthesize", name, synthesize, Design, inputs=inputs,
                    upstream={"upstream": tuple(self._upstream(name))}, file=self.file,
                    paths={"limits": "limits", "vehicle": "vehicle"},
                    prefix=f"controllers.{name}", default_key=f"controllers.{name}")

    def _upstream(self, name: str) -> list[Task]:
        """The design tasks, in their own experiments, this controller is built from."""
        out = []
        for path, controller in self.experiment.controllers[name].upstream():
            key = f"controllers.{name}.experiment"
            full = ((Path(self.file).parent if self.file else Path.cwd()) / path).resolve()
            if full in self._loading:
                raise ExperimentError(f"{path} leads back to {full.name}: the designs would "
                                      "depend on themselves", file=self.file, key=key)
            other = load_experiment(full)
            if controller not in other.controllers:
                raise ExperimentError(f"{path} has no controller {controller!r}",
                                      file=self.file, key=key)
            out.append(ExperimentTasks(other, str(full), self._loading).design(controller))
        return out

    def _run(self, name: str, road: str, variant: str | None) -> Task:
        e = self.experiment
        where = road if variant is None else f"{road}@{variant}"
        return Task("simulate", f"{name} × {where}", simulate, Run,
                    inputs={"vehicle": self._vehicle(variant), "limits": e.limits,
                            "actuator": list(e.controllers[name].actuator),
                            "road": e.inputs[road], "simulation": e.simulation},
                    upstream={"design": self.design(name)}, file=self.file,
                    paths={"road": f"inputs.{road}", "actuator": f"controllers.{name}.actuator",
                           "simulation": "simulation"},
                    default_key=f"simulation of controllers.{name} on {where}")

    def runs(self, name: str) -> dict[str, Task]:
        """Run key (input, or input@variant) → task."""
        return {key: self.run(name, road, variant)
                for road, variant, key in self.experiment.run_keys()}

    def all_runs(self) -> dict[str, dict[str, Task]]:
        return {name: self.runs(name) for name in self.experiment.controllers}

    def _batch(self, name: str, road: str, index: int) -> Task:
        e = self.experiment
        samples = self._samples()[index]
        return Task("robustness", f"{name} × {road} × samples {index * e.monte_carlo.batch}–"
                    f"{index * e.monte_carlo.batch + len(samples) - 1}", robustness,
                    SampleBatch,
                    inputs={"vehicle": e.vehicle, "limits": e.limits,
                            "actuator": list(e.controllers[name].actuator),
                            "road": e.inputs[road], "simulation": e.simulation,
                            "evaluation": e.evaluation, "samples": samples},
                    upstream={"design": self.design(name)}, file=self.file,
                    paths={"road": f"inputs.{road}", "actuator": f"controllers.{name}.actuator",
                           "simulation": "simulation"},
                    default_key=f"monte_carlo on controllers.{name}, input {road}")

    def points(self) -> dict[str, Task]:
        """Sweep point name → the evaluation task of its experiment (empty: no sweep)."""
        return self._points()

    def batches(self) -> dict[str, dict[str, list[Task]]]:
        """Controller → input → its Monte Carlo batch tasks (empty: no Monte Carlo)."""
        mc = self.experiment.monte_carlo
        if mc is None:
            return {}
        n = len(self._samples())
        return {c: {r: [self.batch(c, r, i) for i in range(n)] for r in self.experiment.inputs}
                for c in mc.controllers or self.experiment.controllers}

    def study_parts(self) -> list[Task]:
        """Every point and batch task: what an executor may compute side by side."""
        return [*self.points().values(),
                *(t for by_input in self.batches().values() for ts in by_input.values()
                  for t in ts)]

    def study(self) -> Task | None:
        e = self.experiment
        if e.sweep is None and e.monte_carlo is None:
            return None
        return Task("study", e.name, study, Study,
                    inputs={"sweep": e.sweep, "monte_carlo": e.monte_carlo},
                    upstream={"points": self.points(), "batches": self.batches()},
                    file=self.file)

    def evaluation(self) -> Task:
        e = self.experiment
        spec = EvaluationInputs(
            vehicle=e.vehicle, variants=dict(e.variants), limits=e.limits,
            actuators={c: list(s.actuator) for c, s in e.controllers.items()},
            inputs=dict(e.inputs), evaluation=e.evaluation, published=list(e.published),
            dt=e.simulation.dt, claims=list(e.claims))
        upstream = {"designs": {c: self.design(c) for c in e.controllers},
                    "runs": self.all_runs()}
        if (studied := self.study()) is not None:
            upstream["study"] = studied
        return Task("evaluate", e.name, evaluate, Evaluation, inputs={"spec": spec},
                    upstream=upstream, file=self.file)

    def report(self) -> Task:
        return Task("report", self.experiment.name, _report, ReportFiles,
                    inputs={"experiment": self.experiment, "overrides": self.overrides},
                    upstream={"evaluation": self.evaluation(), "runs": self.all_runs()},
                    file=self.file)


def _report(**arguments) -> ReportFiles:
    """The report stage (:func:`suspctl.stages.report.report`), imported when a report is
    drawn: its figures' matplotlib and its PDF's reportlab take 0.4 s to import, which a
    run whose reports are all cached does not need."""
    from suspctl.stages.report import report

    return report(**arguments)
