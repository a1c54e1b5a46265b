"""The Uncertainty sheet: the paper's error routine in pure formulas.

One row per input. To the right of the contribution table each row holds a complete copy of the
model: its inputs are the named input cells except the row's own input, which is stepped by
delta·value (or delta at zero), and each output is read from the same row. The copies are the
formula table's formulas with names retargeted, so they are the workbook's own encoding, not
Python's.
The row's TPCOST gives the partial, the partial times sigma its term, and the term over the sum
of terms the input's share; sigma of TPCOST is the root of the sum. A native bar chart shows the
shares, largest first, from a sorted copy of the table.
"""

from __future__ import annotations

from openpyxl.chart import BarChart, Reference
from openpyxl.formula import Tokenizer
from openpyxl.formula.tokenizer import Token
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import INPUTS, OUTPUTS
from ..core.uncertainty import DEFAULT_DELTA, step_for
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import live
from .formula_table import FORMULAS
from .sheets import define
from .style import (
    HEADER_FONT,
    SHARE,
    editable,
    header,
    protect,
    text_categories,
    title,
    validate,
    widths,
)

__all__ = ["retarget", "uncertainty_sheet"]


def retarget(formula: str, cells: dict[str, str]) -> str:
    """``formula`` with every defined name in ``cells`` replaced by its cell reference."""
    tokens = Tokenizer("=" + formula).items
    for token in tokens:
        if token.type == Token.OPERAND and token.subtype == Token.RANGE and token.value in cells:
            token.value = cells[token.value]
    return "=" + "".join(token.value for token in tokens)


def uncertainty_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    first, last = L.UNC_FIRST_ROW, L.UNC_LAST_ROW
    budget, stepped = est.budget, est.stepped_outputs()
    ranks = {c.symbol: k + 1 for k, c in enumerate(budget.ranked())}
    title(ws, "Uncertainty: the paper's error routine, in formulas")
    ws["A2"] = "delta (relative step)"
    ws["B2"] = DEFAULT_DELTA
    editable(ws["B2"])
    validate(ws, "B2", 0, 0.5, "delta")
    define(wb, L.DELTA_NAME, L.UNCERTAINTY, "B2")
    ws["C2"] = "each input is stepped by delta·value (by delta itself where the value is 0)"
    ws["A3"] = "sigma of TPCOST"
    live(ws, "B3", f"=SQRT(SUM(H{first}:H{last}))", budget.sigma)
    ws["B3"].number_format = '"$"#,##0'
    ws["B3"].font = HEADER_FONT
    define(wb, L.SIGMA_NAME, L.UNCERTAINTY, "B3")
    header(ws, first - 1, L.UNC_COLUMNS)

    terms = f"$H${first}:$H${last}"
    shares = f"${L.SHARE_COL}${first}:${L.SHARE_COL}${last}"
    tpcost_col = L.REEVAL_COLUMNS["TPCOST"]
    for i, (spec, c) in enumerate(zip(INPUTS, budget.contributions, strict=True)):
        row = L.unc_row(i)
        name = spec.excel_name
        ws[f"A{row}"] = spec.symbol
        value = est.scenario.inputs[spec.symbol].value
        live(ws, f"B{row}", f"={name}", value)
        live(ws, f"C{row}", f"={L.sigma_name(name)}", c.sigma)
        step = step_for(value, budget.delta)
        live(ws, f"D{row}", f"=IF(B{row}=0,{L.DELTA_NAME},{L.DELTA_NAME}*B{row})", step)
        live(ws, f"E{row}", f"={tpcost_col}{row}", stepped[spec.symbol]["TPCOST"])
        live(ws, f"F{row}", f"=(E{row}-TPCOST)/D{row}", c.partial)
        live(ws, f"G{row}", f"=F{row}*C{row}", c.partial * c.sigma)
        live(ws, f"H{row}", f"=G{row}^2", c.term)
        live(ws, f"I{row}", f"=IF(SUM({terms})=0,0,100*H{row}/SUM({terms}))", c.share)
        ws[f"I{row}"].number_format = SHARE
        # a unique rank: larger shares first, ties in input order
        live(
            ws,
            f"J{row}",
            f"=SUMPRODUCT(({shares}>I{row})*1)+SUMPRODUCT((${L.SHARE_COL}${first}:I{row}=I{row})*1)",
            ranks[spec.symbol],
        )
        _reevaluation(ws, row, name, stepped[spec.symbol])

    # the sorted table behind the chart
    rank, symbol, share = L.SORTED_COLS
    ws[f"{rank}{first - 1}"] = "rank"
    ws[f"{symbol}{first - 1}"] = "input"
    ws[f"{share}{first - 1}"] = "share %"
    for col in L.SORTED_COLS:
        ws[f"{col}{first - 1}"].font = HEADER_FONT
    rank_range = f"${L.RANK_COL}${first}:${L.RANK_COL}${last}"
    for k, c in enumerate(budget.ranked()):
        row = first + k
        ws[f"{rank}{row}"] = k + 1
        pick = f"MATCH({rank}{row},{rank_range},0)"
        live(ws, f"{symbol}{row}", f"=INDEX($A${first}:$A${last},{pick})", c.symbol)
        live(ws, f"{share}{row}", f"=INDEX({shares},{pick})", c.share)
        ws[f"{share}{row}"].number_format = SHARE
    _chart(ws, first, last)

    header(ws, first - 1, list(L.REEVAL_COLUMNS), first_col=L.REEVAL_FIRST_COL)
    ws.cell(
        row=first - 2,
        column=L.REEVAL_FIRST_COL,
        value="the whole model re-evaluated, one row per stepped input →",
    ).font = HEADER_FONT
    widths(ws, A=22, B=14, C=12, D=12, E=14, F=18, G=16, H=18, I=9, J=6, L=6, M=8, N=9)
    ws.freeze_panes = f"B{first}"
    protect(ws)


def _reevaluation(ws: Worksheet, row: int, stepped: str, outputs: dict[str, float]) -> None:
    """Row ``row``'s copy of the model: outputs from the same row, ``stepped`` moved by its step
    (``outputs``: the reference's outputs there).

    The other inputs are read through their names, as on the Model sheet.
    """
    cells: dict[str, str] = {name: f"{col}{row}" for name, col in L.REEVAL_COLUMNS.items()}
    cells[stepped] = f"({stepped}+$D{row})"
    for spec in OUTPUTS:
        coord = f"{L.REEVAL_COLUMNS[spec.excel_name]}{row}"
        live(ws, coord, retarget(FORMULAS[spec.symbol], cells), outputs[spec.symbol])


def _chart(ws: Worksheet, first: int, last: int) -> None:
    chart = BarChart()
    chart.type = "bar"
    chart.title = "Share of the variance of TPCOST, largest first"
    chart.y_axis.title = "% of variance"
    chart.legend = None
    _, symbol, share = L.SORTED_COLS
    col_of = {letter: i + 1 for i, letter in enumerate("ABCDEFGHIJKLMNOPQRSTUVWXYZ")}
    data = Reference(ws, min_col=col_of[share], min_row=first, max_row=last)
    chart.add_data(data, titles_from_data=False)
    text_categories(chart, ws, symbol, first, last)
    chart.x_axis.scaling.orientation = "maxMin"  # first (largest) at the top
    chart.x_axis.delete = False
    chart.y_axis.delete = False
    chart.height = 20
    chart.width = 14
    ws.add_chart(chart, f"P{first}")
