"""The Scenario sheet: the text of the scenario file the workbook was built from.

A workbook's cells hold the scenario's values, not what the person wrote around them: the
comments, the order of the tables, a number typed ``1.0e6`` or ``"20 mi"``. ``photocost
extract`` writes the workbook's current values back into this text, so that what comes back is
the person's own file with the new numbers (issue 40). The sheet is hidden (it is a record for
extract, not a page to read or print; Format ▸ Sheet ▸ Show shows it) and holds text only, one
line a row from :data:`~.layout.SCENARIO_TEXT_FIRST_ROW`. Its values are the build's: the
Inputs sheet's are the current ones, and nothing in the workbook reads this sheet.
"""

from __future__ import annotations

from openpyxl.worksheet.worksheet import Worksheet

from . import layout as L
from .style import footer, protect, text, title, widths

__all__ = ["MAX_CELL_TEXT", "MAX_LINES", "scenario_text", "scenario_text_sheet"]

#: Excel's limit on a cell's text, in characters
MAX_CELL_TEXT = 32_767
#: the most lines the sheet keeps (a scenario file is a few hundred; a longer one is not kept)
MAX_LINES = 10_000

TITLE = "The scenario file this workbook was built from"
SUBTITLE = (
    "Its text as it was built, comments and all, one line a row: photocost extract writes the "
    "workbook's current values back into it. The values here are the build's; nothing reads them."
)
#: what the sheet says in place of a text it cannot keep (one text: a rebuild from the file
#: knows only that none was kept)
NOT_KEPT = (
    "The scenario file's text is not kept here: the scenario was not read from a file, or its "
    f"file has more than {MAX_LINES:,} lines or a line longer than a cell holds "
    f"({MAX_CELL_TEXT:,} characters). photocost extract writes the values into the blank "
    "template."
)


def _kept(source: str) -> list[str] | None:
    """The text's lines, or None when they cannot be kept."""
    lines = source.splitlines()
    if not source or len(lines) > MAX_LINES or any(len(x) > MAX_CELL_TEXT for x in lines):
        return None
    return lines


def scenario_text_sheet(ws: Worksheet, source: str) -> None:
    """The sheet holding ``source``, the scenario file's text (hidden, protected, text only)."""
    title(ws, TITLE, SUBTITLE)
    lines = _kept(source)
    if lines is None:
        text(ws[L.SCENARIO_TEXT_COL(L.SCENARIO_TEXT_FIRST_ROW)], NOT_KEPT)
    for k, line in enumerate(lines or []):
        if line:
            text(ws[L.SCENARIO_TEXT_COL(L.SCENARIO_TEXT_FIRST_ROW + k)], line)
    widths(ws, [L.SCENARIO_TEXT_COL])
    ws.sheet_state = "hidden"
    # no print area: LibreOffice prints a hidden sheet that has one (Excel never does); shown
    # and printed, its pages carry the footer every sheet's do
    footer(ws)
    protect(ws)


def scenario_text(ws: Worksheet) -> str:
    """The text a Scenario sheet keeps ("" when it keeps none): its lines, an empty cell an
    empty line, and so is a cell that is not text (a number, a formula: the generator writes
    none, and verify finds it in a cell it leaves empty)."""
    lines = []
    cells = ws._cells  # read, never made: an empty line is a cell the file does not hold
    for row in range(L.SCENARIO_TEXT_FIRST_ROW, ws.max_row + 1):
        cell = cells.get((row, 1))
        is_text = cell is not None and isinstance(cell.value, str) and cell.data_type == "s"
        lines.append(cell.value if is_text else "")
    if lines and lines[0] == NOT_KEPT:
        return ""
    return "\n".join(lines).rstrip("\n") + "\n" if any(lines) else ""
