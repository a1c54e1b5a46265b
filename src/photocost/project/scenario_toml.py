"""A scenario written back as a file in the shape of ``templates/*.toml``: the writer beside
the reader (:mod:`.scenario`), so that what one writes the other reads."""

from __future__ import annotations

import datetime
import json
from dataclasses import replace
from typing import Any

from ..core.calibration import PastJob
from ..core.catalogue import INPUTS, SIDES
from ..core.control import CONVENTIONAL
from ..core.distributions import NUMBERS, STATED
from .bid_terms import BidTerms, Firm
from .block import Block
from .control_table import Control
from .scenario import InputValue, Project, Scenario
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


def _block_value(block: Block, key: str) -> str:
    """A block side as typed: ``"20 mi"`` in its unit, a number of m without one."""
    value, unit = block.typed(key)
    return _toml_value(value) if getattr(block, f"{key}_unit") is None else f'"{value:.12g} {unit}"'


def _entry(symbol: str, entry: InputValue) -> str:
    """An input's inline table as a scenario gives it, in the unit it was typed in."""
    value, sigma, spread = entry.value, entry.sigma, entry.spread
    if entry.unit is not None:
        value, sigma = from_model_unit(symbol, value, sigma, entry.unit)
    parts = [f"value = {_toml_value(value)}"]
    if spread.kind not in STATED:  # a stated distribution's sigma is computed
        parts.append(f"sigma = {_toml_value(sigma)}")
    if not spread.is_normal:
        parts.append(f"distribution = {_toml_value(spread.kind)}")
        for key in NUMBERS:
            if getattr(spread, key) is not None:
                parts.append(f"{key} = {_toml_value(_typed(symbol, entry, key))}")
    if entry.unit is not None:
        parts.append(f"unit = {_toml_value(entry.unit)}")
    if entry.source:
        parts.append(f"source = {_toml_value(entry.source)}")
    if entry.note:
        parts.append(f"note = {_toml_value(entry.note)}")
    return f"{{ {', '.join(parts)} }}"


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
    if not b.alternates:  # none: the key left out, as a scenario written before it
        del bid["alternates"]
    lines += ["", "[bid]"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in bid.items()]
    if scenario.block.given:
        lines += ["", "[block]"]
        sides = scenario.sides
        uncertain = {s for s, e in sides.items() if e.sigma or not e.spread.is_normal}
        for key, symbol in SIDES.items():
            # a side of its own written as an input (an exact one too when neither is
            # uncertain, so that the sides stay inputs: their sigmas 0, to edit)
            side = sides.get(symbol)
            plain = side is None or (uncertain and symbol not in uncertain)
            value = _block_value(scenario.block, key) if plain else _entry(symbol, side)
            lines.append(f"{key} = {value}")
        lines.append(f"strips = {_toml_value(scenario.block.strips)}")
    lines += ["", "[inputs]"]
    lines += [
        f"{spec.symbol} = {_entry(spec.symbol, scenario.inputs[spec.symbol])}" for spec in INPUTS
    ]
    if scenario.correlation:
        lines += ["", "[correlation]"]
        for group in scenario.correlation:
            members = _toml_value(list(group.inputs))
            rank = _toml_value(group.rank)
            lines.append(f"{_toml_value(group.name)} = {{ inputs = {members}, rank = {rank} }}")
    lines += _calibration_lines(scenario)
    lines += _control_lines(scenario)
    return "\n".join(lines) + "\n"


def _control_lines(scenario: Scenario) -> list[str]:
    """``[control]``: the method and the inputs it prices (none: the paper's control)."""
    control = scenario.control
    if control.method == CONVENTIONAL and not control.given:
        return []
    lines = ["", "[control]", f"method = {_toml_value(control.method)}"]
    return lines + [f"{s} = {_entry(s, e)}" for s, e in control.inputs.items()]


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


