"""The control methods by GPS priced through the model (issue 46, item 2; docs/model.md,
"Control by GPS").

Expected numbers come from the paper's own model run on the job a method makes of it (its
stations tied to NGPS GPS points instead of the NSI existing ones), plus what the method adds
worked out by hand from its equations [G1]-[G6]; the error routine's partials from automatic
differentiation (``uncertainties``); the trials from the generator's own uniforms. The
conventional method is the paper to the last bit.
"""

from __future__ import annotations

import numpy as np
import pytest
from uncertainties import ufloat

from photocost.core.catalogue import GPS_INPUTS, INPUT_SYMBOLS, variable
from photocost.core.control import AIRBORNE, CONVENTIONAL, GPS_CONTROL, METHODS, method_of
from photocost.core.hdr import hdr_uniform
from photocost.core.job import Job
from photocost.core.limits import limit_warnings
from photocost.core.model import evaluate
from photocost.core.montecarlo import monte_carlo, trial_table
from photocost.core.uncertainty import model_error_budget
from photocost.project.scenario import default_scenario

#: the firm's GPS inputs (templates/gps_control_2024.toml's kind of numbers), and their sigmas
GPS = {"GSPD": 4.0, "CGSD": 1500.0, "CGR": 200.0, "GPRO": 0.25, "FHPD": 4.0}
GPS_SIGMA = {"GSPD": 1.0, "CGSD": 300.0, "CGR": 50.0, "GPRO": 0.1, "FHPD": 1.0}


def _paper() -> tuple[dict, dict]:
    ada = default_scenario()
    return ada.values(), ada.sigmas()


def _job(method: str, points: float | None = None) -> Job:
    """Ada County's inputs with ``method``'s inputs stated (NGPS its default unless given)."""
    values, sigmas = _paper()
    if method == CONVENTIONAL:
        return Job(values, sigmas)
    default = 6.0 if method == GPS_CONTROL else 0.0
    extra = {"NGPS": default if points is None else points, **GPS, "ATC": 0.25}
    spread = {"NGPS": 0.0, **GPS_SIGMA, "ATC": 0.10}
    symbols = METHODS[method]
    values.update({s: extra[s] for s in symbols})
    sigmas.update({s: spread[s] for s in symbols})
    return Job(values, sigmas)


def _same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k], equal_nan=True) for k in a)


def test_the_methods_inputs_follow_the_block_s_sides_in_the_catalogue():
    assert [s.symbol for s in GPS_INPUTS] == ["NGPS", "GSPD", "CGSD", "CGR", "GPRO", "FHPD", "ATC"]
    assert [variable(s.symbol) for s in GPS_INPUTS] == list(range(40, 47))
    assert set(METHODS[GPS_CONTROL]) < set(METHODS[AIRBORNE]) and METHODS[CONVENTIONAL] == ()
    assert method_of(_job(GPS_CONTROL).values) == GPS_CONTROL
    assert method_of(_job(AIRBORNE).values) == AIRBORNE
    assert method_of(_paper()[0]) == CONVENTIONAL


def test_gps_ground_control_is_the_paper_on_six_points_plus_its_survey_by_hand():
    x = _job(GPS_CONTROL).values
    gps = evaluate(x)
    # the paper's model on the same job with its stations tied to six points, not NSI's 17
    six = evaluate({**{s: x[s] for s in INPUT_SYMBOLS}, "NSI": 6.0})
    for symbol in ("NS", "PPLC", "CFT", "TPHC", "TD", "NCREW"):
        assert gps[symbol] == six[symbol], symbol
    # [G1]-[G7] by hand, into the paper's tasks: 6 points at 4 a day; TCHP by [7]
    days = 6 / 4
    tchp = 0.621 * x["FCPG"] / x["TMPG"] + x["CPKM"]
    assert (gps["GSD"], gps["FD"], gps["NC"]) == (1.5, 0.0, 6.0)
    vehicle = days * (x["TRPD"] + 2 * x["DGT"] * tchp)  # targeting's transportation
    receivers = 2 * 200 * days  # targeting's equipment
    crew = days * 1500  # targeting's labour
    processing = days * 0.25 * x["CPOP"]  # measurement, reduction and adjustment
    assert gps["TPTTC"] == pytest.approx(six["TPTTC"] + vehicle, rel=1e-14)
    assert gps["TPTEC"] == pytest.approx(six["TPTEC"] + receivers, rel=1e-14)
    assert gps["TPTLC"] == pytest.approx(six["TPTLC"] + crew, rel=1e-14)
    assert gps["PMRAC"] == pytest.approx(six["PMRAC"] + processing, rel=1e-14)
    added = vehicle + receivers + crew + processing
    assert gps["TPCOST"] == pytest.approx(six["TPCOST"] + added, rel=1e-14)


