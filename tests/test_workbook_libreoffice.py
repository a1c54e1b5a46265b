"""The workbook recalculated by real LibreOffice (headless) agrees with the reference at 1e-9.

LibreOffice opens each file with recalculation forced, saves it as xlsx, and the values it
computed are read back. In CI these tests must run (``PHOTOCOST_REQUIRE_LIBREOFFICE``).
"""

from __future__ import annotations

import numpy as np
import openpyxl
import openpyxl.utils
import openpyxl.worksheet.cell_range
import pytest

from photocost.core.catalogue import OUTPUTS
from photocost.io.recalc import libreoffice_recalculate, read_values
from photocost.workbook import layout as L
from photocost.workbook.fingerprint import fingerprint

from .conftest import random_inputs
from .harness import (
    OUTPUT_REFS,
    RESULT_REFS,
    RISK_RESULT_REFS,
    error_cells,
    expected,
    expected_risk,
    mismatches,
    require_libreoffice,
    write_inputs,
)

RANDOM_VECTORS = 20

pytestmark = pytest.mark.libreoffice


def all_values(path):
    """Every cell value of a saved workbook (for the error-value scan)."""
    import openpyxl

    wb = openpyxl.load_workbook(path, data_only=True, read_only=True)
    try:
        return {
            (ws.title, cell.coordinate): cell.value
            for ws in wb.worksheets
            for row in ws.iter_rows()
            for cell in row
            if getattr(cell, "value", None) is not None
        }
    finally:
        wb.close()


@pytest.fixture(scope="module")
def recalculated(tmp_path_factory, built, ada, brown):
    """Both calibration workbooks and 20 edited copies, recalculated in one LibreOffice run."""
    require_libreoffice()
    src = tmp_path_factory.mktemp("lo-in")
    cases = {"ada": (ada.values(), ada.sigmas()), "brown": (brown.values(), brown.sigmas())}
    files = {}
    for name in ("ada", "brown"):
        files[name] = src / f"{name}.xlsx"
        files[name].write_bytes(built[name].read_bytes())
    rng = np.random.default_rng(77)
    for k in range(RANDOM_VECTORS):
        values = random_inputs(rng, ada.values())
        sigmas = {s: abs(v) * rng.uniform(0.0, 0.3) for s, v in values.items()}
        name = f"random{k:02d}"
        files[name] = src / f"{name}.xlsx"
        files[name].write_bytes(built["ada"].read_bytes())
        write_inputs(files[name], values, sigmas)  # edited as a user would
        cases[name] = (values, sigmas)
    before = {name: path.read_bytes() for name, path in files.items()}
    out = libreoffice_recalculate(files.values(), tmp_path_factory.mktemp("lo-out"))
    # the originals are never modified
    assert all(files[name].read_bytes() == data for name, data in before.items())
    return {name: (path, cases[name]) for name, path in zip(files, out, strict=True)}


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_calibration_workbooks(recalculated, name):
    path, (values, sigmas) = recalculated[name]
    actual = read_values(path, RESULT_REFS)
    assert mismatches(actual, expected(values, sigmas), name) == []
    assert (actual[OUTPUT_REFS["N"]] is None) == (name == "ada")


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_no_formula_evaluates_to_an_error(recalculated, name):
    path, _ = recalculated[name]
    assert error_cells(all_values(path)) == []


def test_random_edited_workbooks(recalculated):
    problems = []
    for name, (path, (values, sigmas)) in recalculated.items():
        if name.startswith("random"):
            problems += mismatches(read_values(path, RESULT_REFS), expected(values, sigmas), name)
    assert problems == []


def test_libreoffice_keeps_every_formula_and_name(recalculated, built):
    # part by part, as XlsxWriter compares with files Excel saved: LibreOffice parsed every
    # formula and defined name and wrote them back unchanged, so nothing was "repaired"
    ours = fingerprint(built["ada"])
    theirs = fingerprint(recalculated["ada"][0])
    assert theirs["sheets"] == ours["sheets"]
    assert theirs["names"] == ours["names"]

    # LibreOffice writes functions it does not know (the add-in's) in lower case: compare
    # formulas without regard to case, as Excel reads them; and it stores the values of an
    # array formula's other cells, which are results, not content: leave those out
    def folded(value):
        if isinstance(value, tuple):
            return (*value[:2], value[2].upper())
        return value.upper() if isinstance(value, str) and value.startswith("=") else value

    spilled = set()
    for (sheet, anchor), value in ours["cells"].items():
        if isinstance(value, tuple):
            for row in openpyxl.worksheet.cell_range.CellRange(value[1]).cells:
                spilled.add((sheet, openpyxl.utils.get_column_letter(row[1]) + str(row[0])))
            spilled.discard((sheet, anchor))
    ours_cells = {k: folded(v) for k, v in ours["cells"].items()}
    theirs_cells = {k: folded(v) for k, v in theirs["cells"].items() if k not in spilled}
    diff = {
        k for k in set(ours_cells) | set(theirs_cells) if ours_cells.get(k) != theirs_cells.get(k)
    }
    assert diff == set()


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_calibration_risk_sheets(recalculated, name):
    path, (values, sigmas) = recalculated[name]
    actual = read_values(path, RISK_RESULT_REFS)
    assert mismatches(actual, expected_risk(values, sigmas), name) == []


def test_random_edited_risk_sheets(recalculated):
    problems = []
    for name, (path, (values, sigmas)) in recalculated.items():
        if name.startswith("random"):
            actual = read_values(path, RISK_RESULT_REFS)
            problems += mismatches(actual, expected_risk(values, sigmas), name)
    assert problems == []


def test_libreoffice_computes_every_trial_cell(recalculated):
    # every cell of every trial column holds a number (none dropped, none an error); only an
    # excluded trial's kept cost is blank
    path, _ = recalculated["ada"]
    wb = openpyxl.load_workbook(path, data_only=True, read_only=True)
    first = L.TRIAL_FIRST_ROW
    rows = list(wb[L.TRIALS].iter_rows(min_row=first, max_row=first + 999, values_only=True))
    wb.close()
    columns = openpyxl.utils.column_index_from_string(L.EXCLUDED_COL)
    numbers = sum(
        isinstance(v, (int, float)) for row in rows for v in row[:columns] if v is not None
    )
    n_column = L.TRIAL_OUTPUT_FIRST_COL + [s.symbol for s in OUTPUTS].index("N") - 1
    # N is blank without monumentation (Ada County has none): every other cell is a number
    assert numbers == 1000 * (columns - 1)
    assert all(row[n_column] is None for row in rows)
