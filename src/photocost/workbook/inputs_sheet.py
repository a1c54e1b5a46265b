"""The Inputs sheet: one row per input, its value and sigma the editable cells, each validated
and named; the block's length and width below them."""

from __future__ import annotations

from openpyxl.styles import Alignment
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import INPUTS, InputSpec, input_spec
from ..core.control import CONVENTIONAL, METHODS
from ..core.distributions import STATED
from ..core.plausibility import PLAUSIBLE, PREFIX, broken_text
from ..core.validation import LIMITS_RULE, MAX_MAGNITUDE, MIN_POSITIVE
from ..project.block import STRIP_RULES
from ..project.estimate import Estimate
from ..project.scenario import InputValue, missing_rule
from . import layout as L
from .cached_values import live, record
from .cells import define, implausible, quoted
from .entered import entered_cell, entered_side
from .spread_cells import correlation_table, spread_columns
from .spread_formulas import InputCells, check_condition
from .style import (
    COUNT,
    WRAP,
    currency_of,
    editable,
    fit_rows,
    header,
    input_format,
    magnitude_format,
    printed,
    protect,
    shown_unit,
    text,
    title,
    widths,
    wrapped,
)
from .text_fit import LINE_POINTS, fit_row

__all__ = ["inputs_sheet"]


#: the model's physical limits (core.validation) as formula literals
#: (written out, as LibreOffice writes them back: 1000000000000, 0.000000000001)
_MAX, _MIN = f"{MAX_MAGNITUDE:.0f}", f"{MIN_POSITIVE:.12f}"


def _range_condition(spec: InputSpec, cell: str) -> str:
    """A formula condition that holds when ``cell`` is a valid value of ``spec``: in its
    range and within the model's physical limits (at most 1e12, and 0 or at least 1e-12)."""
    parts = [f"ISNUMBER({cell})", f"{cell}{'>' if spec.lower_open else '>='}{spec.lower:g}"]
    if spec.upper is not None:
        parts.append(f"{cell}<={spec.upper:g}")
    parts += [f"ABS({cell})<={_MAX}", f"OR({cell}=0,ABS({cell})>={_MIN})"]
    return f"AND({','.join(parts)})"


def _validation(spec: InputSpec, cell: str) -> DataValidation:
    """Data validation that refuses an out-of-range entry with a message naming the rule."""
    dv = DataValidation(type="custom", formula1=_range_condition(spec, cell))
    dv.error = f"{spec.symbol} ({spec.meaning}, {spec.unit}) {spec.rule}; {LIMITS_RULE}."
    dv.errorTitle = f"{spec.symbol}: outside its valid range"  # Office: at most 32
    dv.prompt = f"{spec.unit}; {spec.rule}"
    dv.promptTitle = spec.symbol
    dv.showErrorMessage = True
    dv.showInputMessage = True
    dv.allow_blank = False
    dv.add(cell)
    return dv


