"""Skewed, quantile-given and correlated inputs in the workbook (issue 27, items 1, 2 and 6):
the Trials sheet's live draws recomputed by LibreOffice, Gnumeric and ``formulas`` equal the
Python reference's trials at 1e-9; editing a distribution's number or a group's correlation
re-draws at once; the round trip and the audit carry the new cells.
"""

from __future__ import annotations

import shutil

import numpy as np
import openpyxl
import pytest

from photocost.boundary.open_workbook import load_untrusted
from photocost.boundary.recalc import (
    FormulasEngine,
    gnumeric_recalculate,
    libreoffice_recalculate,
    read_values,
)
from photocost.core.catalogue import INPUT_SYMBOLS, INPUTS
from photocost.core.montecarlo import trial_table
from photocost.core.sensitivity import rank_correlations
from photocost.project.scenario import parse_scenario
from photocost.verify.verifier import verify_workbook
from photocost.workbook import layout as L
from photocost.workbook.build import write_workbook
from photocost.workbook.read import scenario_from_workbook

from ..conftest import GROUPS, SKEWED, ada_text
from ..harness import require_gnumeric, require_libreoffice

#: the inputs whose draws differ from the paper's: named distributions and group members
MOVED = ("CAH", "RA", "PPLD", "DCTC", "PR", "CPOP", "ROP", "RPP", "PFAF")
TRIALS = 200


def _draw_refs(trials: int) -> dict[str, list[tuple[str, str]]]:
    """The Trials sheet's cells of each moved input's draws, and of TPCOST's."""
    refs = {}
    for symbol in MOVED:
        col = openpyxl.utils.get_column_letter(L.SAMPLE_FIRST_COL + INPUT_SYMBOLS.index(symbol))
        refs[symbol] = [(L.TRIALS, f"{col}{L.TRIAL_FIRST_ROW + k}") for k in range(trials)]
    tp = openpyxl.utils.get_column_letter(L.TRIAL_OUTPUT_FIRST_COL + _output_index("TPCOST"))
    refs["TPCOST"] = [(L.TRIALS, f"{tp}{L.TRIAL_FIRST_ROW + k}") for k in range(trials)]
    return refs


def _output_index(symbol: str) -> int:
    from photocost.core.catalogue import OUTPUTS

    return [s.symbol for s in OUTPUTS].index(symbol)


def _correlation_refs() -> list[tuple[str, str]]:
    """The Trials sheet's rank correlation of each input with TPCOST."""
    row = L.TRIAL_PARAM_ROWS["rank correlation with TPCOST"]
    return [
        (L.TRIALS, f"{openpyxl.utils.get_column_letter(L.SAMPLE_FIRST_COL + i)}{row}")
        for i in range(len(INPUTS))
    ]


def _sigma_refs() -> list[tuple[str, str]]:
    return [(L.INPUTS_SHEET, f"{L.SIGMA_COL}{L.input_row(i)}") for i in range(len(INPUTS))]


def _reference(scenario, trials: int) -> dict[str, np.ndarray]:
    table = trial_table(scenario.job, trials, 1)
    return {**{s: table.inputs[s] for s in MOVED}, "TPCOST": table.outputs["TPCOST"]}


def _assert_same(values: dict, scenario, trials: int) -> None:
    want = _reference(scenario, trials)
    for symbol, refs in _draw_refs(trials).items():
        got = np.array([values[r] for r in refs], dtype=float)
        np.testing.assert_allclose(got, want[symbol], rtol=1e-9, err_msg=symbol)
    sigmas = [values[r] for r in _sigma_refs()]
    np.testing.assert_allclose(sigmas, list(scenario.sigmas().values()), rtol=1e-9)
    table = trial_table(scenario.job, trials, 1)
    found = rank_correlations(table, scenario.sigmas())
    for ref, symbol in zip(_correlation_refs(), INPUT_SYMBOLS, strict=True):
        if found[symbol] != found[symbol]:  # no uncertainty: no correlation, an empty cell
            assert values[ref] in (None, ""), (symbol, values[ref])
        else:
            assert values[ref] == pytest.approx(found[symbol], rel=1e-9, abs=1e-12), symbol


