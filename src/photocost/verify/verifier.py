"""Is this workbook still the model, and are its numbers right? Without changing the file.

Two parts. The *structure audit* compares the file with what the generator builds now: every
sheet, defined name, formula and label where it belongs, every input a number in its valid
range, automatic calculation, and cached values (as Excel or LibreOffice saved them) that agree
with a recomputation. The *numbers* recompute the workbook (with ``formulas``, LibreOffice or
both) at the file's own inputs and compare every output with the reference model.
"""

from __future__ import annotations

import math
import re
import shutil
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from openpyxl.formula import Tokenizer
from openpyxl.formula.tokenizer import Token, TokenizerError
from openpyxl.workbook.workbook import Workbook

from ..core.catalogue import INPUTS, OUTPUTS
from ..core.errors import InputError, PhotocostError
from ..core.model import evaluate
from ..core.uncertainty import DEFAULT_DELTA, model_error_budget
from ..core.validation import check_sigma, check_value
from ..io.recalc import FormulasEngine, libreoffice_recalculate, read_values
from ..io.untrusted import read_untrusted
from ..project.scenario import default_scenario
from ..workbook import layout as L
from ..workbook.build import build_workbook
from .extract import scenario_from_workbook, workbook_from_bytes

__all__ = ["ENGINES", "RTOL", "Finding", "Report", "Verifier", "verify_workbook"]

RTOL = 1e-9
#: saved values count as stale beyond this: engines agree far better, and an edit moves far more
STALE_RTOL = 1e-6
ENGINES = ("formulas", "libreoffice", "both")

#: finding kinds, and what each says in words
KINDS = {
    "sheet-missing": "a sheet is renamed or missing",
    "name-missing": "a defined name is deleted",
    "name-retargeted": "a defined name points at another cell",
    "cells-moved": "rows were inserted or deleted, so cells moved",
    "formula-constant": "a formula was replaced by a constant",
    "formula-changed": "a formula's coefficient or operator changed",
    "formula-retargeted": "a formula points at other cells",
    "label-changed": "a label or fixed value changed",
    "input-text": "an input cell holds text or is empty",
    "input-formula": "an input cell holds a formula",
    "input-range": "an input is outside its valid range",
    "calc-manual": "calculation is set to manual",
    "stale-values": "values saved in the file disagree with a recomputation",
    "numbers": "a recomputed output disagrees with the reference model",
}


@dataclass(frozen=True)
class Finding:
    """One thing wrong: its kind, where, which equation or input, what was expected and found."""

    kind: str
    sheet: str
    cell: str
    what: str
    expected: Any
    found: Any

    @property
    def message(self) -> str:
        where = f"{self.sheet}!{self.cell}" if self.cell else self.sheet
        return (
            f"{where}: {KINDS[self.kind]} ({self.what}): expected {_show(self.expected)}, "
            f"found {_show(self.found)}"
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "sheet": self.sheet,
            "cell": self.cell,
            "what": self.what,
            "expected": _jsonable(self.expected),
            "found": _jsonable(self.found),
            "message": self.message,
        }


def _show(value: Any) -> str:
    if value is None:
        return "(empty)"
    if isinstance(value, float):
        return f"{value:.10g}"
    return repr(value) if isinstance(value, str) else str(value)


