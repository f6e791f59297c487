"""The report stage's artifact: every file of a report folder (figures, metrics.json,
index.html, report.pdf) by relative path, written out all at once by
:func:`suspctl.reporting.write.write_report`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from suspctl.artifacts.record import Record


@dataclass(frozen=True)
class ReportFiles(Record):
    files: dict[str, np.ndarray]
    """Relative path → the file's bytes (uint8)."""

    @classmethod
    def of(cls, files: dict[str, bytes]) -> "ReportFiles":
        return cls({k: np.frombuffer(v, dtype=np.uint8) for k, v in files.items()})

    def bytes_of(self, path: str) -> bytes:
        return self.files[path].tobytes()
