"""The one comparison of workbook cells with the Python reference, for verify and the harness.

Where the workbook keeps its results comes from the layout; what they must be comes from an
:class:`~photocost.project.estimate.Estimate` of the same inputs. Each expected cell carries
the scale of its tolerance: its own size, except for shares, which are parts of 100 %.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from statistics import NormalDist
from typing import Any, NamedTuple

from ...boundary.recalc import Ref
from ...project.client_prices import client_bid
from ...project.contingency import (
    RiskAnswers,
    UnpricedError,
    coverage,
    markups,
    percentile_precision,
    risk_answers,
)
from ...project.estimate import Estimate
from ...workbook import layout as L

__all__ = [
    "RESULT_REFS",
    "RISK_RESULT_REFS",
    "RTOL",
    "Expected",
    "differences",
    "reference_cells",
    "relative",
    "risk_cells",
]

#: relative tolerance of a recomputed result against the reference
RTOL = 1e-9
#: a share's tolerance is relative to the whole (100 %), so noise on a share of 1e-20 % passes
SHARE_SCALE = 100.0

#: every result cell compared: the outputs, sigma, each input's share, each validity flag
RESULT_REFS: list[Ref] = [
    *L.OUTPUT_REFS.values(),
    L.SIGMA_CELL,
    *L.SHARE_REFS.values(),
    *L.FLAG_REFS.values(),
]


#: the cells that depend on the Monte Carlo trials: the Risk sheet's statistics and the bid
BID_REFS = {
    "bid contingency": (L.PRICING, L.AMOUNT_COL(L.CONTINGENCY_ROW)),
    "share of the trials the bid's contingency covers": (
        L.PRICING,
        L.SETTING_COL(L.CONTINGENCY_ROW),
    ),
    "bid total": L.BID_TOTAL_REF,
    "the client's total with tax": L.BID_PAYABLE_REF,
}
RISK_RESULT_REFS: list[Ref] = [*L.RISK_REFS.values(), *BID_REFS.values()]


class Expected(NamedTuple):
    """What the reference says one cell must hold: a label, the value, its tolerance's scale."""

    label: str
    value: float | None  # None: the cell is blank (an undefined output)
    scale: float


def reference_cells(estimate: Estimate) -> dict[Ref, Expected]:
    """Every result cell of the workbook and what the reference gives for it."""
    want: dict[Ref, Expected] = {}
    for symbol, ref in L.OUTPUT_REFS.items():
        v = float(estimate.outputs[symbol])
        want[ref] = Expected(
            symbol, None if math.isnan(v) else v, abs(v) if math.isfinite(v) else 0.0
        )
    sigma = estimate.budget.sigma
    want[L.SIGMA_CELL] = Expected("sigma of TPCOST", sigma, abs(sigma))
    for symbol, ref in L.SHARE_REFS.items():
        share = estimate.budget.shares[symbol]
        want[ref] = Expected(f"share of {symbol}", share, max(abs(share), SHARE_SCALE))
    if estimate.priced_budget is not None:  # the Calibration sheet's
        for key, value in (("CTPCOST", estimate.total), ("sigma", estimate.sigma)):
            label = "CTPCOST" if key == "CTPCOST" else "sigma of CTPCOST"
            ref = (L.CALIBRATION, L.CAL_TOTAL_COL(L.CAL_TOTAL_ROWS[key]))
            want[ref] = Expected(label, value, abs(value))
        shares = estimate.priced_budget.shares
        for k, factor in enumerate(estimate.scenario.calibration.factors):  # type: ignore[union-attr]
            ref = (L.CALIBRATION, L.CAL_COLUMNS.share(L.cal_factor_row(k)))
            share = shares[factor.symbol]
            want[ref] = Expected(f"share of {factor.symbol}", share, max(share, SHARE_SCALE))
    codes = {w.code for w in estimate.warnings}
    for code, ref in L.FLAG_REFS.items():
        want[ref] = Expected(f"validity check {code}", 1.0 if code in codes else 0.0, 1.0)
    return want


