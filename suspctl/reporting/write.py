"""Write a report artifact to its folder, all at once: the files go to a fresh sibling
folder that then takes the old one's place, so a reader never sees half a report and a
failed run leaves the previous report as it was."""

from __future__ import annotations

import errno
import os
import shutil
import tempfile
from pathlib import Path

from suspctl.artifacts.report import ReportFiles


def write_report(report: ReportFiles, target: Path) -> None:
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}."))
    tmp.chmod(0o755)
    try:
        for rel, data in report.files.items():
            path = tmp / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data.tobytes())
        _swap_in(tmp, target)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _swap_in(new: Path, target: Path, attempts: int = 20) -> None:
    """Move the old folder aside and the new one in; a concurrent writer may slip its own
    folder in between, in which case that one is moved aside too (both are complete)."""
    for _ in range(attempts):
        aside = Path(tempfile.mkdtemp(dir=target.parent, prefix=f".{target.name}.old."))
        try:
            os.replace(target, aside / "r")
        except FileNotFoundError:
            pass
        try:
            os.replace(new, target)
            return
        except OSError as e:
            if e.errno not in (errno.ENOTEMPTY, errno.EEXIST):
                raise
        finally:
            shutil.rmtree(aside, ignore_errors=True)
    raise OSError(f"could not replace {target}: other writers kept replacing it")
