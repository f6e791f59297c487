"""PDF tables: a long identifier breaks after its separators (those of a path first),
never inside a name part, and every line it is broken into fits its column; a cell that
fits one line is drawn as plain text, with the pixels of a paragraph."""

from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image
from reportlab.pdfbase import pdfmetrics

from suspctl.reporting import document as d
from suspctl.reporting import pdf

PATH = "controllers.self_powered_k_2_44.dc_motor_regenerative.white_noise.frequency_integral"


@pytest.fixture(scope="module")
def font():
    return pdf._register_font()


def _width(text, font):
    return pdfmetrics.stringWidth(text, font, pdf._CELL_SIZE)


@pytest.mark.parametrize("room", [60.0, 90.0, 140.0])
def test_a_path_breaks_after_separators_into_lines_that_fit(font, room):
    lines = pdf._fitted(PATH, room, font).split("<br/>")
    assert "".join(lines) == PATH and len(lines) > 1
    for line in lines:
        assert _width(line, font) <= room
    for line in lines[:-1]:
        assert line[-1] in "._"


def test_name_separators_only_where_a_part_of_the_path_is_too_wide(font):
    room = _width("self_powered_k_2_44.", font) + 1
    lines = pdf._fitted(PATH, room, font).split("<br/>")
    assert "self_powered_k_2_44." in lines  # kept whole: it fits
    assert "dc_motor_" in "".join(lines[:3]) and all(not x.endswith("_44") for x in lines)


def test_short_words_and_markup(font):
    assert pdf._fitted("a <b> & c", 100, font) == "a &lt;b&gt; &amp; c"
    broken = pdf._fitted("see ch2_1_entire_hinf<x>", _width("ch2_1_", font) + 1, font)
    assert "<br/>" in broken and "&lt;x&gt;" in broken and "<x>" not in broken


def test_a_table_of_long_identifiers_renders(font):
    doc = d.Document("identifiers")
    doc.add(d.Table(["quantity", "note"] + [f"column {i}" for i in range(8)],
                    [[PATH, "a note of several words"] + ["1.234"] * 8] * 3, "caption"))
    assert pdf.render_pdf(doc, {}).startswith(b"%PDF")


def test_a_narrow_table_widens_for_its_caption():
    page = 500.0
    assert pdf._room_for_caption([40.0, 40.0], 200.0, page) == [100.0, 100.0]
    assert pdf._room_for_caption([40.0, 20.0], 1000.0, page) == [200.0, 100.0]  # 60 %
    assert pdf._room_for_caption([300.0, 100.0], 200.0, page) == [300.0, 100.0]


def test_a_number_is_never_broken_at_its_decimal_point(font):
    room = _width("1.5e+04", font)
    assert pdf._fitted("1.5e+04", room, font) == "1.5e+04"  # exactly as wide: it fits
    lines = pdf._fitted("controllers.entire.gain.0.1", _width("controllers.", font) + 1,
                        font).split("<br/>")
    assert "0.1" in lines[-1] and not any(x.endswith("0.") for x in lines)


def test_identifiers_claim_only_their_widest_part_so_numbers_and_words_stay_whole(font):
    """A wide table of designs (12 columns): the identifier column gives way, so no
    header word ("guaranteed") nor number ("-3.7788e+05,") is cut."""
    header = ["controller", "type", "status", "γ guaranteed", "gain K", "stable",
              "max Re(pole) (1/s)", "‖T‖∞", "rel. diff", "band ‖T‖∞", "‖T‖2",
              "achieved ≤ γ (norm γ bounds)"]
    row = ["Controller I (finite frequency)", "entire_frequency_slack_hinf", "optimal",
           "2.442", "[-3.7788e+05, -3.7774e+05, -1.8181e+05, -885.34]", "yes", "-0.5329",
           "8.083", "1.2e-14", "2.275", "35.32", "yes (band)"]
    widths = pdf._widths(d.Table(header, [row]), font, 510.0)
    assert sum(widths) <= 510.0 + 1e-6
    assert "<br/>" not in pdf._fitted("guaranteed", widths[3] - pdf._PADDING, font + "-Bold")
    assert "<br/>" not in pdf._fitted("-3.7788e+05,", widths[4] - pdf._PADDING, font)
    assert pdf._fitted("-885.34", 5.0, font) == "-885.34"  # no break after a sign


def test_a_cell_that_fits_one_line_is_plain_text_else_a_paragraph(font):
    style = pdf.getSampleStyleSheet()["BodyText"]
    assert pdf._cell("[ 0.  -67.47   67.47 ]", 200.0, font, style) == "[ 0. -67.47 67.47 ]"
    assert isinstance(pdf._cell(PATH, 60.0, font, style), pdf.Paragraph)
    assert isinstance(pdf._cell(d.Styled("yes", "#1a7f37"), 200.0, font, style), pdf.Paragraph)


@pytest.mark.skipif(shutil.which("pdftoppm") is None, reason="needs poppler's pdftoppm")
def test_plain_text_cells_draw_the_pixels_of_paragraph_cells(tmp_path, monkeypatch):
    doc = d.Document("cells")
    doc.add(d.Table(["controller", "LMI block", "λmax (–)"],
                    [["Load-dependent", "|z2,1| ≤ 1,  vertex pair 1–1", "-1.57e-05"],
                     ["Constant gain", PATH, "0.5"]], "a caption"))
    pages = {}
    for kind in ("plain", "paragraph"):
        (tmp_path / f"{kind}.pdf").write_bytes(pdf.render_pdf(doc, {}))
        subprocess.run(["pdftoppm", "-r", "150", "-png", "-singlefile",
                        str(tmp_path / f"{kind}.pdf"), str(tmp_path / kind)], check=True)
        pages[kind] = np.asarray(Image.open(tmp_path / f"{kind}.png").convert("L"))
        monkeypatch.setattr(pdf, "_cell", lambda cell, room, font, style: pdf.Paragraph(
            pdf._markup(cell, room, font), style))
    assert np.array_equal(pages["plain"], pages["paragraph"])
