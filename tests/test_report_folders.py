"""Reports that are not the book's (a --set variant, a copy written elsewhere under
reports/) sit beside the book's without replacing, duplicating or breaking anything; and
the command line says what it does (help, version, cache listing, diff values)."""

from __future__ import annotations

import json
import re
from pathlib import Path

from typer.testing import CliRunner

from quick_figures import quick_figures  # noqa: F401 (fixture)
from suspctl.cli import app

runner = CliRunner()


def _run(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_variants_and_copies_are_listed_apart_and_left_out_of_comparisons(small_file):
    assert _run("run", small_file).exit_code == 0
    assert _run("run", small_file, "--set", "vehicle.params.ms=400").exit_code == 0
    assert _run("run", small_file, "--out", "reports/mine").exit_code == 0
    from suspctl.reporting.index import write_index

    html = write_index(Path("reports")).read_text().replace("<wbr>", "")  # as shown
    experiments = html.split("Variants and copies")[0]
    assert experiments.count('href="small/index.html"') == 1
    assert 'href="mine/index.html"' in html
    assert 'href="variants/small/vehicle.params.ms=400/index.html"' in html
    assert "vehicle.params.ms = 400" in html
    same = _run("diff", "reports", "reports")
    assert same.exit_code == 0 and "0 quantities differ" in same.stdout
    assert "not compared" in same.stderr and "mine" in same.stderr
    assert _run("golden", "reports", "g").exit_code == 0
    assert sorted(p.parent.name for p in Path("g").glob("*/metrics.json")) == ["small"]
    mixed = _run("diff", "reports/small/metrics.json", "reports")
    assert mixed.exit_code == 2 and "folder of reports" in mixed.stderr


def test_diff_prints_values_to_the_digits_that_differ_and_the_relative_difference(small_file):
    _run("run", small_file)
    a = Path("reports/small/metrics.json")
    m = json.loads(a.read_text())
    rms = m["runs"]["active"]["bump"]["body_acc"]["rms"]
    m["runs"]["active"]["bump"]["body_acc"]["rms"] = rms * (1 + 2e-6)
    Path("b.json").write_text(json.dumps(m))
    out = _run("diff", a, "b.json").stdout
    line = next(x for x in out.splitlines() if "body_acc.rms" in x)
    shown = re.findall(r"([\d.e+-]+) → ([\d.e+-]+) \(\+([\d.e-]+) %\)", line)
    assert shown and shown[0][0] != shown[0][1] and len(shown[0][0]) <= 10
    assert abs(float(shown[0][2]) - 2e-4) < 1e-5


def test_help_version_and_the_cache(small_file):
    help_text = " ".join(_run("run", "--help").stdout.replace("│", " ").split())
    assert "[default: .suspctl/cache]" in help_text and "--no-force" in help_text
    assert "<bool>" not in help_text.split("--help")[0]
    assert re.fullmatch(r"suspctl \S+\n", _run("--version").stdout)
    _run("run", small_file)
    listing = _run("cache", "ls").stdout
    assert "exp: active × bump" in listing and re.search(r"\d{4}-\d\d-\d\d \d\d:\d\d", listing)
    assert re.search(r"\d+(\.\d+)? (B|kB|MB)", listing)
    assert _run("cache", "clean", "--older-than-days", "-1").exit_code == 2
    total = int(re.search(r"(\d+) entries", listing)[1])
    cleaned = _run("cache", "clean", "--max-size", "1k")
    assert cleaned.exit_code == 0
    left = int(re.search(r"(\d+) entries", _run("cache", "ls").stdout)[1])
    assert 0 <= left < total
