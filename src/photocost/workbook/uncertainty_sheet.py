"""The Uncertainty sheet: the paper's error routine, and a tornado, in pure formulas.

Two charts at the top: each input's share of the variance of TPCOST, and the tornado (TPCOST
with each input alone at either end of its 1-sigma band), largest first, each input named by
its meaning with the symbol in brackets.

Below them, one row per input. To the right of the contribution table each row holds a complete
copy of the model: its inputs are the named input cells except the row's own input, which is
stepped by delta·value (or delta at zero), and each output is read from the same row. The copies
are the formula table's formulas with names retargeted, so they are the workbook's own encoding,
not Python's. The row's TPCOST gives the partial, the partial times sigma its term, and the term
over the sum of terms the input's share; sigma of TPCOST is the root of the sum. Two more copies
per row evaluate the model at the input's band ends for the tornado (see
:mod:`photocost.core.tornado`).
"""

from __future__ import annotations

import re

from openpyxl.chart import BarChart, Reference
from openpyxl.chart.text import RichText
from openpyxl.drawing.text import CharacterProperties, Paragraph, ParagraphProperties
from openpyxl.styles import Alignment
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.pagebreak import Break
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import OUTPUTS, InputSpec, input_spec
from ..core.distributions import STATED, Spread
from ..core.model import continuous
from ..core.tornado import SWING_TOLERANCE, Swing, ranked
from ..core.uncertainty import RANK_TOLERANCE, step_for
from ..project.estimate import Estimate
from ..project.scenario import InputValue
from . import layout as L
from .cached_values import live
from .cells import define
from .formula_table import SHIFTS, model_formulas
from .priced import priced_entries, priced_inputs
from .sheet_formulas import normal_cdf, rank_formula, retarget
from .spread_formulas import InputCells, quantile_formula, range_probability
from .style import (
    CHART_BLUE,
    CHART_ORANGE,
    FRACTION,
    HEADER_FONT,
    SCIENTIFIC,
    SHARE,
    currency_of,
    editable,
    header,
    input_format,
    magnitude_format,
    money_format,
    number_format,
    printed,
    protect,
    table_format,
    text_categories,
    title,
    validate,
    widths,
    wrapped,
)
from .text_fit import LINE_POINTS, fit_row

__all__ = ["uncertainty_sheet"]

MC_COLOUR, HIGH_COLOUR = CHART_BLUE, CHART_ORANGE


def _band_end(spec: InputSpec, row: int, probability: str, spread: Spread) -> str:
    """The input's quantile at ``probability`` of its distribution truncated to its range
    (over the row's copies of its value and sigma)."""
    value, sigma = L.UNC_TABLE.value.fixed_column(row), L.UNC_TABLE.sigma.fixed_column(row)
    cells = InputCells(L.input_row_of(spec.symbol))
    lo = range_probability(spec, spread, value, sigma, cells, upper=False) or "0"
    hi = range_probability(spec, spread, value, sigma, cells, upper=True) or "1"
    return "=" + quantile_formula(spread, cells, probability, value, sigma, lo, hi)


