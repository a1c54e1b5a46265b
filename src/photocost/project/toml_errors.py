"""A TOML syntax error in plain words: what the line says, and what to write instead.

The TOML reader names the position of the first character it cannot read ("Unclosed inline
table (at line 38, column 20)"), which is right but says nothing to a surveyor who typed
``value = 250 km/h``. The usual mistakes are recognised on the offending line.
"""

from __future__ import annotations

import re

from ..core.catalogue import INPUT_SYMBOLS, input_spec

__all__ = ["explain"]

_POSITION = re.compile(r"\(at line (\d+), column (\d+)\)")
_NUMBER = r"-?\d[\d_]*(?:\.\d+)?(?:[eE][+-]?\d+)?"
#: ``250 km/h``, ``30km2``, ``15 %``: a number, then a unit
_WITH_UNIT = re.compile(rf"(?<![\w.])({_NUMBER})\s*([A-Za-z%°µ$€£][^,}}\]#\"]*?)\s*(?=[,}}\]#]|$)")
#: ``0,5``: a decimal comma
_COMMA = re.compile(r"(?<![\w.])(-?\d+),(\d+)(?![\d.])")
#: ``value = 1800 sigma = 180``: the next key of an inline table without the comma before it
_NO_COMMA = re.compile(rf"(\w+)\s*=\s*({_NUMBER}|\"[^\"]*\")\s+([A-Za-z_]\w*)\s*=")
#: ``name = Ada County``: text without quotes
_BARE = re.compile(r"^\s*([A-Za-z_][\w.-]*)\s*=\s*([A-Za-z][^\"'#]*?)\s*(?:#.*)?$")


def _symbol(line: str) -> str | None:
    key = line.split("=", 1)[0].strip()
    return key if key in INPUT_SYMBOLS else None


def _measures(symbol: str, unit: str) -> bool:
    """Whether ``unit`` is one the scenario's ``unit`` key converts for ``symbol``."""
    from .units import UnitError, to_model_unit

    try:
        to_model_unit(symbol, 1.0, 0.0, unit)
    except UnitError:
        return False
    return True


def explain(text: str, message: str) -> str:
    """The reader's ``message`` about ``text``, said as what to write instead where the
    mistake is a common one."""
    found = _POSITION.search(message)
    if found is None:
        return f"not valid TOML: {message}"
    number = int(found.group(1))
    lines = text.splitlines()
    line = lines[number - 1] if 0 < number <= len(lines) else ""
    where = f"line {number}: "
    value_part = line.split("=", 1)[1] if "=" in line else line
    symbol = _symbol(line)
    if m := _NO_COMMA.search(value_part):
        key, value, following = m.groups()
        return (
            f"{where}a comma is missing between {key} = {value} and {following} =: "
            f"separate them, {key} = {value}, {following} = …"
        )
    if (m := _WITH_UNIT.search(value_part)) and m.group(2).lower() not in ("true", "false"):
        number, unit = m.group(1), m.group(2).strip()
        typed = f"{where}{number} {unit} is a number with a unit: write the "
        if symbol:
            spec = input_spec(symbol)
            if _measures(symbol, unit):
                return f'{typed}number and its unit apart: value = {number}, unit = "{unit}"'
            return f"{typed}number alone, in the model's unit ({spec.unit} for {symbol})"
        key = line.split("=", 1)[0].strip() or "value"
        return f"{typed}number alone, e.g. {key} = {m.group(1)}"
    if m := _COMMA.search(value_part):
        return (
            f"{where}{m.group(0)} has a decimal comma: write a decimal point, "
            f"{m.group(1)}.{m.group(2)}"
        )
    if line.count('"') % 2 == 1:
        return f'{where}a text with no closing quote: end it with " on the same line'
    if m := _BARE.match(line):
        return f'{where}text must be in double quotes: {m.group(1)} = "{m.group(2)}"'
    return f"not valid TOML, {where}{message}"
