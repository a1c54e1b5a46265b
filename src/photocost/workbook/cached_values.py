"""Every formula cell saved with the value the Python reference computes for it, as Excel does.

openpyxl writes a formula with an empty value. Excel recalculates on open (the file still asks
for a full calculation on load), but a mail or phone preview, Protected View and any reader that
does not calculate show blanks. So each sheet module records, beside each formula it writes, the
reference's value for that cell (:func:`live`, :func:`live_array`), and
:class:`CachedWorkbook` writes those values into the saved worksheets, in the shape
XlsxWriter's ``write_formula(..., value)`` gives them: ``<c><f>…</f><v>…</v></c>``, with
``t="str"`` for text and ``t="b"`` for a truth value. An array formula's other cells are saved
as plain values, as Excel saves them.

The values are the reference's, not a recalculation of the formulas: the test harness
recalculates the file with LibreOffice and compares every cell with what is saved here.
"""

from __future__ import annotations

import io
import math
import re
import zipfile
from collections.abc import Sequence
from pathlib import Path
from typing import IO, Any
from xml.etree import ElementTree
from xml.sax.saxutils import escape

from openpyxl import Workbook
from openpyxl.cell.cell import Cell
from openpyxl.utils import column_index_from_string
from openpyxl.utils.cell import range_boundaries
from openpyxl.worksheet.formula import ArrayFormula
from openpyxl.worksheet.worksheet import Worksheet

from ..project.numbers import fixed
from .address import cell
from .canonical_xml import entry, part

__all__ = [
    "MAX_ARRAY_CELLS",
    "CachedWorkbook",
    "array_rows",
    "cell_value",
    "fixed",
    "general",
    "live",
    "live_array",
    "record",
    "saved_whole",
]

#: a sheet's array formulas save values in all their cells up to this many cells in all (the
#: Add-in sheet's table); beyond, none of their cells carries one, as on the Trials sheet,
#: whose 108,000 cells (1,000 trials) would make the file 20 times larger and 12 times slower
#: to open for a preview of trials nobody reads one by one. Whole or none: an array saved with
#: its first cell's value only is taken by Gnumeric as computed, its other cells empty, and
#: an edit then recomputes the trials from those empty cells (the Risk sheet's #DIV/0!, issue
#: 38); an array saved without a value Gnumeric computes on opening, as Excel (full calculation
#: on load) and LibreOffice (every array dirty) do anyway
MAX_ARRAY_CELLS = 10_000

_DOC_REL = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
_SHEET_REL = f"{_DOC_REL}/worksheet"
_MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
#: a formula cell as openpyxl writes it, with either of its XML writers (lxml's or the
#: standard library's): an empty value after the formula
_FORMULA_CELL = re.compile(r'<c r="([A-Z]+[0-9]+)"([^>]*)><f([^>]*)>([^<]*)</f><v(?: ?/>|></v>)')
#: an empty styled cell as openpyxl writes it, typed a number (``<c r="E43" s="6" t="n"/>``),
#: which IronCalc reads as 0; Excel writes it untyped, as empty (issue 45)
_EMPTY_TYPED = re.compile(rb'(<c r="[A-Z]+[0-9]+"(?: s="[0-9]+")?) t="n"/>')
_FONT = re.compile(r"<font>(.*?)</font>", re.S)
_FONT_CHILD = re.compile(r"(<(\w+)\b[^<>]*?/>)")
_FONT_ORDER = (
    "b", "i", "strike", "condense", "extend", "outline", "shadow", "u", "vertAlign", "sz",
    "color", "name", "family", "charset", "scheme",
)  # fmt: skip
_ROW = re.compile(r'<row r="([0-9]+)"([^>]*?)(?:/>|>(.*?)</row>)', re.S)
_CELL = re.compile(r'<c r="([A-Z]+)[0-9]+"[^>]*?(?:/>|>.*?</c>)', re.S)


def cell_value(value: Any) -> Any:
    """A reference value as a spreadsheet shows it: an undefined number (NaN) is blank text,
    a division by zero (an infinity) the error ``#DIV/0!``."""
    if isinstance(value, (bool, str)) or value is None:
        return value
    if hasattr(value, "item"):  # a numpy scalar
        value = value.item()
    if isinstance(value, bool):
        return value
    value = float(value)
    if math.isnan(value):
        return ""
    if math.isinf(value):
        return _Error("#DIV/0!")
    return value


class _Error(str):
    """A spreadsheet error value (``#DIV/0!``)."""


#: the value of a formula that gives NA(): a percentile among the trials the model cannot
#: price (:mod:`.counted`)
NOT_AVAILABLE = _Error("#N/A")


