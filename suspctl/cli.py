"""The ``suspctl`` command: a thin layer over :mod:`suspctl.pipeline.api`. Its modules are
imported by the commands that need them, so ``suspctl --help`` stays quick."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated, Optional

import typer
from rich.console import Console

from suspctl.errors import (EXIT_BAD_INPUT, EXIT_COMPUTATION_FAILED, EXIT_DIFFERS,
                            ExperimentError, SuspctlError)

app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  rich_markup_mode="markdown",
                  help="Design, reproduce and compare active-suspension controllers.")
cache_app = typer.Typer(no_args_is_help=True, rich_markup_mode="markdown",
                        help="Inspect, limit or clear the artifact cache.")
app.add_typer(cache_app, name="cache")
err = Console(stderr=True)


def _flag(name: str, help: str, short: str | None = None):
    """A boolean option as --name/--no-name, without a value column in the help."""
    return typer.Option(f"--{name}/--no-{name}", *([short] if short else []), help=help,
                        metavar="")


Experiment = Annotated[Path, typer.Argument(help="Experiment YAML file.")]
Set = Annotated[Optional[list[str]], typer.Option(
    "--set", metavar="KEY.PATH=VALUE",
    help="Override an experiment key, the value read as YAML (repeatable).")]
CacheDir = Annotated[Optional[Path], typer.Option(
    envvar="SUSPCTL_CACHE", help="Artifact cache [default: .suspctl/cache].")]
Force = Annotated[bool, _flag("force", "Recompute every stage, ignore the cache.")]
Quiet = Annotated[bool, _flag("quiet", "Print only errors and results.", "-q")]
Out = Annotated[Optional[Path], typer.Option(
    help="Report folder [default: reports/NAME; with --set: "
         "reports/variants/NAME/OVERRIDES, so the book's report stays].")]


def _version(shown: bool) -> None:
    if shown:
        from importlib import metadata

        typer.echo(f"suspctl {metadata.version('suspctl')}")
        raise typer.Exit()


@app.callback()
def main(version: Annotated[bool, typer.Option(
        "--version", callback=_version, is_eager=True, metavar="",
        help="Print the version and exit.")] = False):
    """Design, reproduce and compare active-suspension controllers."""


def _duration(seconds: float) -> str:
    """"0.4 s", "46 s", "3 min 05 s"."""
    if seconds < 10:
        return f"{seconds:.1f} s"
    if seconds < 60:
        return f"{seconds:.0f} s"
    return f"{int(seconds // 60)} min {int(seconds % 60):02d} s"


ExecutorKind = Annotated[str, typer.Option(
    "--executor", help="Where a sweep's points and Monte Carlo batches (for reproduce-all, "
                       "the experiments too) are computed: serial, processes (this machine's "
                       "cores) or dask (a dask.distributed cluster).")]
Jobs = Annotated[Optional[int], typer.Option(
    "--jobs", help="Worker processes (default: the cores for processes, 2 for a dask LocalCluster).")]
Scheduler = Annotated[Optional[str], typer.Option(
    "--scheduler", help="Address of a running dask scheduler, e.g. tcp://host:8786 "
                        "(default: a LocalCluster on this machine).")]


def _executor(kind: str, jobs: int | None, scheduler: str | None):
    from suspctl.pipeline.executor import Executor

    try:
        return Executor(kind, jobs, scheduler)
    except SuspctlError as e:
        _fail(e)


class Reporter:
    """Says, per stage and item, whether it was computed (and how long it took) or taken
    from the cache; on a terminal, a progress bar with the elapsed time for every stage."""

    def __init__(self, quiet: bool):
        self.quiet = quiet
        self.computed = 0
        self.cached = 0
        self._since = time.monotonic()

    def notify(self, stage: str, item: str, computed: bool, took: float | None = None) -> None:
        """``took``: the seconds it took, when measured elsewhere (a worker)."""
        now = time.monotonic()
        took, self._since = (now - self._since if took is None else took), now
        if computed:
            self.computed += 1
        else:
            self.cached += 1
        if not self.quiet:
            said = f"computed in {_duration(took)}" if computed else "cached"
            err.print(f"  {stage:<10} {item}: {said}", markup=False, highlight=False)

    def progress(self, items: list, label: str):
        self._since = time.monotonic()
        if self.quiet or not items or not err.is_terminal:
            return items
        from rich.progress import (BarColumn, MofNCompleteColumn, Progress, SpinnerColumn,
                                   TextColumn, TimeElapsedColumn)

        bar = Progress(SpinnerColumn(), TextColumn(f"  {label}"), BarColumn(),
                       MofNCompleteColumn(), TimeElapsedColumn(), console=err, transient=True)
        return _tracked(bar, items)


def _tracked(bar, items: list):
    with bar:
        yield from bar.track(items)


def _say_error(message) -> None:
    """One line on stderr; the message is text, never markup (it may quote user input)."""
    from rich.markup import escape

    err.print(f"[red]error:[/red] {escape(str(message))}", markup=True, highlight=False,
              soft_wrap=True)


def _fail(e: SuspctlError) -> None:
    _say_error(e)
    raise typer.Exit(e.exit_code)


def _stage(name: str, path: Path, overrides, cache_dir, force, quiet, out=None, executor=None):
    from suspctl.pipeline import api

    r = Reporter(quiet)
    kwargs = dict(cache_dir=cache_dir, force=force, overrides=overrides or [],
                  notify=r.notify, progress=r.progress)
    if out is not None:
        kwargs["out"] = out
    if executor is not None:
        kwargs["executor"] = executor
    try:
        return getattr(api, name)(path, **kwargs), r
    except SuspctlError as e:
        _fail(e)


@app.command()
def synthesize(experiment: Experiment, set: Set = None, cache_dir: CacheDir = None,
               force: Force = False, quiet: Quiet = False):
    """Design every controller of the experiment and certify it."""
    designs, _ = _stage("synthesize", experiment, set, cache_dir, force, quiet)
    for name, d in designs.items():
        line = f"{name}: {d.status.value}"
        if d.gamma is not None:
            line += f", γ = {d.gamma:.6g}"
        cert = d.certificate
        if cert is not None:
            line += f", stable: {'yes' if cert.stable else 'no'}"
            if cert.hinf is not None:
                line += f", achieved H∞ = {cert.hinf['slicot']:.6g}"
        typer.echo(line)


@app.command()
def simulate(experiment: Experiment, set: Set = None, cache_dir: CacheDir = None,
             force: Force = False, quiet: Quiet = False):
    """Simulate every controller on every input."""
    runs, _ = _stage("simulate", experiment, set, cache_dir, force, quiet)
    for c, by_input in runs.items():
        for r, run in by_input.items():
            typer.echo(f"{c} × {r}: {run.t.size} samples to t = {run.t[-1]:g} s "
                       f"({run.engine} engine)")


@app.command()
def evaluate(experiment: Experiment, set: Set = None, cache_dir: CacheDir = None,
             force: Force = False, quiet: Quiet = False, executor: ExecutorKind = "serial",
             jobs: Jobs = None, scheduler: Scheduler = None):
    """Compute the metrics of every run and the published-vs-reproduced rows."""
    from suspctl.reporting.measures import common_measures
    from suspctl.reporting.verdicts import counts, counts_text, verdict

    evaluation, _ = _stage("evaluate", experiment, set, cache_dir, force, quiet,
                           executor=_executor(executor, jobs, scheduler))
    signals = {n: s.to_tree() for n, s in evaluation.signals.items()}
    measured = {(c, r): common_measures(m, signals)
                for c, by_input in evaluation.runs.items() for r, m in by_input.items()}
    labels = [label for label in next(iter(measured.values()), {})
              if any(m[label] is not None for m in measured.values())]
    _columns(["controller", "run"] + labels,
             [(c, r, *(f"{m[label]:.4g}" if m[label] is not None else "—" for label in labels))
              for (c, r), m in measured.items()], right=tuple(range(2, 2 + len(labels))))
    rows = [row.to_tree() for row in evaluation.comparisons]
    if rows:
        typer.echo("")
        _columns(["quantity", "published", "reproduced", "rel. diff", "verdict"],
                 [(r["quantity"], f"{r['published']:.6g}", f"{r['reproduced']:.6g}",
                   f"{100 * r['rel_diff']:.2f} %", f"{verdict(r)} (rtol {100 * r['rtol']:g} %)")
                  for r in rows], right=(1, 2, 3))
        typer.echo(counts_text(counts(rows)))


@app.command()
def report(experiment: Experiment, set: Set = None, out: Out = None, cache_dir: CacheDir = None,
           force: Force = False, quiet: Quiet = False, executor: ExecutorKind = "serial",
           jobs: Jobs = None, scheduler: Scheduler = None):
    """Write index.html, report.pdf, metrics.json and figures/ (runs all stages)."""
    folder, _ = _stage("report", experiment, set, cache_dir, force, quiet, out,
                       _executor(executor, jobs, scheduler))
    typer.echo(f"report: {folder}")


@app.command()
def run(experiment: Experiment, set: Set = None, out: Out = None, cache_dir: CacheDir = None,
        force: Force = False, quiet: Quiet = False, executor: ExecutorKind = "serial",
        jobs: Jobs = None, scheduler: Scheduler = None):
    """All four stages: synthesize → simulate → evaluate → report."""
    folder, _ = _stage("run", experiment, set, cache_dir, force, quiet, out,
                       _executor(executor, jobs, scheduler))
    typer.echo(f"report: {folder}")


@app.command()
def export(experiment: Experiment, set: Set = None, out: Annotated[Optional[Path], typer.Option(
               help="Folder the files go to [default: exports/NAME].")] = None,
           format: Annotated[str, typer.Option(
               "--format", metavar="csv|mat",
               help="csv: a CSV per run and an .npz per closed loop; mat: runs.mat and "
                    "closed_loops.mat for MATLAB.")] = "csv",
           cache_dir: CacheDir = None, force: Force = False, quiet: Quiet = False):
    """Write every run's time series and every linear design's closed loop, for use
    outside suspctl (from the cache, or computed)."""
    from suspctl.config.loader import load_experiment
    from suspctl.pipeline.export import FORMATS, export as write

    if format not in FORMATS:
        _fail(ExperimentError(f"--format must be one of {', '.join(FORMATS)}, not {format!r}"))
    r = Reporter(quiet)
    try:
        target = out or Path("exports") / load_experiment(experiment, set or []).name
        files = write(experiment, target, format, cache_dir=cache_dir, force=force,
                      overrides=set or [], notify=r.notify, progress=r.progress)
    except SuspctlError as e:
        _fail(e)
    typer.echo(f"{len(files)} files in {target}")


def _loaded(files: list[Path]) -> dict:
    """Name → experiment of each file that loads (the others' errors are already said)."""
    from suspctl.config.loader import load_experiment

    loaded = {}
    for path in files:
        try:
            experiment = load_experiment(path)
        except SuspctlError:
            continue
        loaded[experiment.name] = experiment
    return loaded


@app.command("reproduce-all")
def reproduce_all(
    experiments: Annotated[Path, typer.Option(help="Folder of experiment files.")] = Path("experiments"),
    out: Annotated[Path, typer.Option(help="Reports folder.")] = Path("reports"),
    cache_dir: CacheDir = None, force: Force = False, quiet: Quiet = False,
    executor: ExecutorKind = "serial", jobs: Jobs = None, scheduler: Scheduler = None,
):
    """Run every experiment file of a folder and write the reports and their index.

    Prints each experiment's time and the estimated time left, and at the end how many
    published numbers are reproduced. With processes or dask, independent experiments (and
    their sweep points and Monte Carlo batches) are computed side by side."""
    from suspctl.cache import Cache
    from suspctl.config.loader import load_experiment
    from suspctl.pipeline import api
    from suspctl.reporting.folders import read_metrics
    from suspctl.reporting.index import write_index
    from suspctl.reporting.verdicts import counts, counts_text

    parts = _executor(executor, jobs, scheduler)
    files = sorted(experiments.glob("*.yaml"))
    if not files:
        _say_error(f"{experiments}: no experiment files (*.yaml)")
        raise typer.Exit(EXIT_BAD_INPUT)
    if out.exists() and not out.is_dir():
        _say_error(f"{out}: --out: is a file, not a folder of reports")
        raise typer.Exit(EXIT_BAD_INPUT)
    computed, cached, failed, codes = [], [], [], set()
    tally = counts([])
    started = time.monotonic()

    def ended(path: Path, folder: Path | None, error: SuspctlError | None, was_computed: bool,
              seconds: float) -> None:
        nonlocal tally
        if error is not None:
            _say_error(error)
            failed.append(path.name)
            codes.add(error.exit_code)
            return
        (computed if was_computed else cached).append(path.name)
        tally += counts(read_metrics(folder / "metrics.json").get("comparisons", []))
        if not quiet:
            n = len(computed) + len(cached) + len(failed)
            elapsed = time.monotonic() - started
            left = elapsed / n * (len(files) - n)
            err.print(f"  done in {_duration(seconds)}; {_duration(elapsed)} so far"
                      + (f", about {_duration(left)} left" if n < len(files) else ""),
                      highlight=False)

    if parts.kind == "serial":
        for i, path in enumerate(files, 1):
            if not quiet:
                err.print(f"[{i}/{len(files)}] {path}", markup=False, highlight=False)
            r = Reporter(quiet)
            t0 = time.monotonic()
            try:
                exp = load_experiment(path)
                folder = api.run(path, out=out / exp.name, cache_dir=cache_dir, force=force,
                                 notify=r.notify, progress=r.progress)
            except SuspctlError as e:
                ended(path, None, e, False, 0.0)
                continue
            ended(path, folder, None, r.computed > 0, time.monotonic() - t0)
    else:
        from suspctl.pipeline.folder import reproduce

        def done(outcome) -> None:
            if not quiet:
                n = len(computed) + len(cached) + len(failed) + 1
                err.print(f"[{n}/{len(files)}] {outcome.path}", markup=False,
                          highlight=False)
                r = Reporter(quiet)
                for stage, item, was_computed, seconds in outcome.said:
                    r.notify(stage, item, was_computed, seconds)
            ended(outcome.path, outcome.folder, outcome.error, outcome.computed,
                  outcome.seconds)

        try:
            reproduce(files, out, parts, cache_dir=cache_dir, force=force, done=done)
        except SuspctlError as e:  # the executor itself (an unreachable scheduler)
            _fail(e)
    try:
        index = write_index(out, _loaded(files),
                            None if force else Cache(cache_dir or api.default_cache_dir()))
    except OSError as e:
        _say_error(f"{out}: cannot write the index: {e.strerror}")
        codes.add(EXIT_COMPUTATION_FAILED)
        index = None
    typer.echo(f"{len(files)} experiments: {len(computed)} computed, {len(cached)} cached, "
               f"{len(failed)} failed" + (f" ({', '.join(failed)})" if failed else ""))
    typer.echo(counts_text(tally))
    if index is not None:
        typer.echo(f"open {index}")
    if codes:  # 2 when every failure was bad input
        raise typer.Exit(max(codes))


@app.command("list")
def list_experiments(
    experiments: Annotated[Path, typer.Option(help="Folder of experiment files.")] = Path("experiments"),
):
    """The experiments with their book sections and titles."""
    from suspctl.config.loader import load_experiment

    rows = []
    for path in sorted(experiments.glob("*.yaml")):
        try:
            e = load_experiment(path)
            rows.append((path.name, e.book_section, e.title))
        except SuspctlError as e:
            rows.append((path.name, "", f"(invalid: {e.reason.splitlines()[0]})"))
    _columns(["file", "section", "title"], rows)


def _columns(header: list[str], rows: list[tuple], right: tuple[int, ...] = ()) -> None:
    """Rows in columns as wide as their widest cell, those in ``right`` right-aligned."""
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    for row in [header, *rows]:
        typer.echo("  ".join(str(x).rjust(w) if j in right else str(x).ljust(w)
                             for j, (x, w) in enumerate(zip(row, widths))).rstrip())


def _size(n: float) -> str:
    """Bytes for people: "812 B", "3.4 kB", "409 MB"."""
    for unit in ("B", "kB", "MB", "GB"):
        if n < 1000 or unit == "GB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.3g} {unit}"
        n /= 1000


def _parse_size(text: str) -> int:
    """"500M", "2 GB", "10k", "1000" → bytes (powers of 1000, as :func:`_size` prints)."""
    import re

    m = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([kKMGT]?)B?\s*", text)
    if not m:
        raise ExperimentError(f"{text!r} is not a size (e.g. 500M, 2G, 10k, 1000)",
                              key="--max-size")
    return int(float(m.group(1)) * 1000 ** " KMGT".index(m.group(2).upper() or " "))


@cache_app.command("ls")
def cache_ls(cache_dir: CacheDir = None):
    """List the cache entries: stage, what they hold, date written, size."""
    from datetime import datetime

    from suspctl.cache import Cache
    from suspctl.pipeline.api import default_cache_dir

    entries = sorted(Cache(cache_dir or default_cache_dir()).entries(), key=lambda e: e.modified)
    _columns(["stage", "key", "written", "size", "item"],
             [(e.stage, e.key[:12], datetime.fromtimestamp(e.modified).strftime("%Y-%m-%d %H:%M"),
               _size(e.size), e.label or "—") for e in entries], right=(3,))
    typer.echo(f"{len(entries)} entries, {_size(sum(e.size for e in entries))}")


@cache_app.command("clean")
def cache_clean(
    cache_dir: CacheDir = None,
    older_than_days: Annotated[Optional[float], typer.Option(
        help="Remove only entries not written for this many days (≥ 0).")] = None,
    max_size: Annotated[Optional[str], typer.Option(
        help="Remove the oldest entries until the cache holds at most this much "
             "(e.g. 500M, 2G).")] = None,
):
    """Remove cache entries: all of them, the old ones, or the oldest beyond a size."""
    from suspctl.cache import Cache
    from suspctl.pipeline.api import default_cache_dir

    cache = Cache(cache_dir or default_cache_dir())
    try:
        if older_than_days is not None and not older_than_days >= 0:
            raise ExperimentError(f"must be a number ≥ 0, got {older_than_days:g}",
                                  key="--older-than-days")
        limit = None if max_size is None else _parse_size(max_size)
        n = cache.clean(older_than_days, max_bytes=limit)
    except SuspctlError as e:
        _fail(e)
    typer.echo(f"removed {n} entries; {_size(sum(e.size for e in cache.entries()))} left")


@app.command()
def diff(
    a: Annotated[Path, typer.Argument(help="metrics.json, report folder, or folder of reports.")],
    b: Annotated[Path, typer.Argument(help="The same kind as A.")],
    rtol: Annotated[float, typer.Option(help="Relative tolerance.")] = 1e-6,
    atol: Annotated[float, typer.Option(help="Absolute tolerance.")] = 1e-12,
    tolerances: Annotated[Optional[Path], typer.Option(
        help="YAML of per-quantity tolerances: 'pattern: {rtol: .., atol: ..}'.")] = None,
):
    """Compare two metrics files, report folders, or folders of reports; exit 1 if any differs.

    Each differing quantity is printed with both values and B's relative difference from A.
    Folders of reports compare the book's report of each experiment (reports/NAME/);
    copies and variants elsewhere are named and left out."""
    from suspctl.reporting.diff import compare, load_tolerances

    try:
        per_quantity = load_tolerances(tolerances) if tolerances else None
        differences, left_out = compare(a, b, rtol, atol, per_quantity)
    except SuspctlError as e:
        _fail(e)
    for d in differences:
        typer.echo(str(d))
    for folder in left_out:
        err.print(f"not compared (a copy or variant, not the book's report): {folder}",
                  highlight=False)
    typer.echo(f"{len(differences)} quantities differ")
    if differences:
        raise typer.Exit(EXIT_DIFFERS)


@app.command()
def compare(
    a: Annotated[Path, typer.Argument(help="Experiment YAML file, report folder or metrics.json.")],
    b: Annotated[Path, typer.Argument(help="The same kind as A.")],
    set_a: Annotated[Optional[list[str]], typer.Option(
        "--set-a", metavar="KEY.PATH=VALUE", help="Override a key of experiment A.")] = None,
    set_b: Annotated[Optional[list[str]], typer.Option(
        "--set-b", metavar="KEY.PATH=VALUE", help="Override a key of experiment B.")] = None,
    rtol: Annotated[float, typer.Option(
        help="Leave out metrics whose relative difference is at most this.")] = 0.0,
    cache_dir: CacheDir = None, quiet: Quiet = False,
):
    """Two experiments side by side: the inputs that differ, then every metric that differs
    with B's relative difference from A.

    Experiment files are evaluated (from the cache, or computed); reports are compared as
    they were written, their inputs as the report records them (model parameters and
    overrides)."""
    from suspctl.pipeline.compare import compare as side_by_side

    r = Reporter(quiet)
    try:
        found = side_by_side(a, b, rtol=rtol, cache_dir=cache_dir, overrides_a=set_a or [],
                             overrides_b=set_b or [], notify=r.notify, progress=r.progress)
    except SuspctlError as e:
        _fail(e)
    typer.echo(f"inputs: {len(found.inputs)} differ")
    for d in found.inputs:
        typer.echo(f"  {d}")
    typer.echo(f"metrics: {len(found.metrics)} of {found.compared} differ"
               + (f" by more than {rtol:g} (relative)" if rtol else ""))
    for d in found.metrics:
        typer.echo(f"  {d}")


@app.command()
def golden(
    reports: Annotated[Path, typer.Argument(help="Reports folder.")] = Path("reports"),
    target: Annotated[Path, typer.Argument(help="Golden folder.")] = Path("reports/golden"),
):
    """Make the reports' metrics the new golden metrics (review the git diff).

    Only the book's reports (reports/NAME/) are copied, less the quantities the tolerances
    file ignores."""
    from suspctl.reporting.diff import load_tolerances, write_golden

    tolerances = target / "tolerances.yaml"
    try:
        written = write_golden(reports, target,
                               load_tolerances(tolerances) if tolerances.exists() else None)
    except SuspctlError as e:
        _fail(e)
    typer.echo(f"wrote {len(written)} golden metrics files to {target}")


@app.command()
def check(
    reports: Annotated[Path, typer.Argument(help="Report folder, folder of reports, or "
                                                 "metrics.json.")] = Path("reports"),
):
    """Check the invariants every report must satisfy; exit 1 when any is violated.

    The invariants (README, "Reports"): LMIs hold, achieved norms within γ, norm
    cross-checks agree, published numbers reproduced or explained."""
    from suspctl.reporting.invariants import check_file, report_files

    try:
        files = report_files(reports)
    except SuspctlError as e:
        _fail(e)
    violations = [v for f in files for v in check_file(f)]
    for v in violations:
        typer.echo(str(v))
    typer.echo(f"{len(files)} reports checked: {len(violations)} violations")
    if violations:
        raise typer.Exit(EXIT_DIFFERS)


if __name__ == "__main__":  # python -m suspctl.cli
    app()
