"""Where a chart stands and how large, in the generator's workbook and in a file: each
sheet's chart frames in order, their anchors and the chart parts they hold.

The generator anchors a chart at one cell with its size (a one-cell anchor); LibreOffice
writes a two-cell anchor with the size beside it, Excel a two-cell anchor whose size is
where its far cell ends: then the size is the columns' widths and the rows' heights it
spans. A chart moved over the results or shrunk to a dot is a difference of the anchor.
"""

from __future__ import annotations

import posixpath
import zipfile
from dataclasses import dataclass
from typing import Any

from ...boundary.open_workbook import sheet_parts
from ...workbook.address import cell as cell_at
from ..findings import Finding
from .chart_shape import EMU_PER_CM, A, C, ChartShape, chart_shape, read_chart_part
from .chart_shape import differences as chart_differences

__all__ = [
    "Anchor",
    "anchors_of_part",
    "audit_chart_places",
    "cells_extent",
    "file_charts",
    "generator_charts",
]

_XDR = "{http://schemas.openxmlformats.org/drawingml/2006/spreadsheetDrawing}"
_REL = "{http://schemas.openxmlformats.org/officeDocument/2006/relationships}id"
#: a chart's size as a file states it: LibreOffice keeps it in 1/100 mm
SIZE_RTOL = 0.02
#: a size a two-cell anchor's far cell makes (Excel gives no other): the columns' widths are
#: in the default font's digits, which each program measures its own way (LibreOffice's
#: far cells make its charts 22 to 26 % wider than Excel's rule)
CELLS_SIZE_RTOL = 0.35
#: the columns and rows an anchor may stand at (Excel's sheet), and how many columns and
#: rows away from the generator's it is elsewhere, whatever the columns' widths
MAX_CELLS, FAR = (16_384, 1_048_576), (50, 500)


@dataclass(frozen=True)
class Anchor:
    """Where a chart stands: its top-left cell (column and row from 0) and its size (EMU;
    None where the file gives it only as a two-cell anchor's far cell)."""

    col: int
    row: int
    col_offset: int
    row_offset: int
    size: tuple[int, int] | None
    to: tuple[int, int, int, int] | None  # a two-cell anchor's far cell and offsets


def _int(element: Any, tag: str) -> int:
    try:
        return int(element.findtext(f"{_XDR}{tag}") or 0)
    except ValueError:
        return -1


def anchors_of_part(root: Any) -> list[tuple[Anchor, str | None]]:
    """Each frame of a drawing part (its root, ``wsDr``) in order: its anchor and the
    relationship id of the chart it holds (None for what holds no chart)."""
    found = []
    for anchor in root:
        kind = anchor.tag.rpartition("}")[2]
        if kind not in ("oneCellAnchor", "twoCellAnchor", "absoluteAnchor"):
            continue
        start = anchor.find(f"{_XDR}from")
        if start is None:  # an absolute anchor: a position no cell holds
            start_cell = (-1, -1, 0, 0)
        else:
            start_cell = tuple(_int(start, t) for t in ("col", "row", "colOff", "rowOff"))
        size = None
        ext = anchor.find(f"{_XDR}ext")
        frame_ext = anchor.find(f"{_XDR}graphicFrame/{_XDR}xfrm/{A}ext")
        for holder in (ext, frame_ext):
            if holder is not None and (holder.get("cx"), holder.get("cy")) != ("0", "0"):
                try:
                    size = (int(holder.get("cx") or 0), int(holder.get("cy") or 0))
                except ValueError:
                    size = (-1, -1)
                break
        end = anchor.find(f"{_XDR}to")
        to = (
            None if end is None else tuple(_int(end, t) for t in ("col", "colOff", "row", "rowOff"))
        )
        chart = anchor.find(f".//{C}chart")
        rid = chart.get(_REL) if chart is not None else None
        found.append((Anchor(*start_cell, size, to), rid))  # type: ignore[arg-type]
    return found


