"""The Calibration sheet's second page: the record of completed jobs the factors rest on.

What ``photocost calibrate`` scored (each job's estimate at its own inputs against its actual)
and the profile carries: one row per job with its P10, P50, P80, P90, actual and where the
actual fell among its estimate's trials; above them, the shares of jobs under their P50 and
P80, the bias (the geometric mean of actual ÷ P50) and the histogram of where the actuals fell,
each a live formula over the table; and two charts: the jobs against their estimates with each
estimate's P10-P90 as a bar, and the histogram (flat for calibrated estimates).
"""

from __future__ import annotations

import math

from openpyxl.chart import BarChart, Reference, ScatterChart, Series
from openpyxl.chart.data_source import NumDataSource, NumRef
from openpyxl.chart.error_bar import ErrorBars
from openpyxl.chart.shapes import GraphicalProperties
from openpyxl.drawing.line import LineProperties
from openpyxl.worksheet.worksheet import Worksheet

from ..core.calibration import PastJob
from . import layout as L
from .cached_values import live
from .style import CHART_BLUE, CHART_ORANGE, HEADER_FONT, currency_of, header, money_format

__all__ = ["record_section"]

_C = L.CAL_RECORD_COLUMNS
ACTUAL_COLOUR, BAR_COLOUR, LINE_COLOUR = CHART_BLUE, "9DB3CC", CHART_ORANGE


def _column(label: str, first: int, last: int) -> str:
    return _C[label].absolute_span(first, last)


def record_section(ws: Worksheet, record: tuple[PastJob, ...]) -> int:
    """The record's section (see the module's description); returns its last row."""
    first = L.CAL_RECORD_TABLE_ROW + 1
    last = first + len(record) - 1
    ws[_C.job(L.CAL_RECORD_ROW)] = (
        f"The record these factors rest on: {len(record)} completed jobs, each estimate at its "
        "own inputs (photocost calibrate)"
    )
    ws[_C.job(L.CAL_RECORD_ROW)].font = HEADER_FONT
    _table(ws, record, first)
    _summary(ws, record, first, last)
    _bins(ws, record, first, last)
    _charts(ws, first, last)
    return last


def _table(ws: Worksheet, record: tuple[PastJob, ...], first: int) -> None:
    header(ws, L.CAL_RECORD_TABLE_ROW, list(_C), numbers_from=1)
    money = money_format(currency_of(ws))
    for k, job in enumerate(record):
        row = first + k
        constants = {
            "job": job.id,
            "year": job.year,
            "P10": job.p10,
            "P50": job.p50,
            "P80": job.p80,
            "P90": job.p90,
            "actual": job.actual,
            "fell at": job.where,
        }
        for label, value in constants.items():
            ws[_C[label](row)] = value
        c = {label: column(row) for label, column in _C.items()}
        ratio = job.actual / job.p50
        live(ws, c["actual ÷ P50"], f"={c['actual']}/{c['P50']}", ratio).number_format = "0.000"
        live(ws, c["ln(actual ÷ P50)"], f"=LN({c['actual ÷ P50']})", math.log(ratio))
        ws[c["ln(actual ÷ P50)"]].number_format = "0.000"
        live(ws, c["bar below"], f"={c['P50']}-{c['P10']}", job.p50 - job.p10)
        live(ws, c["bar above"], f"={c['P90']}-{c['P50']}", job.p90 - job.p50)
        for label in ("P10", "P50", "P80", "P90", "actual", "bar below", "bar above"):
            ws[c[label]].number_format = money
        ws[c["fell at"]].number_format = "0%"


def _summary(ws: Worksheet, record: tuple[PastJob, ...], first: int, last: int) -> None:
    n = len(record)
    actual, jobs = _column("actual", first, last), L.cal_summary_cell("jobs")
    under = {p: sum(j.actual <= getattr(j, p) for j in record) / n for p in ("p50", "p80")}
    bias = math.exp(sum(math.log(j.actual / j.p50) for j in record) / n)
    rows = {
        "jobs": ("jobs in the record", f"=COUNT({actual})", n, "0"),
        "under P50": (
            "share of the jobs under their P50 (a true P50: 50 %)",
            f"=SUMPRODUCT(({actual}<={_column('P50', first, last)})*1)/{jobs}",
            under["p50"],
            "0.0%",
        ),
        "under P80": (
            "share of the jobs under their P80 (a true P80: 80 %)",
            f"=SUMPRODUCT(({actual}<={_column('P80', first, last)})*1)/{jobs}",
            under["p80"],
            "0.0%",
        ),
        "bias": (
            "bias: the geometric mean of actual ÷ P50 (1: none)",
            f"=EXP(AVERAGE({_column('ln(actual ÷ P50)', first, last)}))",
            bias,
            "0.000",
        ),
    }
    for what, (label, formula, value, shown) in rows.items():
        cell = L.cal_summary_cell(what)
        ws[_C.job(L.row_of(cell))] = label
        live(ws, cell, formula, value).number_format = shown


