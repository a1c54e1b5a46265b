"""The Risk sheet: live Monte Carlo in formulas, equal to the Python reference on the same trials.

The reference (``photocost.core.montecarlo``) and the Trials sheet's array formulas are two
encodings of one stream of trials; here ``formulas`` recomputes the sheet (LibreOffice does in
``test_workbook_libreoffice``), and every statistic must agree at 1e-9.
"""

from __future__ import annotations

import json
from statistics import NormalDist

import numpy as np
import openpyxl
import pytest

from photocost.addin import udfs
from photocost.boundary.recalc import FormulasEngine, gnumeric_recalculate, read_values
from photocost.core.catalogue import INPUT_SYMBOLS
from photocost.core.hdr import MAX_SEED
from photocost.core.montecarlo import monte_carlo
from photocost.verify.numbers.compare import RESULT_REFS, RISK_RESULT_REFS
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..conftest import CALIBRATION, FORMULAS_GROUP, ROOT, SMALL_TRIALS, random_inputs, run
from ..harness import (
    INPUT_REFS,
    expected,
    expected_risk,
    input_vector,
    mismatches,
    require_gnumeric,
)

SEED_REF = (L.RISK, L.RISK_SEED_CELL)


@pytest.mark.parametrize("name", CALIBRATION)
def test_calibration_risk_sheets_recomputed_with_formulas(engines, request, name):
    scenario = request.getfixturevalue(name)
    actual = engines(name).evaluate_as_saved(RISK_RESULT_REFS)
    want = expected_risk(scenario.values(), scenario.sigmas())
    assert mismatches(actual, want, name) == []


@FORMULAS_GROUP
def test_every_risk_and_trials_cell_is_computed(engines, built):
    # formulas once dropped a whole sheet of array formulas without a word: count every cell
    engine = engines("ada")
    wb = openpyxl.load_workbook(built["ada"])
    refs = []
    for sheet in (L.RISK, L.TRIALS, L.PRICING, L.BID):
        for row in wb[sheet].iter_rows():
            for cell in row:
                text = getattr(cell.value, "text", cell.value)
                if isinstance(text, str) and text.startswith("="):
                    ref = getattr(cell.value, "ref", None) or cell.coordinate
                    refs.append((sheet, ref))
    assert len(refs) > 2 * len(INPUT_SYMBOLS) + 100
    solution = engine._model.calculate() if engine._solution is None else engine._solution
    missing, errors = [], []
    for sheet, ref in refs:
        key = f"'[{built['ada'].name}]{sheet.upper()}'!{ref}"
        if key not in solution:
            missing.append(ref)
            continue
        values = np.asarray(getattr(solution[key], "value", solution[key]), dtype=object).ravel()
        errors += [(sheet, ref) for v in values if type(v).__name__ == "XlError"]
    assert missing == [] and errors == []


#: the tests of the small workbook share its one load on a worker of their own
SMALL_GROUP = pytest.mark.xdist_group("formulas-small")
CHOSEN_P_REF = (L.RISK, L.RISK_CHOSEN_P_CELL)
CHOSEN_REF = L.RISK_REFS["Monte Carlo at the chosen percentile"]


@pytest.fixture(scope="module")
def small_book(built_small):
    """The workbook of SMALL_TRIALS trials loaded by formulas for the Risk sheet's results."""
    return FormulasEngine(built_small, [], [*RISK_RESULT_REFS, CHOSEN_REF])


@pytest.fixture(scope="module")
def small_engine(small_book):
    """The small workbook's Risk sheet as a function of the inputs and the seed."""
    return small_book.function([*INPUT_REFS, SEED_REF], RISK_RESULT_REFS)


#: the edited cases (a compiled evaluation of the small workbook is ~1 s): the far project,
#: then random inputs with and without monumentation in turn, every other one with a new seed
EDITED_CASES = 10


def edited_cases(ada, brown):
    rng = np.random.default_rng(2026)
    far = brown.values() | {"DGT": 130.0}  # the monumentation day often breaks: trials excluded
    cases = [(far, brown.sigmas(), 3)]
    for k in range(EDITED_CASES - 1):
        values = random_inputs(rng, ada.values(), zeros=k % 4 < 2)
        sigmas = {s: abs(v) * rng.uniform(0.0, 0.3) for s, v in values.items()}
        cases.append((values, sigmas, int(rng.integers(0, 99_999_999)) if k % 2 else 1))
    return cases


@SMALL_GROUP
def test_a_seed_beyond_the_generators_exact_range_is_refused_by_the_formulas(small_engine, ada):
    # a pasted seed bypasses the cell's validation: past 99,999,999 the HDR arithmetic is no
    # longer exact, so the trials give #N/A rather than other numbers
    inputs = input_vector(ada.values(), ada.sigmas())
    p80 = L.RISK_REFS["Monte Carlo P80"]
    edge = small_engine(*inputs, MAX_SEED)
    assert edge[p80] == pytest.approx(
        expected_risk(ada.values(), ada.sigmas(), SMALL_TRIALS, MAX_SEED)[p80].value, rel=1e-9
    )
    for seed in (MAX_SEED + 1, 2.5, -1):
        beyond = small_engine(*inputs, seed)
        assert not isinstance(beyond[p80], (int, float)), (seed, beyond[p80])


