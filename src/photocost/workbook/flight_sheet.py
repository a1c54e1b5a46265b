"""The Flight plan sheet (HR-342 §4.5, spec ``gps-photogrammetry.md``), as live formulas: strips,
photos and flight lines for a rectangular project, the same geometry beside the cost model's
NPPC, the report's control plan, and the antenna-separation calculator.

The formulas are written here by hand; :mod:`photocost.gps.flightplan` is the Python encoding
they are tested against."""

from __future__ import annotations

import math

from openpyxl.styles import Alignment
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ..core.limits import LIMITS
from ..gps.flightplan import (
    FLIGHT_INPUTS,
    FlightPlan,
    control_plan,
    crossfield_geometry,
    flight_plan,
    inputs_for,
)
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import fixed, live
from .cells import define
from .layout import ANTENNA_ROW, CONTROL_FIRST_ROW, FLIGHT, FLIGHT_INPUT_FIRST_ROW
from .sheet_inputs import SheetInputs
from .style import (
    COUNT,
    editable,
    fit_rows,
    header,
    input_format,
    magnitude_format,
    printed,
    protect,
    title,
    validate,
    widths,
    wrapped,
)
from .text_fit import fit_row

__all__ = ["CROSSFIELD_ROWS", "FLIGHT_NAMES", "FLIGHT_ROWS", "flight_sheet"]

#: the column of the flight plan's values (its inputs and its results)
VALUE, _COL = L.FLIGHT_VALUE_COL, L.FLIGHT_COLUMNS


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


#: flight-plan result → (label, formula); ``{key}`` in a formula is that result's cell
_PLAN = {
    "F": ("ground side of one photo F = H/f·D, m", "=FP_H/FP_FOCAL*FP_D"),
    "scale": ("photo scale f/H", "=FP_FOCAL/FP_H"),
    "scale_words": ("photo scale", '="1:"&FIXED(FP_H/FP_FOCAL,0)'),
    "strips_exact": (
        "strips (W − F)/((1 − LO)·F) + 1, at least 1",
        "=MAX(1,(FP_W-{F})/((1-FP_LO)*{F})+1)",
    ),
    "strips": ("strips, whole (rounded up)", "=MAX(1,ROUNDUP(ROUND({strips_exact},9),0))"),
    "photos_per_strip_exact": ("photos per strip L/((1 − FO)·F) + 1", "=FP_L/((1-FP_FO)*{F})+1"),
    "photos_per_strip": (
        "photos per strip, whole (rounded up)",
        "=ROUNDUP(ROUND({photos_per_strip_exact},9),0)",
    ),
    "photos": ("photos in all", "={strips}*{photos_per_strip}"),
    "line_length": ("flight-line length (strips · L), m", "={strips}*FP_L"),
}

#: the cost model's own flight (67 %/67 %, photo side G): its outputs, the one count the
#: estimate, the Costs sheet and the bid's scope use
_CROSSFIELD = {
    "length": ("length flown along the flight lines LF, m", "=LF"),
    "width": ("width flown across them WF, m", "=WF"),
    "F": ("ground side of one photo G = 1.5·H, m", "=G"),
    "strips": ("strips (primary flight lines) NST", "=NST"),
    "photos_per_strip": ("photos per strip NPS", "=NPS"),
    "NPPC": ("photos of primary coverage NPPC = NPS · NST [4]", "=NPPC"),
    "line_length": ("flight-line length NST · LF, m", "={strips}*{length}"),
    "control_needed": (
        "ground control the report's plan needs for it (HR-342 §4.6; Checks)",
        "={}!{}".format(*L.QUANTITY_REFS["ground_control"]),
    ),
    "NSI": ("the scenario's existing control points NSI", "=NSI"),
    "NSJ": ("the scenario's new points NSJ", "=NSJ"),
}


