"""The paper's worked example of its error routine (eqs 30-32, Table 2; spec §5)."""

from __future__ import annotations

import pytest

from photocost.core.uncertainty import error_budget


def f(v):
    return 3 * v["x"] ** 2 + 2 * v["y"] + v["z"]


VALUES = {"x": 10.0, "y": 20.0, "z": 50.0}
SIGMAS = {"x": 2.0, "y": 5.0, "z": 1.0}


def test_value_and_exact_sigma():
    # f = 3·10² + 2·20 + 50 = 390; exact ∂f/∂x = 6x = 60, so σ = √(120² + 10² + 1²) = 120.42:
    # the routine converges to it as delta shrinks
    budget = error_budget(f, VALUES, SIGMAS, 1e-7)
    assert budget.value == 390
    assert budget.partials["x"] == pytest.approx(60.0, abs=1e-4)
    assert budget.sigma == pytest.approx(120.42, abs=5e-3)


@pytest.mark.parametrize(
    ("delta", "partial_x", "sigma"),
    [(0.1, 63.0, 126.40), (0.001, 60.03, 120.48), (0.00001, 60.0003, 120.42)],
)
def test_table_2(delta, partial_x, sigma):
    budget = error_budget(f, VALUES, SIGMAS, delta)
    assert budget.value == 390
    # to the digits the paper prints
    assert budget.partials["x"] == pytest.approx(partial_x, abs=5e-5)
    assert budget.partials["y"] == pytest.approx(2.0, abs=1e-6)
    assert budget.partials["z"] == pytest.approx(1.0, abs=1e-6)
    assert round(budget.sigma, 2) == sigma


def test_shares_are_the_terms_over_the_sum():
    budget = error_budget(f, VALUES, SIGMAS, 0.00001)
    # by hand with exact partials: 120² : 10² : 1² of 14501
    assert budget.shares["x"] == pytest.approx(100 * 14400 / 14501, rel=1e-4)
    assert budget.shares["y"] == pytest.approx(100 * 100 / 14501, rel=1e-4)
    assert sum(budget.shares.values()) == pytest.approx(100)
    assert [c.symbol for c in budget.ranked()] == ["x", "y", "z"]


def test_zero_input_gets_an_absolute_step():
    # g = 5·w + w² at w = 0: the relative step vanishes; an absolute step δ gives 5 + δ
    budget = error_budget(lambda v: 5 * v["w"] + v["w"] ** 2, {"w": 0.0}, {"w": 1.0}, 1e-5)
    assert budget.partials["w"] == pytest.approx(5.00001, rel=1e-9)
    assert budget.sigma == pytest.approx(5.00001, rel=1e-9)


def test_no_uncertainty_means_zero_shares_not_nan():
    budget = error_budget(f, VALUES, dict.fromkeys(VALUES, 0.0))
    assert budget.sigma == 0
    assert set(budget.shares.values()) == {0.0}


def test_delta_must_be_positive():
    with pytest.raises(ValueError, match="delta"):
        error_budget(f, VALUES, SIGMAS, 0.0)
