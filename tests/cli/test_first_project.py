"""A surveyor's first project: units as typed, unit mistakes caught, a corridor's own geometry."""

from __future__ import annotations

import math
import shutil

import openpyxl
import pytest

from photocost.boundary.recalc import libreoffice_recalculate, read_values
from photocost.core.errors import InputError
from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario, template_path
from photocost.project.scenario_toml import scenario_toml
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.read import scenario_from_workbook

from ..conftest import run
from ..harness import require_libreoffice

ADA = template_path("ada_county_1978.toml").read_text()
#: exact definitions (NIST): the international mile and foot, the US gallon
MILE, FOOT, GALLON_L = 1609.344, 0.3048, 3.785411784


def with_input(symbol: str, entry: str) -> str:
    """Ada County with one input's table replaced."""
    lines = ADA.splitlines()
    for i, line in enumerate(lines):
        if line.startswith(f"{symbol} = "):
            lines[i] = f"{symbol} = {entry}"
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize(
    ("symbol", "entry", "value", "sigma"),
    [
        ("A", '{ value = 30, sigma = 2, unit = "km2" }', 30e6, 2e6),
        ("A", '{ value = 30, sigma = 2, unit = "km²" }', 30e6, 2e6),
        ("A", '{ value = 3000, sigma = 100, unit = "ha" }', 30e6, 1e6),
        ("A", '{ value = 10, sigma = 1, unit = "sq mi" }', 10 * MILE**2, MILE**2),
        ("DAC", '{ value = 40, sigma = 5, unit = "km" }', 40_000, 5000),
        ("SD", '{ value = 5000, sigma = 100, unit = "ft" }', 5000 * FOOT, 100 * FOOT),
        ("DGT", '{ value = 30, sigma = 5, unit = "mi" }', 30 * MILE / 1000, 5 * MILE / 1000),
        ("RA", '{ value = 120, sigma = 10, unit = "mph" }', 120 * MILE / 1000, 10 * MILE / 1000),
        ("FCPG", '{ value = 1.5, sigma = 0.1, unit = "$/L" }', 1.5 * GALLON_L, 0.1 * GALLON_L),
        ("TMPG", '{ value = 20, sigma = 1, unit = "mi/US gal" }', 20, 1),
        ("PPT", '{ value = 25, sigma = 4, unit = "%" }', 0.25, 0.04),
        ("DUF", '{ value = 48, sigma = 12, unit = "h" }', 2, 0.5),
        # a day's aircraft cost is not 24 flying hours: refused (test_control_methods.py)
        ("CAH", '{ value = 8000, sigma = 240, unit = "USD/h" }', 8000, 240),
        (
            "CPKM",
            '{ value = 0.3, sigma = 0.05, unit = "$/mi" }',
            0.3 / MILE * 1000,
            0.05 / MILE * 1000,
        ),
    ],
)
def test_an_input_in_the_unit_a_person_types(symbol, entry, value, sigma):
    got = parse_scenario(with_input(symbol, entry)).inputs[symbol]
    assert got.value == pytest.approx(value, rel=1e-12)
    assert got.sigma == pytest.approx(sigma, rel=1e-12)
    assert got.unit == entry.split('unit = "')[1].rstrip('" }')  # kept beside the model's


def test_fuel_consumption_is_inverted_into_miles_per_gallon():
    # 12 L/100 km: 100/12 km per litre, times the gallon's litres, over the mile's kilometres
    got = parse_scenario(with_input("TMPG", '{ value = 12, sigma = 1, unit = "L/100 km" }'))
    mpg = 100 / 12 * GALLON_L / (MILE / 1000)
    assert got.inputs["TMPG"].value == pytest.approx(mpg, rel=1e-12)
    assert got.inputs["TMPG"].sigma == pytest.approx(mpg / 12, rel=1e-12)  # first order


@pytest.mark.parametrize(
    ("entry", "words"),
    [
        (
            '{ value = 40, sigma = 5, unit = "kg" }',
            "DAC.unit = 'kg': 'kg' does not measure air distance",
        ),
        ('{ value = 40, sigma = 5, unit = "furlongz" }', "DAC.unit = 'furlongz': unknown unit"),
        ("{ value = 40, sigma = 5, unit = 3 }", "DAC.unit = 3: must be text"),
    ],
)
def test_a_wrong_unit_is_refused_by_name(entry, words):
    with pytest.raises(InputError) as caught:
        parse_scenario(with_input("DAC", entry))
    assert words in str(caught.value)


