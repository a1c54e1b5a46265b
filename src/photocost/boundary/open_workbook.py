"""Open a workbook from elsewhere: checked first (:mod:`.untrusted`), parsed from memory.

The one door through which ``verify``, ``extract`` and ``build --from`` take a workbook they
did not write; the file itself is never opened for writing.
"""

from __future__ import annotations

import contextlib
import io
import warnings
import zipfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import openpyxl
from openpyxl.reader.excel import ExcelReader
from openpyxl.workbook.workbook import Workbook

from .plain_cells import Trimmed
from .untrusted import Census, Checked, WorkbookRefused, inspect_untrusted

__all__ = [
    "formula_saved_values",
    "load_untrusted",
    "saved_values",
    "sheet_parts",
    "workbook_from_bytes",
    "workbook_from_checked",
]


#: what openpyxl raises on a part that passed the checks but does not make a workbook (a bad
#: style or string index, an attribute of the wrong type, a part it cannot place, XML that
#: lxml refuses though it is well formed: a namespace that is not a URI)
_PARSE_ERRORS = (
    ValueError, KeyError, IndexError, TypeError, AttributeError, EOFError, SyntaxError,
)  # fmt: skip


@contextlib.contextmanager
def _parsing(shown: str) -> Iterator[None]:
    """openpyxl parsing checked bytes: its harmless warnings quiet, what it raises on a part
    that does not make a workbook a :class:`WorkbookRefused`."""
    with warnings.catch_warnings():  # a file saved by Gnumeric has no default style: harmless
        warnings.filterwarnings("ignore", "Workbook contains no default style")
        # a chart openpyxl cannot read is left out of its workbook; verify audits the chart's
        # own part (its elements, series and texts), so the warning would only be noise
        warnings.filterwarnings("ignore", "Unable to read chart")
        # nor a sheet's extension it does not read: verify audits each by its URI
        warnings.filterwarnings("ignore", ".* extension is not supported and will be removed")
        try:
            yield
        except _PARSE_ERRORS as error:
            kind = type(error).__name__
            raise WorkbookRefused(
                shown, f"cannot be read as a workbook ({kind}: {error})"
            ) from error


def workbook_from_bytes(data: bytes, data_only: bool = False, shown: str = "workbook") -> Workbook:
    """Parse workbook bytes that :func:`~.untrusted.read_untrusted` has checked;
    :class:`WorkbookRefused` when they do not make a workbook."""
    with _parsing(shown):
        return openpyxl.load_workbook(io.BytesIO(data), data_only=data_only)


def workbook_from_checked(
    checked: Checked, data_only: bool = False, shown: str = "workbook"
) -> Workbook:
    """:func:`workbook_from_bytes` for a file the check has read: its large sheets' plain
    number cells (:mod:`.plain_cells`) are not parsed a second time but put into openpyxl's
    worksheets as its reader makes them. The same workbook, cell for cell, without parsing
    them twice (a LibreOffice save of the default: 1.3 s of processor time, not 2.3 s)."""
    trimmed = checked.census.trimmed
    if not trimmed:
        return workbook_from_bytes(checked.data, data_only, shown)
    with _parsing(shown):
        archive = _TrimmedArchive(checked.data, trimmed)
        reader = ExcelReader(io.BytesIO(checked.data), data_only=data_only)
        reader.archive, archive.reader = archive, reader
        reader.read()
        wb = reader.wb
        for _, index in archive.opened:
            if any(wb._sheets[index]._rels.find(_COMMENTS)):  # cells made for comments
                return workbook_from_bytes(checked.data, data_only, shown)
        for part, index in archive.opened:
            _bind(wb._sheets[index], trimmed[part])
    return wb


#: a sheet's comments relationship: openpyxl makes a cell for each comment after the cells
_COMMENTS = "http://schemas.openxmlformats.org/officeDocument/2006/relationships/comments"


