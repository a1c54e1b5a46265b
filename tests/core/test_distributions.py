"""Skewed and quantile-given inputs, and inputs that move together (issue 27, items 1 and 2).

Every quantile function is compared with scipy's (the metalog, which scipy lacks, with Keelin's
published least-squares fit solved here by numpy); the default trials are compared, bit for
bit, with those of the version before distributions existed.
"""

from __future__ import annotations

import hashlib
import math

import numpy as np
import pytest
from scipy import integrate, stats

from photocost.core.beta import beta_quantile
from photocost.core.catalogue import input_spec
from photocost.core.distributions import Spread, quantile, spread_mass, standard_deviation
from photocost.core.errors import InputError
from photocost.core.metalog import METALOG_FEASIBLE, metalog_coefficients
from photocost.core.montecarlo import trial_table
from photocost.core.sensitivity import rank_correlations
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario, parse_scenario, template_path

from ..conftest import DAY_RATES, GROUPS, SKEWED, ada_text

#: uniforms from the HDR generator's extremes (0.5/2**32 and its complement) to the middle
P = np.concatenate([[0.5 / 2**32, 1e-9, 1e-4], np.linspace(0.001, 0.999, 999), [1 - 1e-9]])


def _draw(symbol: str, value: float, sigma: float, spread: Spread, p: np.ndarray = P):
    spec = input_spec(symbol)
    lo, hi = spread_mass(spec, value, sigma, spread)
    return quantile(spec, value, sigma, spread, lo + p * (hi - lo))


@pytest.mark.parametrize(("low", "mode", "high"), [(380, 450, 700), (0, 0, 10), (5, 9, 9)])
def test_triangular_quantiles_and_sd_are_scipys(low, mode, high):
    spread = Spread("triangular", min=low, max=high)
    reference = stats.triang((mode - low) / (high - low), loc=low, scale=high - low)
    np.testing.assert_allclose(_draw("DCTC", mode, 0, spread), reference.ppf(P), rtol=1e-9)
    assert standard_deviation(input_spec("DCTC"), mode, 0, spread) == pytest.approx(
        reference.std(), rel=1e-12
    )


@pytest.mark.parametrize(("low", "mode", "high"), [(1.0, 1.19, 1.8), (0, 0, 4), (2, 7.9, 8)])
def test_pert_quantiles_and_sd_are_scipys_beta(low, mode, high):
    spread = Spread("pert", min=low, max=high)
    # PERT's beta written out from its definition (Malcolm et al. 1959; Vose), not from ours
    alpha = 1 + 4 * (mode - low) / (high - low)
    beta = 1 + 4 * (high - mode) / (high - low)
    reference = stats.beta(alpha, beta, loc=low, scale=high - low)
    np.testing.assert_allclose(_draw("PFAF", mode, 0, spread), reference.ppf(P), rtol=1e-9)
    assert standard_deviation(input_spec("PFAF"), mode, 0, spread) == pytest.approx(
        reference.std(), rel=1e-12
    )


@pytest.mark.parametrize(("a", "b"), [(1, 5), (5, 1), (3, 3), (1.37, 4.63), (1, 1)])
def test_the_beta_inverse_is_scipys_to_the_last_digits(a, b):
    np.testing.assert_allclose(beta_quantile(P, a, b), stats.beta.ppf(P, a, b), rtol=1e-12)


def test_lognormal_has_the_mean_and_sd_typed_and_is_cut_at_a_fractions_top():
    spread = Spread("lognormal")
    s = math.sqrt(math.log(1 + (150 / 1000) ** 2))
    reference = stats.lognorm(s, scale=1000 / math.sqrt(1 + (150 / 1000) ** 2))
    assert reference.mean() == pytest.approx(1000) and reference.std() == pytest.approx(150)
    np.testing.assert_allclose(_draw("CAH", 1000, 150, spread), reference.ppf(P), rtol=1e-9)
    # a fraction (PPT, 0-1) with a wide lognormal: the draws are the lognormal truncated at 1
    wide = stats.lognorm(math.sqrt(math.log(1 + 4)), scale=0.4 / math.sqrt(5))
    top = wide.cdf(1.0)
    truncated = wide.ppf(P * top)
    np.testing.assert_allclose(_draw("PPT", 0.4, 0.8, spread), truncated, rtol=1e-9)
    assert _draw("PPT", 0.4, 0.8, spread).max() <= 1.0


