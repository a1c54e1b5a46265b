"""``verify RETURNED --against SENT``: what a returned workbook changed, and what it is worth
(issue 39, item 8). Expected effects come from the reference model evaluated by hand at the
changed inputs, and from the markups' chain (overhead on direct cost and contingency)."""

from __future__ import annotations

import json
import shutil

import openpyxl
import pytest

from photocost.core.model import evaluate
from photocost.project.client_prices import client_bid
from photocost.project.contingency import terms_of
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario, template_path
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..conftest import run

SENT = template_path("ada_county_1978.toml")
OVERHEAD = f"{L.SETTING_COL}{L.OVERHEAD_ROW}"


@pytest.fixture(scope="module")
def returned(tmp_path_factory):
    """The sent scenario's workbook, returned with A = 1.2e9 m² and the overhead at 20 %."""
    folder = tmp_path_factory.mktemp("returned")
    sent = folder / "sent.xlsx"
    build_workbook(load_scenario(SENT), 50).save(sent)
    wb = openpyxl.load_workbook(sent)
    wb[L.INPUTS_SHEET][f"{L.VALUE_COL}{L.INPUT_FIRST_ROW}"] = 1.2e9
    wb[L.PRICING][OVERHEAD] = 0.2
    path = folder / "job.xlsx"
    wb.save(path)
    return sent, path


def test_each_change_is_named_with_its_effect_alone_and_together(returned):
    sent_book, path = returned
    result = run("verify", path, "--against", SENT, "--json")
    assert result.exit_code == 1, result.output  # something changed
    data = json.loads(result.output)
    changes = {c["name"]: c for c in data["changes"]}
    assert set(changes) == {"inputs.A.value", "bid.overhead"}
    assert (changes["inputs.A.value"]["sent"], changes["inputs.A.value"]["returned"]) == (
        9.065e8,
        1.2e9,
    )
    assert (changes["bid.overhead"]["sent"], changes["bid.overhead"]["returned"]) == (0.15, 0.2)
    # A alone: the paper's TPCOST at the changed area, by the model evaluated here
    scenario = load_scenario(SENT)
    x = scenario.values()
    by_hand = evaluate({**x, "A": 1.2e9})["TPCOST"] - evaluate(x)["TPCOST"]
    assert changes["inputs.A.value"]["effect"]["TPCOST"] == pytest.approx(by_hand, rel=1e-12)
    # the overhead alone: no cost moves; the bid before tax scales by 1.20 / 1.15
    overhead = changes["bid.overhead"]["effect"]
    assert overhead["TPCOST"] == 0 and overhead["P80"] == 0
    est = run_estimate(scenario, mc_samples=1000)
    subtotal = client_bid(est, terms_of(est)).subtotal
    assert overhead["bid_total"] == pytest.approx(subtotal * 0.05 / 1.15, abs=1.0)
    # all together: more than either alone (the overhead applies to the larger cost too)
    together = data["together"]["bid_total"]
    alone = sum(c["effect"]["bid_total"] for c in changes.values())
    assert together > alone
    # the same against the workbook that was sent
    again = json.loads(run("verify", path, "--against", sent_book, "--json").output)
    assert {c["name"] for c in again["changes"]} == set(changes)


def test_the_text_report_lists_the_changes_in_money(returned):
    _, path = returned
    result = run("verify", path, "--against", SENT)
    assert result.exit_code == 1
    assert "against ada_county_1978.toml: 2 changed" in result.output
    assert "bid.overhead: 0.15 → 0.2; alone: TPCOST ±$0, P80 ±$0, bid_total +$" in result.output
    assert "all together: TPCOST +$" in result.output


def test_nothing_changed_is_exit_0(returned):
    sent_book, _ = returned
    result = run("verify", sent_book, "--against", SENT)
    assert result.exit_code == 0, result.output
    assert "against ada_county_1978.toml: no change" in result.output


def test_a_folder_is_matched_by_name(returned, tmp_path):
    _, path = returned
    back, sent = tmp_path / "back", tmp_path / "sent"
    back.mkdir(), sent.mkdir()
    shutil.copy(path, back / "job.xlsx")
    shutil.copy(path, back / "stranger.xlsx")
    shutil.copy(SENT, sent / "job.toml")
    result = run("verify", back, "--against", sent)
    assert "against job.toml: 2 changed" in result.output
    assert "not compared: no sent file named stranger" in result.output
    assert result.exit_code == 2  # a returned file with nothing to compare it with
