"""The Risk sheet: what the trials say about TPCOST, beside the normal approximation.

The seed (editable) and the trial count; the trials excluded for a broken limit of validity,
with the rule; TPCOST's mean, sd and P10/P50/P80/P90 over the kept trials (AVERAGE, STDEV,
PERCENTILE: the classic functions) next to the normal approximation's (TPCOST ± z·sigma); a
percentile of the user's choice; the share of the trials the normal P80 really covers. Two
native charts draw the difference: the S-curve (cumulative probability against cost) and a
histogram, each with the normal approximation drawn beside it.
"""

from __future__ import annotations

import math
from statistics import NormalDist

import numpy as np
from openpyxl.chart import BarChart, LineChart, Reference, ScatterChart, Series
from openpyxl.styles import Alignment
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.pagebreak import Break
from openpyxl.worksheet.worksheet import Worksheet

from ..core.hdr import MAX_SEED
from ..core.limits import MONUMENT_DAY_RULE
from ..core.montecarlo import MonteCarloResult
from ..project.contingency import RiskAnswers, require_priced
from ..project.estimate import Estimate
from . import layout as L
from .array_reads import volatile
from .cached_values import NOT_AVAILABLE, fixed, live
from .cells import define, priced_names
from .counted import COUNTED, counted_percentile, share_at_most, shown
from .risk_price import price_answers
from .risk_sensitivity import sensitivity_section
from .sheet_formulas import normal_cdf
from .style import (
    CHART_BLUE,
    CHART_ORANGE,
    HEADER_FONT,
    WRAP,
    currency_of,
    editable,
    header,
    money_format,
    printed,
    protect,
    title,
    widths,
    wrapped,
)

__all__ = ["risk_sheet"]

_T, _CURVE, _BINS = L.RISK_TABLE, L.RISK_CURVE_COLUMNS, L.RISK_BIN_COLUMNS

MC_COLOUR, NORMAL_COLOUR = CHART_BLUE, CHART_ORANGE
_Z = {"P10": "NORMSINV(0.1)", "P50": "0", "P80": "NORMSINV(0.8)", "P90": "NORMSINV(0.9)"}
_NORMAL = NormalDist()


def _normal_at(est: Estimate, p: float) -> float:
    """TPCOST at probability ``p`` by the normal approximation."""
    return est.total + (_NORMAL.inv_cdf(p) if p != 0.5 else 0.0) * est.sigma


