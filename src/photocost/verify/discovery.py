"""Which files a ``verify`` of some paths means: files as given, folders searched."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

__all__ = ["workbook_files"]


def workbook_files(paths: Iterable[Path]) -> list[Path]:
    """The workbooks to verify: files as given, folders searched for .xlsx, .xlsm and .ods."""
    files: list[Path] = []
    for path in paths:
        path = Path(path)
        if path.is_dir():
            files += sorted(
                p
                for p in path.rglob("*")
                if p.suffix.lower() in (".xlsx", ".xlsm", ".ods")
                # Excel's and LibreOffice's lock files, and hidden files (a build killed
                # mid-write leaves its .NAME.*.tmp.xlsx, which is nobody's workbook)
                and not p.name.startswith(("~$", "."))
            )
        else:
            files.append(path)
    return files
