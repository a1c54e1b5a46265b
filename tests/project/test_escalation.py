"""Present-day rates by the CPI-U (issue 28, item 4): the index's published values, which
inputs move and how, and the command's refusals."""

from __future__ import annotations

import math

import pytest

from photocost.core.catalogue import INPUTS
from photocost.core.errors import LocatedError
from photocost.project.escalation import WIDENING, escalate, index_value
from photocost.project.scenario import load_scenario, parse_scenario, template_path

from ..conftest import ada_text, run


def test_the_index_is_the_bls_published_annual_averages():
    # CPI-U, U.S. city average, all items, annual averages (BLS, 1982-84 = 100)
    assert index_value(1976) == 56.9
    assert index_value(1978) == 65.2
    assert index_value(2020) == 258.811


def test_money_inputs_move_by_the_index_and_the_rest_stay(ada):
    done_scenario, done = escalate(ada, 2020)
    factor = 258.811 / 65.2
    assert done.factor == pytest.approx(factor, rel=1e-15)
    assert done_scenario.project.cost_year == 2020
    for spec in INPUTS:
        before, after = ada.inputs[spec.symbol], done_scenario.inputs[spec.symbol]
        if spec.kind != "cost":
            assert after == before, spec.symbol
            continue
        assert after.value == pytest.approx(before.value * factor, rel=1e-4)
        widened = math.hypot(before.sigma * factor, WIDENING * before.value * factor)
        assert after.sigma == pytest.approx(widened, rel=1e-4)
        assert after.source == "E" and "CPI-U" in after.note


def test_a_stated_distribution_moves_whole():
    stated = parse_scenario(
        ada_text(DCTC='value = 450, distribution = "triangular", min = 400, max = 650')
    )
    after = escalate(stated, 2020)[0].inputs["DCTC"]
    factor = 258.811 / 65.2
    assert after.spread.min == pytest.approx(400 * factor, rel=1e-4)
    assert after.spread.max == pytest.approx(650 * factor, rel=1e-4)
    assert after.sigma == pytest.approx(stated.inputs["DCTC"].sigma * factor, rel=1e-4)


def test_a_year_the_index_lacks_and_a_scenario_without_a_cost_year_are_refused(ada):
    with pytest.raises(LocatedError, match="the index holds 1913 to"):
        escalate(ada, 1900 + 300)
    undated = parse_scenario(ada_text().replace("cost_year = 1978\n", ""))
    with pytest.raises(LocatedError, match="no \\[project\\] cost_year"):
        escalate(undated, 2020)


def test_the_command_writes_the_scenario_and_keeps_an_edited_file(tmp_path):
    out = tmp_path / "ada2020.toml"
    ada = str(template_path("ada_county_1978.toml"))
    result = run("escalate", ada, "--to", "2020", "-o", str(out))
    assert result.exit_code == 0, result.output
    assert "1978 65.2, 2020 258.811" in result.output
    escalated = load_scenario(out)
    assert escalated.project.cost_year == 2020 and escalated.inputs["CAH"].value == pytest.approx(
        1000 * 258.811 / 65.2, rel=1e-4
    )
    out.write_text("# mine\n")
    again = run("escalate", ada, "--to", "2020", "-o", str(out))
    assert again.exit_code == 2 and out.read_text() == "# mine\n"
    beyond = run("escalate", ada, "--to", "2099", "-o", str(tmp_path / "x"))
    assert beyond.exit_code == 2 and "the index holds 1913 to" in beyond.output


def test_the_shipped_escalated_templates_are_what_escalate_gives():
    import importlib.util

    from ..house.test_readme import ROOT

    path = ROOT / "scripts" / "escalated_templates.py"
    spec = importlib.util.spec_from_file_location("escalated_templates", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for source, target in module.ESCALATED.items():
        committed = (ROOT / "templates" / target).read_text(encoding="utf-8")
        assert committed == module.text(source), "run python scripts/escalated_templates.py"
        assert load_scenario(template_path(target)).project.cost_year == module.YEAR
    # and the blank template gives each money input's calibration values at those prices
    blank = (ROOT / "templates" / "blank.toml").read_text(encoding="utf-8")
    assert blank == module.blank_text(), "run python scripts/escalated_templates.py"
    assert blank.count("at 2024 prices (CPI-U)") == sum(s.kind == "cost" for s in INPUTS)
    # Ada County's aircraft hour, $1,000 in 1978, at the BLS's 2024 and 1978 averages
    assert f"Ada County {1000 * 313.689 / 65.2:,.1f}; Brown" in blank


#: a user's own file: comments, a block typed in miles and feet, money typed per mile and hour
USERS = (
    """# my corridor job
[project]
name = "Corridor"
cost_year = 2020  # the year of my rates

# along the highway
[block]
length = "20 mi"  # as the plans measure it
width = "3900 ft"

[inputs]
"""
    + "\n".join(
        line
        for line in ada_text().split("[inputs]\n", 1)[1].splitlines()
        if not line.startswith(("A =", "CPKM =", "CAH ="))
    )
    + """
A = { value = 9490, sigma = 949, unit = "acres" }  # from the plans
CPKM = { value = 1.25, sigma = 0.25, unit = "$/mi" }
CAH = { value = 5600, sigma = 700, unit = "$/hr" }
"""
)


def test_escalate_keeps_the_users_file_and_its_units(tmp_path):
    mine, out = tmp_path / "mine.toml", tmp_path / "mine2024.toml"
    mine.write_text(USERS, encoding="utf-8")
    result = run("escalate", str(mine), "--to", "2024", "-o", str(out))
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    factor = 313.689 / 258.811  # the BLS annual averages of 2024 and 2020
    assert text.startswith("# escalated from 2020 to 2024 prices by photocost escalate")
    for kept in (
        "# my corridor job\n", "cost_year = 2024  # the year of my rates", "# along the highway\n",
        'length = "20 mi"  # as the plans measure it\n', 'width = "3900 ft"\n',
        'A = { value = 9490, sigma = 949, unit = "acres" }  # from the plans\n',
    ):  # fmt: skip
        assert kept in text, kept
    assert text.index("[block]") < text.index("[inputs]")
    # money escalated in the unit it was typed in, its five digits there (1.25 × 1.2120 by hand)
    assert "CPKM = {value = 1.515, " in text and f"{1.25 * factor:.5g}" == "1.515"
    back = load_scenario(out)
    assert back.inputs["CPKM"].unit == "$/mi"
    assert back.inputs["CPKM"].value == pytest.approx(1.515 / 1.609344, rel=1e-12)
    assert back.inputs["CAH"].value == pytest.approx(5600 * factor, rel=1e-4)
    assert (back.block.length_unit, back.block.width_unit) == ("mi", "ft")