def _statistics(ws: Worksheet, est: Estimate, mc: MonteCarloResult, percentile: float) -> None:
    money = money_format(currency_of(ws))
    kept = L.TRIAL_COST_NAME
    tpcost, sigma = priced_names(est)
    header(
        ws,
        L.RISK_STATS_FIRST_ROW - 1,
        (tpcost, "Monte Carlo", "normal approximation"),
        numbers_from=1,
    )
    for stat in L.RISK_STATS:
        row = L.row_of(L.risk_stat_cell(stat))
        ws[_T.what(row)] = stat
        if stat == "mean":
            live(ws, _T.trials(row), f"=AVERAGE({kept})", mc.mean)
            live(ws, _T.normal(row), f"={tpcost}", est.total)
        elif stat == "sd":
            live(ws, _T.trials(row), f"=STDEV({kept})", mc.sd)
            live(ws, _T.normal(row), f"={sigma}", est.sigma)
        else:
            p = int(stat[1:]) / 100
            live(
                ws,
                _T.trials(row),
                f"={counted_percentile(f'{p:g}')}",
                shown(mc.percentile(100 * p)),
            )
            live(ws, _T.normal(row), f"={tpcost}+{_Z[stat]}*{sigma}", _normal_at(est, p))
        ws[_T.trials(row)].number_format = ws[_T.normal(row)].number_format = money
    chosen, row = L.RISK_CHOSEN_P_CELL, L.RISK_CHOSEN_ROW
    ws[_T.what(L.row_of(chosen))] = "a percentile of your choice (1 to 99)"
    ws[chosen] = percentile
    editable(ws[chosen])
    dv = DataValidation(type="decimal", operator="between", formula1="1", formula2="99")
    dv.error, dv.errorTitle, dv.showErrorMessage = "A percentile is 1 to 99.", "percentile", True
    dv.add(chosen)
    ws.add_data_validation(dv)
    ws[_T.what(row)] = f"{tpcost} at that percentile"
    p = percentile / 100
    live(
        ws, _T.trials(row), f"={counted_percentile(f'{chosen}/100')}", shown(mc.percentile(100 * p))
    )
    live(ws, _T.normal(row), f"={tpcost}+NORMSINV({chosen}/100)*{sigma}", _normal_at(est, p))
    ws[_T.trials(row)].number_format = ws[_T.normal(row)].number_format = money
    cover = L.RISK_COVERAGE_CELL
    sentence = L.row_of(cover) + 1  # the coverage in words, across the page below it
    cur, m = L.bid_meta_ref("currency"), currency_of(ws)
    p80 = L.risk_stat_cell("P80", "C")
    normal_p80 = _normal_at(est, 0.8)
    covered = mc.share_at_most(normal_p80)
    ws[_T.what(L.row_of(cover))] = "share of the trials the normal P80 covers"
    live(ws, cover, f"={share_at_most(p80)}", covered)
    ws[cover].number_format = "0.0%"
    live(
        ws,
        _T.what(sentence),
        f'="The normal approximation\'s P80 of "&{cur}&FIXED({p80},0)&" covers "'
        f'&FIXED(100*{cover},1)&" % of the "&FIXED({COUNTED},0)&" trials; the trials\' '
        f'P80 is "&{cur}&FIXED({L.risk_stat_cell("P80")},0)&"."',
        NOT_AVAILABLE  # FIXED of a P80 among the unpriced trials: #N/A
        if math.isinf(mc.percentile(80))
        else f"The normal approximation's P80 of {m}{fixed(normal_p80)} covers "
        f"{fixed(100 * covered, 1)} % of the {fixed(mc.counted)} trials; the trials' P80 is "
        f"{m}{fixed(mc.percentile(80))}.",
    )
    ws[_T.what(sentence)].alignment = WRAP
    ws.merge_cells(_T.what(sentence).to(L.RISK_LAST_COL(sentence)))
    ws.row_dimensions[sentence].height = 30


def _curve_data(ws: Worksheet, est: Estimate, mc: MonteCarloResult) -> tuple[int, int]:
    """Percentiles of the trials and of the normal approximation (the S-curve's data)."""
    first = L.RISK_CURVE_FIRST_ROW
    tpcost, sigma = priced_names(est)
    header(ws, first - 1, _CURVE.labels, first_col=_CURVE.p.index, numbers_from=0)
    for k, p in enumerate(L.RISK_CURVE_PERCENTILES):
        row = first + k
        ws[_CURVE.p(row)] = p / 100
        live(
            ws,
            _CURVE.trials(row),
            f"={counted_percentile(_CURVE.p(row))}",
            shown(mc.percentile(p)),
        )
        live(
            ws,
            _CURVE.normal(row),
            f"=NORMINV({_CURVE.p(row)},{tpcost},{sigma})",
            _normal_at(est, p / 100),
        )
        ws[_CURVE.p(row)].number_format = "0%"
        ws[_CURVE.trials(row)].number_format = ws[_CURVE.normal(row)].number_format = money_format(
            currency_of(ws)
        )
    return first, first + len(L.RISK_CURVE_PERCENTILES) - 1


#: the histogram's ends: the priced trials' P1 and P99 (the S-curve's first and last)
_HISTOGRAM_ENDS = (L.RISK_CURVE_PERCENTILES[0], L.RISK_CURVE_PERCENTILES[-1])
#: a round bin width is one of these times a power of ten (10 rounds up to the next power)
_ROUND_STEPS = (1, 2, 2.5, 5)


