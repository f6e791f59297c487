"""Render a :class:`Document` to PDF with reportlab, in its invariant mode (no dates or
random IDs in the file), so the same document gives the same bytes. Table columns are as
wide as their content needs (words are not broken where the page has room for them, and
a long identifier breaks after its separators, never inside a name part);
headings and captions stay on the page of what follows them; links are live. A figure's
RGB PNG goes in as its own image stream (:mod:`suspctl.reporting.pdf_png`); any other image
as a binary zlib stream, not as ASCII85 text (reportlab's encoder is pure Python unless its
optional rl_accel extension is installed: a second of a six-second report, and a fifth
more bytes)."""

from __future__ import annotations

import io
import re
from pathlib import Path
from xml.sax.saxutils import escape, quoteattr

from reportlab import rl_config
from reportlab.lib import colors
from reportlab.lib.pagesizes import A4
from reportlab.lib.styles import getSampleStyleSheet
from reportlab.lib.units import mm
from reportlab.pdfbase import pdfmetrics
from reportlab.pdfbase.ttfonts import TTFont
from reportlab.pdfgen.canvas import Canvas
from reportlab.platypus import (CondPageBreak, Flowable, KeepTogether, ListFlowable, ListItem,
                                Paragraph, SimpleDocTemplate, Spacer, Table, TableStyle)

from suspctl.reporting import document as d
from suspctl.reporting.pdf_png import figure_image

_FONT = "DejaVuSans"
_CELL_SIZE = 6.5
_PADDING = 13.0
"""Left plus right padding of a table cell (pt: reportlab's 6 each) and a point to spare."""
_MARGIN = 15 * mm
_FRAME = (A4[0] - 2 * _MARGIN - 12, A4[1] - 2 * _MARGIN - 12)
"""The width and height a page's text frame holds (pt; reportlab pads a frame by 6)."""
RUNS_ON = 1 / 3
"""A table or text taller than this share of a page runs on from where it is, only its
start kept with its headings; a shorter one (and a figure) moves whole to the next page
when it does not fit."""
LEAD_ROWS = 3
"""The rows of a table that run on kept on the page of its heading and header."""


def _height(flowables: list) -> float:
    """The height ``flowables`` take in a page's frame, with the space around each
    (measured on a canvas of their own: a list needs one to wrap)."""
    canvas = Canvas(io.BytesIO())
    return sum(f.wrapOn(canvas, *_FRAME)[1] + f.getSpaceBefore() + f.getSpaceAfter()
               for f in flowables)


def _register_font() -> str:
    """DejaVu Sans (shipped with matplotlib) covers the symbols the book uses (z̈, γ, ‖·‖)."""
    if _FONT not in pdfmetrics.getRegisteredFontNames():
        import matplotlib

        ttf = Path(matplotlib.get_data_path()) / "fonts" / "ttf"
        pdfmetrics.registerFont(TTFont(_FONT, str(ttf / "DejaVuSans.ttf")))
        pdfmetrics.registerFont(TTFont(_FONT + "-Bold", str(ttf / "DejaVuSans-Bold.ttf")))
    return _FONT


WIDEST_WORD = 0.22
"""The largest share of the page a column claims for its longest word."""

_AFTER_PATH_SEPARATOR = re.compile(r"(?<=[/@=,:;])|(?<=[^\W\d]\.)|(?<=\d\.)(?=[^\W\d])")
_AFTER_NAME_SEPARATOR = re.compile(r"(?<=_)|(?<=[^\W\d]-)(?=[^\W\d])")
"""Where an identifier may break: after the separators of a path (controllers.|k244.|
gamma; never at a number's decimal point, gain.|0.1), and inside a part too long for the
column after those of a name (ch2_1_|entire_|hinf; a hyphen only between letters, never
the sign of a number)."""
_SPARE = 0.01
"""pt: a word exactly as wide as its column's room fits (the widths are its own sums)."""


