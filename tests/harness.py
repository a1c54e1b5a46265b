"""The harness that ties the two encodings together: workbook cells vs the Python reference.

It knows where the generated workbook keeps its inputs and results (from the layout) and what
the reference says they must be; each engine test recomputes the workbook its own way and calls
:func:`mismatches`.
"""

from __future__ import annotations

import os
import shutil

import openpyxl
import pytest

from photocost.core.catalogue import INPUT_SYMBOLS, INPUTS
from photocost.project.estimate import run_estimate
from photocost.project.scenario import InputValue, Project, Scenario
from photocost.verify.numbers.compare import (
    RESULT_REFS,
    RISK_RESULT_REFS,
    RTOL,
    Expected,
    differences,
    reference_cells,
    risk_cells,
)
from photocost.workbook import layout as L

VALUE_REFS, SIGMA_REFS = L.VALUE_REFS, L.SIGMA_REFS
INPUT_REFS = VALUE_REFS + SIGMA_REFS
OUTPUT_REFS, SHARE_REFS, SIGMA_REF, FLAG_REFS = (
    L.OUTPUT_REFS,
    L.SHARE_REFS,
    L.SIGMA_CELL,
    L.FLAG_REFS,
)
__all__ = ["RESULT_REFS", "RISK_RESULT_REFS", "expected", "expected_risk", "mismatches"]


def input_vector(values: dict[str, float], sigmas: dict[str, float]) -> list[float]:
    """Values then sigmas, in the order of INPUT_REFS."""
    return [values[s.symbol] for s in INPUTS] + [sigmas[s.symbol] for s in INPUTS]


def expected(values: dict[str, float], sigmas: dict[str, float]) -> dict[tuple, Expected]:
    """What the reference says every compared cell must hold (value None for a blank cell)."""
    inputs = {s: InputValue(values[s], sigmas[s]) for s in INPUT_SYMBOLS}
    return reference_cells(run_estimate(Scenario(Project(), inputs)))


def expected_risk(
    values: dict[str, float],
    sigmas: dict[str, float],
    trials: int = 1_000,
    seed: int = 1,
    chosen: float = 95.0,
) -> dict[tuple, Expected]:
    """What the reference says the Risk sheet and the bid must hold on these trials."""
    inputs = {s: InputValue(values[s], sigmas[s]) for s in INPUT_SYMBOLS}
    est = run_estimate(Scenario(Project(), inputs), mc_samples=trials, seed=seed)
    return risk_cells(est, chosen)


def mismatches(actual: dict, want: dict[tuple, Expected], label: str = "") -> list[str]:
    """Every compared cell whose value disagrees with the reference beyond the tolerance."""
    return [
        f"{label} {ref}: workbook {actual.get(ref)!r}, reference {want[ref].value!r} "
        f"(rel {rel:.2e})"
        for ref, rel in differences(actual, want).items()
        if not rel <= RTOL
    ]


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


def require_gnumeric() -> str:
    """The ssconvert path; skip without it, except where CI requires Gnumeric."""
    ssconvert = shutil.which("ssconvert")
    if ssconvert is None:
        if os.environ.get("PHOTOCOST_REQUIRE_GNUMERIC"):
            pytest.fail("Gnumeric (ssconvert) is required here but not installed")
        pytest.skip("Gnumeric (ssconvert) is not installed")
    return ssconvert


ERROR_VALUES = ("#DIV/0!", "#VALUE!", "#NAME?", "#REF!", "#N/A", "#NUM!", "#NULL!", "Err:")


def error_cells(values: dict) -> list:
    """Cells whose value is a spreadsheet error."""
    return [ref for ref, v in values.items() if isinstance(v, str) and v.startswith(ERROR_VALUES)]


def tamper(path, change):
    """Load a workbook, apply ``change`` to it, save it in place: a tamperer's edit."""
    wb = openpyxl.load_workbook(path)
    change(wb)
    wb.save(path)
    return path
