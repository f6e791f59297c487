"""The typed schema of an experiment file (see README, "Experiment files")."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, PrivateAttr, ValidationError, field_validator, model_validator

from suspctl.config.monte_carlo import MonteCarloSpec
from suspctl.config.sweep import SweepSpec
from suspctl.limits import Limits
from suspctl.registry import CONTROLLERS, INPUTS, VEHICLES
from suspctl.section import Name, NonNegative, Positive, Section
from suspctl.vehicles.spec import parameters


class SimulationSpec(Section):
    dt: Positive = 1e-3
    """Integration / discretisation step (s)."""
    divergence_bound: Positive = 1e3
    """A plant state beyond this magnitude (SI units) stops the simulation as diverged."""
    engine: Literal["auto", "exact", "rk4"] = "auto"
    """exact: matrix-exponential discretisation of the linear(ised) closed loop; rk4: the
    fixed-step nonlinear engine; auto: exact for a linear model with a linear controller
    and an ideal actuator, rk4 otherwise."""
    initial_state: dict[str, float] = {}
    """Non-zero initial plant states by name (e.g. zc: 0.03, phi: 0.03 for Sect. 4.2)."""
    step_check: Positive | None = None
    """Verify the step: every run is repeated at dt/2 and must change no signal's RMS by
    more than this fraction (e.g. 0.005), or it stops as too coarse for its law: a stiff
    adaptive law can run stably and wrongly at a step its gains do not allow."""
    max_steps: Positive = 1.0e6
    """The most steps (duration / dt) a run may take: a longer one is refused before it
    starts, with what it would need (the book's longest runs take 6e4). Raise it to run
    longer ones; the RK4 engine takes about 0.1 ms a step on the half car."""
    max_memory: Positive = 2.0e9
    """The most memory (bytes) a run may take, estimated before it starts from its steps
    and the model's sizes (suspctl/simulation/budget.py)."""


class DerivedRatio(Section):
    """A quantity computed from two metrics: numerator / denominator (dotted metrics paths),
    e.g. the power ratio δ = P_f/P_e of Sect. 3.1.2."""

    name: Name
    numerator: str
    denominator: str
    note: str = ""


class EvaluationSpec(Section):
    band_hz: list[Positive] = [4.0, 8.0]
    """The finite band of Chs. 3 and 6 (Hz): human sensitivity to vertical vibration."""
    frequency_range_hz: list[Positive] = [0.1, 100.0]
    n_frequencies: int = Field(default=2000, ge=50, le=200000)
    psd_segment: Positive = 4.0
    """Welch segment length (s) for PSDs estimated from simulations."""
    derived: list[DerivedRatio] = []
    """Ratios of metrics, stored under ``derived.<name>`` (published rows may refer to them)."""
    pooled: dict[Name, Annotated[list[Name], Field(min_length=2)]] = {}
    """Groups of inputs (the seeds of one random road) over which every signal metric of
    a controller's runs is summarised — mean, sample standard deviation, min, max —
    under ``pooled.<group>.<controller>.<signal>.<metric>``."""
    windows: dict[Name, list[NonNegative]] = {}
    """Time windows [t0, t1] (s) over which every run's signal metrics are computed again,
    under ``runs.<c>.<run>.windows.<name>`` (the post-fault window of Sect. 6.3)."""

    @field_validator("windows")
    @classmethod
    def _windows(cls, v: dict[str, list[float]]) -> dict[str, list[float]]:
        for name, w in v.items():
            if len(w) != 2 or w[0] >= w[1]:
                raise ValueError(f"{name} must be [t0, t1] with t0 < t1")
        return v

    @field_validator("band_hz", "frequency_range_hz")
    @classmethod
    def _interval(cls, v: list[float]) -> list[float]:
        if len(v) != 2 or v[0] >= v[1]:
            raise ValueError("must be [low, high] with low < high")
        return v


Controllers = Annotated[list[Name], Field(min_length=1)]
Component = Annotated[str, Field(pattern=r"^[A-Za-z0-9_]+$", max_length=64)]
"""What may stand in one component of a metrics path (a name, a swept value)."""


class PlotSeries(Section):
    """One series of a metric plot: the values at the path ``y`` against those at ``x``,
    paired in order. A path is a dotted path into metrics.json, as in ``published:``; it
    resolves to a number or an array (nested lists, read in order), and a ``*`` component
    stands for every index of the list there (``…over_load_range.gain.*.0.2``: entry 3 of
    the gain at each load) or every key of the mapping (``sweep.points.*.values.h``: each
    point's h). Values that are None (a design's missing γ) are skipped."""

    label: str | None = None
    """Legend entry; ``{label}`` in it is replaced by the controller's label (with
    ``per_controller``). None: the controller's label with ``per_controller``, else the
    y path."""
    x: str = Field(min_length=1)
    """Path of the abscissae."""
    y: str = Field(min_length=1)
    """Path of the ordinates."""
    controllers: Controllers | None = None
    """One point per controller, ``{c}`` in x and y replaced by its name (both must be
    numbers there), the points joined in this order: γmin against h over a sweep."""
    per_controller: Controllers | None = None
    """One line per controller, ``{c}`` in x and y replaced by its name: ‖T1‖2 against λ
    for each λ̄. A controller whose design is infeasible and lacks the path is skipped."""
    per_key: list[Component] | None = Field(default=None, min_length=1)
    """One line per key, ``{k}`` in x, y and label replaced by it: a design's response
    from each wheel input w1…w4 (Fig. 7.8), a sweep point's curve (``lbar={k}``)."""

    @field_validator("x", "y")
    @classmethod
    def _whole_wildcards(cls, v: str) -> str:
        if any("*" in part and part != "*" for part in v.split(".")):
            raise ValueError("a * must be a whole path component (a.*.b)")
        return v

    @model_validator(mode="after")
    def _placeholders(self) -> "PlotSeries":
        if sum(bool(v) for v in (self.controllers, self.per_controller, self.per_key)) > 1:
            raise ValueError("give controllers (a point each), per_controller or per_key (a "
                             "line each), not both")
        if self.per_key and "{k}" not in self.x + self.y:
            raise ValueError("x or y must contain {k}, replaced by each key")
        if not self.per_key and "{k}" in self.x + self.y:
            raise ValueError("{k} needs per_key")
        uses_c = "{c}" in self.x + self.y
        if (self.controllers or self.per_controller) and not uses_c:
            raise ValueError("x or y must contain {c}, replaced by each controller's name")
        if not (self.controllers or self.per_controller) and uses_c:
            raise ValueError("{c} needs controllers or per_controller")
        if "{label}" in (self.label or "") and self.per_controller is None:
            raise ValueError("{label} in label needs per_controller")
        return self


class MetricPlot(Section):
    """A figure of metrics against a swept quantity (γmin against h, ‖T1‖2 against λ, the
    closed-loop poles), drawn from metrics.json as figures/plot_<name>.png. Within a
    series the lines (one per controller) take colours C0, C1, …; series are told apart
    by line style and marker, in order: solid ○, dashed ×, dotted △, dash-dot □."""

    name: Name
    """The figure's file name: figures/plot_<name>.png."""
    title: str = Field(min_length=1)
    caption: str = ""
    """What the numbers are, beyond their paths (which the caption lists), e.g. "computed
    for the closed loop at each λ, independently of the LMI"."""
    x_label: str | None = None
    """Axis label, with its unit. None: the first series' x path."""
    y_label: str | None = None
    """Axis label, with its unit. None: the first series' y path."""
    x_scale: Literal["linear", "log"] = "linear"
    """The abscissa's scale (log: a frequency axis, Fig. 7.8)."""
    kind: Literal["line", "scatter"] = "line"
    """line: each series' points joined, with a marker at each; scatter: markers only
    (the poles: x the real parts, y the imaginary parts)."""
    x_lines: list[float] = []
    """Vertical reference lines at these abscissae (the strip −38 < Re s < −2)."""
    y_lines: list[float] = []
    """Horizontal reference lines at these ordinates (a ratio's limit 1)."""
    published: bool = False
    """Overlay as markers labelled "published" every ``published:`` value whose quantity
    is the y path of a plotted point; an error if there is none."""
    series: list[PlotSeries] = Field(min_length=1)


class ReportSpec(Section):
    figure_controllers: list[Name] | None = None
    """The controllers the figures draw (the tables show all); None: all. For experiments
    that sweep many designs (Table 2.3, Table 6.2)."""
    separate_responses: bool = False
    """Draw each controller's time responses in a figure of its own as well, on its own
    scales (Figs. 7.2–7.7 stack S1, S2, S3 so: S3's heave is a thousandth of S1's)."""
    plots: list[MetricPlot] = []
    """Metric plots, drawn after the other figures (see :class:`MetricPlot`)."""
    spectra: list[str] = []
    """Signals (by name, e.g. heave) whose single-sided amplitude spectrum is drawn for every
    input (Fig. 4.4)."""

    @field_validator("plots")
    @classmethod
    def _unique_names(cls, v: list[MetricPlot]) -> list[MetricPlot]:
        names = [p.name for p in v]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise ValueError(f"two plots are named {repeated[0]!r}")
        return v


class PublishedValue(Section):
    """One number the book publishes, paired in the report with the pipeline's value."""

    quantity: str = Field(min_length=1)
    """Dotted path into metrics.json, e.g. ``runs.passive.bump.body_acc.rms``."""
    value: float
    """The book's number (finite, like every number of an experiment: a NaN would also
    make metrics.json invalid JSON)."""
    source: str = ""
    """Where the book gives it (table, equation, page)."""
    rtol: Positive = 0.05
    """Relative difference within which the number counts as reproduced."""
    information: bool = False
    """Shown for information, not a verdict: a number the scenario does not determine
    (an entry of a gain when the optimum is not unique)."""
    note: str = ""


class ClaimCheck(Section):
    """One comparison a claim rests on: the metric at ``left`` against ``scale`` times the
    metric (a path) or number at ``right``."""

    left: str = Field(min_length=1)
    """Dotted path into metrics.json, as in ``published:``."""
    op: Literal["<", "<=", ">", ">="]
    right: str | float
    """A path, or a number (a limit: 1 for a ratio)."""
    scale: Positive = 1.0
    """``right`` is multiplied by it ("almost as good": left ≤ 1.1 × right)."""


class Claim(Section):
    """A statement of the book's text, checked on the runs: it holds when every check does."""

    statement: str = Field(min_length=1)
    source: str = ""
    """Where the text makes it."""
    checks: list[ClaimCheck] = Field(min_length=1)
    note: str = ""
    """What a reader should know: why it does or does not hold here."""


class Experiment(Section):
    name: Name
    title: str = Field(min_length=1)
    book_section: str = ""
    description: str = ""
    vehicle: VEHICLES.union()
    limits: Limits = Limits()
    controllers: dict[Name, CONTROLLERS.union()] = Field(min_length=1)
    inputs: dict[Name, INPUTS.union()] = Field(min_length=1)
    simulation: SimulationSpec = SimulationSpec()
    evaluation: EvaluationSpec = EvaluationSpec()
    report: ReportSpec = ReportSpec()
    variants: dict[Name, dict[str, float]] = {}
    """Vehicles to run besides the nominal one, as overrides of vehicle.params (the loads
    λ of Sect. 2.2, the polytope vertices of Sect. 6.2): every controller runs every input
    on each, under the run key input@variant."""
    published: list[PublishedValue] = []
    claims: list[Claim] = []
    """Statements of the text, checked on this experiment's metrics (see :class:`Claim`)."""
    sweep: SweepSpec | None = None
    """Keys of this experiment swept over values, each point the experiment with its values
    set (see :mod:`suspctl.config.sweep`); the results under ``sweep`` in metrics.json."""
    monte_carlo: MonteCarloSpec | None = None
    """Vehicle parameters drawn at random, every controller's nominal design run on each
    sample (see :mod:`suspctl.config.monte_carlo`); the results under ``monte_carlo``."""
    _data: dict | None = PrivateAttr(default=None)
    """The mapping this experiment was validated from (set by the loader)."""

    def data(self) -> dict:
        """The mapping it was validated from, as written (values that validation derives,
        such as a design's period taken from its actuator, not filled in), so that a sweep
        point's override is applied where the file has it; its dump when it was not loaded."""
        return self._data if self._data is not None else self.model_dump()

    def run_keys(self) -> list[tuple[str, str | None, str]]:
        """(input, variant, run key) of every run of a controller: each input on the nominal
        vehicle (key: the input's name) and on each variant (key: input@variant)."""
        out = []
        for r in self.inputs:
            out.append((r, None, r))
            out += [(r, v, f"{r}@{v}") for v in self.variants]
        return out

    @model_validator(mode="after")
    def _samples_are_vehicles(self) -> "Experiment":
        mc = self.monte_carlo
        if mc is None:
            return self
        known = {p.name for p in parameters(self.vehicle.vehicle)}
        unknown = sorted(set(mc.parameters) - known)
        if unknown:
            raise ValueError(f"monte_carlo.parameters.{unknown[0]} is not a parameter of "
                             f"{self.vehicle.model} ({', '.join(sorted(known))})")
        missing = sorted(set(mc.controllers or []) - set(self.controllers))
        if missing:
            raise ValueError(f"monte_carlo.controllers: no controller {missing[0]!r}")
        params = type(self.vehicle.params)
        for batch in mc.batches():
            for sample in batch:
                try:
                    params.model_validate({**self.vehicle.params.model_dump(), **sample})
                except ValidationError as e:
                    err = e.errors(include_url=False)[0]
                    raise ValueError(f"monte_carlo.parameters.{err['loc'][0]}: a sample "
                                     f"draws {sample[err['loc'][0]]:g}: {err['msg']} (make "
                                     "the distribution truncated)") from None
        return self

    @model_validator(mode="after")
    def _sweep_controllers(self) -> "Experiment":
        sweep = self.sweep
        if sweep is None or sweep.controllers is None:
            return self
        missing = sorted(set(sweep.controllers) - set(self.controllers))
        if missing:
            raise ValueError(f"sweep.controllers: no controller {missing[0]!r}")
        for i, p in enumerate(sweep.parameters):
            for key in p.keys:
                parts = key.split(".")
                if parts[0] == "controllers" and len(parts) > 1 \
                        and parts[1] not in sweep.controllers:
                    raise ValueError(f"sweep.parameters.{i}.key: {key} sets controller "
                                     f"{parts[1]!r}, which sweep.controllers leaves out of "
                                     "the points")
        return self

    @model_validator(mode="after")
    def _variants_are_parameters(self) -> "Experiment":
        params = type(self.vehicle.params)
        known = {p.name for p in parameters(self.vehicle.vehicle)}
        for name, overrides in self.variants.items():
            unknown = set(overrides) - known
            if unknown:
                raise ValueError(f"variants.{name}.{sorted(unknown)[0]} is not a parameter "
                                 f"of {self.vehicle.model}")
            try:
                params.model_validate({**self.vehicle.params.model_dump(), **overrides})
            except ValidationError as e:
                err = e.errors(include_url=False)[0]
                raise ValueError(f"variants.{name}.{err['loc'][0]}: {err['msg']}") from None
        return self

    @model_validator(mode="after")
    def _figure_controllers_exist(self) -> "Experiment":
        unknown = set(self.report.figure_controllers or []) - set(self.controllers)
        if unknown:
            raise ValueError(f"report.figure_controllers: no controller {sorted(unknown)[0]!r}")
        return self

    @model_validator(mode="after")
    def _pooled_inputs_exist(self) -> "Experiment":
        for group, names in self.evaluation.pooled.items():
            unknown = sorted(set(names) - set(self.inputs))
            if unknown:
                raise ValueError(f"evaluation.pooled.{group}: no input {unknown[0]!r}")
        return self

    @model_validator(mode="after")
    def _steps_fit(self) -> "Experiment":
        for name, spec in self.inputs.items():
            if spec.duration < 10 * self.simulation.dt:
                raise ValueError(f"inputs.{name}.duration is shorter than 10 time steps")
        return self
