"""A workbook of a job whose control is by GPS (issue 46, item 2): the method's inputs on the
Inputs sheet, what it adds written as formulas of the workbook's own (formula_table), and
the two encodings agreeing.

Expected numbers come from the reference (``run_estimate``) of the job, or of the job a
LibreOffice edit makes of it (read back by ``extract``); the engines are LibreOffice and
``formulas``, recomputing every formula cell. The zoo (tests/project/test_zoo.py) takes a
calibrated job by airborne GPS and a corridor by GPS ground control through every honest path.
"""

from __future__ import annotations

from dataclasses import replace

import openpyxl
import pytest

from photocost.core.catalogue import GPS_OUTPUTS, OUTPUTS
from photocost.core.control import AIRBORNE, GPS_CONTROL, METHODS
from photocost.project.control_table import Control
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario, parse_scenario, template_path
from photocost.verify.verifier import verify_workbook
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.formula_table import FORMULAS, model_formulas

from ..conftest import ROOT, run
from ..harness import require_libreoffice, tamper

ADA = template_path("ada_county_2024.toml").read_text(encoding="utf-8")
TABLE = (ROOT / "templates" / "gps_control_2024.toml").read_text(encoding="utf-8")


def _plan(method: str) -> str:
    table = TABLE.replace('method = "airborne GPS"', f'method = "{method}"')
    if method == GPS_CONTROL:  # airborne GPS's input: a workbook holds the method's only
        table = "\n".join(ln for ln in table.splitlines() if not ln.startswith("FHPD"))
    return ADA + "\n" + table


def test_the_method_s_formulas_are_the_paper_s_where_it_changes_nothing():
    for method in (GPS_CONTROL, AIRBORNE):
        formulas = model_formulas(method)
        changed = {s for s in FORMULAS if formulas[s] != FORMULAS[s]}
        expected = {"NS", "TPTTC", "TPTEC", "TPTLC", "PMRAC"} | (
            {"TPHC"} if method == AIRBORNE else set()
        )
        assert changed == expected, method
        for symbol in changed - {"NS"}:  # the paper's formula, and what GPS adds to it
            assert FORMULAS[symbol] in formulas[symbol], symbol
    assert model_formulas("conventional") is FORMULAS


@pytest.mark.parametrize("method", [GPS_CONTROL, AIRBORNE])
def test_the_inputs_and_model_sheets_hold_the_method(tmp_path, method):
    scenario = parse_scenario(_plan(method))
    path = tmp_path / "job.xlsx"
    build_workbook(scenario).save(path)
    wb = openpyxl.load_workbook(path)
    ws = wb[L.INPUTS_SHEET]
    assert ws[L.VALUE_COL(L.CONTROL_METHOD_ROW)].value == method
    for symbol in METHODS[method]:
        row = L.CONTROL_ROWS[symbol]
        assert ws[L.INPUT_COLUMNS.symbol(row)].value == symbol
        assert ws[L.VALUE_COL(row)].value == scenario.job.values[symbol]
        assert symbol in wb.defined_names and f"sigma_{symbol}" in wb.defined_names
    model = wb[L.MODEL]
    symbols = [model[L.MODEL_COLUMNS.symbol(L.output_row(i))].value for i in range(40)]
    assert symbols[-len(GPS_OUTPUTS) - 1 :][:3] == [s.symbol for s in GPS_OUTPUTS]
    assert L.ADDIN not in wb.sheetnames  # the add-in prices the paper's control only
    saved = openpyxl.load_workbook(path, data_only=True)
    est = run_estimate(scenario, mc_samples=1000)
    sheet, cell = L.OUTPUT_REFS["TPCOST"]
    assert saved[sheet][cell].value == pytest.approx(est.tpcost, rel=1e-12)


@pytest.mark.libreoffice
@pytest.mark.parametrize("method", [GPS_CONTROL, AIRBORNE])
def test_libreoffice_and_formulas_recompute_every_cell_to_the_reference(tmp_path, method):
    require_libreoffice()
    path = tmp_path / "job.xlsx"
    build_workbook(parse_scenario(_plan(method))).save(path)
    report = verify_workbook(path, "both")
    assert report.status == 0, [f.message for f in report.findings]
    assert report.largest_difference < 1e-9


@pytest.mark.libreoffice
def test_a_gps_input_typed_in_libreoffice_prices_the_job_the_command_line_prices(tmp_path):
    require_libreoffice()
    from tests.lo_edit import libreoffice_type

    built = tmp_path / "air.xlsx"
    build_workbook(parse_scenario(_plan(AIRBORNE))).save(built)
    rows = L.CONTROL_ROWS
    edits = [
        (L.INPUTS_SHEET, f"{L.VALUE_COL}{rows['CGR']}", "900"),  # dearer receivers
        (L.INPUTS_SHEET, f"{L.VALUE_COL}{rows['ATC']}", "0.1"),  # a smaller cut
        (L.INPUTS_SHEET, f"{L.SIGMA_COL}{rows['FHPD']}", "2"),
    ]
    (saved,) = libreoffice_type([(built, tmp_path / "typed.xlsx", edits)])
    out = tmp_path / "typed.toml"
    assert run("extract", saved, "-o", out).exit_code == 0
    back = load_scenario(out)
    assert (back.job.values["CGR"], back.job.values["ATC"], back.job.sigmas["FHPD"]) == (
        900,
        0.1,
        2,
    )
    est = run_estimate(back)
    wb = openpyxl.load_workbook(saved, data_only=True)
    for symbol in ("TPCOST", "TPHC", "PMRAC"):
        sheet, cell = L.OUTPUT_REFS[symbol]
        assert wb[sheet][cell].value == pytest.approx(est.outputs[symbol], rel=1e-9), symbol
    assert wb[L.UNCERTAINTY][L.SIGMA_CELL[1]].value == pytest.approx(est.budget.sigma, rel=1e-9)
    before = run_estimate(parse_scenario(_plan(AIRBORNE)))
    assert est.tpcost > before.tpcost  # dearer receivers, less of the triangulation cut
    verified = run("verify", saved)
    assert verified.exit_code == 0, verified.output  # an honest edit