def _fitted(text: str, room: float, font: str) -> str:
    """``text`` escaped, each word wider than ``room`` (pt) broken after its separators
    (those of a name only in a part of a path too wide) into lines that fit, by forced
    line breaks: reportlab breaks lines only at spaces (it ignores zero-width spaces)
    and cuts a word too long for its column anywhere ("controll|er"). A piece without
    a separator still too wide is left to that cut."""
    out = []
    for word in re.split(r"(\s+)", text):
        if pdfmetrics.stringWidth(word, font, _CELL_SIZE) <= room + _SPARE:
            out.append(escape(word))
            continue
        pieces = []
        for part in _AFTER_PATH_SEPARATOR.split(word):
            fits = pdfmetrics.stringWidth(part, font, _CELL_SIZE) <= room + _SPARE
            pieces += [part] if fits else _AFTER_NAME_SEPARATOR.split(part)
        lines = [""]
        for piece in pieces:
            if lines[-1] and pdfmetrics.stringWidth(lines[-1] + piece, font,
                                                    _CELL_SIZE) > room + _SPARE:
                lines.append("")
            lines[-1] += piece
        out.append("<br/>".join(escape(line) for line in lines))
    return "".join(out)


def _markup(cell, room: float, font: str) -> str:
    """A cell as reportlab paragraph markup: escaped text (long identifiers broken after
    their separators to fit ``room`` pt in ``font``), a link, or coloured text."""
    text = _fitted(str(cell), room, font)
    if isinstance(cell, d.Link):
        return f'<link href={quoteattr(cell.href)} color="#0645ad"><u>{text}</u></link>'
    if isinstance(cell, d.Styled):
        return f'<font color="{cell.colour}">{text}</font>'
    return text


def _cell(cell, room: float, font: str, style):
    """A table cell: plain text where it fits ``room`` pt on one line, its white space
    collapsed as a paragraph's is (reportlab draws it in the table's font, the same
    pixels, without laying out a paragraph: half the time of a report's PDF), else a
    paragraph of :func:`_markup`."""
    if type(cell) is str:
        text = " ".join(cell.split())
        if pdfmetrics.stringWidth(text, font, _CELL_SIZE) <= room + _SPARE:
            return text
    return Paragraph(_markup(cell, room, font), style)


def _widths(table: d.Table, font: str, width: float) -> list[float]:
    """Column widths from the content: each column's natural width (its longest line) if
    they all fit; else every column gets at least its longest word (or its natural width,
    if smaller; a long identifier, a quantity's path, at most WIDEST_WORD of the page)
    and the room left is shared in proportion to what each still
    lacks."""
    def measure(text: str, bold: bool = False) -> tuple[float, float]:
        """The text's width on one line, and its widest piece that cannot break: a word,
        or of an identifier its widest part between separators (it breaks there)."""
        f = font + ("-Bold" if bold else "")
        pieces = [pdfmetrics.stringWidth(x, f, _CELL_SIZE)
                  for w in re.split(r"[ \t\n]+", text)
                  for part in _AFTER_PATH_SEPARATOR.split(w)
                  for x in _AFTER_NAME_SEPARATOR.split(part)]
        return pdfmetrics.stringWidth(text, f, _CELL_SIZE), max(pieces, default=0.0)

    cells = [[measure(str(h), True) for h in table.header]]
    cells += [[measure(str(c)) for c in row] for row in table.rows]
    natural = [max(c[j][0] for c in cells) + _PADDING for j in range(len(table.header))]
    if sum(natural) <= width:
        return natural
    least = [min(n, max(c[j][1] for c in cells) + _PADDING, WIDEST_WORD * width)
             for j, n in enumerate(natural)]
    if sum(least) >= width:  # the widest give way first, down to a common width
        cap = _water_level(least, width)
        return [min(x, cap) for x in least]
    lacking = [n - m for n, m in zip(natural, least)]
    room = width - sum(least)
    return [m + room * x / sum(lacking) for m, x in zip(least, lacking)]


