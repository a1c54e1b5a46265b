"""The GPS-era planning sheets (HR-342, spec ``gps-photogrammetry.md``), as live formulas.

*Flight plan*: strips, photos and flight lines for a rectangular project, the same geometry
beside the cost model's NPPC, the report's control plan, and the antenna-separation calculator.
*Camera*: paste a trajectory and exposure times, get camera positions by formulas.
*GPS savings*: the report's percentages applied to a baseline, with a native chart.
The formulas are written here by hand; :mod:`photocost.gps.flightplan`, :mod:`photocost.gps.camera`
and :mod:`photocost.gps.savings` are the Python encodings they are tested against.
"""

from __future__ import annotations

import math

from openpyxl.chart import BarChart, Reference
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ..gps.flightplan import (
    FLIGHT_INPUTS,
    control_plan,
    crossfield_geometry,
    flight_plan,
    inputs_for,
)
from ..gps.savings import BASELINE_PARTS, SCENARIOS, baseline_from_model, gps_savings
from ..project.estimate import Estimate
from .cached_values import fixed, live
from .cells import define
from .layout import (
    ANTENNA_ROW,
    CAMERA,
    CAMERA_FIRST_ROW,
    CONTROL_FIRST_ROW,
    FLIGHT,
    FLIGHT_INPUT_FIRST_ROW,
    SAVINGS,
    SAVINGS_BASELINE_CELL,
    SAVINGS_ENTERED_FIRST_ROW,
    SAVINGS_RATE_FIRST_ROW,
)
from .sheet_inputs import SheetInputs
from .style import (
    COUNT,
    WRAP,
    currency_of,
    editable,
    fit_rows,
    header,
    magnitude_format,
    money_format,
    printed,
    protect,
    text_categories,
    title,
    validate,
    widths,
)

__all__ = [
    "CAMERA",
    "CAMERA_EXPOSURES",
    "CAMERA_TRAJECTORY_ROWS",
    "FLIGHT",
    "FLIGHT_NAMES",
    "FLIGHT_ROWS",
    "SAVINGS",
    "camera_sheet",
    "flight_sheet",
    "savings_sheet",
]

#: flight-plan input → defined name
FLIGHT_NAMES = {
    "L": "FP_L",
    "W": "FP_W",
    "H": "FP_H",
    "f": "FP_FOCAL",
    "D": "FP_D",
    "FO": "FP_FO",
    "LO": "FP_LO",
}
#: flight-plan result → (row, label, formula); written by hand, read by the harness
FLIGHT_ROWS = {
    "F": (14, "ground side of one photo F = H/f·D, m", "=FP_H/FP_FOCAL*FP_D"),
    "scale": (15, "photo scale f/H", "=FP_FOCAL/FP_H"),
    "scale_words": (16, "photo scale", '="1 : "&ROUND(FP_H/FP_FOCAL,0)'),
    "strips_exact": (
        17,
        "strips (W − F)/((1 − LO)·F) + 1, at least 1",
        "=MAX(1,(FP_W-B14)/((1-FP_LO)*B14)+1)",
    ),
    "strips": (18, "strips, whole (rounded up)", "=MAX(1,ROUNDUP(ROUND(B17,9),0))"),
    "photos_per_strip_exact": (
        19,
        "photos per strip L/((1 − FO)·F) + 1",
        "=FP_L/((1-FP_FO)*B14)+1",
    ),
    "photos_per_strip": (20, "photos per strip, whole (rounded up)", "=ROUNDUP(ROUND(B19,9),0)"),
    "photos": (21, "photos in all", "=B18*B20"),
    "line_length": (22, "flight-line length (strips · L), m", "=B18*FP_L"),
}
#: the cost model's geometry (67 %/67 %, F = G) beside its NPPC
CROSSFIELD_ROWS = {
    "side": (26, "side of the cost model's (square) area √A, m", "=SQRT(A)"),
    "F": (27, "ground side of one photo G = 1.5·H, m", "=G"),
    "strips_exact": (
        28,
        "strips at 67 % sidelap (√A − G)/(0.33·G) + 1, at least 1",
        "=MAX(1,(B26-B27)/(0.33*B27)+1)",
    ),
    "photos_per_strip_exact": (
        29,
        "photos per strip at 67 % endlap √A/(0.33·G) + 1",
        "=B26/(0.33*B27)+1",
    ),
    "photos": (
        30,
        "photos, whole strips × whole photos",
        "=MAX(1,ROUNDUP(ROUND(B28,9),0))*ROUNDUP(ROUND(B29,9),0)",
    ),
    "NPPC": (31, "the cost model's primary-coverage photos NPPC [4]", "=NPPC"),
    "ratio": (32, "flight plan photos / NPPC", "=B30/B31"),
}
CAMERA_TRAJECTORY_ROWS = 2000
CAMERA_EXPOSURES = 100