def _keelin_fit(xs, ys):
    """Keelin (2016) eq. 7: a = (YᵀY)⁻¹Yᵀz, Y's columns 1, L(y), (y − ½)L(y)."""
    ys = np.asarray(ys)
    logit = np.log(ys / (1 - ys))
    basis = np.column_stack([np.ones_like(ys), logit, (ys - 0.5) * logit])
    return np.linalg.solve(basis.T @ basis, basis.T @ np.asarray(xs))


@pytest.mark.parametrize(
    ("symbol", "p10", "p50", "p90", "bounds"),
    [
        ("ROP", 1100, 1500, 1700, {}),  # skewed low, semi-bounded at the input's 0
        ("RA", 130, 150, 200, {"min": 100}),  # skewed high, bounded below by the estimator
        ("PPT", 0.1, 0.25, 0.5, {}),  # a fraction: bounded by 0 and 1
        ("DCTC", 400, 450, 520, {"min": 300, "max": 800}),
    ],
)
def test_quantile_given_inputs_return_their_percentiles(symbol, p10, p50, p90, bounds):
    spec = input_spec(symbol)
    spread = Spread("quantiles", p10=p10, p90=p90, **bounds)
    got = _draw(symbol, p50, 0, spread, np.array([0.1, 0.5, 0.9]))
    np.testing.assert_allclose(got, [p10, p50, p90], rtol=1e-12)
    # the same metalog as Keelin's general fit through the three points, in its z
    low = bounds.get("min", spec.lower)
    high = bounds.get("max", spec.upper)

    def z(x):
        return math.log(x - low) if high is None else math.log((x - low) / (high - x))

    fit = _keelin_fit([z(p10), z(p50), z(p90)], [0.1, 0.5, 0.9])
    np.testing.assert_allclose(
        metalog_coefficients(p10, p50, p90, low, high), fit, rtol=1e-12, atol=1e-15
    )
    draws = _draw(symbol, p50, 0, spread)
    assert np.all(np.diff(draws) >= 0) and draws.min() >= low
    assert high is None or draws.max() <= high
    # its standard deviation is the quantile function's, integrated by scipy
    mean = integrate.quad(lambda y: _draw(symbol, p50, 0, spread, np.array([y]))[0], 0, 1)[0]
    second = integrate.quad(
        lambda y: (_draw(symbol, p50, 0, spread, np.array([y]))[0] - mean) ** 2, 0, 1
    )[0]
    assert standard_deviation(spec, p50, 0, spread) == pytest.approx(math.sqrt(second), rel=1e-9)


def test_the_metalog_feasibility_bound_is_keelins():
    y = np.linspace(1e-9, 1 - 1e-9, 2_000_001)
    worst = np.abs(y * (1 - y) * np.log(y / (1 - y)) + y - 0.5).max()
    assert 1 / worst == pytest.approx(METALOG_FEASIBLE, rel=1e-9)
    assert round(METALOG_FEASIBLE, 5) == 1.66711  # Keelin (2016), the three-term metalog


def test_a_stated_distributions_sigma_is_its_own_standard_deviation():
    scenario = parse_scenario(ada_text(**SKEWED))
    triangle = stats.triang(50 / 250, loc=400, scale=250)
    assert scenario.inputs["DCTC"].sigma == pytest.approx(triangle.std(), rel=1e-12)
    assert scenario.inputs["CAH"].sigma == 150
    # the error routine propagates it: DCTC's term is its partial times that sigma
    est = run_estimate(scenario)
    term = next(c for c in est.budget.contributions if c.symbol == "DCTC")
    assert term.sigma == scenario.inputs["DCTC"].sigma


