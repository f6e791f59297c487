"""The order names are listed in when their own order is lost (metrics.json sorts its
keys): numbers inside names by value, so a sweep reads h = 5, 10, …, 25 ms and
λ̄ = 32, …, 144 kg rather than sd_h10, sd_h15, …, sd_h5."""

from __future__ import annotations

import re


def natural_key(name: str) -> tuple:
    """("sd_h", 5) before ("sd_h", 10): digit runs compared as numbers."""
    return tuple(int(p) if p.isdigit() else p for p in re.split(r"(\d+)", name))


def in_order(mapping: dict) -> list[tuple]:
    """The items of a mapping, keys in natural order."""
    return sorted(mapping.items(), key=lambda kv: natural_key(kv[0]))


def as_listed(mapping: dict, listed) -> list[tuple]:
    """The items of a mapping in the order of ``listed`` (an experiment's controllers),
    keys it does not list after them in natural order."""
    rank = {k: i for i, k in enumerate(listed)}
    return sorted(mapping.items(), key=lambda kv: (rank.get(kv[0], len(rank)),
                                                   natural_key(kv[0])))
