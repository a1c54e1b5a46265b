"""The ledger of completed jobs and the backtest (issue 28, items 1 and 2's backtest).

Expected numbers come from scipy (Clopper-Pearson, Student's t), from an independent count of
the trials, and from ledgers simulated from the model itself with a known injected bias.
"""

from __future__ import annotations

import math
import shutil

import numpy as np
import pytest
from scipy import stats

from photocost.core.montecarlo import monte_carlo
from photocost.history.backtest import TOTAL, backtest, share_interval
from photocost.history.ledger import TASK_COLUMNS, LedgerError, read_ledger
from photocost.project.scenario import load_scenario, template_path

from ..conftest import run

HEADER = "id,year,scenario,actual"


@pytest.fixture
def folder(tmp_path):
    shutil.copyfile(template_path("ada_county_1978.toml"), tmp_path / "ada.toml")
    return tmp_path


def _ledger(folder, text: str):
    path = folder / "ledger.csv"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize(
    ("rows", "words"),
    [
        ("id,year,scenario,actual,colour\nj1,1978,ada.toml,1,red",
         "line 1, header = 'colour': unknown"),
        ("id,year,actual\nj1,1978,1", "line 1, header = 'scenario': missing"),
        ("id,year,scenario,actual\nj1,1978,ada.toml,1" + "0" * 5000, "(5,001 characters)"),
        (f"{HEADER}\nj1,78.5,ada.toml,125000", "line 2, year = '78.5': a whole year"),
        (f"{HEADER}\nj1,1978,ada.toml,-5", "line 2, actual = '-5': the job's actual direct cost"),
        (f"{HEADER}\nj1,1978,ada.toml,\"125,000\"", "no thousands separators"),
        (f"{HEADER}\nj1,1978,ada.toml,1\nj1,1979,ada.toml,2", "line 3, id = 'j1': another job"),
        (f"{HEADER}\nj1,1978,gone.toml,1", "line 2, scenario = 'gone.toml': not a valid scenario"),
        (f"{HEADER},currency\nj1,1978,ada.toml,1,EUR", "the scenario's currency is $"),
        (f"{HEADER},cost_year\nj1,1978,ada.toml,1,2020", "the scenario's rates are of 1978"),
        (f"{HEADER}\nj1,1978,ada.toml,1,extra", "line 2, row = ['extra']: more cells"),
        (HEADER + "," + ",".join(TASK_COLUMNS) + "\nj1,1978,ada.toml,100,10,10,10,10,10",
         "the tasks' actuals add up to 50.00"),
        (HEADER + "\n", "the ledger holds no job"),
    ],
)  # fmt: skip
def test_a_bad_row_is_refused_with_its_line_and_rule(folder, rows, words):
    with pytest.raises(LedgerError) as caught:
        read_ledger(_ledger(folder, rows))
    assert words in str(caught.value)


def test_every_problem_is_named_at_once_and_the_command_says_so_in_lines(folder):
    path = _ledger(folder, f"{HEADER}\nj1,1978,ada.toml,-1\nj2,19x,ada.toml,5\n")
    result = run("history", "check", str(path))
    assert result.exit_code == 2
    assert "2 problems in the ledger" in result.output
    assert "line 2, actual" in result.output and "line 3, year" in result.output
    assert "Traceback" not in result.output


def test_the_shipped_ledger_is_the_papers_record(folder):
    result = run("history", "check", str(template_path("ledger.csv")))
    assert result.exit_code == 0 and "OK, 2 job(s) from 1978" in result.output
    jobs = read_ledger(template_path("ledger.csv")).jobs
    assert [j.actual for j in jobs] == [125_000, 132_000]  # Crossfield (1985), Table 4's text


def test_where_each_actual_fell_is_the_share_of_the_trials_below_it(folder):
    path = _ledger(folder, f"{HEADER}\nlow,1978,ada.toml,125000\nhigh,1978,ada.toml,160000\n")
    result = backtest(read_ledger(path))
    ada = read_ledger(path).jobs[0].scenario
    outcomes = monte_carlo(ada.job, 1000, 1).outcomes
    for score, actual in zip(result.scores, (125_000, 160_000), strict=True):
        assert score.where == np.count_nonzero(outcomes <= actual) / outcomes.size
        assert score.p80 == pytest.approx(np.percentile(outcomes, 80), rel=1e-12)
    assert (result.under_p80.count, result.under_p50.count) == (1, 1)


@pytest.mark.parametrize(("count", "n"), [(0, 10), (7, 10), (10, 10), (32, 40)])
def test_the_share_intervals_are_clopper_pearsons(count, n):
    share = share_interval(count, n)
    low = 0.0 if count == 0 else stats.beta.ppf(0.05, count, n - count + 1)
    high = 1.0 if count == n else stats.beta.ppf(0.95, count + 1, n - count)
    assert (share.low, share.high) == (
        pytest.approx(low, abs=1e-12),
        pytest.approx(high, abs=1e-12),
    )


def _simulated(folder, jobs: int, measurement: float, scatter: float = 0.1, seed: int = 7):
    """A ledger of ``jobs`` simulated from Ada County's own distributions (one trial each, on
    another seed than the estimate's), each task's actual times e^(scatter·z), measurement
    times ``measurement`` besides."""
    from photocost.history.simulate import simulated_ledger
    from photocost.project.scenario import load_scenario

    ada = load_scenario(folder / "ada.toml")
    bias = {"measurement, reduction and adjustment": measurement}
    text = simulated_ledger(ada, "ada.toml", jobs, bias, scatter, seed, year=1978)
    return read_ledger(_ledger(folder, text))