class CachedWorkbook(Workbook):
    """A workbook that keeps the reference's value of each formula cell and saves it too, and
    knows the currency its money is in, and whose it is (the project and the firm its printed
    pages name)."""

    def __init__(self, currency: str = "$", project: str = "", firm: str = "") -> None:
        super().__init__()
        self.currency = currency
        self.project, self.firm = project, firm
        #: sheet title → cell → value
        self.cached: dict[str, dict[str, Any]] = {}
        #: sheet title → anchor cell → (range, rows of values)
        self.cached_arrays: dict[str, dict[str, tuple[str, Sequence[Sequence[Any]]]]] = {}

    def save(self, filename: str | Path | IO[bytes]) -> None:  # type: ignore[override]
        buffer = io.BytesIO()
        super().save(buffer)
        data = _with_values(buffer.getvalue(), self)
        if hasattr(filename, "write"):
            filename.write(data)  # type: ignore[union-attr]
        else:
            Path(filename).write_bytes(data)


def record(ws: Worksheet, coord: str, value: Any) -> None:
    """Record ``value``, the reference's result, for the formula in ``coord`` (``AU9`` or
    ``AU$9``: the cell, however its address is spelled)."""
    ws.parent.cached.setdefault(ws.title, {})[coord.replace("$", "")] = cell_value(value)


def live(ws: Worksheet, coord: str, formula: str, value: Any) -> Cell:
    """Write ``formula`` into ``coord`` and record ``value``, the reference's result for it."""
    cell = ws[coord]  # the address read once (openpyxl's ws[coord] = … reads it again)
    cell.value = formula
    record(ws, coord, value)
    return cell


def general(value: float) -> str:
    """A number joined to text with ``&``: up to 15 significant digits, no trailing zeros."""
    return f"{float(value):.15g}"


def live_array(ws: Worksheet, ref: str, formula: str, values: Any) -> Cell:
    """Write the array ``formula`` over ``ref`` and record its values: a column (a sequence
    of values) or rows of values, top-left first."""
    anchor = ref.split(":")[0].replace("$", "")
    ws[anchor] = ArrayFormula(ref.replace("$", ""), formula)
    ws.parent.cached_arrays.setdefault(ws.title, {})[anchor] = (ref.replace("$", ""), values)
    first = values[0]
    ws.parent.cached.setdefault(ws.title, {})[anchor] = cell_value(
        first[0] if isinstance(first, (list, tuple)) else first
    )
    return ws[anchor]


def array_rows(values: Any) -> list[Sequence[Any]]:
    """An array's values as rows: a column (a sequence of values, or a numpy array: made a
    list only when the file is written, which a workbook built to compare with never is)
    becomes one-value rows."""
    if hasattr(values, "tolist"):
        values = values.tolist()
    return [row if isinstance(row, (list, tuple)) else [row] for row in values]


def _xml_value(value: Any) -> tuple[str, str]:
    """The cell's type attribute and its ``<v>`` text."""
    if isinstance(value, _Error):
        return ' t="e"', escape(value)
    if isinstance(value, bool):
        return ' t="b"', "1" if value else "0"
    if isinstance(value, str):
        return ' t="str"', escape(value)
    return "", repr(float(value))


def _sheet_parts(data: bytes, wb: Workbook) -> dict[str, str]:
    """Sheet title → its part's name in the saved package (from the workbook's relationships)."""
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        rels = ElementTree.fromstring(zf.read("xl/_rels/workbook.xml.rels"))
        book = ElementTree.fromstring(zf.read("xl/workbook.xml"))
    targets = {
        rel.get("Id"): rel.get("Target", "").lstrip("/")
        for rel in rels
        if rel.get("Type") == _SHEET_REL
    }
    parts = {}
    for sheet in book.iter(f"{{{_MAIN}}}sheet"):
        target = targets[sheet.get(f"{{{_DOC_REL}}}id")]
        parts[sheet.get("name")] = target if target.startswith("xl/") else f"xl/{target}"
    missing = set(wb.sheetnames) - set(parts)
    if missing:  # pragma: no cover - openpyxl always writes every sheet's relationship
        raise RuntimeError(f"no part found for sheets {sorted(missing)}")
    return parts


def _fill_formulas(xml: str, cells: dict[str, Any]) -> str:
    """Each formula's recorded value after it; a formula without one (the Trials sheet's
    arrays) saved with no ``<v>`` at all, as Excel saves a formula it has not computed,
    rather than an empty one that a reader may take for a value."""

    def fill(m: re.Match[str]) -> str:
        coord, attrs, f_attrs, formula = m.groups()
        if coord not in cells or cells[coord] is None:
            return f'<c r="{coord}"{attrs}><f{f_attrs}>{formula}</f>'
        kind, text = _xml_value(cells[coord])
        return f'<c r="{coord}"{attrs}{kind}><f{f_attrs}>{formula}</f><v>{text}</v>'

    return _FORMULA_CELL.sub(fill, xml)


def saved_whole(arrays: dict[str, tuple[str, Sequence[Sequence[Any]]]]) -> bool:
    """Whether a sheet's arrays are small enough to save a value in every cell
    (:data:`MAX_ARRAY_CELLS`); else none of them saves one."""
    bounds = [range_boundaries(ref) for ref, _ in arrays.values()]
    return sum((c2 - c1 + 1) * (r2 - r1 + 1) for c1, r1, c2, r2 in bounds) <= MAX_ARRAY_CELLS


