"""Dotted paths into trees of dicts and lists (numpy arrays read as nested lists): the one
walker behind ``--set key.path=value``, the ``published:`` and ``report.plots`` paths
into metrics.json, the report's tables of nested values and ``suspctl diff``.

A path is a string of components joined by dots; a component names a mapping key or, for a
list, an index (``controllers.k.gain.0.2``); ``*`` in :func:`expand` stands for every index.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import numpy as np


class PathError(KeyError):
    """A path does not resolve: ``component`` is the first part that is missing, ``prefix``
    the path up to and including it."""

    def __init__(self, component: str, prefix: str):
        super().__init__(component)
        self.component, self.prefix = component, prefix


def parts(path: str) -> list[str]:
    return path.split(".") if path else []


def _child(node: Any, part: str) -> tuple[bool, Any]:
    if isinstance(node, np.ndarray):
        node = node.tolist()
    if isinstance(node, dict) and part in node:
        return True, node[part]
    if isinstance(node, (list, tuple)) and part.isdigit() and int(part) < len(node):
        return True, node[int(part)]
    return False, None


def get(tree: Any, path: str) -> Any:
    """The value at ``path``; :class:`PathError` naming the first missing component."""
    node, done = tree, []
    for part in parts(path):
        done.append(part)
        found, node = _child(node, part)
        if not found:
            raise PathError(part, ".".join(done))
    return node


def put(tree: dict, path: str, value: Any) -> None:
    """Set ``path`` in place, creating mappings on the way; list entries are replaced, not
    appended. :class:`PathError` when the path runs through a value that holds no such key
    (a number, a string, a list without that index)."""
    node, keys = tree, parts(path)
    for i, part in enumerate(keys):
        last = i == len(keys) - 1
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            if last:
                node[int(part)] = value
            else:
                node = node[int(part)]
        elif isinstance(node, dict):
            if last:
                node[part] = value
            else:
                node = node.setdefault(part, {})
        else:
            raise PathError(part, ".".join(keys[: i + 1]))


def expand(tree: Any, path: str) -> list[str]:
    """The concrete paths of ``path``, each ``*`` component replaced by every index of the
    list there (``gain.*.0`` → ``gain.0.0``, ``gain.1.0``, …) or every key of the mapping,
    in order (``sweep.points.*.values.h``)."""
    head, star, tail = path.partition(".*")
    if not star:
        return [path]
    node = get(tree, head)
    if isinstance(node, np.ndarray):
        node = node.tolist()
    if isinstance(node, dict):
        components = [str(k) for k in node]
    elif isinstance(node, (list, tuple)):
        components = [str(i) for i in range(len(node))]
    else:
        raise PathError("*", head + ".*")
    return [p for k in components for p in expand(tree, f"{head}.{k}{tail}")]


def leaves(tree: Any, prefix: str = "", *, into_lists: bool = True,
           skip: Callable[[str], bool] = lambda key: False) -> Iterator[tuple[str, Any]]:
    """(path, value) of every leaf under ``tree`` in order; with ``into_lists`` false a
    list (or array) is one leaf. ``skip(key)`` leaves out a mapping entry and all below it."""
    if isinstance(tree, np.ndarray):
        tree = tree.tolist()
    if isinstance(tree, dict):
        for k, v in tree.items():
            if not skip(str(k)):
                yield from leaves(v, f"{prefix}.{k}" if prefix else str(k),
                                  into_lists=into_lists, skip=skip)
    elif into_lists and isinstance(tree, (list, tuple)):
        for i, v in enumerate(tree):
            yield from leaves(v, f"{prefix}.{i}", into_lists=into_lists, skip=skip)
    else:
        yield prefix, tree


def prune(tree: Any, drop: Callable[[str], bool], prefix: str = "") -> Any:
    """A copy of ``tree`` without the leaves (not mappings or lists) whose path ``drop``
    accepts."""
    if isinstance(tree, dict):
        out = {}
        for k, v in tree.items():
            path = f"{prefix}.{k}" if prefix else str(k)
            if isinstance(v, (dict, list)) or not drop(path):
                out[k] = prune(v, drop, path)
        return out
    if isinstance(tree, list):
        return [prune(v, drop, f"{prefix}.{i}") for i, v in enumerate(tree)]
    return tree
