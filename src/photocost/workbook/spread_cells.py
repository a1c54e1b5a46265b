"""The Inputs sheet's distribution columns, parameter columns and groups table.

Per input (right of "as entered"): its distribution's name, its own numbers (min, max, P10,
P90; editable where the distribution uses them, validated as the input is), the group it
moves with; beyond the printed columns, the parameters the draws compute from them
(:mod:`.spread_formulas`). Below the block's rows, the groups that move together: each
group's rank correlation is an editable cell, and the normal scores' correlation the draws
use is computed from it. A normal input's row is the paper's: its distribution cells empty.
"""

from __future__ import annotations

from openpyxl.cell.cell import Cell
from openpyxl.styles import Alignment, Font
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import InputSpec
from ..core.distributions import PARAMETERS, REQUIRED
from ..core.metalog import METALOG_NODES, METALOG_P, METALOG_STEPS, METALOG_WEIGHTS
from ..project.estimate import Estimate
from ..project.scenario import InputValue
from . import layout as L
from .cached_values import live, live_array
from .priced import priced_entries
from .spread_formulas import TWINS, InputCells, parameter_cells, sigma_formula
from .style import HEADER_FONT, editable, header, input_format, magnitude_format, text, widths

__all__ = ["correlation_table", "spread_columns"]

COMPUTED_FONT = Font(italic=True, color="595959")


def _number_validation(spec: InputSpec, label: str, optional: bool) -> DataValidation:
    """A distribution's number lies in the input's range (a bound may sit on an open one)."""
    top = spec.upper if spec.upper is not None else 1e12
    dv = DataValidation(
        type="decimal", operator="between", formula1=f"{spec.lower:g}", formula2=f"{top:g}"
    )
    dv.error = f"{spec.symbol}'s {label} is in the input's unit and range ({spec.rule})" + (
        "; empty: the input's own bound." if optional else "."
    )
    dv.errorTitle = f"{spec.symbol}: {label} outside its range"
    dv.showErrorMessage = True
    dv.allow_blank = optional
    return dv


