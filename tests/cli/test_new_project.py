"""photocost new: a template that teaches every input, and an interview that fills the main ones."""

from __future__ import annotations

import re
from datetime import date

import pytest
import tomllib

from photocost.core.catalogue import INPUTS
from photocost.core.errors import InputError
from photocost.project.new_scenario import blank_template, still_to_fill, typed
from photocost.project.scenario import load_scenario, parse_scenario, template_path

from ..conftest import run

ADA = tomllib.loads(template_path("ada_county_1978.toml").read_text())["inputs"]
BROWN = tomllib.loads(template_path("brown_1976.toml").read_text())["inputs"]

#: the interview's answers, one per line, as a surveyor types them
ANSWERS = [
    "Boise bypass",  # project
    "ITD District 3",  # client
    "2026",  # the cost year
    "€",  # the currency
    "30 km2",  # A
    "1:50,000",  # accuracy 1:N
    "60",  # new points
    "10",  # existing points
    "",  # spacing: the default √(A/60)
    "30 mi",  # office to project
    "20 km",  # airfield to project
    "1000",  # aircraft per hour
    "450",  # crew per day
    "180",  # office person-day
]


def comment_above(text: str, symbol: str) -> str:
    """The comment lines right above an input's line in the template."""
    lines = text.splitlines()
    at = next(i for i, line in enumerate(lines) if line.startswith(f"{symbol} = "))
    block = []
    for line in reversed(lines[:at]):
        if not line.startswith("#"):
            break
        block.append(line)
    return "\n".join(reversed(block))


@pytest.mark.parametrize("spec", INPUTS, ids=lambda s: s.symbol)
def test_the_template_teaches_every_input(spec):
    words = comment_above(blank_template(), spec.symbol)
    assert spec.meaning in words and f"in {spec.unit}" in words
    # the paper's two calibration projects, each by name with its value
    assert "Ada County 1978" in words and "Brown 1976" in words
    for value in (ADA[spec.symbol]["value"], BROWN[spec.symbol]["value"]):
        shown = f"{value:,.0f}" if abs(value) >= 1e5 else f"{value:,.6g}"
        assert shown in words, (spec.symbol, shown)


def test_the_template_is_refused_only_for_what_is_left_to_fill():
    text = blank_template()
    with pytest.raises(InputError) as caught:
        parse_scenario(text)
    missing = still_to_fill(text)
    assert [p.input for p in caught.value.problems] == missing
    # the suggested values are the paper's generic ones, filled in
    assert {"NPM", "PFAF", "TLM", "ROP", "RPP"}.isdisjoint(missing)
    filled = text
    for symbol in missing:  # with every nan given, the template is a valid scenario
        filled = re.sub(
            rf"^{symbol} = \{{ value = nan, sigma = 0 \}}$",
            f"{symbol} = {{ value = {ADA[symbol]['value']}, sigma = {ADA[symbol]['sigma']} }}",
            filled,
            flags=re.M,
        )
    assert parse_scenario(filled).inputs["A"].value == ADA["A"]["value"]


def test_new_writes_the_template_and_never_overwrites(tmp_path):
    path = tmp_path / "my_project.toml"
    result = run("new", path)
    assert result.exit_code == 0 and "inputs still to fill" in result.output
    assert path.read_text() == blank_template()
    path.write_text("my own edits")
    again = run("new", path)
    assert again.exit_code == 2 and "--force" in again.output
    assert path.read_text() == "my own edits"


def test_the_interview_fills_the_main_inputs_in_the_units_typed(tmp_path):
    path = tmp_path / "bypass.toml"
    result = run("new", path, "--interview", input="\n".join(ANSWERS) + "\n")
    assert result.exit_code == 0, result.output
    text = path.read_text()
    data = tomllib.loads(text)
    assert data["project"]["name"] == "Boise bypass"
    assert data["project"]["client"] == "ITD District 3"
    assert data["project"]["cost_year"] == 2026 and data["bid"]["currency"] == "€"
    a = data["inputs"]["A"]
    assert (a["value"], a["sigma"], a["unit"]) == (30.0, 3.0, "km2")  # sigma: 10 %
    assert (
        data["inputs"]["AE"]["value"] == pytest.approx(1 / 50000)
        and data["inputs"]["AE"]["sigma"] == 0
    )
    assert data["inputs"]["SD"]["value"] == round((30e6 / 60) ** 0.5)  # the default spacing
    assert data["inputs"]["DGT"]["unit"] == "mi"
    asked = {"A", "AE", "NSJ", "NSI", "SD", "DGT", "DAC", "CAH", "DCTC", "CPOP"}
    assert asked.isdisjoint(still_to_fill(text))
    assert f"{len(still_to_fill(text))} inputs still to fill" in result.output
    # filled in, it loads: 30 km² in m², 30 mi in km
    for symbol in still_to_fill(text):
        text = text.replace(
            f"{symbol} = {{ value = nan, sigma = 0 }}",
            f"{symbol} = {{ value = {ADA[symbol]['value']}, sigma = 0 }}",
        )
    path.write_text(text)
    scenario = load_scenario(path)
    assert scenario.inputs["A"].value == 30e6
    assert scenario.inputs["DGT"].value == pytest.approx(30 * 1.609344)