def _rows(
    rows: dict[str, int], table: dict[str, tuple[str, str]]
) -> dict[str, tuple[int, str, str]]:
    """Each result's row (the layout's), label and formula, its references to the others
    made cells of the value column."""
    cells = {key: VALUE(row) for key, row in rows.items()}
    return {
        key: (rows[key], label, formula.format(**cells)) for key, (label, formula) in table.items()
    }


#: flight-plan result → (row, label, formula); written by hand, read by the harness
FLIGHT_ROWS = _rows(L.FLIGHT_PLAN_ROWS, _PLAN)
#: the cost model's geometry → (row, label, formula)
CROSSFIELD_ROWS = _rows(L.CROSSFIELD_ROWS, _CROSSFIELD)


def _inputs(ws: Worksheet, wb: Workbook, values: dict[str, float]) -> None:
    header(ws, FLIGHT_INPUT_FIRST_ROW - 1, _COL.labels)
    for k, (key, (meaning, unit, _, rule)) in enumerate(FLIGHT_INPUTS.items()):
        row = FLIGHT_INPUT_FIRST_ROW + k
        ws[_COL.what(row)] = key
        ws[VALUE(row)] = values[key]
        ws[VALUE(row)].number_format = input_format(unit, values[key])
        ws[_COL.unit(row)] = unit
        ws[_COL.unit(row)].alignment = Alignment(indent=1)  # clear of the number before it
        ws[_COL.meaning(row)] = f"{meaning}; {rule}"
        editable(ws[VALUE(row)])
        define(wb, FLIGHT_NAMES[key], FLIGHT, VALUE(row))
        if rule == "> 0":
            dv = DataValidation(type="decimal", operator="greaterThan", formula1="0")
        else:
            dv = DataValidation(type="custom", formula1=f"AND({VALUE(row)}>=0,{VALUE(row)}<1)")
        dv.error, dv.showErrorMessage = f"{key} ({meaning}) must be {rule}.", True
        dv.add(VALUE(row))
        ws.add_data_validation(dv)


def flight_sheet(wb: Workbook, ws: Worksheet, est: Estimate, sheet: SheetInputs) -> None:
    title(
        ws,
        "Flight plan, control plan and antenna separation (Iowa DOT HR-342, 1993)",
        "A free-standing plan: its yellow cells were filled when the workbook was built, from "
        "the project's block (or the paper's square of side √A) and the model's flying height H, "
        "with the job's one camera (the model's 150 mm lens: the bid's photo scale) and the "
        "report's 60 %/30 % overlaps, and they do not follow the Inputs "
        "sheet: edit them here. The cost model's own flight, the one the estimate prices, which "
        "follows the Inputs sheet, is below.",
    )
    wrapped(ws, L.SUBTITLE_CELL, _COL.meaning, 45)
    values = dict(sheet.flight) if sheet.flight is not None else inputs_for(est)
    _inputs(ws, wb, values)
    plan = _plan(ws, values)
    _crossfield(ws, est)
    _control(ws, plan, values)
    last = _antenna(ws, sheet)
    # narrow enough to print at 7 pt and more on a portrait page, the labels wrapped
    widths(ws, _COL)
    texts = (_COL.what, _COL.meaning)
    fit_rows(ws, texts, FLIGHT_INPUT_FIRST_ROW, last)
    fit_row(ws, L.SUBTITLE_CELL, _COL.meaning)  # at the narrower widths
    printed(ws, _COL.meaning(last))
    protect(ws)


def _results(ws: Worksheet, rows: dict[str, tuple[int, str, str]], values: dict) -> None:
    """Results one a row: label, formula and the reference's value."""
    for key, (row, label, formula) in rows.items():
        ws[_COL.what(row)] = label
        cell = live(ws, VALUE(row), formula, values[key])
        if not isinstance(values[key], str):
            cell.number_format = magnitude_format(values[key])