def spread_columns(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """Every input's distribution cells, parameters, and a stated distribution's sigma."""
    scenario = est.scenario
    header(ws, L.INPUT_FIRST_ROW - 1, L.SPREAD_COLUMNS.labels, first_col=L.SPREAD_FIRST_COL.index)
    groups = {s: g.name for g in scenario.correlation for s in g.inputs}
    nodes = False
    for spec, entry in priced_entries(est):
        row = L.input_row_of(spec.symbol)
        spread, cells = entry.spread, InputCells(row)
        ws[L.SPREAD_COLUMNS["distribution"](row)] = spread.kind
        text(ws[L.SPREAD_COLUMNS["moves with"](row)], groups.get(spec.symbol))
        for key in PARAMETERS[spread.kind]:  # its editable cells
            label = L.SPREAD_LABELS[key]
            cell = ws[L.SPREAD_COLUMNS[label](row)]
            cell.value = getattr(spread, key)
            cell.number_format = input_format(spec.unit, entry.value, "$")
            editable(cell)
            optional = key not in REQUIRED[spread.kind]
            dv = _number_validation(spec, label, optional)
            dv.add(cell.coordinate)
            ws.add_data_validation(dv)
        for label, (formula, value) in parameter_cells(
            spec, cells, entry.value, entry.sigma, spread
        ).items():
            cell = _formula(ws, L.PARAMETER_COLUMNS[label](row), formula, value)
            cell.font = COMPUTED_FONT
        _stated_sigma(ws, cells, entry)
        nodes |= TWINS[spread.kind].uses_nodes
    if nodes:
        _nodes(ws)
    header(
        ws,
        L.INPUT_FIRST_ROW - 1,
        list(L.PARAMETER_COLUMNS),
        first_col=ws[f"{L.PARAMETER_COLUMNS['parameter 1']}1"].column,
    )
    ws[L.PARAMETER_COLUMNS["parameter 1"](L.INPUT_FIRST_ROW - 2)] = (
        "computed from each distribution's numbers, for the draws (not printed) →"
    )
    widths(ws, L.SPREAD_COLUMNS, L.PARAMETER_COLUMNS)


def _stated_sigma(ws: Worksheet, cells: InputCells, entry: InputValue) -> None:
    """A triangular, PERT or quantile-given input's sigma: its own sd, computed (locked)."""
    formula = sigma_formula(cells, entry.spread)
    if formula is None:
        return
    sigma = ws[L.SIGMA_COL(cells.row)]
    sigma = _formula(ws, sigma.coordinate, formula, entry.sigma)
    sigma.number_format, sigma.font = magnitude_format(entry.sigma), COMPUTED_FONT


def _formula(ws: Worksheet, coord: str, formula: str, value: float | str) -> Cell:
    """A live formula; one summing over the metalog's nodes as a one-cell array formula
    (Gnumeric evaluates a function of a range element by element only in an array)."""
    if "SUMPRODUCT(" in formula:
        return live_array(ws, f"{coord}:{coord}", formula, [value])
    return live(ws, coord, formula, value)


def _nodes(ws: Worksheet) -> None:
    """The metalog's quadrature: each step t (a constant), its node s and p, and its weight
    (formulas, as :func:`~photocost.core.metalog.metalog_nodes` computes them)."""
    step_col, logit_col, p_col, weight_col = L.NODE_COLUMNS.letters
    header(ws, L.INPUT_FIRST_ROW - 1, L.NODE_COLUMNS.labels, first_col=step_col.index)
    ws[step_col(L.INPUT_FIRST_ROW - 2)] = "the metalog's quadrature (its sd) →"
    rows = zip(METALOG_STEPS, METALOG_NODES, METALOG_P, METALOG_WEIGHTS, strict=True)
    for k, (t, s, p, weight) in enumerate(rows):
        row = L.INPUT_FIRST_ROW + k
        ws[step_col(row)] = float(t)
        t_ref, s_ref = step_col(row), logit_col(row)
        live(ws, s_ref, f"=8*SINH({t_ref})", float(s))
        live(ws, p_col(row), f"=1/(1+EXP(-{s_ref}))", float(p))
        live(
            ws,
            weight_col(row),
            f"=EXP(-ABS({s_ref}))/(1+EXP(-ABS({s_ref})))^2*8*COSH({t_ref})*0.05",
            float(weight),
        )


def correlation_table(ws: Worksheet, est: Estimate) -> None:
    """The groups that move together, below the block: name, inputs, rank correlation
    (editable, 0 to 1) and the normal scores' correlation 2·sin(π·r/6) the draws use."""
    groups = est.scenario.correlation
    heading = L.CORRELATION_HEADING_ROW
    columns = L.CORRELATION_COLUMNS
    labels = {
        columns.group: columns.group.label,
        columns.inputs: f"{columns.inputs.label} (the rank correlation of any two of a group's, "
        "from 0 to 1, is editable)"
        if groups
        else f"{columns.inputs.label}: none, every input is drawn independently, as in the paper",
        columns.rank: columns.rank.label if groups else None,
        columns.normal: columns.normal.label if groups else None,
    }
    for column, label in labels.items():
        if label is not None:
            cell = ws[column(heading)]
            cell.value, cell.font = label, HEADER_FONT
            cell.alignment = Alignment(wrap_text=True, vertical="bottom")
    ws.row_dimensions[heading].height = 30
    for number, group in enumerate(groups, start=1):
        row = L.correlation_row(number)
        text(ws[L.CORRELATION_COLUMNS.group(row)], group.name)
        text(ws[L.CORRELATION_COLUMNS.inputs(row)], ", ".join(group.inputs))
        rank = ws[L.CORRELATION_RANK_COL(row)]
        rank.value = group.rank
        rank.number_format = "0.00"
        editable(rank)
        dv = DataValidation(type="decimal", operator="between", formula1="0", formula2="1")
        dv.error = f'The rank correlation of "{group.name}" is from 0 (independent) to 1.'
        dv.errorTitle = "rank correlation from 0 to 1"
        dv.showErrorMessage = True
        dv.add(rank.coordinate)
        ws.add_data_validation(dv)
        normal = live(
            ws,
            L.CORRELATION_NORMAL_COL(row),
            f"=IF({rank.coordinate}=1,1,2*SIN(PI()*{rank.coordinate}/6))",  # as core.draws
            group.normal,
        )
        normal.number_format = "0.0000"
        normal.font = COMPUTED_FONT