def uncertainty_sheet(wb: Workbook, ws: Worksheet, est: Estimate, tornado: bool = True) -> None:
    """The sheet; without ``tornado`` the tornado (its chart and model copies) is left out."""
    first = L.UNC_FIRST_ROW
    budget, swings = est.budget, est.tornado()
    title(ws, "Uncertainty: the paper's error routine, and a tornado, in formulas")
    _settings(wb, ws, est)
    header(ws, first - 1, L.UNC_TABLE.labels, numbers_from=1)  # from value to rank
    ws[L.LABEL_COL(first - 1)].alignment = Alignment(indent=1, wrap_text=True)
    stepped = est.stepped_outputs()
    ranks = {c.symbol: k + 1 for k, c in enumerate(budget.ranked())}
    swing_ranks = {s.symbol: k + 1 for k, s in enumerate(ranked(swings))}
    for i, (spec, entry) in enumerate(priced_entries(est)):
        row = L.unc_row(i)
        _input_row(ws, row, i, entry, est, stepped[spec.symbol], ranks[spec.symbol])
        if tornado:
            _tornado_row(ws, row, spec, entry, swings[i], swing_ranks[spec.symbol], est)
    _smooth_row(wb, ws, est)
    _sorted_shares(ws, est)
    shown = max(1, min(L.CHART_INPUTS, sum(c.share > 0 for c in budget.contributions)))
    _share_chart(ws, shown)
    blocks = [(L.REEVAL_FIRST_COL, "the whole model re-evaluated, one row per stepped input →")]
    if tornado:
        _sorted_swings(ws, est, swings)
        _tornado_chart(ws, max(1, min(L.CHART_INPUTS, sum(s.swing > 0 for s in swings))))
        blocks += [
            (L.TORNADO_LOW_FIRST_COL, "the model with the row's input at its band's low end →"),
            (L.TORNADO_HIGH_FIRST_COL, "the model with the row's input at its band's high end →"),
        ]
    for first_col, words in blocks:
        header(ws, first - 1, list(L.REEVAL_COLUMNS), first_col=first_col)
        ws.cell(row=first - 2, column=first_col, value=words).font = HEADER_FONT
    widths(ws, L.UNC_TABLE, L.SORTED_SHARES, L.TORNADO_COLUMNS, L.TORNADO_SORTED)
    ws.row_dimensions[first - 1].height = 30
    wrapped(ws, L.SMOOTH_NOTE_CELL, L.RANK_COL, LINE_POINTS)  # inside the printed table
    fit_row(ws, L.SMOOTH_NOTE_CELL, L.RANK_COL)
    ws.freeze_panes = L.UNC_TABLE.value(first)
    # the table through its ranks (each input's label, the charts' categories, is read on
    # screen and on the charts): with the labels the page printed at 6.7 pt (issue 43)
    printed(
        ws,
        L.RANK_COL(L.UNC_CHART_LAST_ROW),
        landscape=True,
        title_rows=f"{first - 1}:{first - 1}",
    )
    ws.row_breaks.append(Break(id=L.UNC_CHART_ROW - 2))  # the table; a blank row, the charts
    protect(ws)


def _rows(est: Estimate) -> tuple[int, int]:
    """The routine's first and last row: one per input the job prices."""
    return L.UNC_FIRST_ROW, L.unc_last_row(len(priced_inputs(est)))


def moved(est: Estimate, name: str, to: str) -> dict[str, str]:
    """What a copy of the model reads for input ``name`` moved ``to`` (a formula): the input
    itself; a block side stated also moves the area, their product (core.model); the area
    itself, with the sides stated, moves nothing (the model prices their product)."""
    sides = est.scenario.sides
    if not sides:
        return {name: to}
    if name == "A":
        return {}
    if name in sides:
        other = next(s for s in sides if s != name)
        return {name: to, "A": f"({to}*{other})"}
    return {name: to}


def _method(est: Estimate) -> str:
    return est.scenario.control.method


def _smooth(est: Estimate) -> dict[str, str]:
    """The model's continuous form for the job's control method: where partials are taken."""
    return model_formulas(_method(est), smooth=True)


