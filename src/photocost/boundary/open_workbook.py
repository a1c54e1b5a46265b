"""Open a workbook from elsewhere: checked first (:mod:`.untrusted`), parsed from memory.

The one door through which ``verify``, ``extract`` and ``build --from`` take a workbook they
did not write; the file itself is never opened for writing.
"""

from __future__ import annotations

import contextlib
import io
import warnings
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import openpyxl
from openpyxl.workbook.workbook import Workbook

from .untrusted import WorkbookRefused, read_untrusted

__all__ = ["load_untrusted", "saved_values", "workbook_from_bytes"]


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


def load_untrusted(path: Path, data_only: bool = False) -> Workbook:
    """Open a workbook from elsewhere: checked first, parsed from memory, never written."""
    return workbook_from_bytes(read_untrusted(Path(path)), data_only, str(path))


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
