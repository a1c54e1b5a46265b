"""The GPS savings sheet (HR-342): the report's percentages applied to a baseline, with a native
chart.

The formulas are written here by hand; :mod:`photocost.core.savings` is the Python encoding
they are tested against."""

from __future__ import annotations

from dataclasses import dataclass

from openpyxl.chart import BarChart, Reference
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import GPS_SYMBOLS, OUTPUTS
from ..core.control import CONVENTIONAL
from ..core.model import evaluate
from ..core.savings import (
    BASELINE_OUTPUTS,
    BASELINE_PARTS,
    SCENARIOS,
    baseline_from_model,
    gps_savings,
)
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import live
from .formula_table import FORMULAS
from .sheet_formulas import retarget
from .sheet_inputs import SheetInputs
from .style import (
    CHART_BLUE,
    CHART_GREY,
    CHART_ORANGE,
    FRACTION,
    HEADER_FONT,
    WRAP,
    currency_of,
    editable,
    fit_rows,
    header,
    money_format,
    number_format,
    printed,
    protect,
    text_categories,
    title,
    validate,
    widths,
    wrapped,
)
from .text_fit import LINE_POINTS, fit_row

__all__ = ["savings_sheet"]

#: the rows of the entered baseline, of the report's rates, of the first scenario; the note
ENTERED_ROW, RATE_ROW = L.SAVINGS_ENTERED_FIRST_ROW, L.SAVINGS_RATE_FIRST_ROW
SCENARIO_ROW, NOTE_ROW = L.SAVINGS_SCENARIO_FIRST_ROW, L.SAVINGS_NOTE_ROW
#: the columns of the entered baseline and of the rates
ENTERED, RATE = L.SAVINGS_ENTERED_COL, L.SAVINGS_RATE_COL
_B, _S = L.SAVINGS_BASELINE_COLUMNS, L.SAVINGS_COLUMNS


def savings_sheet(ws: Worksheet, est: Estimate, sheet: SheetInputs) -> None:
    money = money_format(currency_of(ws))
    title(
        ws,
        "What GPS saves: the report's estimates applied to a baseline "
        "(Iowa DOT HR-342, its summary, §1 and §6.3)",
        "Planning percentages from Iowa DOT HR-342, not a cost model: each rate is editable.",
    )
    paper = _paper_copy(ws, est)
    baseline = _baseline(ws, est, sheet, money, paper)
    _rates(ws, sheet)
    _scenarios(ws, baseline, sheet, money)
    if paper is not None:
        _priced(ws, est, paper, money)
    _chart(ws)
    widths(ws, _S)  # a portrait page at 7 pt and more
    labels = (_S.scenario,)
    fit_rows(ws, labels, RATE_ROW - 1, SCENARIO_ROW + len(SCENARIOS) - 1)
    ws[_S.scenario(NOTE_ROW)].alignment = WRAP
    # the title wraps on the page, and the baseline's label in its cell (both ran over)
    wrapped(ws, L.TITLE_CELL, _S.saving, LINE_POINTS)
    fit_row(ws, L.TITLE_CELL, _S.saving)
    fit_rows(ws, labels, L.row_of(L.SAVINGS_BASELINE_CELL), L.row_of(L.SAVINGS_BASELINE_CELL))
    ws.row_dimensions[NOTE_ROW].height = 30
    printed(ws, L.PRINTED_THROUGH[L.SAVINGS])
    protect(ws)


@dataclass(frozen=True)
class _PaperCopy:
    """The same job with the paper's control, on the sheet: each output's cell, and its
    value by the reference."""

    cells: dict[str, str]
    outputs: dict[str, float]