def inputs_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """One row per input; value and sigma are the only editable cells, each with a name."""
    scenario = est.scenario
    title(
        ws,
        f'="Inputs: "&{L.bid_meta_ref("project")}',  # the project's name, live
        "Edit the yellow cells only: each input's value and its 1-sigma (or its distribution's "
        "numbers, right). Every other sheet follows (the Flight plan's own yellow cells are a "
        "free-standing plan). Units as given; fractions as decimals.",
    )
    record(ws, L.TITLE_CELL, f"Inputs: {scenario.project.name}")
    header(ws, L.INPUT_FIRST_ROW - 1, L.INPUT_COLUMNS.labels)
    for col in (L.VALUE_COL, L.SIGMA_COL):  # over the numbers, as they align
        ws[col(L.INPUT_FIRST_ROW - 1)].alignment = Alignment(horizontal="right", wrap_text=True)
    ws[L.SOURCE_COL(L.INPUT_FIRST_ROW - 1)].alignment = Alignment(
        horizontal="center", wrap_text=True
    )
    sigma_dv = DataValidation(type="decimal", operator="between", formula1="0", formula2=_MAX)
    sigma_dv.error = (
        "A sigma is the input's 1-sigma uncertainty in its own unit: it must be ≥ 0 and at "
        f"most {MAX_MAGNITUDE:g}."
    )
    sigma_dv.errorTitle = "sigma outside its valid range"
    sigma_dv.showErrorMessage = True
    ws.add_data_validation(sigma_dv)
    for i, spec in enumerate(INPUTS):
        _input_row(wb, ws, L.input_row(i), spec, est, sigma_dv)
    last = L.INPUT_FIRST_ROW + len(INPUTS) - 1
    _block_rows(wb, ws, est, sigma_dv)
    _control_rows(wb, ws, est, sigma_dv)
    spread_columns(wb, ws, est)
    correlation_table(ws, est)
    # the check is not wrapped: a verdict that changes with what is typed reads on into the
    # empty note and as-entered cells beside it, where a wrapped one was cut at its row's foot
    widths(ws, L.INPUT_COLUMNS)
    wrapped_columns = (L.INPUT_COLUMNS.meaning, L.INPUT_COLUMNS.note)
    fit_rows(ws, wrapped_columns, L.INPUT_FIRST_ROW, last)
    # the subtitle wrapped inside the columns every printed page repeats (wider, the pages
    # after the first printed a part of it)
    repeated = L.INPUT_TITLE_COLS.split(":")[1]
    wrapped(ws, L.SUBTITLE_CELL, repeated, LINE_POINTS)
    fit_row(ws, L.SUBTITLE_CELL, repeated)
    ws.row_dimensions[L.INPUT_FIRST_ROW - 1].height = 30
    ws.freeze_panes = L.INPUT_COLUMNS.name(
        L.INPUT_FIRST_ROW
    )  # each row's symbol in view beside its numbers
    # the distribution columns print when the scenario uses them (else they read "normal")
    groups = len(est.scenario.correlation)
    last_col = L.ENTERED_COL if est.scenario.draws.is_paper else L.SPREAD_COLUMNS["moves with"]
    # too wide for one readable page: across pages, each with the symbol, name and meaning
    breaks = (L.CHECK_COL,) + (() if est.scenario.draws.is_paper else (L.SPREAD_FIRST_COL,))
    method = est.scenario.control.method
    last_row = L.correlation_row(groups)
    if method != CONVENTIONAL:  # the control's rows, below the groups' room
        last_row = max(L.CONTROL_ROWS[s] for s in METHODS[method])
    printed(
        ws,
        last_col(last_row),
        landscape=True,
        title_rows=f"{L.INPUT_FIRST_ROW - 1}:{L.INPUT_FIRST_ROW - 1}",
        title_cols=L.INPUT_TITLE_COLS,
        breaks=breaks,
    )
    protect(ws)


