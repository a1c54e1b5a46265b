"""The block's sides as inputs of their own (issue 41, item 2: the groundwork in the core).

A job may state the block's length and width (the catalogue's BLOCK_SIDES) beside the paper's
37: the area is then their product and the aspect their ratio, in the model, in each step of
the error routine and in each trial. Expected numbers: the model on A = L·W and the aspect
L/W (the block as the paper's extension lays it out), automatic differentiation
(``uncertainties``) of the smooth counts beside the routine's forward differences, the
generator's own uniforms (``core.hdr``) for the sides' draws, and the whole-count trials
against the linear sigma. Without the sides nothing moves (the other draws bit for bit).
"""

from __future__ import annotations

import numpy as np
import pytest
from uncertainties import ufloat

from photocost.core.catalogue import BLOCK_SIDES, INPUT_SYMBOLS, input_spec, variable
from photocost.core.hdr import hdr_uniform
from photocost.core.job import Job
from photocost.core.model import Shape, continuous, evaluate
from photocost.core.montecarlo import monte_carlo, trial_table
from photocost.core.sensitivity import rank_correlations
from photocost.core.tornado import tornado
from photocost.core.uncertainty import model_error_budget
from photocost.project.scenario import default_scenario

#: a corridor 20 km long and 600 m wide (two strips of Ada County's photos, 1,872 m apart)
LENGTH, WIDTH = 20_000.0, 600.0


def _job(
    sigma_l: float = 0.0, sigma_w: float = 0.0, sides: bool = True, width: float = WIDTH
) -> Job:
    """Ada County's inputs on the corridor; with ``sides`` the block's sides stated with
    these sigmas and A exact (its size uncertain through them), else A 10 % uncertain."""
    ada = default_scenario()
    values, sigmas = ada.values(), ada.sigmas()
    values["A"] = LENGTH * width
    sigmas["A"] = 0.0 if sides else 0.1 * LENGTH * width
    if sides:
        values.update(BLOCK_L=LENGTH, BLOCK_W=width)
        sigmas.update(BLOCK_L=sigma_l, BLOCK_W=sigma_w)
    return Job(values, sigmas, Shape(LENGTH / width))


def _same(a: dict, b: dict) -> bool:
    """Two model results equal to the last bit, NaN (N without monumentation) equal to NaN."""
    return a.keys() == b.keys() and all(np.array_equal(a[k], b[k], equal_nan=True) for k in a)


def test_the_sides_follow_the_paper_s_37_in_the_catalogue():
    assert [spec.symbol for spec in BLOCK_SIDES] == ["BLOCK_L", "BLOCK_W"]
    assert [variable(s) for s in INPUT_SYMBOLS] == list(range(1, 38))
    assert (variable("BLOCK_L"), variable("BLOCK_W")) == (38, 39)
    assert input_spec("BLOCK_W").unit == "m" and not input_spec("BLOCK_W").admits(0.0)
    assert "BLOCK_L" not in INPUT_SYMBOLS  # the paper's 37 stay the paper's


@pytest.mark.parametrize("whole", [True, False])
def test_with_the_sides_stated_the_model_prices_their_product_and_ratio(whole):
    job = _job(50.0, 60.0)
    shape = Shape(LENGTH / WIDTH, whole)
    stated = evaluate(job.values, shape)
    paper_inputs = {s: job.values[s] for s in INPUT_SYMBOLS}
    assert _same(stated, evaluate(paper_inputs, shape))  # the same block, to the last bit
    # four times as wide (2,400 m): a third strip of Ada County's photos, 1,872 m apart
    wider = evaluate({**job.values, "BLOCK_W": 4 * WIDTH}, shape)
    by_area = evaluate({**paper_inputs, "A": LENGTH * 4 * WIDTH}, Shape(LENGTH / WIDTH / 4, whole))
    assert _same(wider, by_area)
    assert wider["WF"] > stated["WF"] and wider["LF"] == pytest.approx(stated["LF"], rel=1e-12)


def test_the_sides_need_a_block():
    with pytest.raises(ValueError, match="need a block"):
        evaluate(_job().values, None)


