"""The round trip: an edited workbook back to a scenario file, and rebuilt by the generator."""

from __future__ import annotations

import shutil

import openpyxl
import pytest

from photocost.core.catalogue import INPUT_SYMBOLS
from photocost.project.scenario import load_scenario
from photocost.workbook import layout as L
from photocost.workbook.fingerprint import fingerprint

from ..conftest import run


def value_cell(symbol: str, col: str = L.VALUE_COL) -> str:
    return f"{col}{L.input_row(INPUT_SYMBOLS.index(symbol))}"


@pytest.fixture
def edited(tmp_path, built):
    """A built workbook in which a user changed inputs, a note and the project metadata."""
    path = tmp_path / "edited.xlsx"
    shutil.copyfile(built["ada"], path)
    wb = openpyxl.load_workbook(path)
    ws = wb[L.INPUTS_SHEET]
    ws[value_cell("NSJ")] = 420
    ws[value_cell("CPOP", L.SIGMA_COL)] = 25.5
    ws[value_cell("TSM")] = 0.75
    ws[value_cell("CCP", L.NOTE_COL)] = 'quote from "Acme Photo", 2026'
    bid = wb[L.PRICING]  # the one editable place of the project's metadata
    bid[L.bid_meta_cell("project")] = "Boise bypass control"
    bid[L.bid_meta_cell("client")] = "ITD District 3"
    bid[L.bid_meta_cell("estimator")] = "R. Surveyor"
    wb.save(path)
    return path


def test_extract_writes_the_edited_inputs(tmp_path, edited):
    out = tmp_path / "job.toml"
    before = edited.read_bytes()
    result = run("extract", edited, "-o", out)
    assert result.exit_code == 0, result.output
    assert edited.read_bytes() == before
    scenario = load_scenario(out)
    assert scenario.project.name == "Boise bypass control"
    assert scenario.project.client == "ITD District 3"
    assert scenario.project.cost_year == 1978
    assert scenario.inputs["NSJ"].value == 420
    assert scenario.inputs["CPOP"].sigma == 25.5
    assert scenario.inputs["TSM"].value == 0.75
    assert scenario.inputs["CCP"].note == 'quote from "Acme Photo", 2026'
    assert scenario.inputs["AE"].source == "R"
    assert scenario.bid.estimator == "R. Surveyor"
    assert (scenario.bid.overhead, scenario.bid.contingency_percentile) == (0.15, 80.0)


def test_extract_refuses_a_tampered_workbook_unless_forced(tmp_path, edited):
    wb = openpyxl.load_workbook(edited)
    wb["Model"]["F10"] = 1.0
    wb.save(edited)
    out = tmp_path / "job.toml"
    result = run("extract", edited, "-o", out)
    assert result.exit_code == 2
    assert "Model!F10" in result.output and "--force" in result.output
    assert not out.exists()
    assert run("extract", edited, "-o", out, "--force").exit_code == 0
    assert load_scenario(out).inputs["NSJ"].value == 420


def test_extract_never_overwrites_without_force(tmp_path, edited):
    out = tmp_path / "job.toml"
    out.write_text("# my own notes\n")
    result = run("extract", edited, "-o", out)
    assert result.exit_code == 2
    assert out.read_text() == "# my own notes\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["edited.xlsx", "job.toml"]


def test_build_from_an_old_workbook_keeps_inputs_and_metadata(tmp_path, edited):
    new = tmp_path / "rebuilt.xlsx"
    result = run("build", "--from", edited, "-o", new)
    assert result.exit_code == 0, result.output
    assert "Boise bypass control" in result.output
    old, now = fingerprint(edited), fingerprint(new)
    for symbol in INPUT_SYMBOLS:  # every input value and sigma kept
        for col in (L.VALUE_COL, L.SIGMA_COL):
            ref = (L.INPUTS_SHEET, value_cell(symbol, col))
            assert now["cells"].get(ref) == old["cells"].get(ref), ref
    assert now["cells"][(L.INPUTS_SHEET, value_cell("CCP", L.NOTE_COL))].startswith("quote")
    # and it verifies as the current model
    assert run("verify", new).exit_code == 0


def test_build_from_refuses_to_overwrite(tmp_path, edited):
    target = tmp_path / "target.xlsx"
    target.write_bytes(b"mine")
    assert run("build", "--from", edited, "-o", target).exit_code == 2
    assert target.read_bytes() == b"mine"
