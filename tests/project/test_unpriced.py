"""Every trial counts (issue 42, items 1 and 2): a trial the model cannot price (fewer than one
monument fits the 8-hour day) costs more than every priced one in each percentile, the
contingency, the coverage and the chances, in the reference and in the workbook's formulas
alike; a bid whose percentile falls among them is refused with the reason; with every trial
priced, everything is the paper's, bit for bit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from openpyxl import load_workbook

from photocost.core.montecarlo import counted_percentile
from photocost.project.contingency import UnpricedError, contingency, coverage
from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..conftest import ada_text, run

#: a corridor job with a long drive (110 ± 12 km each way at 50 km/h) and 2 h monuments: about
#: 3 % of the trials leave less than one monument's time in the day
LONG_DRIVE = {
    "TSM": "value = 2, sigma = 0.4",
    "DGT": "value = 110, sigma = 12",
    "R": "value = 50, sigma = 5",
    "CCD": "value = 300, sigma = 30",
    "SMEC": "value = 50, sigma = 5",
}


def _scenario(**changes: str):
    return parse_scenario(ada_text(**{**LONG_DRIVE, **changes}), "long-drive.toml")


def test_a_percentile_counts_the_unpriced_above_every_priced_one():
    # by hand, ranks from 0 over 1, 2, 3, 4 and one unpriced trial (n = 5): P50 is rank 2 (3),
    # P75 rank 3 (4), P70 rank 2.8 (3.8), P80 rank 3.2, between 4 and the unpriced: none
    kept = np.array([1.0, 2.0, 3.0, 4.0])
    assert counted_percentile(kept, 1, 50) == 3.0
    assert counted_percentile(kept, 1, 75) == 4.0
    assert counted_percentile(kept, 1, 70) == pytest.approx(3.8, rel=1e-15)
    assert math.isinf(counted_percentile(kept, 1, 80))


def test_with_every_trial_priced_the_percentile_is_numpy_s_bit_for_bit():
    rng = np.random.default_rng(42)
    for _ in range(20):
        kept = np.sort(rng.lognormal(11, 0.3, rng.integers(2, 500)))
        for p in (1, 10, 33.3, 50, 80, 90, 99):
            assert counted_percentile(kept, 0, p) == float(np.percentile(kept, p))


def test_the_bid_covers_80_percent_of_all_trials_within_the_binomial_precision():
    # issue 42's test: priced at P80 over 100,000 trials (seed 1), the priced direct cost
    # covers 80 % of 100,000 other trials (seed 2), the unpriced ones counted as not covered,
    # within 3 standard errors of the two binomial proportions (0.54 points); over the priced
    # trials alone (the rule before) it covered about 77.7 %
    scenario = _scenario()
    priced_on = run_estimate(scenario, mc_samples=100_000, seed=1)
    assert priced_on.monte_carlo.excluded / 100_000 == pytest.approx(0.029, abs=0.005)
    priced = priced_on.total + contingency(priced_on, scenario.bid)
    other = run_estimate(scenario, mc_samples=100_000, seed=2).monte_carlo
    share = other.share_at_most(priced)
    assert abs(share - 0.80) <= 3 * math.sqrt(2 * 0.8 * 0.2 / 100_000), share
    assert coverage(priced_on, scenario.bid) == pytest.approx(0.80, abs=1e-5)


def test_a_bid_among_the_unpriced_trials_is_refused_with_the_reason():
    scenario = _scenario(DGT="value = 137, sigma = 10")  # a quarter of the trials unpriced
    est = run_estimate(scenario, mc_samples=1000)
    with pytest.raises(UnpricedError) as caught:
        contingency(est, scenario.bid)
    assert caught.value.unpriced == est.monte_carlo.excluded > 200
    assert "the bid's P80 cannot be priced" in caught.value.message


def test_the_workbook_counts_the_unpriced_and_the_bid_names_the_trials_run(tmp_path):
    # the reference's answers are the workbook's cached values (the harness ties the
    # formulas to them: test_the_long_drive_job_in_libreoffice_formulas_and_gnumeric)
    scenario = _scenario()
    path = tmp_path / "long.xlsx"
    build_workbook(scenario, 1000).save(path)
    wb = load_workbook(path, data_only=True)
    risk = wb[L.RISK]
    est = run_estimate(scenario, mc_samples=1000)
    mc = est.monte_carlo
    assert 0 < mc.excluded == risk[L.RISK_EXCLUDED_CELL].value
    assert risk[L.risk_stat_cell("P80")].value == pytest.approx(mc.percentile(80), rel=1e-12)
    bid_text = " ".join(str(c.value) for row in wb[L.BID].iter_rows() for c in row if c.value)
    assert "1,000 projects our cost model simulated" in bid_text
    assert f"{mc.kept:,} projects" not in bid_text
    words = wb[L.PRICING][f"A{L.RISK_WORDS_ROW}"].value
    assert f"({mc.excluded} the model cannot price" in words
    # item 4: the interval's top stands under its own heading, not the normal approximation's
    heading = L.RISK_ANSWER_FIRST_ROW - 1
    assert (risk[f"B{heading}"].value, risk[f"C{heading}"].value) == (
        "the trials",
        "interval's top",
    )
    assert risk[L.risk_answer_cell("low", "C")].value == pytest.approx(mc.percentile(80), rel=0.02)


@pytest.mark.libreoffice
def test_the_long_drive_job_in_libreoffice_formulas_and_gnumeric(tmp_path):
    # the percentiles, coverage, chances and interval over the counted trials: LibreOffice's
    # and formulas' recomputation and Gnumeric's saved values agree with the reference
    from photocost.boundary.recalc import gnumeric_recalculate
    from photocost.verify.verifier import verify_workbook

    from ..harness import require_gnumeric, require_libreoffice

    require_libreoffice()
    require_gnumeric()
    path = tmp_path / "long.xlsx"
    build_workbook(_scenario(), 1000).save(path)
    report = verify_workbook(path, "both")
    assert report.status == 0 and set(report.engines) == {"formulas", "libreoffice"}, (
        report.findings[:3]
    )
    assert report.largest_difference < 1e-9
    saved = gnumeric_recalculate(path, tmp_path / "gnumeric")
    assert verify_workbook(saved).status == 0


def test_a_workbook_no_trial_prices_is_refused_whatever_the_basis(tmp_path):
    # every trial unpriced (DGT 230 km at 50 km/h: 9.2 h of driving) and a normal basis, so no
    # Monte Carlo percentile is asked for: the Risk sheet's histogram once took np.percentile
    # of no trial (IndexError, a traceback); now the build says why it cannot

    text = ada_text(**{**LONG_DRIVE, "DGT": "value = 230, sigma = 1"})
    text = text.replace("[bid]\n", '[bid]\ncontingency = "P80 normal"\n', 1)
    scenario = tmp_path / "unpriced.toml"
    scenario.write_text(text, encoding="utf-8")
    result = run("build", str(scenario), "-o", str(tmp_path / "u.xlsx"))
    assert result.exit_code == 2, result.output  # the error said, not a traceback
    assert "the trials cannot be summarised: 1,000 of the 1,000 trials" in result.output
    assert not (tmp_path / "u.xlsx").exists()


def test_an_estimate_whose_trials_are_all_unpriced_prints_no_nan_and_warns_of_nothing_numpy(
    tmp_path,
):
    # no trial priced: the summary says "–" and why; the sigma comparison once printed "Monte
    # Carlo sigma of TPCOST (nan) … by nan%", and the expected margin took a mean of no trial
    # (numpy's RuntimeWarning on the terminal)
    import warnings

    text = ada_text(**{**LONG_DRIVE, "DGT": "value = 230, sigma = 1"})
    text = text.replace("[bid]\n", '[bid]\ncontingency = "P80 normal"\n', 1)
    scenario = tmp_path / "unpriced.toml"
    scenario.write_text(text, encoding="utf-8")
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        result = run("estimate", str(scenario), "--mc", "1000")
    assert result.exit_code == 0, result.output
    assert "1,000 of the 1,000 trials (100.00 %) the model cannot price" in result.output
    assert "mean –, sd –" in result.output and "expected margin –" in result.output
    assert "nan" not in result.output.lower()
