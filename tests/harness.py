"""The harness that ties the two encodings together: workbook cells vs the Python reference.

It knows where the generated workbook keeps its inputs and results (from the layout) and what
the reference says they must be; each engine test recomputes the workbook its own way and calls
:func:`mismatches`.
"""

from __future__ import annotations

import math
import os
import shutil

import openpyxl
import pytest

from photocost.core.catalogue import INPUTS
from photocost.core.limits import limit_warnings
from photocost.core.model import evaluate
from photocost.core.uncertainty import model_error_budget
from photocost.workbook import layout as L
from photocost.workbook.sheets import CHECK_FLAG_COL

#: relative tolerance of every comparison
RTOL = 1e-9
#: a share is a part of 100 %: its tolerance is relative to the whole, not to itself, so that a
#: share of 1e-20 % (noise on both sides) does not fail
SHARE_SCALE = 100.0

VALUE_REFS, SIGMA_REFS = L.VALUE_REFS, L.SIGMA_REFS
INPUT_REFS = VALUE_REFS + SIGMA_REFS
OUTPUT_REFS, SHARE_REFS, SIGMA_REF = L.OUTPUT_REFS, L.SHARE_REFS, L.SIGMA_CELL
CHECK_CODES = ("control", "height", "flight_lines", "monument_day", "inputs")
FLAG_REFS = {code: (L.CHECKS, f"{CHECK_FLAG_COL}{5 + i}") for i, code in enumerate(CHECK_CODES)}
RESULT_REFS = [*OUTPUT_REFS.values(), SIGMA_REF, *SHARE_REFS.values(), *FLAG_REFS.values()]


def input_vector(values: dict[str, float], sigmas: dict[str, float]) -> list[float]:
    """Values then sigmas, in the order of INPUT_REFS."""
    return [values[s.symbol] for s in INPUTS] + [sigmas[s.symbol] for s in INPUTS]


def expected(values: dict[str, float], sigmas: dict[str, float]) -> dict[tuple, float | None]:
    """What the reference says every compared cell must hold (None for a blank cell)."""
    out = evaluate(values)
    budget = model_error_budget(values, sigmas)
    codes = {w.code for w in limit_warnings(values, out)}
    want: dict[tuple, float | None] = {}
    for symbol, ref in OUTPUT_REFS.items():
        value = float(out[symbol])
        want[ref] = None if math.isnan(value) else value
    want[SIGMA_REF] = budget.sigma
    for symbol, ref in SHARE_REFS.items():
        want[ref] = budget.shares[symbol]
    for code, ref in FLAG_REFS.items():
        want[ref] = 1.0 if code in codes else 0.0
    return want


def mismatches(actual: dict, want: dict, label: str = "") -> list[str]:
    """Every compared cell whose value disagrees with the reference beyond the tolerance."""
    shares = set(SHARE_REFS.values())
    problems = []
    for ref, w in want.items():
        a = actual.get(ref)
        if w is None or a is None or isinstance(a, str):
            if a != w:
                problems.append(f"{label} {ref}: workbook {a!r}, reference {w!r}")
            continue
        scale = max(abs(w), SHARE_SCALE) if ref in shares else abs(w)
        if not abs(a - w) <= RTOL * scale:
            rel = abs(a - w) / scale if scale else math.inf
            problems.append(f"{label} {ref}: workbook {a!r}, reference {w!r} (rel {rel:.2e})")
    return problems


def write_inputs(path, values: dict[str, float], sigmas: dict[str, float]) -> None:
    """Type new inputs into a built workbook, as a user would, and save it."""
    wb = openpyxl.load_workbook(path)
    ws = wb[L.INPUTS_SHEET]
    for (_sheet, cell), v in zip(INPUT_REFS, input_vector(values, sigmas), strict=True):
        ws[cell] = v
    wb.save(path)


def require_libreoffice() -> str:
    """The soffice path; skip without it, except where CI requires LibreOffice."""
    soffice = shutil.which("soffice") or shutil.which("libreoffice")
    if soffice is None:
        if os.environ.get("PHOTOCOST_REQUIRE_LIBREOFFICE") or os.environ.get("CI"):
            pytest.fail("LibreOffice (soffice) is required here but not installed")
        pytest.skip("LibreOffice (soffice) is not installed")
    return soffice


ERROR_VALUES = ("#DIV/0!", "#VALUE!", "#NAME?", "#REF!", "#N/A", "#NUM!", "#NULL!", "Err:")


def error_cells(values: dict) -> list:
    """Cells whose value is a spreadsheet error."""
    return [ref for ref, v in values.items() if isinstance(v, str) and v.startswith(ERROR_VALUES)]