def round_step(raw: float) -> float:
    """The round amount at or above ``raw``: 1, 2, 2.5 or 5 times a power of ten."""
    power = 10.0 ** math.floor(math.log10(raw))
    return power * next((m for m in _ROUND_STEPS if raw / power <= m), 10)


def _histogram_data(ws: Worksheet, est: Estimate, mc: MonteCarloResult) -> tuple[int, int]:
    """Bins between the trials' first and last curve percentile (P1, P99): the trials in each,
    and what the normal approximation expects there."""
    first = L.RISK_BIN_FIRST_ROW
    last = first + L.RISK_BINS - 1
    header(ws, first - 1, _BINS.labels, first_col=_BINS.low.index, numbers_from=0)
    # over the priced trials (an unpriced one has no cost to bin): their own P1 and P99
    ends = [f"PERCENTILE({L.TRIAL_COST_NAME},{p / 100:g})" for p in _HISTOGRAM_ENDS]
    raw = f"({ends[1]}-{ends[0]})/{L.RISK_BINS}"
    power = f"10^INT(LOG10({raw}))"
    width = L.absolute(L.RISK_BIN_WIDTH_CELL)
    p1, p99 = (float(v) for v in np.percentile(mc.outcomes, _HISTOGRAM_ENDS))
    step = round_step((p99 - p1) / L.RISK_BINS)
    ws[L.RISK_BIN_WIDTH_LABEL_CELL] = "bin width"
    nice = "".join(f"IF({raw}/{power}<={m:g},{m:g}," for m in _ROUND_STEPS) + "10" + ")" * 4
    live(ws, L.RISK_BIN_WIDTH_CELL, f"={power}*{nice}", step).number_format = money_format(
        currency_of(ws)
    )
    kept, n = L.TRIAL_COST_NAME, L.absolute(L.RISK_KEPT_CELL)
    tpcost, sigma = priced_names(est)
    low = math.floor(p1 / step) * step  # the first bin starts on a round amount
    outcomes = mc.outcomes
    for i in range(L.RISK_BINS):
        row = first + i
        start = low + i * step
        end = start + step
        count = int(np.count_nonzero(outcomes >= start) - np.count_nonzero(outcomes >= end))
        expected = mc.kept * (
            _NORMAL.cdf((end - est.total) / est.sigma)
            - _NORMAL.cdf((start - est.total) / est.sigma)
        )
        since, until = _BINS.low(row), _BINS.high(row)
        live(ws, since, f"=FLOOR({ends[0]},{width})+{i}*{width}", start)
        live(ws, until, f"={since}+{width}", end)
        live(
            ws,
            _BINS.trials(row),
            f'=COUNTIF({kept},">="&{since})-COUNTIF({kept},">="&{until})',
            count,
        )
        live(
            ws,
            _BINS.normal(row),
            f"={n}*({normal_cdf(f'({until}-{tpcost})/{sigma}')}"
            f"-{normal_cdf(f'({since}-{tpcost})/{sigma}')})",
            expected,
        )
        ws[since].number_format = ws[until].number_format = money_format(currency_of(ws))
        ws[_BINS.normal(row)].number_format = "0.0"
    return first, last


#: the S-curve's marks' colours
_MARK_COLOURS = ("C00000", "7030A0")


def _mark_names(tpcost: str) -> tuple[str, str]:
    """What the S-curve's marks are called in its legend."""
    return f"priced direct cost ({tpcost} + contingency)", "break-even at the bid's price"


def _marks(ws: Worksheet, answers: RiskAnswers, tpcost: str) -> None:
    """The marks' points: probability 0 and 1 at each amount (the answers' cells)."""
    money = money_format(currency_of(ws))
    for k, answer in enumerate(L.RISK_MARKS):
        row = L.RISK_MARK_FIRST_ROW + 2 * k
        ws[_CURVE.normal(row)] = _mark_names(tpcost)[k]
        for dy in (0, 1):
            ws[_CURVE.p(row + dy)] = dy
            amount = live(
                ws,
                _CURVE.trials(row + dy),
                f"={L.risk_answer_cell(answer)}",
                getattr(answers, answer),
            )
            amount.number_format = money


