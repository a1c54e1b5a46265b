"""The numerical error routine checked two ways: against automatic first-order propagation
(the ``uncertainties`` package differentiates the model exactly) and against hand algebra."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from uncertainties import ufloat

from photocost.core.model import evaluate
from photocost.core.uncertainty import model_error_budget

from ..conftest import random_inputs


def linear_propagation(values, sigmas, output="TPCOST"):
    """σ and partials of ``output`` by automatic differentiation (no finite differences)."""
    variables = {s: ufloat(v, sigmas[s], tag=s) for s, v in values.items() if sigmas[s] > 0}
    x = {s: variables.get(s, v) for s, v in values.items()}
    result = evaluate(x)[output]
    partials = {s: result.derivatives.get(var, 0.0) for s, var in variables.items()}
    return result.std_dev, partials


@pytest.mark.parametrize("name", ["ada", "brown"])
def test_sigma_agrees_with_automatic_derivatives(request, name):
    scenario = request.getfixturevalue(name)
    budget = model_error_budget(scenario.values(), scenario.sigmas())
    sigma, partials = linear_propagation(scenario.values(), scenario.sigmas())
    assert budget.sigma == pytest.approx(sigma, rel=1e-4)
    # every partial that matters agrees too (relative to the largest term, so that partials of
    # exactly zero in one and 1e-12 in the other do not fail the comparison)
    scale = max(abs(p * scenario.sigmas()[s]) for s, p in partials.items())
    for symbol, partial in partials.items():
        ours = budget.partials[symbol] * scenario.sigmas()[symbol]
        assert ours == pytest.approx(partial * scenario.sigmas()[symbol], abs=1e-4 * scale), symbol


@pytest.mark.parametrize("output", ["PMRAC", "TPTTC", "CFT", "PMTC"])
def test_intermediates_agree_with_automatic_derivatives(brown, output):
    budget = model_error_budget(brown.values(), brown.sigmas(), output)
    sigma, _ = linear_propagation(brown.values(), brown.sigmas(), output)
    assert budget.sigma == pytest.approx(sigma, rel=1e-4)


def test_random_inputs_agree_with_automatic_derivatives(ada):
    rng = np.random.default_rng(2024)
    for _ in range(25):
        x = random_inputs(rng, ada.values())
        s = {k: abs(v) * rng.uniform(0.01, 0.2) for k, v in x.items()}
        budget = model_error_budget(x, s)
        sigma, _ = linear_propagation(x, s)
        assert budget.sigma == pytest.approx(sigma, rel=1e-4)


def test_ada_shares_by_hand(ada):
    # TPCOST is linear in CPOP through PMRAC alone: ∂TPCOST/∂CPOP = PMRAC/CPOP, and CPOP's share
    # is (PMRAC/180 · 20)² / σ²
    x, s = ada.values(), ada.sigmas()
    budget = model_error_budget(x, s)
    pmrac = evaluate(x)["PMRAC"]
    assert budget.shares["CPOP"] == pytest.approx(
        100 * (pmrac / 180 * 20) ** 2 / budget.sigma**2, rel=1e-6
    )
    assert budget.shares["TLM"] == pytest.approx(0, abs=1e-9)  # the paper's table: TLM 0.00 %
    assert sum(budget.shares.values()) == pytest.approx(100, rel=1e-12)
    ranked = budget.ranked()
    assert all(a.share >= b.share for a, b in itertools.pairwise(ranked))


def test_ranks_are_stable_under_last_bit_differences():
    # the false alarm: two shares equal but for the last bit were ranked one way by Python and
    # the other by LibreOffice; within the tolerance they are a tie, in input order
    from photocost.core.uncertainty import RANK_TOLERANCE, tolerant_ranks

    assert tolerant_ranks([1.0, 1.0 + 1e-13, 0.5], RANK_TOLERANCE) == [1, 2, 3]
    assert tolerant_ranks([1.0 + 1e-13, 1.0, 0.5], RANK_TOLERANCE) == [1, 2, 3]
    assert tolerant_ranks([1.0, 2.0, 0.0, 0.0], RANK_TOLERANCE) == [2, 1, 3, 4]
    assert tolerant_ranks([1.0, 1.0 + 1e-6], RANK_TOLERANCE) == [2, 1]  # beyond it: by size