def _paper_copy(ws: Worksheet, est: Estimate) -> _PaperCopy | None:
    """With a control method by GPS: the same job with the paper's control, a copy of the
    model (the formula table's, each output in its own cell, over the workbook's inputs),
    right of the page; each output's cell by name. None with the paper's control: the
    workbook's own model is the baseline."""
    if est.scenario.control.method == CONVENTIONAL:
        return None
    columns, first = L.SAVINGS_PAPER_COLUMNS, L.SAVINGS_PAPER_FIRST_ROW
    ws[columns.symbol(first - 2)] = (
        "the same job with the paper's control: the report's baseline, and what this "
        "workbook's model saves against (a copy of the model over the same inputs)"
    )
    ws[columns.symbol(first - 2)].font = HEADER_FONT
    header(ws, first - 1, columns.labels)
    cells = {spec.excel_name: columns.value(first + i) for i, spec in enumerate(OUTPUTS)}
    values = {s: v for s, v in est.input_values().items() if s not in GPS_SYMBOLS}
    outputs = evaluate(values, est.scenario.block.shape)
    for i, spec in enumerate(OUTPUTS):
        row = first + i
        ws[columns.symbol(row)] = spec.symbol
        value = float(outputs[spec.symbol])
        cell = live(ws, columns.value(row), retarget(FORMULAS[spec.symbol], cells), value)
        cell.number_format = number_format(spec.unit, value, currency_of(ws))
    widths(ws, columns)
    by_symbol = {spec.symbol: cells[spec.excel_name] for spec in OUTPUTS}
    return _PaperCopy(by_symbol, {s: float(v) for s, v in outputs.items()})


def _priced(ws: Worksheet, est: Estimate, paper: _PaperCopy, money: str) -> None:
    """The workbook's own plan (its method by GPS) priced through the model, by part, beside
    the report's scenarios: its saving against the same job with the paper's control."""
    row, method = L.SAVINGS_MODEL_ROW, est.scenario.control.method
    ws[_S.scenario(row)] = f"{method}: this workbook's model"
    y = est.outputs
    for column, part in zip(_S.letters[1:4], BASELINE_PARTS, strict=True):
        symbols = BASELINE_OUTPUTS[part]
        live(ws, column(row), "=" + "+".join(symbols), sum(y[s] for s in symbols))
        ws[column(row)].number_format = money
    live(ws, _S.total(row), "=TPCOST", y["TPCOST"]).number_format = money
    conventional = paper.outputs["TPCOST"]
    saving = live(
        ws, _S.saving(row), f"=1-TPCOST/{paper.cells['TPCOST']}", 1 - y["TPCOST"] / conventional
    )
    saving.number_format = "0.0%"
    ws[_S.scenario(row)].font = HEADER_FONT


def _baseline(
    ws: Worksheet,
    est: Estimate,
    sheet: SheetInputs,
    money: str,
    paper: _PaperCopy | None = None,
) -> dict[str, float]:
    """The baseline's kind (editable: model or entered), the model's and the entered figures
    (editable) and the one used, by part; returns the one used. ``paper``: with a control
    method by GPS, the model's figures are the same job's with the paper's control (the
    report's percentages are of a conventional job)."""
    base = L.SAVINGS_BASELINE_CELL
    ws[L.beside(base)] = (
        "baseline: model (this workbook's estimate) or entered"
        if paper is None
        else "baseline: model (this job with the paper's control, right) or entered"
    )
    ws[base] = sheet.baseline
    editable(ws[base])
    dv = DataValidation(type="list", formula1='"model,entered"', showErrorMessage=True)
    dv.error, dv.errorTitle = "The baseline is model or entered.", "baseline"
    dv.add(base)
    ws.add_data_validation(dv)
    header(ws, ENTERED_ROW - 1, _B.labels, numbers_from=1)
    cells = {} if paper is None else paper.cells  # else the workbook's own outputs, by name
    model = {
        part: "=" + "+".join(cells.get(s, s) for s in symbols)
        for part, symbols in BASELINE_OUTPUTS.items()
    }
    from_model = baseline_from_model(est.outputs if paper is None else paper.outputs)
    baseline = dict(sheet.entered) if sheet.baseline == "entered" else from_model
    for k, comp in enumerate(BASELINE_PARTS):
        row = ENTERED_ROW + k
        ws[_B.part(row)], ws[ENTERED(row)] = comp, sheet.entered[comp]
        live(ws, _B.model(row), model[comp], from_model[comp])
        live(
            ws,
            _B.used(row),
            f'=IF({L.absolute(base)}="entered",{_B.entered(row)},{_B.model(row)})',
            baseline[comp],
        )
        editable(ws[ENTERED(row)])
        validate(ws, ENTERED(row), 0, 1e12, f"the {comp} baseline")
        for column in (_B.model, _B.entered, _B.used):
            ws[column(row)].number_format = money
    ws[_B.part(NOTE_ROW)] = (
        "(entered: Iowa DOT's yearly spend in the report: photography $100,000, ground "
        "control $70,000, aerial triangulation $20,000)"
    )
    ws.merge_cells(_B.part(NOTE_ROW).to(_S.saving(NOTE_ROW)))
    return baseline


