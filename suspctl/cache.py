"""Content-addressed artifact store.

An entry is ``<root>/<stage>/<key>.art``: the artifact's bytes followed by their SHA-256,
written to a private temporary file, flushed, and renamed into place (``os.replace`` is
atomic), so a killed run leaves no entry that a later run would trust, and two runs
writing the same key at once both succeed (they write the same bytes). A read verifies the
checksum; a corrupted or truncated entry is deleted and reported as a miss, so the stage
is recomputed.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from suspctl import serial

_MAGIC = b"SUSPCTL1"
_DIGEST = 32


@dataclass(frozen=True)
class Entry:
    stage: str
    key: str
    size: int
    modified: float


class Cache:
    def __init__(self, root: str | os.PathLike):
        self.root = Path(root)

    def _path(self, stage: str, key: str) -> Path:
        return self.root / stage / f"{key}.art"

    def get(self, stage: str, key: str) -> Any | None:
        """The artifact, or None when absent or corrupted (a corrupted entry is removed)."""
        path = self._path(stage, key)
        try:
            blob = path.read_bytes()
        except FileNotFoundError:
            return None
        body, digest = blob[len(_MAGIC):-_DIGEST], blob[-_DIGEST:]
        if (len(blob) < len(_MAGIC) + _DIGEST or not blob.startswith(_MAGIC)
                or hashlib.sha256(body).digest() != digest):
            path.unlink(missing_ok=True)
            return None
        try:
            return serial.from_bytes(body)
        except Exception:
            path.unlink(missing_ok=True)
            return None

    def has(self, stage: str, key: str) -> bool:
        """An entry is there (not checked: :meth:`get` checks it)."""
        return self._path(stage, key).is_file()

    def put(self, stage: str, key: str, artifact: Any) -> None:
        body = serial.to_bytes(artifact)
        path = self._path(stage, key)
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{key}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(_MAGIC + body + hashlib.sha256(body).digest())
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise

    def entries(self) -> list[Entry]:
        if not self.root.is_dir():
            return []
        out = []
        for path in sorted(self.root.glob("*/*.art")):
            st = path.stat()
            out.append(Entry(path.parent.name, path.stem, st.st_size, st.st_mtime))
        return out

    def clean(self, older_than_days: float | None = None) -> int:
        """Remove entries (all, or those unused for ``older_than_days``); return how many."""
        if not self.root.is_dir():
            return 0
        if older_than_days is None:
            n = len(self.entries())
            shutil.rmtree(self.root)
            return n
        limit = time.time() - older_than_days * 86400
        n = 0
        for e in self.entries():
            if e.modified < limit:
                self._path(e.stage, e.key).unlink(missing_ok=True)
                n += 1
        return n