def _inputs(ws: Worksheet, wb: Workbook, values: dict[str, float]) -> None:
    header(ws, FLIGHT_INPUT_FIRST_ROW - 1, ("input", "value", "unit", "meaning"))
    for k, (key, (meaning, unit, _, rule)) in enumerate(FLIGHT_INPUTS.items()):
        row = FLIGHT_INPUT_FIRST_ROW + k
        ws[f"A{row}"] = key
        ws[f"B{row}"] = values[key]
        ws[f"C{row}"] = unit
        ws[f"D{row}"] = f"{meaning}; {rule}"
        editable(ws[f"B{row}"])
        define(wb, FLIGHT_NAMES[key], FLIGHT, f"B{row}")
        if rule == "> 0":
            dv = DataValidation(type="decimal", operator="greaterThan", formula1="0")
        else:
            dv = DataValidation(type="custom", formula1=f"AND(B{row}>=0,B{row}<1)")
        dv.error, dv.showErrorMessage = f"{key} ({meaning}) must be {rule}.", True
        dv.add(f"B{row}")
        ws.add_data_validation(dv)


def flight_sheet(wb: Workbook, ws: Worksheet, est: Estimate, sheet: SheetInputs) -> None:
    title(
        ws,
        "Flight plan, control plan and antenna separation (Iowa DOT HR-342, 1993)",
        "Yellow cells are editable; they start from the project's block (its length and width, "
        "or the model's square of side √A) and the model's flying height H. Counts are whole "
        "numbers in practice: both are shown.",
    )
    defaults = dict(sheet.flight) if sheet.flight is not None else inputs_for(est)
    _inputs(ws, wb, defaults)
    plan = flight_plan(defaults)
    plan_values = {key: getattr(plan, key, None) for key in FLIGHT_ROWS}
    plan_values["scale_words"] = f"1 : {fixed(defaults['H'] / defaults['f']).replace(',', '')}"
    header(ws, 13, ("flight plan", "value"))
    for key, (row, label, formula) in FLIGHT_ROWS.items():
        ws[f"A{row}"] = label
        cell = live(ws, f"B{row}", formula, plan_values[key])
        if not isinstance(plan_values[key], str):
            cell.number_format = magnitude_format(plan_values[key])
    header(ws, 25, ("the cost model's geometry (Crossfield: 67 % endlap and sidelap)", "value"))
    geometry = crossfield_geometry(est.scenario.values()["A"], est.outputs["G"])
    geometry["NPPC"] = est.outputs["NPPC"]
    geometry["ratio"] = geometry["photos"] / geometry["NPPC"]
    for key, (row, label, formula) in CROSSFIELD_ROWS.items():
        ws[f"A{row}"] = label
        live(ws, f"B{row}", formula, geometry[key]).number_format = magnitude_format(geometry[key])
    counts = control_plan(plan.strips, plan.photos_per_strip, defaults["FO"], defaults["LO"])
    control = counts["strip"] + counts["block"]

    r = CONTROL_FIRST_ROW
    header(
        ws,
        r - 1,
        (
            "control plan (docs/spec/gps-photogrammetry.md §2), from the flight plan",
            "conventional",
            "with GPS",
            "rule",
        ),
    )
    photos, strips = "$B$20", "$B$18"
    rows = [
        (
            "strip: pass points common to 2 adjacent photos",
            f"=6*MAX({photos}-1,0)",
            "same",
            "6 per pair of adjacent photos",
        ),
        (
            "strip: pass points common to 3 adjacent photos",
            f"=3*MAX({photos}-2,0)",
            "same",
            "3 per 3 adjacent photos",
        ),
        (
            "strip: horizontal ground control",
            f"=4+2*INT({photos}/5)",
            "=0",
            "2 at the start, 2 at the end, 2 in every 5th photo; none with GPS camera positions",
        ),
        (
            "strip: vertical (height) ground control",
            f"=ROUNDUP({photos}/2,0)",
            "=1",
            "along the centre line in every other photo; at least 1 with GPS camera positions",
        ),
        (
            "block: pass points (the strip rules, every strip)",
            f"={strips}*(B{r}+B{r + 1})",
            "same",
            "as in each strip",
        ),
        (
            "block: tie points between adjacent strips",
            f"=3*MAX({photos}-1,0)*MAX({strips}-1,0)",
            "same",
            "3 per 2 adjacent models in 2 adjacent strips",
        ),
        (
            "block: ground control (horizontal and vertical)",
            "=4",
            "=IF(AND(FP_FO>=0.6,FP_LO>=0.6),0,6)",
            "4 at the corners; with GPS 6 GPS ground control points, none with GPS camera "
            "positions at 60 % forward and lateral overlap",
        ),
    ]
    for k, (label, conventional, gps, rule) in enumerate(rows):
        row = r + k
        ws[f"A{row}"] = label
        live(ws, f"B{row}", conventional, control[k].conventional).number_format = COUNT
        live(ws, f"C{row}", f"=B{row}" if gps == "same" else gps, control[k].gps)
        ws[f"C{row}"].number_format = COUNT
        ws[f"D{row}"] = rule

    a = ANTENNA_ROW
    header(ws, a - 1, ("antenna separation (docs/spec/gps-photogrammetry.md §4)", "value", "unit"))
    s_rel, s_ang, separation, arc_minutes = sheet.antenna
    cells = [
        ("relative accuracy of antenna positions s_rel", s_rel, "m", None),
        ("angular accuracy wanted s_ang", s_ang, "rad", None),
        ("antenna separation L = s_rel / s_ang", f"=B{a}/B{a + 1}", "m", s_rel / s_ang),
        ("separation of a given installation L", separation, "m", None),
        ("its angular accuracy", arc_minutes, "arc-minutes", None),
        (
            "relative accuracy it needs s_rel = L · s_ang",
            f"=B{a + 3}*B{a + 4}/60*PI()/180",
            "m",
            separation * arc_minutes / 60 * math.pi / 180,
        ),
    ]
    for k, (label, value, unit, result) in enumerate(cells):
        ws[f"A{a + k}"], ws[f"C{a + k}"] = label, unit
        user = result is None
        if user:
            ws[f"B{a + k}"] = value
        else:
            live(ws, f"B{a + k}", value, result).number_format = magnitude_format(result)
        if user:
            editable(ws[f"B{a + k}"])
            validate(ws, f"B{a + k}", 0, None, label.split(" L")[0].split(" s_")[0])
    widths(ws, A=58, B=14, C=13)
    fit_rows(ws, {"D": 50}, FLIGHT_INPUT_FIRST_ROW, a + len(cells) - 1)
    printed(ws, f"A1:D{a + len(cells) - 1}")
    protect(ws)