def test_each_side_s_partial_is_the_smooth_counts_derivative_two_ways():
    job = _job(400.0, 60.0)
    x, sigmas = dict(job.values), job.sigmas
    budget = model_error_budget(x, sigmas, shape=job.shape)
    numbers = {k: ufloat(v, 1.0, k) if v else v for k, v in x.items()}
    total = evaluate(numbers, continuous(job.shape, x))["TPCOST"]
    for side in ("BLOCK_L", "BLOCK_W"):
        by_hand = total.derivatives[numbers[side]]
        assert budget.partials[side] == pytest.approx(by_hand, rel=2e-3), side
        assert budget.partials[side] != 0
    assert budget.partials["A"] == 0  # the area is the sides' product: A itself moves nothing
    assert budget.value == float(evaluate(x, job.shape)["TPCOST"])  # priced on whole counts


def test_a_width_alone_uncertain_gives_the_linear_sigma_the_trials_give():
    job = _job(sigma_w=60.0)
    budget = model_error_budget(job.values, job.sigmas, shape=job.shape)
    assert budget.shares["BLOCK_W"] > 0 and budget.shares["BLOCK_L"] == 0
    assert budget.sigma == pytest.approx(monte_carlo(job, 20_000).sd, rel=0.15)


def test_the_trials_draw_the_sides_from_their_own_variables():
    n, seed = 500, 1
    table = trial_table(_job(400.0, 60.0), n, seed)
    trials = np.arange(1, n + 1)
    for side, k in (("BLOCK_L", 38), ("BLOCK_W", 39)):
        expected = [hdr_uniform(int(t), k, seed) for t in trials]
        assert np.array_equal(table.uniforms[side], expected), side
    assert np.array_equal(table.inputs["A"], table.inputs["BLOCK_L"] * table.inputs["BLOCK_W"])
    assert len(set(table.inputs["A"].tolist())) == n  # each trial its own area
    found = rank_correlations(table, _job(400.0, 60.0).sigmas)
    assert not np.isnan(found["BLOCK_W"]) and not np.isnan(found["BLOCK_L"])
    assert np.isnan(found["A"])  # exact: its uncertainty is the sides'


def test_a_width_near_a_strip_s_edge_flies_either_count_of_strips():
    # 1,800 m is under one strip spacing of 1,872 m (G/3 at Ada County's SD and AE): two
    # strips; each trial flies the strips its own width needs at its own spacing (HR-342:
    # the width over the spacing, rounded up, plus one)
    job = _job(sigma_w=100.0, width=1800.0)
    table = trial_table(job, 1000)
    spacing = 1.5 * 75_000 * table.inputs["SD"] * table.inputs["AE"] / 3
    strips = np.ceil(np.round(table.inputs["BLOCK_W"] / spacing, 9)) + 1
    assert np.array_equal(table.outputs["NST"], strips)
    assert {2.0, 3.0} <= set(strips.tolist())
    assert abs(rank_correlations(table, job.sigmas)["BLOCK_W"]) > 0.05  # the width moves it


def test_stating_the_sides_moves_no_other_draw():
    stated, paper = trial_table(_job(400.0, 60.0), 300), trial_table(_job(sides=False), 300)
    for symbol in INPUT_SYMBOLS:
        assert np.array_equal(stated.uniforms[symbol], paper.uniforms[symbol]), symbol
        if symbol != "A":
            assert np.array_equal(stated.inputs[symbol], paper.inputs[symbol]), symbol
    assert set(stated.uniforms) - set(paper.uniforms) == {"BLOCK_L", "BLOCK_W"}


def test_the_tornado_moves_each_side_alone():
    swings = {s.symbol: s for s in tornado(_job(400.0, 60.0))}
    assert swings["BLOCK_W"].low_input == pytest.approx(WIDTH - 60.0)
    assert swings["BLOCK_W"].high_input == pytest.approx(WIDTH + 60.0)
    # the high end is a wider block: the cost of the block at A = 20 km × 660 m, by the model
    wider = evaluate(
        {**{s: _job().values[s] for s in INPUT_SYMBOLS}, "A": LENGTH * (WIDTH + 60.0)},
        Shape(LENGTH / (WIDTH + 60.0)),
    )["TPCOST"]
    assert swings["BLOCK_W"].high == pytest.approx(float(wider), rel=1e-9)
    assert swings["A"].swing == 0
