"""Read a built workbook back: the scenario a user edited (inputs, metadata, the bid's
details) and the editable cells outside it (:class:`~.sheet_inputs.SheetInputs`).

The reader beside the writer: it reads the cells :mod:`.layout` names, as the sheet writers
write them. The round trip's return leg: ``photocost extract`` writes the scenario as a file,
``photocost build --from`` rebuilds a workbook from it, ``photocost verify`` checks a file at
its own inputs. The workbook comes from elsewhere: open it with
:func:`~photocost.boundary.open_workbook.load_untrusted`.
"""

from __future__ import annotations

import datetime
from collections.abc import Callable
from dataclasses import replace
from typing import Any

from openpyxl.workbook.workbook import Workbook

from ..core.catalogue import INPUT_SYMBOLS, INPUTS
from ..core.distributions import STATED
from ..core.errors import InputError, Problem
from ..project.bid_terms import BASIS_LABELS, DATE_FORMATS, contingency_spelled
from ..project.block import in_unit
from ..project.calibration_table import MAX_RECORD
from ..project.correlation_table import MAX_GROUPS
from ..project.scenario import Scenario, scenario_from_mapping
from ..project.units import UnitError, from_model_unit
from . import layout as L
from .alternates_sheet import alternate_files, alternate_plans
from .entered import entered_side_unit, entered_unit
from .scenario_text_sheet import scenario_text
from .sheet_inputs import SheetInputs

__all__ = [
    "scenario_from_tables",
    "scenario_from_workbook",
    "scenario_tables",
    "sheet_inputs_from_workbook",
    "typed_at",
]


#: Bid-sheet labels of the project's metadata, and their [project] keys
_META = {
    "project": "name",
    "client": "client",
    "client address": "client_address",
    "attention": "attention",
    "cost year": "cost_year",
    "notes": "notes",
}


def _cell(ws: Any, ref: str) -> Any:
    value = ws[ref].value
    return getattr(value, "text", value)  # an array formula as its text


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def scenario_from_workbook(wb: Workbook, origin: str) -> Scenario:
    """The scenario a built workbook holds now (validated like any scenario file)."""
    return scenario_from_tables(wb, scenario_tables(wb), origin)


def scenario_from_tables(wb: Workbook, tables: dict[str, Any], origin: str) -> Scenario:
    """The scenario of the tables :func:`scenario_tables` read from ``wb`` (perhaps with some
    of their values replaced), validated, with the text of its Scenario sheet."""
    scenario = scenario_from_mapping(tables, origin, _plans(wb))
    if L.SCENARIO_TEXT not in wb.sheetnames:  # a workbook from before the sheet
        return scenario
    return replace(scenario, text=scenario_text(wb[L.SCENARIO_TEXT]))


def _plans(wb: Workbook) -> Callable[[str], Scenario]:
    """The alternates' plans as the Alternates sheet keeps them (never a file beside it)."""
    kept = alternate_plans(wb)

    def plan(name: str) -> Scenario:
        found = kept[name]
        if isinstance(found, Problem):
            raise InputError([found], L.ALTERNATES)
        return found

    return plan


def scenario_tables(wb: Workbook) -> dict[str, Any]:
    """The workbook's editable cells as a scenario file's tables, unvalidated: what
    :func:`~photocost.project.scenario.scenario_from_mapping` reads."""
    ws = wb[L.INPUTS_SHEET]
    inputs = {spec.symbol: _entry(ws, L.input_row(i), spec.symbol) for i, spec in enumerate(INPUTS)}
    project: dict[str, Any] = {}
    bid: dict[str, Any] = {}
    bidder: dict[str, Any] = {}
    if L.PRICING in wb.sheetnames:
        sheet = wb[L.PRICING]
        meta = {label: _cell(sheet, L.bid_meta_cell(label)) for label in L.BID_META}
        for label, key in _META.items():
            if meta[label] not in (None, ""):
                project[key] = meta[label]
        for key in ("estimator", "currency"):
            if meta[key] not in (None, ""):
                bid[key] = str(meta[key])
        bid["date"] = _date(meta["date"])
        bid["date_format"] = _date_format(sheet[L.bid_meta_cell("date")].number_format)
        setting = {
            row: _cell(sheet, L.SETTING_COL(row))
            for row in (L.BASIS_ROW, L.PERCENTILE_ROW, L.SIGMAS_ROW, L.OVERHEAD_ROW, L.PROFIT_ROW)
        }
        bid["overhead"], bid["profit"] = setting[L.OVERHEAD_ROW], setting[L.PROFIT_ROW]
        mode = {label: mode for mode, label in BASIS_LABELS.items()}.get(
            setting[L.BASIS_ROW], "montecarlo"
        )
        bid["contingency"] = contingency_spelled(
            mode, setting[L.SIGMAS_ROW], setting[L.PERCENTILE_ROW]
        )
        _details(sheet, bid, bidder)
        if L.ALTERNATES in wb.sheetnames:
            bid["alternates"] = alternate_files(wb)
    if isinstance(project.get("cost_year"), float) and project["cost_year"].is_integer():
        project["cost_year"] = int(project["cost_year"])
    tables = {"project": project, "firm": bidder, "bid": bid, "inputs": inputs}
    correlation = _correlation(ws)
    if correlation:
        tables["correlation"] = correlation
    if L.CALIBRATION in wb.sheetnames:
        tables["calibration"] = _calibration(wb[L.CALIBRATION])
    control = _control(ws)
    if control:
        tables["control"] = control
    block = {k: _cell(ws, L.VALUE_COL(row)) for k, row in L.BLOCK_ROWS.items()}
    strips = block.pop("strips")  # the rule counts a block's strips; the square has none
    if any(v not in (None, "") for v in block.values()):
        tables["block"] = {k: _side(ws, k, v) for k, v in block.items() if v not in (None, "")}
        if strips not in (None, ""):
            tables["block"]["strips"] = strips
    return tables


