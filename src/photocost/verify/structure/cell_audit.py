"""One sheet's cells against the generator's, by allow-list: anything not identical is a finding.

Every cell the generator writes must hold what it writes: a formula that computes the same
thing (:mod:`.formula_tree`: numbers at 1e-15, function aliases, parentheses), of the formula
type (text that reads like the formula is a finding), or the same label or number. A cell the
generator leaves empty must stay empty. A formula that reaches outside the workbook or builds
references at run time (WEBSERVICE, INDIRECT, HYPERLINK, an external or DDE reference) is a
finding of its own. Editable cells are :mod:`.editable_audit`'s.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from openpyxl.styles.cell_style import StyleArray
from openpyxl.utils import range_boundaries
from openpyxl.worksheet.formula import ArrayFormula

from ..findings import Finding
from ..formula_tree import same_formula
from ..package.forbidden import SUSPECT, forbidden, formula_refs

__all__ = [
    "audit_cells",
    "cell_formula",
    "editable",
    "editable_cells",
    "style_key",
]


def _cells(ref: str) -> tuple:
    """The cells an array's range covers: Gnumeric writes a one-cell array's as "F14", the
    generator (openpyxl) as "F14:F14"."""
    try:
        return range_boundaries(ref.replace("$", ""))
    except (TypeError, ValueError):
        return (ref,)


def editable(cell: Any) -> bool:
    """Whether the generator left the cell unlocked for the user."""
    return cell.protection is not None and cell.protection.locked is False


def editable_cells(ws: Any) -> set[tuple[int, int]]:
    """The (row, column) of every editable cell of a generated sheet.

    Read from the workbook's protection styles rather than cell by cell: a generated
    workbook has a handful of styles and 100,000 cells.
    """
    styles = ws.parent._protections
    unlocked = {i for i, p in enumerate(styles) if p.locked is False}
    return {
        key
        for key, cell in ws._cells.items()
        if getattr(cell._style, "protectionId", 0) in unlocked
    }


def cell_formula(cell: Any) -> str | None:
    """The cell's formula, if the cell *is* a formula (text that starts with = is not)."""
    value = getattr(cell, "value", None)
    if isinstance(value, ArrayFormula):
        return value.text
    if getattr(cell, "data_type", None) == "f" and isinstance(value, str):
        return value
    return None


def style_key(cell: Any) -> tuple[int, ...]:
    """The indices of a cell's style in its workbook (font, fill, format, protection, ...): two
    cells of one workbook with one key look and lock alike, so an audit of styles reads each
    key once. A cell without a style array has the default one (openpyxl makes it when asked)."""
    return tuple(getattr(cell, "_style", None) or StyleArray())


def _array_ranges(ws: Any) -> dict[int, list[tuple[int, int]]]:
    """Column → the row spans array formulas cover (besides their anchors), without touching
    the cells (a Trials sheet's arrays span 100,000 of them)."""
    spans: dict[int, list[tuple[int, int]]] = {}
    for ref in getattr(ws, "array_formulae", {}).values():
        min_col, min_row, max_col, max_row = range_boundaries(ref)
        for col in range(min_col, max_col + 1):
            spans.setdefault(col, []).append((min_row + (col == min_col), max_row))
    return spans


def _in_array(spans: dict[int, list[tuple[int, int]]], row: int, col: int) -> bool:
    return any(low <= row <= high for low, high in spans.get(col, ()))


def _show(cell: Any) -> Any:
    """A found cell as a finding shows it: its formula, its value, None where it is missing."""
    if cell is None:
        return None
    formula = cell_formula(cell)
    return formula if formula is not None else cell.value


def _formula_finding(want: Any, got: Any) -> str | None:
    """The kind of difference of a found cell from the formula it should hold, or None."""
    expected = cell_formula(want)
    found = cell_formula(got) if got is not None else None
    if found is None:
        value = getattr(got, "value", None)
        if isinstance(value, str) and value.lstrip().startswith("="):
            return "formula-as-text"
        return "formula-constant"
    if isinstance(want.value, ArrayFormula) and (
        not isinstance(got.value, ArrayFormula) or _cells(got.value.ref) != _cells(want.value.ref)
    ):
        return "formula-changed"  # no longer the same array over the same trials
    if found == expected or same_formula(expected, found):
        return None
    want_refs, found_refs = formula_refs(expected), formula_refs(found)
    if found_refs is None or want_refs is None:
        return "formula-changed"  # not even a formula any more
    if [r.replace("$", "") for r in want_refs] != [r.replace("$", "") for r in found_refs]:
        return "formula-retargeted"
    return "formula-changed"


def _label_differs(want: Any, got: Any) -> bool:
    if got is None or got.value is None:
        return want.value != ""
    return got.value != want.value or cell_formula(got) is not None


def audit_cells(
    sheet: str,
    want_ws: Any,
    got_ws: Any,
    what: Callable[[str, str], str],
    skip: Callable[[str], bool] = lambda cell: False,
) -> list[Finding]:
    """Every non-editable cell of ``want_ws`` held by ``got_ws``, and nothing more."""
    findings: list[Finding] = []
    want_cells, got_cells = want_ws._cells, got_ws._cells
    arrays = _array_ranges(got_ws)
    for col, spans in _array_ranges(want_ws).items():
        arrays.setdefault(col, []).extend(spans)
    unlocked = editable_cells(want_ws)
    for key, want in want_cells.items():
        if want.value is None or key in unlocked:
            continue
        coord = want.coordinate
        if skip(coord):
            continue
        got = got_cells.get(key)
        if cell_formula(want) is not None:
            kind = _formula_finding(want, got)
            if kind is not None:
                findings.append(
                    Finding(kind, sheet, coord, what(sheet, coord), cell_formula(want), _show(got))
                )
        elif _label_differs(want, got):
            found = _show(got) if got is not None else None
            findings.append(
                Finding("label-changed", sheet, coord, what(sheet, coord), want.value, found)
            )
    for key, got in got_cells.items():
        coord = got.coordinate
        formula = cell_formula(got)
        # the generator's own formula never calls what is forbidden: only another is read
        theirs = formula is not None and not (
            key in want_cells and cell_formula(want_cells[key]) == formula
        )
        if theirs and SUSPECT.search(formula) and (reason := forbidden(formula)) is not None:
            findings.append(
                Finding("formula-forbidden", sheet, coord, what(sheet, coord), "none", reason)
            )
        if got.value is None or _in_array(arrays, *key):
            continue
        want = want_cells.get(key)
        if want is None or (want.value is None and key not in unlocked):
            findings.append(
                Finding("cell-added", sheet, coord, what(sheet, coord), "an empty cell", _show(got))
            )
    return findings
