"""The ``photocost`` command line, as a user runs it."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from photocost.core.catalogue import INPUT_SYMBOLS, OUTPUT_SYMBOLS
from photocost.project.scenario import template_path

from ..conftest import run


def test_estimate_default_report():
    result = run("estimate")
    assert result.exit_code == 0
    text = result.output
    assert "Ada County, Idaho (NOS, 1978)" in text
    assert "$127,754 ± $16,623" in text  # the spec's independent figure, formatted
    for task in (
        "photography and flight",
        "targeting",
        "planning",
        "monumentation",
        "measurement, reduction and adjustment",
    ):
        assert task in text
    for component in ("transportation", "labour", "equipment"):
        assert component in text
    assert "TLM" in text and "no effect" in text
    assert "Warnings: none" in text
    # the contribution table is sorted by share, largest first
    table = text.split("largest first")[1].split("Warnings")[0]
    rows = [line for line in table.splitlines()[2:] if line.endswith("%")]
    shares = [float(line.split()[-2]) for line in rows]
    assert len(shares) == 37 and shares == sorted(shares, reverse=True)


def test_estimate_json_shape():
    result = run("estimate", "--json")
    assert result.exit_code == 0
    data = json.loads(result.output)
    assert set(data) == {
        "outputs",
        "sigma",
        "contributions",
        "partials",
        "units",
        "control",
        "warnings",
    }
    assert list(data["outputs"]) == list(OUTPUT_SYMBOLS)
    assert data["outputs"]["N"] is None  # undefined without monumentation
    assert round(data["outputs"]["TPCOST"]) == 127_754
    assert round(data["sigma"]) == 16_623
    assert list(data["contributions"]) == list(INPUT_SYMBOLS)
    assert sum(data["contributions"].values()) == pytest.approx(100)
    assert data["warnings"] == []
    # the model's units and the partials per them, as the report says --json gives them:
    # ∂TPCOST/∂CCP is [5]'s 1.24·NPPC·NPM by hand (CCP enters TPCOST only there)
    assert data["units"]["inputs"]["A"] == "m²" and data["units"]["outputs"]["TPCOST"] == "$"
    assert list(data["partials"]) == list(INPUT_SYMBOLS)
    by_hand = 1.24 * data["outputs"]["NPPC"] * 1.0  # Ada County's NPM = 1 copy
    assert data["partials"]["CCP"] == pytest.approx(by_hand, rel=1e-6)


def test_estimate_monte_carlo_is_reproducible():
    a = json.loads(run("estimate", "--json", "--mc", "20000", "--seed", "4").output)
    b = json.loads(run("estimate", "--json", "--mc", "20000", "--seed", "4").output)
    assert set(a["monte_carlo"]) == {"mean", "sd", "p10", "p50", "p80", "p90"}
    assert a["monte_carlo"] == b["monte_carlo"]
    assert a["monte_carlo"]["p10"] < a["monte_carlo"]["p50"] < a["monte_carlo"]["p90"]


def test_estimate_report_with_monte_carlo():
    result = run("estimate", "--mc", "10000", "--seed", "1")
    assert "Monte Carlo, 10,000 samples, seed 1" in result.output
    assert "P80 $" in result.output


def test_brown_by_path():
    result = run("estimate", str(template_path("brown_1976.toml")), "--json")
    assert round(json.loads(result.output)["outputs"]["TPCOST"]) == 403_633


def test_refused_scenario_exits_2_naming_every_problem(tmp_path):
    text = template_path("ada_county_1978.toml").read_text()
    text = text.replace("RA = { value = 150", "RA = { value = 0")
    text = text.replace("PPT = { value = 0.25", "PPT = { value = 1.5")
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    result = run("estimate", str(bad))
    assert result.exit_code == 2
    assert "RA = 0: must be > 0" in result.output
    assert "PPT = 1.5: must be between 0 and 1" in result.output
    assert "Traceback" not in result.output


def test_unreadable_scenario_exits_2(tmp_path):
    result = run("estimate", str(tmp_path / "nothing.toml"))
    assert result.exit_code == 2
    assert "cannot read scenario" in result.output


def test_warnings_are_shown(tmp_path):
    text = template_path("ada_county_1978.toml").read_text()
    text = text.replace("NSI = { value = 17", "NSI = { value = 2")
    path = tmp_path / "few.toml"
    path.write_text(text)
    report = run("estimate", str(path))
    assert report.exit_code == 0
    assert "! too little existing control: NSI = 2" in report.output
    data = json.loads(run("estimate", str(path), "--json").output)
    # the perimeter's rule (13 points) and the report's control plan (a block's 4 corners)
    assert len(data["warnings"]) == 2 and all("NSI = 2" in w for w in data["warnings"])


def test_console_script_runs():
    # the installed entry point, as the README's first command uses it
    done = subprocess.run(
        [sys.executable, "-m", "photocost", "estimate", "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert round(json.loads(done.stdout)["outputs"]["TPCOST"]) == 127_754


def test_estimate_reports_the_percentiles_asked_for():
    data = json.loads(
        run("estimate", "--json", "--mc", "5000", "--seed", "1", "--percentiles", "5,95,99").output
    )
    assert set(data["monte_carlo"]) == {"mean", "sd", "p5", "p95", "p99"}
    assert data["monte_carlo"]["p5"] < data["monte_carlo"]["p95"] < data["monte_carlo"]["p99"]
    assert data["monte_carlo_samples"]["excluded"] == 0  # Ada County: no monumentation
    text = run("estimate", "--mc", "5000", "--seed", "1", "--percentiles", "P1,P99").output
    assert "P1 $" in text and "P99 $" in text
    refused = run("estimate", "--mc", "100", "--percentiles", "99.5")
    assert refused.exit_code == 2 and "between 1 and 99" in refused.output


def test_estimate_counts_and_explains_excluded_samples(tmp_path):
    text = template_path("brown_1976.toml").read_text(encoding="utf-8")
    far = text.replace("DGT = { value = 10,", "DGT = { value = 100,")
    assert far != text
    scenario = tmp_path / "far.toml"
    scenario.write_text(far, encoding="utf-8")
    data = json.loads(
        run("estimate", str(scenario), "--json", "--mc", "20000", "--seed", "1").output
    )
    samples = data["monte_carlo_samples"]
    assert 200 < samples["excluded"] < 500  # about 1.65 % of 20,000 (test_montecarlo)
    assert "fewer than one monument" in samples["exclusion_rule"]
    report = run("estimate", str(scenario), "--mc", "20000", "--seed", "1").output
    # counted, not left out (issue 42): the report says how many and how they count
    assert f"{samples['excluded']:,} of the 20,000 trials" in report
    assert "each counts as costing more than every priced one" in report


def test_a_report_names_a_shipped_scenario_not_the_installation(tmp_path):
    # the default comes from inside the package: its report says which template, no path
    out = run("estimate").output
    assert "scenario ada_county_1978.toml, shipped with photocost" in out
    assert "site-packages" not in out and "/templates/" not in out


def test_help_lists_the_commands_in_working_order_in_full():
    out = run("--help").output
    listed = [
        line.split()[0] for line in out.split("Commands:")[1].splitlines() if line[2:3].strip()
    ]
    assert listed[:6] == ["new", "estimate", "build", "bid", "verify", "extract"]
    assert "..." not in out.split("Commands:")[1]  # no description cut off


def test_the_contribution_table_names_each_input_and_shows_no_step_artefact():
    out = run("estimate").output
    table = out.split("largest first")[1].split("Warnings")[0]
    assert "image pointings per office-person day (ROP)" in table
    # TSM = 0: the routine's step over the switch to monumentation is no derivative
    tsm = next(line for line in table.splitlines() if "(TSM)" in line)
    assert tsm.split()[-3] == "—" and "so none is shown" in table


def test_estimate_names_its_trials_and_prices_as_the_bid_at_the_bid_s_count(tmp_path):
    # issue 40: estimate --mc 10000 gave "the bid's price" over 10,000 trials, bid over 1,000
    import csv
    import re

    out = tmp_path / "bid.csv"
    assert run("bid", "-o", str(out)).exit_code == 0
    with out.open(encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    before_tax = sum(float(r["amount"]) for r in rows if r["code"].startswith("task:"))
    price = re.compile(r"at the bid's price over these ([\d,]+) trials, \$([\d,]+) before tax")
    same = run("estimate", "--mc", "1000").output
    ((trials, amount),) = price.findall(same)
    assert trials == "1,000" and float(amount.replace(",", "")) == round(before_tax)
    assert "photocost bid prices on" not in same
    other = run("estimate", "--mc", "2000").output
    assert price.findall(other)[0][0] == "2,000"
    assert "(photocost bid prices on 1,000 trials: --mc 1000 gives its price)" in other


def test_estimate_json_carries_every_answer_the_text_prints_at_the_bid_s_price():
    # issue 42, item 3: the chance the direct cost exceeds the priced one, the chance of loss,
    # the expected margin, and the percentile's interval; each checked by hand on the same
    # trials (scipy's binomial for the order statistics' ranks, numpy for the shares)
    import numpy as np
    from scipy.stats import binom, norm

    from photocost.project.estimate import run_estimate
    from photocost.project.scenario import default_scenario

    data = json.loads(run("estimate", "--mc", "1000", "--json").output)
    at, interval = data["at_bid_price"], data["percentile_interval"]
    outcomes = np.sort(run_estimate(default_scenario(), mc_samples=1000).monte_carlo.outcomes)
    priced = at["priced_direct_cost"]
    assert priced == pytest.approx(data["monte_carlo"]["p80"], rel=1e-12)  # "Monte Carlo P80"
    assert at["price_before_tax"] == pytest.approx(priced * 1.15 * 1.10, rel=1e-12)
    assert at["exceeds"] == np.mean(outcomes > priced)
    assert at["break_even"] == pytest.approx(at["price_before_tax"] / 1.15, rel=1e-12)
    assert at["loses"] == np.mean(outcomes > at["break_even"])
    margin = at["price_before_tax"] - 1.15 * outcomes.mean()
    assert at["expected_margin"] == pytest.approx(margin, rel=1e-9)
    low, high = int(binom.ppf(0.025, 1000, 0.8)), int(binom.ppf(0.975, 1000, 0.8)) + 1
    assert (interval["low"], interval["high"]) == (outcomes[low - 1], outcomes[high - 1])
    assert interval["trials_for_one_point"] == int(np.ceil(norm.ppf(0.975) ** 2 * 0.16 / 1e-4))
    # the text says the same
    text = run("estimate", "--mc", "1000").output
    assert f"in {100 * at['loses']:.1f} %" in text
    assert f"${interval['low']:,.0f} to ${interval['high']:,.0f} (95 %" in text
