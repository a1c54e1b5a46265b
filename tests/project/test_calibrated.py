"""A firm profile prices the next bid (issue 28, item 3): a scenario's ``[calibration]`` enters
the direct cost, the error routine, the trials, the contingency and the bid, alike in Python
and in the workbook's formulas (LibreOffice, Gnumeric and ``formulas`` recompute them); the
workbook shows the factors as editable cells with their provenance and ``verify`` audits
them; without a calibration every number is the paper's, and a factor of exactly 1 changes
nothing.
"""

from __future__ import annotations

import math
import shutil

import numpy as np
import openpyxl
import pytest
from scipy import stats

from photocost.boundary.open_workbook import load_untrusted
from photocost.boundary.recalc import gnumeric_recalculate, libreoffice_recalculate, read_values
from photocost.core.catalogue import INPUT_SYMBOLS, TASKS
from photocost.core.errors import InputError
from photocost.core.hdr import hdr_uniform
from photocost.core.uncertainty import model_error_budget
from photocost.project.contingency import markups
from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario
from photocost.project.scenario_toml import scenario_toml
from photocost.verify.verifier import verify_workbook
from photocost.workbook import layout as L
from photocost.workbook.build import write_workbook
from photocost.workbook.read import scenario_from_workbook

from ..conftest import FIRM, ROOT, ada_text, run
from ..harness import require_gnumeric, require_libreoffice

MEASURE, TARGET = "measurement, reduction and adjustment", "targeting"
TRIALS = 200


def _task(outputs, task: str) -> float:
    return sum(outputs[s] for s in TASKS[task].values())


@pytest.fixture(scope="module")
def est(calibrated):
    return run_estimate(calibrated, mc_samples=1000, keep_trials=True)


# --- the scenario ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("table", "named", "rule"),
    [
        ("factors = { planning = { median = 0, log_sd = 0.1 } }", "planning.median", "0.1 to 10"),
        ("factors = { planning = { median = 1, log_sd = -1 } }", "planning.log_sd", "0 to 1"),
        ("factors = { plannning = { median = 1, log_sd = 0.1 } }", "plannning", "did you mean"),
        (
            'factors = { "all the work" = { median = 1, log_sd = 0.1 }, planning = { median = 1,'
            " log_sd = 0.1 } }",
            "calibration.factors",
            "give it alone",
        ),
        (
            "factors = { planning = { median = 1, log_sd = 0.1, years = [2024, 2015] } }",
            "planning.years",
            "first and last year",
        ),
        ("factors = {}", "calibration.factors", "a table of factors"),
        ('profile = "no-such-profile.toml"', "calibration.profile", "cannot read the profile"),
        ('profile = "p.toml"\nfactors = {}', "calibration.factors", "a profile or factors"),
        ("profil = 1", "calibration.profil", "did you mean profile"),
    ],
)
def test_a_bad_calibration_is_refused_naming_key_value_and_rule(table, named, rule):
    with pytest.raises(InputError) as caught:
        parse_scenario(ada_text() + f"\n[calibration]\n{table}\n")
    message = str(caught.value)
    assert named in message and rule in message, message


def test_a_profile_file_is_read_beside_the_scenario(tmp_path):
    (tmp_path / "firm.toml").write_text(
        '[profile]\nledger = "jobs.csv"\njobs = 7\nyears = [2018, 2024]\n\n[factors]\n'
        "planning = { median = 1.2, log_sd = 0.15, jobs = 7 }\n",
        encoding="utf-8",
    )
    scenario_file = tmp_path / "job.toml"
    scenario_file.write_text(ada_text() + '\n[calibration]\nprofile = "firm.toml"\n', "utf-8")
    from photocost.project.scenario import load_scenario

    (factor,) = load_scenario(scenario_file).calibration.factors
    assert (factor.covers, factor.median, factor.log_sd) == ("planning", 1.2, 0.15)
    assert factor.years == (2018, 2024)  # the profile's years, where the factor gives none
    assert "jobs.csv" in load_scenario(scenario_file).calibration.source


# --- the estimate ------------------------------------------------------------------------


def test_ctpcost_is_each_task_times_its_factor(est):
    by_hand = est.tpcost + (0.95 - 1) * _task(est.outputs, TARGET)
    by_hand += (1.15 - 1) * _task(est.outputs, MEASURE)
    assert est.total == pytest.approx(by_hand, rel=1e-12)
    priced = est.priced_task_costs()
    assert sum(sum(p.values()) for p in priced.values()) == pytest.approx(est.total, rel=1e-12)


