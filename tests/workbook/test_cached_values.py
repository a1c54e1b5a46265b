"""A fresh workbook carries values: previews, Protected View and non-calculating readers show
numbers, and the file still recalculates on open.

That each saved value is what the formulas compute is tested against LibreOffice
(``test_workbook_libreoffice.py``); here, that they are the reference's numbers, in the right
cells, and in the shape Office expects.
"""

from __future__ import annotations

import re
import zipfile

import openpyxl
import pytest

from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.cached_values import MAX_ARRAY_CELLS, fixed

from ..conftest import SCENARIOS
from ..harness import RESULT_REFS, RISK_RESULT_REFS, expected, expected_risk, mismatches


@pytest.fixture(scope="module")
def saved(built):
    """Each calibration workbook read as a previewer reads it: the saved values."""
    return {name: openpyxl.load_workbook(path, data_only=True) for name, path in built.items()}


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_saved_results_are_the_estimates(saved, name, ada, brown):
    # TPCOST, every output, sigma, every share, the flags, the bid and every Risk statistic,
    # read without calculating, equal `photocost estimate` (and its Monte Carlo) at 1e-9
    scenario = {"ada": ada, "brown": brown}[name]
    wb = saved[name]
    refs = list(RESULT_REFS) + list(RISK_RESULT_REFS)
    values = {ref: wb[ref[0]][ref[1]].value for ref in refs}
    want = expected(scenario.values(), scenario.sigmas())
    want.update(expected_risk(scenario.values(), scenario.sigmas()))
    assert mismatches(values, want, name) == []
    assert len(want) > 80


def test_small_arrays_are_saved_in_full(saved):
    # the Add-in sheet's contribution table (an array of 38 rows) carries every value
    first = L.ADDIN_CONTRIBUTIONS_FIRST_ROW
    rows = saved["ada"][L.ADDIN].iter_rows(min_row=first, max_row=first + 37, max_col=3)
    values = [[cell.value for cell in row] for row in rows]
    assert values[0] == ["input", "partial", "share %"]
    assert all(isinstance(v, float) for row in values[1:] for v in row[1:])
    assert abs(sum(row[2] for row in values[1:]) - 100) < 1e-9


def _unsaved(path):
    """Each formula cell saved with an empty value (blank text, t="str", is a value), and the
    empty cells typed a number (``t="n"/>``, which IronCalc reads as 0), by part."""
    empty_value = r'<c r="([A-Z]+[0-9]+)"((?! t="str")[^>])*><f[^>]*>[^<]*</f>'
    found = {}
    with zipfile.ZipFile(path) as zf:
        for part in zf.namelist():
            if part.startswith("xl/worksheets/sheet"):
                xml = zf.read(part).decode()
                assert "<f" in xml or part.endswith("sheet14.xml")  # the Scenario sheet: text
                cells = re.findall(empty_value + r"(?:<v ?/>|<v></v>|</c>)", xml)
                arrays = re.findall(r'<c r="([A-Z]+[0-9]+)"[^>]*><f t="array"', xml)
                found[part] = ({c for c, _ in cells}, set(arrays), len(re.findall('t="n"/>', xml)))
    return found


@pytest.fixture(scope="module")
def grouped(tmp_path_factory):
    """The US corridor job (a block, skewed inputs, a correlated group) as built."""
    from photocost.project.scenario import load_scenario

    path = tmp_path_factory.mktemp("grouped") / "corridor.xlsx"
    scenario = load_scenario(SCENARIOS / "us_corridor.toml")
    build_workbook(scenario, 1000).save(path)
    return path