@pytest.mark.parametrize(
    ("symbol", "entry", "words"),
    [
        ("A", "{ value = 30, sigma = 2 }", "A = 30 m² is under 1 km²: did you mean km² or ha?"),
        ("DAC", "{ value = 40, sigma = 5 }", "DAC = 40 m is under 100 m: did you mean km?"),
        ("SD", "{ value = 1.6, sigma = 0.1 }", "SD = 1.6 m is under 10 m: did you mean km?"),
        (
            "DGT",
            "{ value = 50000, sigma = 10 }",
            "DGT = 50000 km is over 2,000 km: did you mean m?",
        ),
        ("DUF", "{ value = 90, sigma = 5 }", "DUF = 90 days is over 60 days: did you mean hours?"),
        (
            "TSPT",
            "{ value = 12, sigma = 1 }",
            "TSPT = 12 h is over a working day: did you mean minutes?",
        ),
    ],
)
def test_a_unit_mistake_is_a_warning_that_names_the_likely_unit(symbol, entry, words):
    warnings = run_estimate(parse_scenario(with_input(symbol, entry))).warning_texts()
    units = [w for w in warnings if w.startswith("an input looks like a unit mistake")]
    assert len(units) == 1 and words in units[0], warnings


def test_the_calibration_projects_raise_no_unit_warning(ada, brown):
    # by the warning's code, not its words: a reworded message cannot make this pass
    mistaken = parse_scenario(with_input("A", "{ value = 30, sigma = 2 }"))
    assert "units" in {w.code for w in run_estimate(mistaken).warnings}  # the check can fail
    for scenario in (ada, brown):
        assert "units" not in {w.code for w in run_estimate(scenario).warnings}


def test_the_cli_prints_the_unit_warning(tmp_path):
    path = tmp_path / "km.toml"
    path.write_text(with_input("A", "{ value = 30, sigma = 2 }"))
    result = run("estimate", path)
    assert "! an input looks like a unit mistake: A = 30 m² is under 1 km²" in result.output


CORRIDOR = with_input("A", "{ value = 30000000, sigma = 1000000 }") + (
    '\n[block]\nlength = { value = 60, unit = "km" }\nwidth = 500\n'
)


def test_a_corridor_is_priced_as_a_corridor():
    scenario = parse_scenario(CORRIDOR)
    assert (scenario.block.length, scenario.block.width) == (60_000, 500)
    est = run_estimate(scenario)
    # by hand: G = 1.5 · 75,000 · SD · AE = 5,614.875 m, photos G/3 apart along 60 km
    # (32.06 bases: 33, so 34 photos) and strips G/3 apart across 500 m (0.27: 1, so 2 strips)
    assert est.outputs["G"] == pytest.approx(5614.875, rel=1e-12)
    assert (est.outputs["NPS"], est.outputs["NST"], est.outputs["NPPC"]) == (34, 2, 68)
    square = run_estimate(parse_scenario(with_input("A", "{ value = 30000000, sigma = 1000000 }")))
    assert est.total != square.total
    # two strips: the paper's limit of three primary flight lines is broken, in whole strips
    assert "only 2 primary flight lines (strips NST): the measurement" in "".join(
        est.warning_texts()
    )


@pytest.mark.parametrize(
    ("block", "words"),
    [
        (
            "length = 60000\nwidth = 800\n",
            "[block] = '60,000 m × 800 m': makes 48,000,000 m², but A = 30,000,000",
        ),
        ("length = 60000\n", "block.width = (missing): missing: give both length and width"),
        ("length = -5\nwidth = 500\n", "block.length = -5: must be a length > 0"),
        ('length = { value = 60, unit = "kg" }\nwidth = 500\n', "block.length.unit = 'kg'"),
    ],
)
def test_a_block_that_does_not_fit_a_is_refused(block, words):
    text = with_input("A", "{ value = 30000000, sigma = 1000000 }") + "\n[block]\n" + block
    with pytest.raises(InputError) as caught:
        parse_scenario(text)
    assert words in str(caught.value)


