"""Statements of the book's text checked on an experiment's metrics: each check compares
the value at a dotted path of metrics.json with a number, or with the value at another
path, scaled; a claim holds when all its checks do."""

from __future__ import annotations

import operator

from suspctl.evaluation.published import number

OPERATORS = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge}


def check_claims(metrics: dict, claims) -> list[dict]:
    """One result per claim: its checks with the values compared, and whether it holds."""
    out = []
    for i, claim in enumerate(claims):
        checks = []
        for j, c in enumerate(claim.checks):
            key = f"claims.{i}.checks.{j}"
            left = number(metrics, c.left, f"{key}.left")
            right = (number(metrics, c.right, f"{key}.right") if isinstance(c.right, str)
                     else float(c.right))
            checks.append({"left": c.left, "left_value": left, "op": c.op,
                           "right": c.right if isinstance(c.right, str) else None,
                           "right_value": right, "scale": c.scale,
                           "holds": bool(OPERATORS[c.op](left, c.scale * right))})
        out.append({"statement": claim.statement, "source": claim.source, "checks": checks,
                    "holds": all(c["holds"] for c in checks), "note": claim.note})
    return out
