"""Monte Carlo: reproducible, statistically right where the answer is known, truncating."""

from __future__ import annotations

from statistics import NormalDist

import numpy as np
import pytest

from photocost.core.errors import SamplingError
from photocost.core.job import Job
from photocost.core.model import evaluate
from photocost.core.montecarlo import monte_carlo, sample_inputs
from photocost.core.uncertainty import model_error_budget

# standard normal quantiles, from tables: P10 −1.28155, P80 0.84162, P90 1.28155
Z = {10: -1.281552, 50: 0.0, 80: 0.841621, 90: 1.281552}


def test_same_seed_same_result(ada):
    a = monte_carlo(ada.job, 20_000, seed=5)
    b = monte_carlo(ada.job, 20_000, seed=5)
    c = monte_carlo(ada.job, 20_000, seed=6)
    assert a.summary() == b.summary()
    assert a.summary() != c.summary()


def test_a_linear_case_has_the_normal_answer(ada):
    # With only CPOP uncertain, TPCOST is linear in it (through PMRAC), so TPCOST is normal with
    # sd = PMRAC/CPOP · σ_CPOP; percentiles are mean + z·sd.
    x = ada.values()
    sigmas = dict.fromkeys(x, 0.0)
    sigmas["CPOP"] = 20.0
    out = evaluate(x)
    sd = out["PMRAC"] / 180 * 20
    result = monte_carlo(Job(x, sigmas), 200_000, seed=1)
    tolerance = 4 * sd / np.sqrt(200_000)  # four standard errors
    assert result.mean == pytest.approx(out["TPCOST"], abs=tolerance)
    assert result.sd == pytest.approx(sd, rel=0.01)
    for p, z in Z.items():
        assert result.percentiles[p] == pytest.approx(out["TPCOST"] + z * sd, abs=2 * tolerance)
    assert result.truncated == {}  # N(180, 20) lies above 0 to 1e-19


def test_ada_county_monte_carlo_near_linear_and_skewed(ada):
    # PMRAC ∝ 1/ROP and NPPC ∝ 1/AE² are convex, so (Jensen) the mean lies above the cost at the
    # mean inputs and the spread a little above the linear sigma
    linear = model_error_budget(ada.values(), ada.sigmas())
    result = monte_carlo(ada.job, 100_000, seed=3)
    assert result.mean > linear.value
    # about 10 % above the linear sigma (1e6 samples: +10.15 %), on the warning's edge; 1e5
    # samples estimate the ratio to about ±0.3 %
    assert result.sd / linear.sigma == pytest.approx(1.1015, abs=0.006)
    assert (
        result.percentiles[50] - result.percentiles[10]
        < result.percentiles[90] - result.percentiles[50]
    )
    assert result.percentiles[10] < result.percentiles[50] < result.percentiles[80]
    assert result.percentiles[80] < result.percentiles[90]


def test_truncation_keeps_inputs_in_range_with_the_truncated_normal(ada):
    x, s = ada.values(), ada.sigmas()
    x["PPT"], s["PPT"] = 0.95, 0.1  # 30.85 % of N(0.95, 0.1) lies above 1 (tables: z = 0.5)
    x["CPT"], s["CPT"] = 1.0, 1.0  # 15.87 % lies below 0 (z = -1)
    samples = sample_inputs(Job(x, s), np.arange(1, 50_001))
    assert samples["PPT"].max() <= 1 and samples["PPT"].min() >= 0
    assert samples["CPT"].min() >= 0
    # the normal truncated at 1 keeps its shape below: P(PPT ≤ 0.85) = Φ(−1)/Φ(0.5)
    assert np.mean(samples["PPT"] <= 0.85) == pytest.approx(0.158655 / 0.691462, abs=0.01)
    # truncated below at 0: the mean of N(1, 1) | > 0 is 1 + φ(1)/Φ(1) = 1.28760
    assert samples["CPT"].mean() == pytest.approx(1 + 0.241971 / 0.841345, abs=0.01)
    result = monte_carlo(Job(x, s), 50_000, seed=0)
    assert result.truncated["PPT"] == pytest.approx(0.308538, abs=1e-6)
    assert result.truncated["CPT"] == pytest.approx(0.158655, abs=1e-6)


def test_strictly_positive_inputs_never_reach_zero(ada):
    x, s = ada.values(), ada.sigmas()
    s["RA"] = 150.0  # N(150, 150): half a sigma from zero
    samples = sample_inputs(Job(x, s), np.arange(1, 20_001), seed=1)
    assert samples["RA"].min() > 0
    assert sum(samples["RA"] < 1) > 0  # it does come close


