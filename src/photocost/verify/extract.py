"""Read a scenario back out of a workbook: the inputs a user edited, and the project metadata.

This is the round trip's return leg: ``photocost extract`` writes it as a scenario file, and
``photocost build --from`` rebuilds a workbook from it with the current generator.
"""

from __future__ import annotations

import datetime
import io
import json
import warnings
from pathlib import Path
from typing import Any

import openpyxl
from openpyxl.workbook.workbook import Workbook

from ..core.catalogue import INPUTS
from ..io.untrusted import WorkbookRefused, read_untrusted
from ..project.bid_terms import BASIS_LABELS, DATE_FORMATS
from ..project.scenario import Scenario, scenario_from_mapping
from ..workbook import layout as L
from ..workbook.sheet_inputs import SheetInputs

__all__ = [
    "load_untrusted",
    "scenario_from_workbook",
    "scenario_toml",
    "sheet_inputs_from_workbook",
    "workbook_from_bytes",
]

#: Bid-sheet labels of the project's metadata, and their [project] keys
_META = {"project": "name", "client": "client", "cost year": "cost_year", "notes": "notes"}


#: what openpyxl raises on a part that passed the checks but does not make a workbook (a bad
#: style or string index, an attribute of the wrong type, a part it cannot place, XML that
#: lxml refuses though it is well formed: a namespace that is not a URI)
_PARSE_ERRORS = (
    ValueError, KeyError, IndexError, TypeError, AttributeError, EOFError, SyntaxError,
)  # fmt: skip


def workbook_from_bytes(data: bytes, data_only: bool = False, shown: str = "workbook") -> Workbook:
    """Parse workbook bytes that :func:`~photocost.io.untrusted.read_untrusted` has checked;
    :class:`WorkbookRefused` when they do not make a workbook."""
    with warnings.catch_warnings():  # a file saved by Gnumeric has no default style: harmless
        warnings.filterwarnings("ignore", "Workbook contains no default style")
        try:
            return openpyxl.load_workbook(io.BytesIO(data), data_only=data_only)
        except _PARSE_ERRORS as error:
            kind = type(error).__name__
            raise WorkbookRefused(
                shown, f"cannot be read as a workbook ({kind}: {error})"
            ) from error


def load_untrusted(path: Path, data_only: bool = False) -> Workbook:
    """Open a workbook from elsewhere: checked first, parsed from memory, never written."""
    return workbook_from_bytes(read_untrusted(Path(path)), data_only, str(path))


def _cell(ws: Any, ref: str) -> Any:
    value = ws[ref].value
    return getattr(value, "text", value)  # an array formula as its text


def scenario_from_workbook(wb: Workbook, origin: str) -> Scenario:
    """The scenario a built workbook holds now (validated like any scenario file)."""
    ws = wb[L.INPUTS_SHEET]
    inputs: dict[str, Any] = {}
    for i, spec in enumerate(INPUTS):
        row = L.input_row(i)
        entry: dict[str, Any] = {
            "value": _cell(ws, f"{L.VALUE_COL}{row}"),
            "sigma": _cell(ws, f"{L.SIGMA_COL}{row}"),
        }
        source = _cell(ws, f"{L.SOURCE_COL}{row}")
        note = _cell(ws, f"{L.NOTE_COL}{row}")
        if source not in (None, ""):
            entry["source"] = source
        if note not in (None, ""):
            entry["note"] = note
        inputs[spec.symbol] = entry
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
            row: _cell(sheet, f"{L.SETTING_COL}{row}")
            for row in (L.BASIS_ROW, L.PERCENTILE_ROW, L.SIGMAS_ROW, L.OVERHEAD_ROW, L.PROFIT_ROW)
        }
        bid["overhead"], bid["profit"] = setting[L.OVERHEAD_ROW], setting[L.PROFIT_ROW]
        if setting[L.BASIS_ROW] == BASIS_LABELS["sigmas"]:
            bid["contingency"] = f"{setting[L.SIGMAS_ROW]} sigma"
        elif setting[L.BASIS_ROW] == BASIS_LABELS["normal"]:
            bid["contingency"] = f"P{setting[L.PERCENTILE_ROW]} normal"
        else:
            bid["contingency"] = f"P{setting[L.PERCENTILE_ROW]}"
        _details(sheet, bid, bidder)
    if isinstance(project.get("cost_year"), float) and project["cost_year"].is_integer():
        project["cost_year"] = int(project["cost_year"])
    tables = {"project": project, "firm": bidder, "bid": bid, "inputs": inputs}
    dimensions = {k: _cell(ws, f"{L.VALUE_COL}{row}") for k, row in L.BLOCK_ROWS.items()}
    if any(v not in (None, "") for v in dimensions.values()):
        tables["block"] = dimensions
    return scenario_from_mapping(tables, origin)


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