class _TrimmedArchive(zipfile.ZipFile):
    """The checked file's zip, its large sheet parts read without their plain cells; records
    each such part as openpyxl opens it, with the index of the sheet it is about to make."""

    def __init__(self, data: bytes, trimmed: dict[str, Trimmed]) -> None:
        super().__init__(io.BytesIO(data))
        self.trimmed = trimmed
        self.reader: Any = None
        self.opened: list[tuple[str, int]] = []

    def open(self, name: Any, mode: str = "r", *args: Any, **kwargs: Any) -> Any:
        key = name.filename if isinstance(name, zipfile.ZipInfo) else name
        if mode == "r" and key in self.trimmed:
            self.opened.append((key, len(self.reader.wb._sheets)))
            return io.BytesIO(self.trimmed[key].xml)
        return super().open(name, mode, *args, **kwargs)


def _bind(ws: Any, trimmed: Trimmed) -> None:
    """Put a part's plain cells into its worksheet as openpyxl's reader makes them (its
    ``parse_cell`` and ``bind_cells``: a number, a date where the style is a date format),
    in its order: the file's cells in the file's (row by row, as the check found them), then
    the cells it made afterwards (a merged range's, a hyperlink's), in the order it made them."""
    from openpyxl.cell.cell import Cell
    from openpyxl.utils.datetime import from_excel
    from openpyxl.worksheet._reader import _cast_number

    wb = ws.parent
    styles, dates, spans = wb._cell_styles, wb._date_formats, wb._timedelta_formats
    read = list(ws._cells.items())
    kept = trimmed.written - len(trimmed.cells)  # the file's cells openpyxl read, first
    cells = dict(read[:kept])
    for row, column, style, saved in trimmed.cells:
        value, kind = _cast_number(saved), "n"
        if style in dates:
            kind = "d"
            try:
                value = from_excel(value, wb.epoch, timedelta=style in spans)
            except (OverflowError, ValueError):
                where = Cell(ws, row=row, column=column).coordinate
                warnings.warn(
                    f"Cell {where} is marked as a date but the serial value {value} is outside "
                    "the limits for dates. The cell will be treated as an error.",
                    stacklevel=2,
                )
                kind, value = "e", "#VALUE!"
        cell = Cell(ws, row=row, column=column, style_array=styles[style])
        cell._value, cell.data_type = value, kind
        cells[(row, column)] = cell
    ws._cells = dict(sorted(cells.items()))
    ws._cells.update(read[kept:])
    ws._current_row = ws.max_row


def load_untrusted(path: Path, data_only: bool = False) -> Workbook:
    """Open a workbook from elsewhere: checked first, parsed from memory, never written."""
    return workbook_from_checked(inspect_untrusted(Path(path)), data_only, str(path))


def saved_values(
    data: bytes, refs: Iterable[tuple[str, str]], shown: str = "workbook"
) -> dict[tuple[str, str], Any]:
    """The values saved in a workbook's bytes for the cells ``refs`` ((sheet, cell) pairs), as
    openpyxl reads them with ``data_only`` (a date-formatted number as a date); a cell of a
    sheet the file lacks is left out, one beyond its sheet's last row is None.

    Only the sheets asked about are read, each once and only down to the last row asked
    about, row by row in read-only mode: a sheet of 100,000 trials nobody asks about costs
    nothing (a read-only workbook would read its whole sheet again for each cell asked for by
    address)."""
    from openpyxl.utils.cell import column_index_from_string, coordinate_from_string

    wanted: dict[str, dict[tuple[int, int], str]] = {}
    for sheet, cell in refs:
        letters, row = coordinate_from_string(cell)
        wanted.setdefault(sheet, {})[(row, column_index_from_string(letters))] = cell
    with _parsing(shown):  # read-only: the rows are parsed as they are read, within it too
        wb = openpyxl.load_workbook(io.BytesIO(data), data_only=True, read_only=True)
        return _read(wb, wanted)


def _read(wb: Workbook, wanted: dict[str, dict[tuple[int, int], str]]) -> dict:
    try:
        found: dict[tuple[str, str], Any] = {}
        for sheet, cells in wanted.items():
            if sheet not in wb.sheetnames:
                continue
            last_row = max(row for row, _ in cells)
            last_col = max(col for _, col in cells)
            rows = wb[sheet].iter_rows(max_row=last_row, max_col=last_col, values_only=True)
            for r, row in enumerate(rows, start=1):
                for c, value in enumerate(row, start=1):
                    if (r, c) in cells:
                        found[(sheet, cells[(r, c)])] = value
            for cell in cells.values():  # beyond the sheet's last row: empty
                found.setdefault((sheet, cell), None)
        return found
    finally:
        wb.close()


