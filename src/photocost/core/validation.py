"""Validation of input values: what a physically meaningful input is, in words.

Shared by scenario files, the workbook round trip and the add-in's worksheet functions, which
all refuse bad inputs with one :class:`~photocost.core.errors.Problem` per input.
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping
from typing import Any

from .catalogue import GPS_INPUTS, INPUT_SYMBOLS, SIDES, input_spec
from .errors import InputError, Problem

__all__ = [
    "SIZE_ONCE",
    "brief",
    "check_sigma",
    "check_value",
    "checked_inputs",
    "control_character",
    "unknown_rule",
    "validate_inputs",
]


def validate_inputs(
    values: Mapping[str, Any], sigmas: Mapping[str, Any] | None = None
) -> list[Problem]:
    """Every problem with a set of input values (and sigmas): missing, unknown, out of range."""
    problems: list[Problem] = []
    for symbol in values:
        if symbol not in INPUT_SYMBOLS:
            problems.append(Problem(symbol, values[symbol], unknown_rule(symbol)))
    for symbol in INPUT_SYMBOLS:
        if symbol not in values:
            problems.append(Problem(symbol, None, "missing"))
            continue
        check_value(symbol, values[symbol], problems)
        if sigmas is not None:
            check_sigma(symbol, sigmas.get(symbol), problems)
    return problems


#: why A takes no sigma when a block's side has one (a rule between inputs: the scenario
#: refuses it, the add-in too, and verify puts it at A's sigma cell)
SIZE_ONCE = (
    "with the block's sides inputs of their own (a sigma, 0 too, or a distribution on its "
    "length or width), the block's size is uncertain through them: give A sigma = 0 (it "
    "would count twice)"
)


def checked_inputs(
    values: Mapping[str, Any], sigmas: Mapping[str, Any] | None = None, origin: str = ""
) -> tuple[dict[str, float], dict[str, float]]:
    """The inputs (and sigmas, zero if not given) as floats in catalogue order.

    Raises :class:`~photocost.core.errors.InputError` naming every problem at once.
    """
    problems = validate_inputs(values, sigmas)
    if problems:
        raise InputError(problems, origin)
    chosen = {s: float(values[s]) for s in INPUT_SYMBOLS}
    spread = {s: float(sigmas[s]) if sigmas is not None else 0.0 for s in INPUT_SYMBOLS}
    return chosen, spread


#: no input of a survey project reaches these, in its own unit (m², $, hours, km ...): a value
#: beyond them is a typing error, and near them the model's arithmetic loses its digits (the
#: error routine's step, delta times a value of 5e-324, is 0)
LIMITS_EXPONENT = 12
MAX_MAGNITUDE = 10.0**LIMITS_EXPONENT
MIN_POSITIVE = 10.0**-LIMITS_EXPONENT
#: in words a spreadsheet user reads (not Python's 1e+12)
LIMITS_RULE = f"at most 10^{LIMITS_EXPONENT} in size, and 0 or at least 10^-{LIMITS_EXPONENT}"


def check_value(symbol: str, raw: Any, problems: list[Problem]) -> float | None:
    spec = input_spec(symbol)
    value = _number(raw)
    if value is None:
        what = "missing" if raw is None else "not a number"
        problems.append(
            Problem(
                symbol,
                brief(raw),
                f"{what}: {spec.meaning} in {spec.unit}, {spec.rule}{_percent_hint(raw)}",
            )
        )
        return None
    if math.isnan(value):
        problems.append(
            Problem(symbol, value, f"to be filled in: {spec.meaning} in {spec.unit}, {spec.rule}")
        )
        return None
    if math.isinf(value):  # a number too large for a float (a 400-digit integer), or inf
        problems.append(
            Problem(symbol, brief(raw), f"outside the model's physical limits ({LIMITS_RULE})")
        )
        return None
    if not spec.admits(value):
        problems.append(Problem(symbol, value, f"{spec.rule} ({spec.meaning}, {spec.unit})"))
        return None
    if abs(value) > MAX_MAGNITUDE or (value != 0 and abs(value) < MIN_POSITIVE):
        problems.append(
            Problem(symbol, value, f"outside the model's physical limits ({LIMITS_RULE})")
        )
        return None
    return value


_PERCENT = re.compile(r"^\s*([-+]?[0-9]+(?:\.[0-9]+)?)\s*%\s*$")


def _percent_hint(raw: Any) -> str:
    """For a value typed as a percentage ("25 %"): how to write it (15 % → 0.15)."""
    found = _PERCENT.match(raw) if isinstance(raw, str) else None
    if found is None:
        return ""
    number = float(found.group(1))
    return f' ({number:g} % → {number / 100:g}, or {{ value = {number:g}, unit = "%" }})'


def check_sigma(symbol: str, raw: Any, problems: list[Problem]) -> float | None:
    sigma = _number(raw)
    if sigma is None:
        what = "missing" if raw is None else "not a number"
        problems.append(
            Problem(
                f"{symbol}.sigma",
                brief(raw),
                f"{what}: the 1-sigma uncertainty, in the input's unit, ≥ 0 (0 = known exactly)",
            )
        )
        return None
    if not math.isfinite(sigma) or sigma < 0 or sigma > MAX_MAGNITUDE:
        rule = f"must be a finite number ≥ 0 and at most {MAX_MAGNITUDE:g}"
        problems.append(Problem(f"{symbol}.sigma", sigma, rule))
        return None
    return sigma


def _number(raw: Any) -> float | None:
    """A float from an int or float (bools are not numbers here), else ``None``; an integer
    too large for a float is infinite (and then refused as such)."""
    if isinstance(raw, bool) or not isinstance(raw, (int, float)):
        return None
    try:
        return float(raw)
    except OverflowError:
        return math.inf


#: the table each input beyond the paper's 37 is given in
_TABLE_OF = {
    **{symbol: "block" for symbol in SIDES.values()},
    **{spec.symbol: "control" for spec in GPS_INPUTS},
}


def unknown_rule(symbol: str) -> str:
    if symbol in _TABLE_OF:
        return f"not one of the paper's 37: give it in [{_TABLE_OF[symbol]}]"
    close = difflib.get_close_matches(symbol.upper(), INPUT_SYMBOLS, n=1)
    hint = f" (did you mean {close[0]}?)" if close else ""
    return f"not an input of the model{hint}"


def brief(raw: Any) -> Any:
    """What to show of a wrong entry: tables shortened, everything else as it is."""
    if isinstance(raw, Mapping):
        return "{...}"
    if isinstance(raw, int) and not isinstance(raw, bool) and abs(raw) >= 10**16:
        try:
            digits = len(str(abs(raw)))
        except ValueError:  # more digits than Python converts: about as many as its bits say
            digits = int(abs(raw).bit_length() * math.log10(2)) + 1
        return f"an integer of {digits:,} digits"
    return raw


def control_character(text: str, one_line: bool = False) -> str | None:
    """Why ``text`` cannot go into a workbook or a terminal, if it holds a control character
    (XML 1.0 allows none but tab and line breaks, and ESC would drive the terminal);
    ``one_line`` text (a currency, a date) may not break lines either."""
    allowed = "" if one_line else "\t\n\r"
    for ch in text:
        if (ord(ch) < 32 and ch not in allowed) or ord(ch) == 127 or ch in "\ufffe\uffff":
            return f"holds the control character U+{ord(ch):04X}: write plain text"
    return None