def test_a_strongly_nonlinear_case_warns(ada):
    x, s = ada.values(), ada.sigmas()
    s["AE"] = 0.000015  # H ∝ AE and NPPC ∝ 1/AE²: far from linear at ±50 %
    linear = model_error_budget(x, s).sigma
    result = monte_carlo(Job(x, s), 50_000, seed=2)
    assert result.sigma_warning(linear) is not None
    assert "differs from the linear sigma" in result.sigma_warning(linear)


def test_impossible_sampling_is_refused(ada):
    x, s = ada.values(), ada.sigmas()
    x["PPLD"], s["PPLD"] = 0.0, 1e6  # almost nothing of N(0, 10⁶) lies in 0–1
    with pytest.raises(SamplingError, match="PPLD"):
        monte_carlo(Job(x, s), 1_000, seed=0)


def test_progress_is_reported_in_chunks(ada):
    seen = []
    monte_carlo(ada.job, 600_000, seed=0, progress=seen.append)
    assert sum(seen) == 600_000 and len(seen) > 1


def test_undefined_output_counts(ada):
    result = monte_carlo(ada.job, 1_000, seed=0, output="N")
    assert result.undefined == 1_000  # N is undefined without monumentation


def linear_case(ada):
    """Only CPOP uncertain: TPCOST is normal, with sd = PMRAC/CPOP · σ_CPOP."""
    x = ada.values()
    sigmas = dict.fromkeys(x, 0.0)
    sigmas["CPOP"] = 20.0
    out = evaluate(x)
    return x, sigmas, out["TPCOST"], out["PMRAC"] / 180 * 20


@pytest.mark.parametrize("p", [1, 5, 37.5, 95, 99])
def test_every_percentile_asked_for_is_reported(ada, p):
    # the percentiles argument was ignored (P95 raised KeyError in the add-in); now each one
    # asked for is reported and, in the normal case, lies at mean + z·sd
    x, sigmas, mean, sd = linear_case(ada)
    result = monte_carlo(Job(x, sigmas), 200_000, seed=1, percentiles=(p,))
    assert list(result.percentiles) == [p]
    z = NormalDist().inv_cdf(p / 100)
    assert result.percentiles[p] == pytest.approx(mean + z * sd, abs=0.02 * sd)
    assert f"p{p:g}" in result.summary()


def test_a_percentile_outside_0_100_is_refused(ada):
    with pytest.raises(ValueError, match="between 0 and 100"):
        monte_carlo(ada.job, 100, seed=1, percentiles=(100,))


def brown_far_from_the_office(brown):
    """Brown's project 100 km from the office: R = 50 ± 10 km/h leaves a day of 8 − 200/R h."""
    x = brown.values()
    x["DGT"] = 100.0
    return x, brown.sigmas()


def excluded_share_by_hand(brown) -> float:
    # a sample breaks the limit when 8 − 2·DGT/R < TSM, i.e. R < 2·DGT/(8 − TSM): integrate
    # P(R below that) over DGT ~ N(100, 2) and TSM ~ N(1, 0.2) on a grid (R ~ N(50, 10))
    s = brown.sigmas()
    dgt, tsm, r = NormalDist(100, s["DGT"]), NormalDist(1, s["TSM"]), NormalDist(50, s["R"])
    total = 0.0
    grid = np.linspace(-5, 5, 201)
    weights = np.exp(-(grid**2) / 2)
    weights /= weights.sum()
    for gd, wd in zip(grid, weights, strict=True):
        for gt, wt in zip(grid, weights, strict=True):
            d = dgt.mean + gd * dgt.stdev
            t = tsm.mean + gt * tsm.stdev
            total += wd * wt * (r.cdf(2 * d / (8 - t)) - r.cdf(0)) / (1 - r.cdf(0))
    return total


def test_infeasible_samples_are_counted_and_excluded(brown):
    x, s = brown_far_from_the_office(brown)
    results = [monte_carlo(Job(x, s), 100_000, seed=seed) for seed in (1, 2, 3)]
    want = excluded_share_by_hand(brown)
    for result in results:
        assert result.excluded / result.n == pytest.approx(want, abs=0.002)
        assert "fewer than one monument" in result.exclusion_rule
    # without them the spread no longer depends on the seed (it varied by a factor of 60)
    sds = [r.sd for r in results]
    assert max(sds) / min(sds) < 1.02


def test_no_sample_is_excluded_without_monumentation(ada):
    assert monte_carlo(ada.job, 20_000, seed=1).excluded == 0
