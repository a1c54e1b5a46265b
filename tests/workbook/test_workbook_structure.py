"""The generated workbook's structure: names, formulas, validation, protection, compatibility."""

from __future__ import annotations

import re

import openpyxl
import pytest
from openpyxl.formula import Tokenizer
from openpyxl.formula.tokenizer import Token

from photocost.core.catalogue import INPUT_SYMBOLS, INPUTS, OUTPUTS
from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.formula_table import FORMULAS
from photocost.workbook.names import is_valid_name, name_problems

from ..conftest import ada_text

#: classic worksheet functions, in Excel since 2007 at the latest and in LibreOffice
CLASSIC = {
    "CHAR",  # the Bid sheet's line breaks, its first one dropped by MID
    "MID",
    "TODAY",  # an undated bid is dated the day it is printed
    "MIN",  # the block's length over its width
    "COUNTBLANK",  # an input left empty: TPCOST is #N/A, not computed with 0
    "NA",  # a seed beyond the generator's exact range: the trials refuse it
    "CRITBINOM",  # the trials' percentile interval (BINOM.INV is its Excel 2010 name)
    "SMALL",  # the interval's ends: the trials of its ranks
    "FLOOR",  # the histogram's first bin on a round amount
    "LOG10",  # its round width's power of ten
    "ABS",
    "OR",
    "SQRT",
    "IF",
    "SUM",
    "MOD",
    "AVERAGE",
    "STDEV",
    "PERCENTILE",
    "COUNT",
    "COUNTIF",
    "NORMINV",
    "TEXT",
    "SUMPRODUCT",
    "INDEX",
    "MATCH",
    "AND",
    "ISNUMBER",
    "ROUND",
    "NORMSINV",
    "NORMSDIST",
    "FIXED",
    "MAX",
    "ROUNDUP",
    "INT",
    "PI",
    "RANK",  # the trials' rank correlations (RANK.EQ is its Excel 2010 name)
    "CORREL",
    "EXP",  # the lognormal's and the metalog's draws
    "LN",
    "BETAINV",  # PERT's draws (BETA.INV is its Excel 2010 name)
    "SINH",  # the metalog's quadrature nodes
    "COSH",
    "NOT",  # a metalog bounded below only
    "SIN",  # a group's normal scores' correlation from its rank correlation
    "NOW",  # IF(NOW()>0,ref): a plain cell's reading of an array, volatile (array_reads)
    "NORMDIST",  # Φ, with its flag (HyperFormula's NORMSDIST wants one)
    "TRUE",  # that flag, TRUE(): HyperFormula reads the bare TRUE as a name
    "ISBLANK",  # a cleared input is missing, not 0 (the Inputs sheet's check)
    "LEFT",  # the Checks sheet's count of invalid inputs leaves the unit warnings out
}


@pytest.fixture(scope="module")
def wb(built):
    book = openpyxl.load_workbook(built["ada"])
    yield book
    book.close()


def formula_cells(wb):
    for ws in wb.worksheets:
        for row in ws.iter_rows():
            for cell in row:
                formula = getattr(cell.value, "text", cell.value)  # array formulas too
                if isinstance(formula, str) and formula.startswith("="):
                    yield ws.title, cell


@pytest.mark.parametrize(
    "name",
    [
        "R",
        "C",
        "r",
        "c",
        "RC",
        "R1C1",
        "R2",
        "C3",
        "RC4",
        "AB12",
        "A1",
        "XFD1048576",
        "N",
        "DELTA",
        "SUM",
        "TRUE",
        "1A",
        "A B",
        "",
        "x" * 256,
    ],
)
def test_validator_refuses_what_excel_refuses(name):
    assert not is_valid_name(name), name


@pytest.mark.parametrize("name", ["A", "AE", "RV", "sigma_AE", "XFE1", "TPCOST", "N_MD", "_x.y"])
def test_validator_accepts_valid_names(name):
    assert is_valid_name(name), name_problems(name)


def test_every_defined_name_is_valid_in_excel(wb):
    names = list(wb.defined_names)
    # the inputs' values and sigmas, the block's length, width and strip rule, the outputs,
    # delta, sigma, warnings, the bid total and the client's, the flight plan's seven inputs,
    # the Risk sheet's seed, the seed the trials use, and the kept costs; the two counts' shifts
    assert len(names) == 2 * len(INPUTS) + 3 + len(OUTPUTS) + 5 + 7 + 3 + 2
    assert [n for n in names if not is_valid_name(n)] == []
    assert len({n.upper() for n in names}) == len(names)  # Excel names ignore case


