"""The reference model against the paper, the spec and hand calculation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from photocost.core.catalogue import INPUT_SYMBOLS, OUTPUT_SYMBOLS
from photocost.core.model import evaluate
from photocost.core.uncertainty import model_error_budget

from ..conftest import random_inputs

# The paper's computed results (Crossfield 1985, spec §7).
PAPER_ADA_COST, PAPER_ADA_SIGMA = 126_500, 15_800
PAPER_BROWN_COST = 513_000
# The spec's independent implementation of §3-§4, printed to the dollar.
SPEC_ADA = (127_754, 16_623)
SPEC_BROWN = (403_633, 53_510)


def test_ada_county_against_the_paper(ada):
    out = evaluate(ada.values())
    budget = model_error_budget(ada.values(), ada.sigmas())
    assert abs(out["TPCOST"] / PAPER_ADA_COST - 1) < 0.015
    assert abs(budget.sigma / PAPER_ADA_SIGMA - 1) < 0.10


@pytest.mark.parametrize(("name", "expected"), [("ada", SPEC_ADA), ("brown", SPEC_BROWN)])
def test_spec_independent_figures(request, name, expected):
    # the spec prints whole dollars, so agreement is to the printed dollar (±0.5 $, about 4e-6
    # relative of the cost): finer than that the printed figure cannot say
    scenario = request.getfixturevalue(name)
    budget = model_error_budget(scenario.values(), scenario.sigmas())
    assert round(budget.value) == expected[0]
    assert round(budget.sigma) == expected[1]


def test_brown_is_a_known_deviation(brown):
    # spec §7: Brown is NOT reproduced (−21 %). This test pins the deviation so that a change
    # which moves Brown is noticed; it does not claim agreement with the paper.
    total = evaluate(brown.values())["TPCOST"]
    assert total / PAPER_BROWN_COST - 1 == pytest.approx(-0.213, abs=0.005)


def test_ada_county_intermediates_by_hand(ada):
    out = evaluate(ada.values())
    # [3] H = 75000 · SD · AE = 75000 · 1610 · 0.000031 = 3743.25 m
    assert out["H"] == pytest.approx(75000 * 1610 * 0.000031, rel=1e-12)
    assert out["H"] == pytest.approx(3743.25, rel=1e-12)
    # G = 1.5 · H = 5614.875 m
    assert out["G"] == pytest.approx(5614.875, rel=1e-12)
    # [4] NPPC = (3·√A/G + 1)²; √906,500,000 = 30,108.138... ; 3·30,108.138/5614.875 = 16.0866
    #     → (17.0866)² = 291.95
    assert out["NPPC"] == pytest.approx((3 * 30_108.138 / 5614.875 + 1) ** 2, rel=1e-7)
    assert out["NPPC"] == pytest.approx(291.953, abs=1e-3)
    # [7] TCHP = 0.621 · FCPG/TMPG + CPKM = 0.621 · 1.10/8 + 0.15 = 0.0853875 + 0.15
    assert out["TCHP"] == pytest.approx(0.2353875, rel=1e-12)
    # [8] PPS = PPT · (PDT + 1) = 0.25 · 1.33 = 0.3325
    assert out["PPS"] == pytest.approx(0.3325, rel=1e-12)
    # [9] PDS = PDT · (1 − PPT) − PPT + 1 = 0.33 · 0.75 − 0.25 + 1 = 0.2475 + 0.75 = 0.9975
    assert out["PDS"] == pytest.approx(0.9975, rel=1e-12)
    # [1] S = 0.150 / 3743.25 ≈ 1:24,955; [2] EE = 0.000031 · 1610 = 0.04991 m
    assert 1 / out["S"] == pytest.approx(24_955, abs=1)
    assert out["EE"] == pytest.approx(0.04991, rel=1e-12)


def test_no_monumentation_costs_nothing(ada):
    # spec §4: TSM = 0 → MD = 0, every monumentation cost zero, N undefined
    out = evaluate(ada.values())
    assert out["MD"] == 0
    assert out["TMDT"] == 0
    assert out["PMLC"] == out["PMEC"] == out["PMTC"] == 0
    assert math.isnan(out["N"])


def test_brown_monumentation_by_hand(brown):
    out = evaluate(brown.values())
    # [23] MD = NSJ(TSM + SD/(1000R)) / (8 − 2·DGT/R + SD/(1000R))
    #         = 2600 (1 + 800/50000) / (8 − 20/50 + 800/50000) = 2600 · 1.016 / 7.616
    assert out["MD"] == pytest.approx(2600 * 1.016 / 7.616, rel=1e-12)
    # [21] N = NSJ / MD = 7.616 / 1.016
    assert out["N"] == pytest.approx(7.616 / 1.016, rel=1e-12)
    # [24] TMDT = MD · (2·DGT + (N − 1)·SD/1000)   (Table 1's form, spec §4)
    md, n = out["MD"], out["N"]
    assert out["TMDT"] == pytest.approx(md * (2 * 10 + (n - 1) * 0.8), rel=1e-12)
    # [26] PMEC = SMEC·MD + CMM·NSJ = 5·MD + 20·2600
    assert out["PMEC"] == pytest.approx(5 * md + 52_000, rel=1e-12)


def test_totals_are_the_sums_of_their_parts(ada, brown):
    for scenario in (ada, brown):
        o = evaluate(scenario.values())
        assert o["TPTC"] == pytest.approx(o["CFT"] + o["PMTC"] + o["TPTTC"], rel=1e-14)
        assert o["TPLC"] == pytest.approx(o["PMRAC"] + o["PPLC"] + o["PMLC"] + o["TPTLC"])
        assert o["TPEC"] == pytest.approx(o["TPHC"] + o["PMEC"] + o["TPTEC"], rel=1e-14)
        assert o["TPCOST"] == pytest.approx(o["TPTC"] + o["TPLC"] + o["TPEC"], rel=1e-14)


def test_tlm_has_no_effect(ada):
    x = ada.values()
    base = evaluate(x)["TPCOST"]
    x["TLM"] *= 100
    assert evaluate(x)["TPCOST"] == pytest.approx(base, rel=1e-9)


def test_outputs_are_named_and_ordered_as_the_catalogue(ada):
    assert tuple(evaluate(ada.values())) == OUTPUT_SYMBOLS


def test_arrays_evaluate_element_wise(ada, brown):
    rng = np.random.default_rng(7)
    vectors = [random_inputs(rng, ada.values()) for _ in range(20)]
    vectors += [ada.values(), brown.values()]
    arrays = {s: np.array([v[s] for v in vectors]) for s in INPUT_SYMBOLS}
    together = evaluate(arrays)
    for i, v in enumerate(vectors):
        alone = evaluate(v)
        for key in OUTPUT_SYMBOLS:
            if math.isnan(alone[key]):
                assert np.isnan(together[key][i]), key
            else:
                assert together[key][i] == pytest.approx(alone[key], rel=1e-12), key


def test_error_budget_of_an_intermediate(ada):
    # PMRAC is linear in CPOP: ∂PMRAC/∂CPOP = PMRAC/CPOP, so CPOP's term is (PMRAC·0.2/180·20)²...
    x, s = ada.values(), ada.sigmas()
    budget = model_error_budget(x, s, "PMRAC")
    pmrac = evaluate(x)["PMRAC"]
    assert budget.value == pmrac
    assert budget.partials["CPOP"] == pytest.approx(pmrac / 180, rel=1e-8)
    # ... and in (PFAF + 1): ∂PMRAC/∂PFAF = PMRAC/(PFAF + 1)
    assert budget.partials["PFAF"] == pytest.approx(pmrac / 2.19, rel=1e-8)
    # inputs PMRAC does not depend on have zero partials
    for symbol in ("CAH", "DAC", "TRPD", "CCD", "TSM", "DCTC"):
        assert budget.partials[symbol] == 0, symbol
    assert budget.sigma < model_error_budget(x, s).sigma