def _entry(ws: Any, row: int, symbol: str) -> dict[str, Any]:
    """The input on ``row`` as a scenario's entry: value, sigma, distribution, source and
    note, in the unit its "as entered" cell shows it in."""
    entry: dict[str, Any] = {
        "value": _cell(ws, L.VALUE_COL(row)),
        "sigma": _cell(ws, L.SIGMA_COL(row)),
    }
    if symbol == "A" and _is_formula(entry["value"]):
        entry["value"] = _block_area(ws)  # the block's length × width, as the cell says
    numbers = _spread(ws, row, entry)
    source = _cell(ws, L.SOURCE_COL(row))
    note = _cell(ws, L.NOTE_COL(row))
    if source not in (None, ""):
        entry["source"] = source
    if note not in (None, ""):
        entry["note"] = note
    _in_unit(symbol, entry, numbers, entered_unit(ws[L.ENTERED_COL(row)].value))
    return entry


def _control(ws: Any) -> dict[str, Any]:
    """The ``[control]`` table of a workbook whose control is by GPS: its method and each of
    its inputs' rows (those the method has; none with the paper's control)."""
    if _cell(ws, L.INPUT_COLUMNS.name(L.CONTROL_METHOD_ROW)) != L.METHOD_NAME:
        return {}
    control: dict[str, Any] = {"method": _cell(ws, L.VALUE_COL(L.CONTROL_METHOD_ROW))}
    for symbol, row in L.CONTROL_ROWS.items():
        if _cell(ws, L.INPUT_COLUMNS.symbol(row)) == symbol:
            control[symbol] = _entry(ws, row, symbol)
    return control


def _is_formula(value: Any) -> bool:
    return isinstance(value, str) and value.startswith("=")


def _block_area(ws: Any) -> Any:
    """A's value in a workbook built with a block, whose A cell is the formula length ×
    width: the product of the two cells as they hold now (the formula text itself when they
    are not numbers, which the scenario refuses; a changed formula is verify's)."""
    length, width = (_cell(ws, L.VALUE_COL(L.BLOCK_ROWS[k])) for k in ("length", "width"))
    if _is_number(length) and _is_number(width):
        return float(length) * float(width)
    return _cell(ws, L.VALUE_COL(L.input_row(INPUT_SYMBOLS.index("A"))))


def _side(ws: Any, key: str, metres: Any) -> Any:
    """A block side as the scenario gives it: in the unit its "as entered" cell shows it in
    (``{ value = 20, unit = "mi" }``), else the cell's number of m as it is; with its sigma
    (and distribution) where the side is uncertain, an input of its own."""
    row = L.BLOCK_ROWS[key]
    entered = ws[L.ENTERED_COL(row)].value
    sigma = _cell(ws, L.SIGMA_COL(row))
    if sigma not in (None, ""):  # an uncertain side: read as an input is
        entry: dict[str, Any] = {"value": metres, "sigma": sigma}
        _in_unit(L.BLOCK_NAMES[key], entry, _spread(ws, row, entry), entered_unit(entered))
        return entry
    unit = entered_side_unit(entered)
    if unit is None or not _is_number(metres):
        return metres
    try:
        return {"value": in_unit(float(metres), unit), "unit": unit}
    except UnitError:
        return metres  # a unit that does not read: the side in m, as its cell holds it


