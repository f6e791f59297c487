"""PDF pages: a heading stays with what follows it, and a table taller than a page starts
on the page of its heading instead of leaving that page blank."""

from __future__ import annotations

import re

from suspctl.reporting import document as d
from suspctl.reporting import pdf


def _pages(doc: d.Document) -> int:
    return len(re.findall(rb"/Type /Page\b(?!s)", pdf.render_pdf(doc, {})))


def _table(rows: int) -> d.Table:
    return d.Table(["run", "value (m)"], [[f"run {i}", f"{i / 7:.4g}"] for i in range(rows)],
                   "values")


def _rows_on_a_page() -> int:
    """How many rows of :func:`_table` one page holds (its second page starts there)."""
    n = 10
    while _pages(_doc(n, lead=False)) == 1:
        n += 10
    return n


def _doc(rows: int, lead: bool = True) -> d.Document:
    doc = d.Document("pages")
    if lead:
        doc.add(d.Paragraph("A short introduction. " * 5))
    doc.add(d.Heading("A long table"), _table(rows))
    return doc


def test_a_table_taller_than_a_page_starts_below_its_heading():
    per_page = _rows_on_a_page()
    # one and a half pages of rows after a short paragraph: two pages, not three with the
    # first holding the paragraph alone
    assert _pages(_doc(per_page * 3 // 2)) == 2


def test_a_short_table_that_does_not_fit_moves_whole_with_its_heading():
    per_page = _rows_on_a_page()
    doc = d.Document("pages")
    doc.add(_table(per_page - 12))  # most of page 1
    doc.add(d.Heading("Then"), _table(8))  # fits on no page but the next one
    assert _pages(doc) == 2