def _input_row(
    wb: Workbook, ws: Worksheet, row: int, spec: InputSpec, est: Estimate, sigma_dv: DataValidation
) -> None:
    """Input ``spec``'s row: its value and sigma (editable, validated and named; with a block,
    A's value is the formula length × width), its unit, source, rule, check and note."""
    scenario = est.scenario
    entry = scenario.entries()[spec.symbol]
    value_ref = L.VALUE_COL(row)
    sigma_ref = L.SIGMA_COL(row)
    ws[L.INPUT_COLUMNS.symbol(row)] = spec.symbol
    ws[L.INPUT_COLUMNS.name(row)] = spec.excel_name
    ws[L.INPUT_COLUMNS.meaning(row)] = spec.meaning
    ws[L.INPUT_COLUMNS.unit(row)] = shown_unit(spec.unit, currency_of(ws))
    ws[value_ref] = entry.value
    area = spec.symbol == "A" and scenario.block.given  # the block's length × width
    if area:
        live(ws, value_ref, f"={L.BLOCK_NAMES['length']}*{L.BLOCK_NAMES['width']}", entry.value)
        ws[L.INPUT_COLUMNS.meaning(row)] = (
            "project area: the block's length × width (below), uncertain through its sides "
            "(its sigma 0)"
            if scenario.sides
            else "project area: the block's length × width (below); its sigma is editable"
        )
    ws[sigma_ref] = entry.sigma
    for ref, number in ((value_ref, entry.value), (sigma_ref, entry.sigma)):
        # typed in another unit: the model's number rounded for people (as typed in K)
        ws[ref].number_format = (
            input_format(spec.unit, number, currency_of(ws))
            if entry.unit is None
            else magnitude_format(number)
        )
    text(ws[L.SOURCE_COL(row)], entry.source or spec.paper_label)
    ws[L.SOURCE_COL(row)].alignment = Alignment(horizontal="center")
    ws[L.INPUT_COLUMNS.range(row)] = spec.rule
    _check_cell(ws, row, spec, entry)
    text(ws[L.NOTE_COL(row)], entry.note)
    entered_cell(ws, row, spec.symbol, entry, product=area)
    stated = entry.spread.kind in STATED  # its sigma is computed (spread_cells)
    for ref in (L.SOURCE_COL(row), L.NOTE_COL(row)):
        editable(ws[ref])
    if not area:  # a block's area follows its length and width
        editable(ws[value_ref])
        ws.add_data_validation(_validation(spec, value_ref))
    sized = area and bool(scenario.sides)  # uncertain through its sides: 0, locked
    if not stated and not sized:
        editable(ws[sigma_ref])
        sigma_dv.add(sigma_ref)
    define(wb, spec.excel_name, L.INPUTS_SHEET, value_ref)
    define(wb, L.sigma_name(spec.excel_name), L.INPUTS_SHEET, sigma_ref)


def _check_cell(ws: Worksheet, row: int, spec: InputSpec, entry: InputValue) -> None:
    """The row's verdict: missing, the rule the value, the sigma or the distribution breaks,
    a likely unit mistake (in ``estimate``'s words), or OK."""
    value_ref, sigma_ref = L.VALUE_COL(row), L.SIGMA_COL(row)
    outside = f"outside its valid range: {spec.rule}, {LIMITS_RULE}; sigma ≥ 0"
    verdict = '"OK"'
    for _, test, words in reversed(implausible(spec.symbol)):
        verdict = f"IF({test},{quoted(PREFIX)}&{words},{verdict})"
    verdict = (
        f"IF(AND({_range_condition(spec, value_ref)},ISNUMBER({sigma_ref}),"
        f'{sigma_ref}>=0,{sigma_ref}<={_MAX}),{verdict},"{outside}")'
    )
    rule = check_condition(spec, InputCells(row), entry.spread)
    if rule is not None:  # the distribution's own rule first: a bad one breaks its sigma too
        condition, words = rule
        verdict = f'IF({condition},{verdict},"{words}")'
    verdict = f"IF(ISBLANK({value_ref}),{quoted(missing_rule(spec))},{verdict})"
    if not (spec.admits(entry.value) and entry.sigma >= 0):
        shown = outside
    elif spec.symbol in PLAUSIBLE and (mistake := broken_text(spec.symbol, entry.value)):
        shown = PREFIX + mistake
    else:
        shown = "OK"
    live(ws, L.CHECK_COL(row), "=" + verdict, shown)


