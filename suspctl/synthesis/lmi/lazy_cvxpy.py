"""cvxpy, imported when a design first reaches for it rather than when its module is
imported: ``from suspctl.synthesis.lmi import lazy_cvxpy as cp`` reads like ``import
cvxpy as cp``, and every ``cp.<name>`` is cvxpy's own (PEP 562's module ``__getattr__``).

The controller types are discovered by importing their modules (suspctl/registry.py), so
loading an experiment, a warm (all cached) run and every command that designs nothing
would otherwise pay cvxpy's import: about half a second, most of it scipy.stats behind
cvxpy's atoms.
"""

from __future__ import annotations

import importlib


def __getattr__(name: str):
    return getattr(importlib.import_module("cvxpy"), name)