def relative(got: Any, want: float | None, scale: float) -> float:
    """The relative difference of a cell from the reference (inf when one is not a number;
    the reference may be a recomputation's text, an engine's error)."""
    if isinstance(want, float) and math.isinf(want) and str(got).strip().upper() == "#N/A":
        return 0.0  # among the trials the model cannot price: NA() in the workbook (counted)
    if want is None or got is None or isinstance(got, str) or not isinstance(want, (int, float)):
        return 0.0 if got == want or (want is None and got in (None, "")) else math.inf
    if isinstance(got, bool) or not isinstance(got, (int, float)):
        return math.inf
    if scale == 0:
        return 0.0 if got == want else math.inf
    return abs(got - want) / scale


def differences(actual: Mapping[Ref, Any], want: Mapping[Ref, Expected]) -> dict[Ref, float]:
    """Each compared cell's relative difference from the reference."""
    return {ref: relative(actual.get(ref), e.value, e.scale) for ref, e in want.items()}


def risk_cells(estimate: Estimate, chosen_percentile: float) -> dict[Ref, Expected]:
    """The Risk sheet's statistics and the bid's cells, from the estimate's Monte Carlo.

    ``chosen_percentile`` is the Risk sheet's percentile of the user's choice.
    """
    mc = estimate.monte_carlo
    if mc is None:
        raise ValueError("the Risk sheet's reference needs an estimate with Monte Carlo trials")
    normal_p80 = estimate.total + NormalDist().inv_cdf(0.8) * estimate.sigma
    values = {
        "excluded trials": (float(mc.excluded), 1.0),
        "trials kept": (float(mc.kept), 1.0),
        "Monte Carlo mean": (mc.mean, abs(mc.mean)),
        "Monte Carlo sd": (mc.sd, abs(mc.sd)),
        **{
            f"Monte Carlo {s}": (mc.percentile(float(s[1:])), abs(mc.mean))
            for s in L.RISK_STATS[2:]
        },
        "Monte Carlo at the chosen percentile": (mc.percentile(chosen_percentile), abs(mc.mean)),
        "share covered by the normal P80": (mc.share_at_most(normal_p80), 1.0),
    }
    terms = estimate.scenario.bid
    try:
        values.update(_priced(estimate, terms))
    except UnpricedError:  # the bid's percentile among the unpriced trials: no price, #N/A
        precision = ("low", "high", "trials_needed")
        priced = ("bid contingency", "share of the trials the bid's contingency covers",
                  "bid total", "the client's total with tax",
                  *(f"at the bid's price: {key}" for key in RiskAnswers._fields
                    if key not in precision))  # fmt: skip
        values.update({label: (math.inf, 1.0) for label in priced})
        known = percentile_precision(mc, terms.contingency_percentile / 100)
        for key, value in zip(precision, known, strict=True):
            values[f"at the bid's price: {key}"] = (float(value), abs(mc.mean))
    refs = {**L.RISK_REFS, **BID_REFS}
    return {refs[label]: Expected(label, v, scale) for label, (v, scale) in values.items()}


def _priced(estimate: Estimate, terms: Any) -> dict[str, tuple[float, float]]:
    """The bid's cells the trials price: its contingency, coverage, totals and the answers at
    its price (UnpricedError when its percentile falls among the unpriced trials)."""
    reserve, overhead, profit = markups(estimate, terms)
    total = estimate.total + reserve + overhead + profit
    payable = client_bid(estimate, terms).total
    values = {
        "bid contingency": (reserve, abs(estimate.total)),
        "share of the trials the bid's contingency covers": (coverage(estimate, terms), 1.0),
        "bid total": (total, abs(total)),
        "the client's total with tax": (payable, abs(payable)),
    }
    for key, value in risk_answers(estimate, terms)._asdict().items():
        share = key in ("exceeds", "loses")
        values[f"at the bid's price: {key}"] = (float(value), 1.0 if share else abs(total))
    return values
