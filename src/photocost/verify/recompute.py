"""Recompute a workbook's own formulas, never touching the file: ``formulas`` or LibreOffice."""

from __future__ import annotations

import io
import re
import tempfile
import zipfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..boundary.recalc import FormulasEngine, libreoffice_recalculate, read_values
from .compare import RESULT_REFS
from .package_audit import VBA_PART, is_xlsm

__all__ = ["recompute", "without_vba"]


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


def recompute(
    path: Path, engine: str, refs: Sequence[tuple[str, str]] = tuple(RESULT_REFS)
) -> dict[tuple[str, str], Any]:
    """The cells ``refs`` (the model's results) as ``engine`` computes them from the file's own
    formulas."""
    refs = list(refs)
    if engine == "formulas":
        return FormulasEngine(path, [], refs).evaluate_as_saved()
    with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
        # LibreOffice works on a copy, never the file; an .xlsm's copy without its VBA project
        copy = Path(tmp) / "in" / path.with_suffix(".xlsx").name
        copy.parent.mkdir()
        data = path.read_bytes()
        copy.write_bytes(without_vba(data) if is_xlsm(path) else data)
        (out,) = libreoffice_recalculate([copy], Path(tmp) / "out")
        return read_values(out, refs)