def test_a_factors_sigma_is_its_lognormals_sd(calibrated):
    for f in calibrated.calibration.factors:
        assert f.sd == pytest.approx(stats.lognorm.std(f.log_sd, scale=f.median), rel=1e-12)


def test_ctpcost_sigma_combines_the_tasks_routines_and_the_factors(est, calibrated):
    # independently: each part's own error budget (the paper's routine on that output), the
    # parts' partials summed with their factors, and each factor's term (its task's cost × sd)
    values, sigmas = calibrated.values(), calibrated.sigmas()
    factor = {TARGET: 0.95, MEASURE: 1.15}
    partial = dict.fromkeys(INPUT_SYMBOLS, 0.0)
    for task, parts in TASKS.items():
        for symbol in parts.values():
            budget = model_error_budget(values, sigmas, symbol)
            for s, p in budget.partials.items():
                partial[s] += factor.get(task, 1.0) * p
    variance = sum((partial[s] * sigmas[s]) ** 2 for s in INPUT_SYMBOLS)
    for f in calibrated.calibration.factors:
        variance += (_task(est.outputs, f.covers) * f.sd) ** 2
    assert est.sigma == pytest.approx(math.sqrt(variance), rel=1e-6)
    assert sum(est.priced_budget.shares.values()) == pytest.approx(100)


def test_each_trial_draws_the_factors_from_their_own_hdr_variables(est, calibrated):
    table = est.trials()
    for f in calibrated.calibration.factors:
        task = list(TASKS).index(f.covers) + 1
        u = np.array([hdr_uniform(t, 200 + task, 1) for t in range(1, 1001)])
        want = stats.lognorm.ppf(u, f.log_sd, scale=f.median)
        np.testing.assert_allclose(table.firm[f.symbol], want, rtol=1e-9, err_msg=f.symbol)
    by_hand = np.asarray(table.outputs["TPCOST"], dtype=float).copy()
    for f in calibrated.calibration.factors:
        cost = sum(np.asarray(table.outputs[s]) for s in TASKS[f.covers].values())
        by_hand += (table.firm[f.symbol] - 1) * cost
    np.testing.assert_allclose(table.outputs["CTPCOST"], by_hand, rtol=1e-12)
    # the Monte Carlo and the bid read the calibrated trials; the inputs' draws are the paper's
    kept = np.sort(by_hand[~table.excluded])
    assert est.monte_carlo.percentile(80) == pytest.approx(np.percentile(kept, 80), rel=1e-12)
    plain = run_estimate(parse_scenario(ada_text()), mc_samples=1000, keep_trials=True)
    for symbol in INPUT_SYMBOLS:
        np.testing.assert_array_equal(table.inputs[symbol], plain.trials().inputs[symbol])


def test_the_bid_prices_the_calibrated_p80(est):
    terms = est.scenario.bid
    reserve, overhead, profit = markups(est, terms)
    assert reserve == pytest.approx(est.monte_carlo.percentile(80) - est.total, rel=1e-12)
    bid = est.monte_carlo.percentile(80) * (1 + terms.overhead) * (1 + terms.profit)
    assert est.total + reserve + overhead + profit == pytest.approx(bid, rel=1e-12)


def test_a_factor_of_exactly_one_changes_nothing(ada):
    plain = run_estimate(ada, mc_samples=1000, keep_trials=True)
    one = parse_scenario(
        ada_text() + '\n[calibration]\nfactors = { "all the work" = { median = 1, log_sd = 0 } }\n'
    )
    same = run_estimate(one, mc_samples=1000, keep_trials=True)
    assert same.total == plain.total
    np.testing.assert_array_equal(same.monte_carlo.outcomes, plain.monte_carlo.outcomes)
    assert markups(same, same.scenario.bid) == markups(plain, plain.scenario.bid)
    assert same.sigma == pytest.approx(plain.sigma, rel=1e-9)  # the routine steps the factor


def test_without_a_calibration_the_estimate_is_the_papers(ada):
    plain = run_estimate(ada, mc_samples=1000)
    assert plain.priced_budget is None and plain.priced == "TPCOST"
    assert plain.total == plain.outputs["TPCOST"] and plain.sigma == plain.budget.sigma


