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


def text(cell, value: str | None) -> None:  # type: ignore[no-untyped-def]
    """Write ``value`` as text, never as a formula, whatever it starts with (``=cmd|...``)."""
    cell.value = value
    if isinstance(value, str):
        cell.data_type = "s"


def validate(ws: Worksheet, cell: str, low: float, high: float | None, what: str) -> None:
    """Data validation: a decimal from ``low`` (exclusive when ``high`` is None) to ``high``."""
    from openpyxl.worksheet.datavalidation import DataValidation

    if high is None:
        dv = DataValidation(type="decimal", operator="greaterThan", formula1=f"{low:g}")
        dv.error = f"{what} must be greater than {low:g}."
    else:
        dv = DataValidation(
            type="decimal", operator="between", formula1=f"{low:g}", formula2=f"{high:g}"
        )
        dv.error = f"{what} must be between {low:g} and {high:g}."
    dv.errorTitle, dv.showErrorMessage = "value outside its valid range", True
    dv.add(cell)
    ws.add_data_validation(dv)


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