def test_rank_correlations_at_ten_thousand_trials_are_the_targets():
    scenario = parse_scenario(ada_text(**SKEWED) + GROUPS)
    table = trial_table(scenario.job, 10_000, 1)
    day = ["CAH", "DCTC", "CPOP", "PR"]
    matrix = stats.spearmanr(np.column_stack([table.inputs[s] for s in day])).statistic
    pairs = matrix[np.triu_indices(len(day), 1)]
    assert np.all(np.abs(pairs - 0.6) <= 0.03), pairs
    production = stats.spearmanr(table.inputs["ROP"], table.inputs["RPP"]).statistic
    assert abs(production - 0.3) <= 0.03
    across = stats.spearmanr(table.inputs["CAH"], table.inputs["ROP"]).statistic
    assert abs(across) <= 0.03  # different groups stay independent


def test_costs_that_move_together_widen_the_tail():
    # every day rate raises the cost: moving together, their swings add up instead of cancelling
    independent = run_estimate(parse_scenario(ada_text(**SKEWED)), mc_samples=20_000)
    grouped = run_estimate(
        parse_scenario(ada_text(**SKEWED) + "\n[correlation]\n" + DAY_RATES), mc_samples=20_000
    )
    assert grouped.monte_carlo.sd > independent.monte_carlo.sd
    assert grouped.monte_carlo.percentiles[90] > independent.monte_carlo.percentiles[90]


#: SHA-256 of the default 1,000 trials (every input's draws, sorted by symbol, then TPCOST, as
#: little-endian doubles) computed by commit 775b4ba, the last version before distributions,
#: on each kind of machine the project has run on: numpy's float64 log and exp take AVX-512
#: code where the processor has it, which differs from libm's in the last bit of some draws, so
#: Brown's trials have one digest where the CPU has AVX-512 and another on an AMD EPYC with
#: AVX2 only (775b4ba's own code run there on 2026-12-23); Ada County's are the same on both
BEFORE = {
    "ada_county_1978.toml": {"e9ea8001574ebb27bebb41861f419fd566f7a5e909c11f7ec23e33415ad01869"},
    "brown_1976.toml": {
        "078495ed3fba475213a95ab7e72793cb9dfc6c6a1536cad2f25926b2331e7625",  # AVX-512
        "6e321998141835967222eeb3f25b36154fd041f437548905c71005e0af3f56ec",  # AVX2
    },
}


def _digest(table) -> str:
    digest = hashlib.sha256()
    for symbol in sorted(table.inputs):
        digest.update(np.ascontiguousarray(table.inputs[symbol], dtype="<f8").tobytes())
    digest.update(np.ascontiguousarray(table.outputs["TPCOST"], dtype="<f8").tobytes())
    return digest.hexdigest()


@pytest.mark.parametrize("name", sorted(BEFORE))
def test_the_default_trials_are_those_of_the_version_before_bit_for_bit(name):
    est = run_estimate(load_scenario(template_path(name)), mc_samples=1000, keep_trials=True)
    here = _digest(est.trials())
    assert here in BEFORE[name]
    # naming the paper's normal and an empty correlation table changes nothing either
    text = template_path(name).read_text(encoding="utf-8")
    named = text.replace("sigma = ", 'distribution = "normal", sigma = ') + "\n[correlation]\n"
    again = run_estimate(parse_scenario(named), mc_samples=1000, keep_trials=True)
    assert _digest(again.trials()) == here  # on this machine, bit for bit


