"""The scenario file's text travels in the workbook (issue 40, item 6): ``extract`` writes the
workbook's values back into the person's own file, its comments, table order and typed units
kept, and ``extract`` then ``build`` gives the same workbook, byte for byte. The text lives on
the hidden Scenario sheet; LibreOffice's and Gnumeric's saves keep it; a forged line in it
never reaches the extracted values."""

from __future__ import annotations

from dataclasses import replace

import openpyxl
import pytest

from photocost.project.scenario import load_scenario, parse_scenario, template_path
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.read import scenario_from_workbook
from photocost.workbook.scenario_text_sheet import MAX_LINES

from ..conftest import SCENARIOS, run, run_ok
from ..harness import require_gnumeric, require_libreoffice
from ..lo_edit import libreoffice_type

US_JOB = SCENARIOS / "us_corridor.toml"
#: every shipped scenario and the US corridor job, each as a user's own file
SHIPPED = ("ada_county_1978.toml", "ada_county_risk.toml", "ada_county_calibrated.toml",
           "brown_2024.toml")  # fmt: skip
FILES = [template_path(n) for n in SHIPPED] + [US_JOB]


def _comments(text: str) -> list[str]:
    return [line[line.index("#") :] for line in text.splitlines() if "#" in line]


def _tables(text: str) -> list[str]:
    return [line.split("]")[0] + "]" for line in text.splitlines() if line.startswith("[")]


@pytest.mark.parametrize("source", FILES, ids=lambda p: p.name)
def test_extract_then_build_gives_the_same_file_and_the_same_workbook(
    tmp_path, monkeypatch, source
):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    if "calibrated" in source.name:  # its profile beside it, as the template has it
        (tmp_path / "back").mkdir()
        for name in ("example_profile.toml",):
            (tmp_path / "back" / name).write_text(template_path(name).read_text("utf-8"), "utf-8")
    first, back = tmp_path / "first.xlsx", tmp_path / "back" / source.name
    back.parent.mkdir(exist_ok=True)
    run_ok("build", str(source), "-o", str(first))
    run_ok("extract", str(first), "-o", str(back))
    assert back.read_text(encoding="utf-8") == source.read_text(encoding="utf-8")
    again = tmp_path / "again.xlsx"
    run_ok("build", str(back), "-o", str(again))
    assert again.read_bytes() == first.read_bytes()


def test_an_edit_made_in_libreoffice_comes_back_into_the_users_file(tmp_path):
    require_libreoffice()
    built, typed = tmp_path / "job.xlsx", tmp_path / "typed.xlsx"
    run_ok("build", str(US_JOB), "-o", str(built))
    edits = [  # with a block A is its length × width: the length alone is typed (issue 41)
        (L.INPUTS_SHEET, f"{L.SIGMA_COL}{L.input_row(0)}", "4000000"),  # A's sigma, in m²
        (L.INPUTS_SHEET, f"{L.VALUE_COL}{L.BLOCK_ROWS['length']}", "33796.224"),  # 21 mi
    ]
    libreoffice_type([(built, typed, edits)])
    out = tmp_path / "back.toml"
    run_ok("extract", str(typed), "-o", str(out))
    mine, back = US_JOB.read_text(encoding="utf-8"), out.read_text(encoding="utf-8")
    assert _comments(back) == _comments(mine) and _tables(back) == _tables(mine)
    changed = [(a, b) for a, b in zip(mine.splitlines(), back.splitlines(), strict=True) if a != b]
    area = 21 * 5280 * 3900 / 43_560  # 21 mi × 3,900 ft in acres (NIST's), the block's
    assert changed == [
        ('length = "20 mi"  # along the highway', 'length = "21 mi"  # along the highway'),
        ('A = { value = 9490, sigma = 949, unit = "acres" }',
         f'A = {{value = {area:.12g}, sigma = {4e6 / 4046.8564224:.12g}, unit = "acres"}}'),
    ]  # fmt: skip
    back_a = load_scenario(out).inputs["A"]
    assert back_a.value == pytest.approx(33796.224 * 3900 * 0.3048, rel=1e-12)
    assert back_a.sigma == pytest.approx(4e6, rel=1e-11)


@pytest.mark.parametrize("program", ["libreoffice", "gnumeric"])
def test_a_save_by_another_program_keeps_the_text(tmp_path, program):
    from photocost.boundary.recalc import gnumeric_recalculate, libreoffice_recalculate

    path = tmp_path / "job.xlsx"
    build_workbook(load_scenario(US_JOB), 50).save(path)
    if program == "libreoffice":
        require_libreoffice()
        (saved,) = libreoffice_recalculate([path], tmp_path / "out")
    else:
        require_gnumeric()
        saved = gnumeric_recalculate(path, tmp_path / "out")
    wb = openpyxl.load_workbook(saved)
    # LibreOffice keeps the sheet hidden; Gnumeric shows it (its xlsx reader drops the state)
    assert wb[L.SCENARIO_TEXT].sheet_state == ("hidden" if program == "libreoffice" else "visible")
    assert scenario_from_workbook(wb, str(saved)).text == US_JOB.read_text(encoding="utf-8")
    result = run("verify", str(saved))
    assert result.exit_code == 0, result.output
    assert "not verifiable from the file alone: the hidden Scenario sheet's text" in result.output


def test_a_forged_line_in_the_text_never_reaches_the_extracted_values(tmp_path):
    path = tmp_path / "job.xlsx"
    build_workbook(load_scenario(US_JOB), 50).save(path)
    wb = openpyxl.load_workbook(path)
    ws = wb[L.SCENARIO_TEXT]
    rows = {ws[f"A{r}"].value: r for r in range(L.SCENARIO_TEXT_FIRST_ROW, ws.max_row + 1)}
    ws[f"A{rows['[inputs]']}"] = "[inputs]\nFORGED = 1"  # a key no scenario has
    p80 = 'contingency = "P80"'
    ws[f"A{rows[p80]}"] = 'contingency = "P99"\nmade_up = true'
    ws[f"A{ws.max_row + 2}"] = '[calibration]\nprofile = "elsewhere.toml"'
    wb.save(path)
    out = tmp_path / "back.toml"
    run_ok("extract", str(path), "-o", str(out), "--force")
    text = out.read_text(encoding="utf-8")
    for forged in ("FORGED", "P99", "made_up", "[calibration]", "elsewhere"):
        assert forged not in text, forged
    assert 'contingency = "P80"' in text
    assert replace(parse_scenario(text), origin="") == replace(load_scenario(US_JOB), origin="")


def test_a_text_too_long_to_keep_is_said_and_extract_uses_the_blank_template(tmp_path):
    long = US_JOB.read_text(encoding="utf-8") + "#\n" * MAX_LINES
    scenario = parse_scenario(long, str(tmp_path / "long.toml"))
    path = tmp_path / "long.xlsx"
    build_workbook(scenario, 50).save(path)
    wb = openpyxl.load_workbook(path)
    note = wb[L.SCENARIO_TEXT][f"A{L.SCENARIO_TEXT_FIRST_ROW}"].value
    assert note.startswith("The scenario file's text is not kept here: ") and "10,000 lines" in note
    out = tmp_path / "back.toml"
    run_ok("extract", str(path), "-o", str(out))
    text = out.read_text(encoding="utf-8")
    assert text.startswith("# extracted from long.xlsx by photocost extract\n")
    assert replace(parse_scenario(text), origin="") == replace(scenario, origin="")
