"""Metric plots (report.plots): the schema, the values read from metrics.json, skipped
missing values, the published overlay, byte-reproducible PNGs, errors naming the key,
and the Sect. 2.2 check's per-load gains and poles they draw."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from suspctl.cli import app
from suspctl.config.loader import load_experiment
from suspctl.config.schema import MetricPlot, PublishedValue
from suspctl.controllers.load_dependent import LoadDependentGain
from suspctl.errors import EXIT_BAD_INPUT, ExperimentError
from suspctl.reporting import figures
from suspctl.reporting.metric_plots import resolve_plot
from suspctl.synthesis.lmi.constant_gain_h2 import ConstantGainH2Spec
from suspctl.synthesis.lmi.load_dependent import LoadDependentH2Spec
from test_load_dependent import design, vary

runner = CliRunner()

METRICS = {"controllers": {
    "h5": {"label": "h = 5 ms", "status": "optimal", "gamma": 8.4, "design": {"period": 0.005}},
    "h10": {"label": "h = 10 ms", "status": "given", "gamma": None,
            "design": {"period": 0.01}},
    "h15": {"label": "h = 15 ms", "status": "optimal", "gamma": 9.8,
            "design": {"period": 0.015}},
    "ld": {"label": "Load-dependent", "status": "optimal", "gamma": 2.7,
           "lmi": {"check": {"load": np.array([-64.0, 0.0, 64.0]), "h2": [2.5, 2.0, None],
                             "gain": [np.array([[1.0, 2.0, 3.0]]), np.array([[4.0, 5.0, 6.0]]),
                                      np.array([[7.0, 8.0, 9.0]])]}}},
    "cg": {"label": "Constant gain", "status": "infeasible", "gamma": None, "lmi": {}},
}}


def plot(**kw) -> MetricPlot:
    return MetricPlot.model_validate({"name": "p", "title": "A plot", **kw})


def gamma_series(controllers, label="sweep") -> dict:
    return {"label": label, "controllers": controllers, "x": "controllers.{c}.design.period",
            "y": "controllers.{c}.gamma"}


def test_one_point_per_controller_skips_missing_values():
    resolved = resolve_plot(METRICS, plot(series=[gamma_series(["h5", "h10", "h15"])]), [],
                            "report.plots.0")
    (line,) = resolved.lines
    np.testing.assert_array_equal(line.x, [0.005, 0.015])
    np.testing.assert_array_equal(line.y, [8.4, 9.8])
    assert line.label == "sweep"
    assert "Not drawn: h10 (no value)" in resolved.caption
    assert "metrics.json" not in resolved.caption and "{c}" not in resolved.caption


def test_a_line_per_controller_with_wildcards_skips_infeasible_designs():
    series = {"per_controller": ["ld", "cg"], "label": "{label}, K3",
              "x": "controllers.{c}.lmi.check.load", "y": "controllers.{c}.lmi.check.gain.*.0.2"}
    resolved = resolve_plot(METRICS, plot(series=[series]), [], "report.plots.0")
    (line,) = resolved.lines
    assert line.label == "Load-dependent, K3"
    np.testing.assert_array_equal(line.y, [3.0, 6.0, 9.0])
    assert "cg (infeasible)" in resolved.caption
    h2 = {**series, "y": "controllers.{c}.lmi.check.h2", "per_controller": ["ld"]}
    (line,) = resolve_plot(METRICS, plot(series=[h2]), [], "k").lines
    np.testing.assert_array_equal(line.x, [-64.0, 0.0])  # the None at λ = 64 is dropped


def test_a_usable_design_missing_the_path_is_an_error_naming_the_key():
    series = [gamma_series(["h5"]), gamma_series(["h15"]) | {"y": "controllers.{c}.gama"}]
    with pytest.raises(ExperimentError) as e:
        resolve_plot(METRICS, plot(series=series), [], "report.plots.3")
    assert e.value.key == "report.plots.3.series.1.y"
    assert "'controllers.h15.gama'" in e.value.reason and "'gama'" in e.value.reason
    with pytest.raises(ExperimentError, match="no controller 'h99'") as e:
        resolve_plot(METRICS, plot(series=[gamma_series(["h99"])]), [], "report.plots.0")
    assert e.value.key == "report.plots.0.series.0.controllers"
    mismatch = {"x": "controllers.ld.lmi.check.load", "y": "controllers.ld.lmi.check.gain"}
    with pytest.raises(ExperimentError, match="x has 3 values, y 9"):
        resolve_plot(METRICS, plot(series=[mismatch]), [], "k")
    with pytest.raises(ExperimentError, match="is not a number"):
        resolve_plot(METRICS, plot(series=[{"x": "controllers.h5.design.period",
                                            "y": "controllers.h5.label"}]), [], "k")


def test_published_values_are_overlaid_where_a_point_reads_their_quantity():
    book = [PublishedValue(quantity="controllers.h15.gamma", value=9.7879, source="Table 6.2"),
            PublishedValue(quantity="controllers.h10.gamma", value=8.6758),
            PublishedValue(quantity="controllers.ld.gamma", value=2.7256)]
    spec = plot(series=[gamma_series(["h5", "h10", "h15"])], published=True)
    resolved = resolve_plot(METRICS, spec, book, "report.plots.0")
    assert resolved.published == [(0.015, 9.7879)]  # h10 has no point to mark
    assert "Markers 'published': the book's values (Table 6.2)" in resolved.caption
    with pytest.raises(ExperimentError) as e:
        resolve_plot(METRICS, plot(series=[gamma_series(["h5"])], published=True), book,
                     "report.plots.0")
    assert e.value.key == "report.plots.0.published"


def test_png_is_byte_reproducible_and_depends_on_the_data():
    spec = plot(series=[gamma_series(["h5", "h15"])], published=True, x_lines=[0.01],
                y_lines=[9.0], x_label="h (s)", y_label="γmin")
    book = [PublishedValue(quantity="controllers.h5.gamma", value=8.3651)]
    first = figures.metric_plot(resolve_plot(METRICS, spec, book, "k"))
    assert first.startswith(b"\x89PNG")
    assert figures.metric_plot(resolve_plot(METRICS, spec, book, "k")) == first
    scatter = spec.model_copy(update={"kind": "scatter"})
    assert figures.metric_plot(resolve_plot(METRICS, scatter, book, "k")) != first


@pytest.mark.parametrize("mutate, key, reason", [
    (lambda p: p.update(colour="red"), "report.plots.0.colour", "unknown key"),
    (lambda p: p["series"][0].update(y="controllers.{c}.gain.*0"), "report.plots.0.series.0.y",
     "whole path component"),
    (lambda p: p["series"][0].pop("controllers"), "report.plots.0.series.0",
     "{c} needs controllers"),
    (lambda p: p["series"][0].update(per_controller=["active"]), "report.plots.0.series.0",
     "not both"),
    (lambda p: p.update(kind="bar"), "report.plots.0.kind", "'line' or 'scatter'"),
    (lambda p: p.update(series=[]), "report.plots.0.series", "at least 1 item"),
])
def test_schema_rejects_bad_plots(write_experiment, small_data, mutate, key, reason):
    entry = {"name": "h2", "title": "H2", "series": [
        {"controllers": ["passive", "active"], "x": "controllers.{c}.certificate.max_real_part",
         "y": "controllers.{c}.certificate.h2.gramian"}]}
    small_data["report"] = {"plots": [entry]}
    assert load_experiment(write_experiment(small_data)).report.plots[0].name == "h2"
    mutate(entry)
    with pytest.raises(ExperimentError) as e:
        load_experiment(write_experiment(small_data))
    assert e.value.key == key and reason in e.value.reason


def test_plot_names_are_unique(write_experiment, small_data):
    entry = {"name": "h2", "title": "H2",
             "series": [{"x": "controllers.active.gamma", "y": "controllers.active.gamma"}]}
    small_data["report"] = {"plots": [entry, entry]}
    with pytest.raises(ExperimentError, match="two plots are named 'h2'"):
        load_experiment(write_experiment(small_data))


def _snapshot(root: Path) -> dict[str, bytes]:
    return {str(p): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def test_report_draws_the_plot_and_a_bad_path_leaves_cache_and_report(write_experiment,
                                                                      small_data, tmp_path):
    series = {"label": "poles", "per_controller": ["passive", "active"],
              "x": "controllers.{c}.certificate.poles_real",
              "y": "controllers.{c}.certificate.poles_imag"}
    small_data["report"] = {"plots": [{"name": "poles", "title": "Closed-loop poles",
                                       "kind": "scatter", "x_lines": [-2], "series": [series]}]}
    path = write_experiment(small_data)
    result = runner.invoke(app, ["run", str(path)])
    assert result.exit_code == 0, result.stderr
    assert (Path("reports/small/figures/plot_poles.png")).read_bytes().startswith(b"\x89PNG")
    html = Path("reports/small/index.html").read_text()
    assert 'src="figures/plot_poles.png"' in html and "Closed-loop poles." in html
    cache, report = _snapshot(tmp_path / "cache"), _snapshot(Path("reports"))
    series["y"] = "controllers.{c}.certificate.poles_imaginary"
    small_data["inputs"]["bump"]["amplitude"] = 0.07  # new simulations would be cached
    result = runner.invoke(app, ["run", str(write_experiment(small_data))])
    assert result.exit_code == EXIT_BAD_INPUT
    assert f"{path}: report.plots.0.series.0.y:" in result.stderr
    assert "poles_imaginary" in result.stderr and "Traceback" not in result.stderr
    assert _snapshot(tmp_path / "cache") == cache
    assert _snapshot(Path("reports")) == report


@pytest.mark.parametrize("cls", [LoadDependentH2Spec, ConstantGainH2Spec])
def test_load_range_check_records_the_gain_and_poles_at_each_load(cls):
    a = design(cls, 64, check_points=5)
    law = LoadDependentGain.stored(a.law.parameters)
    check = a.lmi.checks["over_load_range"]
    np.testing.assert_array_equal(check["load"], [-64, -32, 0, 32, 64])
    assert len(check["gain"]) == len(check["poles_real"]) == len(check["poles_imag"]) == 5
    for lam, K, re, im in zip(check["load"], check["gain"], check["poles_real"],
                              check["poles_imag"]):
        np.testing.assert_array_equal(K, law.at(320.0 + lam).Dc)
        p = vary(ms=320.0 + lam)
        poles = np.sort_complex(np.linalg.eigvals(p.A + p.B @ K))
        np.testing.assert_allclose(re + 1j * im, poles, rtol=1e-9)
        assert np.max(re) == pytest.approx(check["max_real_part"][list(check["load"]).index(lam)])
    varies = not np.allclose(check["gain"][0], check["gain"][-1], rtol=1e-6)
    assert varies == (cls is LoadDependentH2Spec)  # constant gain: one K at every load


def test_per_key_series_draw_one_line_per_key_on_a_log_axis():
    """{k} needs per_key and per_key needs {k}; each key gives one line, labelled by it."""
    from suspctl.config.schema import MetricPlot, PlotSeries
    from suspctl.reporting.metric_plots import resolve_plot

    with pytest.raises(ValueError, match="needs per_key"):
        PlotSeries(x="a.x", y="a.{k}")
    with pytest.raises(ValueError, match="must contain"):
        PlotSeries(x="a.x", y="a.y", per_key=["w1"])
    metrics = {"controllers": {}, "a": {"x": [1.0, 10.0], "w1": [3.0, 2.0], "w2": [1.0, 0.5]}}
    spec = MetricPlot(name="p", title="T", x_scale="log",
                      series=[PlotSeries(label="from {k}", x="a.x", y="a.{k}",
                                         per_key=["w1", "w2"])])
    plot = resolve_plot(metrics, spec, [], "report.plots.0")
    assert [line.label for line in plot.lines] == ["from w1", "from w2"]
    assert [line.colour for line in plot.lines] == [0, 1]
    assert plot.lines[1].y.tolist() == [1.0, 0.5]


def test_a_sweeps_points_are_drawn_by_wildcard_and_per_key_skipping_infeasible_designs():
    """γ against h over every point (a * over the points' mapping), and a curve per point
    of λ̄ that skips the point whose design is infeasible and lacks the path."""
    point = lambda v, status, h2: {"values": {"lbar": v}, "controllers": {  # noqa: E731
        "cg": {"status": status, "gamma": None if h2 is None else 2.0 + v / 100,
               "lmi": {} if h2 is None else {"check": {"load": [-v, v], "h2": h2}}}}}
    metrics = {"controllers": {}, "sweep": {"points": {
        "lbar=32": point(32, "optimal", [1.0, 1.1]), "lbar=64": point(64, "optimal", [1.2, 1.3]),
        "lbar=144": point(144, "infeasible", None)}}}
    gamma = {"x": "sweep.points.*.values.lbar", "y": "sweep.points.*.controllers.cg.gamma"}
    (line,) = resolve_plot(metrics, plot(series=[gamma]), [], "k").lines
    np.testing.assert_array_equal(line.x, [32, 64])
    curves = {"label": "λ̄ = {k} kg", "per_key": ["32", "64", "144"],
              "x": "sweep.points.lbar={k}.controllers.cg.lmi.check.load",
              "y": "sweep.points.lbar={k}.controllers.cg.lmi.check.h2"}
    resolved = resolve_plot(metrics, plot(series=[curves]), [], "k")
    assert [line.label for line in resolved.lines] == ["λ̄ = 32 kg", "λ̄ = 64 kg"]
    assert "λ̄ = 144 kg (infeasible)" in resolved.caption
    metrics["sweep"]["points"]["lbar=144"]["controllers"]["cg"]["status"] = "optimal"
    with pytest.raises(ExperimentError, match="no 'check'"):
        resolve_plot(metrics, plot(series=[curves]), [], "k")