@pytest.mark.parametrize(
    ("entry", "where", "words"),
    [
        ('value = 450, sigma = 50, distribution = "triangle"', "DCTC.distribution", "triangular"),
        ('value = 450, distribution = "triangular", min = 400', "DCTC.max", "missing"),
        ('value = 450, distribution = "triangular", min = 500, max = 600', "DCTC.min", "≤ value"),
        ('value = 450, sigma = 9, distribution = "pert", min = 4, max = 600', "DCTC.sigma", "out"),
        ('value = 450, distribution = "pert", min = -4, max = 600', "DCTC.min", "at least 0"),
        ("value = 450, sigma = 50, min = 400", "DCTC.min", "not a parameter of a normal"),
        ('value = 450, distribution = "quantiles", p10 = 500, p90 = 600', "DCTC.p10", "< p90"),
        ('value = 450, distribution = "quantiles", p10 = 449, p90 = 4000', "DCTC.p10", "lopsided"),
        ('value = 450, distribution = "quantiles", p10 = "x", p90 = 600', "DCTC.p10", "finite"),
        ('value = 0, sigma = 5, distribution = "lognormal"', "DCTC", "above 0"),
    ],
)
def test_a_bad_distribution_is_refused_naming_key_value_and_rule(entry, where, words):
    with pytest.raises(InputError) as caught:
        parse_scenario(ada_text(DCTC=entry))
    message = str(caught.value)
    assert where in message and words in message, message


@pytest.mark.parametrize(
    ("table", "words"),
    [
        ('"a" = { inputs = ["CAH"], rank = 0.5 }', "two inputs or more"),
        ('"a" = { inputs = ["CAH", "XYZ"], rank = 0.5 }', "not an input"),
        ('"a" = { inputs = ["CAH", "PR"], rank = 1.5 }', "from 0"),
        ('"a" = { inputs = ["CAH", "PR"], rank = 0.5 }\n'
         '"b" = { inputs = ["PR", "CPOP"], rank = 0.1 }', 'already in the group "a"'),
        ('"a" = { inputs = ["CAH", "PR"], rank = 0.5, kind = "x" }', "unknown key"),
    ],
)  # fmt: skip
def test_a_bad_group_is_refused(table, words):
    with pytest.raises(InputError) as caught:
        parse_scenario(ada_text() + "\n[correlation]\n" + table + "\n")
    assert words in str(caught.value)


def test_the_rank_correlation_is_spearmans_with_each_inputs_exact_percentile():
    scenario = parse_scenario(ada_text(**SKEWED) + GROUPS)
    table = trial_table(scenario.job, 10_000, 1)
    found = rank_correlations(table, scenario.sigmas())
    cost = stats.rankdata(table.outputs["TPCOST"], method="min")
    for symbol, r in found.items():
        if scenario.sigmas()[symbol] == 0:
            assert math.isnan(r)
            continue
        # an independent encoding: Pearson of the percentile and TPCOST's RANK
        exact = np.corrcoef(table.percentiles[symbol], cost)[0, 1]
        assert r == pytest.approx(exact, rel=1e-12, abs=1e-15), symbol
        # and within sampling noise of the sample Spearman of the draws themselves
        sample = stats.spearmanr(table.inputs[symbol], table.outputs["TPCOST"]).statistic
        assert abs(r - sample) < 0.01, symbol


def test_an_input_that_moves_with_others_shows_its_real_weight():
    # the crew's day rate is under 1 % of the linear variance, but moving with the other day
    # rates its rank correlation with the cost is of the order of theirs
    alone = parse_scenario(ada_text(**SKEWED))
    grouped = parse_scenario(ada_text(**SKEWED) + GROUPS)
    share = {c.symbol: c.share for c in run_estimate(grouped).budget.contributions}
    assert share["DCTC"] < 1.0

    def correlation(scenario):
        est = run_estimate(scenario, mc_samples=10_000, keep_trials=True)
        return est.rank_correlations()[0]["DCTC"]

    assert correlation(alone) < 0.15 < 0.3 < correlation(grouped)


def test_a_quantile_given_input_may_be_given_its_p50_for_its_value():
    given = parse_scenario(
        ada_text(ROP='distribution = "quantiles", p10 = 1100, p50 = 1500, p90 = 1700')
    )
    same = parse_scenario(
        ada_text(ROP='value = 1500, distribution = "quantiles", p10 = 1100, p90 = 1700')
    )
    assert given.inputs["ROP"] == same.inputs["ROP"]
    with pytest.raises(
        InputError, match=r"ROP\.p50 = 1500: a quantile-given input.s P50 is its value"
    ):
        parse_scenario(
            ada_text(
                ROP='value = 1400, distribution = "quantiles", p10 = 1100, p50 = 1500, p90 = 1700'
            )
        )
