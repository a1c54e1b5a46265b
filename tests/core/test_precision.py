"""The estimator's answers at the bid's price, and how precise the bid's percentile is.

Expected numbers from scipy (the binomial's quantiles, the normal's) and from counting the
trials directly, not from the functions under test.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from photocost.core.precision import binomial_quantile, interval_ranks, trials_for
from photocost.project.contingency import markups, risk_answers
from photocost.project.estimate import run_estimate

from ..conftest import run


@pytest.mark.parametrize("n", [2, 10, 25, 200, 1_000, 10_000])
@pytest.mark.parametrize("p", [0.05, 0.5, 0.8, 0.95])
@pytest.mark.parametrize("q", [0.025, 0.5, 0.975])
def test_the_binomial_quantile_is_scipys(n, p, q):
    assert binomial_quantile(n, p, q) == int(stats.binom.ppf(q, n, p))


@pytest.mark.parametrize("n", [200, 1_000, 5_000])
def test_the_interval_brackets_the_percentile_95_times_in_100(n):
    # the ranks' coverage is the binomial's probability F(u - 1) - F(l - 1), at least 95 %
    low, high = interval_ranks(n, 0.8)
    covered = stats.binom.cdf(high - 1, n, 0.8) - stats.binom.cdf(low - 1, n, 0.8)
    assert covered >= 0.95
    # and, drawn: 2,000 samples of a lognormal cost, its true P80 inside 95 % of the time
    rng = np.random.default_rng(n)
    truth = stats.lognorm.ppf(0.8, 0.4)
    samples = np.sort(rng.lognormal(0, 0.4, size=(2_000, n)), axis=1)
    inside = (samples[:, low - 1] <= truth) & (truth <= samples[:, high - 1])
    assert abs(inside.mean() - covered) < 0.02


def test_trials_for_an_interval_of_one_point():
    z = stats.norm.ppf(0.975)
    assert trials_for(0.8) == int(np.ceil(z * z * 0.8 * 0.2 / 0.01**2)) == 6_147


def test_the_answers_count_the_trials(ada):
    est = run_estimate(ada, mc_samples=1_000)
    terms = ada.bid
    answers = risk_answers(est, terms)
    outcomes = est.monte_carlo.outcomes
    reserve, overhead, profit = markups(est, terms)
    price = est.total + reserve + overhead + profit
    assert answers.price == pytest.approx(price, rel=1e-15)
    assert answers.exceeds == np.count_nonzero(outcomes > est.total + reserve) / outcomes.size
    # loses money: direct cost plus the overhead on it, at the bid's rate, above the price
    losing = np.count_nonzero(outcomes * (1 + terms.overhead) > price) / outcomes.size
    assert answers.loses == pytest.approx(losing, abs=1e-12)
    assert answers.margin == pytest.approx(price - (1 + terms.overhead) * outcomes.mean())
    low, high = (int(stats.binom.ppf(q, 1_000, 0.8)) for q in (0.025, 0.975))
    assert (answers.low, answers.high) == (outcomes[low - 1], outcomes[high])
    assert answers.low <= est.monte_carlo.percentile(80) <= answers.high


def test_estimate_mc_prints_the_answers():

    output = run("estimate", "--mc", "1000").output
    # Ada County's default bid on the Risk sheet's 1,000 trials: 200 of them above the P80
    # (by construction of a percentile), 67 above the break-even (counted in the test above)
    assert "the direct cost exceeds the priced $145,308 in 20.0 % of the trials" in output
    assert "the job loses money (direct cost + overhead above the price) in 6.7 %" in output
    assert "about 6,147 trials would pin it to ± 1 point" in output


@pytest.mark.parametrize(
    ("raw", "step"),
    [(1234, 2000), (2000, 2000), (2500, 2500), (2501, 5000), (0.7, 1), (10, 10), (51, 100)],
)
def test_round_bin_widths(raw, step):
    from photocost.workbook.risk_sheet import round_step

    assert round_step(raw) == pytest.approx(step, rel=1e-15)


def test_the_histogram_bins_start_and_step_on_round_amounts(tmp_path, ada):
    from photocost.boundary.recalc import read_values
    from photocost.workbook import layout as L
    from photocost.workbook.build import build_workbook

    path = tmp_path / "bins.xlsx"
    build_workbook(ada).save(path)
    first = L.RISK_BIN_FIRST_ROW
    refs = [(L.RISK, f"M{first + i}") for i in range(L.RISK_BINS)]
    got = read_values(path, [*refs, (L.RISK, L.RISK_BIN_WIDTH_CELL)])
    width = got[(L.RISK, L.RISK_BIN_WIDTH_CELL)]
    starts = [got[ref] for ref in refs]
    # Ada County's 1,000 trials: P1 to P99 is about $100,000 wide, so bins of $5,000
    assert width == 5_000
    assert all(s % width == 0 for s in starts) and starts == sorted(starts)
    mc = run_estimate(ada, mc_samples=1_000).monte_carlo
    assert starts[0] <= mc.percentile(1) < starts[0] + width