def test_edited_input_vectors_and_seeds(small_engine, ada, brown):
    problems, excluded = [], []
    for k, (values, sigmas, seed) in enumerate(edited_cases(ada, brown)):
        actual = small_engine(*input_vector(values, sigmas), seed)
        want = expected_risk(values, sigmas, SMALL_TRIALS, seed)
        problems += mismatches(actual, want, f"case {k}")
        excluded.append(actual[L.RISK_REFS["excluded trials"]])
    assert problems == []
    assert excluded[0] > 0  # the far project's broken days were counted, and excluded


@FORMULAS_GROUP
def test_a_thousand_trials_give_the_p80_of_a_million(engines, ada):
    workbook_p80 = engines("ada").evaluate_as_saved([L.RISK_REFS["Monte Carlo P80"]])
    million = monte_carlo(ada.job, 1_000_000, seed=1).percentiles[80]
    assert next(iter(workbook_p80.values())) == pytest.approx(million, rel=0.015)


def test_one_stream_cli_addin_and_expected_risk(ada):
    # the Risk sheet's default (1,000 trials, seed 1) through each route gives the same P80
    want = expected_risk(ada.values(), ada.sigmas())[L.RISK_REFS["Monte Carlo P80"]].value
    out = run("estimate", "--json", "--mc", "1000", "--percentiles", "80")
    assert json.loads(out.output)["monte_carlo"]["p80"] == want
    symbols = [[s] for s in INPUT_SYMBOLS]
    values = [[ada.values()[s]] for s in INPUT_SYMBOLS]
    sigmas = [[ada.sigmas()[s]] for s in INPUT_SYMBOLS]
    assert udfs.photocost_montecarlo(symbols, values, sigmas, "P80", 1000, 1) == want
    # the first N trials of a longer run are the same trials
    longer = monte_carlo(ada.job, 3_000, seed=1)
    first = monte_carlo(ada.job, 1_000, seed=1)
    assert set(first.outcomes) <= set(longer.outcomes)


def test_a_workbook_without_trials_has_no_risk_sheet_and_a_normal_bid(ada):
    wb = build_workbook(ada, 0)
    assert L.RISK not in wb.sheetnames and L.TRIALS not in wb.sheetnames
    assert wb[L.PRICING][f"C{L.BASIS_ROW}"].value == "normal"
    assert L.TRIAL_COST_NAME not in wb.defined_names


def test_build_trials_option(tmp_path):
    out = tmp_path / "t.xlsx"
    result = run("build", "-o", str(out), "--trials", "50")
    assert result.exit_code == 0, result.output
    wb = openpyxl.load_workbook(out)
    assert wb[L.RISK][L.RISK_TRIALS_CELL].value == 50
    assert wb[L.TRIALS][f"A{L.TRIAL_FIRST_ROW + 49}"].value == 50
    assert wb[L.TRIALS][f"A{L.TRIAL_FIRST_ROW + 50}"].value is None
    bad = run("build", "-o", str(tmp_path / "u.xlsx"), "--trials", "5")
    assert bad.exit_code != 0 and "give 0 (no Risk sheet) or 10 to 100,000" in bad.output


def test_the_readme_risk_table_is_the_reference(ada):

    from photocost.project.numbers import money

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme.split("### What P80 means for a bid")[1].split("\n## ")[0]
    want = expected_risk(ada.values(), ada.sigmas())
    from photocost.project.estimate import run_estimate

    est = run_estimate(ada)
    p80 = want[L.RISK_REFS["Monte Carlo P80"]].value
    covered = want[L.RISK_REFS["share covered by the normal P80"]].value
    for text in (
        money(p80),
        money(want[(L.PRICING, f"{L.AMOUNT_COL}{L.CONTINGENCY_ROW}")].value),
        f"{100 * covered:.1f} %",
        money(est.total),
        money(est.total + NormalDist().inv_cdf(0.8) * est.sigma),
    ):
        assert text in section, text


@pytest.mark.gnumeric
@pytest.mark.parametrize("name", ["ada", "brown"])
def test_gnumeric_recomputes_the_model_and_the_risk_sheet(tmp_path, built, request, name):
    # a third engine: Gnumeric's ssconvert --recalc, on the workbook as photocost writes it
    require_gnumeric()
    scenario = request.getfixturevalue(name)
    out = gnumeric_recalculate(built[name], tmp_path)
    values, sigmas = scenario.values(), scenario.sigmas()
    assert mismatches(read_values(out, RESULT_REFS), expected(values, sigmas), name) == []
    actual = read_values(out, RISK_RESULT_REFS)
    assert mismatches(actual, expected_risk(values, sigmas), name) == []


@SMALL_GROUP
@pytest.mark.parametrize("p", [1, 37.5, 99])
def test_the_risk_sheets_percentile_of_your_choice(small_book, ada, p):
    # every percentile 1-99 on the sheet, as in the CLI and the add-in: typed into its cell
    got = small_book.function([CHOSEN_P_REF], [CHOSEN_REF])(p)[CHOSEN_REF]
    want = expected_risk(ada.values(), ada.sigmas(), SMALL_TRIALS, chosen=p)[CHOSEN_REF].value
    assert got == pytest.approx(want, rel=1e-9)
