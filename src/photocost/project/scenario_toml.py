"""A scenario written back as a file in the shape of ``templates/*.toml``: the writer beside
the reader (:mod:`.scenario`), so that what one writes the other reads."""

from __future__ import annotations

import json
from typing import Any

from ..core.calibration import PastJob
from ..core.catalogue import INPUTS
from ..core.distributions import STATED
from .scenario import InputValue, Scenario
from .units import from_model_unit

__all__ = ["scenario_document", "scenario_toml"]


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


def _typed(symbol: str, entry: InputValue, key: str) -> float:
    """A distribution's number in the unit the input was typed in."""
    number = getattr(entry.spread, key)
    return number if entry.unit is None else from_model_unit(symbol, number, 0, entry.unit)[0]


def scenario_toml(scenario: Scenario) -> str:
    """A scenario as a file in the shape of ``templates/*.toml``."""
    p = scenario.project
    lines = ["# photocost scenario, extracted from a workbook", "", "[project]"]
    lines.append(f"name = {_toml_value(p.name)}")
    lines.append(f"client = {_toml_value(p.client)}")
    if p.cost_year is not None:
        lines.append(f"cost_year = {p.cost_year}")
    lines.append(f"notes = {_toml_value(p.notes)}")
    lines.append(f"client_address = {_toml_value(p.client_address)}")
    lines.append(f"attention = {_toml_value(p.attention)}")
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
        value, sigma, spread = entry.value, entry.sigma, entry.spread
        if entry.unit is not None:
            value, sigma = from_model_unit(spec.symbol, value, sigma, entry.unit)
        parts = [f"value = {_toml_value(value)}"]
        if spread.kind not in STATED:  # a stated distribution's sigma is computed
            parts.append(f"sigma = {_toml_value(sigma)}")
        if not spread.is_normal:
            parts.append(f"distribution = {_toml_value(spread.kind)}")
            for key in ("min", "max", "p10", "p90"):
                if getattr(spread, key) is not None:
                    parts.append(f"{key} = {_toml_value(_typed(spec.symbol, entry, key))}")
        if entry.unit is not None:
            parts.append(f"unit = {_toml_value(entry.unit)}")
        if entry.source:
            parts.append(f"source = {_toml_value(entry.source)}")
        if entry.note:
            parts.append(f"note = {_toml_value(entry.note)}")
        lines.append(f"{spec.symbol} = {{ {', '.join(parts)} }}")
    if scenario.correlation:
        lines += ["", "[correlation]"]
        for group in scenario.correlation:
            members = _toml_value(list(group.inputs))
            rank = _toml_value(group.rank)
            lines.append(f"{_toml_value(group.name)} = {{ inputs = {members}, rank = {rank} }}")
    lines += _calibration_lines(scenario)
    return "\n".join(lines) + "\n"


def _calibration_lines(scenario: Scenario) -> list[str]:
    """``[calibration]`` with the factors inline (a profile's path read into them)."""
    calibration = scenario.calibration
    if calibration is None:
        return []
    lines = ["", "[calibration]", f"source = {_toml_value(calibration.source)}"]
    if calibration.record:
        lines.append("record = [")
        for job in calibration.record:
            keys = PastJob.__dataclass_fields__
            lines.append(
                "  { " + ", ".join(f"{k} = {_toml_value(getattr(job, k))}" for k in keys) + " },"
            )
        lines.append("]")
    lines += ["", "[calibration.factors]"]
    for f in calibration.factors:
        parts = [f"median = {_toml_value(f.median)}", f"log_sd = {_toml_value(f.log_sd)}"]
        parts.append(f"jobs = {f.jobs}")
        if f.years is not None:
            parts.append(f"years = {_toml_value(list(f.years))}")
        lines.append(f"{_toml_value(f.covers)} = {{ {', '.join(parts)} }}")
    return lines


def scenario_document(scenario: Scenario, template: str) -> str:
    """The scenario written into ``template`` (a scenario file's text, such as
    ``templates/blank.toml``): each value of :func:`scenario_toml` in its place, the template's
    comments and layout kept, a table the template lacks (``[block]``) added at its end."""
    import tomlkit

    doc = tomlkit.parse(template)
    for name, table in tomlkit.parse(scenario_toml(scenario)).unwrap().items():
        if name not in doc:
            doc[name] = tomlkit.table()
        for key, value in table.items():
            if isinstance(value, dict):
                entry = tomlkit.inline_table()
                entry.update(value)
                value = entry
            doc[name][key] = value  # type: ignore[index]
    return tomlkit.dumps(doc)
