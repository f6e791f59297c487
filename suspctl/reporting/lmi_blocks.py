"""The blocks of an LMI certificate by what they impose, for a report's table: the
synthesis modules key each block for metrics.json ("constraint_z2_1_6_69[ms=873,mu=104]",
"stroke_7_34_3", "peak_u_12"); a reader wants "|z2,1| ≤ 1 (6.69), at ms = 873 kg,
mu = 104 kg", "|stroke 3| ≤ limit (7.34)" and "|u| ≤ umax, vertex pairs 1–2 and 2–1" (the
cross term of (2.88)–(2.102)).

A key is a family, then optionally the book's equation number as ``_c_nn`` (after the
family, before a row index: stroke_7_34_3), then for the load-dependent design of
Sect. 2.2 the vertex (``_1``, ``_2``, each vertex's own P̄i, K̄i) or the relaxation's
part (``_11``, ``_22``, ``_12``, ``_slack``: (2.88)–(2.102)), and for a design over a
grid of plants the plant's parameters in brackets."""

from __future__ import annotations

import re

_FAMILIES: list[tuple[str, str]] = [
    (r"(?P<m>[A-Z]\w*?)_positive", "{m} > 0"),
    (r"trace_S(?P<i>\d+)", "Tr S{i} < γ²"),
    (r"constraint_z2_(?P<i>\d+)", "|z2,{i}| ≤ 1"),
    (r"peak_z2_(?P<i>\d+)", "|z2,{i}| ≤ 1"),
    (r"stroke_(?P<i>\d+)", "|stroke {i}| ≤ limit"),
    (r"constraint_u|peak_u", "|u| ≤ umax"),
    (r"force_(?P<i>\d+)", "|u{i}| ≤ umax"),
    (r"bounded_real", "bounded real lemma"),
    (r"band_kyp", "generalised KYP lemma over the band"),
    (r"reachable_set", "reachable set"),
    (r"stability", "stability"),
    (r"performance", "performance"),
    (r"dissipation", "dissipation"),
    (r"gramian", "Gramian"),
    (r"h2", "H2 norm"),
    (r"strip_right", "poles left of the strip's right edge"),
    (r"strip_left", "poles right of the strip's left edge"),
    (r"disk", "poles in the disk"),
    (r"pole_max_real", "poles left of the largest real part"),
    (r"pole_radius", "poles within the radius"),
]
"""(pattern of the family, its words); the first pattern matching the whole family wins."""

_PARTS = {"1": "vertex 1", "2": "vertex 2", "11": "vertex pair 1–1", "22": "vertex pair 2–2",
          "12": "vertex pairs 1–2 and 2–1", "slack": "the relaxation's slack"}
_PARTED = r"gramian|h2|peak_z2_\d+|peak_u|strip_right|strip_left|disk"
_KEY = re.compile(r"(?P<body>.+?)(?:_(?P<eq>[2-8]_\d{2}))?(?:_(?P<row>\d+))?"
                  r"(?:\[(?P<plant>[^\]]*)\])?")


def block_name(key: str, units: dict[str, str]) -> str:
    """The words for a block's key (module docstring), a plant parameter with its unit
    from ``units`` (by the parameter's name); a key of no known family as it is."""
    parted = re.fullmatch(rf"(?P<family>{_PARTED})_(?P<part>11|22|12|slack|1|2)", key)
    if parted:
        return f"{_family(parted['family'])}, {_PARTS[parted['part']]}"
    m = _KEY.fullmatch(key)
    if m["eq"]:
        words = (_family(m["body"] + (f"_{m['row']}" if m["row"] else ""))
                 + f" ({m['eq'].replace('_', '.')})")
    else:
        words = _family(key.split("[")[0])
    if m["plant"]:
        values = (p.split("=") for p in m["plant"].split(","))
        words += ", at " + ", ".join(f"{name} = {value} {units.get(name, '')}".rstrip()
                                     for name, value in values)
    return words


def _family(family: str) -> str:
    for pattern, words in _FAMILIES:
        hit = re.fullmatch(pattern, family)
        if hit:
            return words.format(**hit.groupdict())
    return family
