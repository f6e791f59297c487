"""Experiment sections and result records as rows people read: one setting a row, nested
settings by their dotted name (friction_heave.amplitude), lists as [a, b], each with its
unit — from the field's declaration (its docstring "A (m).", a vehicle parameter's unit), or
for the keys actuators add to a run (capacitor_work, charging_time) from what the key
names — and values with four significant digits."""

from __future__ import annotations

import re
from typing import Any

import numpy as np

from pydantic import BaseModel

_UNIT = re.compile(r"\(([^()]{1,14})\)")
_SYMBOLS = {"m", "s", "N", "Hz", "rad", "kg", "J", "W", "V", "A", "Ω", "F", "g", "%", "°",
            "km", "h", "mm", "cm", "ms", "kN", "kW", "Wh", "min", "deg", "bytes"}
"""What a unit is made of (with ·, /, powers and digits between)."""


def fmt(x, digits: int = 4) -> str:
    """A value for a table: numbers to ``digits`` significant digits, lists (and numpy
    arrays) in brackets, None as a dash, booleans as yes/no."""
    if isinstance(x, (np.ndarray, np.generic)):
        x = x.tolist()
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, (int, float)):
        return f"{x:.{digits}g}"
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(fmt(v, digits) for v in x) + "]"
    return str(x)


def percent(fraction: float, spec: str = ".2f") -> str:
    """"0.34 %" with a no-break space, so a table never breaks it."""
    return f"{100 * fraction:{spec}}\u00a0%"


def unit_of(description: str | None) -> str:
    """The first parenthesised unit of a field's description ("Vehicle speed (m/s)" → m/s)."""
    for m in _UNIT.finditer(description or ""):
        text = m.group(1).strip()
        tokens = [t for t in re.split(r"[·/ ^*.\-]|\d|[²³⁻¹]", text) if t]
        if tokens and all(t in _SYMBOLS for t in tokens):
            return text
    return ""


def section_rows(section: BaseModel, skip: tuple[str, ...] = (), prefix: str = "",
                 unit: str = "") -> list[list[str]]:
    """(setting, value, unit) of every set field of a section, nested sections and
    mappings by dotted names; unset (None) and empty values left out. ``unit``: the unit
    the field holding this section states, for a field that states none of its own (the
    amplitude of friction_pitch, "Fφ (N·m)")."""
    rows = []
    fields = type(section).model_fields
    for name, info in fields.items():
        if name in skip:
            continue
        value = getattr(section, name)
        key = f"{prefix}{name}"
        if value is None or value == {} or value == []:
            continue
        if isinstance(value, BaseModel):
            rows += section_rows(value, prefix=f"{key}.", unit=unit_of(info.description))
        elif isinstance(value, dict):
            for k, v in value.items():
                if isinstance(v, BaseModel):
                    rows += section_rows(v, prefix=f"{key}.{k}.")
                else:
                    rows.append([f"{key}.{k}", fmt(v), "SI" if isinstance(v, float) else ""])
        else:
            rows.append([key, fmt(value),
                         unit_of(info.description) or result_unit(key) or unit])
    return rows


_BY_NAME = [("share", "–"), ("ratio", "–"), ("rel_diff", "–"), ("scale", "–"),
            ("integral", ""), ("force_power", "N²"), ("voltage", "V"), ("work", "J"),
            ("heat", "J"), ("energy", "J"), ("over", ""), ("power", "W"), ("time", "s"),
            ("damping", "N·s/m"), ("resistance", "Ω"), ("force_constant", "N/A"),
            ("peak_applied", "N"), ("peak_commanded", "N"), ("force", "N"),
            ("frequency", "Hz"), ("hz", "Hz")]
"""The unit of a result key by the words it names (whole words between underscores, the
first rule that matches): a share, ratio or relative difference has none (–), an
integral over frequency or a list over a swept value ("over_motor_damping") no unit
known, else the quantity's own (capacitor_work J, force_power = E[F²] N²)."""


def _named(part: str, words: str) -> bool:
    return re.search(rf"(?:^|_){re.escape(words)}(?:_|$)", part) is not None


def result_unit(key: str) -> str:
    """The unit a result key names, by its last part (capacitor_work J, final_voltage
    V, band_share_force_power –; self_powered none: "powered" is not "power"), else by
    the nearest part above it that names one (circuit_time.capacitor s)."""
    for part in reversed(key.split(".")):
        unit = next((u for words, u in _BY_NAME if _named(part, words)), None)
        if unit is not None:
            return unit
    return ""


def result_rows(values: dict) -> list[list[str]]:
    """(quantity, value, unit) rows of a nested result mapping: the key's words as the
    quantity ("circuit time, capacitor"), a list as [a, b]."""
    rows = []

    def walk(node: Any, path: list[str]):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, path + [k])
            return
        words = [p.replace("_", " ") for p in path]
        yes_no = isinstance(node, bool) or (isinstance(node, list) and node
                                            and all(isinstance(x, bool) for x in node))
        rows.append([words[0] + (", " + ", ".join(words[1:]) if words[1:] else ""),
                     fmt(node), "" if yes_no else result_unit(".".join(path))])

    walk(values, [])
    return rows
