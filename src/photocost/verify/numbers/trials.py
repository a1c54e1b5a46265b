"""The Trials sheet's saved values, trial by trial, against the generator's on the same seed."""

from __future__ import annotations

from typing import Any

from openpyxl.utils.cell import range_boundaries
from openpyxl.workbook.workbook import Workbook

from ...boundary.recalc import Ref
from ...workbook import layout as L
from ...workbook.address import Column, cell
from ...workbook.cached_values import array_rows
from ..findings import Report
from .saved_values import check_everywhere, plainly_agrees

__all__ = ["check_trials"]


def check_trials(
    report: Report, found: Workbook, generator: Workbook, cached: dict[Ref, Any]
) -> None:
    """The Trials sheet's saved values, trial by trial, against the generator's on the same
    seed: every number within its own tolerance (:func:`.saved_values.check_everywhere`).
    The generator saves none (a preview need not show 108,000 draws); a program that
    recalculated the file saves them all, and each is compared (an array's first cell by its
    saved value, in ``cached``)."""
    arrays = getattr(generator, "cached_arrays", {}).get(L.TRIALS, {})
    saved, want = {}, {}
    # each array's rows by its first cell; the file's cells read where it holds any (a file
    # the generator saved holds the arrays' first cells only: 100,000 trials are not walked)
    spans = {}
    for ref, values in arrays.values():
        first_col, first_row, last_col, last_row = range_boundaries(ref)
        for col in range(first_col, last_col + 1):
            spans[col] = (first_row, first_col, last_row, values)
        first = (L.TRIALS, cell(first_col, first_row))
        held = cached.get(first)
        if held is not None and len(values) and not plainly_agrees(held, _first(values)):
            saved[first], want[first] = held, _first(values)
    columns: dict[int, Column] = {}
    listed: dict[int, list] = {}
    for (row, col), found_cell in found[L.TRIALS]._cells.items():
        span = spans.get(col)
        if span is None or found_cell.value is None:
            continue  # outside the arrays, or empty
        first_row, first_col, last_row, values = span
        if not first_row <= row <= last_row or (row, col) == (first_row, first_col):
            continue  # outside its array, or its first cell (its saved value: above)
        i, j = row - first_row, col - first_col
        if id(values) not in listed:  # the array's values as rows, once, where the file has any
            listed[id(values)] = array_rows(values)
        rows = listed[id(values)]
        value = rows[i][j] if i < len(rows) and j < len(rows[i]) else None
        if value is None or plainly_agrees(found_cell.value, value):
            continue  # beyond the generator's values (the audit's), or it agrees
        column = columns.get(col) or columns.setdefault(col, Column(col))
        saved[(L.TRIALS, column(row))], want[(L.TRIALS, column(row))] = found_cell.value, value
    if saved:
        check_everywhere(report, saved, want)


def _first(values: Any) -> Any:
    """An array's first value (a column of values, a numpy array or rows), as a Python value:
    read in place, 100,000 trials are not copied for it."""
    value = values[0]
    if isinstance(value, (list, tuple)) or getattr(value, "ndim", 0):
        value = value[0]
    return value.item() if hasattr(value, "item") else value