def test_the_report_shows_the_factors_and_what_they_rest_on(est):
    from photocost.project.estimate_text import estimate_text

    text = estimate_text(est)
    assert "With the firm's record: an example firm, 12 jobs 2015-2024" in text
    assert f"{MEASURE:<40} × 1.150 (log-sd 0.100; 12 jobs, 2015–2024)" in text
    assert "Monte Carlo of CTPCOST (with the firm's factors)" in text
    data = est.to_json()["calibrated"]
    assert data["CTPCOST"] == pytest.approx(est.total)


# --- the workbook ------------------------------------------------------------------------


@pytest.fixture(scope="module")
def book(tmp_path_factory, calibrated):
    return write_workbook(calibrated, tmp_path_factory.mktemp("cal") / "cal.xlsx", trials=TRIALS)


def _cells(est) -> dict[tuple[str, str], float]:
    """The workbook's calibrated results and what the reference gives for them."""
    mc = est.monte_carlo
    reserve, overhead, profit = markups(est, est.scenario.bid)
    return {
        (L.CALIBRATION, f"C{L.CAL_TOTAL_ROWS['CTPCOST']}"): est.total,
        (L.CALIBRATION, f"C{L.CAL_TOTAL_ROWS['sigma']}"): est.sigma,
        (L.RISK, L.risk_stat_cell("P80")): mc.percentile(80),
        (L.RISK, L.risk_stat_cell("P80", "C")): est.total + stats.norm.ppf(0.8) * est.sigma,
        (L.PRICING, f"{L.AMOUNT_COL}{L.CONTINGENCY_ROW}"): reserve,
        (L.PRICING, f"{L.AMOUNT_COL}{L.DIRECT_ROW}"): est.total,
        (L.PRICING, f"{L.AMOUNT_COL}{L.TOTAL_ROW}"): est.total + reserve + overhead + profit,
    }


def _assert_reference(values, est) -> None:
    for ref, want in _cells(est).items():
        assert values[ref] == pytest.approx(want, rel=1e-9), ref


def test_libreoffice_recomputes_the_references_calibrated_bid(book, calibrated, tmp_path):
    require_libreoffice()
    (saved,) = libreoffice_recalculate([book], tmp_path)
    est = run_estimate(calibrated, mc_samples=TRIALS, keep_trials=True)
    _assert_reference(read_values(saved, list(_cells(est))), est)


def test_gnumeric_recomputes_the_references_calibrated_bid(book, calibrated, tmp_path):
    require_gnumeric()
    saved = gnumeric_recalculate(book, tmp_path)
    est = run_estimate(calibrated, mc_samples=TRIALS, keep_trials=True)
    _assert_reference(read_values(saved, list(_cells(est))), est)
    assert verify_workbook(saved).status == 0  # an honest save by Gnumeric verifies clean


def test_the_factors_are_editable_cells_with_their_provenance(book):
    ws = openpyxl.load_workbook(book)[L.CALIBRATION]
    row = L.cal_factor_row(1)
    assert ws[f"A{row}"].value == MEASURE and ws[f"B{row}"].value == "FIRM_MEASURE"
    for col in (L.CAL_COLUMNS["median"], L.CAL_COLUMNS["log-sd"]):
        assert ws[f"{col}{row}"].protection.locked is False
    assert ws[f"{L.CAL_COLUMNS['sd']}{row}"].protection.locked is not False
    assert (ws[f"F{row}"].value, ws[f"G{row}"].value, ws[f"H{row}"].value) == (12, 2015, 2024)
    assert ws[L.CAL_SOURCE_CELL].value == "an example firm, 12 jobs 2015-2024"
    validated = {str(r) for dv in ws.data_validations.dataValidation for r in dv.sqref.ranges}
    assert f"{L.CAL_COLUMNS['median']}{row}" in validated


def test_editing_a_factor_reprices_the_bid_at_once(book, tmp_path):
    # as a user would: the measurement factor to 1.3; LibreOffice recomputes; the bid is the
    # edited scenario's, and the file verifies clean at its new inputs
    require_libreoffice()
    edited = tmp_path / "edited.xlsx"
    shutil.copyfile(book, edited)
    wb = openpyxl.load_workbook(edited)
    wb[L.CALIBRATION][f"{L.CAL_COLUMNS['median']}{L.cal_factor_row(1)}"] = 1.3
    wb.save(edited)
    (saved,) = libreoffice_recalculate([edited], tmp_path / "lo")
    scenario = parse_scenario(ada_text() + FIRM.replace("median = 1.15", "median = 1.3"))
    est = run_estimate(scenario, mc_samples=TRIALS, keep_trials=True)
    _assert_reference(read_values(saved, list(_cells(est))), est)
    assert verify_workbook(saved).status == 0


