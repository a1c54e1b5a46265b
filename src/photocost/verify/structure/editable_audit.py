"""The cells a user may edit: a valid value, never a formula.

The 74 input cells must hold a number in the input's valid range (the catalogue's rule); every
other editable cell (delta, the bid's markups and basis, the flight-plan and GPS-savings
inputs, the Risk sheet's seed and percentile) must satisfy the data validation the generator
put on it; a text cell (a note, the client's name) may hold any text but not a formula.
"""

from __future__ import annotations

import math
import re
from typing import Any

from openpyxl.formula import Tokenizer
from openpyxl.formula.tokenizer import Token, TokenizerError

from ...core.catalogue import INPUT_SYMBOLS, INPUTS
from ...core.validation import check_sigma, check_value
from ...project.correlation_table import MAX_GROUPS
from ...workbook import layout as L
from ...workbook.read import typed_at
from ..findings import Finding
from .cell_audit import cell_formula, editable_cells

__all__ = [
    "audit_editable",
    "audit_inputs",
    "audit_validations",
    "is_number",
    "validation_map",
]

_BOUNDS = {
    "between": lambda v, a, b: a <= v <= b,
    "notBetween": lambda v, a, b: not a <= v <= b,
    "equal": lambda v, a, b: v == a,
    "notEqual": lambda v, a, b: v != a,
    "greaterThan": lambda v, a, b: v > a,
    "greaterThanOrEqual": lambda v, a, b: v >= a,
    "lessThan": lambda v, a, b: v < a,
    "lessThanOrEqual": lambda v, a, b: v <= a,
}


def is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def validation_map(ws: Any) -> dict[str, Any]:
    """Each validated cell of the generator's sheet → its data validation."""
    found = {}
    for dv in ws.data_validations.dataValidation:
        for cell_range in dv.sqref.ranges:
            for row in ws.iter_rows(
                min_row=cell_range.min_row,
                max_row=cell_range.max_row,
                min_col=cell_range.min_col,
                max_col=cell_range.max_col,
            ):
                for cell in row:
                    found[cell.coordinate] = dv
    return found


def _rule(dv: Any) -> str:
    if dv.type == "list":
        return f"one of {dv.formula1.strip(chr(34))}"
    if dv.type == "custom":
        rule = _FRACTION.fullmatch(dv.formula1 or "")
        if rule is not None:
            return f"a number from {rule[2]} up to, not including, {rule[3]}"
    bounds = dv.formula1 if dv.formula2 is None else f"{dv.formula1} and {dv.formula2}"
    return f"{'a whole number' if dv.type == 'whole' else 'a number'} {dv.operator} {bounds}"


#: the generator's one custom rule outside the inputs: a fraction, ``AND(B10>=0,B10<1)``
_FRACTION = re.compile(r"AND\((\$?[A-Z]+\$?\d+)>=(-?[\d.]+),\1<(-?[\d.]+)\)")


def _admits(dv: Any, value: Any) -> bool | None:
    """Whether the validation admits ``value``; None for a kind this audit does not read."""
    if dv.type == "list":
        return isinstance(value, str) and value in dv.formula1.strip('"').split(",")
    if dv.type == "custom":  # the flight plan's overlaps: a number in [low, high)
        rule = _FRACTION.fullmatch(dv.formula1 or "")
        if rule is None:
            return None
        return is_number(value) and float(rule[2]) <= value < float(rule[3])
    if dv.type not in ("decimal", "whole"):
        return None
    if not is_number(value) or (dv.type == "whole" and not float(value).is_integer()):
        return False
    low = float(dv.formula1)
    high = float(dv.formula2) if dv.formula2 is not None else math.nan
    return _BOUNDS[dv.operator or "between"](value, low, high)


def audit_editable(sheet: str, want_ws: Any, got_ws: Any) -> list[Finding]:
    """Every editable cell of the generator's sheet, as the file holds it."""
    findings = []
    rules = validation_map(want_ws)
    for key in sorted(editable_cells(want_ws)):
        want = want_ws._cells[key]
        coord = want.coordinate
        got = got_ws._cells.get(key)
        value = got.value if got is not None else None
        formula = cell_formula(got) if got is not None else None
        what = f"{sheet} {coord} (editable)"
        if formula is not None:
            findings.append(Finding("input-formula", sheet, coord, what, "a value", formula))
            continue
        if sheet == L.INPUTS_SHEET and coord[0] in (L.VALUE_COL, L.SIGMA_COL):
            continue  # the inputs: audit_inputs, by the catalogue's rules
        dv = rules.get(coord)
        if dv is None or _admits(dv, value) in (True, None):
            continue
        if value in (None, "") and want.value in (None, ""):
            continue  # an optional cell (the block's length) left empty, as built
        kind = "input-range" if is_number(value) or dv.type == "list" else "input-text"
        findings.append(Finding(kind, sheet, coord, what, _rule(dv), value))
    return findings


def _bound(formula: Any) -> tuple[Any, ...]:
    """A validation's formula as compared: its tokens, each number as a number (``1e-12`` and
    ``0.000000000001`` alike, as Gnumeric and the generator spell it), names and functions in
    capitals, without the leading ``=`` or spaces; a formula that does not read (a stray
    quote) as its text, unlike any the generator writes."""
    text = "" if formula is None else str(formula).strip().removeprefix("=")
    if not text:
        return ()
    try:
        items = Tokenizer("=" + text).items
    except (TokenizerError, IndexError):  # openpyxl's tokenizer on unbalanced input
        return ("not a formula", text)
    tokens = []
    for token in items:
        if token.type == Token.WSPACE:
            continue
        if token.type == Token.OPERAND and token.subtype == Token.NUMBER:
            tokens.append(float(token.value))
        elif token.type == Token.OPERAND and token.subtype == Token.TEXT:
            tokens.append(token.value)  # a list's items, as written
        else:
            tokens.append(token.value.upper())
    return tuple(tokens)


