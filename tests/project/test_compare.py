"""Alternatives on common random numbers (issue 46, item 1): ``photocost compare``.

Expected values are by construction: a plan against itself differs by exactly nothing; a
dearer office day rate, drawn from the same uniform, moves the measurement task alone, by
PMRAC's own proportion to CPOP trial by trial; and the paired difference's spread is checked
against the same two plans on independent seeds, where it is the two spreads added.
"""

from __future__ import annotations

import json
import re
from dataclasses import replace

import numpy as np
import pytest

from photocost.core.catalogue import TASKS
from photocost.project.compare import compare, paired
from photocost.project.estimate import run_estimate
from photocost.project.scenario import load_scenario

from ..conftest import ROOT, run

US_JOB = ROOT / "tests" / "scenarios" / "us_corridor.toml"
TRIALS = 4_000


def _dearer_office(scenario, factor=1.1):
    """The plan with the office person-day (CPOP) ``factor`` times dearer, its sigma kept."""
    inputs = dict(scenario.inputs)
    inputs["CPOP"] = replace(inputs["CPOP"], value=inputs["CPOP"].value * factor)
    return replace(scenario, inputs=inputs)


@pytest.fixture(scope="module")
def job():
    return load_scenario(US_JOB)


def test_a_plan_against_itself_differs_by_nothing_in_every_trial(job):
    base = run_estimate(job, mc_samples=TRIALS, keep_trials=True)
    same = run_estimate(job, mc_samples=TRIALS, keep_trials=True)
    x, y, both = paired(base, same)
    assert both.all() and np.array_equal(x, y)
    result = compare([job, job], ["a", "b"], TRIALS)
    d = result.differences[0]
    assert (d.p10, d.p50, d.p90, d.sd, d.chance_cheaper) == (0, 0, 0, 0, 0)
    assert set(d.by_task.values()) == {0.0}


def test_a_dearer_office_day_is_dearer_in_every_paired_trial(job):
    dearer = _dearer_office(job)
    base = run_estimate(job, mc_samples=TRIALS, keep_trials=True)
    alt = run_estimate(dearer, mc_samples=TRIALS, keep_trials=True)
    x, y, both = paired(base, alt)
    assert both.all() and np.all(y > x)
    # by hand: PMRAC is CPOP times the rest, the rest drawn alike, so each trial's difference
    # is PMRAC there times the ratio of the two CPOP draws less one
    a, b = base.trials(), alt.trials()
    ratio = b.inputs["CPOP"] / a.inputs["CPOP"] - 1
    assert np.allclose(y - x, a.outputs["PMRAC"] * ratio, rtol=1e-9)
    d = compare([job, dearer], ["base", "dearer"], TRIALS).differences[0]
    assert d.chance_cheaper == 0 and d.p10 > 0
    assert [t for t, v in d.by_task.items() if v] == ["measurement, reduction and adjustment"]
    assert set(d.by_task) == set(TASKS)
    assert d.drivers["ROP"] < 0  # PMRAC goes as 1/ROP: more pointings a day, less difference


def test_the_paired_spread_is_the_differences_own_not_the_two_added(job):
    dearer = _dearer_office(job)
    result = compare([job, dearer], ["base", "dearer"], TRIALS)
    base = run_estimate(job, mc_samples=TRIALS)
    alt = run_estimate(dearer, mc_samples=TRIALS)
    added = np.hypot(base.monte_carlo.sd, alt.monte_carlo.sd)
    assert result.differences[0].sd < 0.2 * added
    # the same two plans on independent trials (another seed for the alternative): the spread
    # of their difference is then the two spreads added, within the trials' noise
    a = run_estimate(job, mc_samples=TRIALS, keep_trials=True).trials()
    b = run_estimate(dearer, mc_samples=TRIALS, seed=2, keep_trials=True).trials()
    unpaired = np.std(b.outputs["TPCOST"] - a.outputs["TPCOST"], ddof=1)
    assert unpaired == pytest.approx(added, rel=0.1)


def test_compare_prints_each_plan_and_each_difference_and_json(tmp_path, job):
    dearer = tmp_path / "dearer.toml"
    text = US_JOB.read_text(encoding="utf-8")
    dearer.write_text(re.sub(r"CPOP = \{ value = 866.01", "CPOP = { value = 952.61", text))
    out = run("compare", str(US_JOB), str(dearer), "--mc", "2000")
    assert out.exit_code == 0, out.output
    assert "on the same 2,000 trials" in out.output
    assert "dearer.toml − us_corridor.toml: P10 +$" in out.output
    assert "cheaper in 0.0 % of the trials" in out.output
    data = json.loads(run("compare", str(US_JOB), str(dearer), "--mc", "2000", "--json").output)
    assert [p["name"] for p in data["plans"]] == ["us_corridor.toml", "dearer.toml"]
    assert set(data["plans"][0]) >= {"name", "tpcost", "sigma", "p50", "p80"}
    d = data["differences"][0]
    assert {"name", "against", "p10", "p50", "p90", "chance_cheaper", "by_task"} <= set(d)
    assert d["against"] == "us_corridor.toml" and 0 <= d["chance_cheaper"] <= 1
    assert d["p10"] <= d["p50"] <= d["p90"]
    est = run_estimate(load_scenario(US_JOB), mc_samples=2000)
    assert data["plans"][0]["tpcost"] == est.total
    assert data["plans"][0]["p80"] == est.monte_carlo.percentile(80)
