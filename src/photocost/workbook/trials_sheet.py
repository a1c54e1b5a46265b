"""The Trials sheet: the whole model over N Monte Carlo trials, in live array formulas.

Row per trial, column per quantity, one classic (CSE) array formula per column:

- the trial number (1 to N, constants: the generator's counter, not random numbers);
- a uniform per input from the HDR generator, a formula of the trial number, the input's
  number in the catalogue and the seed cell (no RAND(), so nothing changes on recalculation);
- the input drawn from its normal truncated to its valid range, by the inverse CDF:
  value + sigma·NORMSINV(lo + u·(hi − lo)), over the value and sigma cells of the Inputs sheet,
  so editing a value or a sigma re-samples at once (with sigma 0, lo = 0 and hi = 1, and the
  draw is the value itself);
- every equation of the formula table over the trial columns;
- the trial's exclusion flag (a limit of validity broken) and the cost kept.

This is the workbook's own encoding of :mod:`photocost.core.hdr` and
:mod:`photocost.core.montecarlo`; the harness compares the two on the same trials.
"""

from __future__ import annotations

from typing import Any

from openpyxl.styles import Font
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import INPUT_SYMBOLS, OUTPUTS, InputSpec, input_spec, variable
from ..core.distributions import spread_mass
from ..core.draws import FACTOR_VARIABLE
from ..core.montecarlo import TrialTable
from ..core.sensitivity import RANK_TOLERANCE, by_size, rank_correlations, ranks
from ..project.estimate import Estimate
from ..project.scenario import InputValue
from . import layout as L
from .address import Column, span
from .array_reads import volatile
from .cached_values import live, live_array
from .cells import given_inputs_only
from .formula_table import model_formulas
from .priced import priced_entries, priced_inputs
from .sheet_formulas import hdr_formula, retarget
from .sheet_formulas import rank_formula as _order
from .spread_formulas import InputCells, copula_formula, quantile_formula, range_probability
from .style import HEADER_FONT, WRAP, header, printed, protect, title, wrapped
from .text_fit import fit_row

__all__ = ["trials_sheet"]

#: the Trials sheet's printout (the table itself is for reading on screen)
NOT_PRINTED = (
    "The {trials:,} trials (one row each, {columns} columns) are not printed: the Risk sheet "
    "summarises them. Open this sheet to read any trial."
)

#: each column's meaning, above its acronym
MEANING_FONT = Font(italic=True, size=8)
MEANING_WIDTH = 12  # the columns under a meaning: wide enough for it in six lines


def _column(first: int, index: int) -> Column:
    return Column(first + index)


def _array(ws: Worksheet, column: str, trials: int, formula: str, values: Any) -> None:
    first, last = L.TRIAL_FIRST_ROW, L.TRIAL_FIRST_ROW + trials - 1
    live_array(ws, column.span(first, last), formula, values)  # kept as an array


def _bound_probability(
    ws: Worksheet,
    coord: str,
    spec: InputSpec,
    entry: InputValue,
    cells: tuple[str, str],
    upper: bool,
) -> None:
    """The distribution's CDF at a bound of the input's range (0 or 1 where it has none)."""
    value, sigma = cells
    own = InputCells(L.input_row_of(spec.symbol))
    formula = range_probability(spec, entry.spread, value, sigma, own, upper)
    if formula is None:
        ws[coord] = 1 if upper else 0
        return
    lo, hi = spread_mass(spec, entry.value, entry.sigma, entry.spread) if entry.sigma else (0, 1)
    live(ws, coord, "=" + formula, hi if upper else lo)