@pytest.fixture(scope="module")
def skewed_book(tmp_path_factory, skewed):
    path = tmp_path_factory.mktemp("skewed") / "skewed.xlsx"
    return write_workbook(skewed, path, trials=TRIALS)


#: the trials of the workbook ``formulas`` recomputes and ``verify`` audits (every formula of
#: the full one, in fewer rows: a trial is the same formulas in every row)
FEW = 30


@pytest.fixture(scope="module")
def few_book(tmp_path_factory, skewed):
    path = tmp_path_factory.mktemp("skewed-few") / "few.xlsx"
    return write_workbook(skewed, path, trials=FEW)


def _refs(trials: int = TRIALS) -> list[tuple[str, str]]:
    draws = [r for refs in _draw_refs(trials).values() for r in refs]
    return draws + _sigma_refs() + _correlation_refs()


def test_libreoffice_draws_the_references_trials(skewed_book, skewed, tmp_path):
    require_libreoffice()
    (saved,) = libreoffice_recalculate([skewed_book], tmp_path)
    _assert_same(read_values(saved, _refs()), skewed, TRIALS)


def test_gnumeric_draws_the_references_trials(skewed_book, skewed, tmp_path):
    require_gnumeric()
    saved = gnumeric_recalculate(skewed_book, tmp_path)
    _assert_same(read_values(saved, _refs()), skewed, TRIALS)


def test_formulas_draws_the_references_trials(few_book, skewed):
    # formulas answers an array formula by its whole range: each column's, cell by cell; it
    # reads only what these cells depend on
    last = L.TRIAL_FIRST_ROW + FEW - 1
    columns = {
        refs[0]: (L.TRIALS, f"{refs[0][1]}:{refs[0][1].rstrip('0123456789')}{last}")
        for refs in _draw_refs(FEW).values()
    }
    cells = _sigma_refs() + _correlation_refs()
    engine = FormulasEngine(few_book, [], [*columns.values(), *cells])
    engine.evaluate_as_saved()

    def found(ref: tuple[str, str]) -> np.ndarray:
        return np.asarray(engine._solution[engine._key(ref)].value, dtype=object).ravel()

    values = {}
    for refs in _draw_refs(FEW).values():
        values.update(zip(refs, found(columns[refs[0]]).astype(float), strict=True))
    for ref in cells:
        value = found(ref)[0]
        values[ref] = value if value == "" else float(value)
    _assert_same(values, skewed, FEW)


def _rank_cell(group: int) -> str:
    return f"{L.CORRELATION_RANK_COL}{L.correlation_row(group)}"


def test_editing_a_correlation_or_a_distributions_number_redraws_at_once(skewed_book, tmp_path):
    # as a user would: the day rates' rank correlation to 0.9, the crew cost's max to 800,
    # ROP's P90 to 1800; LibreOffice recomputes, and the trials are the edited scenario's
    require_libreoffice()
    edited = tmp_path / "edited.xlsx"
    shutil.copyfile(skewed_book, edited)
    wb = openpyxl.load_workbook(edited)
    ws = wb[L.INPUTS_SHEET]
    ws[_rank_cell(1)] = 0.9
    ws[f"{L.SPREAD_COLUMNS['max']}{L.input_row(INPUT_SYMBOLS.index('DCTC'))}"] = 800
    ws[f"{L.SPREAD_COLUMNS['P90']}{L.input_row(INPUT_SYMBOLS.index('ROP'))}"] = 1800
    wb.save(edited)
    (saved,) = libreoffice_recalculate([edited], tmp_path / "lo")
    changes = dict(SKEWED)
    changes["DCTC"] = changes["DCTC"].replace("max = 650", "max = 800")
    changes["ROP"] = changes["ROP"].replace("p90 = 1700", "p90 = 1800")
    scenario = parse_scenario(ada_text(**changes) + GROUPS.replace("rank = 0.6", "rank = 0.9"))
    _assert_same(read_values(saved, _refs()), scenario, TRIALS)