CAPTION_SHARE = 0.6
"""The share of the page a narrow table widens to, at most, for its caption."""


def _room_for_caption(widths: list[float], caption: float, page: float) -> list[float]:
    """Column widths widened in proportion so that the table's caption (``caption`` pt
    on one line) is not squeezed into a column of a few words a line (a two-column
    table under a sentence); at most CAPTION_SHARE of the ``page``."""
    target, total = min(caption, CAPTION_SHARE * page), sum(widths)
    return widths if total >= target else [w * target / total for w in widths]


def _water_level(widths: list[float], total: float) -> float:
    """The width c at which min(w, c) summed over the columns is ``total``."""
    ordered = sorted(widths)
    for i, w in enumerate(ordered):
        rest = len(ordered) - i
        if sum(ordered[:i]) + rest * w >= total:
            return (total - sum(ordered[:i])) / rest
    return ordered[-1]


SHRINK = 0.7
"""The smallest scale a figure takes to fit the room left on a page (below it, the figure
starts the next page at full size; on a page of its own, with a long introduction before
it, it takes what the page leaves)."""


class _Figure(Flowable):
    """A figure with the headings before it and its caption, as one block that shrinks
    (to SHRINK of its size at least) into the room left on a page rather than move to the
    next and leave this one mostly blank."""

    def __init__(self, headings: list, image: Flowable, caption: Paragraph):
        super().__init__()
        self.headings, self.image, self.caption = headings, image, caption
        self.full = (image.drawWidth, image.drawHeight)

    def _text(self):
        return [*self.headings, self.caption]

    def wrap(self, aW, aH):
        heights = [f.wrap(aW, aH)[1] + f.getSpaceBefore() + f.getSpaceAfter()
                   for f in self._text()]
        room, (w, h) = aH - sum(heights), self.full
        fresh = aH >= _FRAME[1] - 1  # a whole page: moving on would not give more room
        scale = 1.0 if h <= room or (room < SHRINK * h and not fresh) else max(room, 1) / h
        self.image.drawWidth, self.image.drawHeight = w * scale, h * scale
        self.width, self.height = aW, sum(heights) + h * scale
        return self.width, self.height

    def split(self, aW, aH):
        return []  # never apart: the whole block starts the next page

    def draw(self):
        y = self.height
        for f in self.headings:
            y -= f.getSpaceBefore() + f.height
            f.drawOn(self.canv, 0, y)
            y -= f.getSpaceAfter()
        y -= self.image.drawHeight
        self.image.drawOn(self.canv, 0, y)
        self.caption.drawOn(self.canv, 0, y - self.caption.getSpaceBefore()
                            - self.caption.height)


