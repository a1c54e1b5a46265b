"""The structure audit: the file against what the generator builds now, cell by cell.

Every sheet, defined name, formula and label where it belongs, every input a number in its
valid range, and automatic calculation. What it finds says where (sheet and cell) and what
(which equation or input).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any

from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.formula import ArrayFormula

from ...core.catalogue import OUTPUTS
from ...core.hdr import MAX_SEED
from ...core.montecarlo import DEFAULT_SEED
from ...core.validation import control_character
from ...project.scenario import Project, default_scenario
from ...project.toml_read import tomllib
from ...workbook import layout as L
from ...workbook.address import cell as cell_at
from ...workbook.build import build_workbook
from ...workbook.defaults import MAX_TRIALS
from ...workbook.scenario_text_sheet import scenario_text
from ...workbook.stamp import GENERATOR, stamp_of
from ..findings import Finding
from .cell_audit import audit_cells
from .editable_audit import audit_editable, audit_inputs, audit_validations, is_number
from .presentation_audit import Palette, audit_presentation
from .protection_audit import audit_protection

__all__ = ["audit", "moved", "risk_settings", "trials_of"]


def trials_of(found: Workbook) -> int:
    """How many trials the file's Trials sheet holds: its run of trial numbers 1, 2, 3 ...

    0 for a workbook without Risk and Trials sheets (``photocost build --trials 0``).
    """
    if L.TRIALS not in found.sheetnames:
        return 0
    cells = found[L.TRIALS]._cells  # read, never made: a missing cell ends the run
    count = 0
    while count < MAX_TRIALS:
        cell = cells.get((L.TRIAL_FIRST_ROW + count, 1))
        if cell is None or cell.value != count + 1:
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


def _valid_seed(value: Any) -> bool:
    return is_number(value) and float(value).is_integer() and 0 <= value <= MAX_SEED


def _valid_percentile(value: Any) -> bool:
    return is_number(value) and 1 <= value <= 99


def _audit_risk(found: Workbook, trials: int) -> list[Finding]:
    """The Risk sheet's trial count is the Trials sheet's (seed and percentile: validations)."""
    if L.RISK not in found.sheetnames:
        return []
    count = found[L.RISK][L.RISK_TRIALS_CELL].value
    if count == trials:
        return []
    return [Finding("trials-changed", L.RISK, L.RISK_TRIALS_CELL, "trial count", trials, count)]


def _labels(ws: Any) -> dict[str, tuple[int, str]]:
    """Text labels of columns A and B: text → (row, column), the first in sheet order.

    Read from the cells the sheet holds (walking its rows would make an empty cell of each)."""
    first: dict[str, tuple[int, int]] = {}
    for (row, col), cell in ws._cells.items():
        text = cell.value
        label = col <= 2 and isinstance(text, str) and not text.startswith("=")
        if label and (text not in first or (row, col) < first[text]):
            first[text] = (row, col)
    return {text: (row, "AB"[col - 1]) for text, (row, col) in first.items()}


def moved(sheet: str, expected_ws: Any, found_ws: Any) -> Finding | None:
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
    return Finding("cells-moved", sheet, cell_at(col, row), f"label {text!r}", f"row {row}", found)


_ADDRESS = re.compile(r"([A-Z]+)(\d+)")


def _what(sheet: str, cell: str) -> str:
    """Which equation or quantity a cell holds, in words."""
    address = _ADDRESS.fullmatch(cell) if sheet in (L.MODEL, L.UNCERTAINTY) else None
    if address is None:
        return f"{sheet} {cell}"
    column, row = address.group(1), int(address.group(2))
    if sheet == L.MODEL and L.MODEL_FIRST_ROW <= row < L.MODEL_FIRST_ROW + len(OUTPUTS):
        spec = OUTPUTS[row - L.MODEL_FIRST_ROW]
        eq = f"equation [{spec.equation}] " if spec.equation else ""
        return f"{eq}{spec.symbol}"
    if sheet == L.UNCERTAINTY and L.UNC_FIRST_ROW <= row <= L.UNC_LAST_ROW:
        stepped = L.WORKBOOK_INPUTS[row - L.UNC_FIRST_ROW].symbol
        outputs = {col: name for name, col in L.REEVAL_COLUMNS.items()}
        if column in outputs:
            return f"{outputs[column]} re-evaluated with {stepped} stepped"
        return f"error routine, row of {stepped}"
    return f"{sheet} {cell}"


def _names(found: Workbook, expected: Workbook) -> list[Finding]:
    """Every defined name where the generator puts it, and no other, at either scope."""
    findings = []
    for name, dn in expected.defined_names.items():
        if name not in found.defined_names:
            findings.append(Finding("name-missing", "", "", f"name {name}", dn.attr_text, None))
        elif found.defined_names[name].attr_text != dn.attr_text:
            got = found.defined_names[name].attr_text
            findings.append(Finding("name-retargeted", "", "", f"name {name}", dn.attr_text, got))
    for name, dn in found.defined_names.items():
        if name not in expected.defined_names:
            findings.append(Finding("name-added", "", "", f"name {name}", None, dn.attr_text))
    for ws in found.worksheets:
        for name, dn in ws.defined_names.items():
            if name.upper() in _PRINT_NAMES:
                continue  # print titles and areas, as some programs save them
            findings.append(
                Finding(
                    "name-added", ws.title, "", f"name {name} (sheet scope)", None, dn.attr_text
                )
            )
    return findings


#: names of print settings, which Gnumeric saves as sheet-scope names
_PRINT_NAMES = {"PRINT_TITLES", "PRINT_AREA", "_XLNM.PRINT_TITLES", "_XLNM.PRINT_AREA"}


def _held(ws: Any, ref: str) -> Any:
    """A cell's value as the file holds it, None for a cell it does not (read, never made)."""
    from openpyxl.utils.cell import coordinate_to_tuple

    cell = ws._cells.get(coordinate_to_tuple(ref))
    return None if cell is None else cell.value