def _details(sheet: Any, bid: dict[str, Any], bidder: dict[str, Any]) -> None:
    """The bid's details (Pricing sheet) into the ``[bid]`` and ``[firm]`` tables."""
    lists: dict[str, list[str]] = {"assumptions": [], "exclusions": []}
    for label, key in L.BID_DETAILS.items():
        value = _cell(sheet, L.detail_cell(label))
        table, name, *slot = key.split(".")
        if slot:
            if value not in (None, ""):
                lists[name].append(str(value))
        elif name == "show_markups":
            bid[name] = value == "yes"
        elif table == "firm":
            bidder[name] = "" if value is None else value
        else:
            bid[name] = "" if value is None else value
    bid.update(lists)


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (tuple, list)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # a valid TOML basic string
    if isinstance(value, float):
        return repr(value)
    return str(value)


def scenario_toml(scenario: Scenario) -> str:
    """A scenario as a file in the shape of ``templates/*.toml``."""
    p = scenario.project
    lines = ["# photocost scenario, extracted from a workbook", "", "[project]"]
    lines.append(f"name = {_toml_value(p.name)}")
    lines.append(f"client = {_toml_value(p.client)}")
    if p.cost_year is not None:
        lines.append(f"cost_year = {p.cost_year}")
    lines.append(f"notes = {_toml_value(p.notes)}")
    for key, value in p.extra.items():
        if isinstance(value, (str, int, float)):
            lines.append(f"{key} = {_toml_value(value)}")
    lines += ["", "[firm]"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in vars(scenario.firm).items()]
    b = scenario.bid
    bid = {k: v for k, v in vars(b).items() if not k.startswith("contingency_")}
    bid["contingency"] = b.contingency_text
    lines += ["", "[bid]"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in bid.items()]
    if scenario.block.given:
        lines += ["", "[block]"]
        lines += [f"{k} = {_toml_value(v)}" for k, v in vars(scenario.block).items()]
    lines += ["", "[inputs]"]
    for spec in INPUTS:
        entry = scenario.inputs[spec.symbol]
        parts = [f"value = {_toml_value(entry.value)}", f"sigma = {_toml_value(entry.sigma)}"]
        if entry.source:
            parts.append(f"source = {_toml_value(entry.source)}")
        if entry.note:
            parts.append(f"note = {_toml_value(entry.note)}")
        lines.append(f"{spec.symbol} = {{ {', '.join(parts)} }}")
    return "\n".join(lines) + "\n"


def sheet_inputs_from_workbook(wb: Workbook, delta: float) -> SheetInputs | None:
    """The editable cells outside the scenario as the workbook holds them (the flight plan,
    the antenna figures, the GPS-savings baseline and rates; ``delta`` read by the caller), or
    None when one of them is not a number (or the baseline's kind not model or entered)."""
    flight, savings = wb[L.FLIGHT], wb[L.SAVINGS]

    def numbers(ws: Any, cells: list[str]) -> list[float] | None:
        values = [ws[cell].value for cell in cells]
        ok = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
        return [float(v) for v in values] if ok else None

    plan = numbers(flight, [f"B{row}" for row in L.FLIGHT_INPUT_ROWS])
    antenna = numbers(flight, [f"B{row}" for row in L.ANTENNA_INPUT_ROWS])
    entered = numbers(savings, [f"C{L.SAVINGS_ENTERED_FIRST_ROW + k}" for k in range(3)])
    rates = numbers(savings, [f"B{L.SAVINGS_RATE_FIRST_ROW + k}" for k in range(4)])
    baseline = savings[L.SAVINGS_BASELINE_CELL].value
    if plan is None or antenna is None or entered is None or rates is None:
        return None
    if baseline not in ("model", "entered"):
        return None
    return SheetInputs.from_cells(delta, plan, antenna, baseline, entered, rates)
