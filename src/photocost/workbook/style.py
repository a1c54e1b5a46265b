"""Cell styles and number formats shared by the workbook's sheets."""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from decimal import Decimal

from openpyxl.chart.data_source import AxDataSource, StrRef
from openpyxl.styles import Alignment, Font, PatternFill, Protection
from openpyxl.utils import quote_sheetname, range_boundaries
from openpyxl.worksheet.properties import PageSetupProperties
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import FRACTION_UNIT
from .address import Cell, Column
from .address import cell as cell_at
from .layout import SUBTITLE_CELL, TITLE_CELL

SHARE = "0.00"
PERCENT = "0.0%"
COUNT = "#,##0"
SCIENTIFIC = "0.000E+00"
GENERAL = "General"
#: an editable fraction or rate, shown as the decimal it is (0.15) with every digit typed:
#: never General, which LibreOffice and Excel turn into a percent cell when "15%" is typed
#: there, and never a percent, where each reads a typed 0.2 its own way (LibreOffice as
#: 0.2 %; Excel as 20 %, or as 0.2 % when typed with its leading zero) (issue 38)
FRACTION = "0.0##############"
#: a 0/1 flag shown in words (the value stays a number for formulas and verification)
YES_NO = '"yes";"yes";"no"'

#: the charts' colours, each series' own (a colour left to the program would be whatever
#: its palette gives, and verify could not tell an honest one from the background's)
CHART_BLUE, CHART_ORANGE, CHART_GREY = "1F4E79", "ED7D31", "A5A5A5"

TITLE_FONT = Font(bold=True, size=14)
HEADER_FONT = Font(bold=True)
HEADER_FILL = PatternFill("solid", fgColor="D9E1F2")
INPUT_FONT = Font(color=CHART_BLUE, bold=True)
INPUT_FILL = PatternFill("solid", fgColor="FFF2CC")
UNLOCKED = Protection(locked=False)
WRAP = Alignment(wrap_text=True, vertical="top")
HEADER_ALIGNMENT = Alignment(wrap_text=True, vertical="bottom")
NUMBER_HEADER_ALIGNMENT = Alignment(wrap_text=True, vertical="bottom", horizontal="right")


def currency_of(ws: Worksheet) -> str:
    """The currency of the workbook ``ws`` belongs to (the scenario's ``[bid] currency``)."""
    return getattr(ws.parent, "currency", "$")


def money_format(currency: str = "$", cents: bool = False) -> str:
    """Money in ``currency``: whole units (``"€"#,##0``) or ``cents``."""
    return f'"{currency.replace(chr(34), "")}"#,##0' + (".00" if cents else "")


def shown_unit(unit: str, currency: str) -> str:
    """A catalogue unit as the workbook shows it: ``$/h`` in the scenario's currency."""
    return unit.replace("$", currency)


def number_format(unit: str, value: float | None = None, currency: str = "$") -> str:
    """The display format for a quantity in ``unit`` of about ``value``: money in whole
    units; other quantities by magnitude, scientific only for the very small or large."""
    if unit == "$":
        return money_format(currency)
    return magnitude_format(value)


def magnitude_format(value: float | None) -> str:
    """Digits that suit a number of this size, for people (never scientific: that is for the
    error routine's step alone): ``906,500,000``, ``291.95``, ``0.0310``, ``0.00004007``."""
    if value is None or not math.isfinite(value) or value == 0:
        return GENERAL
    size = abs(value)
    if size >= 1e12:
        return COUNT
    if size < 1e-3:  # four significant digits, written out
        return "0." + "0" * min(15, 3 - math.floor(math.log10(size)))
    if size >= 1000:
        return COUNT if float(value).is_integer() or size >= 1e5 else "#,##0.0"
    if size >= 1:
        return "0" if float(value).is_integer() else "#,##0.00"
    return "0.0000"


