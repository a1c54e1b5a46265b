"""A US job reads in US units (issue 40, item 7): the US corridor of tests/scenarios, typed in
acres, ft, mi, mph, $/hr and $/mi, priced in 2026 dollars. Its report shows each input in the
unit it was typed in, with the partial per that unit, and the block in the units of its sides;
``flightplan --scenario`` of a job whose client text is in US units gives miles and feet
beside the metres."""

from __future__ import annotations

import re

import pytest

from photocost.project.estimate import run_estimate
from photocost.project.scenario import parse_scenario

from ..conftest import SCENARIOS, run_ok

US_JOB = SCENARIOS / "us_corridor.toml"
MILE, FOOT = 1609.344, 0.3048  # the international mile and foot, by definition


def _row(report: str, symbol: str) -> list[str]:
    line = next(x for x in report.splitlines() if f"({symbol})" in x)
    return re.split(r"\s{2,}", line.split(f"({symbol})", 1)[1].strip())


def test_the_report_shows_each_input_in_the_unit_it_was_typed_in():
    report = run_ok("estimate", str(US_JOB))
    assert _row(report, "R")[:2] == ["35 ± 5", "mph"]
    # with a block A is length × width: 20 mi × 3,900 ft = 20·5,280·3,900 ft² / 43,560 acres
    assert f"{20 * 5280 * 3900 / 43_560:,.2f}" == "9,454.55"
    assert _row(report, "A")[:2] == ["9,454.55 ± 949", "acres"]
    assert _row(report, "CPKM")[:2] == ["1.25 ± 0.25", "$/mi"]
    assert _row(report, "SD")[:2] == ["5,280 ± 65", "ft"]
    assert _row(report, "RA")[:2] == ["150 ± 25", "km/h"]  # typed in the model's unit
    assert "km/h" not in " ".join(_row(report, "R")) and "m²" not in " ".join(_row(report, "A"))
    # the partial per mph, against a central difference of the total over R typed in mph
    text = US_JOB.read_text(encoding="utf-8")

    def total(mph: float) -> float:
        typed = text.replace('R = { value = 35, sigma = 5, unit = "mph" }',
                             f'R = {{ value = {mph!r}, sigma = 5, unit = "mph" }}')  # fmt: skip
        assert typed != text
        return run_estimate(parse_scenario(typed)).tpcost

    per_mph = (total(35.01) - total(34.99)) / 0.02
    assert float(_row(report, "R")[2].replace(",", "")) == pytest.approx(per_mph, rel=2e-3)
    # the distributions' numbers in the unit typed too (PPLD in %)
    assert "PPLD: quantiles, P10 3, P50 5, P90 9" in report


def test_the_block_reads_in_the_units_of_its_sides():
    report = run_ok("estimate", str(US_JOB))
    line = next(x for x in report.splitlines() if x.startswith("  block "))
    assert line.startswith("  block 20 mi × 3,900 ft (whole strips): flown ")
    flown = re.search(r"flown ([\d.,]+) mi × ([\d.,]+) ft", line)
    assert flown, line
    est = run_estimate(parse_scenario(US_JOB.read_text(encoding="utf-8")))
    lf, wf = est.outputs["LF"] / MILE, est.outputs["WF"] / FOOT
    assert float(flown.group(1).replace(",", "")) == pytest.approx(lf, rel=1e-4)
    assert float(flown.group(2).replace(",", "")) == pytest.approx(wf, rel=1e-4)


def test_flightplan_of_a_us_job_gives_miles_and_feet_beside_metres():
    plan = run_ok("flightplan", "--scenario", str(US_JOB))
    length = re.search(r"L = ([\d.,]+) mi \(([\d.,]+) m\)", plan)
    height = re.search(r"H = ([\d.,]+) ft \(([\d.,]+) m\)", plan)
    assert length and height, plan
    assert float(length.group(1)) == pytest.approx(float(length.group(2).replace(",", "")) / MILE,
                                                   rel=1e-4)  # fmt: skip
    assert float(height.group(1).replace(",", "")) == pytest.approx(
        float(height.group(2).replace(",", "")) / FOOT, rel=1e-4
    )
    assert re.search(r"flight-line length\s+[\d.,]+ mi \([\d.,]+ m\)", plan)
    # the camera as cameras are named, in mm, its inches to 3 digits: 150/25.4, 225/25.4
    assert f"{150 / 25.4:.3g}" == "5.91" and f"{225 / 25.4:.3g}" == "8.86"
    assert "f = 5.91 in (150 mm)" in plan and "D = 8.86 in (225 mm)" in plan
    # a metric job: metres only
    assert " mi " not in run_ok("flightplan", "--scenario", "templates/ada_county_1978.toml")


def test_an_acre_is_the_international_acre():
    # NIST (2023): 43,560 international square feet, 4,046.8564224 m², as the bid's client text
    # divides by; pint's "acre" is the retired US survey acre (4,046.8726 m²)
    text = US_JOB.read_text(encoding="utf-8")
    square = parse_scenario(re.sub(r"\[block\][^\[]*", "", text))  # A as typed, no block
    assert square.inputs["A"].value == pytest.approx(9490 * 43_560 * 0.3048**2, rel=1e-15)
    scenario = parse_scenario(text)  # with the block, its length × width in m²
    assert scenario.inputs["A"].value == pytest.approx(20 * 5280 * 3900 * 0.3048**2, rel=1e-15)
    assert scenario.inputs["A"].sigma == pytest.approx(949 * 4046.8564224, rel=1e-15)


def test_a_us_job_s_warnings_give_lengths_in_feet(tmp_path):
    """The control warning's airbase in feet for a US job (in m for a metric one): (1 − 0.67)·G
    with G = 1.5·75,000·SD·AE, SD = 5,280 ft and AE = 0.000031, by hand."""
    airbase_ft = (1 - 0.67) * 1.5 * 75_000 * 5280 * FOOT * 0.000031 / FOOT
    assert f"{airbase_ft:,.0f}" == "6,077"
    text = re.sub(r"^NSI = \{[^}]*\}", "NSI = { value = 3, sigma = 1 }",
                  US_JOB.read_text(encoding="utf-8"), count=1, flags=re.M)  # fmt: skip
    us = tmp_path / "us.toml"
    us.write_text(text, encoding="utf-8")
    report = run_ok("estimate", str(us))
    assert "airbases of 6,077 ft → " in report and " m → " not in report
    metric = tmp_path / "metric.toml"
    metric.write_text(text.replace('units = "US"', 'units = "metric"'), encoding="utf-8")
    assert 'units = "US"' in text
    assert f"airbases of {airbase_ft * FOOT:,.0f} m → " in run_ok("estimate", str(metric))


def test_the_bid_gives_each_side_of_the_corridor_in_its_own_unit(tmp_path):
    # a new user's trial: the 3,900 ft width read "0.7 mi" beside the 20 mi length
    import openpyxl

    from photocost.project.scenario import load_scenario
    from photocost.workbook import layout as L
    from photocost.workbook.build import build_workbook

    path = tmp_path / "us.xlsx"
    build_workbook(load_scenario(US_JOB)).save(path)
    scope = openpyxl.load_workbook(path, data_only=True)[L.BID][L.CLIENT_SCOPE_CELL].value
    assert "(20.0 mi × 3,900 ft)" in scope  # a side under a mile in feet