def test_enter_at_the_cost_year_takes_this_year(tmp_path):
    # issue 40: Enter at "cost year [2026]" was a traceback (the default an int, not a text)
    answers = [*ANSWERS[:2], "", "", *ANSWERS[4:]]
    path = tmp_path / "x.toml"
    result = run("new", path, "--interview", input="\n".join(answers) + "\n")
    assert result.exit_code == 0, result.output
    project = tomllib.loads(path.read_text(encoding="utf-8"))["project"]
    assert project["cost_year"] == date.today().year


def test_a_bad_answer_is_asked_again_with_the_reason(tmp_path):
    answers = [*ANSWERS[:4], "30 kg", "0,5", "30 km2", *ANSWERS[5:]]
    result = run("new", tmp_path / "x.toml", "--interview", input="\n".join(answers) + "\n")
    assert result.exit_code == 0, result.output
    assert "'kg' does not measure project area" in result.output
    assert "'0,5' is not a number: write the decimal point (0.5)" in result.output


@pytest.mark.parametrize(
    ("text", "value", "unit"),
    [
        ("30 km2", 30.0, "km2"),
        ("50000", 50000.0, None),
        ("12,000 ha", 12000.0, "ha"),
        ("1.5 $/L", 1.5, "$/L"),
    ],
)
def test_typed_reads_a_number_and_its_unit(text, value, unit):
    assert typed(text) == (value, unit)


def test_the_interview_keeps_the_scenarios_rules(tmp_path):
    # the answers the issue found accepted: -3 existing points, a spacing of 0.5 m; a year
    # that is no year; each is asked again with the scenario's own rule
    answers = [*ANSWERS[:2], "19x", *ANSWERS[2:7], "-3", *ANSWERS[7:8], "0.5 m", *ANSWERS[8:]]
    result = run("new", tmp_path / "x.toml", "--interview", input="\n".join(answers) + "\n")
    assert result.exit_code == 0, result.output
    assert "must be a whole year such as 1978" in result.output
    assert "must be ≥ 0 (existing usable geodetic control points, points)" in result.output
    assert (
        "SD = 0.5 m is under 10 m: did you mean km? Type it again with its unit (e.g. 700 m, "
        "0.7 km)." in result.output
    )
    data = tomllib.loads((tmp_path / "x.toml").read_text())
    assert data["inputs"]["NSI"]["value"] == 10 and data["project"]["cost_year"] == 2026


def with_input(symbol: str, entry: str) -> str:
    """Ada County's scenario with one input's table replaced."""
    text = template_path("ada_county_1978.toml").read_text()
    return re.sub(rf"^{symbol} = .*$", f"{symbol} = {entry}", text, count=1, flags=re.M)


@pytest.mark.parametrize(
    ("symbol", "text", "refused"),
    [("NSI", "-3", True), ("NSI", "0", False), ("SD", "0.5 m", True), ("SD", "0.5 km", False),
     ("A", "0", True), ("AE", "1:50,000", False), ("AE", "1 : 50000", False),
     ("AE", "50000", False), ("AE", "1:0.5", True), ("CAH", "-1", True)],
)  # fmt: skip
def test_an_answer_is_refused_when_the_scenario_or_its_warnings_would(symbol, text, refused):
    from photocost.project.estimate import run_estimate
    from photocost.project.new_scenario import QUESTIONS, answer

    question = next(q for q in QUESTIONS if q.symbol == symbol)
    try:
        given = answer(question, text)
    except ValueError:
        given = None
    assert (given is None) == refused
    if given is not None:  # the scenario takes it, and warns of no unit mistake for it
        entry = f"{{ value = {given.value!r}, sigma = 0" + (
            f', unit = "{given.unit}" }}' if given.unit else " }"
        )
        scenario = parse_scenario(with_input(symbol, entry))
        codes = {w.code for w in run_estimate(scenario).warnings}
        assert "units" not in codes


def test_each_prompt_shows_the_unit_a_bare_number_is_read_in():
    from photocost.core.catalogue import input_spec
    from photocost.project.new_scenario import QUESTIONS

    for question in QUESTIONS:
        unit = "1:N" if question.symbol == "AE" else input_spec(question.symbol).unit
        assert question.prompt.endswith(unit), question.prompt


def test_the_rate_defaults_are_in_the_cost_year_s_money_and_say_so(tmp_path):
    # issue 40: the interview offered 1978 rates (aircraft hour 1,000) for a 2026 job, unmarked
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import cpi

        factor = cpi.get(2024) / cpi.get(1978)  # the CPI-U annual averages the package ships
    answers = [*ANSWERS[:2], "2024", *ANSWERS[3:-3], "", "", ""]
    path = tmp_path / "x.toml"
    result = run("new", path, "--interview", input="\n".join(answers) + "\n")
    assert result.exit_code == 0, result.output
    assert result.output.count("the paper's 1978 rate in 2024 money by the CPI-U") == 3
    inputs = tomllib.loads(path.read_text(encoding="utf-8"))["inputs"]
    for symbol, paper in (("CAH", 1000), ("DCTC", 450), ("CPOP", 180)):
        assert inputs[symbol]["value"] == round(paper * factor), symbol