def _fill_arrays(xml: str, arrays: dict[str, tuple[str, Sequence[Sequence[Any]]]]) -> str:
    """Add an array's other cells, as values, to their rows (in column order)."""
    new: dict[int, list[tuple[int, str]]] = {}
    bounds = [(range_boundaries(ref), rows) for ref, rows in arrays.values()]
    for (min_col, min_row, max_col, max_row), values in bounds:
        for i, row_values in enumerate(array_rows(values)[: max_row - min_row + 1]):
            for j, value in enumerate(row_values[: max_col - min_col + 1]):
                if i == 0 and j == 0:
                    continue  # the anchor holds the formula
                value = cell_value(value)
                if value is None:
                    continue
                col = min_col + j
                kind, text = _xml_value(value)
                new.setdefault(min_row + i, []).append((col, f"{kind}><v>{text}</v></c>"))
    if not new:
        return xml

    def merge(m: re.Match[str]) -> str:
        number = int(m.group(1))
        if number not in new:
            return m.group(0)
        body = m.group(3) or ""
        cells = {column_index_from_string(c.group(1)): c for c in _CELL.finditer(body)}
        for col, value in new.pop(number):
            cells[col] = _with_value(cells.get(col), cell(col, number), value)
        ordered = (c if isinstance(c, str) else c.group(0) for _, c in sorted(cells.items()))
        return f'<row r="{number}"{m.group(2)}>{"".join(ordered)}</row>'

    xml = _ROW.sub(merge, xml)
    if new:  # rows that held nothing before: add them in order
        rows = [
            (
                n,
                f'<row r="{n}">'
                + "".join(_with_value(None, cell(col, n), value) for col, value in sorted(cells))
                + "</row>",
            )
            for n, cells in new.items()
        ]
        existing = [(int(m.group(1)), m.group(0)) for m in _ROW.finditer(xml)]
        merged = sorted(existing + rows)
        start, end = xml.index("<sheetData>") + len("<sheetData>"), xml.index("</sheetData>")
        xml = xml[:start] + "".join(r for _, r in merged) + xml[end:]
    return xml


def _with_value(existing: re.Match[str] | None, coord: str, value: str) -> str:
    """An array's value cell at ``coord`` (``value``: its type attribute and ``<v>``): in
    place of the cell openpyxl wrote there for its style alone, keeping the style, so a row
    holds each cell once (Excel repairs a file whose cells repeat or go out of order)."""
    style = ""
    if existing is not None:
        if re.search(r"<(?:v|f|is)\b", existing.group(0)):
            raise ValueError(f"{coord} holds content inside an array's range")
        found = re.search(r'\ss="([0-9]+)"', existing.group(0))
        style = f' s="{found.group(1)}"' if found else ""
    return f'<c r="{coord}"{style}{value}'


def _ordered_fonts(xml: str) -> str:
    """Each font's properties in the order of the Open XML SDK's schema (openpyxl writes its
    default font's name before its size, which the SDK's validator reports)."""

    def order(m: re.Match[str]) -> str:
        children = _FONT_CHILD.findall(m.group(1))
        if "".join(whole for whole, _ in children) != m.group(1).strip():
            return m.group(0)  # not a run of empty elements: leave it as it is
        children.sort(key=lambda c: _FONT_ORDER.index(c[1]) if c[1] in _FONT_ORDER else 99)
        return "<font>" + "".join(whole for whole, _ in children) + "</font>"

    return _FONT.sub(order, xml)


def _with_values(data: bytes, wb: CachedWorkbook) -> bytes:
    """The saved package ``data`` with the recorded values written into its worksheets, every
    part in one form whichever serialiser openpyxl used (:mod:`.canonical_xml`)."""
    parts = {part: title for title, part in _sheet_parts(data, wb).items()}
    out = io.BytesIO()
    with (
        zipfile.ZipFile(io.BytesIO(data)) as src,
        zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst,
    ):
        for info in src.infolist():
            content = src.read(info.filename)
            title = parts.get(info.filename)
            if info.filename == "xl/styles.xml":
                content = _ordered_fonts(content.decode("utf-8")).encode("utf-8")
            if title is not None:
                arrays, cells = wb.cached_arrays.get(title, {}), wb.cached.get(title, {})
                if not saved_whole(arrays):
                    arrays, cells = {}, {k: v for k, v in cells.items() if k not in arrays}
                xml = _fill_formulas(content.decode("utf-8"), cells)
                xml = _fill_arrays(xml, arrays)
                content = xml.encode("utf-8")
            content = part(info.filename, content)
            if title is not None:  # in the one form, where an empty cell is "<c …/>"
                content = _EMPTY_TYPED.sub(rb"\1/>", content)
            dst.writestr(entry(info.filename), content)
    return out.getvalue()
