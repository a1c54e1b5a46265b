"""The model's limits of validity (spec §6) become warnings, not errors."""

from __future__ import annotations

from photocost.core.limits import limit_warnings
from photocost.core.model import evaluate


def codes(x):
    return {w.code for w in limit_warnings(x, evaluate(x))}


def test_calibration_projects_are_within_the_limits(ada, brown):
    assert codes(ada.values()) == set()
    assert codes(brown.values()) == set()


def test_too_little_existing_control(ada):
    # Ada: airbase = 0.33 · 5614.875 = 1852.9 m; perimeter 4·√A = 120,432.6 m → 65.0 airbases
    # → 13.0 points needed; 13 is enough, 12 is not
    x = ada.values()
    x["NSI"] = 13
    assert "control" not in codes(x)
    x["NSI"] = 12
    assert "control" in codes(x)


def test_flying_height_over_10000_m(ada):
    x = ada.values()
    x["AE"] = 10_001 / (75000 * 1610)  # H = 75000 · SD · AE just over 10,000 m
    assert "height" in codes(x)
    x["AE"] = 9_999 / (75000 * 1610)
    assert "height" not in codes(x)


def test_fewer_than_three_flight_lines(ada):
    # lines = 3·√A/G + 1 < 3 ⇔ √A < 2G/3; with G = 5614.875 that is A < 3743.25²
    x = ada.values()
    x["A"] = 3743.0**2
    assert "flight_lines" in codes(x)
    x["A"] = 3744.0**2
    assert "flight_lines" not in codes(x)


def test_monumentation_travel_that_does_not_fit_the_day(brown):
    # one monument (TSM = 1 h) fits while the day left after driving, 8 − 2·DGT/50, is ≥ 1 h:
    # up to DGT = 175 km (N = 1 station a day there); beyond, fewer than one
    x = brown.values()
    x["DGT"] = 174
    assert "monument_day" not in codes(x)
    x["DGT"] = 176
    assert evaluate(x)["N"] < 1 < evaluate({**x, "DGT": 174})["N"]
    warnings = limit_warnings(x, evaluate(x))
    assert [w.code for w in warnings] == ["monument_day"]
    assert "8-hour day" in warnings[0].message
    x["TSM"] = 0  # no monumentation: no monumentation travel
    assert "monument_day" not in codes(x)
