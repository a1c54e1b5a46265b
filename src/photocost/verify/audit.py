"""The structure audit: the file against what the generator builds now, cell by cell.

Every sheet, defined name, formula and label where it belongs, every input a number in its
valid range, and automatic calculation. What it finds says where (sheet and cell) and what
(which equation or input).
"""

from __future__ import annotations

import math
import re
from typing import Any

from openpyxl.formula import Tokenizer
from openpyxl.formula.tokenizer import Token, TokenizerError
from openpyxl.workbook.workbook import Workbook

from ..core.catalogue import INPUTS, OUTPUTS
from ..core.hdr import MAX_SEED
from ..core.montecarlo import DEFAULT_SEED
from ..core.validation import check_sigma, check_value
from ..project.scenario import default_scenario
from ..workbook import layout as L
from ..workbook.build import build_workbook
from .findings import Finding

__all__ = ["audit", "risk_settings", "trials_of"]


def trials_of(found: Workbook) -> int:
    """How many trials the file's Trials sheet holds: its run of trial numbers 1, 2, 3 ...

    0 for a workbook without Risk and Trials sheets (``photocost build --trials 0``).
    """
    if L.TRIALS not in found.sheetnames:
        return 0
    ws = found[L.TRIALS]
    count = 0
    for (value,) in ws.iter_rows(min_row=L.TRIAL_FIRST_ROW, max_col=1, values_only=True):
        if value != count + 1 or count == L.MAX_TRIALS:
            break
        count += 1
    return count


def risk_settings(found: Workbook) -> tuple[int, float]:
    """The Risk sheet's seed and chosen percentile (the defaults where they are not valid)."""
    ws = found[L.RISK] if L.RISK in found.sheetnames else None
    seed = ws[L.RISK_SEED_CELL].value if ws is not None else None
    chosen = ws[L.RISK_CHOSEN_P_CELL].value if ws is not None else None
    return (
        int(seed) if _valid_seed(seed) else DEFAULT_SEED,
        float(chosen) if _valid_percentile(chosen) else float(L.RISK_CHOSEN_DEFAULT),
    )


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _valid_seed(value: Any) -> bool:
    return _number(value) and float(value).is_integer() and 0 <= value <= MAX_SEED


def _valid_percentile(value: Any) -> bool:
    return _number(value) and 1 <= value <= 99


def _audit_risk(found: Workbook, trials: int) -> list[Finding]:
    """The Risk sheet's seed and percentile are valid; its trial count is the Trials sheet's."""
    if L.RISK not in found.sheetnames:
        return []
    ws, findings = found[L.RISK], []
    count = ws[L.RISK_TRIALS_CELL].value
    if count != trials:
        findings.append(
            Finding("trials-changed", L.RISK, L.RISK_TRIALS_CELL, "trial count", trials, count)
        )
    for cell, what, valid, rule in (
        (L.RISK_SEED_CELL, "seed", _valid_seed, f"a whole number from 0 to {MAX_SEED:,}"),
        (L.RISK_CHOSEN_P_CELL, "chosen percentile", _valid_percentile, "1 to 99"),
    ):
        value = ws[cell].value
        if not valid(value):
            kind = "input-range" if _number(value) else "input-text"
            findings.append(Finding(kind, L.RISK, cell, what, rule, value))
    return findings


def _formula(value: Any) -> str | None:
    text = getattr(value, "text", value)  # array formulas by their text
    if isinstance(text, str) and text.startswith("="):
        return text
    return None


def _normal(formula: str) -> str:
    """A formula up to whitespace and case."""
    return re.sub(r"\s+", "", formula).upper()


def _tokens(formula: str) -> list[tuple[str, str, str]]:
    return [
        (t.type, t.subtype, t.value.upper())
        for t in Tokenizer(formula).items
        if t.type != Token.WSPACE
    ]


def _formula_kind(expected: str, found: Any) -> str:
    """How a found cell differs from the formula it should hold."""
    found_formula = _formula(found)
    if found_formula is None:
        return "formula-constant"
    try:
        want, got = _tokens(expected), _tokens(found_formula)
    except TokenizerError:
        return "formula-changed"
    refs = [v for t, s, v in want if t == Token.OPERAND and s == Token.RANGE]
    found_refs = [v for t, s, v in got if t == Token.OPERAND and s == Token.RANGE]
    if refs != found_refs:
        return "formula-retargeted"
    return "formula-changed"


def _labels(ws: Any) -> dict[str, tuple[int, str]]:
    """Text labels of columns A and B: text → (row, column)."""
    found: dict[str, tuple[int, str]] = {}
    for row in ws.iter_rows(min_col=1, max_col=2):
        for cell in row:
            if isinstance(cell.value, str) and not cell.value.startswith("="):
                found.setdefault(cell.value, (cell.row, cell.column_letter))
    return found


def _moved(sheet: str, expected_ws: Any, found_ws: Any) -> Finding | None:
    """Where rows were inserted or deleted: the first label of columns A-B out of its place.

    A label found in another row shows that cells moved; the report names the first label, in
    sheet order, that is not where it belongs (moved, or gone with a deleted row).
    """
    found_labels = _labels(found_ws)
    out_of_place = []
    for text, (row, col) in sorted(_labels(expected_ws).items(), key=lambda kv: kv[1]):
        if found_labels.get(text) != (row, col):
            out_of_place.append((row, col, text, found_labels.get(text)))
    if not any(place is not None for *_, place in out_of_place):
        return None  # nothing moved: at most labels changed, which the cell audit reports
    row, col, text, place = out_of_place[0]
    found = f"row {place[0]}" if place is not None else "nowhere (its row was deleted?)"
    return Finding("cells-moved", sheet, f"{col}{row}", f"label {text!r}", f"row {row}", found)