@pytest.mark.parametrize("name", ["ada", "corridor"])
def test_every_formula_cell_has_a_value(built, grouped, name):
    # no formula is saved with an empty value, except N where it is undefined (blank text),
    # and the Trials sheet's arrays at 1,000 trials, saved with none (MAX_ARRAY_CELLS), and
    # no empty cell is typed a number (issue 45: the group's ρ cells saved empty; t="n")
    path = grouped if name == "corridor" else built["ada"]
    trials_part = "xl/worksheets/sheet9.xml"
    assert openpyxl.load_workbook(path).sheetnames[8] == L.TRIALS
    empty = []
    for part, (cells, arrays, typed_empty) in _unsaved(path).items():
        assert typed_empty == 0, part
        if part == trials_part:  # the arrays' first cells: every other formula saved
            assert len(arrays) > 100 and cells == arrays
            continue
        empty += [(part, c) for c in sorted(cells)]
    assert empty == []


def test_saved_text_and_types(saved):
    wb = saved["ada"]
    # text formulas carry their text, counts their numbers
    assert wb[L.INPUTS_SHEET]["A1"].value == "Inputs: Ada County, Idaho (NOS, 1978)"
    assert wb[L.INPUTS_SHEET][f"{L.CHECK_COL}{L.INPUT_FIRST_ROW}"].value == "OK"
    assert wb[L.CHECKS][f"D{L.CHECKS_FIRST_ROW}"].value == "OK"
    assert wb[L.RISK][L.RISK_KEPT_CELL].value == 1000
    bid_words = wb[L.PRICING][f"A{L.WORDS_ROW}"].value
    assert bid_words.startswith("The bid is $") and "1,000 simulated outcomes" in bid_words


def test_the_file_still_recalculates_on_open(built):
    with zipfile.ZipFile(built["ada"]) as zf:
        book = zf.read("xl/workbook.xml").decode()
    assert re.search(r'<calcPr[^>]*fullCalcOnLoad="1"', book)


def test_a_recorded_value_reaches_its_cell(tmp_path, ada):
    # the writer puts each recorded value in its own cell, typed: a number, a text, a truth
    wb = build_workbook(ada, trials=0)
    model = wb.cached[L.MODEL]
    model["F5"], model["F6"], model["F7"] = 12.5, "text", True
    wb.save(tmp_path / "typed.xlsx")
    read = openpyxl.load_workbook(tmp_path / "typed.xlsx", data_only=True)[L.MODEL]
    assert (read["F5"].value, read["F6"].value, read["F7"].value) == (12.5, "text", True)
    assert openpyxl.load_workbook(tmp_path / "typed.xlsx")[L.MODEL]["F5"].value.startswith("=")


def test_large_trial_tables_save_no_array_value(tmp_path, ada, monkeypatch):
    # a Trials sheet beyond MAX_ARRAY_CELLS saves no value in its arrays, first cells included
    # (Gnumeric takes a first cell's value as the whole array computed); the sheets reading it
    # keep theirs
    from photocost.workbook import cached_values

    monkeypatch.setattr(cached_values, "MAX_ARRAY_CELLS", 100)
    assert MAX_ARRAY_CELLS < 1000 * 108  # the default trials: none
    wb = build_workbook(ada, trials=20)
    wb.save(tmp_path / "anchors.xlsx")
    trials = openpyxl.load_workbook(tmp_path / "anchors.xlsx", data_only=True)[L.TRIALS]
    first = L.TRIAL_FIRST_ROW
    assert trials[f"B{first}"].value is None
    assert trials[f"B{first + 1}"].value is None
    assert isinstance(
        openpyxl.load_workbook(tmp_path / "anchors.xlsx", data_only=True)[L.RISK]["B10"].value,
        float,
    )


@pytest.mark.parametrize(
    ("value", "decimals", "text"),
    [
        (224693.5, 0, "224,694"),  # half away from zero, as FIXED rounds
        (-2.5, 0, "-3"),
        (74.05, 1, "74.1"),  # the decimal the user sees, not the binary double below it
        (-0.4, 0, "0"),
        (1234567.891, 2, "1,234,567.89"),
    ],
)
def test_fixed_writes_as_the_spreadsheet_does(value, decimals, text):
    assert fixed(value, decimals) == text