def _accepts(dv: Any) -> tuple[Any, ...]:
    """What decides which values a validation lets in: its type, its rule (operator and
    bounds; a list's items; a custom formula alone, whatever operator a program writes beside
    it; a second bound only for between, LibreOffice writing 0 for the others), and whether a
    wrong entry is refused (error style stop, the error shown)."""
    kind = dv.type or "any"
    rule: tuple[Any, ...] = (_bound(dv.formula1),)
    if kind not in ("custom", "list"):
        operator = dv.operator or "between"  # a second bound only where it has one
        second = _bound(dv.formula2) if operator in ("between", "notBetween") else ()
        rule = (operator, _bound(dv.formula1), second)
    return (kind, *rule, dv.errorStyle or "stop", bool(dv.showErrorMessage))


def audit_validations(sheet: str, want_ws: Any, got_ws: Any) -> list[Finding]:
    """Each validation the generator writes, as the file holds it on the same cell: the same
    rule, refused the same way (a removed one: the presentation audit's)."""
    findings = []
    found = validation_map(got_ws)
    reported = set()
    for cell, dv in validation_map(want_ws).items():
        got = found.get(cell)
        if got is None or _accepts(got) == _accepts(dv) or id(got) in reported:
            continue
        reported.add(id(got))  # one finding per changed validation, at its first cell
        findings.append(
            Finding(
                "validation-changed",
                sheet,
                cell,
                f"{sheet} {cell} data validation",
                _rule(dv),
                _rule(got) if got.type else "any value",
            )
        )
    return findings


#: an input's editable numbers: the column each is in, and the check of its own range
_OWN = {"value": (L.VALUE_COL, check_value), "sigma": (L.SIGMA_COL, check_sigma)}


def _own_check(ws: Any, symbol: str, label: str) -> tuple[str, bool | None]:
    """Input ``symbol``'s ``label`` cell ("value", "sigma") and whether its own range check
    refuses what it holds (None for a formula there: audit_editable's)."""
    column, checker = _OWN[label]
    cell = column(L.input_row(INPUT_SYMBOLS.index(symbol)))
    if cell_formula(ws[cell]) is not None:
        return cell, None
    problems: list = []
    checker(symbol, ws[cell].value, problems)
    return cell, bool(problems)


def audit_inputs(ws: Any) -> list[Finding]:
    """Each input's value and sigma: a number in the input's valid range."""
    findings = []
    for spec in INPUTS:
        for label in _OWN:
            cell, refused = _own_check(ws, spec.symbol, label)
            if refused:
                value = ws[cell].value
                kind = "input-range" if is_number(value) else "input-text"
                rule = spec.rule if label == "value" else "must be ≥ 0"
                findings.append(Finding(kind, L.INPUTS_SHEET, cell, f"{spec.symbol} {label}",
                                        rule, value))  # fmt: skip
    return findings


def spread_findings(found: Any, problems: Any) -> list[Finding]:
    """Each problem of the file's scenario a finding, at the cell it is typed in: a
    distribution's number (``DCTC.min``), a group's correlation (``correlation.day
    rates.rank``), a metadata item, a bid detail or the block (``project.cost_year``,
    ``bid.date``, ``block.length``); one no cell holds, named. An input's value or sigma is
    left to its own audit. A refused value never only switches the numbers off (issue 39)."""
    findings = []
    groups = {
        found[L.INPUTS_SHEET][L.CORRELATION_COLUMNS.group(L.correlation_row(k))].value: (
            L.correlation_row(k)
        )
        for k in range(1, MAX_GROUPS + 1)
    }
    for problem in problems:
        where, symbol = problem.input, ""
        if where.startswith("correlation.") and where.endswith(".rank"):
            row = groups.get(where[len("correlation.") : -len(".rank")])
            cell = None if row is None else L.CORRELATION_RANK_COL(row)
        else:
            symbol, _, key = where.partition(".")
            column = L.SPREAD_COLUMNS.get(L.SPREAD_LABELS.get(key, ""))
            cell = None
            if symbol in INPUT_SYMBOLS and column is not None:
                cell = column(L.input_row(INPUT_SYMBOLS.index(symbol)))
        sheet = L.INPUTS_SHEET
        if cell is None and (typed := typed_at(where)) is not None:
            sheet, cell = typed
        kind = "input-range" if is_number(problem.value) else "input-text"
        if where == "[block]":
            kind = "input-rule"
        if cell is None and symbol in INPUT_SYMBOLS:
            label = key or "value"
            if label not in _OWN:
                continue  # as before: no cell of its own
            own, refused = _own_check(found[L.INPUTS_SHEET], symbol, label)
            if refused is not False:
                continue  # its own audit finds it at its cell (a formula: audit_editable)
            kind, cell = "input-rule", own  # a rule between inputs (A's sigma beside sides)
        findings.append(Finding(kind, sheet if cell else "", cell or "", where, problem.rule,
                                problem.value))  # fmt: skip
    return findings