def input_format(unit: str, value: float, currency: str = "$") -> str:
    """An editable value's format: costs to the cent, fractions as decimals (:data:`FRACTION`),
    large whole numbers with separators, anything else as typed (a format must never hide a
    digit the user enters)."""
    if unit in (FRACTION_UNIT, "fraction"):
        return FRACTION
    if unit == "$":
        return money_format(currency, cents=True)
    if float(value).is_integer() and abs(value) >= 1000:
        return COUNT
    return GENERAL


def table_format(unit: str, value: float, currency: str = "$") -> str:
    """An input's value in a table people read, not the cell it is typed in: as
    :func:`input_format` shows it when that is short and exact (0.25, 1,610, $72.17, 5.2923);
    a value converted from another unit or escalated with separators and five significant
    digits (38,261,188, 1,609.3, 56.327; under 1, :func:`magnitude_format`'s four)."""
    shown = input_format(unit, value, currency)
    if shown != GENERAL or not math.isfinite(value) or value == 0:
        return shown
    if abs(value) < 1000 and len(Decimal(repr(value)).normalize().as_tuple().digits) <= 5:
        return GENERAL  # as typed: 0.00002, 192.45
    if abs(value) < 1:
        return magnitude_format(value)
    decimals = max(0, 5 - (math.floor(math.log10(abs(value))) + 1))
    return COUNT + ("." + "0" * decimals if decimals else "")


def title(ws: Worksheet, text: str, subtitle: str = "") -> None:
    """The sheet's title, and a subtitle below it."""
    ws[TITLE_CELL] = text
    ws[TITLE_CELL].font = TITLE_FONT
    if subtitle:
        ws[SUBTITLE_CELL] = subtitle


def wrapped(ws: Worksheet, cell: str, through_col: str, height: float) -> None:
    """Text in ``cell`` wrapped across its row up to column ``through_col``, the row
    ``height`` points tall (a subtitle, a note)."""
    ws[cell].alignment = WRAP
    row = Cell(cell).row
    ws.merge_cells(Cell(cell).to(Column(through_col)(row)))
    ws.row_dimensions[row].height = height


def header(
    ws: Worksheet,
    row: int,
    labels: tuple[str, ...] | list[str],
    first_col: int = 1,
    numbers_from: int | None = None,
) -> None:
    """A header row: bold on a tint, wrapped (a long label takes two lines, never cut off);
    the labels from ``numbers_from`` (an offset) on right-aligned, over the numbers they head."""
    for offset, label in enumerate(labels):
        cell = ws.cell(row=row, column=first_col + offset, value=label)
        cell.font = HEADER_FONT
        cell.fill = HEADER_FILL
        numeric = numbers_from is not None and offset >= numbers_from
        cell.alignment = NUMBER_HEADER_ALIGNMENT if numeric else HEADER_ALIGNMENT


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


def widths(ws: Worksheet, *tables: Mapping[str, Column] | Iterable[Column]) -> None:
    """Each column's width, as the layout's column tables (or columns) give it: a sheet's
    widths are its tables', never letters of its own (issue 44)."""
    for table in tables:
        for column in table.values() if isinstance(table, Mapping) else table:
            if column.width is not None:
                ws.column_dimensions[str(column)].width = column.width


#: the printed page inside the margins :func:`printed` sets (US letter), in points: across
#: and down, portrait and landscape
PAGE_POINTS = {
    False: (8.5 * 72 - 2 * 0.5 * 72, 11 * 72 - (0.6 + 0.8) * 72),
    True: (11 * 72 - 2 * 0.5 * 72, 8.5 * 72 - (0.6 + 0.8) * 72),
}
#: the smallest print scale at which 11 pt text is still 7 pt on paper (issue 43)
MIN_SCALE = 7 / 11


def columns_points(ws: Worksheet, first: str, last: str) -> float:
    """The width of the columns ``first`` to ``last`` in points, as LibreOffice prints them
    (:func:`~.text_fit.column_points`: the widest of the programs'), hidden ones left out."""
    from openpyxl.utils import column_index_from_string, get_column_letter

    from .text_fit import column_points, column_width

    letters = (
        get_column_letter(c)
        for c in range(column_index_from_string(first), column_index_from_string(last) + 1)
    )
    return sum(column_points(width) for c in letters if (width := column_width(ws, c)))


