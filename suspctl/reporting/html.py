"""Render a :class:`Document` to one self-contained HTML page (no external scripts or
styles; figures beside it). Jinja2 autoescapes every piece of text, including text that
comes from experiment files."""

from __future__ import annotations

import re
from importlib import resources

from jinja2 import Environment, PackageLoader, select_autoescape
from markupsafe import Markup, escape

from suspctl.reporting.document import Document

_ENV = Environment(loader=PackageLoader("suspctl.reporting", "templates"),
                   autoescape=select_autoescape(["html", "j2"]), keep_trailing_newline=True)

LONG_WORD = 16
"""Words longer than this (characters) may break after their separators."""
_SEPARATED = re.compile(r"(?<=[./@=,:;_-])(?=[^\W\d])")
"""After a separator and before a letter: never inside a number, a date or an index path
(controllers.entire.gain.0.1 breaks before "entire" and "gain" only)."""


def breakable(text) -> Markup:
    """``text`` escaped, a word longer than LONG_WORD (a quantity's path, an experiment's
    name) with a line-break opportunity (<wbr>) after each of its separators, so a table
    column holding it is not as wide as the whole path."""
    return Markup("").join(
        Markup("<wbr>").join(escape(p) for p in _SEPARATED.split(word))
        if len(word) > LONG_WORD else escape(word)
        for word in re.split(r"(\s+)", str(text)))


_ENV.filters["breakable"] = breakable


def render_html(doc: Document, back: str | None = None) -> str:
    css = resources.files("suspctl.reporting").joinpath("templates/report.css").read_text()
    return _ENV.get_template("experiment.html.j2").render(doc=doc, css=css, back=back)