def test_the_round_trip_keeps_the_factors(book, calibrated):
    back = scenario_from_workbook(load_untrusted(book), "cal.xlsx")
    assert back.calibration == calibrated.calibration
    again = parse_scenario(scenario_toml(back))
    assert again.calibration == calibrated.calibration


def test_a_calibrated_workbook_verifies_clean_and_a_forged_factor_does_not(book, tmp_path):
    assert verify_workbook(book).status == 0
    forged = tmp_path / "forged.xlsx"
    shutil.copyfile(book, forged)
    wb = openpyxl.load_workbook(forged)
    cell = f"C{L.CAL_TOTAL_ROWS['CTPCOST']}"
    formula = wb[L.CALIBRATION][cell].value
    assert "(FIRM_MEASURE-1)" in formula
    wb[L.CALIBRATION][cell] = formula.replace("(FIRM_MEASURE-1)", "0")  # the factor dropped
    wb.save(forged)
    require_libreoffice()
    report = verify_workbook(forged, engine="libreoffice")  # recomputed in 3 s, not 15
    assert report.status == 1
    assert any(f.cell == cell for f in report.findings), report.findings


def test_a_workbook_without_a_calibration_has_no_calibration_sheet(built):
    assert L.CALIBRATION not in openpyxl.load_workbook(built["ada"], read_only=True).sheetnames


# --- the shipped example: a profile learnt from a simulated ledger, and its record --------


@pytest.fixture(scope="module")
def profiled():
    from photocost.project.scenario import load_scenario, template_path

    return load_scenario(template_path("ada_county_calibrated.toml"))


