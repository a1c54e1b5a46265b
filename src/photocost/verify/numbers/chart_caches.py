"""Each point a chart cached is its cell's saved value.

A chart part holds, beside each series' reference, a cache of the values it drew when it was
saved (``numCache``, ``strCache``): what a reader that does not calculate (a preview, Protected
View) draws. The cells' own saved values are compared with a recomputation
(:mod:`.saved_values`); a point of a cache is compared here with its cell's saved value, so a
chart forged to draw other numbers than its cells is a ``stale-values`` finding like a forged
cell. The generator writes no caches; Excel and LibreOffice write their own on a save. A
category's label of a number is cached as the number formatted (``$100,000``): labels are
compared where the cell holds text, numbers where the series draws numbers.
"""

from __future__ import annotations

import math
from typing import Any

from openpyxl.utils.cell import range_boundaries

from ...boundary.recalc import Ref
from ...workbook.address import cell as cell_at
from ..findings import Finding, Report
from ..structure.chart_audit import ChartPart
from .saved_values import STALE_RTOL, _is_number, as_serial

__all__ = ["MAX_POINTS", "cached_refs", "check_chart_caches"]

#: the cells whose cached points are compared, all charts together (the generator's series
#: span a few hundred; a series over others is the series audit's finding, and a file of many
#: charts over large ranges must not make verify read sheets it otherwise skips)
MAX_POINTS = 10_000


def _cells(formula: str) -> tuple[str, list[str]] | None:
    """A series' reference as its sheet and its cells in the order of its points; None for
    what is no range of cells (a title's literal text) or a range too large to compare."""
    sheet, bang, area = formula.rpartition("!")
    if not bang:
        return None
    try:
        first_col, first_row, last_col, last_row = range_boundaries(area.replace("$", ""))
    except (TypeError, ValueError):
        return None
    if None in (first_col, first_row, last_col, last_row):
        return None  # a whole row or column
    if (last_col - first_col + 1) * (last_row - first_row + 1) > MAX_POINTS:
        return None  # before a range's cells are listed
    sheet = sheet.strip()
    if sheet.startswith("'") and sheet.endswith("'"):
        sheet = sheet[1:-1].replace("''", "'")
    cells = [
        cell_at(col, row)
        for row in range(first_row, last_row + 1)
        for col in range(first_col, last_col + 1)
    ]
    return sheet, cells


def _cached(charts: list[ChartPart]):
    """(chart, series, sheet, cells) for each series with a cache over a range of cells, up to
    :data:`MAX_POINTS` cells in all."""
    budget = MAX_POINTS
    for chart in charts:
        for series in chart.series:
            where = _cells(series.formula) if series.points else None
            if where is None:
                continue
            budget -= len(where[1])
            if budget < 0:
                return
            yield chart, series, *where


def cached_refs(charts: list[ChartPart]) -> set[Ref]:
    """The cells whose saved values the charts' caches are compared with."""
    return {(sheet, cell) for _, _, sheet, cells in _cached(charts) for cell in cells}


def _number(text: str) -> float | None:
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def check_chart_caches(report: Report, charts: list[ChartPart], saved: dict[Ref, Any]) -> None:
    """Each cached point is its cell's saved value (``saved``: (sheet, cell) → the value the
    file saves there, None for none): a number within :data:`STALE_RTOL` of the series' largest,
    a text exactly; a point beyond its range, or where the cell saves nothing, is a finding."""
    before = len(report.findings)
    for chart, series, sheet, cells in _cached(charts):
        values = [as_serial(saved.get((sheet, cell))) for cell in cells]
        scale = max((abs(v) for v in values if _is_number(v)), default=0.0)
        for index, text in series.points:
            cell = cells[index] if index < len(cells) else None
            value = values[index] if cell is not None else None
            if series.numeric:
                drawn = _number(text)
                if _is_number(value) and drawn is not None:
                    if abs(drawn - value) <= STALE_RTOL * max(abs(value), scale):
                        continue
                elif value is None and drawn is None:
                    continue
            elif isinstance(value, str) and value == text:
                continue
            elif _is_number(value) or (value is None and text == ""):
                continue  # a number's label, formatted: not compared
            what = f"a point cached in {chart.name}, saved in the file"
            shown = cell if cell is not None else f"{cells[-1]} (point {index + 1} of {len(cells)})"
            report.findings.append(Finding("stale-values", sheet, shown, what, value, text))
    if len(report.findings) > before:
        report.notes.append(
            f"{len(report.findings) - before} points the charts cached disagree with their cells' "
            "saved values (what a reader that does not calculate draws)"
        )