def test_the_savings_sheet_sets_the_model_s_saving_beside_the_report_s(tmp_path):
    # the report's percentages are of a conventional job: with a method by GPS the baseline
    # is the same job with the paper's control (a copy of the model), and the workbook's own
    # plan is priced beside the report's rows, its saving against that copy
    scenario = parse_scenario(_plan(AIRBORNE))
    path = tmp_path / "air.xlsx"
    build_workbook(scenario).save(path)
    ws = openpyxl.load_workbook(path, data_only=True)[L.SAVINGS]
    paper = run_estimate(replace(scenario, control=Control()))  # the paper's control
    plan = run_estimate(scenario)
    first = L.SAVINGS_PAPER_FIRST_ROW
    tpcost = ws[L.SAVINGS_PAPER_COLUMNS.value(first + len(OUTPUTS) - 1)].value
    assert tpcost == pytest.approx(paper.tpcost, rel=1e-12)
    columns, row = L.SAVINGS_COLUMNS, L.SAVINGS_MODEL_ROW
    assert ws[columns.scenario(row)].value == "airborne GPS: this workbook's model"
    assert ws[columns.total(row)].value == pytest.approx(plan.tpcost, rel=1e-12)
    assert ws[columns.saving(row)].value == pytest.approx(1 - plan.tpcost / paper.tpcost)
    # the report's rows take the paper's job as their baseline: its conventional row is it
    conventional = ws[columns.total(L.SAVINGS_SCENARIO_FIRST_ROW)].value
    assert conventional == pytest.approx(paper.tpcost, rel=1e-12)
    paper_book = tmp_path / "paper.xlsx"
    build_workbook(parse_scenario(ADA)).save(paper_book)
    plain = openpyxl.load_workbook(paper_book, data_only=True)[L.SAVINGS]
    assert plain[columns.scenario(row)].value is None  # the paper's workbook: no such row


@pytest.mark.libreoffice  # the PDF is LibreOffice's print of the Bid sheet
@pytest.mark.parametrize(
    ("method", "scope", "assumed"),
    [
        (AIRBORNE, "positioned from GPS camera positions at exposure (airborne GPS), about",
         "The aircraft's GPS receiver and a base station on a known point record every flight."),
        (GPS_CONTROL, "positioned from 6 GPS ground control points, about",
         "Each of the 6 GPS ground control points has an open sky for its GPS observation."),
    ],
)  # fmt: skip
def test_the_bid_says_how_the_new_points_are_controlled(tmp_path, method, scope, assumed):
    plan = tmp_path / "job.toml"
    plan.write_text(_plan(method), encoding="utf-8")
    out = tmp_path / "bid.pdf"
    assert run("bid", plan, "-o", out).exit_code == 0
    from ..pdf_words import pdf_words

    text = " ".join(word[4] for page in pdf_words(out) for word in page)
    assert scope in text and assumed in text
    assert "existing control points" not in text


def test_a_refused_control_input_is_a_finding_at_its_cell_and_the_numbers_still_compared(
    tmp_path, verifier
):
    # a new user's trial: CGR = -50 made verify compare against a workbook without the
    # control (the [control] table left out), 2,300 findings of another layout; it is replaced
    # by its default, as any refused input is
    path = tmp_path / "air.xlsx"
    build_workbook(parse_scenario(_plan(AIRBORNE))).save(path)
    cell = f"{L.VALUE_COL}{L.CONTROL_ROWS['CGR']}"
    tamper(path, lambda wb: wb[L.INPUTS_SHEET].__setitem__(cell, -50))
    report = verifier.verify(path)
    first = report.findings[0]
    assert (first.kind, first.sheet, first.cell) == ("input-range", L.INPUTS_SHEET, cell)
    kinds = {f.kind for f in report.findings}
    assert kinds <= {"input-range", "refused-consequences"}, kinds
    assert any("control.CGR by its default 200 ± 50" in note for note in report.notes)


def test_the_model_sheet_says_what_the_method_adds_to_each_output(tmp_path):
    path = tmp_path / "ground.xlsx"
    build_workbook(parse_scenario(_plan(GPS_CONTROL))).save(path)
    ws = openpyxl.load_workbook(path)[L.MODEL]
    rows = {ws[L.MODEL_COLUMNS.symbol(L.output_row(i))].value: L.output_row(i) for i in range(39)}
    meaning = {s: ws[L.MODEL_COLUMNS.meaning(r)].value for s, r in rows.items()}
    assert meaning["TPTLC"] == "targeting labour cost, and the GPS crew"
    assert ws[L.MODEL_COLUMNS.equation(rows["TPTLC"])].value == "[18, G5]"
    assert meaning["TPHC"] == "photographic materials cost"  # GPS ground control: no flights
    assert "control by GPS ground control" in ws[L.TITLE_CELL].value


def test_a_workbook_given_as_a_scenario_is_refused_with_the_way_to_read_it(tmp_path):
    path = tmp_path / "air.xlsx"
    build_workbook(parse_scenario(_plan(AIRBORNE))).save(path)
    result = run("bid", path, "-o", tmp_path / "bid.pdf")
    assert (
        result.exit_code == 2
        and "a workbook, not a scenario file: photocost extract" in result.output
    )
