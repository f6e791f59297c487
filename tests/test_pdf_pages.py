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


def _exactly_on_a_page() -> int:
    """The most rows of :func:`_table` one page holds."""
    n = _rows_on_a_page() - 10
    while _pages(_doc(n + 1, lead=False)) == 1:
        n += 1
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


def test_long_lists_and_paragraphs_run_on():
    doc = d.Document("pages")
    doc.add(d.Paragraph("A short introduction."))
    doc.add(d.Heading("Decisions"), d.Bullets([f"decision {i}: " + "a reason " * 30
                                                for i in range(30)]))
    doc.add(d.Paragraph("A long paragraph. " * 600))
    assert pdf.render_pdf(doc, {}).startswith(b"%PDF")


def test_a_figure_shrinks_into_the_room_left_rather_than_leave_it_blank():
    fig = pdf._Figure([pdf.Paragraph("Figures")], _image(), pdf.Paragraph("a caption"))
    w, h = fig.full
    assert fig.wrap(500, 2 * h)[1] > h  # room: full size
    assert fig.image.drawHeight == h
    _, got = fig.wrap(500, 0.85 * h)  # a little short: shrunk to fit
    assert got <= 0.85 * h and fig.image.drawHeight < h
    assert fig.image.drawWidth / fig.image.drawHeight == w / h
    assert fig.wrap(500, 0.3 * h)[1] > 0.3 * h  # far too short: full size, next page
    assert fig.image.drawHeight == h and fig.split(500, 0.3 * h) == []


def _image():
    import io

    from PIL import Image

    buf = io.BytesIO()
    Image.new("RGB", (400, 300), "white").save(buf, format="PNG")
    img = pdf.figure_image(buf.getvalue())
    img.drawWidth, img.drawHeight = 400.0, 300.0
    return img


def test_a_document_of_figures_renders():
    import io

    from PIL import Image

    buf = io.BytesIO()
    Image.new("RGB", (700, 900), "white").save(buf, format="PNG")
    doc = d.Document("figures")
    doc.add(d.Heading("Figures"))
    for i in range(3):
        doc.add(d.Figure(f"f{i}.png", f"figure {i}"))
    assert pdf.render_pdf(doc, {f"f{i}.png": buf.getvalue() for i in range(3)}).startswith(b"%PDF")


def _placed(doc: d.Document, monkeypatch) -> list[tuple[str, int]]:
    """(what, page) of each paragraph (its text) and table ("table") as laid out."""
    placed = []

    class Recording(pdf.SimpleDocTemplate):
        def afterFlowable(self, flowable):
            if isinstance(flowable, pdf.Paragraph):
                placed.append((flowable.getPlainText(), self.page))
            elif isinstance(flowable, pdf.Table):
                placed.append(("table", self.page))

    monkeypatch.setattr(pdf, "SimpleDocTemplate", Recording)
    pdf.render_pdf(doc, {})
    return placed


def test_a_heading_and_its_introduction_stay_with_the_table_they_introduce(monkeypatch):
    per_page = _rows_on_a_page()
    doc = d.Document("pages")
    doc.add(_table(per_page - 14))  # most of page 1: room for the heading and the text
    doc.add(d.Heading("Designs"), d.Paragraph("What the table shows. " * 8), _table(6))
    placed = _placed(doc, monkeypatch)
    page = dict(placed)
    assert page["Designs"] == page["What the table shows. " * 7 + "What the table shows."] \
        == [p for what, p in placed if what == "table"][-1] == 2


def test_a_section_of_text_only_does_not_follow_the_next_one_to_its_page(monkeypatch):
    per_page = _rows_on_a_page()
    doc = d.Document("pages")
    doc.add(_table(per_page - 16))
    doc.add(d.Heading("Published"), d.Paragraph("Nothing published."))
    doc.add(d.Heading("Claims"), d.Paragraph("All hold."), _table(14))  # only on page 2
    page = dict(_placed(doc, monkeypatch))
    assert page["Published"] == page["Nothing published."] == 1
    assert page["Claims"] == page["All hold."] == 2


def test_a_short_table_without_heading_is_not_split(monkeypatch):
    per_page = _exactly_on_a_page()
    doc = d.Document("pages")
    doc.add(_table(per_page - 5))  # room for the next table's header and a row or two
    doc.add(_table(8))
    placed = [p for what, p in _placed(doc, monkeypatch) if what == "table"]
    assert placed[-1] == 2 and placed.count(1) == 1


def test_a_figure_with_a_long_introduction_fits_a_page_of_its_own():
    intro = pdf.Paragraph("An introduction of many words. " * 160)  # about 0.4 of a page
    fig = pdf._Figure([pdf.Paragraph("A heading"), intro], _image(), pdf.Paragraph("a caption"))
    page = pdf._FRAME[1]
    fig.full = (page, 0.9 * page)  # less than 70 % of it fits below the introduction
    assert fig.wrap(500, page)[1] <= page