def _bins(ws: Worksheet, record: tuple[PastJob, ...], first: int, last: int) -> None:
    """Where the actuals fell, in tenths: from, to, the jobs (the last bin holds its top)."""
    fell = _column("fell at", first, last)
    bins = L.CAL_BIN_COLUMNS
    top = L.CAL_RECORD_ROW + 1
    header(ws, top, bins.labels, first_col=bins.start.index, numbers_from=0)
    for k in range(L.CAL_BINS):
        row = top + 1 + k
        low, high = k / L.CAL_BINS, (k + 1) / L.CAL_BINS
        start, end = bins.start(row), bins.end(row)
        ws[start], ws[end] = low, high
        below = "<=" if k == L.CAL_BINS - 1 else "<"
        n = sum(
            low <= j.where and (j.where <= high if below == "<=" else j.where < high)
            for j in record
        )
        live(ws, bins.count(row), f'=COUNTIFS({fell},">="&{start},{fell},"{below}"&{end})', n)
        ws[start].number_format = ws[end].number_format = "0%"


def _charts(ws: Worksheet, first: int, last: int) -> None:
    p50 = Reference(ws, min_col=_C.p50.index, min_row=first, max_row=last)
    actual = Reference(ws, min_col=_C.actual.index, min_row=first, max_row=last)
    jobs = ScatterChart()
    jobs.title = "Jobs against their estimates"
    jobs.style = 13
    series = Series(actual, p50, title="actual; bar: the estimate's P10 to P90")
    series.marker.symbol = "circle"
    series.marker.size = 6
    series.marker.graphicalProperties.solidFill = ACTUAL_COLOUR
    series.graphicalProperties.line.noFill = True
    where = f"'{ws.title}'!"
    bars = {
        k: NumDataSource(numRef=NumRef(f=where + _column(label, first, last)))
        for k, label in (("minus", "bar below"), ("plus", "bar above"))
    }
    series.errBars = ErrorBars(errDir="x", errBarType="both", errValType="cust", **bars)
    series.errBars.spPr = GraphicalProperties(ln=LineProperties(solidFill=BAR_COLOUR, w=19050))
    jobs.series.append(series)
    line = Series(actual, actual, title="actual = P50")
    line.marker.symbol = "none"
    line.graphicalProperties.line.solidFill = LINE_COLOUR
    jobs.series.append(line)
    jobs.x_axis.title, jobs.y_axis.title = "the estimate's P50", "actual direct cost"
    jobs.x_axis.number_format = jobs.y_axis.number_format = money_format(currency_of(ws))
    jobs.x_axis.delete = jobs.y_axis.delete = False
    jobs.legend.position = "b"
    jobs.height, jobs.width = 9, 13
    ws.add_chart(jobs, _C.job(L.CAL_RECORD_CHART_ROW))
    top, bins = L.CAL_RECORD_ROW + 1, L.CAL_BIN_COLUMNS
    fell = BarChart()
    fell.title = "Where the actuals fell"
    fell.add_data(
        Reference(ws, min_col=bins.count.index, min_row=top, max_row=top + L.CAL_BINS),
        titles_from_data=True,
    )
    starts = Reference(ws, min_col=bins.start.index, min_row=top + 1, max_row=top + L.CAL_BINS)
    fell.set_categories(starts)
    fell.series[0].graphicalProperties.solidFill = ACTUAL_COLOUR
    fell.gapWidth = 20
    fell.x_axis.title = "among the estimate's trials (flat if calibrated)"
    fell.y_axis.title = "jobs"
    fell.y_axis.majorUnit = 1
    fell.x_axis.delete = fell.y_axis.delete = False
    fell.legend = None
    fell.height, fell.width = 9, 10.5
    ws.add_chart(fell, _C.p80(L.CAL_RECORD_CHART_ROW))