def _jsonable(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value if isinstance(value, (str, int, float, bool, type(None))) else str(value)


@dataclass
class Report:
    """What verifying one file found."""

    path: str
    findings: list[Finding] = field(default_factory=list)
    differences: dict[str, float] = field(default_factory=dict)  # output → largest rel diff
    engines: tuple[str, ...] = ()
    refused: str | None = None  # why the file was not read at all
    notes: list[str] = field(default_factory=list)

    @property
    def status(self) -> int:
        """0 all holds, 1 findings, 2 the file was refused or unreadable."""
        return 2 if self.refused else (1 if self.findings else 0)

    @property
    def largest_difference(self) -> float:
        return max(self.differences.values(), default=0.0)

    def to_json(self) -> dict[str, Any]:
        return {
            "file": self.path,
            "status": ("ok", "findings", "refused")[self.status],
            "refused": self.refused,
            "engines": list(self.engines),
            "findings": [f.to_json() for f in self.findings],
            "largest_relative_difference": {k: _jsonable(v) for k, v in self.differences.items()},
            "notes": self.notes,
        }


# ---- the structure audit ----------------------------------------------------------------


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
    expected = expected if expected is not None else build_workbook(default_scenario())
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


# ---- the numbers -----------------------------------------------------------------------

OUTPUT_REFS, SHARE_REFS, SIGMA_REF = L.OUTPUT_REFS, L.SHARE_REFS, L.SIGMA_CELL
RESULT_REFS = [*OUTPUT_REFS.values(), SIGMA_REF, *SHARE_REFS.values()]


def reference(
    values: dict[str, float], sigmas: dict[str, float], delta: float = DEFAULT_DELTA
) -> dict[tuple, tuple]:
    """Cell → (label, value the reference model gives, scale of its tolerance)."""
    out = evaluate(values)
    budget = model_error_budget(values, sigmas, "TPCOST", delta)
    want: dict[tuple, tuple] = {}
    for symbol, ref in OUTPUT_REFS.items():
        v = float(out[symbol])
        want[ref] = (symbol, None if math.isnan(v) else v, abs(v) if math.isfinite(v) else 0.0)
    want[SIGMA_REF] = ("sigma of TPCOST", budget.sigma, abs(budget.sigma))
    for symbol, ref in SHARE_REFS.items():
        share = budget.shares[symbol]
        want[ref] = (f"share of {symbol}", share, max(abs(share), 100.0))  # a part of 100 %
    return want


def _relative(got: Any, want: Any, scale: float) -> float:
    """The relative difference of a cell from the reference (inf when one is not a number)."""
    if want is None or got is None or isinstance(got, str):
        return 0.0 if got == want or (want is None and got in (None, "")) else math.inf
    if not isinstance(got, (int, float)):
        return math.inf
    if scale == 0:
        return 0.0 if got == want else math.inf
    return abs(got - want) / scale


def _compare(report: Report, actual: dict, want: dict, engine: str, kind: str) -> None:
    tolerance = RTOL if kind == "numbers" else STALE_RTOL
    for ref, (label, value, scale) in want.items():
        rel = _relative(actual.get(ref), value, scale)
        if kind == "numbers":
            report.differences[label] = max(report.differences.get(label, 0.0), rel)
        if rel > tolerance:
            report.findings.append(
                Finding(kind, ref[0], ref[1], f"{label}, {engine}", value, actual.get(ref))
            )


def _recompute(path: Path, engine: str) -> dict:
    if engine == "formulas":
        return FormulasEngine(path, [], RESULT_REFS).evaluate_as_saved()
    with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
        copy = Path(tmp) / "in" / path.name  # LibreOffice works on a copy, never the file
        copy.parent.mkdir()
        shutil.copyfile(path, copy)
        (out,) = libreoffice_recalculate([copy], Path(tmp) / "out")
        return read_values(out, RESULT_REFS)


#: the cells a recomputation of the outputs depends on: every input's value and sigma, and delta
INPUT_CELLS = [*L.VALUE_REFS, *L.SIGMA_REFS, L.DELTA_CELL]


class Verifier:
    """Verifies workbooks one after another, reusing what stays the same between them.

    That is the generator's own workbook, which every file is audited against, and its model
    compiled by ``formulas``: a file whose audit finds nothing holds exactly the generator's
    formulas and names, so recomputing it is evaluating that compiled model at the file's
    inputs (loading each file's 3,000 formulas again would give the same numbers, slowly).
    A file with any finding is recomputed from its own formulas.
    """

    def __init__(self, engine: str = "formulas") -> None:
        if engine not in ENGINES:
            raise ValueError(f"engine {engine!r}: use one of {', '.join(ENGINES)}")
        self.engine = engine
        self.expected = build_workbook(default_scenario())
        self._compiled: FormulasEngine | None = None

    def _generator_model(self) -> FormulasEngine:
        if self._compiled is None:
            with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
                path = Path(tmp) / "generator.xlsx"
                self.expected.save(path)
                self._compiled = FormulasEngine(path, INPUT_CELLS, RESULT_REFS)
        return self._compiled

    def _formulas(self, path: Path, found: Workbook, clean: bool, report: Report) -> dict:
        if not clean:
            return _recompute(path, "formulas")
        values = [found[sheet][cell].value for sheet, cell in INPUT_CELLS]
        report.notes.append(
            "its formulas are the generator's: recomputed with the generator's "
            "model compiled by formulas, at the file's inputs"
        )
        return self._generator_model().evaluate(values)

    def verify(self, path: Path) -> Report:
        """Verify one workbook; the file is only ever read."""
        path = Path(path)
        report = Report(str(path))
        try:
            data = read_untrusted(path)
            found = workbook_from_bytes(data)
            cached = workbook_from_bytes(data, data_only=True)
        except PhotocostError as error:
            report.refused = error.message
            return report
        except (OSError, ValueError, KeyError) as error:  # openpyxl on a damaged part
            report.refused = f"{path}: cannot be read as a workbook ({error})"
            return report

        report.findings += audit(found, self.expected)
        clean = not report.findings
        if {f.kind for f in report.findings} & {"sheet-missing", "cells-moved"}:
            report.notes.append("numbers not checked: the workbook's layout has changed")
            return report
        try:
            scenario = scenario_from_workbook(found, str(path))
        except InputError:
            report.notes.append("numbers not checked: the inputs are not all valid numbers")
            return report
        want = reference(scenario.values(), scenario.sigmas(), _delta(found))
        engines = ("formulas", "libreoffice") if self.engine == "both" else (self.engine,)
        report.engines = engines
        recomputed: dict = {}
        for name in engines:
            if name == "formulas":
                recomputed = self._formulas(path, found, clean, report)
            else:
                recomputed = _recompute(path, name)
            _compare(report, recomputed, want, name, "numbers")
        _check_cached(report, cached, want, recomputed)
        return report


def _delta(found: Workbook) -> float:
    """The workbook's own relative step of the error routine (an editable cell)."""
    sheet, cell = L.DELTA_CELL
    value = found[sheet][cell].value if sheet in found.sheetnames else None
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0
    return float(value) if ok else DEFAULT_DELTA


def verify_workbook(path: Path, engine: str = "formulas") -> Report:
    """Verify one workbook (see :class:`Verifier` to verify many); the file is only read."""
    return Verifier(engine).verify(path)


def _check_cached(report: Report, cached: Workbook, want: dict, recomputed: dict) -> None:
    """Values saved by Excel or LibreOffice must be what the workbook computes now."""
    now = {ref: (label, recomputed.get(ref), scale) for ref, (label, _, scale) in want.items()}
    saved = {}
    for sheet, cell in want:
        if sheet in cached.sheetnames:
            saved[(sheet, cell)] = cached[sheet][cell].value
    if all(v is None for v in saved.values()):
        report.notes.append(
            "no values are saved in the file (not yet opened in Excel or "
            "LibreOffice): nothing can be stale"
        )
        return
    before = len(report.findings)
    _compare(report, saved, now, "saved in the file", "stale-values")
    stale = len(report.findings) - before
    if stale:
        report.notes.append(
            f"{stale} saved values are stale: the file was edited without recalculating"
        )


def workbook_files(paths: Iterable[Path]) -> list[Path]:
    """The workbooks to verify: files as given, folders searched for .xlsx and .xlsm."""
    files: list[Path] = []
    for path in paths:
        path = Path(path)
        if path.is_dir():
            files += sorted(
                p
                for p in path.rglob("*")
                if p.suffix.lower() in (".xlsx", ".xlsm")
                and not p.name.startswith(("~$", ".~lock"))
            )
        else:
            files.append(path)
    return files
