"""The index's PDF is kept in the artifact cache under the hash of its document: written
again from the cache while the reports below are unchanged, laid out anew as soon as one
changes, and always laid out without a cache. The figures are drawn as one pixel
(quick_figures.py): no test here reads them."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from quick_figures import quick_figures  # noqa: F401 (fixture)
from suspctl.cache import Cache
from suspctl.pipeline import api
from suspctl.reporting import index, pdf


@pytest.fixture
def reports(small_file) -> Path:
    api.run(small_file, out="reports/small")
    return Path("reports")


def _laid_out(monkeypatch) -> list[int]:
    """Counts the layouts of the index's PDF from here on (each call of render_pdf)."""
    calls: list[int] = []
    render = pdf.render_pdf

    def counted(doc, folder):
        calls.append(1)
        return render(doc, folder)

    monkeypatch.setattr(pdf, "render_pdf", counted)
    return calls


def test_an_unchanged_index_is_written_from_the_cache(reports, monkeypatch):
    cache = Cache("index_cache")
    index.write_index(reports, cache=cache)
    first = (reports / "report.pdf").read_bytes()
    (reports / "report.pdf").unlink()
    calls = _laid_out(monkeypatch)
    index.write_index(reports, cache=cache)
    assert calls == [] and (reports / "report.pdf").read_bytes() == first
    assert [e.label for e in cache.entries() if e.stage == "index"] == [f"index of {reports}"]


def test_a_changed_report_lays_the_index_out_again(reports, monkeypatch):
    cache = Cache("index_cache")
    index.write_index(reports, cache=cache)
    first = (reports / "report.pdf").read_bytes()
    metrics = reports / "small" / "metrics.json"
    m = json.loads(metrics.read_text())
    m["title"] = "Another title"
    metrics.write_text(json.dumps(m))
    calls = _laid_out(monkeypatch)
    index.write_index(reports, cache=cache)
    assert calls == [1] and (reports / "report.pdf").read_bytes() != first
    assert "Another title" in (reports / "index.html").read_text()


def test_without_a_cache_the_index_is_laid_out_every_time(reports, monkeypatch):
    calls = _laid_out(monkeypatch)
    index.write_index(reports)
    index.write_index(reports)
    assert calls == [1, 1]
