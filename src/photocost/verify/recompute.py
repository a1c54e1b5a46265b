"""Recompute a workbook's own formulas, never touching the file: ``formulas`` or LibreOffice."""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..boundary.recalc import FormulasEngine, libreoffice_recalculate, read_values
from .compare import RESULT_REFS

__all__ = ["recompute"]


def recompute(
    path: Path, engine: str, refs: Sequence[tuple[str, str]] = tuple(RESULT_REFS)
) -> dict[tuple[str, str], Any]:
    """The cells ``refs`` (the model's results) as ``engine`` computes them from the file's own
    formulas."""
    refs = list(refs)
    if engine == "formulas":
        return FormulasEngine(path, [], refs).evaluate_as_saved()
    with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
        copy = Path(tmp) / "in" / path.name  # LibreOffice works on a copy, never the file
        copy.parent.mkdir()
        shutil.copyfile(path, copy)
        (out,) = libreoffice_recalculate([copy], Path(tmp) / "out")
        return read_values(out, refs)