def render_pdf(doc: d.Document, folder: dict[str, bytes]) -> bytes:
    """``folder`` maps each figure path of the document to its PNG bytes."""
    font = _register_font()
    styles = getSampleStyleSheet()
    for s in styles.byName.values():
        if hasattr(s, "fontName"):
            s.fontName = font + ("-Bold" if s.name.startswith(("Heading", "Title")) else "")
    caption = styles["Italic"].clone("caption")
    cell = styles["BodyText"].clone("cell", fontSize=_CELL_SIZE, leading=8, splitLongWords=1)
    head = cell.clone("head", fontName=font + "-Bold")
    width = A4[0] - 2 * _MARGIN
    story = [Paragraph(escape(doc.title), styles["Title"])]
    held: list = []  # headings waiting for what follows them

    def add(*flowables, lead: list | None = None) -> None:
        """Flowables of one block, on one page with the headings before it; a block that
        runs on (a table or text taller than RUNS_ON of a page) starts right after them
        when ``lead`` (its first rows) fits there, so no page is left mostly blank."""
        nonlocal held
        parts = held + list(flowables)
        if lead is not None and _height(list(flowables)) > RUNS_ON * _FRAME[1]:
            story.append(CondPageBreak(_height(held + lead)))
            story.extend(parts)
        else:
            story.append(KeepTogether(parts))  # a short table is never split
        story.append(Spacer(1, 4 * mm))
        held = []

    for b in doc.blocks:
        if isinstance(b, d.Heading):
            if held and not held[-1].style.name.startswith("Heading"):
                add()  # a section of a heading and its text only: it ends here
            held.append(Paragraph(escape(b.text), styles[f"Heading{b.level}"]))
        elif isinstance(b, d.Paragraph):
            text = Paragraph(escape(b.text), styles["BodyText"])
            if held and _height([text]) < RUNS_ON * _FRAME[1]:
                held.append(text)  # a section's introduction stays with what it introduces
            else:
                add(text, lead=[Spacer(1, 4 * styles["BodyText"].leading)])
        elif isinstance(b, d.Bullets):
            items = [ListItem(Paragraph(escape(x), styles["BodyText"]), leftIndent=10)
                     for x in b.items]
            add(ListFlowable(items, bulletType="bullet", start="•", leftIndent=10),
                lead=[Paragraph(escape(b.items[0]), styles["BodyText"])])
        elif isinstance(b, d.Table):
            # the caption is the table's first row, spanning it: repeated with the header
            # on every page the table runs to, never apart from it
            top = 1 if b.caption else 0
            data = ([[Paragraph(escape(b.caption), caption)] + [""] * (len(b.header) - 1)]
                    if b.caption else [])
            widths = _widths(b, font, width)
            if b.caption:
                widths = _room_for_caption(widths, pdfmetrics.stringWidth(
                    b.caption, font, caption.fontSize) + _PADDING, width)
            rooms = [w - _PADDING for w in widths]
            data += [[_cell(h, r, font + "-Bold", head) for h, r in zip(b.header, rooms)]]
            data += [[_cell(c, r, font, cell) for c, r in zip(row, rooms)] for row in b.rows]
            style = TableStyle([("SPAN", (0, 0), (-1, 0)), ("LEFTPADDING", (0, 0), (0, 0), 0)]
                               * top
                               + [("GRID", (0, top), (-1, -1), 0.3, colors.grey),
                                  ("BACKGROUND", (0, top), (-1, top), colors.whitesmoke),
                                  ("VALIGN", (0, 0), (-1, -1), "TOP"),
                                  ("FONT", (0, top), (-1, -1), font, _CELL_SIZE, cell.leading),
                                  ("FONT", (0, top), (-1, top), font + "-Bold", _CELL_SIZE,
                                   cell.leading)])
            t, start = (Table(rows, colWidths=widths, repeatRows=top + 1, hAlign="LEFT")
                        for rows in (data, data[:top + 1 + LEAD_ROWS]))
            t.setStyle(style)
            start.setStyle(style)
            add(t, lead=[start])
        elif isinstance(b, d.Figure):
            img = figure_image(folder[b.path])
            scale = min(width / img.imageWidth, 200 * mm / img.imageHeight)
            img.drawWidth, img.drawHeight = img.imageWidth * scale, img.imageHeight * scale
            story.append(_Figure(held, img, Paragraph(escape(b.caption), styles["Italic"])))
            story.append(Spacer(1, 4 * mm))
            held = []
    if held:
        story.extend(held)
    buf = io.BytesIO()
    ascii85, rl_config.useA85 = rl_config.useA85, 0
    try:
        SimpleDocTemplate(buf, pagesize=A4, title=doc.title, author="suspctl",
                          creator="suspctl", invariant=1, leftMargin=_MARGIN,
                          rightMargin=_MARGIN, topMargin=_MARGIN,
                          bottomMargin=_MARGIN).build(story)
    finally:
        rl_config.useA85 = ascii85
    return buf.getvalue()