def test_flightplan_plans_the_scenarios_own_block(tmp_path):
    path = tmp_path / "corridor.toml"
    path.write_text(CORRIDOR)
    H = run_estimate(parse_scenario(CORRIDOR)).outputs["H"]
    result = run("flightplan", "--scenario", path, "--json")
    import json

    plan = json.loads(result.output)["flight_plan"]
    # the flight the estimate prices (the model's G = 1.5·H, a third of a photo apart): the
    # counts of test_a_corridor_is_priced_as_a_corridor, worked by hand there
    assert plan["F"] == pytest.approx(1.5 * H, rel=1e-12)
    assert (plan["strips"], plan["photos_per_strip"], plan["photos"]) == (2, 34, 68)
    # an explicit option plans the report's way (60 %/30 %) from the scenario, with the job's
    # one camera (the model's 150 mm lens and 225 mm format: the bid's photo scale)
    wide = json.loads(run("flightplan", "--scenario", path, "--width", "9000", "--json").output)
    F = round(H, 1) / 0.150 * 0.225
    assert wide["flight_plan"]["F"] == pytest.approx(F, rel=1e-12)
    assert wide["flight_plan"]["photos_per_strip"] == math.ceil(60_000 / (0.4 * F) + 1)
    assert wide["flight_plan"]["strips"] == math.ceil((9000 - F) / (0.7 * F) + 1)


def test_the_flight_plan_sheet_starts_from_the_scenario(ada):
    scenario = parse_scenario(CORRIDOR)
    ws = build_workbook(scenario, 0)[L.FLIGHT]
    H = run_estimate(scenario).outputs["H"]
    first = L.FLIGHT_INPUT_FIRST_ROW
    assert [ws[f"B{first + k}"].value for k in range(3)] == [60_000, 500, round(H, 1)]
    square = build_workbook(ada, 0)[L.FLIGHT]
    side = round(math.sqrt(ada.values()["A"]), 1)  # to the decimetre
    assert [square[f"B{first + k}"].value for k in range(2)] == [side, side]


def test_the_block_survives_the_round_trip(tmp_path):
    wb = build_workbook(parse_scenario(CORRIDOR), 0)
    path = tmp_path / "corridor.xlsx"
    wb.save(path)
    back = scenario_from_workbook(openpyxl.load_workbook(path), str(path))
    assert back.block == parse_scenario(CORRIDOR).block
    assert parse_scenario(scenario_toml(back)).block == back.block


@pytest.mark.libreoffice
def test_the_checks_sheet_warns_of_both_in_libreoffice(tmp_path):
    require_libreoffice()
    text = CORRIDOR.replace(
        "DAC = { value = 5000, sigma = 500 }", "DAC = { value = 40, sigma = 5 }"
    )
    scenario = parse_scenario(text)
    path = tmp_path / "both.xlsx"
    build_workbook(scenario, 0).save(path)
    # and the user's fix in the workbook clears the warning: DAC in metres
    shutil.copyfile(path, tmp_path / "fixed.xlsx")
    wb = openpyxl.load_workbook(tmp_path / "fixed.xlsx")
    wb[L.INPUTS_SHEET][f"{L.VALUE_COL}{L.input_row(10)}"] = 40_000  # DAC
    wb.save(tmp_path / "fixed.xlsx")
    out, fixed_out = libreoffice_recalculate([path, tmp_path / "fixed.xlsx"], tmp_path / "out")
    rows = {code: L.CHECKS_FIRST_ROW + i for i, code in enumerate(L.CHECK_CODES)}
    refs = [(L.CHECKS, f"D{rows[c]}") for c in ("units", "flight_lines")]
    got = read_values(out, refs)
    want = {w.code: w.message for w in run_estimate(scenario).warnings}
    assert got[refs[0]] == "Warning: " + want["units"]
    assert got[refs[1]].startswith("Warning: only 2 primary flight lines: PMRAC")
    assert read_values(fixed_out, refs[:1])[refs[0]] == "OK"


def test_every_acronym_of_the_trials_has_its_meaning_above_it(ada):
    from photocost.core.catalogue import input_spec, output_spec

    ws = build_workbook(ada, 5)[L.TRIALS]
    header, above = L.TRIAL_HEADER_ROW, L.TRIAL_HEADER_ROW - 1
    checked = 0
    for col in range(2, ws.max_column + 1):
        label = ws.cell(header, col).value
        symbol = label.removeprefix("u ").removeprefix("rank ") if isinstance(label, str) else None
        if symbol is None or label in ("excluded", "TPCOST kept"):
            continue
        try:
            meaning = input_spec(symbol).meaning
        except KeyError:
            meaning = output_spec(symbol).meaning
        assert meaning in ws.cell(above, col).value, (label, ws.cell(above, col).value)
        checked += 1
    # inputs, uniforms, the paper's outputs, the block's, TPCOST's rank
    assert checked == 37 + 37 + 32 + 4 + 1
