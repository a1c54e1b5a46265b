"""A workbook of a job whose control is by GPS (issue 46, item 2): the method's inputs on the
Inputs sheet, what it adds written as formulas of the workbook's own (formula_table), and
the two encodings agreeing.

Expected numbers come from the reference (``run_estimate``) of the job, or of the job a
LibreOffice edit makes of it (read back by ``extract``); the engines are LibreOffice and
``formulas``, recomputing every formula cell. The zoo (tests/project/test_zoo.py) takes a
calibrated job by airborne GPS and a corridor by GPS ground control through every honest path.
"""

from __future__ import annotations

import openpyxl
import pytest

from photocost.core.catalogue import GPS_OUTPUTS
from photocost.core.control import AIRBORNE, GPS_CONTROL, METHODS
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario, parse_scenario, template_path
from photocost.verify.verifier import verify_workbook
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.formula_table import FORMULAS, model_formulas

from ..conftest import ROOT, run
from ..harness import require_libreoffice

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