def _what(sheet: str, cell: str) -> str:
    """Which equation or quantity a cell holds, in words."""
    row = int(re.sub(r"[A-Z]+", "", cell))
    column = re.sub(r"\d+", "", cell)
    if sheet == L.MODEL and L.MODEL_FIRST_ROW <= row < L.MODEL_FIRST_ROW + len(OUTPUTS):
        spec = OUTPUTS[row - L.MODEL_FIRST_ROW]
        eq = f"equation [{spec.equation}] " if spec.equation else ""
        return f"{eq}{spec.symbol}"
    if sheet == L.UNCERTAINTY and L.UNC_FIRST_ROW <= row <= L.UNC_LAST_ROW:
        stepped = INPUTS[row - L.UNC_FIRST_ROW].symbol
        outputs = {col: name for name, col in L.REEVAL_COLUMNS.items()}
        if column in outputs:
            return f"{outputs[column]} re-evaluated with {stepped} stepped"
        return f"error routine, row of {stepped}"
    return f"{sheet} {cell}"


def _editable(cell: Any) -> bool:
    return cell.protection is not None and cell.protection.locked is False


def audit(found: Workbook, expected: Workbook | None = None) -> list[Finding]:
    """The structure audit of a workbook against what the generator builds now (``expected``)."""
    findings: list[Finding] = []
    trials = trials_of(found)
    if expected is None:
        expected = build_workbook(default_scenario(), trials)
    findings += _audit_risk(found, trials)
    for sheet in expected.sheetnames:
        if sheet not in found.sheetnames:
            extra = [s for s in found.sheetnames if s not in expected.sheetnames]
            findings.append(
                Finding(
                    "sheet-missing", sheet, "", "sheet", sheet, f"sheets {extra}" if extra else None
                )
            )
    for name, dn in expected.defined_names.items():
        if name not in found.defined_names:
            findings.append(Finding("name-missing", "", "", f"name {name}", dn.attr_text, None))
        elif found.defined_names[name].attr_text != dn.attr_text:
            findings.append(
                Finding(
                    "name-retargeted",
                    "",
                    "",
                    f"name {name}",
                    dn.attr_text,
                    found.defined_names[name].attr_text,
                )
            )
    calc = getattr(found.calculation, "calcMode", None)
    if calc == "manual":
        findings.append(Finding("calc-manual", "", "", "workbook calculation", "auto", calc))

    for sheet in expected.sheetnames:
        if sheet not in found.sheetnames:
            continue
        want_ws, got_ws = expected[sheet], found[sheet]
        moved = _moved(sheet, want_ws, got_ws)
        if moved is not None:
            findings.append(moved)
            continue  # every cell below the move would differ: the move is the finding
        if sheet == L.INPUTS_SHEET:
            findings += _audit_inputs(got_ws)
        for row in want_ws.iter_rows():
            for want in row:
                if want.value is None or _editable(want):
                    continue
                if (sheet, want.coordinate) == (L.ABOUT, L.ABOUT_ORIGIN_CELL):
                    continue  # where the inputs came from, not part of the model
                if (sheet, want.coordinate) == (L.RISK, L.RISK_TRIALS_CELL):
                    continue  # the trial count: _audit_risk compares it with the trials
                got = got_ws[want.coordinate].value
                formula = _formula(want.value)
                if formula is not None:
                    got_formula = _formula(got)
                    if got_formula is None or _normal(got_formula) != _normal(formula):
                        findings.append(
                            Finding(
                                _formula_kind(formula, got),
                                sheet,
                                want.coordinate,
                                _what(sheet, want.coordinate),
                                formula,
                                got_formula or got,
                            )
                        )
                elif got != want.value and not (want.value == "" and got is None):
                    findings.append(
                        Finding(
                            "label-changed",
                            sheet,
                            want.coordinate,
                            _what(sheet, want.coordinate),
                            want.value,
                            got,
                        )
                    )
    return findings


def _audit_inputs(ws: Any) -> list[Finding]:
    findings = []
    for i, spec in enumerate(INPUTS):
        row = L.input_row(i)
        for col, label in ((L.VALUE_COL, "value"), (L.SIGMA_COL, "sigma")):
            cell = f"{col}{row}"
            value = ws[cell].value
            what = f"{spec.symbol} {label}"
            rule = spec.rule if label == "value" else "must be ≥ 0"
            if _formula(value) is not None:
                findings.append(
                    Finding(
                        "input-formula", L.INPUTS_SHEET, cell, what, "a number", _formula(value)
                    )
                )
                continue
            problems: list = []
            checker = check_value if label == "value" else check_sigma
            checker(spec.symbol, value, problems)
            if problems:
                is_number = isinstance(value, (int, float)) and not isinstance(value, bool)
                kind = "input-range" if is_number and math.isfinite(value) else "input-text"
                findings.append(Finding(kind, L.INPUTS_SHEET, cell, what, rule, value))
    return findings