def _in_unit(symbol: str, entry: dict[str, Any], numbers: tuple[str, ...], unit: Any) -> None:
    """``entry`` (the model's numbers) back in the ``unit`` it was typed in, which the
    scenario converts again; as it is without one."""
    sigma = entry.get("sigma", 0)
    if unit is None or not all(_is_number(x) for x in (entry["value"], sigma)):
        return
    try:
        entry["value"], sigma = from_model_unit(symbol, entry["value"], sigma, unit)
        if "sigma" in entry:
            entry["sigma"] = sigma
        for key in numbers:
            if _is_number(entry[key]):
                entry[key] = from_model_unit(symbol, entry[key], 0, unit)[0]
        entry["unit"] = unit
    except UnitError:  # a zero has no inverse: the model's own number; else refused
        if entry["value"] != 0:
            entry["unit"] = unit


def _spread(ws: Any, row: int, entry: dict[str, Any]) -> tuple[str, ...]:
    """The input's distribution into ``entry`` (nothing for the paper's normal); a stated
    distribution's sigma is its own, computed, so it is left out. Returns the numbers' keys."""
    kind = _cell(ws, L.SPREAD_COLUMNS["distribution"](row))
    if kind in (None, "", "normal"):
        return ()
    entry["distribution"] = kind
    if kind in STATED:
        del entry["sigma"]
    keys = []
    for key, label in L.SPREAD_LABELS.items():
        number = _cell(ws, L.SPREAD_COLUMNS[label](row))
        if number not in (None, ""):
            entry[key] = number
            keys.append(key)
    return tuple(keys)


def _correlation(ws: Any) -> dict[str, Any]:
    """The groups table: each group's name, inputs and rank correlation, as the scenario's
    ``[correlation]`` holds them (the inputs as the table lists them)."""
    groups: dict[str, Any] = {}
    for number in range(1, MAX_GROUPS + 1):
        row = L.correlation_row(number)
        name = _cell(ws, L.CORRELATION_COLUMNS.group(row))
        if name in (None, ""):
            break
        members = _cell(ws, L.CORRELATION_COLUMNS.inputs(row))
        inputs = [m.strip() for m in members.split(",")] if isinstance(members, str) else members
        groups[str(name)] = {
            "inputs": inputs,
            "rank": _cell(ws, L.CORRELATION_RANK_COL(row)),
        }
    return groups


def _calibration(ws: Any) -> dict[str, Any]:
    """The Calibration sheet's factors and their provenance, as ``[calibration]`` holds
    them inline (a profile's path is not kept: the factors are)."""
    c = L.CAL_COLUMNS
    factors: dict[str, Any] = {}
    for k in range(L.CAL_MAX_FACTORS):
        row = L.cal_factor_row(k)
        covers = _cell(ws, c["factor on"](row))
        if covers in (None, ""):
            break
        entry = {
            "median": _cell(ws, c["median"](row)),
            "log_sd": _cell(ws, c["log-sd"](row)),
            "jobs": _whole(_cell(ws, c["jobs"](row))),
        }
        years = [_whole(_cell(ws, c[key](row))) for key in ("first year", "last year")]
        if years != [None, None]:
            entry["years"] = years
        factors[str(covers)] = entry
    source = _cell(ws, L.CAL_SOURCE_CELL)
    found = {"source": "" if source is None else source, "factors": factors}
    record = _record(ws)
    if record:
        found["record"] = record
    return found


def _record(ws: Any) -> list[dict[str, Any]]:
    """The record's table: each job's id, year, percentiles, actual and where it fell."""
    c = L.CAL_RECORD_COLUMNS
    keys = {"job": "id", "year": "year", "P10": "p10", "P50": "p50", "P80": "p80"}
    keys.update({"P90": "p90", "actual": "actual", "fell at": "where"})
    jobs = []
    for k in range(MAX_RECORD + 1):  # one more than a record holds: refused if filled
        row = L.CAL_RECORD_TABLE_ROW + 1 + k
        if _cell(ws, c["job"](row)) in (None, ""):
            break
        job = {key: _cell(ws, c[label](row)) for label, key in keys.items()}
        job["year"] = _whole(job["year"])
        jobs.append(job)
    return jobs


def _whole(value: Any) -> Any:
    """A whole number as the scenario reads it (a spreadsheet may save 3 as 3.0)."""
    return int(value) if isinstance(value, float) and value.is_integer() else value