_RELS = "{http://schemas.openxmlformats.org/package/2006/relationships}Relationship"
_R_ID = "{http://schemas.openxmlformats.org/officeDocument/2006/relationships}id"
_SHEET = "{http://schemas.openxmlformats.org/spreadsheetml/2006/main}sheet"


def sheet_parts(package: zipfile.ZipFile) -> dict[str, str]:
    """Each sheet's name → its part, from the workbook part and its relationships (checked
    bytes, read with defusedxml); empty when the workbook is not where openpyxl's files
    keep it."""
    from defusedxml.ElementTree import fromstring

    names = set(package.namelist())
    if not {"xl/workbook.xml", "xl/_rels/workbook.xml.rels"} <= names:
        return {}
    targets = {
        rel.get("Id"): rel.get("Target") or ""
        for rel in fromstring(package.read("xl/_rels/workbook.xml.rels")).iter(_RELS)
    }
    parts = {}
    for sheet in fromstring(package.read("xl/workbook.xml")).iter(_SHEET):
        target = targets.get(sheet.get(_R_ID), "")
        parts[sheet.get("name") or ""] = target[1:] if target.startswith("/") else f"xl/{target}"
    return parts


class _Unread(Exception):
    """A saved value the census's text does not settle (a shared string, a type openpyxl
    reads its own way): the read-only pass reads them all."""


def _as_openpyxl_reads(kind: str | None, text: str | None, number_format: str, epoch) -> Any:
    """A formula cell's saved text as openpyxl's ``data_only`` read gives it: a number (a date
    where its format is one), a text, a boolean, an error's text."""
    from openpyxl.styles.numbers import is_date_format, is_timedelta_format
    from openpyxl.utils.datetime import from_excel, from_ISO8601

    if not text:
        return None
    try:
        if kind in (None, "n"):
            value: Any = float(text) if any(c in text for c in ".eE") else int(text)
            if is_date_format(number_format):
                try:
                    return from_excel(value, epoch, timedelta=is_timedelta_format(number_format))
                except (OverflowError, ValueError):
                    return "#VALUE!"
            return value
        if kind == "b":
            return bool(int(text))
        if kind in ("str", "e"):
            return text
        if kind == "d":
            return from_ISO8601(text)
    except ValueError as error:
        raise _Unread from error
    raise _Unread


def formula_saved_values(
    census: Census, found: Workbook, package: zipfile.ZipFile, refs: Iterable[tuple[str, str]]
) -> dict[tuple[str, str], Any] | None:
    """What :func:`saved_values` gives for ``refs``, from what the untrusted read already
    holds: a formula cell's saved text as the census recorded it, any other cell's value as
    the whole load of the file read it (a constant's value is what it saves). None when that
    does not settle every cell (a shared string's result, a sheet part not found): then the
    read-only pass reads them, as before."""
    from openpyxl.utils.cell import coordinate_to_tuple

    parts = sheet_parts(package)
    sheets = {ws.title: ws._cells for ws in found.worksheets}  # looked up once, not a cell
    found_values: dict[tuple[str, str], Any] = {}
    for sheet, cell in refs:
        if sheet not in sheets:
            continue
        part = parts.get(sheet)
        if part is None:
            return None
        key = coordinate_to_tuple(cell)
        got = sheets[sheet].get(key)
        saved = census.formula_values.get(part, {}).get(key)
        if saved is None:  # no formula in the file's cell: its value is what it saves
            found_values[(sheet, cell)] = None if got is None else got.value
            continue
        number_format = got.number_format if got is not None else "General"
        try:
            found_values[(sheet, cell)] = _as_openpyxl_reads(*saved, number_format, found.epoch)
        except _Unread:
            return None
    return found_values
