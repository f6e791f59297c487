"""suspctl export: every run's time series (CSV, .mat) with its units, and every linear
design's closed loop as a python-control StateSpace that is the loop the certificate
checked."""

from __future__ import annotations

import csv

import control
import numpy as np
import scipy.io
from typer.testing import CliRunner

from suspctl.cli import app
from suspctl.errors import EXIT_BAD_INPUT
from suspctl.pipeline import api
from suspctl.pipeline.export import closed_loops, export

runner = CliRunner()


def test_the_csv_of_a_run_is_its_time_series_with_units(small_file, tmp_path):
    cache = tmp_path / "cache"
    files = export(small_file, tmp_path / "out", cache_dir=cache)
    runs = api.simulate(small_file, cache_dir=cache)
    expected = {f"{c}__{k}.csv" for c, by_key in runs.items() for k in by_key}
    assert {f.name for f in files if f.parent.name == "runs"} == expected
    with open(tmp_path / "out" / "runs" / "active__bump.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, values = rows[0], np.array(rows[1:], dtype=float)
    assert header[:3] == ["t (s)", "road_z (m)", "road_zdot (m/s)"]
    assert "body_acc (m/s²)" in header and "force (N)" in header
    run = runs["active"]["bump"]
    np.testing.assert_array_equal(values[:, 0], run.t)
    np.testing.assert_array_equal(values[:, header.index("body_acc (m/s²)")],
                                  run.signals["body_acc"])


def test_a_closed_loop_is_the_one_its_certificate_checked(small_file, tmp_path):
    cache = tmp_path / "cache"
    loops = closed_loops(small_file, cache_dir=cache)
    certificate = api.evaluate(small_file, cache_dir=cache).controllers["active"].certificate
    loop = loops["active"]
    assert isinstance(loop, control.StateSpace)
    assert loop.output_labels[0] == "body_acc" and loop.input_labels == ["w"]
    poles = np.sort_complex(loop.poles())
    np.testing.assert_allclose(poles, np.sort_complex(
        np.array(certificate.poles_real) + 1j * np.array(certificate.poles_imag)), rtol=1e-9)
    body = loop[loop.output_labels.index("body_acc"), 0]
    assert np.isclose(control.linfnorm(body)[0], certificate.hinf["slicot"], rtol=1e-6)


def test_the_mat_files_hold_the_same_numbers(small_file, tmp_path):
    cache = tmp_path / "cache"
    export(small_file, tmp_path / "out", "mat", cache_dir=cache)
    runs = scipy.io.loadmat(tmp_path / "out" / "runs.mat", simplify_cells=True)
    run = api.simulate(small_file, cache_dir=cache)["active"]["road"]
    np.testing.assert_array_equal(runs["active__road"]["stroke"], run.signals["stroke"])
    assert runs["active__road"]["units"]["stroke"] == "m"
    loops = scipy.io.loadmat(tmp_path / "out" / "closed_loops.mat", simplify_cells=True)
    np.testing.assert_array_equal(loops["active"]["A"],
                                  closed_loops(small_file, cache_dir=cache)["active"].A)
    assert list(loops["active"]["inputs"]) == ["w"]


def test_the_command_writes_where_asked_and_refuses_an_unknown_format(small_file, tmp_path):
    args = ["export", str(small_file), "--cache-dir", str(tmp_path / "cache"), "-q"]
    done = runner.invoke(app, args + ["--out", str(tmp_path / "x")])
    assert done.exit_code == 0 and f"in {tmp_path / 'x'}" in done.stdout
    bad = runner.invoke(app, args + ["--format", "xlsx"])
    assert bad.exit_code == EXIT_BAD_INPUT and "--format" in bad.stderr