def _date(value: Any) -> Any:
    """A date cell as the scenario writes it: ISO text (a typed date), "" when empty."""
    if isinstance(value, datetime.datetime):
        return value.date().isoformat()
    if isinstance(value, datetime.date):
        return value.isoformat()
    return "" if value is None else value


def _date_format(number_format: str) -> str:
    """The scenario's name of a date cell's format (ISO for one it does not know)."""
    for name, (spelled, _) in DATE_FORMATS.items():
        if number_format.lower() == spelled:
            return name
    return "ISO"


def typed_at(key: str) -> tuple[str, str] | None:
    """Where a scenario's key (``project.cost_year``, ``bid.date``, ``firm.name``,
    ``block.length``: a problem's ``input``) is typed in the workbook, as (sheet, cell); None
    for a key no one cell holds."""
    table, _, name = key.partition(".")
    meta = {f"project.{k}": label for label, k in _META.items()}
    meta |= {f"bid.{k}": k for k in ("estimator", "currency", "date")}
    if key in meta:
        return L.PRICING, L.bid_meta_cell(meta[key])
    details = {k: label for label, k in L.BID_DETAILS.items()}
    if key in details:
        return L.PRICING, L.detail_cell(details[key])
    side, _, part = name.partition(".")  # an uncertain side's sigma or distribution number
    if key == "control.method":
        return L.INPUTS_SHEET, L.VALUE_COL(L.CONTROL_METHOD_ROW)
    rows = {**L.BLOCK_ROWS, **L.CONTROL_ROWS} if table in ("block", "control") else {}
    if side in rows and (table == "control") == (side in L.CONTROL_ROWS):
        row = rows[side]
        if part == "sigma":
            return L.INPUTS_SHEET, L.SIGMA_COL(row)
        if part in L.SPREAD_LABELS:
            return L.INPUTS_SHEET, L.SPREAD_COLUMNS[L.SPREAD_LABELS[part]](row)
        return L.INPUTS_SHEET, L.VALUE_COL(row)
    if key == "[block]":  # a rule between the block and A: at the block's first cell
        return L.INPUTS_SHEET, L.VALUE_COL(L.BLOCK_ROWS["length"])
    return None


def _details(sheet: Any, bid: dict[str, Any], bidder: dict[str, Any]) -> None:
    """The bid's details (Pricing sheet) into the ``[bid]`` and ``[firm]`` tables."""
    lists: dict[str, list[str]] = {"assumptions": [], "exclusions": []}
    for label, key in L.BID_DETAILS.items():
        value = _cell(sheet, L.detail_cell(label))
        table, name, *slot = key.split(".")
        if slot:
            if value not in (None, ""):
                lists[name].append(str(value))
        elif label in L.LAYOUT_DETAILS:
            bid[name] = value == "yes"
        elif table == "firm":
            bidder[name] = "" if value is None else value
        else:
            bid[name] = "" if value is None else value
    bid.update(lists)


def sheet_inputs_from_workbook(wb: Workbook, delta: float) -> SheetInputs | None:
    """The editable cells outside the scenario as the workbook holds them (the flight plan,
    the antenna figures, the GPS-savings baseline and rates; ``delta`` read by the caller), or
    None when one of them is not a number (or the baseline's kind not model or entered)."""
    flight, savings = wb[L.FLIGHT], wb[L.SAVINGS]

    def numbers(ws: Any, cells: list[str]) -> list[float] | None:
        values = [ws[cell].value for cell in cells]
        ok = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
        return [float(v) for v in values] if ok else None

    value, entered_col, rate = L.FLIGHT_VALUE_COL, L.SAVINGS_ENTERED_COL, L.SAVINGS_RATE_COL
    plan = numbers(flight, [value(row) for row in L.FLIGHT_INPUT_ROWS])
    antenna = numbers(flight, [value(row) for row in L.ANTENNA_INPUT_ROWS])
    entered_rows = range(L.SAVINGS_ENTERED_FIRST_ROW, L.SAVINGS_ENTERED_FIRST_ROW + 3)
    entered = numbers(savings, [entered_col(row) for row in entered_rows])
    rates = numbers(savings, [rate(L.SAVINGS_RATE_FIRST_ROW + k) for k in range(4)])
    baseline = savings[L.SAVINGS_BASELINE_CELL].value
    if plan is None or antenna is None or entered is None or rates is None:
        return None
    if baseline not in ("model", "entered"):
        return None
    return SheetInputs.from_cells(delta, plan, antenna, baseline, entered, rates)