def test_an_injected_measurement_bias_is_recovered(folder):
    result = backtest(_simulated(folder, 40, measurement=1.15))
    measurement = result.bias["measurement, reduction and adjustment"]
    assert measurement.low <= 1.15 <= measurement.high and measurement.low > 1.0
    for task in ("photography and flight", "targeting", "planning"):
        assert result.bias[task].low <= 1.0 <= result.bias[task].high, task
    # the estimates' P80 no longer covers 80 % of the jobs: the interval says so
    assert result.under_p80.high < 0.8


def test_an_unbiased_ledger_leaves_the_factors_at_one(folder):
    result = backtest(_simulated(folder, 40, measurement=1.0, seed=11))
    for task, bias in result.bias.items():
        if task != "monumentation":  # Ada County has none: no ratio to take
            assert bias.low <= 1.0 <= bias.high, task
    assert result.under_p80.low <= 0.8 <= result.under_p80.high
    assert TOTAL in result.bias


def test_the_bias_interval_is_students(folder):
    result = backtest(_simulated(folder, 10, measurement=1.0, seed=3))
    ratios = [s.job.actual / s.p50 for s in result.scores]
    logs = np.log(ratios)
    half = stats.t.ppf(0.95, 9) * logs.std(ddof=1) / math.sqrt(10)
    total = result.bias[TOTAL]
    assert total.factor == pytest.approx(math.exp(logs.mean()), rel=1e-12)
    assert (total.low, total.high) == (
        pytest.approx(math.exp(logs.mean() - half), rel=1e-12),
        pytest.approx(math.exp(logs.mean() + half), rel=1e-12),
    )


def test_calibrate_prints_the_backtest(folder):
    result = run("calibrate", str(template_path("ledger.csv")))
    assert result.exit_code == 0, result.output
    assert "under their P80: 2 of 2 jobs" in result.output
    assert "$125,000" in result.output and "$132,000" in result.output


def test_the_profile_recovers_the_bias_and_its_p80_covers_fresh_jobs(folder):
    from photocost.history.profile import calibrated_costs
    from photocost.project.estimate import run_estimate
    from photocost.project.scenario import load_scenario

    result = backtest(_simulated(folder, 40, measurement=1.15))
    measurement = result.profile["measurement, reduction and adjustment"]
    low, high = measurement.interval()
    assert low <= 1.15 <= high and low > 1.0
    for task in ("photography and flight", "targeting", "planning"):
        low, high = result.profile[task].interval()
        assert low <= 1.0 <= high, task
    # 1,000 fresh jobs from the same truth: the calibrated P80 covers 80 % ± 3 % of them (the
    # factors learnt from 40 jobs move it by a few points), the estimate's own does not
    fresh = np.array([job.actual for job in _simulated(folder, 1000, 1.15, seed=107).jobs])
    est = run_estimate(load_scenario(folder / "ada.toml"), mc_samples=10_000, keep_trials=True)
    table = est.trials()
    calibrated = np.percentile(calibrated_costs(table, result.profile, 1)[~table.excluded], 80)
    assert abs(np.mean(fresh <= calibrated) - 0.8) <= 0.03
    assert np.mean(fresh <= est.monte_carlo.percentile(80)) < 0.7
    # and the honest score says so of the ledger itself
    assert result.loo_before.high < 0.8 <= result.loo_after.high


def test_calibrate_writes_the_profile_and_keeps_an_edited_one(folder, tmp_path):
    import tomllib

    profile = tmp_path / "firm.toml"
    ledger = str(template_path("ledger.csv"))
    assert run("calibrate", ledger, "-o", str(profile)).exit_code == 0
    factors = tomllib.loads(profile.read_text())["factors"]
    # a ledger of totals gives one factor on all the work, which a scenario then names
    assert set(factors) == {"all the work"} and factors["all the work"]["jobs"] == 2
    scenario = tmp_path / "next.toml"
    scenario.write_text(
        template_path("ada_county_1978.toml").read_text()
        + '\n[calibration]\nprofile = "firm.toml"\n'
    )
    (factor,) = load_scenario(scenario).calibration.factors
    assert factor.median == factors["all the work"]["median"] and factor.years == (1978, 1978)
    profile.write_text("# mine\n")
    again = run("calibrate", ledger, "-o", str(profile))
    assert again.exit_code == 2 and profile.read_text() == "# mine\n"


def test_calibrate_draws_its_picture(tmp_path):
    plot = tmp_path / "backtest.png"
    ledger = str(template_path("ledger.csv"))
    result = run("calibrate", ledger, "--plot", str(plot))
    assert result.exit_code == 0, result.output
    data = plot.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (width, height) == (1210, 495)  # 11 × 4.5 inches at 110 dpi
    again = run("calibrate", ledger, "--plot", str(plot))
    assert again.exit_code == 2 and plot.read_bytes() == data  # never over a file unasked


def test_from_ten_jobs_the_factors_intervals_hold_the_truth_about_nine_times_in_ten(folder):
    # 20 ledgers of 10 jobs each (measurement +15 %, the other tasks unbiased): of the 80
    # intervals (4 tasks; Ada County has no monumentation), a 90 % interval misses about 8; 64
    # or more hold the truth unless the intervals are too narrow (3 sd below the 72 expected)
    truth = {"photography and flight": 1.0, "targeting": 1.0, "planning": 1.0}
    truth["measurement, reduction and adjustment"] = 1.15
    held = 0
    for seed in range(20):
        profile = backtest(_simulated(folder, 10, measurement=1.15, seed=1000 + seed)).profile
        for task, factor in truth.items():
            low, high = profile[task].interval()
            held += low <= factor <= high
    assert held >= 64, held
