"""The tornado: each input alone at either end of its 1-sigma band, the model re-evaluated."""

from __future__ import annotations

import math
from statistics import NormalDist

import pytest

from photocost.core.job import Job
from photocost.core.model import evaluate
from photocost.core.tornado import band, ranked, tornado


def test_away_from_a_bound_the_band_is_value_plus_and_minus_sigma(ada):
    # ROP = 1,500 ± 200 pointings a day is nowhere near 0: the band is 1,300 to 1,700
    low, high = band("ROP", 1500.0, 200.0)
    assert low == pytest.approx(1300.0, rel=1e-12)
    assert high == pytest.approx(1700.0, rel=1e-12)
    assert band("ROP", 1500.0, 0.0) == (1500.0, 1500.0)


def test_near_a_bound_the_band_stays_inside_the_range():
    # a fraction of 0.05 ± 0.1: value − sigma would be −0.05; the truncated normal's 15.9th
    # percentile is the quantile of the share of its mass inside 0-1, computed here by hand
    n = NormalDist(0.05, 0.1)
    lo, hi = n.cdf(0.0), n.cdf(1.0)
    want = n.inv_cdf(lo + NormalDist().cdf(-1) * (hi - lo))
    low, high = band("PPT", 0.05, 0.1)
    assert 0 < low < 0.05 < high < 1
    assert low == pytest.approx(want, rel=1e-9)


def test_each_swing_is_the_model_at_the_band_ends(ada):
    values, sigmas = ada.values(), ada.sigmas()
    swings = {s.symbol: s for s in tornado(Job(values, sigmas))}
    rop = swings["ROP"]
    assert rop.low == pytest.approx(evaluate({**values, "ROP": 1300.0})["TPCOST"], rel=1e-12)
    assert rop.high == pytest.approx(evaluate({**values, "ROP": 1700.0})["TPCOST"], rel=1e-12)
    # CPOP enters TPCOST linearly: both sides swing alike; ROP divides, so its low side is
    # further from TPCOST than its high side
    total = evaluate(values)["TPCOST"]
    cpop = swings["CPOP"]
    assert cpop.high - total == pytest.approx(total - cpop.low, rel=1e-9)
    assert rop.low - total > total - rop.high > 0
    assert swings["TSM"].swing == 0  # no sigma: no swing


def test_largest_swing_first(ada):
    order = ranked(tornado(ada.job))
    assert [s.swing for s in order] == sorted((s.swing for s in order), reverse=True)
    assert order[0].symbol == "ROP"
    assert all(math.isfinite(s.low) and math.isfinite(s.high) for s in order)
