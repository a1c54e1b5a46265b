"""What a workbook holds, independent of how the file was zipped: sheets, names, cell contents.

Two files with the same fingerprint hold the same model, the same inputs and the same text, so
replacing one by the other loses nothing. The freshness test compares the committed workbook
with a fresh build this way (byte comparison would see only zip timestamps).
"""

from __future__ import annotations

import io
import zipfile
from pathlib import Path
from typing import Any

import openpyxl
from openpyxl.utils.exceptions import InvalidFileException
from openpyxl.worksheet.formula import ArrayFormula

__all__ = ["fingerprint", "same_workbook"]


def _content(value: Any) -> Any:
    """A cell's content as a comparable value (array formulas by their range and text)."""
    if isinstance(value, ArrayFormula):
        return ("array", value.ref, value.text)
    return value


#: a workbook file, or a workbook's bytes (one built and not yet written)
Source = Path | bytes


def _opened(source: Source) -> Path | io.BytesIO:
    return io.BytesIO(source) if isinstance(source, bytes) else source


def fingerprint(source: Source) -> dict[str, Any]:
    """Sheet names, defined names and every non-empty cell (formulas as written)."""
    wb = openpyxl.load_workbook(_opened(source), data_only=False, read_only=False)
    try:
        cells = {}
        for ws in wb.worksheets:
            for row in ws.iter_rows():
                for cell in row:
                    if cell.value is not None:
                        cells[(ws.title, cell.coordinate)] = _content(cell.value)
        return {
            "sheets": wb.sheetnames,
            "names": {name: dn.attr_text for name, dn in wb.defined_names.items()},
            "cells": cells,
        }
    finally:
        wb.close()


#: the part that holds the time of writing, which two writes of the same content never share
_STAMPED = "docProps/core.xml"


def _same_parts(a: Source, b: Source) -> bool:
    """Whether two zips hold the same parts but for the time stamp, by each part's size and
    CRC-32 as their directories record them: a build that changed nothing, told apart
    without parsing or even inflating either (an edited part has another CRC-32 but once in
    four billion times, and then the file is kept, not lost)."""
    with zipfile.ZipFile(_opened(a)) as za, zipfile.ZipFile(_opened(b)) as zb:
        parts_a = {i.filename: (i.file_size, i.CRC) for i in za.infolist()}
        parts_b = {i.filename: (i.file_size, i.CRC) for i in zb.infolist()}
    parts_a.pop(_STAMPED, None)
    return parts_b.pop(_STAMPED, None) is not None and parts_a == parts_b


def same_workbook(a: Source, b: Source) -> bool:
    """Whether two workbook files hold the same sheets, names and cells: the same parts but
    for the time stamp (a rebuild that changed nothing), or else the same fingerprint (a
    file an office program saved again)."""
    try:
        return _same_parts(a, b) or fingerprint(a) == fingerprint(b)
    except (OSError, zipfile.BadZipFile, KeyError, ValueError, InvalidFileException):
        return False  # an unreadable file is not the same as a workbook
