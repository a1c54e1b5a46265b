"""The scale a sheet prints at, from what the file states: an explicit scale, or the fit to
its pages' width (and height) of its print area's columns (and rows) as LibreOffice prints
them. The printed PDFs confirm it (test_print); this lets a test without LibreOffice hold
every sheet of many workbooks to a readable scale."""

from __future__ import annotations

from openpyxl.utils import get_column_letter, range_boundaries
from openpyxl.worksheet.worksheet import Worksheet

from photocost.workbook.style import PAGE_POINTS, columns_points

#: the height of a word's box as ``pdftotext -bbox`` reads LibreOffice's PDF, per point of type:
#: 11 pt DejaVu Sans printed at 100 % makes boxes 14.30 pt tall (test_print measures it again)
BOX_PER_POINT = 1.30
#: the smallest type a printed page may hold, in points on paper (issue 43)
SMALLEST_TYPE = 7.0
#: a row without a stated height, in points (LibreOffice's default for 11 pt text)
DEFAULT_ROW = 15.0


def print_scale(ws: Worksheet) -> float:
    """The scale ``ws`` prints at (1: full size)."""
    setup = ws.page_setup
    if not ws.sheet_properties.pageSetUpPr.fitToPage:
        return (setup.scale or 100) / 100
    area = ws.print_area if isinstance(ws.print_area, str) else ws.print_area[0]
    first, top, last, bottom = range_boundaries(area.split("!")[-1].replace("$", ""))
    across, down = PAGE_POINTS[setup.orientation == "landscape"]
    wide = columns_points(ws, get_column_letter(first), get_column_letter(last))
    scale = min(1.0, across * int(setup.fitToWidth or 1) / wide)
    tall = int(setup.fitToHeight or 0)
    if tall:
        rows = ws.row_dimensions
        high = sum(
            rows[r].height or DEFAULT_ROW for r in range(top, bottom + 1) if not rows[r].hidden
        )
        scale = min(scale, down * tall / high)
    return scale