def scenario_document(scenario: Scenario, template: str, origin: str = "") -> str:
    """The scenario written into ``template`` (a scenario file's text: the user's own, or
    ``templates/blank.toml``): the template's comments, layout and typed forms kept wherever
    its value still means the scenario's (``length = "20 mi"``, ``A = { value = 9490, unit =
    "acres" }``), each other value of :func:`scenario_toml` in its place, and a table the
    template lacks written before the table that follows it there (``[block]`` before
    ``[inputs]``), so the tables keep their order. A template's ``[calibration] profile``
    stays when the profile beside ``origin`` (where the file is written) gives the scenario's
    factors."""
    import tomlkit

    doc = tomlkit.parse(template)
    wanted = tomlkit.parse(scenario_toml(scenario)).unwrap()
    defaults = _defaults(scenario)
    missing = {}
    for name in [n for n in doc if n not in wanted]:
        del doc[name]  # a table the scenario does not have (the text is not the workbook's)
    for name, table in wanted.items():
        if name not in doc:
            said = {k: v for k, v in table.items() if defaults.get(name, {}).get(k, _NONE) != v}
            if said:  # a table of defaults only is left unsaid, as the template left it
                missing[name] = said
            continue
        if name == "calibration" and _same_profile(doc[name], scenario, origin):
            continue
        for key in [k for k in doc[name] if k not in table]:  # type: ignore[union-attr]
            del doc[name][key]  # type: ignore[union-attr]
        for key, value in table.items():
            if key in doc[name]:  # type: ignore[operator]
                item = doc[name][key]  # type: ignore[index]
                if (name, key) == ("inputs", "A") and _block_area_kept(
                    item, value, scenario, doc.get("block")
                ):
                    continue
                if not _means(item, value):
                    doc[name][key] = _inline(value)  # type: ignore[index]
            elif defaults.get(name, {}).get(key, _NONE) != value:  # a default is left unsaid
                doc[name][key] = _inline(value)  # type: ignore[index]
    text = tomlkit.dumps(doc)
    order = list(wanted)
    for name, table in missing.items():
        later = [t for t in order[order.index(name) + 1 :] if t in doc]
        rendered = tomlkit.dumps({name: {k: _inline(v) for k, v in table.items()}})
        text = _before_table(text, later[0] if later else None, rendered)
    return text


_NONE = object()


def _same_profile(table: Any, scenario: Scenario, origin: str) -> bool:
    """Whether a template's ``[calibration]`` names a profile, beside ``origin`` (a plain
    file name or a path below its folder), that gives the scenario's calibration."""
    from pathlib import PurePath

    from ..core.errors import Problem
    from .calibration_table import read_calibration

    raw = table.unwrap() if hasattr(table, "unwrap") else table
    profile = raw.get("profile") if isinstance(raw, dict) else None
    if not origin or not isinstance(profile, str):
        return False
    path = PurePath(profile)
    if path.is_absolute() or ".." in path.parts:  # the workbook's text names no other place
        return False
    problems: list[Problem] = []
    folder = str(PurePath(origin).parent)  # the file is not written yet: its folder
    return read_calibration(raw, folder, problems) == scenario.calibration and not problems


def _defaults(scenario: Scenario) -> dict[str, Any]:
    """What the reader takes for each key of [project], [firm], [bid] and [block] left out."""
    import tomlkit

    base = replace(
        scenario,
        project=Project(),
        firm=Firm(),
        bid=BidTerms(),
        block=replace(scenario.block, strips="whole"),
    )
    found = tomlkit.parse(scenario_toml(base)).unwrap()
    control = tomlkit.parse(
        scenario_toml(replace(scenario, control=Control(scenario.control.method)))
    ).unwrap()  # the method's defaults (HR-342's counts and cut), left unsaid where unsaid
    return {k: found.get(k, {}) for k in ("project", "firm", "bid")} | {
        "block": {"strips": "whole"},
        "control": control.get("control", {}),
    }


def _block_area_kept(item: Any, value: Any, scenario: Scenario, block: Any) -> bool:
    """Whether a template's A, with a block, still means the scenario's: the same but for a
    typed value the reader replaces by length × width (one within the block's tolerance),
    and the template's block (``block``) still the scenario's: a block edited in the
    workbook takes its area with it, so the file then says the area priced."""
    from ..core.errors import Problem
    from .block import block_area, read_block

    held = item.unwrap() if hasattr(item, "unwrap") else item
    if not scenario.block.given or not isinstance(held, dict) or not isinstance(value, dict):
        return False
    sides = read_block(block.unwrap() if hasattr(block, "unwrap") else block, [])
    if (sides.length, sides.width) != (scenario.block.length, scenario.block.width):
        return False
    problems: list[Problem] = []
    replaced = block_area(held, scenario.block, problems)
    return not problems and _means(replaced, {**value, "value": replaced.get("value")})


def _inline(value: Any) -> Any:
    """A table value written inline, on its key's line, as the templates write them."""
    import tomlkit

    if not isinstance(value, dict):
        return value
    entry = tomlkit.inline_table()
    entry.update(value)
    return entry


def _means(item: Any, value: Any) -> bool:
    """Whether a template's item holds ``value`` (a number typed 9490 means 9490.0; a truth
    value is not a number)."""
    held = item.unwrap() if hasattr(item, "unwrap") else item
    if isinstance(held, dict) and isinstance(value, dict):
        return held.keys() == value.keys() and all(_means(held[k], value[k]) for k in held)
    if isinstance(held, bool) or isinstance(value, bool):
        return held is value
    if isinstance(held, datetime.date):  # a TOML date, which the scenario holds as its text
        return held.isoformat() == value
    return bool(held == value)


def _before_table(text: str, header: str | None, table: str) -> str:
    """``table`` (a rendered TOML table) inserted in ``text`` before the line ``[header]``
    (at the end when there is none)."""
    import re

    found = header and re.search(rf"^\[{re.escape(header)}\][^\n]*$", text, re.M)
    if not found:
        return text.rstrip("\n") + "\n\n" + table
    return text[: found.start()] + table + "\n" + text[found.start() :]