def test_r_and_n_use_documented_aliases(wb):
    ws = wb[L.INPUTS_SHEET]
    r = next(i for i, s in enumerate(INPUTS) if s.symbol == "R")
    row = L.input_row(r)
    assert (ws[f"A{row}"].value, ws[f"B{row}"].value) == ("R", "RV")  # paper's symbol beside it
    assert wb.defined_names["RV"].attr_text == f"{L.INPUTS_SHEET}!${L.VALUE_COL}${row}"
    model = wb[L.MODEL]
    n = next(i for i, s in enumerate(OUTPUTS) if s.symbol == "N")
    assert (model[f"B{L.output_row(n)}"].value, model[f"C{L.output_row(n)}"].value) == ("N", "N_MD")


def test_each_input_value_and_sigma_is_named(wb):
    for i, spec in enumerate(INPUTS):
        row = L.input_row(i)
        assert wb.defined_names[spec.excel_name].attr_text == f"Inputs!${L.VALUE_COL}${row}"
        sigma = wb.defined_names[L.sigma_name(spec.excel_name)].attr_text
        assert sigma == f"Inputs!${L.SIGMA_COL}${row}"


def test_model_sheet_reads_like_the_paper(wb):
    ws = wb[L.MODEL]
    for i, spec in enumerate(OUTPUTS):
        if spec.symbol != "TPCOST":
            assert ws[f"{L.MODEL_VALUE_COL}{L.output_row(i)}"].value == "=" + FORMULAS[spec.symbol]
    assert ws[f"{L.MODEL_VALUE_COL}{L.output_row(0)}"].value == "=75000*SD*AE"
    # the total is the paper's sum, guarded: #N/A while an input's cell is empty (E5:E41)
    total = ws[f"{L.MODEL_VALUE_COL}{L.output_row(len(OUTPUTS) - 1)}"].value
    assert total == "=IF(COUNTBLANK(Inputs!$E$5:$E$41)>0,NA(),TPTC+TPLC+TPEC)"


def test_formula_table_covers_every_output_and_names_only_what_exists(wb):
    assert set(FORMULAS) == {s.symbol for s in OUTPUTS}
    defined = {n.upper() for n in wb.defined_names}
    for symbol, formula in FORMULAS.items():
        for token in Tokenizer("=" + formula).items:
            if token.type == Token.OPERAND and token.subtype == Token.RANGE:
                assert token.value.upper() in defined, (symbol, token.value)


def functions_used(wb, sheets):
    used = set()
    for sheet, cell in formula_cells(wb):
        text = cell.value.text if hasattr(cell.value, "text") else cell.value
        if sheet in sheets:
            for token in Tokenizer(text).items:
                if token.type == Token.FUNC and token.subtype == Token.OPEN:
                    used.add(token.value.rstrip("("))
    return used


def test_only_classic_functions(wb, tmp_path, skewed):
    model_sheets = set(wb.sheetnames) - {L.ADDIN}
    assert functions_used(wb, model_sheets) <= CLASSIC, functions_used(wb, model_sheets) - CLASSIC
    # every distribution and a group, too
    path = tmp_path / "skewed.xlsx"
    build_workbook(skewed, 20).save(path)
    skewed_wb = openpyxl.load_workbook(path)
    assert functions_used(skewed_wb, model_sheets) <= CLASSIC
    # the Add-in sheet calls the add-in, each call wrapped so that without it a sentence shows
    addin = functions_used(wb, {L.ADDIN}) - CLASSIC
    assert addin == {
        "IFERROR",
        "PHOTOCOST_VALUE",
        "PHOTOCOST_SIGMA",
        "PHOTOCOST_MONTECARLO",
        "PHOTOCOST_WARNINGS",
        "PHOTOCOST_CONTRIBUTIONS",
    }


def test_only_value_and_sigma_cells_are_editable_on_inputs(wb):
    ws = wb[L.INPUTS_SHEET]
    assert ws.protection.sheet and not ws.protection.password
    editable = {c.coordinate for row in ws.iter_rows() for c in row if c.protection.locked is False}
    expected = set()
    for i in range(len(INPUTS)):
        row = L.input_row(i)
        expected |= {f"{col}{row}" for col in (L.VALUE_COL, L.SIGMA_COL, L.SOURCE_COL, L.NOTE_COL)}
    expected |= {f"{L.VALUE_COL}{row}" for row in L.BLOCK_ROWS.values()}  # the block's shape
    assert editable == expected
    for sheet in wb.worksheets:
        assert sheet.protection.sheet, sheet.title


