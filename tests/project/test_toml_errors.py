"""TOML mistakes a surveyor makes, each told in one line with what to write instead."""

from __future__ import annotations

import re

import pytest

from photocost.core.errors import InputError, ScenarioFileError
from photocost.project.scenario import parse_scenario, template_path

from ..conftest import run

ADA = template_path("ada_county_1978.toml").read_text(encoding="utf-8")


def with_value(symbol: str, value: str) -> str:
    """Ada County with one input's value written as ``value`` (as a person might type it)."""
    pattern = re.compile(rf"^{symbol} = \{{ value = [^,]+,", re.M)
    assert pattern.search(ADA), symbol
    return pattern.sub(f"{symbol} = {{ value = {value},", ADA, count=1)


def refusal(text: str) -> str:
    with pytest.raises(ScenarioFileError) as caught:
        parse_scenario(text)
    message = str(caught.value)
    assert "\n" not in message.strip()
    return message


def line_of(text: str, needle: str) -> int:
    return next(n for n, line in enumerate(text.splitlines(), 1) if needle in line)


@pytest.mark.parametrize(
    ("symbol", "typed", "words"),
    [
        ("R", "250 km/h", '250 km/h is a number with a unit: write the number and its unit '
         'apart: value = 250, unit = "km/h"'),
        ("A", "30km2", '30 km2 is a number with a unit: write the number and its unit apart: '
         'value = 30, unit = "km2"'),
        ("PPT", "25 %", "25 % is a number with a unit"),
        # a unit that does not measure the input: the model's own is the one to write
        ("R", "30 mi", "30 mi is a number with a unit: write the number alone, in the "
         "model's unit (km/h for R)"),
        ("R", "30 furlongs", "write the number alone, in the model's unit (km/h for R)"),
    ],
)  # fmt: skip
def test_a_value_with_a_unit(symbol, typed, words):
    text = with_value(symbol, typed)
    message = refusal(text)
    assert words in message
    assert f"line {line_of(text, f'{symbol} = {{ value = {typed}')}:" in message


def test_the_suggested_unit_reads():
    """What the message says to write is a scenario that reads, at the value typed."""
    entry = 'A = { value = 30, sigma = 2, unit = "km2" }'
    text = re.sub(r"^A = \{[^}]*\}", entry, ADA, count=1, flags=re.M)
    assert parse_scenario(text).inputs["A"].value == pytest.approx(30e6)


@pytest.mark.parametrize(
    ("typed", "words"),
    [
        ("{ value = 1000 sigma = 30 }",
         "a comma is missing between value = 1000 and sigma =: separate them, value = 1000, "
         "sigma = …"),
        ('{ value = 1000, sigma = 30 source = "E" }',
         "a comma is missing between sigma = 30 and source ="),
        ('{ value = 1000, unit = "$/h" sigma = 30 }',
         'a comma is missing between unit = "$/h" and sigma ='),
    ],
)  # fmt: skip
def test_a_missing_comma_in_an_input(typed, words):
    text = re.sub(r"^CAH = \{[^}]*\}", f"CAH = {typed}", ADA, count=1, flags=re.M)
    assert f"CAH = {typed}" in text
    message = refusal(text)
    assert words in message and f"line {line_of(text, 'CAH = {')}:" in message


def test_a_value_with_a_unit_outside_the_inputs():
    text = ADA.replace("cost_year = 1978", "cost_year = 1978 AD", 1)
    assert "1978 AD is a number with a unit: write the number alone, e.g. cost_year = 1978" in (
        refusal(text)
    )


def test_a_decimal_comma():
    text = with_value("PFAF", "0,5")
    message = refusal(text)
    assert "0,5 has a decimal comma: write a decimal point, 0.5" in message
    assert f"line {line_of(text, 'PFAF = { value = 0,5')}:" in message


def test_text_without_quotes():
    text = ADA.replace('client = "National Ocean Survey (NOS)"', "client = National Ocean", 1)
    assert 'text must be in double quotes: client = "National Ocean"' in refusal(text)


def test_a_missing_closing_quote():
    text = ADA.replace('client = "National Ocean Survey (NOS)"', 'client = "National Ocean', 1)
    assert 'a text with no closing quote: end it with " on the same line' in refusal(text)


def test_a_byte_order_mark_is_no_mistake():
    assert parse_scenario("\ufeff" + ADA).project.name.startswith("Ada County")


def test_other_mistakes_keep_the_reader_s_own_words():
    message = refusal(ADA + "\n[project\n")
    assert message.count("line") >= 1 and "not valid TOML" in message


@pytest.mark.parametrize(
    ("digits", "words"),
    [
        (5_000, "not a scenario: a number too long to read (more than 4,300 digits)"),
        (400, "NSJ = 'an integer of 400 digits': outside the model's physical limits"),
    ],
)
def test_a_huge_integer_is_a_one_line_refusal(tmp_path, digits, words):

    from ..cli.test_first_project import with_input

    path = tmp_path / "huge.toml"
    path.write_text(with_input("NSJ", "{ value = " + "9" * digits + ", sigma = 5 }"))
    result = run("estimate", str(path))
    assert result.exit_code != 0 and "Traceback" not in result.output
    assert words in result.output and len(result.output) < 400


@pytest.mark.parametrize(
    ("entry", "words"),
    [  # the model's number the rule is about, and the number as the person typed it
        ('R = { value = 35, sigma = -5, unit = "mph" }',
         "R.sigma = -8.04672: must be a finite number ≥ 0 and at most 1e+12 (typed as -5 mph)"),
        ('PPT = { value = 150, sigma = 4, unit = "%" }', "PPT = 1.5: must be between 0 and 1"),
    ],
)  # fmt: skip
def test_a_refused_number_typed_in_a_unit_is_shown_as_typed(entry, words):
    symbol = entry.split(" ", 1)[0]
    text = re.sub(rf"^{symbol} = \{{[^}}]*\}}", entry, ADA, count=1, flags=re.M)
    assert entry in text
    with pytest.raises(InputError) as caught:
        parse_scenario(text)
    message = str(caught.value)
    assert words in message and "(typed as " in message
    assert f"{-5 * 1.609344:g}" == "-8.04672"  # the international mile, by hand