def _rels(package: zipfile.ZipFile, part: str) -> dict[str, str]:
    """A part's relationships: id → the target part's name."""
    from defusedxml.ElementTree import fromstring

    folder, _, name = part.rpartition("/")
    rels = f"{folder}/_rels/{name}.rels"
    if rels not in package.namelist():
        return {}
    found = {}
    for rel in fromstring(package.read(rels)):
        target = rel.get("Target") or ""
        within = target[1:] if target.startswith("/") else posixpath.join(folder, target)
        found[rel.get("Id") or ""] = posixpath.normpath(within)
    return found


def file_charts(
    package: zipfile.ZipFile, sheets: dict[str, str]
) -> dict[str, list[tuple[Anchor, str | None]]]:
    """Each sheet's chart frames (``sheets``: name → part), in the drawing's order: the
    anchor and the chart part it holds (None for a frame that holds none)."""
    from defusedxml.ElementTree import fromstring

    names = set(package.namelist())
    found: dict[str, list[tuple[Anchor, str | None]]] = {}
    for sheet, part in sheets.items():
        for target in _rels(package, part).values():
            if not (target.startswith("xl/drawings/") and target in names):
                continue
            charts = _rels(package, target)
            root = fromstring(package.read(target))
            found.setdefault(sheet, []).extend(
                (anchor, charts.get(rid or "")) for anchor, rid in anchors_of_part(root)
            )
    return found


def generator_charts(generator: Any) -> dict[str, list[tuple[Anchor, ChartShape]]]:
    """Each sheet's charts as the generator writes them: a one-cell anchor at the cell it
    names, of the chart's size, and the chart's canonical form."""
    from xml.etree.ElementTree import fromstring, tostring

    from openpyxl.utils.cell import coordinate_to_tuple

    found = {}
    for ws in generator.worksheets:
        for chart in ws._charts:
            row, col = coordinate_to_tuple(str(chart.anchor).upper())
            size = (round(chart.width * EMU_PER_CM), round(chart.height * EMU_PER_CM))
            anchor = Anchor(col - 1, row - 1, 0, 0, size, None)
            # as written: its root's default namespace is an attribute until serialised
            root = fromstring(tostring(chart._write()))
            found.setdefault(ws.title, []).append((anchor, chart_shape(root)))
    return found


#: Excel's column width in characters → pixels (ECMA-376 18.3.1.13, Calibri 11: a digit is 7
#: pixels wide, the padding inside the width), and a pixel in EMU; a row's height in points
_DIGIT_PX, EMU_PER_PX, EMU_PER_PT = 7, 9525, 12700
#: a sheet's default column width (characters) and row height (points)
DEFAULT_WIDTH, DEFAULT_HEIGHT = 8.43, 15.0


