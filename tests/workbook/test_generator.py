"""The HDR generator and the normal's inverse: exact, uniform, independent, accurate."""

from __future__ import annotations

import random
from statistics import NormalDist

import numpy as np
import pytest

from photocost.core.hdr import MAX_SEED, MAX_TRIAL, TrialBlock, hdr_uniform
from photocost.core.normal import inv_cdf


def hdr_by_the_book(t: int, v: int, e: int) -> float:
    """HDR 2.0 as published (SIPmath 3.0), in Python's exact integers: the test's own encoding."""
    first = (t * 2499997 + v * 1800451 + e * 2000371) % 7450589
    first = (999999999999989 % (first * 4658 + 7450581)) * 383 % 99991
    second = (t * 2246527 + v * 2399993 + e * 2100869) % 7450987
    second = (999999999999989 % (second * 7580 + 7560584)) * 17669 % 7440893
    return ((first * 7440893 + second) * 1343 % 4294967296 + 0.5) / 4294967296


def test_hdr_in_doubles_equals_the_exact_integer_formula():
    rng = random.Random(11)
    cases = [(1, 1, 0), (MAX_TRIAL, 37, MAX_SEED), (MAX_TRIAL, 1, 0), (1, 37, MAX_SEED)]
    cases += [
        (rng.randint(1, MAX_TRIAL), rng.randint(1, 37), rng.randint(0, MAX_SEED))
        for _ in range(20_000)
    ]
    for t, v, e in cases:
        assert float(hdr_uniform(t, v, e)) == hdr_by_the_book(t, v, e), (t, v, e)


@pytest.mark.parametrize(("variable", "seed"), [(1, 0), (17, 1), (37, MAX_SEED)])
def test_the_fast_block_gives_the_same_doubles(variable, seed):
    trials = np.arange(MAX_TRIAL - 70_000, MAX_TRIAL + 1)
    fast = TrialBlock(trials).uniforms(variable, seed, np.empty(trials.size))
    assert np.array_equal(fast, hdr_uniform(trials, variable, seed))


def test_uniformity_kolmogorov_smirnov():
    n = 100_000
    u = np.sort(hdr_uniform(np.arange(1, n + 1), 5, 1))
    assert u[0] > 0 and u[-1] < 1
    i = np.arange(1, n + 1)
    d = max(np.max(i / n - u), np.max(u - (i - 1) / n))
    assert d < 1.63 / np.sqrt(n)  # KS critical value at the 1 % level: 0.0052


def test_no_correlation_between_inputs_trials_or_seeds():
    n = 100_000
    trials = np.arange(1, n + 1)
    draws = np.array([hdr_uniform(trials, v, 1) for v in range(1, 38)])
    corr = np.corrcoef(draws)
    off_diagonal = np.abs(corr[~np.eye(37, dtype=bool)])
    # 666 pairs of independent uniforms: |r| stays within 4.5 standard errors (1/√n)
    assert off_diagonal.max() < 4.5 / np.sqrt(n)
    lag = np.corrcoef(draws[0][:-1], draws[0][1:])[0, 1]  # trial t against trial t + 1
    other_seed = np.corrcoef(draws[0], hdr_uniform(trials, 1, 2))[0, 1]
    assert abs(lag) < 4.5 / np.sqrt(n) and abs(other_seed) < 4.5 / np.sqrt(n)


def test_inverse_normal_from_tables_and_against_the_standard_library():
    # tables: z(0.975) = 1.959964, z(0.8) = 0.841621, z(0.001) = -3.090232
    z = inv_cdf(np.array([0.975, 0.8, 0.001, 0.5]))
    assert z == pytest.approx([1.959964, 0.841621, -3.090232, 0.0], abs=1e-6)
    rng = np.random.default_rng(3)
    p = np.concatenate([rng.random(50_000), 10 ** -rng.uniform(2, 300, 5_000)])
    p = np.concatenate([p, 1 - 10 ** -rng.uniform(2, 15, 5_000)])
    reference = np.array([NormalDist().inv_cdf(x) for x in p])
    assert np.max(np.abs(inv_cdf(p) - reference) / np.abs(reference)) < 1e-15


def test_inverse_normal_outside_0_1_is_nan_and_in_place_is_the_same():
    assert np.isnan(inv_cdf(np.array([0.0, 1.0, -0.5, 2.0, np.nan]))).all()
    p = np.linspace(0.001, 0.999, 1001)
    out = p.copy()
    inv_cdf(out, out=out)
    assert np.array_equal(out, inv_cdf(p))
