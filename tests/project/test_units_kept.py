"""Units end to end: an input typed in a unit stays in that unit beside the model's number, on
the Inputs sheet (live), in the report, and in what extract writes back."""

from __future__ import annotations

from dataclasses import replace

import openpyxl
import pytest

from photocost.boundary.recalc import libreoffice_recalculate, read_values
from photocost.project.scenario import parse_scenario
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.read import scenario_from_workbook

from ..cli.test_first_project import with_input
from ..conftest import run
from ..harness import require_libreoffice

#: Ada County with its area in km² and its fuel economy as a consumption (L/100 km)
TYPED = with_input("A", '{ value = 906.5, sigma = 100, unit = "km2" }').replace(
    "TMPG = { value = 8, sigma = 1", 'TMPG = { value = 29.4, sigma = 3.7, unit = "L/100 km"'
)
A_ROW, TMPG_ROW = L.input_row(0), L.input_row(12)


def test_the_inputs_sheet_and_extract_keep_the_typed_units(tmp_path):
    scenario = parse_scenario(TYPED)
    assert scenario.inputs["A"].value == 906.5e6  # the model's m², by hand
    path = tmp_path / "typed.xlsx"
    build_workbook(scenario, 0).save(path)
    shown = read_values(path, [(L.INPUTS_SHEET, f"{L.ENTERED_COL}{r}") for r in (A_ROW, TMPG_ROW)])
    assert list(shown.values()) == ["906.5 ± 100 km2", "29.4 ± 3.7 L/100 km"]
    back = scenario_from_workbook(openpyxl.load_workbook(path), str(path))
    assert back.inputs["A"] == scenario.inputs["A"]
    assert back.inputs["TMPG"].unit == "L/100 km"
    assert back.inputs["TMPG"].value == pytest.approx(scenario.inputs["TMPG"].value, rel=1e-11)
    out = tmp_path / "back.toml"
    result = run("extract", str(path), "-o", str(out))
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    # into the file it was built from (the workbook keeps its text): its own lines as typed
    assert '\nA = { value = 906.5, sigma = 100, unit = "km2" }\n' in text
    assert 'TMPG = { value = 29.4, sigma = 3.7, unit = "L/100 km" }' in text
    assert parse_scenario(text).inputs == scenario.inputs
    # a workbook that keeps no text: into the blank template, its explanations kept
    build_workbook(replace(scenario, text=""), 0).save(path)
    result = run("extract", str(path), "-o", str(out), "--force")
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    assert 'A = {value = 906.5, sigma = 100.0, unit = "km2"}' in text
    assert 'TMPG = {value = 29.4, sigma = 3.7, unit = "L/100 km"}' in text
    assert "# A: project area (nearly rectangular), in m² (> 0)\n" in text
    assert parse_scenario(text).inputs == scenario.inputs


def test_the_report_shows_the_typed_units(tmp_path):
    path = tmp_path / "typed.toml"
    path.write_text(TYPED, encoding="utf-8")
    output = run("estimate", str(path)).output
    rows = {s: next(x for x in output.splitlines() if f"({s})" in x) for s in ("A", "TMPG")}
    assert "906.5 ± 100  km2" in rows["A"] and "29.4 ± 3.7  L/100 km" in rows["TMPG"]
    assert "A, TMPG in the units typed (the partial per that unit);" in output


def _typed_over(path, text: str, row: int, value: float):
    """``text`` built at ``path``, the Inputs sheet's value in ``row`` typed over."""
    build_workbook(parse_scenario(text), 0).save(path)
    wb = openpyxl.load_workbook(path)
    wb[L.INPUTS_SHEET][f"{L.VALUE_COL}{row}"] = value
    wb.save(path)
    return path


@pytest.mark.libreoffice
def test_an_edited_value_shows_in_its_typed_unit_after_libreoffice(tmp_path):
    require_libreoffice()
    path = _typed_over(tmp_path / "typed.xlsx", TYPED, A_ROW, 1.2e9)  # the model's m²
    (out,) = libreoffice_recalculate([path], tmp_path / "out")
    ref = (L.INPUTS_SHEET, f"{L.ENTERED_COL}{A_ROW}")
    # shown with the decimals the value needs now (906.5 as built had one; 1,200 has none)
    assert read_values(out, [ref])[ref] == "1,200 ± 100 km2"
    back = scenario_from_workbook(openpyxl.load_workbook(out), str(out))
    assert (back.inputs["A"].value, back.inputs["A"].unit) == (1.2e9, "km2")


#: Ada County laid out as a corridor typed the American way (its area, 906.5 km², is
#: 45.04 mi × 7.8 mi within the block's 5 %)
CORRIDOR = TYPED.replace("[inputs]", '[block]\nlength = "45 mi"\nwidth = "7.8 mi"\n\n[inputs]')
BLOCK_ROW = L.BLOCK_ROWS["length"]


def test_a_block_typed_in_miles_stays_in_miles(tmp_path):
    scenario = parse_scenario(CORRIDOR)
    assert scenario.block.length == pytest.approx(45 * 1609.344, rel=1e-15)  # by hand
    path = tmp_path / "corridor.xlsx"
    build_workbook(scenario, 0).save(path)
    ref = (L.INPUTS_SHEET, f"{L.ENTERED_COL}{BLOCK_ROW}")
    assert read_values(path, [ref])[ref] == "45 mi"
    out = tmp_path / "back.toml"
    result = run("extract", str(path), "-o", str(out))
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    assert '[block]\nlength = "45 mi"\nwidth = "7.8 mi"\n' in text
    assert text.index("[block]") < text.index("[inputs]")  # the tables in the templates' order
    assert parse_scenario(text).block == scenario.block


@pytest.mark.libreoffice
def test_an_edited_block_side_stays_in_its_unit_after_libreoffice(tmp_path):
    require_libreoffice()
    path = _typed_over(tmp_path / "corridor.xlsx", CORRIDOR, BLOCK_ROW, 72_420.48)  # 45.0 mi
    (out,) = libreoffice_recalculate([path], tmp_path / "out")
    ref = (L.INPUTS_SHEET, f"{L.ENTERED_COL}{BLOCK_ROW}")
    assert read_values(out, [ref])[ref] == "45 mi"
    wb = openpyxl.load_workbook(out)
    wb[L.INPUTS_SHEET][f"{L.VALUE_COL}{BLOCK_ROW}"] = 72_420.48 + 804.672  # half a mile more
    wb.save(out)
    back = scenario_from_workbook(openpyxl.load_workbook(out), str(out))
    assert (back.block.length_unit, back.block.typed("length")) == ("mi", (45.5, "mi"))