def _s_curve(ws: Worksheet, first: int, last: int, tpcost: str) -> None:
    chart = ScatterChart(scatterStyle="line")
    chart.title = f"S-curve of {tpcost}"
    chart.x_axis.title = f"{tpcost} ($)"
    chart.y_axis.title = "cumulative probability"
    probability = Reference(ws, min_col=9, min_row=first, max_row=last)
    for col, name, colour, dash in (
        (10, "trials", MC_COLOUR, "solid"),
        (11, "normal", NORMAL_COLOUR, "dash"),
    ):
        cost = Reference(ws, min_col=col, min_row=first, max_row=last)
        series = Series(probability, cost, title=name)  # cost across, probability up
        series.marker.symbol = "none"
        series.smooth = False
        series.graphicalProperties.line.solidFill = colour
        series.graphicalProperties.line.prstDash = dash
        series.graphicalProperties.line.width = 28575  # 2.25 pt
        chart.series.append(series)
    for k, (name, colour) in enumerate(zip(_mark_names(tpcost), _MARK_COLOURS, strict=True)):
        row = L.RISK_MARK_FIRST_ROW + 2 * k
        mark = Series(
            Reference(ws, min_col=9, min_row=row, max_row=row + 1),
            Reference(ws, min_col=10, min_row=row, max_row=row + 1),
            title=name,
        )
        mark.marker.symbol = "none"
        mark.graphicalProperties.line.solidFill = colour
        mark.graphicalProperties.line.prstDash = "sysDot"
        mark.graphicalProperties.line.width = 19050  # 1.5 pt
        chart.series.append(mark)
    chart.legend.position = "b"
    chart.x_axis.number_format = money_format(currency_of(ws))
    chart.y_axis.number_format = "0%"
    chart.y_axis.scaling.min, chart.y_axis.scaling.max = 0, 1
    chart.x_axis.delete = chart.y_axis.delete = False
    chart.height, chart.width = 9, 16
    ws.add_chart(chart, L.RISK_CURVE_CHART_CELL)


def _histogram(ws: Worksheet, first: int, last: int, tpcost: str) -> None:
    bars = BarChart()
    bars.title = f"Histogram of {tpcost}: trials and the normal"
    bars.add_data(Reference(ws, min_col=15, min_row=first - 1, max_row=last), titles_from_data=True)
    bars.set_categories(Reference(ws, min_col=13, min_row=first, max_row=last))
    bars.gapWidth = 10
    bars.series[0].graphicalProperties.solidFill = MC_COLOUR
    line = LineChart()
    line.add_data(Reference(ws, min_col=16, min_row=first - 1, max_row=last), titles_from_data=True)
    line.series[0].graphicalProperties.line.solidFill = NORMAL_COLOUR
    line.series[0].graphicalProperties.line.width = 28575
    line.series[0].smooth = False
    bars.legend.position = "b"
    bars.x_axis.number_format = money_format(currency_of(ws))
    bars.x_axis.title = f"{tpcost} from ($)"
    bars.y_axis.title = "trials"
    bars.x_axis.delete = bars.y_axis.delete = False
    bars += line
    bars.height, bars.width = 9, 16
    ws.add_chart(bars, L.RISK_HISTOGRAM_CELL)


