"""The Risk sheet's "what moves the cost in the trials": the inputs of the largest rank
correlations with TPCOST over the trials (core.sensitivity), live from the Trials sheet, beside
each one's linear share of the paper's routine, and their chart.

The two measure different things, and the sheet says which is which: the share is the
paper's linear routine at the point (partial × sigma, each input alone), the rank correlation
is what the trials show (a skewed input's long side, inputs that move together).
"""

from __future__ import annotations

from openpyxl.chart import BarChart, Reference
from openpyxl.styles import Alignment
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import input_spec
from ..core.sensitivity import by_size, rank_correlations
from ..project.estimate import Estimate
from . import layout as L
from .address import Column, qualified, span
from .cached_values import live
from .priced import priced_inputs
from .style import CHART_BLUE, HEADER_FONT, SHARE, header, text_categories, wrapped

__all__ = ["sensitivity_section"]

BAR_COLOUR = CHART_BLUE
_C = L.RISK_SENSITIVITY_COLUMNS


def _row_range(row: int, inputs: int) -> str:
    """The Trials sheet's row ``row`` over the draws of the job's ``inputs`` inputs."""
    first, last = Column(L.SAMPLE_FIRST_COL), Column(L.SAMPLE_FIRST_COL + inputs - 1)
    return qualified(L.TRIALS, span(first.absolute(row), last.absolute(row)))


def sensitivity_section(ws: Worksheet, est: Estimate) -> None:
    """The table and its chart, from :data:`~.layout.RISK_SENSITIVITY_ROW`."""
    heading = L.RISK_SENSITIVITY_ROW
    trials = est.monte_carlo.n if est.monte_carlo else 0
    ws[_C.input(heading)] = "What moves the cost in the trials"
    ws[_C.input(heading)].font = HEADER_FONT
    ws[_C.input(heading + 1)] = (
        f"Each input's rank correlation with TPCOST over the {trials:,} trials (−1 to 1): "
        "what the trials show, skewed distributions and inputs that move together included. "
        "Beside it, the input's share of the variance in the paper's linear routine (the "
        "Uncertainty sheet), each input alone at the point."
    )
    wrapped(ws, _C.input(heading + 1), L.RISK_LAST_COL, 45)
    first = heading + 3
    header(ws, first - 1, _C.labels, numbers_from=1)
    rows, inputs = L.TRIAL_PARAM_ROWS, len(priced_inputs(est))
    order = _row_range(rows["order by size"], inputs)
    correlation = _row_range(rows["rank correlation with TPCOST"], inputs)
    shares, labels = (
        qualified(L.UNCERTAINTY, column.absolute_span(L.UNC_FIRST_ROW, L.unc_last_row(inputs)))
        for column in (L.SHARE_COL, L.LABEL_COL)
    )
    found = rank_correlations(est.trials(), est.scenario.job.sigmas)
    share = {c.symbol: c.share for c in est.budget.contributions}
    for k, symbol in enumerate(by_size(found)[: L.RISK_SENSITIVITY_INPUTS]):
        row = first + k
        pick = f"MATCH({k + 1},{order},0)"
        live(ws, _C.input(row), f"=INDEX({labels},{pick})", input_spec(symbol).label)
        ws[_C.input(row)].alignment = Alignment(indent=1)
        r = found[symbol]
        value = "" if r != r else r
        live(
            ws, _C.correlation(row), f"=INDEX({correlation},1,{pick})", value
        ).number_format = "0.00"
        live(ws, _C.share(row), f"=INDEX({shares},{pick})", share[symbol]).number_format = SHARE
    _chart(ws, first, first + L.RISK_SENSITIVITY_INPUTS - 1, trials)


def _chart(ws: Worksheet, first: int, last: int, trials: int) -> None:
    chart = BarChart()
    chart.type = "bar"
    chart.title = f"Rank correlation with TPCOST over the {trials:,} trials"
    chart.y_axis.title = "rank correlation (the trials; the shares above are linear)"
    chart.legend = None
    chart.add_data(Reference(ws, min_col=2, min_row=first, max_row=last))
    text_categories(chart, ws, "A", first, last)
    chart.series[0].graphicalProperties.solidFill = BAR_COLOUR
    chart.gapWidth = 40
    chart.x_axis.scaling.orientation = "maxMin"  # the largest on top, as the table
    chart.x_axis.tickLblPos = "low"  # the labels at the left edge, clear of negative bars
    chart.y_axis.scaling.min, chart.y_axis.scaling.max = -1, 1
    chart.y_axis.number_format = "0.0"
    chart.x_axis.delete = chart.y_axis.delete = False
    chart.height, chart.width = 9, 16
    ws.add_chart(chart, L.RISK_SENSITIVITY_CHART_CELL)
