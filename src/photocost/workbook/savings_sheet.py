"""The GPS savings sheet (HR-342): the report's percentages applied to a baseline, with a native
chart.

The formulas are written here by hand; :mod:`photocost.gps.savings` is the Python encoding
they are tested against."""

from __future__ import annotations

from openpyxl.chart import BarChart, Reference
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ..gps.savings import BASELINE_PARTS, SCENARIOS, baseline_from_model, gps_savings
from ..project.estimate import Estimate
from .cached_values import live
from .layout import SAVINGS_BASELINE_CELL, SAVINGS_ENTERED_FIRST_ROW, SAVINGS_RATE_FIRST_ROW
from .sheet_inputs import SheetInputs
from .style import (
    WRAP,
    currency_of,
    editable,
    fit_rows,
    header,
    money_format,
    printed,
    protect,
    text_categories,
    title,
    validate,
    widths,
)

__all__ = ["savings_sheet"]


def savings_sheet(ws: Worksheet, est: Estimate, sheet: SheetInputs) -> None:
    money = money_format(currency_of(ws))
    title(
        ws,
        "What GPS saves: the report's estimates applied to a baseline "
        "(docs/spec/gps-photogrammetry.md §5)",
        "Planning percentages from Iowa DOT HR-342, not a cost model: each rate is editable.",
    )
    base = SAVINGS_BASELINE_CELL
    ws["A4"], ws[base] = "baseline: model (this workbook's estimate) or entered", sheet.baseline
    editable(ws[base])
    dv = DataValidation(type="list", formula1='"model,entered"', showErrorMessage=True)
    dv.error, dv.errorTitle = "The baseline is model or entered.", "baseline"
    dv.add("B4")
    ws.add_data_validation(dv)
    header(ws, 5, ("baseline", "from the model", "entered", "used"))
    model = {
        "photography": "=CFT+TPHC",
        "ground control": "=TPTTC+TPTLC+TPTEC+PPLC+PMLC+PMEC+PMTC",
        "aerial triangulation": "=PMRAC",
    }
    from_model = baseline_from_model(est.outputs)
    baseline = dict(sheet.entered) if sheet.baseline == "entered" else from_model
    for k, comp in enumerate(BASELINE_PARTS):
        row = SAVINGS_ENTERED_FIRST_ROW + k
        ws[f"A{row}"], ws[f"C{row}"] = comp, sheet.entered[comp]
        live(ws, f"B{row}", model[comp], from_model[comp])
        live(ws, f"D{row}", f'=IF($B$4="entered",C{row},B{row})', baseline[comp])
        editable(ws[f"C{row}"])
        validate(ws, f"C{row}", 0, 1e12, f"the {comp} baseline")
        for col in "BCD":
            ws[f"{col}{row}"].number_format = money
    ws["A9"] = (
        "(entered: Iowa DOT's yearly spend in the report: photography $100,000, ground "
        "control $70,000, aerial triangulation $20,000)"
    )
    ws.merge_cells("A9:F9")
    rates = sheet.rates
    header(ws, 11, ("the report's estimate", "rate"))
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
        row = SAVINGS_RATE_FIRST_ROW + k
        ws[f"A{row}"], ws[f"B{row}"] = label, value
        ws[f"B{row}"].number_format = "0%"
        editable(ws[f"B{row}"])
        validate(ws, f"B{row}", 0, 1, "a rate")
    header(ws, 17, ("scenario", *BASELINE_PARTS, "total", "saving"))
    d6, d7, d8 = "$D$6", "$D$7", "$D$8"
    control = {
        SCENARIOS[0]: f"={d7}",
        SCENARIOS[1]: f"={d7}*(1-$B$12)",
        SCENARIOS[2]: f"={d7}*(1-$B$12)*(1-$B$13)",
        SCENARIOS[3]: f"={d7}*(1-$B$12)*(1-$B$13)*(1-$B$15)",
    }
    triangulation = {
        SCENARIOS[0]: f"={d8}",
        SCENARIOS[1]: f"={d8}",
        SCENARIOS[2]: f"={d8}*(1-$B$14)",
        SCENARIOS[3]: f"={d8}*(1-$B$14)*(1-$B$15)",
    }
    costs = gps_savings(baseline, rates)
    conventional = sum(costs[SCENARIOS[0]].values())
    for k, name in enumerate(SCENARIOS):
        row = 18 + k
        ws[f"A{row}"] = name
        photo, ground, triangle = (costs[name][part] for part in BASELINE_PARTS)
        live(ws, f"B{row}", f"={d6}", photo)
        live(ws, f"C{row}", control[name], ground)
        live(ws, f"D{row}", triangulation[name], triangle)
        live(ws, f"E{row}", f"=SUM(B{row}:D{row})", photo + ground + triangle)
        live(ws, f"F{row}", f"=1-E{row}/$E$18", 1 - (photo + ground + triangle) / conventional)
        for col in "BCDE":
            ws[f"{col}{row}"].number_format = money
        ws[f"F{row}"].number_format = "0.0%"
    chart = BarChart()
    chart.type = "col"
    chart.grouping = "stacked"
    chart.overlap = 100
    chart.title = "Cost by scenario"
    chart.y_axis.title = "cost"
    chart.x_axis.delete = chart.y_axis.delete = False
    data = Reference(ws, min_col=2, max_col=4, min_row=17, max_row=21)
    chart.add_data(data, titles_from_data=True)
    text_categories(chart, ws, "A", 18, 21)
    chart.height, chart.width = 9, 16
    ws.add_chart(chart, "A23")
    widths(ws, A=52, B=16, C=16, D=18, E=14, F=10)
    fit_rows(ws, {"A": 52}, 11, 21)
    ws["A9"].alignment = WRAP
    ws.row_dimensions[9].height = 30
    printed(ws, "A1:F41")
    protect(ws)
