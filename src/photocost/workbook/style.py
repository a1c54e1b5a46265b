"""Cell styles and number formats shared by the workbook's sheets."""

from __future__ import annotations

from openpyxl.chart.data_source import AxDataSource, StrRef
from openpyxl.styles import Alignment, Font, PatternFill, Protection
from openpyxl.worksheet.worksheet import Worksheet

MONEY = '"$"#,##0'
SHARE = "0.00"
GENERAL = "General"

TITLE_FONT = Font(bold=True, size=14)
HEADER_FONT = Font(bold=True)
HEADER_FILL = PatternFill("solid", fgColor="D9E1F2")
INPUT_FONT = Font(color="1F4E79", bold=True)
INPUT_FILL = PatternFill("solid", fgColor="FFF2CC")
UNLOCKED = Protection(locked=False)
WRAP = Alignment(wrap_text=True, vertical="top")


def number_format(unit: str) -> str:
    """The display format for a quantity in ``unit``."""
    return MONEY if unit == "$" else GENERAL


def title(ws: Worksheet, text: str, subtitle: str = "") -> None:
    ws["A1"] = text
    ws["A1"].font = TITLE_FONT
    if subtitle:
        ws["A2"] = subtitle


def header(
    ws: Worksheet, row: int, labels: tuple[str, ...] | list[str], first_col: int = 1
) -> None:
    for offset, label in enumerate(labels):
        cell = ws.cell(row=row, column=first_col + offset, value=label)
        cell.font = HEADER_FONT
        cell.fill = HEADER_FILL


def editable(cell) -> None:  # type: ignore[no-untyped-def]
    """Mark a cell as one the user edits: unlocked under sheet protection, visibly styled."""
    cell.protection = UNLOCKED
    cell.font = INPUT_FONT
    cell.fill = INPUT_FILL


def widths(ws: Worksheet, **columns: float) -> None:
    for letter, width in columns.items():
        ws.column_dimensions[letter].width = width


def protect(ws: Worksheet) -> None:
    """Sheet protection on, no password: formulas are guarded, input cells stay editable."""
    ws.protection.sheet = True
    ws.protection.formatColumns = False
    ws.protection.formatRows = False


def text_categories(chart, ws: Worksheet, column: str, first: int, last: int) -> None:  # type: ignore[no-untyped-def]
    """Give every series of ``chart`` text categories (a string reference, or they do not show)."""
    ref = f"'{ws.title}'!${column}${first}:${column}${last}"
    for series in chart.series:
        series.cat = AxDataSource(strRef=StrRef(f=ref))