def _column_emu(ws: Any, col: int) -> int:
    """Column ``col``'s width (from 0) in EMU, as Excel draws it."""
    from openpyxl.utils import get_column_letter

    dimension = ws.column_dimensions.get(get_column_letter(col + 1))
    width = getattr(dimension, "width", None) or DEFAULT_WIDTH
    if dimension is not None and dimension.hidden:
        return 0
    return int((256 * width + 128 // _DIGIT_PX) / 256 * _DIGIT_PX) * EMU_PER_PX


def _row_emu(ws: Any, row: int) -> int:
    dimension = ws.row_dimensions.get(row + 1)
    if dimension is not None and dimension.hidden:
        return 0
    height = getattr(dimension, "height", None) or ws.sheet_format.defaultRowHeight
    return round((height or DEFAULT_HEIGHT) * EMU_PER_PT)


def cells_extent(ws: Any, anchor: Anchor) -> tuple[int, int] | None:
    """A two-cell anchor's size (EMU) from its cells and the sheet's column widths and row
    heights, as Excel measures them; None for an anchor with no far cell."""
    if anchor.to is None or ws is None or min(anchor.col, anchor.row, *anchor.to) < 0:
        return None
    to_col, to_col_offset, to_row, to_row_offset = anchor.to
    if to_col - anchor.col > 1_000 or to_row - anchor.row > 10_000:
        return (10**12, 10**12)  # a chart the size of a sheet: never the generator's
    width = sum(_column_emu(ws, c) for c in range(anchor.col, to_col))
    height = sum(_row_emu(ws, r) for r in range(anchor.row, to_row))
    return (
        width + to_col_offset - anchor.col_offset,
        height + to_row_offset - anchor.row_offset,
    )


def _position(ws: Any, anchor: Anchor) -> tuple[int, int]:
    """Where an anchor's top-left corner is on the sheet (EMU from its top-left corner), the
    columns' widths and rows' heights as Excel measures them."""
    col, row = min(anchor.col, MAX_CELLS[0]), min(anchor.row, MAX_CELLS[1])
    x = sum(_column_emu(ws, c) for c in range(col)) + anchor.col_offset
    y = sum(_row_emu(ws, r) for r in range(row)) + anchor.row_offset
    return x, y


def _place_differences(want: Anchor, got: Anchor, ws: Any) -> list[tuple[str, Any, Any]]:
    found = []
    start = (want.col, want.row, want.col_offset, want.row_offset)
    far = abs(got.col - want.col) > FAR[0] or abs(got.row - want.row) > FAR[1]
    if far or min(got.col, got.row) < 0 or ws is None:
        return [("its top-left cell", start, (got.col, got.row, got.col_offset, got.row_offset))]
    # each program measures a column in its own font's digits (Gnumeric anchors the chart at
    # G45 as F44 with offsets of its F's width and row 44's height): the corner within the
    # generator's first cell of its place
    (x, y), (their_x, their_y) = _position(ws, want), _position(ws, got)
    if abs(x - their_x) >= _column_emu(ws, want.col) or abs(y - their_y) >= _row_emu(ws, want.row):
        found.append(
            ("its top-left cell", start, (got.col, got.row, got.col_offset, got.row_offset))
        )
    assert want.size is not None
    # the size a file states, and the one its far cell makes: a reader may take either
    sizes = [(got.size, SIZE_RTOL), (cells_extent(ws, got), CELLS_SIZE_RTOL)]
    if not any(size is not None for size, _ in sizes):
        return [*found, ("its size (EMU)", want.size, None)]
    for size, tolerance in sizes:
        if size is not None and any(
            abs(a - b) > tolerance * a for a, b in zip(want.size, size, strict=True)
        ):
            found.append(("its size (EMU)", want.size, size))
    return found


def audit_chart_places(package: zipfile.ZipFile, found: Any, generator: Any) -> list[Finding]:
    """Each chart of the generator's in its place on its sheet, of its size, drawn as the
    generator draws it (:func:`.chart_shape.differences`), and no chart besides; a file with
    no chart at all is not a finding (Gnumeric drops every chart on an honest save)."""

    frames = file_charts(package, sheet_parts(package))
    if not any(frames.values()):
        return []
    findings = []
    expected = generator_charts(generator)
    for sheet in sorted(set(frames) | set(expected)):
        want, got = expected.get(sheet, []), frames.get(sheet, [])
        ws = found[sheet] if sheet in found.sheetnames else None
        for k in range(max(len(want), len(got))):
            anchor = want[k][0] if k < len(want) else got[k][0]
            cell = cell_at(max(anchor.col, 0) + 1, max(anchor.row, 0) + 1)
            what = f"chart {k + 1} of the sheet"
            if k >= len(got):
                findings.append(Finding("presentation", sheet, cell, what, "a chart", None))
                continue
            if k >= len(want):
                findings.append(Finding("presentation", sheet, cell, what, None, "a chart"))
                continue
            (place, shape), (their_place, part) = want[k], got[k]
            if part is None or part not in package.namelist():
                findings.append(Finding("presentation", sheet, cell, what, "a chart", part))
                continue
            differences = _place_differences(place, their_place, ws)
            differences += chart_differences(shape, read_chart_part(package, part))
            findings += [
                Finding("presentation", sheet, cell, f"{what}: {name}", a, b)
                for name, a, b in differences
            ]
    return findings
