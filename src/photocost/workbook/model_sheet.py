"""The Model sheet: one row per equation, each a live formula over the defined names."""

from __future__ import annotations

from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import GPS_CHANGED, GPS_EQUATIONS, GPS_OUTPUTS, OUTPUTS
from ..core.control import AIRBORNE, CONVENTIONAL
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import live
from .cells import define, given_inputs_only
from .formula_table import FORMULAS, gps_rows, model_formulas
from .style import (
    currency_of,
    header,
    number_format,
    printed,
    protect,
    shown_unit,
    title,
    widths,
    wrapped,
)

__all__ = ["model_sheet"]


def model_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """One row per equation, each a live formula over the defined names."""
    method = est.scenario.control.method
    title(
        ws,
        "Model: Crossfield (1985), equations 1-28"
        + ("" if method == CONVENTIONAL else f", and the control by {method} ({GPS_EQUATIONS})"),
        "Each value is a live formula over the inputs' names, as the paper writes it; the [4] "
        "rows lay the area out as the block's rectangle when the Inputs sheet gives its length "
        "and width (the paper's square without).",
    )
    wrapped(ws, L.SUBTITLE_CELL, "F", 30)
    columns = L.MODEL_COLUMNS
    header(ws, L.MODEL_FIRST_ROW - 1, columns.labels, numbers_from=len(columns) - 1)
    formulas = model_formulas(method)
    rows = [(spec, formulas[spec.symbol]) for spec in OUTPUTS]
    if method != CONVENTIONAL:  # what a method by GPS adds, below the paper's total
        added = gps_rows(method == AIRBORNE)
        rows += [(spec, added[spec.symbol]) for spec in GPS_OUTPUTS]
    for i, (spec, formula) in enumerate(rows):
        row = L.output_row(i)
        equation, meaning = spec.equation, spec.meaning
        if spec.symbol in GPS_CHANGED and formula != FORMULAS[spec.symbol]:
            equation, meaning = GPS_CHANGED[spec.symbol]
        ws[columns.equation(row)] = f"[{equation}]" if equation else None
        ws[columns.symbol(row)] = spec.symbol
        ws[columns.name(row)] = spec.excel_name
        ws[columns.meaning(row)] = meaning
        ws[columns.unit(row)] = shown_unit(spec.unit, currency_of(ws))
        if spec.symbol == "TPCOST":  # the total, and all that reads it, only with every input
            formula = given_inputs_only(formula)
        cell = live(ws, columns.value(row), "=" + formula, est.outputs[spec.symbol])
        cell.number_format = number_format(spec.unit, est.outputs[spec.symbol], currency_of(ws))
        define(wb, spec.excel_name, L.MODEL, columns.value(row))
    widths(ws, columns)
    ws.freeze_panes = columns.equation(L.MODEL_FIRST_ROW)
    header_row = f"{L.MODEL_FIRST_ROW - 1}:{L.MODEL_FIRST_ROW - 1}"
    printed(ws, columns.value(L.MODEL_FIRST_ROW + len(rows) - 1), title_rows=header_row)
    protect(ws)