def risk_sheet(
    wb: Workbook, ws: Worksheet, est: Estimate, percentile: float = L.RISK_CHOSEN_DEFAULT
) -> None:
    """The Risk sheet over the Trials sheet's trials (the estimate's Monte Carlo, its seed in
    the seed's cell), ``percentile`` the one of the user's choice."""
    mc = est.monte_carlo
    if mc is None:
        raise ValueError("the Risk sheet needs an estimate with Monte Carlo trials")
    require_priced(mc)
    trials = mc.n
    tpcost = priced_names(est)[0]
    title(
        ws,
        f"Risk: {tpcost} over the Monte Carlo trials, and the normal approximation",
        "The model is convex (photos go as 1/AE², measurement as 1/ROP), so the cost can "
        "have a long right tail that the normal approximation misses: compare the columns "
        "below. Edit the seed for another set of trials.",
    )
    ws[L.beside(L.RISK_SEED_CELL)] = "seed (0 to 99,999,999)"
    ws[L.RISK_SEED_CELL] = mc.seed
    editable(ws[L.RISK_SEED_CELL])
    dv = DataValidation(type="whole", operator="between", formula1="0", formula2=str(MAX_SEED))
    dv.error, dv.errorTitle, dv.showErrorMessage = (
        f"The seed is a whole number from 0 to {MAX_SEED:,}.",
        "seed",
        True,
    )
    dv.add(L.RISK_SEED_CELL)
    ws.add_data_validation(dv)
    define(wb, L.SEED_NAME, L.RISK, L.RISK_SEED_CELL)
    seed = L.SEED_NAME
    live(
        ws,
        L.RISK_SEED_USED_CELL,
        f"=IF(AND(ISNUMBER({seed}),{seed}>=0,{seed}<={MAX_SEED},{seed}=INT({seed})),{seed},NA())",
        mc.seed,
    ).number_format = '"seed used: "0'
    ws[L.RISK_SEED_USED_CELL].alignment = Alignment(horizontal="left", indent=1)  # off the seed
    define(wb, L.SEED_USED_NAME, L.RISK, L.RISK_SEED_USED_CELL)
    ws[L.beside(L.RISK_TRIALS_CELL)] = "trials (photocost build --trials N)"
    ws[L.RISK_TRIALS_CELL] = trials
    excluded = L.trial_range(L.EXCLUDED_COL, trials)
    ws[L.beside(L.RISK_EXCLUDED_CELL)] = "trials the model cannot price"
    live(ws, L.RISK_EXCLUDED_CELL, f"=SUM({volatile(L.TRIALS + '!' + excluded)})", mc.excluded)
    # the mean and sd are the priced trials'; a percentile among the unpriced is #N/A
    ws[L.RISK_EXCLUDED_NOTE_CELL] = f"where {MONUMENT_DAY_RULE}: each counts above every priced one"
    for cell in (L.SUBTITLE_CELL, L.RISK_EXCLUDED_NOTE_CELL):
        wrapped(ws, cell, L.RISK_LAST_COL, 30)
    ws[L.RISK_EXCLUDED_NOTE_CELL].alignment = Alignment(wrap_text=True, indent=1)
    ws[L.beside(L.RISK_KEPT_CELL)] = "trials priced"
    live(ws, L.RISK_KEPT_CELL, f"=COUNT({L.TRIAL_COST_NAME})", mc.kept)
    for cell in (L.RISK_TRIALS_CELL, L.RISK_EXCLUDED_CELL, L.RISK_KEPT_CELL):
        ws[cell].number_format = "#,##0"
        ws[cell].font = HEADER_FONT
    _statistics(ws, est, mc, percentile)
    answers = price_answers(ws, est)
    curve = _curve_data(ws, est, mc)
    _marks(ws, answers, tpcost)
    _s_curve(ws, *curve, tpcost)
    _histogram(ws, *_histogram_data(ws, est, mc), tpcost)
    sensitivity_section(ws, est)
    widths(ws, _T, _CURVE, _BINS)
    printed(ws, L.PRINTED_THROUGH[L.RISK])
    # page 1 the price's risk and its S-curve; page 2 the histogram and what moves the cost
    ws.row_breaks.append(Break(id=L.row_of(L.RISK_HISTOGRAM_CELL) - 1))
    protect(ws)