def trials_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """The trial table of the estimate's Monte Carlo trials (see the module's description)."""
    table = est.trials()
    trials = len(table.excluded)
    title(
        ws,
        f"Trials: the whole model over {trials:,} Monte Carlo trials",
        "Each input of each trial is drawn by its distribution's inverse CDF (the normal of its "
        "value and sigma unless the Inputs sheet names another) within its valid range; the "
        "uniforms come from the HDR generator (SIPmath 3.0) of the trial, the input's number "
        "and the seed on the Risk sheet, a group's members' moved with its common factor.",
    )
    wrapped(ws, L.SUBTITLE_CELL, L.TRIALS_PRINTED_COL, 30)
    for label, row in L.TRIAL_PARAM_ROWS.items():
        ws.cell(row=row, column=L.SAMPLE_FIRST_COL - 1, value=label).font = HEADER_FONT
    trial_col = L.TRIAL_NUMBER_COL
    ws.column_dimensions[trial_col].width = 13  # the trial's number; the subtitle starts here
    column = trial_col.index
    for k in range(trials):  # by row and column: 100,000 addresses not parsed back
        ws.cell(row=L.TRIAL_FIRST_ROW + k, column=column, value=k + 1)
    percentiles: dict[str, str] = {}
    ranges = _input_columns(ws, est, table, L.trial_range(trial_col, trials), percentiles)
    ranges = _output_columns(ws, table, ranges, model_formulas(est.scenario.control.method))
    _rank_correlations(ws, est, table, ranges, percentiles)
    _headers(ws, priced_inputs(est))
    if est.scenario.calibration is None:  # else the Calibration sheet's CTPCOST kept
        wb.defined_names[L.TRIAL_COST_NAME] = DefinedName(
            L.TRIAL_COST_NAME,
            attr_text=volatile(f"{L.TRIALS}!{L.trial_range(L.KEPT_COL, trials)}"),
        )
    ws.freeze_panes = Column(L.UNIFORM_FIRST_COL)(L.TRIAL_FIRST_ROW)
    # opened at the sampled inputs, their draw's parameters above them and labelled at the
    # left: the uniforms' columns first in view left those frozen rows blank (issue 38)
    labels = Column(L.SAMPLE_FIRST_COL - 1)  # the parameters' labels' column
    ws.sheet_view.pane.topLeftCell = labels(L.TRIAL_FIRST_ROW)
    ws.column_dimensions[labels].width = 29  # "rank correlation with TPCOST" whole, in bold
    # printed, the parameters and the first trials fit one landscape page (not 300 pages)
    # 108 columns do not print legibly: the printout says so and where the summary is
    unused = 2 * (L.PRICED_ROOM - len(priced_inputs(est)))  # the room of extensions not stated
    ws[L.TRIALS_NOTE_CELL] = NOT_PRINTED.format(trials=trials, columns=ws.max_column - unused)
    fit_row(ws, L.SUBTITLE_CELL, L.TRIALS_PRINTED_COL)
    printed(ws, L.PRINTED_THROUGH[L.TRIALS], landscape=True, pages_tall=1)
    protect(ws)


def _input_columns(
    ws: Worksheet,
    est: Estimate,
    table: TrialTable,
    trial_range: str,
    percentiles: dict[str, str],
) -> dict[str, str]:
    """Per input, its uniform's column and its draw's (with the draw's parameters above it);
    returns each input's defined name → the range of its draws, and puts in ``percentiles``
    each input's symbol → the range of the uniforms that drew it (moved, in a group)."""
    rows, trials = L.TRIAL_PARAM_ROWS, len(table.excluded)
    factors = _factor_columns(ws, est, table, trial_range)
    moved_col = L.FACTOR_FIRST_COL + len(factors)  # the next group member's moved uniform
    ranges: dict[str, str] = {}
    sides = est.scenario.sides  # stated: each trial's area is their product (core.model)
    for i, (spec, entry) in enumerate(priced_entries(est)):
        u_col, x_col = _column(L.UNIFORM_FIRST_COL, i), _column(L.SAMPLE_FIRST_COL, i)
        number = variable(spec.symbol)
        _array(
            ws,
            u_col,
            trials,
            "=" + hdr_formula(trial_range, number, L.SEED_USED_NAME),
            table.uniforms[spec.symbol],
        )
        value, sigma = x_col.fixed_row(rows["value"]), x_col.fixed_row(rows["sigma"])
        lo, hi = (
            x_col.fixed_row(rows["P(below range)"]),
            x_col.fixed_row(rows["P(up to range top)"]),
        )
        ws[x_col(rows["input number"])] = number
        live(ws, x_col(rows["value"]), f"={spec.excel_name}", entry.value)
        live(ws, x_col(rows["sigma"]), f"={L.sigma_name(spec.excel_name)}", entry.sigma)
        for row_label, upper in (("P(below range)", False), ("P(up to range top)", True)):
            coord = x_col(rows[row_label])
            _bound_probability(ws, coord, spec, entry, (value, sigma), upper)
        uniforms = L.trial_range(u_col, trials)
        grouped = est.scenario.draws.group_of(spec.symbol)
        if grouped is not None:  # the uniform moved with its group's common factor
            number, group = grouped
            rho = x_col.fixed_row(rows["ρ with its group"])
            normal = L.CORRELATION_NORMAL_COL(L.correlation_row(number)).on(L.INPUTS_SHEET)
            live(ws, rho, f"={normal}", group.normal)
            column = Column(moved_col)
            moved = copula_formula(uniforms, factors[number - 1], rho)
            _array(ws, column, trials, "=" + moved, table.percentiles[spec.symbol])
            _moved_header(ws, column, spec.symbol, group.name)
            uniforms, moved_col = L.trial_range(column, trials), moved_col + 1
        ranges[spec.excel_name] = L.trial_range(x_col, trials)
        percentiles[spec.symbol] = uniforms
        if spec.symbol == "A" and sides:
            continue  # the sides' product, once their draws are there (below)
        cells = InputCells(L.input_row_of(spec.symbol))
        _array(
            ws,
            x_col,
            trials,
            "=" + quantile_formula(entry.spread, cells, uniforms, value, sigma, lo, hi),
            table.inputs[spec.symbol],  # a normal with sigma 0: lo = 0, hi = 1, the value
        )
    if sides:
        area = _column(L.SAMPLE_FIRST_COL, INPUT_SYMBOLS.index("A"))
        product = "*".join(ranges[input_spec(s).excel_name] for s in sides)
        _array(ws, area, trials, "=" + product, table.inputs["A"])
    return ranges


