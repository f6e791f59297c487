"""Every experiment of a folder through an executor: its study's parts (sweep points,
Monte Carlo batches) and its report with everything upstream of it are independent
computations, run side by side with those of the other experiments on the executor's
workers; the report folders are then written here from the cache, one experiment at a
time as its computations end.

An experiment waits for the reports of the experiments in the folder whose designs it
takes (``from_experiment``), so that no design is computed twice at once, and its report
for its own study's parts. The cache keys, and hence the entries and the reports, are
those of running the experiments one by one (:func:`suspctl.pipeline.api.run`): each
experiment's report is computed by one runner, which commits its entries all or none, and
its study's parts each on its own, committed when done. An experiment that fails ends
alone: its remaining computations are dropped and the others go on.
"""

from __future__ import annotations

import concurrent.futures as cf
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from suspctl.errors import SuspctlError
from suspctl.pipeline import api
from suspctl.pipeline.executor import Executor, Part, Said, compute_part, pool


@dataclass
class Outcome:
    """One experiment's end: its report folder, or the error that stopped it."""

    path: Path
    folder: Path | None = None
    error: SuspctlError | None = None
    said: list[Said] = field(default_factory=list)
    """What its computations reported (stage, item, computed, seconds)."""

    @property
    def computed(self) -> bool:
        return any(computed for _, _, computed, _ in self.said)

    @property
    def seconds(self) -> float:
        """The time its computations took on the workers."""
        return sum(s for *_, s in self.said)


@dataclass
class _Pending:
    """An experiment whose computations are not all done: what it still has to submit,
    what it waits for, what is running."""

    outcome: Outcome
    target: Path
    parts: list[Part]
    report: Part | None
    after: set[Path]
    """The experiment files (resolved) whose reports must be done first."""
    running: int = 0


def _prepare(path: Path, out: Path, cache_dir, force: bool, files: set[Path]) -> _Pending:
    from suspctl.reporting.write import check_target, recover

    tasks, runner = api.session(path, cache_dir, force)
    target = out / tasks.experiment.name
    recover(target)
    check_target(target)
    data, file = tasks.experiment.data(), str(path)
    parts = [Part(data, file, i, t.key) for i, t in enumerate(tasks.study_parts())
             if not runner.has(t)]
    report = None if runner.has(tasks.report()) else Part(data, file, None, tasks.report().key)
    after = {(path.parent / upstream).resolve()
             for spec in tasks.experiment.controllers.values()
             for upstream, _ in spec.upstream()} & files
    return _Pending(Outcome(path), target, parts, report, after - {path.resolve()})


def reproduce(files: list[Path], out: Path, executor: Executor, *, cache_dir=None,
              force: bool = False, done: Callable[[Outcome], None]) -> None:
    """Run every experiment of ``files`` on ``executor`` (processes or dask), calling
    ``done`` with each experiment's outcome as it ends (in no set order)."""
    root = str(Path(cache_dir or api.default_cache_dir()).resolve())
    resolved = {p.resolve() for p in files}
    pending: dict[Path, _Pending] = {}
    for path in files:
        try:
            pending[path.resolve()] = _prepare(path, out, cache_dir, force, resolved)
        except SuspctlError as e:
            done(Outcome(path, error=e))
    running: dict[cf.Future, Path] = {}

    def finish(key: Path) -> None:
        p = pending.pop(key)

        def say(stage: str, item: str, computed: bool) -> None:  # all of it was cached
            p.outcome.said.append((stage, item, computed, 0.0))

        if p.outcome.error is None:
            try:
                p.outcome.folder = api.run(p.outcome.path, out=p.target, cache_dir=cache_dir,
                                           notify=None if p.outcome.said else say)
            except SuspctlError as e:
                p.outcome.error = e
        done(p.outcome)

    def step(key: Path, workers: cf.Executor) -> None:
        """Submit what the experiment can compute now; finish it when nothing is left."""
        p = pending[key]
        if p.outcome.error is None and not p.after & pending.keys():
            for part in p.parts:
                running[workers.submit(compute_part, part, root, force)] = key
            p.running += len(p.parts)
            p.parts = []
            if not p.running and p.report is not None:
                running[workers.submit(compute_part, p.report, root, force)] = key
                p.running, p.report = 1, None
        if not p.running and (p.outcome.error is not None
                              or not p.parts and p.report is None):
            finish(key)

    with pool(executor) as workers:
        while pending:
            for key in list(pending):
                if key in pending:
                    step(key, workers)
            if not running:
                continue
            finished, _ = cf.wait(running, return_when=cf.FIRST_COMPLETED)
            for future in finished:
                p = pending[running.pop(future)]
                p.running -= 1
                try:
                    p.outcome.said += future.result()
                except SuspctlError as e:
                    p.outcome.error = p.outcome.error or e