def _settings(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """The relative step delta (editable) and the sigma of TPCOST, each named."""
    first, last = _rows(est)
    delta, sigma = L.DELTA_CELL[1], L.SIGMA_CELL[1]
    ws[L.beside(delta)] = "delta"
    ws[delta] = est.budget.delta
    ws[delta].number_format = SCIENTIFIC
    editable(ws[delta])
    validate(ws, delta, 0, 0.5, "delta")
    define(wb, L.DELTA_NAME, L.UNCERTAINTY, delta)
    ws[L.SMOOTH_NOTE_CELL] = (
        "a block counted in whole strips is priced on them; each partial takes its counts "
        "smooth through them (the row under the model's copies, right; docs/model.md)"
    )
    ws[L.DELTA_NOTE_CELL] = (
        "the relative step: each input is stepped by delta·value (by delta where it is 0)"
    )
    ws[L.beside(sigma)] = "sigma of TPCOST"
    live(ws, sigma, f"=SQRT(SUM({L.UNC_TABLE.squared.span(first, last)}))", est.budget.sigma)
    ws[sigma].number_format = money_format(currency_of(ws))
    ws[sigma].font = HEADER_FONT
    define(wb, L.SIGMA_NAME, L.UNCERTAINTY, sigma)


def _input_row(
    ws: Worksheet,
    row: int,
    i: int,
    entry: InputValue,
    est: Estimate,
    stepped: dict[str, float],
    rank: int,
) -> None:
    """Input ``i``'s row of the error routine (``entry`` the scenario's): its value and sigma,
    the step, TPCOST stepped (the row's copy of the model, to the right), the partial, its
    term and share, and rank."""
    first, last = _rows(est)
    u = L.UNC_TABLE
    budget = est.budget
    c = budget.contributions[i]
    spec = input_spec(c.symbol)
    terms = u.squared.absolute_span(first, last)
    shares = u.share.absolute_span(first, last)
    money = money_format(currency_of(ws))
    name = spec.excel_name
    ws[u.input(row)] = spec.symbol
    value = entry.value
    live(ws, u.value(row), f"={name}", value)
    live(ws, u.sigma(row), f"={L.sigma_name(name)}", c.sigma)
    step = step_for(value, budget.delta)
    x, delta = u.value(row), L.DELTA_NAME
    live(ws, u.step(row), f"=IF({x}=0,{delta},{delta}*{x})", step)
    live(ws, u.stepped(row), f"={L.REEVAL_COLUMNS['TPCOST'](row)}", stepped["TPCOST"])
    live(ws, u.partial(row), f"=({u.stepped(row)}-{L.SMOOTH_TPCOST})/{u.step(row)}", c.partial)
    live(ws, u.term(row), f"={u.partial(row)}*{u.sigma(row)}", c.partial * c.sigma)
    live(ws, u.squared(row), f"={u.term(row)}^2", c.term)
    live(ws, u.share(row), f"=IF(SUM({terms})=0,0,100*{u.squared(row)}/SUM({terms}))", c.share)
    # a unique rank: larger shares first, shares within RANK_TOLERANCE a tie in input order
    live(
        ws,
        u.rank(row),
        rank_formula(shares, u.share.absolute(first), u.share(row), RANK_TOLERANCE),
        rank,
    )
    ws[u.label(row)] = spec.label
    ws[u.label(row)].alignment = Alignment(indent=1)  # clear of the rank beside it
    shown = table_format(spec.unit, value, currency_of(ws))  # a converted input read, not typed
    cents = money_format(currency_of(ws), cents=True)
    partial, term = magnitude_format(c.partial), magnitude_format(c.term)
    # a stated distribution's sd is computed: shown to its first digits, not the value's
    spread = shown if entry.spread.kind not in STATED else None
    spread = spread or magnitude_format(c.sigma)
    formats = (None, shown, spread, SCIENTIFIC, cents, partial, money, term, SHARE, "0")
    for column, fmt in zip(u.letters[: len(formats)], formats, strict=True):
        if fmt:
            ws[column(row)].number_format = fmt
    cells = {out: col(row) for out, col in L.REEVAL_COLUMNS.items()}
    cells.update(moved(est, name, f"({name}+{u.step.fixed_column(row)})"))
    _reevaluation(ws, row, L.REEVAL_FIRST_COL, cells, stepped, _smooth(est))


def _smooth_row(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """The model at the inputs with the block's counts smooth, below the stepped copies: where
    each partial starts (TPCOST itself on the paper's square); below it, what rounding up adds
    to each count there (core.model.continuous), under the count."""
    row = L.SMOOTH_ROW
    cells = {out: col(row) for out, col in L.REEVAL_COLUMNS.items()}
    _reevaluation(ws, row, L.REEVAL_FIRST_COL, cells, est.smooth_outputs(), _smooth(est))
    ws.cell(row=row + 1, column=L.REEVAL_FIRST_COL, value=L.SMOOTH_LABEL).font = HEADER_FONT
    shape = continuous(est.scenario.block.shape, est.scenario.job.values)
    offsets = (0.0, 0.0) if shape is None else shape.offsets
    ws.cell(row=L.SHIFT_ROW, column=L.REEVAL_FIRST_COL, value=L.SHIFT_LABEL).font = HEADER_FONT
    for (name, formula), offset in zip(SHIFTS.items(), offsets, strict=True):
        cell = L.REEVAL_COLUMNS[name.removesuffix("_SHIFT")](L.SHIFT_ROW)
        live(ws, cell, "=" + formula, offset).number_format = "0.000"
        define(wb, name, L.UNCERTAINTY, cell)


def _reevaluation(
    ws: Worksheet,
    row: int,
    first_col: int,
    cells: dict[str, str],
    outputs: dict[str, float],
    formulas: dict[str, str],
) -> None:
    """Row ``row``'s copy of the model from column ``first_col``: the formula table
    (``formulas``: the model, or its continuous form) with names replaced by ``cells`` (the
    row's own outputs, and its input moved); ``outputs``: the reference's values there. The
    other inputs are read through their names."""
    columns = L.block_columns(first_col)
    for spec in OUTPUTS:
        coord = columns[spec.excel_name](row)
        cell = live(ws, coord, retarget(formulas[spec.symbol], cells), outputs[spec.symbol])
        cell.number_format = number_format(spec.unit, outputs[spec.symbol], currency_of(ws))
        if re.fullmatch(r"0\.0+", cell.number_format) and len(cell.number_format) > 8:
            # a small ratio to many decimals (S: 0.00004007) fits its column, not ###
            ws.column_dimensions[columns[spec.excel_name]].width = len(cell.number_format) + 1


def _tornado_row(
    ws: Worksheet,
    row: int,
    spec: InputSpec,
    entry: InputValue,
    swing: Swing,
    rank: int,
    est: Estimate,
) -> None:
    """The input's band ends, TPCOST at each (two more copies of the model), the swing."""
    col = L.TORNADO_COLUMNS
    name = spec.excel_name
    low_x, high_x = col.low_input(row), col.high_input(row)
    spread = entry.spread
    live(ws, low_x, _band_end(spec, row, normal_cdf("-1"), spread), swing.low_input)
    live(ws, high_x, _band_end(spec, row, normal_cdf("1"), spread), swing.high_input)
    for end, first_col, x_column in (
        ("low", L.TORNADO_LOW_FIRST_COL, col.low_input),
        ("high", L.TORNADO_HIGH_FIRST_COL, col.high_input),
    ):
        columns = L.block_columns(first_col)
        cells = {k: v(row) for k, v in columns.items()}
        cells.update(moved(est, name, x_column.fixed_column(row)))
        outputs = est.outputs_with(spec.symbol, getattr(swing, f"{end}_input"))
        _reevaluation(ws, row, first_col, cells, outputs, model_formulas(_method(est)))
        tpcost = columns["TPCOST"](row)
        live(ws, col[f"TPCOST {end}"](row), f"={tpcost}", getattr(swing, end))
    low, high = col.tpcost_low(row), col.tpcost_high(row)
    live(ws, col.swing(row), f"=ABS({high}-{low})", swing.swing)
    swings = col.swing.absolute_span(*_rows(est))
    first, mine = col.swing.absolute(L.UNC_FIRST_ROW), col.swing(row)
    live(ws, col.rank(row), rank_formula(swings, first, mine, SWING_TOLERANCE), rank)
    fmt = input_format(spec.unit, entry.value, currency_of(ws))
    if fmt == FRACTION:  # computed, not typed: its digits, not a float's noise (0.2600000004)
        fmt = magnitude_format(swing.low_input)
    ws[low_x].number_format = ws[high_x].number_format = fmt
    for key in ("TPCOST low", "TPCOST high", "swing"):
        ws[col[key](row)].number_format = money_format(currency_of(ws))


def _sorted_shares(ws: Worksheet, est: Estimate) -> None:
    """The contribution table sorted by share, largest first: the share chart's data."""
    first, last = _rows(est)
    u, to = L.UNC_TABLE, L.SORTED_SHARES
    header(ws, first - 1, to.labels[:3], first_col=to.rank.index)
    header(ws, first - 1, to.labels[3:], first_col=to.label.index)
    symbols, shares = u.input.absolute_span(first, last), u.share.absolute_span(first, last)
    ranks, labels = u.rank.absolute_span(first, last), u.label.absolute_span(first, last)
    for k, c in enumerate(est.budget.ranked()):
        row = first + k
        ws[to.rank(row)] = k + 1
        pick = f"MATCH({to.rank(row)},{ranks},0)"
        live(ws, to.symbol(row), f"=INDEX({symbols},{pick})", c.symbol)
        live(ws, to.share(row), f"=INDEX({shares},{pick})", c.share)
        ws[to.share(row)].number_format = SHARE
        label = input_spec(c.symbol).label
        live(ws, to.label(row), f"=INDEX({labels},{pick})", label)


def _sorted_swings(ws: Worksheet, est: Estimate, swings: tuple[Swing, ...]) -> None:
    """The tornado sorted by swing, largest first: label, TPCOST's change at either end."""
    first, last = _rows(est)
    col, to = L.TORNADO_COLUMNS, L.TORNADO_SORTED
    header(ws, first - 1, to.labels, first_col=to.rank.index)
    ranks, labels = col.rank.absolute_span(first, last), L.LABEL_COL.absolute_span(first, last)
    lows = col.tpcost_low.absolute_span(first, last)
    highs = col.tpcost_high.absolute_span(first, last)
    money = money_format(currency_of(ws))
    for k, s in enumerate(ranked(swings)):
        row = first + k
        ws[to.rank(row)] = k + 1
        pick = f"MATCH({to.rank(row)},{ranks},0)"
        live(ws, to.label(row), f"=INDEX({labels},{pick})", input_spec(s.symbol).label)
        live(ws, to.low(row), f"=INDEX({lows},{pick})-TPCOST", s.low - est.tpcost)
        live(ws, to.high(row), f"=INDEX({highs},{pick})-TPCOST", s.high - est.tpcost)
        ws[to.low(row)].number_format = ws[to.high(row)].number_format = money


def _horizontal_bars(chart: BarChart, height: float, width: float) -> None:
    """Bars across, largest at the top, every input's label shown (small enough to fit)."""
    chart.type = "bar"
    chart.x_axis.scaling.orientation = "maxMin"  # first (largest) at the top
    chart.x_axis.delete = chart.y_axis.delete = False
    chart.x_axis.tickLblSkip = 1
    chart.x_axis.tickLblPos = "low"  # at the left edge, clear of bars either side of zero
    size = CharacterProperties(sz=900)  # 7 pt and more on paper
    chart.x_axis.txPr = RichText(
        p=[Paragraph(pPr=ParagraphProperties(defRPr=size), endParaRPr=size, r=[])]
    )
    chart.height, chart.width = height, width


def _share_chart(ws: Worksheet, shown: int) -> None:
    first = L.UNC_FIRST_ROW
    chart = BarChart()
    chart.title = f"Share of the variance (the linear routine): the {shown} largest"
    chart.y_axis.title = "% of the variance"
    chart.legend = None
    share = L.SORTED_SHARES.share.index
    chart.add_data(Reference(ws, min_col=share, min_row=first, max_row=first + shown - 1))
    text_categories(chart, ws, L.SORTED_SHARES.label, first, first + shown - 1)
    chart.series[0].graphicalProperties.solidFill = MC_COLOUR
    chart.gapWidth = 40
    _horizontal_bars(chart, L.UNC_CHART_CM, 13.5)
    ws.add_chart(chart, L.UNC_TABLE.input(L.UNC_CHART_ROW))


def _tornado_chart(ws: Worksheet, shown: int) -> None:
    first = L.UNC_FIRST_ROW
    to = L.TORNADO_SORTED
    chart = BarChart()
    chart.title = "Tornado: TPCOST, each input alone at its −1σ and +1σ"
    chart.y_axis.title = "change in TPCOST ($)"
    chart.y_axis.number_format = '"$"#,##0'
    for column, colour in ((to.low, MC_COLOUR), (to.high, HIGH_COLOUR)):
        data = Reference(ws, min_col=column.index, min_row=first - 1, max_row=first + shown - 1)
        chart.add_data(data, titles_from_data=True)
        chart.series[-1].graphicalProperties.solidFill = colour
    text_categories(chart, ws, to.label, first, first + shown - 1)
    chart.grouping = "clustered"
    chart.overlap = 100
    chart.gapWidth = 40
    chart.legend.position = "b"
    _horizontal_bars(chart, L.UNC_CHART_CM, 13)
    ws.add_chart(
        chart, L.UNC_TABLE.partial(L.UNC_CHART_ROW)
    )  # beside the share chart, inside the page
