"""Scenario files are read strictly: every mistake a clear problem, never a traceback."""

from __future__ import annotations

import math
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from photocost.core.errors import InputError, ScenarioFileError
from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario, template_path

ADA = template_path("ada_county_1978.toml").read_text(encoding="utf-8")


def problems_of(text: str) -> str:
    with pytest.raises(InputError) as caught:
        parse_scenario(text)
    return str(caught.value)


def with_input(symbol: str, value: str) -> str:
    """Ada County with one input's value replaced (as TOML source text)."""
    pattern = re.compile(rf"^{symbol} = \{{ value = [^,]+,", re.M)
    assert pattern.search(ADA), symbol
    return pattern.sub(f"{symbol} = {{ value = {value},", ADA, count=1)


@pytest.mark.parametrize(
    ("text", "words"),
    [
        (ADA + "\n[bids]\noverhead = 0.3\n", "unknown table: use project, firm, bid, block, inputs, correlation, calibration, control (did you mean bid?)"),  # noqa: E501
        (ADA.replace("client =", "clinet =", 1), "project.clinet"),
        (ADA.replace("\n[bid]\n", "\n[bid]\ncontingency = \"P99.99\"\n"), "bid.contingency = 'P99.99'"),  # noqa: E501
        (with_input("A", "1" + "0" * 400), "A = 'an integer of 401 digits': outside"),
        (with_input("AE", "5e-324"), "outside the model's physical limits"),
        (with_input("CAH", "1e308"), "outside the model's physical limits"),
        (ADA.replace('name = "', 'name = "\\u001b[31m', 1), "control character U+001B"),
        (ADA.replace('\n[bid]\n', '\n[bid]\ncurrency = "\\ufffe"\n'), "bid.currency = '\\ufffe': holds the control character U+FFFE"),  # noqa: E501
        (ADA.replace('estimator = "A. Estimator"', 'estimator = "A\\tB"'), "bid.estimator = 'A\\tB': holds the control character U+0009"),  # noqa: E501
    ],
    ids=["bids", "clinet", "P99.99", "400 digits", "denormal", "1e308", "escape", "U+FFFE", "tab"],
)  # fmt: skip
def test_mistakes_are_named(text, words):
    assert words in problems_of(text)


def test_a_typo_in_project_keys_says_which_was_meant():
    assert "did you mean client?" in problems_of(ADA.replace("client =", "clinet =", 1))


def test_a_byte_order_mark_is_accepted():
    assert parse_scenario("\ufeff" + ADA).project.name == parse_scenario(ADA).project.name


def test_deep_nesting_is_refused_not_a_recursion_error():
    text = "x = " + "[" * 3000 + "]" * 3000 + "\n"
    with pytest.raises(ScenarioFileError, match=r"not valid TOML|nested too deeply"):
        parse_scenario(text)


def test_a_huge_sigma_is_refused():
    text = re.sub(
        r"^(CAH = \{ value = [^,]+, sigma = )[^,}]+", r"\g<1>1e300", ADA, count=1, flags=re.M
    )
    assert "CAH.sigma = 1e+300" in problems_of(text)


def toml_literal(value) -> str:
    """``value`` written as TOML: a bool, a number (inf and nan included) or a string."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return {"inf": "inf", "-inf": "-inf", "nan": "nan"}.get(repr(value), repr(value))


VALUES = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**500), max_value=10**500),
    st.text(max_size=5),
    st.booleans(),
)


@settings(
    max_examples=300, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
@given(
    symbol=st.sampled_from(["A", "AE", "SD", "NSJ", "RA", "R", "PPT", "TSM", "ROP", "DGT"]),
    value=VALUES,
)
def test_any_value_is_a_problem_or_a_finite_estimate(symbol, value):
    literal = toml_literal(value)
    try:
        scenario = parse_scenario(with_input(symbol, literal))
    except (InputError, ScenarioFileError):
        return
    est = run_estimate(scenario)
    assert math.isfinite(est.total) and math.isfinite(est.sigma)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(st.text(max_size=300))
def test_any_text_is_a_scenario_or_a_refusal(text):
    try:
        scenario = parse_scenario(text)
    except (InputError, ScenarioFileError) as error:
        assert error.message  # a refusal that says why, never another exception
    else:
        assert len(scenario.inputs) == 37


def test_an_input_typed_as_a_percentage_is_told_how_to_write_it():
    text = template_path("ada_county_1978.toml").read_text()
    text = re.sub(r"^PPT = .*$", 'PPT = { value = "25 %", sigma = 0 }', text, count=1, flags=re.M)
    with pytest.raises(InputError) as refused:
        parse_scenario(text)
    assert '25 % → 0.25, or { value = 25, unit = "%" }' in refused.value.message


def _typed(symbol: str, entry: str) -> str:
    """Ada County with one input's whole inline table replaced (as TOML source text)."""
    pattern = re.compile(rf"^{symbol} = \{{[^}}]*\}}", re.M)
    assert pattern.search(ADA), symbol
    return pattern.sub(f"{symbol} = {{ {entry} }}", ADA, count=1)


@pytest.mark.parametrize(
    ("symbol", "unit", "measures"),
    [
        ("CPKM", "km", "vehicle cost per kilometre (in $/km)"),  # "cost per km": not 1/km
        ("CPKM", "mi", "vehicle cost per kilometre (in $/km)"),
        ("TMPG", "acres", "vehicle miles per gallon (in mi/gal)"),  # an area is no consumption
    ],
)
def test_a_unit_whose_inverse_fits_is_refused_not_inverted(symbol, unit, measures):
    text = _typed(symbol, f'value = 0.67, sigma = 0.05, unit = "{unit}"')
    words = problems_of(text)
    assert symbol in words and f"'{unit}' does not measure {measures}" in words


@pytest.mark.parametrize(
    ("unit", "value", "mpg"),
    [  # a fuel consumption, the one inverse a person types: by hand, 1 US gal = 3.785411784 L
        ("L/100 km", 29.4, 100 / 29.4 * 3.785411784 / 1.609344),
        ("gal/mi", 0.125, 8.0),
    ],
)
def test_a_fuel_consumption_is_inverted_into_the_models_fuel_economy(unit, value, mpg):
    scenario = parse_scenario(_typed("TMPG", f'value = {value}, sigma = 0, unit = "{unit}"'))
    assert math.isclose(scenario.inputs["TMPG"].value, mpg, rel_tol=1e-9)
