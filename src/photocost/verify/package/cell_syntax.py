"""What a sheet's XML says of its cells before the workbook is loaded: a saved number that is
not in Excel's syntax, and a cell written twice. Each is read as the file streams by (the
untrusted check's census) and is a finding at its cell: where two programs would read two
different values, whatever verify compared, another program shows another number.
"""

from __future__ import annotations

import zipfile

from ...boundary.open_workbook import sheet_parts
from ...boundary.untrusted import Census
from ...workbook.address import cell as cell_at
from ..findings import Finding

__all__ = ["cell_namer", "cells_twice", "number_syntax"]


def number_syntax(census: Census, package: zipfile.ZipFile) -> list[Finding]:
    """A finding at each cell whose saved number is not in Excel's syntax (the census's
    ``malformed_numbers``): whatever verify compares, another program reads another number."""
    at = cell_namer(package)
    return [
        Finding(
            "number-syntax",
            *at(part, row, column, "saved in the file"),
            "a number as Excel writes one",
            text,
        )
        for part, row, column, text in census.malformed_numbers
    ]


def cells_twice(census: Census, package: zipfile.ZipFile) -> list[Finding]:
    """A finding at each cell a sheet writes twice (the census's ``cells_twice``)."""
    at = cell_namer(package)
    return [
        Finding(
            "cell-twice", *at(part, row, column, "in the sheet's XML"), "one cell", "two copies"
        )
        for part, row, column in census.cells_twice
    ]


def cell_namer(package: zipfile.ZipFile):  # type: ignore[no-untyped-def]
    """(part, row, column, where) → a finding's sheet, cell and what it is about."""
    sheets = {part: sheet for sheet, part in sheet_parts(package).items()}

    def at(part: str, row: int, column: int, where: str) -> tuple[str, str, str]:
        sheet, cell = sheets.get(part, part), cell_at(column, row)
        return sheet, cell, f"{sheet}!{cell}, {where}"

    return at