#: the longest scenario file's name the About sheet holds (a file system's name)
MAX_ORIGIN = 255


def _origin(found: Workbook) -> list[Finding]:
    """The About sheet's "scenario file": where the inputs came from, a file's name the
    generator wrote at build, which nothing in the file can confirm (the report says so):
    a name on one line, or nothing; a formula, a number or a line break is a finding."""
    if L.ABOUT not in found.sheetnames:
        return []
    value = _held(found[L.ABOUT], L.ABOUT_ORIGIN_CELL)
    if value is None or (
        isinstance(value, str)
        and not value.startswith("=")
        and len(value) <= MAX_ORIGIN
        and control_character(value, one_line=True) is None
    ):
        return []
    what = "the scenario file's name"
    rule = f"a file's name, one line of at most {MAX_ORIGIN} characters"
    return [Finding("label-changed", L.ABOUT, L.ABOUT_ORIGIN_CELL, what, rule, value)]


def _generator(found: Workbook) -> list[Finding]:
    """The About sheet's generator cell: the version and layout stamp the file was built with
    (workbook.stamp). Another stamp, or none, is named first: the findings after it may be
    another version's layout rather than edits. It only explains; every cell is audited."""
    if L.ABOUT not in found.sheetnames:
        return []
    value = _held(found[L.ABOUT], L.ABOUT_GENERATOR_CELL)
    if value == GENERATOR:
        return []
    stamp = stamp_of(value)
    what = f"the generator (layout {stamp})" if stamp else "the generator (no layout stamp)"
    return [Finding("other-generator", L.ABOUT, L.ABOUT_GENERATOR_CELL, what, GENERATOR, value)]


def _skip(sheet: str) -> Callable[[str], bool]:
    """Cells audited elsewhere: where the inputs came from (:func:`_origin`), the generator
    (:func:`_generator`) and the trial count."""
    skipped = {
        (L.ABOUT, L.ABOUT_ORIGIN_CELL),
        (L.ABOUT, L.ABOUT_GENERATOR_CELL),
        (L.RISK, L.RISK_TRIALS_CELL),
    }
    return lambda cell: (sheet, cell) in skipped


def footer_renames(found: Workbook) -> tuple[tuple[str, str], ...]:
    """The names a footer prints, now (the Pricing sheet's cells: the project, the firm, the
    bid's number) and as the file was built (its Scenario sheet's text, read as TOML data
    only): a footer holds no formula, so an honest edit of a name leaves the one it was built
    with; where a name is as built, nothing to rename."""
    if not {L.SCENARIO_TEXT, L.PRICING} <= set(found.sheetnames):
        return ()
    try:
        built = tomllib.loads(scenario_text(found[L.SCENARIO_TEXT]))
    except tomllib.TOMLDecodeError:
        return ()
    ws = found[L.PRICING]

    def now(cell: str) -> str:
        value = _held(ws, cell)
        return value if isinstance(value, str) else ""

    def then(table: str, key: str, default: str) -> str:
        value = built.get(table, {})
        value = value.get(key, default) if isinstance(value, dict) else default
        return value if isinstance(value, str) else default

    pairs = [
        (now(L.bid_meta_cell("project")), then("project", "name", Project.name)),
        (now(L.detail_cell("firm")), then("firm", "name", "")),
    ]
    number, number_then = now(L.detail_cell("bid number")), then("bid", "number", "")
    if number and number != number_then:  # the Bid's footer: "bid 2026-014 · the firm"
        then_shown = f"bid {number_then}" if number_then else ""
        pairs.append((f"bid {number} · " if not then_shown else f"bid {number}", then_shown))
    return tuple((a, b) for a, b in pairs if a and a != b)