def test_the_shipped_example_is_what_calibrate_learns_now():
    import importlib.util

    script = ROOT / "scripts" / "example_profile.py"
    spec = importlib.util.spec_from_file_location("example_profile", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for name, text in module.texts().items():
        committed = (script.parents[1] / "templates" / name).read_text(encoding="utf-8")
        assert committed == text, f"templates/{name} is stale: python scripts/example_profile.py"


def test_a_profile_learnt_from_the_ledger_prices_p80_bids_that_cover_80_percent(tmp_path):
    # the whole path a firm takes: a ledger (40 jobs simulated with measurement 15 % over the
    # model), calibrate -o firm.toml, the next scenario names it; that scenario's P80 covers
    # 80 % ± 3 % of 1,000 fresh jobs from the same truth, the paper's does not

    from photocost.history.simulate import simulated_ledger
    from photocost.project.scenario import load_scenario, template_path

    ada = template_path("ada_county_1978.toml")
    shutil.copyfile(ada, tmp_path / "ada.toml")
    truth = {MEASURE: 1.15}
    ledger = tmp_path / "jobs.csv"
    ledger.write_text(simulated_ledger(load_scenario(ada), "ada.toml", 40, truth), "utf-8")
    result = run("calibrate", str(ledger), "-o", str(tmp_path / "firm.toml"))
    assert result.exit_code == 0, result.output
    nxt = tmp_path / "next.toml"
    nxt.write_text(ada.read_text() + '\n[calibration]\nprofile = "firm.toml"\n', "utf-8")
    priced = run_estimate(load_scenario(nxt), mc_samples=10_000)
    plain = run_estimate(load_scenario(ada), mc_samples=10_000)
    fresh_text = simulated_ledger(load_scenario(ada), "ada.toml", 1000, truth, seed=107)
    fresh = np.array([float(line.split(",")[3]) for line in fresh_text.splitlines()[1:]])
    assert abs(np.mean(fresh <= priced.monte_carlo.percentile(80)) - 0.8) <= 0.03
    assert np.mean(fresh <= plain.monte_carlo.percentile(80)) < 0.7


def test_the_record_is_the_backtests(profiled):
    from photocost.history.backtest import backtest
    from photocost.history.ledger import read_ledger
    from photocost.project.scenario import template_path

    result = backtest(read_ledger(template_path("example_ledger.csv")))
    assert profiled.calibration.record == tuple(s.past_job() for s in result.scores)


def _record_refs(n: int) -> dict[str, tuple[str, str]]:
    refs = {w: (L.CALIBRATION, L.cal_summary_cell(w)) for w in L.CAL_RECORD_SUMMARY}
    for k in range(L.CAL_BINS):
        refs[f"bin {k}"] = (L.CALIBRATION, L.CAL_BIN_COLUMNS.count(L.CAL_RECORD_ROW + 2 + k))
    return refs


def test_libreoffice_recomputes_the_records_scores_as_the_backtest(profiled, tmp_path):
    # the sheet's formulas over the record against the backtest's own shares and bias, and
    # numpy's histogram of where the actuals fell
    require_libreoffice()
    from photocost.history.backtest import TOTAL, backtest
    from photocost.history.ledger import read_ledger
    from photocost.project.scenario import template_path

    book = write_workbook(profiled, tmp_path / "profiled.xlsx", trials=TRIALS)
    (saved,) = libreoffice_recalculate([book], tmp_path / "lo")
    refs = _record_refs(len(profiled.calibration.record))
    got = read_values(saved, list(refs.values()))
    result = backtest(read_ledger(template_path("example_ledger.csv")))
    assert got[refs["jobs"]] == 12
    assert got[refs["under P50"]] == pytest.approx(result.under_p50.share, abs=1e-12)
    assert got[refs["under P80"]] == pytest.approx(result.under_p80.share, abs=1e-12)
    # the record keeps the percentiles to the cent: the bias agrees to that
    assert got[refs["bias"]] == pytest.approx(result.bias[TOTAL].factor, rel=1e-6)
    counts, _ = np.histogram([s.where for s in result.scores], bins=10, range=(0, 1))
    assert [got[refs[f"bin {k}"]] for k in range(10)] == counts.tolist()
    assert verify_workbook(saved).status == 0


def test_the_round_trip_keeps_the_record(profiled, tmp_path):
    book = write_workbook(profiled, tmp_path / "profiled.xlsx", trials=30)
    back = scenario_from_workbook(load_untrusted(book), "profiled.xlsx")
    assert back.calibration.record == profiled.calibration.record
    assert back.calibration.factors == profiled.calibration.factors
    assert parse_scenario(scenario_toml(back)).calibration == back.calibration
    assert verify_workbook(book).status == 0


def test_a_bad_record_is_refused_naming_the_job_and_rule():
    record = (
        '[{ id = "j1", year = 2020, p10 = 5, p50 = 4, p80 = 6, p90 = 7, actual = 5, where = 0.5 }]'
    )
    table = f"record = {record}\nfactors = {{ planning = {{ median = 1, log_sd = 0.1 }} }}"
    with pytest.raises(InputError) as caught:
        parse_scenario(ada_text() + f"\n[calibration]\n{table}\n")
    assert "calibration.record[1].p10" in str(caught.value)
    assert "P10 ≤ P50 ≤ P80 ≤ P90" in str(caught.value)


def test_a_loosened_factor_validation_is_a_finding(book, tmp_path):
    forged = tmp_path / "loosened.xlsx"
    shutil.copyfile(book, forged)
    wb = openpyxl.load_workbook(forged)
    ws = wb[L.CALIBRATION]
    cell = f"{L.CAL_COLUMNS['median']}{L.cal_factor_row(1)}"
    for dv in ws.data_validations.dataValidation:
        if cell in {str(r) for r in dv.sqref.ranges}:
            dv.formula2 = "1000"  # a factor of 1,000 now accepted
    wb.save(forged)
    require_libreoffice()
    report = verify_workbook(forged, engine="libreoffice")
    assert report.status == 1
    assert any(f.cell == cell for f in report.findings), report.findings


def test_verify_says_plainly_what_a_calibrated_file_cannot_confirm(tmp_path, verifier):
    # the Calibration sheet's record and factors are read from the file and have no source
    # inside it: the report lists them as not verifiable from the file alone (issue 39)
    from photocost.project.scenario import parse_scenario, template_path
    from photocost.verify.numbers.stage import NOT_FROM_THE_FILE
    from photocost.workbook.build import build_workbook

    for name, noted in (("ada_county_calibrated.toml", True), ("ada_county_1978.toml", False)):
        path = tmp_path / f"{name}.xlsx"
        source = template_path(name)
        scenario = parse_scenario(source.read_text(encoding="utf-8"), str(source))
        build_workbook(scenario, 50).save(path)
        report = verifier.verify(path)
        assert report.status == 0
        assert (NOT_FROM_THE_FILE in report.notes) is noted
        assert "ledger" in NOT_FROM_THE_FILE and "not verifiable from the file alone" in (
            NOT_FROM_THE_FILE
        )