def test_a_distribution_that_breaks_its_rule_is_named_on_the_inputs_sheet(skewed_book, tmp_path):
    require_libreoffice()
    edited = tmp_path / "edited.xlsx"
    shutil.copyfile(skewed_book, edited)
    wb = openpyxl.load_workbook(edited)
    row = L.input_row(INPUT_SYMBOLS.index("DCTC"))
    wb[L.INPUTS_SHEET][f"{L.SPREAD_COLUMNS['min']}{row}"] = 500  # above the most likely 450
    wb.save(edited)
    (saved,) = libreoffice_recalculate([edited], tmp_path / "lo")
    check = read_values(saved, [(L.INPUTS_SHEET, f"{L.CHECK_COL}{row}")])
    assert "min ≤ value ≤ max" in next(iter(check.values()))


def test_extract_reads_back_the_distributions_and_groups(few_book, skewed):
    back = scenario_from_workbook(load_untrusted(few_book), "few.xlsx")
    for symbol in INPUT_SYMBOLS:
        assert back.inputs[symbol].spread == skewed.inputs[symbol].spread, symbol
        assert back.inputs[symbol].sigma == pytest.approx(skewed.inputs[symbol].sigma, rel=1e-12)
    assert back.correlation == skewed.correlation


def test_a_skewed_workbook_verifies_clean_and_a_forged_draw_does_not(few_book, tmp_path):
    assert verify_workbook(few_book).status == 0
    forged = tmp_path / "forged.xlsx"
    shutil.copyfile(few_book, forged)
    wb = openpyxl.load_workbook(forged)
    ws = wb[L.INPUTS_SHEET]
    rho = f"{L.CORRELATION_NORMAL_COL}{L.correlation_row(1)}"
    ws[rho] = "=2*SIN(PI()*E48/3)"  # twice the correlation the table states
    wb.save(forged)
    report = verify_workbook(forged, engine="libreoffice")  # recomputed in 3 s, not 15
    assert report.status == 1
    assert any(f.cell == rho for f in report.findings), report.findings


def test_the_addin_draws_the_same_trials_from_the_sheets_cells(few_book, skewed):
    # what xlwings passes: the cells' values of the ranges the Add-in sheet's formula names
    from photocost.addin import udfs
    from photocost.project.estimate import run_estimate

    wb = openpyxl.load_workbook(few_book, data_only=True)
    ws = wb[L.INPUTS_SHEET]
    call = openpyxl.load_workbook(few_book)[L.ADDIN][f"B{L.ADDIN_CALLS_FIRST_ROW + 4}"].value
    ranges = [part.split("!")[1] for part in call.split(",") if "!" in part]
    symbols, values, sigmas, spreads, groups = (
        [[c.value for c in row] for row in ws[r.replace("$", "").rstrip(")")]] for r in ranges
    )
    p80 = udfs.photocost_montecarlo(
        symbols, values, sigmas, "P80", 2_000, 1, "TPCOST", spreads, groups
    )
    est = run_estimate(skewed, mc_samples=2_000)
    assert p80 == pytest.approx(est.monte_carlo.percentiles[80], rel=1e-12)
    # and without the distribution columns, the paper's normals: another number
    normal = udfs.photocost_montecarlo(symbols, values, sigmas, "P80", 2_000, 1)
    assert normal != pytest.approx(p80, rel=1e-3)


def test_the_shipped_risk_template_is_the_tests_skewed_scenario(skewed):
    from photocost.project.scenario import load_scenario, template_path

    shipped = load_scenario(template_path("ada_county_risk.toml"))
    assert shipped.inputs == skewed.inputs and shipped.correlation == skewed.correlation


@pytest.mark.parametrize(
    ("where", "typed", "kind"),
    [
        ("DCTC min", -5, "input-range"),
        ("DCTC min", "abc", "input-text"),
        ("day rates rank", 1.7, "input-range"),
    ],
)
def test_a_broken_distribution_number_is_a_finding_at_its_cell(
    few_book, tmp_path, where, typed, kind
):
    edited = tmp_path / "edited.xlsx"
    shutil.copyfile(few_book, edited)
    wb = openpyxl.load_workbook(edited)
    if where == "DCTC min":
        cell = f"{L.SPREAD_COLUMNS['min']}{L.input_row(INPUT_SYMBOLS.index('DCTC'))}"
    else:
        cell = _rank_cell(1)
    wb[L.INPUTS_SHEET][cell] = typed
    wb.save(edited)
    first = verify_workbook(edited).findings[0]
    assert (str(first.kind), first.cell, first.found) == (kind, cell, typed)