def test_data_validation_names_the_rule(wb):
    ws = wb[L.INPUTS_SHEET]
    by_cell = {}
    for dv in ws.data_validations.dataValidation:
        for rng in dv.sqref.ranges:
            for cell in re.findall(r"[A-Z]+\d+", rng.coord):
                by_cell[cell] = dv
    for i, spec in enumerate(INPUTS):
        dv = by_cell[f"{L.VALUE_COL}{L.input_row(i)}"]
        assert dv.showErrorMessage and spec.rule in dv.error, spec.symbol
        assert f"{L.SIGMA_COL}{L.input_row(i)}" in by_cell
    # each a formula over its own cell: the range, and the model's physical limits
    ppt_cell = f"{L.VALUE_COL}{L.input_row(INPUT_SYMBOLS.index('PPT'))}"
    ppt = by_cell[ppt_cell]
    assert ppt.type == "custom"
    assert f"{ppt_cell}>=0" in ppt.formula1 and f"{ppt_cell}<=1," in ppt.formula1
    ra_cell = f"{L.VALUE_COL}{L.input_row(INPUT_SYMBOLS.index('RA'))}"
    ra = by_cell[ra_cell]
    assert f"{ra_cell}>0" in ra.formula1 and f"ABS({ra_cell})<=1000000000000" in ra.formula1
    assert f"ABS({ra_cell})>=0.000000000001" in ra.formula1 and "at most 10^12" in ra.error


def test_input_cells_hold_the_scenario(wb, ada):
    ws = wb[L.INPUTS_SHEET]
    for i, spec in enumerate(INPUTS):
        assert ws[f"{L.VALUE_COL}{L.input_row(i)}"].value == ada.inputs[spec.symbol].value
        assert ws[f"{L.SIGMA_COL}{L.input_row(i)}"].value == ada.inputs[spec.symbol].sigma


def test_uncertainty_sheet_has_the_share_chart_and_the_tornado(wb, ada):
    # both below the table, bars across, largest first, each input by its label; only inputs
    # with a share (a swing), at most CHART_INPUTS of them
    ws = wb[L.UNCERTAINTY]
    assert len(ws._charts) == 2
    shares, tornado = ws._charts
    for chart in (shares, tornado):
        assert chart.type == "bar" and chart.x_axis.scaling.orientation == "maxMin"
        # below the table, which starts near the top with its header frozen (issue 38)
        assert chart.anchor._from.row + 1 == L.UNC_CHART_ROW > L.UNC_LAST_ROW
        assert ws.freeze_panes == f"B{L.UNC_FIRST_ROW}" and L.UNC_FIRST_ROW <= 6
        categories = chart.series[0].cat.strRef.f
        assert categories.endswith(f"${L.UNC_FIRST_ROW + L.CHART_INPUTS - 1}")
    est = run_estimate(ada)
    nonzero = sorted(est.budget.contributions, key=lambda c: -c.share)[: L.CHART_INPUTS]
    assert all(c.share > 0 for c in nonzero)  # Ada County: at least 12 inputs with a share
    assert len(tornado.series) == 2  # TPCOST at −1σ and at +1σ
    assert wb.defined_names[L.DELTA_NAME].attr_text == "Uncertainty!$B$2"
    assert ws["B2"].value == 1e-5 and ws["B2"].protection.locked is False


def test_about_sheet_says_tlm_has_no_effect(wb):
    texts = " ".join(str(c.value) for row in wb["About"].iter_rows() for c in row if c.value)
    assert "TLM" in texts and "no effect" in texts
    assert "photocost" in texts and "add-in" in texts
    assert L.bid_meta_ref("project") in texts  # the project's name, from the Bid sheet
    assert wb[L.PRICING][L.bid_meta_cell("project")].value == "Ada County, Idaho (NOS, 1978)"


def test_recalculates_on_open(wb):
    assert wb.calculation.calcMode == "auto"
    assert wb.calculation.fullCalcOnLoad


def test_every_printed_page_names_the_project_and_the_firm(built, ada):
    wb = openpyxl.load_workbook(built["ada"])
    for ws in wb.worksheets:
        left, right = ws.oddFooter.left.text or "", ws.oddFooter.right.text or ""
        assert left.startswith(ada.project.name), (ws.title, left)
        assert ada.firm.name in right and "photocost" not in right, (ws.title, right)
        assert "&P" in (ws.oddFooter.center.text or ""), ws.title


def test_the_currency_is_the_scenario_s_and_not_edited_in_the_workbook(tmp_path):
    # every money format and unit label ("$/h") is written in the currency: a currency typed
    # into the workbook changed the words alone, and verify flagged every label (issue 39)
    text = ada_text().replace("\n[bid]\n", '\n[bid]\ncurrency = "€"\n')
    wb = build_workbook(parse_scenario(text, "euro.toml"), 20)
    cell = wb[L.PRICING][L.bid_meta_cell("currency")]
    assert cell.value == "€" and cell.protection.locked
    label = wb[L.PRICING][f"A{L.bid_meta_cell('currency')[1:]}"].value
    assert "rebuild to change" in label
    units = {wb[L.INPUTS_SHEET][f"D{L.input_row(i)}"].value for i in range(len(INPUTS))}
    assert "€/h" in units and "$/h" not in units