def _rates(ws: Worksheet, sheet: SheetInputs) -> None:
    """The report's four rates, editable."""
    rates = sheet.rates
    header(ws, RATE_ROW - 1, ("the report's estimate", "rate (0.25 = 25 %)"))
    labels = [
        ("GPS for ground control: cut of establishing control", rates.gps_control),
        ("airborne GPS: a further cut of ground control", rates.airborne_control),
        ("airborne GPS: cut of aerial triangulation", rates.airborne_triangulation),
        (
            "multi-antenna airborne GPS: a further cut of both (report: 25-50 %)",
            rates.multi_antenna,
        ),
    ]
    for k, (label, value) in enumerate(labels):
        row = RATE_ROW + k
        ws[_S.scenario(row)], ws[RATE(row)] = label, value
        ws[RATE(row)].number_format = FRACTION
        editable(ws[RATE(row)])
        validate(ws, RATE(row), 0, 1, "a rate")


def _scenarios(ws: Worksheet, baseline: dict[str, float], sheet: SheetInputs, money: str) -> None:
    """Each of the report's scenarios: the baseline less its cuts, by part, its total and
    saving."""
    header(ws, SCENARIO_ROW - 1, ("scenario", *BASELINE_PARTS, "total", "saving"), numbers_from=1)
    d6, d7, d8 = (_B.used.absolute(ENTERED_ROW + k) for k in range(3))
    gps, airborne, triangle_cut, multi = (RATE.absolute(RATE_ROW + k) for k in range(4))
    control = {
        SCENARIOS[0]: f"={d7}",
        SCENARIOS[1]: f"={d7}*(1-{gps})",
        SCENARIOS[2]: f"={d7}*(1-{gps})*(1-{airborne})",
        SCENARIOS[3]: f"={d7}*(1-{gps})*(1-{airborne})*(1-{multi})",
    }
    triangulation = {
        SCENARIOS[0]: f"={d8}",
        SCENARIOS[1]: f"={d8}",
        SCENARIOS[2]: f"={d8}*(1-{triangle_cut})",
        SCENARIOS[3]: f"={d8}*(1-{triangle_cut})*(1-{multi})",
    }
    costs = gps_savings(baseline, sheet.rates)
    conventional = sum(costs[SCENARIOS[0]].values())
    first_total = _S.total.absolute(SCENARIO_ROW)
    for k, name in enumerate(SCENARIOS):
        row = SCENARIO_ROW + k
        ws[_S.scenario(row)] = name
        photo, ground, triangle = (costs[name][part] for part in BASELINE_PARTS)
        live(ws, _S.photography(row), f"={d6}", photo)
        live(ws, _S.ground_control(row), control[name], ground)
        live(ws, _S.triangulation(row), triangulation[name], triangle)
        live(
            ws,
            _S.total(row),
            f"=SUM({_S.photography(row)}:{_S.triangulation(row)})",
            photo + ground + triangle,
        )
        live(
            ws,
            _S.saving(row),
            f"=1-{_S.total(row)}/{first_total}",
            1 - (photo + ground + triangle) / conventional,
        )
        for column in _S.letters[1:5]:  # the parts and the total
            ws[column(row)].number_format = money
        ws[_S.saving(row)].number_format = "0.0%"


def _chart(ws: Worksheet) -> None:
    """The scenarios' costs by part, stacked."""
    chart = BarChart()
    chart.type = "col"
    chart.grouping = "stacked"
    chart.overlap = 100
    chart.title = "Cost by scenario"
    chart.y_axis.title = "cost"
    chart.x_axis.delete = chart.y_axis.delete = False
    last = SCENARIO_ROW + len(SCENARIOS) - 1
    data = Reference(ws, min_col=2, max_col=4, min_row=SCENARIO_ROW - 1, max_row=last)
    chart.add_data(data, titles_from_data=True)
    for series, colour in zip(chart.series, (CHART_BLUE, CHART_ORANGE, CHART_GREY), strict=True):
        series.graphicalProperties.solidFill = colour
    text_categories(chart, ws, "A", SCENARIO_ROW, last)
    chart.height, chart.width = 9, 16
    ws.add_chart(chart, L.SAVINGS_CHART_CELL)