def camera_sheet(
    ws: Worksheet, epochs: int = CAMERA_TRAJECTORY_ROWS, exposures: int = CAMERA_EXPOSURES
) -> None:
    """Room for ``epochs`` trajectory rows and ``exposures`` exposure times."""
    first = CAMERA_FIRST_ROW
    last = first + epochs - 1
    title(
        ws,
        "Camera positions at exposure from airborne GPS (docs/spec/gps-photogrammetry.md §3)",
        f"Paste the antenna trajectory (time s, x, y, z; up to {CAMERA_TRAJECTORY_ROWS:,} "
        f"epochs, sorted, evenly spaced) in A-D and up to {CAMERA_EXPOSURES} exposure times "
        "in F; positions appear in G-I.",
    )
    ws["A3"], ws["B3"] = "interpolation: exact (the parabola through 3 epochs) or report", "exact"
    editable(ws["B3"])
    dv = DataValidation(type="list", formula1='"exact,report"', showErrorMessage=True)
    dv.error, dv.errorTitle = "The interpolation is exact or report.", "interpolation"
    dv.add("B3")
    ws.add_data_validation(dv)
    ws["A4"] = "antenna-to-camera offset dx, dy, dz (m)"
    for col in "BCD":
        ws[f"{col}4"] = 0.0
        editable(ws[f"{col}4"])
    ws["A5"] = "the report's variant takes V1 = (b − m)/h; the exact one (V1 + V2)/2"
    header(
        ws,
        first - 1,
        (
            "time",
            "x",
            "y",
            "z",
            "",
            "exposure",
            "camera x",
            "camera y",
            "camera z",
            "exact − report, m",
            "epoch",
            "dt",
        ),
    )
    for row in range(first, last + 1):
        for col in "ABCD":
            editable(ws[f"{col}{row}"])
    t = f"$A${first}:$A${last}"
    for k in range(exposures):
        row = first + k
        editable(ws[f"F{row}"])
        # the epoch at or before the exposure (b), counted from the top
        # no exposure time yet: every result of the row is blank
        live(ws, f"K{row}", f'=IF(F{row}="","",SUMPRODUCT(({t}<=F{row})*({t}<>"")))', "")
        live(ws, f"L{row}", f'=IF(K{row}="","",F{row}-INDEX({t},K{row}))', "")
        ok = f"AND(ISNUMBER(K{row}),K{row}>=2,ISNUMBER(INDEX({t},K{row}+1)))"
        for coord, src, offset in (("G", "B", "$B$4"), ("H", "C", "$C$4"), ("I", "D", "$D$4")):
            col = f"${src}${first}:${src}${last}"
            m, b, c = (f"INDEX({col},K{row}{d})" for d in ("-1", "", "+1"))
            h = f"(INDEX({t},K{row})-INDEX({t},K{row}-1))"
            v = f'IF($B$3="report",({b}-{m})/{h},({c}-{m})/(2*{h}))'
            a = f"(({c}-{b})/{h}-({b}-{m})/{h})/{h}"
            live(
                ws,
                f"{coord}{row}",
                f'=IF(F{row}="","",IF({ok},{b}+{v}*L{row}+0.5*{a}*L{row}^2+{offset},'
                f'"outside the trajectory"))',
                "",
            )
        # exact − report is a·h·dt/2 per coordinate
        parts = []
        for src in "BCD":
            col = f"${src}${first}:${src}${last}"
            m, b, c = (f"INDEX({col},K{row}{d})" for d in ("-1", "", "+1"))
            parts.append(f"(({c}-2*{b}+{m})/2*L{row}/(INDEX({t},K{row})-INDEX({t},K{row}-1)))^2")
        live(ws, f"J{row}", f'=IF(ISNUMBER(G{row}),SQRT({"+".join(parts)}),"")', "")
    widths(ws, A=14, B=14, C=14, D=12, E=2, F=12, G=14, H=14, I=12, J=16, K=7, L=10)
    ws.freeze_panes = f"A{first}"
    protect(ws)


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