def printed(
    ws: Worksheet,
    through: str,
    landscape: bool = False,
    title_rows: str | None = None,
    pages_tall: int = 0,
    title_cols: str | None = None,
    breaks: tuple[str, ...] = (),
) -> None:
    """How the sheet prints: from its title through the cell ``through``, one page wide
    (``pages_tall`` pages, 0: as many as it takes), the rows ``title_rows`` repeated on every
    page, the project, the sheet, the page and the firm in the footer.

    A sheet too wide for one readable page (:data:`MIN_SCALE`) prints across pages instead:
    a page begins at each column of ``breaks``, the columns ``title_cols`` ("A:C") repeated on
    each, all at the scale the widest of them allows, as many pages down as it takes."""
    ws.print_area = f"{TITLE_CELL}:{through}"
    if title_rows:
        ws.print_title_rows = title_rows
    ws.page_setup.orientation = "landscape" if landscape else "portrait"
    ws.page_setup.paperSize = ws.PAPERSIZE_LETTER
    if breaks:
        _across(ws, through, landscape, title_cols, breaks)
    else:
        ws.page_setup.fitToWidth, ws.page_setup.fitToHeight = 1, pages_tall
        ws.sheet_properties.pageSetUpPr = PageSetupProperties(fitToPage=True)
    ws.print_options.gridLines = False
    _clear_of_numbers(ws, f"{TITLE_CELL}:{through}")
    ws.page_margins.left = ws.page_margins.right = 0.5
    ws.page_margins.top, ws.page_margins.bottom = 0.6, 0.8  # the footer sits in the bottom margin
    footer(ws)


def _numeric_entries(ws: Worksheet) -> set[str]:
    """The cells a data validation holds to a number (decimal or whole)."""
    cells: set[str] = set()
    for dv in ws.data_validations.dataValidation:
        if dv.type in ("decimal", "whole"):
            for ref in dv.sqref.ranges:
                cells |= {cell_at(c, r) for r, c in ref.cells}
    return cells


def _clear_of_numbers(ws: Worksheet, area: str) -> None:
    """Indent each text that begins where a number may end: a text written in the cell right
    of a number or a formula, printed straight after it ("2≥ 3", "2m"). By what the cells are,
    never what they hold now, and never beside or in an editable cell: an edit (a value
    typed, a note written) must not ask for another presentation (verify compares it with the
    generator's at the file's own inputs)."""
    numeric = _numeric_entries(ws)
    first, top, last, bottom = range_boundaries(area)
    cells = ws._cells  # those written: an empty cell, or one right of it, asks for nothing
    for (row, column), cell in sorted(cells.items()):
        left = cells.get((row, column - 1))
        if left is None or not (top <= row <= bottom and first < column <= last):
            continue
        if cell.protection.locked is False:
            continue  # what the person types decides it
        value, text, align = left.value, cell.value, cell.alignment
        if left.protection.locked is False:  # an entry: a number by its validation
            number, formula = left.coordinate in numeric, False
        else:
            number = isinstance(value, int | float) and not isinstance(value, bool)
            formula = isinstance(value, str) and value.startswith("=")
        if not (number or formula) or (left.alignment.horizontal or "general") not in (
            "general",
            "right",
        ):
            continue
        literal = isinstance(text, str) and text and not text.startswith("=")
        if literal and align.horizontal in (None, "general", "left") and not align.indent:
            # Excel and LibreOffice indent only a text aligned left
            cell.alignment = Alignment("left", align.vertical, wrap_text=align.wrap_text, indent=1)