def _plan(ws: Worksheet, values: dict[str, float]) -> FlightPlan:
    """The flight plan of the inputs: photo side and scale, strips, photos, line length."""
    plan = flight_plan(values)
    plan_values = {key: getattr(plan, key, None) for key in FLIGHT_ROWS}
    plan_values["scale_words"] = f"1:{fixed(values['H'] / values['f'])}"  # as the bid writes it
    header(ws, min(L.FLIGHT_PLAN_ROWS.values()) - 1, ("the report's flight plan", "value"))
    _results(ws, FLIGHT_ROWS, plan_values)
    return plan


def _crossfield(ws: Worksheet, est: Estimate) -> None:
    """The cost model's own flight (its block, 67 % overlaps): the model's counts."""
    first = min(L.CROSSFIELD_ROWS.values())
    header(
        ws, first - 1, ("the cost model's flight (Crossfield: 67 % endlap and sidelap)", "value")
    )
    x = est.input_values()  # a control method's too: its ground control is its own
    needed = next(limit for limit in LIMITS if limit.code == "ground_control")
    geometry = crossfield_geometry(est.outputs)
    geometry.update(control_needed=needed.quantity(x, est.outputs), NSI=x["NSI"], NSJ=x["NSJ"])
    _results(ws, CROSSFIELD_ROWS, geometry)


def _control(ws: Worksheet, plan: FlightPlan, values: dict[str, float]) -> None:
    """The report's control plan (HR-342 §4.6) of the flight plan, conventional and with GPS."""
    counts = control_plan(plan.strips, plan.photos_per_strip, values["FO"], values["LO"])
    control = counts["strip"] + counts["block"]
    r = CONTROL_FIRST_ROW
    header(
        ws,
        r - 1,
        (
            "control plan (HR-342 §4.6) of the report's flight plan",
            "conventional",
            "with GPS",
            "rule",
        ),
    )
    photos = L.absolute(VALUE(L.FLIGHT_PLAN_ROWS["photos_per_strip"]))
    strips = L.absolute(VALUE(L.FLIGHT_PLAN_ROWS["strips"]))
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
            f"={strips}*({VALUE(r)}+{VALUE(r + 1)})",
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
        ws[_COL.what(row)] = label
        live(ws, VALUE(row), conventional, control[k].conventional).number_format = COUNT
        live(ws, _COL.unit(row), f"={VALUE(row)}" if gps == "same" else gps, control[k].gps)
        ws[_COL.unit(row)].number_format = COUNT
        ws[_COL.meaning(row)] = rule


def _antenna(ws: Worksheet, sheet: SheetInputs) -> int:
    """The antenna-separation calculator (HR-342 §4): its four figures editable; the last row."""
    a = ANTENNA_ROW
    header(ws, a - 1, ("antenna separation (HR-342 §6.6)", "value", "unit"))
    s_rel, s_ang, separation, arc_minutes = sheet.antenna
    cells = [
        ("relative accuracy of antenna positions s_rel", s_rel, "m", None),
        ("angular accuracy wanted s_ang", s_ang, "rad", None),
        ("antenna separation L = s_rel / s_ang", f"={VALUE(a)}/{VALUE(a + 1)}", "m", s_rel / s_ang),
        ("separation of a given installation L", separation, "m", None),
        ("its angular accuracy", arc_minutes, "arc-minutes", None),
        (
            "relative accuracy it needs s_rel = L · s_ang",
            f"={VALUE(a + 3)}*{VALUE(a + 4)}/60*PI()/180",
            "m",
            separation * arc_minutes / 60 * math.pi / 180,
        ),
    ]
    for k, (label, value, unit, result) in enumerate(cells):
        ws[_COL.what(a + k)], ws[_COL.unit(a + k)] = label, unit
        user = result is None
        if user:
            ws[VALUE(a + k)] = value
        else:
            live(ws, VALUE(a + k), value, result).number_format = magnitude_format(result)
        if user:
            editable(ws[VALUE(a + k)])
            validate(ws, VALUE(a + k), 0, None, label.split(" L")[0].split(" s_")[0])
    return a + len(cells) - 1
