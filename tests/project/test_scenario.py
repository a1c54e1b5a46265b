"""Scenario files: the shipped templates load, bad ones are refused with every problem named."""

from __future__ import annotations

import re

import pytest

from photocost.core.catalogue import INPUT_SYMBOLS, INPUTS
from photocost.core.errors import InputError, ScenarioFileError
from photocost.project.scenario import (
    default_scenario,
    load_scenario,
    parse_scenario,
    template_path,
)


def scenario_text(overrides: dict[str, str] | None = None, drop=(), extra: str = "") -> str:
    """The Ada County file with some input lines replaced, dropped or added."""
    lines = template_path("ada_county_1978.toml").read_text().splitlines()
    out = []
    for line in lines:
        symbol = line.split("=", 1)[0].strip()
        if symbol in drop:
            continue
        if overrides and symbol in overrides:
            line = f"{symbol} = {overrides[symbol]}"
        out.append(line)
    return "\n".join(out) + "\n" + extra


def refused(text: str) -> InputError:
    with pytest.raises(InputError) as caught:
        parse_scenario(text, "test.toml")
    return caught.value


def test_default_is_ada_county():
    scenario = default_scenario()
    assert scenario.project.name == "Ada County, Idaho (NOS, 1978)"
    assert scenario.project.cost_year == 1978
    assert scenario.inputs["AE"].value == 0.000031
    assert scenario.inputs["AE"].sigma == 0.000005
    assert scenario.inputs["AE"].source == "R"
    assert tuple(scenario.values()) == INPUT_SYMBOLS


def test_brown_loads():
    brown = load_scenario(template_path("brown_1976.toml"))
    assert brown.inputs["NSJ"].value == 2600 and brown.inputs["NSJ"].sigma == 100


def test_the_blank_template_names_every_input_to_fill_in():
    text = template_path("blank.toml").read_text()
    error = refused(text)
    # every input the template leaves as nan (the rest carry the paper's generic values)
    nan = [s for s in INPUT_SYMBOLS if re.search(rf"^{s} = {{ value = nan", text, re.M)]
    assert len(nan) > 20 and [p.input for p in error.problems] == nan
    assert all("to be filled in" in p.rule for p in error.problems)


def test_every_problem_at_once():
    text = scenario_text(
        {
            "CCP": "{ value = -20, sigma = 5 }",  # negative cost
            "NSJ": "{ value = -3, sigma = 5 }",  # negative count
            "PPT": "{ value = 1.25, sigma = 0.04 }",  # fraction outside 0-1
            "RA": "{ value = 0, sigma = 25 }",  # zero speed
            "ROP": "{ value = 0, sigma = 200 }",  # zero pointing rate
            "CAH": '{ value = "lots", sigma = 30 }',  # not a number
            "DGT": "{ value = 50, sigma = -1 }",  # negative sigma
        },
        drop=("PFAF",),
        extra="XYZ = { value = 1, sigma = 0 }\nTSMM = { value = 1, sigma = 0 }\n",
    )
    error = refused(text)
    by_input = {p.input: p for p in error.problems}
    assert set(by_input) == {
        "CCP",
        "NSJ",
        "PPT",
        "RA",
        "ROP",
        "CAH",
        "DGT.sigma",
        "PFAF",
        "XYZ",
        "TSMM",
    }
    assert by_input["CCP"].value == -20 and "≥ 0" in by_input["CCP"].rule
    assert by_input["PPT"].value == 1.25 and "between 0 and 1" in by_input["PPT"].rule
    assert by_input["RA"].value == 0 and "> 0" in by_input["RA"].rule
    assert "> 0" in by_input["ROP"].rule
    assert by_input["CAH"].value == "lots" and "not a number" in by_input["CAH"].rule
    assert "missing" in by_input["PFAF"].rule
    assert "not an input" in by_input["XYZ"].rule
    assert "did you mean TSM?" in by_input["TSMM"].rule
    # the message names input, value and rule, one line per problem
    message = str(error)
    assert "10 problems" in message and "test.toml" in message
    assert "  - CCP = -20: must be ≥ 0" in message
    assert "  - RA = 0: must be > 0" in message


@pytest.mark.parametrize(
    ("entry", "words"),
    [
        ("0.000031", "must be a table"),
        ("{ value = 0.000031 }", "AE.sigma"),
        ("{ value = true, sigma = 0 }", "not a number"),
        ("{ value = inf, sigma = 0 }", "AE = inf: outside the model's physical limits"),
        ('{ value = 0.000031, sigma = 0, source = "X" }', '"R" (reference) or "E"'),
        ("{ value = 0.000031, sigma = 0, sigm = 1 }", "unknown key"),
    ],
)
def test_malformed_entries(entry, words):
    error = refused(scenario_text({"AE": entry}))
    assert len(error.problems) == 1
    assert words in str(error)


def test_not_toml_is_a_file_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[inputs\nA = 1\n")
    with pytest.raises(ScenarioFileError, match="not valid TOML"):
        load_scenario(bad)
    with pytest.raises(ScenarioFileError, match="No such file"):
        load_scenario(tmp_path / "absent.toml")


def test_no_inputs_table():
    error = refused('[project]\nname = "x"\n')
    assert error.problems[0].input == "[inputs]"


def test_unknown_project_keys_are_refused_not_dropped():
    # a key the model does not read was silently kept (and a typo silently lost a setting)
    assert parse_scenario(scenario_text(extra=""), "x").project.extra == {}
    text = scenario_text().replace("[project]\n", '[project]\nestimator = "J. Doe"\n')
    error = refused(text)
    assert "project.estimator = 'J. Doe': unknown key: use name, client, cost_year, notes" in str(
        error
    )


def test_errors_are_value_errors_too():
    error = refused(scenario_text(drop=("A",)))
    assert isinstance(error, ValueError)


def test_catalogue_rules_read_right():
    rules = {spec.symbol: spec.rule for spec in INPUTS}
    assert rules["PPT"] == "must be between 0 and 1"
    assert rules["RA"] == "must be > 0"
    assert rules["CCP"] == "must be ≥ 0"
    assert rules["AE"] == "must be > 0 and ≤ 1"