def _moved_header(ws: Worksheet, column: str, symbol: str, group: str) -> None:
    ws[column(L.TRIAL_HEADER_ROW)] = f"moved u {symbol}"
    ws[column(L.TRIAL_HEADER_ROW)].font = HEADER_FONT
    ws.column_dimensions[column].width = 15  # "moved u DCTC" whole beside the next one
    cell = ws[column(L.TRIAL_HEADER_ROW - 1)]
    cell.value = f'uniform for {symbol} moved with "{group}"'
    cell.font, cell.alignment = MEANING_FONT, WRAP


def _factor_columns(ws: Worksheet, est: Estimate, table: TrialTable, trial_range: str) -> list[str]:
    """Each group's common factor's uniform (HDR variable FACTOR_VARIABLE + its number),
    right of the cost kept; returns their ranges."""
    trials, ranges = len(table.excluded), []
    for number, group in enumerate(est.scenario.correlation, start=1):
        column = _column(L.FACTOR_FIRST_COL, number - 1)
        variable = FACTOR_VARIABLE + number
        _array(
            ws,
            column,
            trials,
            "=" + hdr_formula(trial_range, variable, L.SEED_USED_NAME),
            table.factors[group.name],
        )
        ws[column(L.TRIAL_HEADER_ROW)] = f"factor {number}"
        ws[column(L.TRIAL_HEADER_ROW)].font = HEADER_FONT
        cell = ws[column(L.TRIAL_HEADER_ROW - 1)]
        cell.value = f'uniform of what "{group.name}" share (variable {variable})'
        cell.font, cell.alignment = MEANING_FONT, WRAP
        ws.column_dimensions[column].width = MEANING_WIDTH
        ranges.append(L.trial_range(column, trials))
    return ranges


def _output_columns(
    ws: Worksheet, table: TrialTable, draws: dict[str, str], formulas: dict[str, str]
) -> dict[str, str]:
    """Every output over the trials (the formula table, the job's control method's, on the
    draws' ranges and on the outputs' own), the exclusion flag and the kept TPCOST; returns
    every quantity's range."""
    trials = len(table.excluded)
    ranges = dict(draws)
    for i, spec in enumerate(OUTPUTS):
        ranges[spec.excel_name] = L.trial_range(_column(L.TRIAL_OUTPUT_FIRST_COL, i), trials)
    for i, spec in enumerate(OUTPUTS):
        column = _column(L.TRIAL_OUTPUT_FIRST_COL, i)
        formula = formulas[spec.symbol]
        if spec.symbol == "TPCOST":  # as the Model sheet's: #N/A while an input is empty
            formula = given_inputs_only(formula)
        _array(ws, column, trials, retarget(formula, ranges), table.outputs[spec.symbol])
    # the monumentation day of Checks, trial by trial (AND would fold the whole column)
    broken = retarget("IF((TSM>0)*(8-2*DGT/RV<TSM),1,0)", ranges)
    _array(ws, L.EXCLUDED_COL, trials, broken, table.excluded.astype(int))
    kept = L.trial_range(L.EXCLUDED_COL, trials)
    costs = table.outputs["TPCOST"].astype(object)
    costs[table.excluded] = ""
    _array(ws, L.KEPT_COL, trials, f'=IF({kept}=1,"",{ranges["TPCOST"]})', costs)
    return ranges


