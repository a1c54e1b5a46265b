"""Properties that hold for every input, checked on inputs hypothesis draws.

A scenario value is either accepted or refused with an InputError that names the input and the
rule, never anything else; for accepted inputs the error routine's shares are a partition of
100 % and its sigma is the root of the squared terms.
"""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from photocost.core.catalogue import INPUT_SYMBOLS, input_spec
from photocost.core.errors import InputError
from photocost.core.uncertainty import model_error_budget
from photocost.project.scenario import default_scenario, scenario_from_mapping

BASE = default_scenario()
ANY_VALUE = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**30), max_value=10**30),
    st.text(max_size=8),
    st.booleans(),
    st.none(),
)


def mapping_with(symbol: str, value: object, sigma: object = 0.0) -> dict:
    inputs = {s: {"value": v.value, "sigma": v.sigma} for s, v in BASE.inputs.items()}
    inputs[symbol] = {"value": value, "sigma": sigma}
    return {"project": {"name": "property"}, "inputs": inputs}


@settings(max_examples=150, deadline=None)
@given(symbol=st.sampled_from(INPUT_SYMBOLS), value=ANY_VALUE, sigma=ANY_VALUE)
def test_a_value_is_accepted_or_refused_by_name(symbol, value, sigma):
    try:
        scenario = scenario_from_mapping(mapping_with(symbol, value, sigma))
    except InputError as error:
        assert error.problems, "an InputError names at least one problem"
        assert all(p.input.startswith(symbol) for p in error.problems), error.message
        assert symbol in error.message
        return
    accepted = scenario.inputs[symbol]
    assert input_spec(symbol).admits(accepted.value), (symbol, accepted.value)
    assert math.isfinite(accepted.sigma) and accepted.sigma >= 0


def scaled_inputs():
    """Valid input vectors: every non-zero Ada County input scaled by a factor in [0.5, 1.5]."""
    factors = st.lists(
        st.floats(min_value=0.5, max_value=1.5), min_size=len(INPUT_SYMBOLS), max_size=37
    )
    return factors.map(
        lambda fs: {
            s: min(v * f, input_spec(s).upper or math.inf)
            for (s, v), f in zip(BASE.values().items(), fs, strict=True)
        }
    )


@settings(max_examples=60, deadline=None)
@given(values=scaled_inputs())
def test_shares_partition_the_variance(values):
    budget = model_error_budget(values, BASE.sigmas())
    assert sum(budget.shares.values()) == pytest.approx(100.0, rel=1e-9)
    terms = [(budget.partials[s] * BASE.sigmas()[s]) ** 2 for s in INPUT_SYMBOLS]
    assert budget.sigma == pytest.approx(math.sqrt(sum(terms)), rel=1e-12)
    assert all(share >= 0 for share in budget.shares.values())
