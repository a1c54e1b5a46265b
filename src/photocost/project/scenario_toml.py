"""A scenario written back as a file in the shape of ``templates/*.toml``: the writer beside
the reader (:mod:`.scenario`), so that what one writes the other reads."""

from __future__ import annotations

import json
from typing import Any

from ..core.catalogue import INPUTS
from .scenario import Scenario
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
        value, sigma = entry.value, entry.sigma
        if entry.unit is not None:  # back in the unit it was typed in
            value, sigma = from_model_unit(spec.symbol, value, sigma, entry.unit)
        parts = [f"value = {_toml_value(value)}", f"sigma = {_toml_value(sigma)}"]
        if entry.unit is not None:
            parts.append(f"unit = {_toml_value(entry.unit)}")
        if entry.source:
            parts.append(f"source = {_toml_value(entry.source)}")
        if entry.note:
            parts.append(f"note = {_toml_value(entry.note)}")
        lines.append(f"{spec.symbol} = {{ {', '.join(parts)} }}")
    return "\n".join(lines) + "\n"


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