def _rank_correlations(
    ws: Worksheet, est: Estimate, table: TrialTable, ranges: dict[str, str], percentiles: dict
) -> None:
    """RANK of TPCOST, and above each input's draws its rank correlation with TPCOST (of
    the uniforms that drew it), its size and its order by size (core.sensitivity)."""
    trials, rows = len(table.excluded), L.TRIAL_PARAM_ROWS
    target = L.trial_range(L.TPCOST_RANK_COL, trials)
    _array(
        ws,
        L.TPCOST_RANK_COL,
        trials,
        f"=RANK({ranges['TPCOST']},{ranges['TPCOST']},1)",
        ranks(table.outputs["TPCOST"]),
    )
    correlations = rank_correlations(table, est.scenario.job.sigmas)
    order = {s: k + 1 for k, s in enumerate(by_size(correlations))}
    specs = priced_inputs(est)
    first_x, last_x = _column(L.SAMPLE_FIRST_COL, 0), _column(L.SAMPLE_FIRST_COL, len(specs) - 1)
    size_row = rows["its size (−1: none)"]
    sizes = span(first_x.absolute(size_row), last_x.absolute(size_row))
    for i, spec in enumerate(specs):
        x_col = _column(L.SAMPLE_FIRST_COL, i)
        mine, sigma = percentiles[spec.symbol], x_col.fixed_row(rows["sigma"])
        r = correlations[spec.symbol]
        here = x_col(rows["rank correlation with TPCOST"])
        correl = f"CORREL({volatile(mine)},{volatile(target)})"
        live(ws, here, f'=IF({sigma}=0,"",{correl})', _blank(r))
        size = x_col(rows["its size (−1: none)"])
        live(ws, size, f"=IF(ISNUMBER({here}),ABS({here}),-1)", abs(r) if r == r else -1)
        first = first_x.absolute(size_row)
        live(
            ws,
            x_col(rows["order by size"]),
            _order(sizes, first, size, RANK_TOLERANCE),
            order[spec.symbol],
        )


def _blank(number: float) -> float | str:
    return "" if number != number else number


def _headers(ws: Worksheet, specs: tuple[InputSpec, ...]) -> None:
    """The table's header row, and each acronym's meaning above it (the room of the
    extensions a job does not state left empty)."""
    first, row = L.TRIAL_NUMBER_COL.index, L.TRIAL_HEADER_ROW
    columns = (
        (first, "trial", None),
        *(
            (L.UNIFORM_FIRST_COL + i, f"u {spec.symbol}", f"uniform for {spec.meaning}")
            for i, spec in enumerate(specs)
        ),
        *((L.SAMPLE_FIRST_COL + i, spec.symbol, spec.meaning) for i, spec in enumerate(specs)),
        *(
            (L.TRIAL_OUTPUT_FIRST_COL + i, spec.symbol, spec.meaning)
            for i, spec in enumerate(OUTPUTS)
        ),
        (L.EXCLUDED_COL.index, "excluded", None),
        (L.KEPT_COL.index, "TPCOST kept", None),
        (L.TPCOST_RANK_COL.index, "rank TPCOST", None),
    )
    for column, label, meaning in columns:
        header(ws, row, [label], first_col=column)
        if meaning is None:
            continue
        cell = ws.cell(row=row - 1, column=column, value=meaning)  # the acronym's meaning
        cell.font, cell.alignment = MEANING_FONT, WRAP
        ws.column_dimensions[cell.column_letter].width = MEANING_WIDTH
    tpcost = next(spec for spec in OUTPUTS if spec.symbol == "TPCOST")
    cell = ws[L.TPCOST_RANK_COL(L.TRIAL_HEADER_ROW - 1)]
    cell.value = f"rank among the trials of {tpcost.meaning}"
    cell.font, cell.alignment = MEANING_FONT, WRAP
    # the longest meaning in six lines: the frozen rows leave ten trials in view at 1366 × 768
    ws.row_dimensions[L.TRIAL_HEADER_ROW - 1].height = 66
