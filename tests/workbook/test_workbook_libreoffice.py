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

from photocost.boundary.recalc import libreoffice_recalculate, read_values
from photocost.core.catalogue import INPUTS, OUTPUTS
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.fingerprint import fingerprint

from ..conftest import SMALL_TRIALS, random_inputs
from ..harness import (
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

RANDOM_VECTORS = 10
FORGED_TPCOST, FORGED_BID = L.OUTPUT_REFS["TPCOST"], L.BID_TOTAL_REF

#: one worker recalculates every file of this module, in one LibreOffice run
pytestmark = [pytest.mark.libreoffice, pytest.mark.xdist_group("libreoffice-workbooks")]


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
def recalculated(tmp_path_factory, built, built_small, ada, brown):
    """Both calibration workbooks and RANDOM_VECTORS edited copies of the SMALL_TRIALS-trial
    build (with and without monumentation in turn), recalculated in one LibreOffice run: the
    1,000-trial Risk sheet is the calibration files' (a trial is the same formulas in every
    row), the edits are about the inputs reaching every statistic."""
    require_libreoffice()
    src = tmp_path_factory.mktemp("lo-in")
    cases = {"ada": (ada.values(), ada.sigmas()), "brown": (brown.values(), brown.sigmas())}
    files = {}
    for name in ("ada", "brown"):
        files[name] = src / f"{name}.xlsx"
        files[name].write_bytes(built[name].read_bytes())
    rng = np.random.default_rng(77)
    for k in range(RANDOM_VECTORS):
        values = random_inputs(rng, ada.values(), zeros=k % 2 == 0)
        sigmas = {s: abs(v) * rng.uniform(0.0, 0.3) for s, v in values.items()}
        name = f"random{k:02d}"
        files[name] = src / f"{name}.xlsx"
        files[name].write_bytes(built_small.read_bytes())
        write_inputs(files[name], values, sigmas)  # edited as a user would
        cases[name] = (values, sigmas)
    # the saved TPCOST and bid forged: LibreOffice must compute them, not show the forgery
    forged = build_workbook(ada, SMALL_TRIALS)
    forged.cached[FORGED_TPCOST[0]][FORGED_TPCOST[1]] = 1.0
    forged.cached[FORGED_BID[0]][FORGED_BID[1]] = 2.0
    files["forged"] = src / "forged.xlsx"
    forged.save(files["forged"])
    assert read_values(files["forged"], [FORGED_TPCOST]) == {FORGED_TPCOST: 1.0}
    cases["forged"] = cases["ada"]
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
    ours_cells = {k: folded(v) for k, v in ours["cells"].items() if k not in spilled}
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
            problems += mismatches(actual, expected_risk(values, sigmas, SMALL_TRIALS), name)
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
    # N is blank without monumentation (Ada County has none), and the room of the inputs
    # beyond the 37 (its uniform and draw columns) is empty for a job that states none:
    # every other cell is a number
    unused = 2 * (L.PRICED_ROOM - len(INPUTS))
    # the room of 9: the block's two sides and a control method's seven inputs
    assert unused == 2 * 9 and numbers == 1000 * (columns - 1 - unused)
    assert all(row[n_column] is None for row in rows)


#: the Add-in sheet's calls of the add-in: LibreOffice has no add-in, so they are blank there
#: (IFERROR), while the file carries what the add-in computes
ADDIN_CALLS = [f"B{r}" for r in range(5, 11)] + [f"D{r}" for r in range(5, 10)]


def _saved_values(path):
    """Every formula cell's saved value: (sheet, cell) → value (None where none is saved)."""
    formulas = openpyxl.load_workbook(path)
    cached = all_values(path)
    refs = set()
    for ws in formulas.worksheets:
        for r in ws.array_formulae.values():  # an array's every cell, its anchor's formula
            for row, column in openpyxl.worksheet.cell_range.CellRange(r).cells:
                refs.add((ws.title, openpyxl.utils.get_column_letter(column) + str(row)))
        for row in ws.iter_rows():
            for cell in row:
                if isinstance(cell.value, str) and cell.value.startswith("="):
                    refs.add((ws.title, cell.coordinate))
    return {ref: cached.get(ref) for ref in refs}


def _same(saved, computed) -> bool:
    if saved == "" or computed == "":
        return saved in ("", None) and computed in ("", None)
    if isinstance(saved, bool) or isinstance(computed, bool):
        return saved == computed
    if isinstance(saved, (int, float)) and isinstance(computed, (int, float)):
        return abs(saved - computed) <= 1e-9 * max(abs(saved), abs(computed), 1e-3)
    return saved == computed


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_every_saved_value_is_what_libreoffice_computes(recalculated, built, name):
    # a fresh build carries the reference's value in every formula cell (and every cell of a
    # small array): LibreOffice, recalculating the file from its formulas, gets the same
    saved = {ref: v for ref, v in _saved_values(built[name]).items() if v is not None}
    path, _ = recalculated[name]
    computed = all_values(path)
    addin = {(L.ADDIN, c) for c in ADDIN_CALLS}
    first = L.ADDIN_CONTRIBUTIONS_FIRST_ROW
    addin |= {(L.ADDIN, f"{c}{r}") for c in "ABC" for r in range(first, first + 38)}
    problems = [
        f"{ref}: saved {value!r}, LibreOffice {computed.get(ref)!r}"
        for ref, value in saved.items()
        if ref not in addin and not _same(value, computed.get(ref))
    ]
    assert len(saved) > 2_000
    assert problems == []
    # without the add-in its calls are blank in LibreOffice, not an error
    assert all(computed.get(ref) in (None, "") for ref in addin)


def test_libreoffice_recalculates_rather_than_reading_saved_values(recalculated, ada):
    # the harness's LibreOffice must compute the formulas, not show the values a file carries:
    # a file whose saved TPCOST and bid are wrong comes back with the right ones
    path, (values, sigmas) = recalculated["forged"]
    got = read_values(path, [FORGED_TPCOST, FORGED_BID])
    want = expected(values, sigmas)
    assert mismatches(got, {FORGED_TPCOST: want[FORGED_TPCOST]}) == []
    assert got[FORGED_BID] > 100_000
