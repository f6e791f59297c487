"""Stage artifacts as bytes: a tree of dicts, lists, scalars, strings and numpy arrays.

The tree is stored as an ``.npz`` archive (the arrays, exactly, with their shapes and
dtypes) plus the tree's JSON with each array replaced by a reference. Nothing is
pickled, so reading a cache entry never executes code. Mappings keep their order (an
experiment's controllers, a sweep's points), so an artifact read from the cache is the
one its stage returned, and a report drawn from cache entries is the report drawn from
fresh ones.
"""

from __future__ import annotations

import io
import json
from typing import Any

import numpy as np

_TREE = "__tree__"


def to_bytes(tree: Any) -> bytes:
    arrays: dict[str, np.ndarray] = {}

    def encode(node: Any) -> Any:
        if isinstance(node, np.ndarray):
            key = f"a{len(arrays)}"
            arrays[key] = node
            return {"__array__": key}
        if isinstance(node, dict):
            return {str(k): encode(v) for k, v in node.items()}
        if isinstance(node, (list, tuple)):
            return [encode(v) for v in node]
        if isinstance(node, np.generic):
            return node.item()
        return node

    meta = json.dumps(encode(tree), allow_nan=True).encode()
    buffer = io.BytesIO()
    np.savez(buffer, **{_TREE: np.frombuffer(meta, dtype=np.uint8)}, **arrays)
    return buffer.getvalue()


def from_bytes(data: bytes) -> Any:
    with np.load(io.BytesIO(data), allow_pickle=False) as archive:
        arrays = {k: archive[k] for k in archive.files}
    tree = json.loads(arrays.pop(_TREE).tobytes())

    def decode(node: Any) -> Any:
        if isinstance(node, dict):
            if set(node) == {"__array__"}:
                return arrays[node["__array__"]]
            return {k: decode(v) for k, v in node.items()}
        if isinstance(node, list):
            return [decode(v) for v in node]
        return node

    return decode(tree)