def _across(
    ws: Worksheet, through: str, landscape: bool, title_cols: str | None, breaks: tuple[str, ...]
) -> None:
    """Pages across from each column of ``breaks``, at one scale (a whole percentage) that
    prints the widest page, its repeated ``title_cols`` included, inside the margins."""
    from openpyxl.utils import column_index_from_string, get_column_letter
    from openpyxl.worksheet.pagebreak import Break

    last = "".join(ch for ch in through if ch.isalpha())
    titles = title_cols.split(":") if title_cols else None
    repeated = columns_points(ws, *titles) if titles else 0.0
    starts = [get_column_letter(column_index_from_string(titles[1]) + 1) if titles else "A"]
    starts += list(breaks)
    ends = [get_column_letter(column_index_from_string(b) - 1) for b in breaks] + [last]
    widest = max(repeated + columns_points(ws, a, b) for a, b in zip(starts, ends, strict=True))
    scale = math.floor(100 * min(1.0, PAGE_POINTS[landscape][0] / widest))
    if title_cols:
        ws.print_title_cols = title_cols
    for b in breaks:
        ws.col_breaks.append(Break(id=column_index_from_string(b) - 1))
    ws.page_setup.scale = scale
    ws.sheet_properties.pageSetUpPr = PageSetupProperties(fitToPage=False)


#: a name in a footer is cut to this many characters (the project's, left), and the firm's
#: (right, after the bid's number on the Bid): three sections share the line, and a longer
#: name printed over the page number (issue 43)
FOOTER_NAME, FOOTER_FIRM = 34, 28


def cut_name(name: str, most: int | None) -> str:
    """``name`` as a footer prints it: whole when it fits ``most`` characters (None: any),
    else cut at a word before it, an ellipsis after."""
    if most is None or len(name) <= most:
        return name
    head = name[: most - 1]
    return (head.rsplit(" ", 1)[0] if " " in head else head).rstrip(" ,·-") + "…"


def footer(ws: Worksheet) -> None:
    """The printed pages' footer: the project and the sheet, the page, the firm."""
    project, firm = (
        cut_name(getattr(ws.parent, k, ""), cut).replace("&", "&&")
        for k, cut in (("project", FOOTER_NAME), ("firm", FOOTER_FIRM))
    )
    ws.oddFooter.left.text = f"{project} · &A" if project else "&A"  # whose, and which sheet
    ws.oddFooter.center.text = "Page &P of &N"
    ws.oddFooter.right.text = firm  # the firm's, not the tool's


def fit_rows(ws: Worksheet, columns: Sequence[Column], first: int, last: int) -> None:
    """Wrap ``columns`` (the layout's, at their widths) in rows ``first`` to ``last`` and make
    each row tall enough for its longest text, so wrapped text never prints over the next row.
    A formula's text is measured by the value saved with it."""
    saved = getattr(ws.parent, "cached", {}).get(ws.title, {})
    widths(ws, columns)
    for row in range(first, last + 1):
        lines = 1
        for column in columns:
            width = column.width
            cell = ws[column(row)]
            value = saved.get(cell.coordinate, cell.value)
            if isinstance(value, str) and value:
                cell.alignment = WRAP
                # about 1.1 characters a unit of width: an estimate that errs long
                lines = max(lines, math.ceil(len(value) / (width * 1.1)))
        if lines > 1:
            ws.row_dimensions[row].height = 15 * lines
            for cell in ws[row]:  # the row's other cells at the top too, level with the text
                if not cell.alignment.wrap_text:
                    cell.alignment = Alignment(vertical="top")


def protect(ws: Worksheet) -> None:
    """Sheet protection on, no password: formulas are guarded, input cells stay editable."""
    ws.protection.sheet = True
    ws.protection.formatColumns = False
    ws.protection.formatRows = False


def text_categories(chart, ws: Worksheet, column: str, first: int, last: int) -> None:  # type: ignore[no-untyped-def]
    """Give every series of ``chart`` text categories (a string reference, or they do not show)."""
    ref = f"{quote_sheetname(ws.title)}!{Column(column).absolute_span(first, last)}"
    for series in chart.series:
        series.cat = AxDataSource(strRef=StrRef(f=ref))