def _block_rows(wb: Workbook, ws: Worksheet, est: Estimate, sigma_dv: DataValidation) -> None:
    """The block's length, width and strip rule below the inputs: empty, the paper's square of
    side √A; given, the rectangle the model lays A out as (docs/model.md, "Blocks"); its
    sides uncertain (stated with a sigma or a distribution), each side's sigma beside it, an
    input of its own."""
    block, sides = est.scenario.block, est.scenario.sides
    meanings = {
        "length": "the block's length along the flight lines (optional: empty is the paper's "
        "square of side √A)",
        "width": "the block's width (optional; A is then length × width)"
        if block.given
        else "the block's width (optional; length × width must be A within 5 %)",
        "strips": 'how strips and photos per strip are counted: "whole" (as flown) or "paper" '
        "(the paper's continuous count)",
    }
    for key in ("length", "width"):
        if L.BLOCK_NAMES[key] in sides:
            meanings[key] = f"the block's {key}, an input of its own: its sigma beside it"
    for key, row in L.BLOCK_ROWS.items():
        cell = ws[L.VALUE_COL(row)]
        ws[L.INPUT_COLUMNS.symbol(row)] = key
        ws[L.INPUT_COLUMNS.name(row)] = L.BLOCK_NAMES[key]
        ws[L.INPUT_COLUMNS.meaning(row)] = meanings[key]
        editable(cell)
        if key == "strips":
            cell.value = block.strips
            dv = DataValidation(type="list", formula1=f'"{",".join(STRIP_RULES)}"')
            dv.error = 'The strip rule is "whole" (strips as flown) or "paper".'
            dv.errorTitle = "strip rule"
        else:
            ws[L.INPUT_COLUMNS.unit(row)] = "m"
            cell.value = getattr(block, key)
            if L.BLOCK_NAMES[key] in sides:  # as an input's: value ± sigma in the unit typed
                entered_cell(ws, row, L.BLOCK_NAMES[key], sides[L.BLOCK_NAMES[key]])
            else:
                entered_side(ws, row, key, block)
            cell.number_format = COUNT
            dv = DataValidation(type="decimal", operator="between", formula1=_MIN, formula2=_MAX)
            dv.error = f"The block's {key} is a length in m, > 0 (or empty: the paper's square)."
            dv.errorTitle = "length outside its valid range"
        dv.showErrorMessage = True
        dv.add(cell.coordinate)
        ws.add_data_validation(dv)
        define(wb, L.BLOCK_NAMES[key], L.INPUTS_SHEET, cell.coordinate)
        ws[L.INPUT_COLUMNS.meaning(row)].alignment = WRAP
        ws.row_dimensions[row].height = 30
        if L.BLOCK_NAMES[key] in sides:
            _side_sigma(wb, ws, row, L.BLOCK_NAMES[key], sides[L.BLOCK_NAMES[key]], sigma_dv)


def _control_rows(wb: Workbook, ws: Worksheet, est: Estimate, sigma_dv: DataValidation) -> None:
    """With a control method by GPS (``[control]``, docs/model.md): the method, named METHOD
    and fixed (the inputs it prices follow from it: another method is another scenario, or
    ``compare --methods``), then a row for each of its inputs, as any input's."""
    method = est.scenario.control.method
    if method == CONVENTIONAL:
        return
    row = L.CONTROL_METHOD_ROW
    ws[L.INPUT_COLUMNS.symbol(row)] = "method"
    ws[L.INPUT_COLUMNS.name(row)] = L.METHOD_NAME
    ws[L.INPUT_COLUMNS.meaning(row)] = (
        'how the block\'s control is got (Iowa DOT HR-342; docs/model.md, "Control by GPS"): '
        "the scenario's [control] method, with its inputs below"
    )
    ws[L.INPUT_COLUMNS.meaning(row)].alignment = WRAP
    text(ws[L.VALUE_COL(row)], method)
    define(wb, L.METHOD_NAME, L.INPUTS_SHEET, L.VALUE_COL(row))
    for symbol in METHODS[method]:
        _input_row(wb, ws, L.CONTROL_ROWS[symbol], input_spec(symbol), est, sigma_dv)
    fit_rows(ws, (L.INPUT_COLUMNS.meaning, L.NOTE_COL), row, max(L.CONTROL_ROWS.values()))


def _side_sigma(
    wb: Workbook, ws: Worksheet, row: int, name: str, entry: InputValue, sigma_dv: DataValidation
) -> None:
    """A side's sigma as an input of its own, in m as its value is: editable and named as an
    input's (computed, locked, for a distribution that states its own numbers: spread_cells),
    its valid range beside it."""
    ws[L.INPUT_COLUMNS.range(row)] = input_spec(name).rule
    cell = ws[L.SIGMA_COL(row)]
    cell.value = entry.sigma
    cell.number_format = COUNT if entry.unit is None else magnitude_format(entry.sigma)
    if entry.spread.kind not in STATED:
        editable(cell)
        sigma_dv.add(cell.coordinate)
    define(wb, L.sigma_name(name), L.INPUTS_SHEET, cell.coordinate)
