"""Frozen dataclasses that turn into plain trees (dicts, lists, numbers, strings, numpy
arrays — what :mod:`suspctl.serial` stores) and back, guided by their type hints: nested
records, lists and dicts of records, enums and optional fields."""

from __future__ import annotations

import dataclasses
import enum
import types
import typing
from functools import cache
from typing import Any, Union, get_args, get_origin

import numpy as np


class Record:
    """Mixin of a frozen dataclass whose fields are records, enums, numpy arrays, numbers,
    strings, or lists and string-keyed dicts of these."""

    def to_tree(self) -> dict:
        return {f.name: _plain(getattr(self, f.name)) for f in dataclasses.fields(self)}

    @classmethod
    def from_tree(cls, tree: dict):
        hints = _hints(cls)
        return cls(**{f.name: _build(hints[f.name], tree[f.name])
                      for f in dataclasses.fields(cls) if f.name in tree})


@cache
def _hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls)


def _plain(value: Any) -> Any:
    if isinstance(value, Record):
        return value.to_tree()
    if isinstance(value, enum.Enum):
        return value.value
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    return value


def _build(hint: Any, value: Any) -> Any:
    if value is None:
        return None
    origin, args = get_origin(hint), get_args(hint)
    if origin in (Union, types.UnionType):
        options = [a for a in args if a is not type(None)]
        return _build(options[0], value) if len(options) == 1 else value
    if isinstance(hint, type) and issubclass(hint, Record):
        return hint.from_tree(value)
    if isinstance(hint, type) and issubclass(hint, enum.Enum):
        return hint(value)
    if hint is np.ndarray:
        return np.asarray(value)
    if origin in (list, tuple):
        items = [_build(args[0], v) for v in value] if args else list(value)
        return tuple(items) if origin is tuple else items
    if origin is dict:
        return {k: _build(args[1], v) for k, v in value.items()}
    return value