def test_airborne_gps_ties_the_block_to_no_ground_control_and_cuts_triangulation():
    x = _job(AIRBORNE).values
    air = evaluate(x)
    none = evaluate({**{s: x[s] for s in INPUT_SYMBOLS}, "NSI": 0.0})  # the paper on NS = NSJ
    assert air["NS"] == x["NSJ"] and air["GSD"] == 0.0
    # the flight days: the hours [6] flies (its cost over the aircraft's hourly rate), 4 a day
    days = none["CFT"] / x["CAH"] / 4
    assert air["FD"] == pytest.approx(days, rel=1e-12)
    assert air["TPHC"] == pytest.approx(none["TPHC"] + 2 * 200 * days, rel=1e-12)  # receivers
    processing = days * 0.25 * x["CPOP"]
    assert air["PMRAC"] == pytest.approx(0.75 * none["PMRAC"] + processing, rel=1e-12)  # ATC
    assert air["TPTTC"] == none["TPTTC"] and air["TPTLC"] == none["TPTLC"]  # no GPS survey
    rest = none["TPCOST"] - 0.25 * none["PMRAC"]
    assert air["TPCOST"] == pytest.approx(rest + 2 * 200 * days + processing, rel=1e-12)


def test_the_conventional_method_is_the_paper_to_the_last_bit():
    values, sigmas = _paper()
    job = _job(CONVENTIONAL)
    assert _same(evaluate(job.values), evaluate(values))
    assert "NC" not in evaluate(values)  # the paper's outputs, none added
    paper = model_error_budget(values, sigmas)
    assert model_error_budget(job.values, job.sigmas) == paper
    assert monte_carlo(job, 2000).sd == monte_carlo(Job(values, sigmas), 2000).sd


def test_each_method_input_s_partial_is_its_derivative_two_ways():
    job = _job(AIRBORNE, points=3.0)  # a few GPS points too, so the survey inputs move it
    x = dict(job.values)
    budget = model_error_budget(x, job.sigmas)
    numbers = {k: ufloat(v, 1.0, k) if v else v for k, v in x.items()}
    total = evaluate(numbers)["TPCOST"]
    for symbol in METHODS[AIRBORNE]:
        by_hand = total.derivatives[numbers[symbol]]
        assert budget.partials[symbol] == pytest.approx(by_hand, rel=1e-4), symbol
        assert budget.partials[symbol] != 0, symbol
    assert budget.partials["NSI"] == 0  # the block is not tied to the existing control


def test_the_linear_sigma_is_the_trials_and_the_methods_inputs_draw_their_own_variables():
    job = _job(AIRBORNE, points=3.0)
    budget = model_error_budget(job.values, job.sigmas)
    assert budget.sigma == pytest.approx(monte_carlo(job, 20_000).sd, rel=0.15)
    n, seed = 400, 3
    table, paper = trial_table(job, n, seed), trial_table(_job(CONVENTIONAL), n, seed)
    for spec in GPS_INPUTS:
        expected = [hdr_uniform(t, variable(spec.symbol), seed) for t in range(1, n + 1)]
        assert np.array_equal(table.uniforms[spec.symbol], expected), spec.symbol
    for symbol in INPUT_SYMBOLS:  # stating the method moves no other draw
        assert np.array_equal(table.inputs[symbol], paper.inputs[symbol]), symbol
    assert np.all(table.outputs["NS"] == table.inputs["NSJ"] + 3.0)


def test_the_control_warnings_follow_the_method():
    x = {**_job(GPS_CONTROL, points=4.0).values, "NSI": 0.0}
    codes = {w.code: w.message for w in limit_warnings(x, evaluate(x))}
    # the paper's rule of existing control gives way to the report's count of GPS points
    assert "control" not in codes
    assert "needs 6 points" in codes["ground_control"] and "NGPS = 4" in codes["ground_control"]
    assert limit_warnings(_job(AIRBORNE).values, evaluate(_job(AIRBORNE).values)) == []
    paper = {**_paper()[0], "NSI": 0.0}
    assert {"control", "ground_control"} <= {w.code for w in limit_warnings(paper, evaluate(paper))}