def _settings(found: Workbook, expected: Workbook) -> list[Finding]:
    """The workbook's settings that change what its formulas compute or its dates show: the
    date system (1904 shows every date four years on) and precision as displayed (every
    number rounded to its format). Gnumeric turns iteration on when it saves: not compared."""
    findings = []
    if found.epoch != expected.epoch:
        findings.append(
            Finding("workbook-settings", "", "", "the date system", "1900", "1904 (Mac)")
        )
    if getattr(found.calculation, "fullPrecision", None) is False:
        findings.append(Finding("workbook-settings", "", "", "precision", "full", "as displayed"))
    return findings


def _arrays(sheet: str, want_ws: Any, got_ws: Any) -> list[Finding]:
    """Each array formula where the generator writes one, over the same range, and none where
    it writes a plain formula (an array over its neighbours fills them with its values)."""
    findings = []
    for key, want in want_ws._cells.items():
        got = got_ws._cells.get(key)
        want_ref = (
            getattr(want.value, "ref", None) if isinstance(want.value, ArrayFormula) else None
        )
        got_value = getattr(got, "value", None)
        got_ref = getattr(got_value, "ref", None) if isinstance(got_value, ArrayFormula) else None
        if want_ref != got_ref and (want_ref or got_ref) and _span(want_ref) != _span(got_ref):
            findings.append(
                Finding(
                    "array-changed",
                    sheet,
                    want.coordinate,
                    f"{sheet} {want.coordinate} array range",
                    want_ref or "a plain formula",
                    got_ref or "a plain formula",
                )
            )
    return findings


def _span(ref: str | None) -> str | None:
    """An array's range without its dollars; a one-cell array is a plain formula's span."""
    if ref is None:
        return None
    text = ref.replace("$", "")
    first, _, last = text.partition(":")
    return None if not last or first == last else text


def audit(found: Workbook, expected: Workbook | None = None) -> list[Finding]:
    """The structure audit of a workbook against what the generator builds now (``expected``)."""
    findings: list[Finding] = _generator(found)  # first: what may explain the rest
    trials = trials_of(found)
    if expected is None:
        expected = build_workbook(default_scenario(), trials)
    findings += _audit_risk(found, trials)
    extra = [s for s in found.sheetnames if s not in expected.sheetnames]
    for sheet in expected.sheetnames:
        if sheet not in found.sheetnames:
            where = f"sheets {extra}" if extra else None
            findings.append(Finding("sheet-missing", sheet, "", "sheet", sheet, where))
    for sheet in extra:
        findings.append(Finding("sheet-added", sheet, "", "sheet", None, sheet))
    findings += _names(found, expected)
    if getattr(found, "_external_links", None):
        findings.append(Finding("external-link", "", "", "external link", "none", "a link"))
    calc = getattr(found.calculation, "calcMode", None)
    if calc == "manual":
        findings.append(Finding("calc-manual", "", "", "workbook calculation", "auto", calc))
    findings += _settings(found, expected)
    findings += _origin(found)
    palettes = (Palette.of(expected), Palette.of(found))
    renames = footer_renames(found)

    for sheet in expected.sheetnames:
        if sheet not in found.sheetnames:
            continue
        want_ws, got_ws = expected[sheet], found[sheet]
        moved_at = moved(sheet, want_ws, got_ws)
        if moved_at is not None:
            findings.append(moved_at)
            continue  # every cell below the move would differ: the move is the finding
        if sheet == L.INPUTS_SHEET:
            findings += audit_inputs(got_ws)
        findings += audit_editable(sheet, want_ws, got_ws)
        findings += audit_validations(sheet, want_ws, got_ws)
        findings += audit_protection(sheet, want_ws, got_ws)
        findings += audit_presentation(sheet, want_ws, got_ws, palettes, renames)
        findings += _arrays(sheet, want_ws, got_ws)
        findings += audit_cells(sheet, want_ws, got_ws, _what, _skip(sheet))
    return findings
