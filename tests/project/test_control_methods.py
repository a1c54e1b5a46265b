"""A scenario's ``[control]`` and ``compare --methods`` (issue 46, items 2 and 3).

Expected numbers: the same plan priced by the core on the inputs it states (tests/core/
test_control_by_gps.py ties the core to the paper and to hand calculation); HR-342's
percentages worked by hand on the base's own costs; a conventional ``[control]`` the paper's
plan to the last bit. Refusals name the input, its value and the rule.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from photocost.core.control import AIRBORNE, CONVENTIONAL, GPS_CONTROL
from photocost.core.errors import InputError
from photocost.core.model import evaluate
from photocost.project.compare import by_method, compare
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_control, parse_scenario, template_path

from ..conftest import ROOT, run

ADA = template_path("ada_county_2024.toml").read_text(encoding="utf-8")
GPS_FILE = ROOT / "templates" / "gps_control_2024.toml"
#: the template's [control] table, as a scenario's
TABLE = GPS_FILE.read_text(encoding="utf-8")


def _plan(method: str = AIRBORNE, extra: str = "") -> str:
    return ADA + "\n" + TABLE.replace('method = "airborne GPS"', f'method = "{method}"') + extra


def _problems(text: str) -> str:
    with pytest.raises(InputError) as caught:
        parse_scenario(text)
    return str(caught.value)


def test_a_scenario_s_control_table_states_its_method_s_inputs():
    air = parse_scenario(_plan())
    assert air.control.method == AIRBORNE
    assert list(air.extensions) == ["NGPS", "GSPD", "CGSD", "CGR", "GPRO", "FHPD", "ATC"]
    assert (air.job.values["NGPS"], air.job.values["ATC"], air.job.sigmas["ATC"]) == (0, 0.25, 0.1)
    assert air.job.values["CGR"] == 200 and air.job.sigmas["CGR"] == 50
    ground = parse_scenario(_plan(GPS_CONTROL))
    assert list(ground.extensions) == ["NGPS", "GSPD", "CGSD", "CGR", "GPRO"]
    assert ground.job.values["NGPS"] == 6  # HR-342 §7, for a block
    typed = parse_scenario(_plan(GPS_CONTROL, "NGPS = { value = 8, sigma = 1 }\n"))
    assert (typed.job.values["NGPS"], typed.job.sigmas["NGPS"]) == (8, 1)


def test_a_conventional_control_table_is_the_paper_s_plan_to_the_last_bit():
    paper, kept = parse_scenario(ADA), parse_scenario(_plan(CONVENTIONAL))
    assert kept.extensions == {} and kept.job.values == paper.job.values
    a, b = run_estimate(paper, mc_samples=500), run_estimate(kept, mc_samples=500)
    assert a.outputs.keys() == b.outputs.keys()
    for k in a.outputs:  # to the last bit (N, undefined without monumentation, NaN in both)
        assert np.array_equal(a.outputs[k], b.outputs[k], equal_nan=True), k
    assert a.sigma == b.sigma and a.monte_carlo.sd == b.monte_carlo.sd


@pytest.mark.parametrize(
    ("text", "words"),
    [
        (
            ADA + '\n[control]\nmethod = "airbourne GPS"\n',
            "unknown method: use conventional, GPS ground control, airborne GPS "
            "(did you mean airborne GPS?)",
        ),
        (_plan(extra="CGRR = { value = 1, sigma = 0 }\n"), "control.CGRR = '{...}': unknown key"),
        (_plan().replace("CGR = { value = 200,", "CGR = { value = -5,"), "CGR = -5"),
        (_plan(extra="ATC = { value = 1.5, sigma = 0 }\n"), "ATC = 1.5"),
    ],
    ids=["method", "key", "negative", "fraction"],
)
def test_mistakes_in_the_control_table_are_named(text, words):
    assert words in _problems(text)


def test_a_method_s_missing_inputs_are_each_named_with_their_unit():
    found = _problems(ADA + '\n[control]\nmethod = "airborne GPS"\n')
    for symbol, unit in (("GSPD", "points/day"), ("CGSD", "$/day"), ("CGR", "$/day"),
                         ("GPRO", "office days/day"), ("FHPD", "h/day")):  # fmt: skip
        assert f"control.{symbol} = (missing): missing: airborne GPS needs" in found
        assert f"in {unit}" in found
    assert "NGPS" not in found and "ATC" not in found  # the report's defaults


def test_a_gps_input_in_inputs_or_a_group_is_sent_to_control():
    text = ADA.replace("[inputs]\n", "[inputs]\nCGR = { value = 1, sigma = 0 }\n")
    assert "CGR = '{...}': not one of the paper's 37: give it in [control]" in _problems(text)
    group = _plan(extra='\n[correlation]\n"rates" = { inputs = ["CGR", "CPOP"], rank = 0.5 }\n')
    assert "is drawn alone" in _problems(group)


def test_the_plan_prices_what_the_core_prices_on_its_inputs():
    est = run_estimate(parse_scenario(_plan()))
    assert est.total == float(evaluate(est.scenario.job.values)["TPCOST"])
    tasks = est.task_costs()  # the GPS work in the paper's tasks (docs/model.md)
    assert sum(sum(parts.values()) for parts in tasks.values()) == pytest.approx(est.total)


def test_compare_methods_prices_the_three_on_the_same_trials_beside_hr342(tmp_path):
    plans = by_method(parse_scenario(_plan()))
    assert [name for name, _ in plans] == [CONVENTIONAL, GPS_CONTROL, AIRBORNE]
    result = compare([s for _, s in plans], [n for n, _ in plans], 2_000)
    paper = run_estimate(parse_scenario(ADA), mc_samples=2_000)
    assert result.plans[0].tpcost == paper.total and result.plans[0].sigma == paper.sigma
    # HR-342's percentages by hand on the base's own costs: ground control (targeting,
    # planning, monumentation) less 25 %; airborne a further 25 %, triangulation less 25 %
    y = paper.outputs
    control = sum(y[s] for s in ("TPTTC", "TPTLC", "TPTEC", "PPLC", "PMLC", "PMEC", "PMTC"))
    ground, air = result.differences
    assert ground.hr342 == pytest.approx(-0.25 * control, rel=1e-12)
    assert air.hr342 == pytest.approx(-(1 - 0.75**2) * control - 0.25 * y["PMRAC"], rel=1e-12)
    assert air.chance_cheaper > 0.99 and air.p90 < 0  # the model's saving, with its spread
    assert air.by_task["targeting"] < 0 and air.by_task["photography and flight"] > 0  # receivers


def test_compare_methods_from_a_control_file_prints_and_json(tmp_path):
    base = ROOT / "templates" / "ada_county_2024.toml"
    args = ("compare", base, "--methods", "--control", GPS_FILE, "--mc", 1000)
    text = run(*args).output
    assert "ada_county_2024.toml, airborne GPS" in text
    assert text.count("HR-342's estimate: −$") == 2
    data = json.loads(run(*args, "--json").output)
    assert [p["name"].split(", ")[1] for p in data["plans"]] == [
        CONVENTIONAL,
        GPS_CONTROL,
        AIRBORNE,
    ]
    assert all(d["hr342"] < 0 for d in data["differences"])
    missing = run("compare", base, "--methods")
    assert missing.exit_code == 2
    assert "missing: GPS ground control and airborne GPS need one GPS receiver" in missing.output
    assert run("compare", base).exit_code == 2  # no alternative, no --methods


def test_a_control_file_holds_a_control_table_only(tmp_path):
    assert load_control(GPS_FILE).method == AIRBORNE
    other = tmp_path / "other.toml"
    other.write_text(TABLE + "\n[bid]\noverhead = 0.2\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"\[bid\].*a control file holds a \[control\] table only"):
        load_control(other)
    broken = tmp_path / "broken.toml"
    broken.write_text("[control\n", encoding="utf-8")
    assert run("compare", ROOT / "templates" / "ada_county_2024.toml", "--methods", "--control",
               broken).exit_code == 2  # fmt: skip


def test_a_workbook_refuses_a_control_input_its_method_does_not_price(tmp_path):
    # it has no cell for it: an extract of the workbook would lose it
    plan = tmp_path / "ground.toml"
    plan.write_text(_plan(GPS_CONTROL), encoding="utf-8")  # FHPD is airborne GPS's
    out = tmp_path / "ground.xlsx"
    result = run("build", plan, "-o", out)
    assert result.exit_code == 2 and not out.exists()
    assert (
        "[control] = 'FHPD': the workbook holds the inputs its control method (GPS ground "
        in result.output
    )


def test_estimate_prints_and_gives_the_method_s_control_and_its_task(tmp_path):
    plan = tmp_path / "air.toml"
    plan.write_text(_plan(), encoding="utf-8")
    text = run("estimate", plan).output
    assert (
        "control airborne GPS: 0 GPS ground control points (NGPS, not the 17 existing NSI)" in text
    )
    data = json.loads(run("estimate", plan, "--json").output)
    assert data["control"] == AIRBORNE
    y = evaluate(parse_scenario(_plan()).job.values)
    for symbol in ("NC", "GSD", "FD"):
        assert data["outputs"][symbol] == y[symbol], symbol
    assert data["units"]["outputs"]["FD"] == "days" and data["units"]["inputs"]["CGR"] == "$/day"
    paper = json.loads(
        run("estimate", ROOT / "templates" / "ada_county_2024.toml", "--json").output
    )
    assert paper["control"] == CONVENTIONAL and "GSD" not in paper["outputs"]


def test_gps_savings_of_a_plan_by_gps_takes_its_conventional_baseline(tmp_path):
    # the report's cuts are of a conventional job: applied to the airborne plan's own costs
    # they would count its saving twice
    plan = tmp_path / "air.toml"
    plan.write_text(_plan(), encoding="utf-8")
    paper = run("gps-savings", ROOT / "templates" / "ada_county_2024.toml").output
    text = run("gps-savings", plan).output
    assert text.startswith(paper) and "the baseline: this plan with conventional control" in text


def test_gps_ground_control_prints_its_survey_days_and_no_airborne_cut(tmp_path):
    plan = tmp_path / "ground.toml"
    plan.write_text(_plan(GPS_CONTROL), encoding="utf-8")
    result = run("estimate", plan)
    assert result.exit_code == 0, result.output
    assert "control GPS ground control: 6 GPS ground control points" in result.output
    assert "1.5 GPS survey days" in result.output  # 6 points at the template's 4 a day
    assert "flight days" not in result.output and "aerial triangulation less" not in result.output


@pytest.mark.parametrize(
    ("symbol", "entry", "words"),
    [
        ("FHPD", '{ value = 4, sigma = 1, unit = "h/day" }', None),
        ("GSPD", '{ value = 4, sigma = 1, unit = "points/day" }', None),
        ("NGPS", '{ value = 6, sigma = 0, unit = "points" }', None),  # a count, not 1/72 inch
        (
            "CGSD",
            '{ value = 190, sigma = 30, unit = "$/h" }',
            "control.CGSD.unit = '$/h': '$/h' is by the hour and daily GPS ground-survey crew "
            "cost by the day",
        ),
        ("CGR", "{ value = -175, sigma = 0 }", "control.CGR = -175: must be ≥ 0"),
    ],
    ids=["h/day", "points/day", "points", "per hour", "negative"],
)
def test_a_control_input_s_unit_reads_or_is_refused_by_its_rule(symbol, entry, words):
    lines = [ln for ln in _plan().splitlines() if not ln.startswith(f"{symbol} =")]
    text = "\n".join(lines) + f"\n{symbol} = {entry}\n"
    if words is None:
        assert parse_scenario(text).job.values[symbol] == float(entry.split("=")[1].split(",")[0])
    else:
        assert words in _problems(text)


def test_a_day_rate_typed_by_the_hour_is_refused_not_multiplied_by_24():
    # before, "$/h" on a day rate was read as 24 hours a day: $100/h became $2,400/day
    text = ADA.replace("DCTC = { value = 2165.0,", 'DCTC = { unit = "$/h", value = 100.0,')
    assert "DCTC.unit = '$/h': '$/h' is by the hour" in _problems(text)
    assert "by the hour" in _problems(
        ADA.replace("CAH = { value = 4811.2,", 'CAH = { unit = "$/day", value = 4811.2,')
    )


def test_compare_says_a_control_file_replaced_the_base_s_and_names_methods(tmp_path):
    base = ROOT / "templates" / "ada_county_2024.toml"
    text = run("compare", base, base, "--control", GPS_FILE, "--mc", 500).output
    assert (
        "ada_county_2024.toml priced with the [control] of gps_control_2024.toml, not its own"
        in text
    )
    assert "ada_county_2024.toml, airborne GPS" in text  # the base's method named
    missing = run("compare", base, "--methods").output
    assert (
        "templates/gps_control_2024.toml states each; compare --control takes such a file"
        in missing
    )


def test_estimate_says_a_control_input_its_method_does_not_price_is_kept(tmp_path):
    plan = tmp_path / "ground.toml"
    plan.write_text(_plan(GPS_CONTROL), encoding="utf-8")  # the template's FHPD, airborne GPS's
    text = run("estimate", plan).output
    assert (
        "([control] gives FHPD, which GPS ground control does not price: kept for compare" in text
    )
