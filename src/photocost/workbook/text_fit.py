"""How many lines a text takes in a cell, and how tall its row must be, measured, not guessed.

A wrapped cell's row does not grow by itself in a generated file: its height is what the
generator writes, and a text taller than its row prints over the next one (issue 43: a firm's
registration over its telephone line). So the height is measured from the text: its words laid
greedily on lines as wide as the cell, each word as wide as DejaVu Sans makes it (the font
LibreOffice prints the workbook's Calibri in where Calibri and Carlito are missing, and wider
than both, so Excel and LibreOffice with Carlito need no more lines), a line as tall as Excel
makes one (the taller of the two programs').
"""

from __future__ import annotations

import math

from openpyxl.utils import column_index_from_string, get_column_letter
from openpyxl.worksheet.worksheet import Worksheet

from .font_widths import UNITS_PER_EM, WIDTHS

__all__ = ["LINE_POINTS", "column_points", "fit_row", "lines_in", "row_points", "text_units"]

#: a measured text is taken this much wider than the sum of its advances (hinting, kerning)
MARGIN = 1.04
#: the width of a column the file states is in digits of the default font (11 pt Calibri),
#: which a program lays out in the font it prints with: LibreOffice's DejaVu Sans makes both
#: the column and its text wider alike, so a cell holds as many characters in either
DIGIT = WIDTHS["0"][0]
#: the digits a cell keeps clear inside its edges, both sides together
PADDING = 0.5
#: a line of 11 pt text in a wrapped cell, in points (Excel's; LibreOffice's is 13.2)
LINE_POINTS = 14.5


def column_points(width: float) -> float:
    """A column ``width`` digits wide in points, as LibreOffice prints it in DejaVu Sans (the
    widest of the programs': what a one-page fit must allow for)."""
    return width * DIGIT / UNITS_PER_EM * 11 + 3.75


def text_units(text: str, size: float = 11, bold: bool = False) -> float:
    """The width of ``text`` on one line in font units of 11 pt DejaVu Sans (a character the
    table does not hold counts an em, the widest)."""
    units = sum(WIDTHS.get(ch, (UNITS_PER_EM, UNITS_PER_EM))[bold] for ch in text)
    return units * size / 11 * MARGIN


def lines_in(text: str, width: float, size: float = 11, bold: bool = False) -> int:
    """The lines ``text`` takes in a wrapped cell ``width`` digits wide: each paragraph (a line
    break) its words laid greedily, a word wider than the cell broken where it must."""
    room = (width - PADDING) * DIGIT
    space = text_units(" ", size, bold)
    lines = 0
    for paragraph in text.split("\n"):
        used, count = 0.0, 1
        for word in paragraph.split(" "):
            w = text_units(word, size, bold)
            if w > room:  # broken across lines by itself
                count += math.ceil(w / room) - (1 if used == 0 else 0)
                used = w % room
            elif used and used + space + w > room:
                count, used = count + 1, w
            else:
                used += (space if used else 0) + w
        lines += count
    return lines


def row_points(text: str, width: float, size: float = 11, bold: bool = False) -> float:
    """The height of a row that shows ``text`` whole in a cell ``width`` digits wide."""
    return lines_in(text, width, size, bold) * LINE_POINTS * size / 11


#: the width of a column the sheet does not size (Excel's and LibreOffice's default)
DEFAULT_WIDTH = 8.43


def column_width(ws: Worksheet, letter: str) -> float:
    """The width column ``letter`` shows, in characters: the width of the sheet's record of it
    (openpyxl writes a record made only by reading it as 13 wide, so reading never makes
    one), the default where there is none, 0 hidden."""
    dims = ws.column_dimensions.get(letter)
    if dims is not None and dims.hidden:
        return 0.0
    return dims.width if dims is not None and dims.customWidth else DEFAULT_WIDTH


def fit_row(ws: Worksheet, coord: str, through: str) -> None:
    """Make the row of ``coord`` tall enough for its text, wrapped from its column through
    ``through`` at the widths set now (a formula's text: the value saved with it)."""
    cell = ws[coord]
    saved = getattr(ws.parent, "cached", {}).get(ws.title, {})
    value = saved.get(cell.coordinate, cell.value)
    if not isinstance(value, str) or not value:
        return
    first, last = column_index_from_string(cell.column_letter), column_index_from_string(through)
    columns = (get_column_letter(c) for c in range(first, last + 1))
    width = sum(column_width(ws, c) for c in columns)
    font = cell.font
    height = row_points(value, width, font.sz or 11, bool(font.b))
    if height > LINE_POINTS:
        dims = ws.row_dimensions[cell.row]
        dims.height = max(dims.height or 0, height)
