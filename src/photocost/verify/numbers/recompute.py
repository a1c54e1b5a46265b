"""Recompute a workbook's own formulas, never touching the file: ``formulas`` or LibreOffice.

What is recomputed is the bytes that were checked and audited (a copy of them), never the file
read again: a file changed in between is not what the numbers speak for.
"""

from __future__ import annotations

import io
import re
import tempfile
import threading
import zipfile
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from subprocess import Popen
from typing import Any

from ...boundary.recalc import (
    FormulasEngine,
    Ref,
    libreoffice_recalculate,
    read_values,
    stop_session,
)
from ..package.package_audit import VBA_PART, is_xlsm
from .compare import RESULT_REFS

__all__ = ["Recalculation", "recompute", "without_vba"]


def without_vba(data: bytes) -> bytes:
    """An .xlsm package as the .xlsx it is without its VBA project: the project, its
    relationship and its content types gone (what recomputes the file never sees the code)."""
    out = io.BytesIO()
    with (
        zipfile.ZipFile(io.BytesIO(data)) as src,
        zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst,
    ):
        for item in src.infolist():
            if item.filename == VBA_PART:
                continue
            part = src.read(item.filename)
            if item.filename == "[Content_Types].xml":
                part = part.replace(
                    b"application/vnd.ms-excel.sheet.macroEnabled.main+xml",
                    b"application/vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml",
                )
                part = re.sub(rb"<(Default|Override)\b[^>]*vbaProject[^>]*/>", b"", part)
            elif item.filename == "xl/_rels/workbook.xml.rels":
                part = re.sub(rb"<Relationship\b[^>]*vbaProject[^>]*/>", b"", part)
            dst.writestr(item, part)
    return out.getvalue()


def _copy(data: bytes, name: str, folder: Path) -> Path:
    """The checked bytes as an .xlsx in ``folder``: an .xlsm's copy without its VBA project
    (what recomputes the file never sees the code)."""
    copy = folder / Path(name).with_suffix(".xlsx").name
    copy.parent.mkdir(parents=True, exist_ok=True)
    copy.write_bytes(without_vba(data) if is_xlsm(Path(name)) else data)
    return copy


def recompute(data: bytes, name: str, refs: Sequence[Ref] = tuple(RESULT_REFS)) -> dict[Ref, Any]:
    """The cells ``refs`` (the model's results) as ``formulas`` computes them from the file's
    own formulas (``data``, the bytes checked, of a file called ``name``)."""
    refs = list(refs)
    with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
        return FormulasEngine(_copy(data, name, Path(tmp)), [], refs).evaluate_as_saved()


class Recalculation:
    """LibreOffice recalculating a checked file's bytes, in a process of its own, from the
    moment it is made: read when the verifier wants its numbers (:meth:`values`), stopped when
    it does not (:meth:`close`, which also removes its folder). So it may start while the file
    is still being read and audited, once nothing in it could make LibreOffice reach outside
    (:func:`.reach_audit.recompute_hazard`)."""

    def __init__(self, data: bytes, name: str) -> None:
        self._folder = tempfile.TemporaryDirectory(prefix="photocost-verify-")
        folder = Path(self._folder.name)
        copy = _copy(data, name, folder / "in")
        self._lock = threading.Lock()
        self._process: Popen | None = None
        self._stopped = False
        self._pool = ThreadPoolExecutor(max_workers=1)
        self._done = self._pool.submit(
            libreoffice_recalculate, [copy], folder / "out", started=self._started
        )

    def _started(self, process: Popen) -> None:
        with self._lock:
            self._process = process
            if self._stopped:  # closed before LibreOffice ran: it does not run on
                stop_session(process)

    def values(self, refs: Sequence[Ref]) -> dict[Ref, Any]:
        """The cells ``refs`` as LibreOffice recalculated them (waiting for it if need be)."""
        (out,) = self._done.result()
        return read_values(out, refs)

    def close(self) -> None:
        """Stop LibreOffice if it still runs, and remove what it wrote."""
        with self._lock:
            self._stopped = True
            if self._process is not None and not self._done.done():
                stop_session(self._process)
        self._pool.shutdown(wait=True)
        self._folder.cleanup()
