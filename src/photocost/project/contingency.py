"""A bid's markups on an estimate: the contingency, on its basis, then overhead and profit.

The contingency is the Monte Carlo percentile of TPCOST less TPCOST (the default), or z·sigma
(the normal approximation's percentile, or a number of sigmas); overhead is a rate on direct
cost plus contingency, profit a rate on all of that:

    bid = (TPCOST + contingency) · (1 + overhead) · (1 + profit)
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any, NamedTuple

from ..core.errors import PhotocostError
from ..core.limits import MONUMENT_DAY_RULE
from ..core.montecarlo import MonteCarloResult
from ..core.precision import CONFIDENCE, interval_ranks, trials_for
from .bid_terms import BidTerms
from .estimate import Estimate

__all__ = [
    "Markups",
    "RiskAnswers",
    "UnpricedError",
    "answers_json",
    "contingency",
    "coverage",
    "markups",
    "percentile_precision",
    "require_priced",
    "risk_answers",
    "terms_of",
]


class Markups(NamedTuple):
    contingency: float
    overhead: float
    profit: float


def contingency(est: Estimate, terms: BidTerms) -> float:
    """The contingency over the direct cost, on the terms' basis.

    The Monte Carlo basis needs the estimate's Monte Carlo (the bid's, like the Risk sheet's,
    runs :data:`~photocost.core.montecarlo.DEFAULT_TRIALS` trials).
    """
    return est.once(("contingency", terms), lambda: _contingency(est, terms))


def _contingency(est: Estimate, terms: BidTerms) -> float:
    if terms.contingency_mode != "montecarlo":
        return terms.z * est.sigma
    mc = est.monte_carlo
    if mc is None:
        raise ValueError("a Monte Carlo contingency needs an estimate with Monte Carlo trials")
    at = mc.percentile(terms.contingency_percentile)
    if math.isinf(at):
        raise UnpricedError(terms.contingency_percentile, mc.excluded, mc.counted)
    return at - est.total


class UnpricedError(PhotocostError):
    """The bid's percentile falls among the trials the model cannot price, so no contingency
    covers it (issue 42: such a trial costs more than every priced one); or, ``percentile``
    None, fewer than two trials are priced, too few for the trials' mean, sd and histogram."""

    def __init__(self, percentile: float | None, unpriced: int, counted: int) -> None:
        self.percentile, self.unpriced, self.counted = percentile, unpriced, counted
        super().__init__(self.message)

    @property
    def message(self) -> str:
        share = f"{self.unpriced:,} of the {self.counted:,} trials "
        share += f"({100 * self.unpriced / self.counted:.1f} %) are jobs the model cannot price "
        share += f"({MONUMENT_DAY_RULE})"
        remedy = "a job whose crew reaches the site and sets a monument within the day"
        if self.percentile is None:
            return (
                f"the trials cannot be summarised: {share}, and their mean, sd and histogram "
                f"need two priced trials: price {remedy}"
            )
        return (
            f"the bid's P{self.percentile:g} cannot be priced: {share}, each costing more than "
            f"any priced one, and the percentile falls among them: price a lower percentile, "
            f"or {remedy}"
        )


def require_priced(mc: MonteCarloResult) -> None:
    """Two priced trials at least, as the trials' mean, sd and histogram need."""
    if mc.kept < 2:
        raise UnpricedError(None, mc.excluded, mc.counted)


def coverage(est: Estimate, terms: BidTerms) -> float | None:
    """The share of the simulated outcomes the direct cost plus contingency covers."""
    return est.once(("coverage", terms), lambda: _coverage(est, terms))


def _coverage(est: Estimate, terms: BidTerms) -> float | None:
    if est.monte_carlo is None:
        return None
    return est.monte_carlo.share_at_most(est.total + contingency(est, terms))


def markups(est: Estimate, terms: BidTerms) -> Markups:
    """The contingency, overhead and profit of a bid on ``est``."""
    return est.once(("markups", terms), lambda: _markups(est, terms))


def _markups(est: Estimate, terms: BidTerms) -> Markups:
    reserve = contingency(est, terms)
    overhead = terms.overhead * (est.total + reserve)
    profit = terms.profit * (est.total + reserve + overhead)
    return Markups(reserve, overhead, profit)


def terms_of(est: Estimate) -> BidTerms:
    """The estimate's bid terms as its bid can apply them: without trials, a Monte Carlo
    contingency is the normal approximation's at the same percentile."""
    return est.once("terms", lambda: _terms_of(est))


def _terms_of(est: Estimate) -> BidTerms:
    terms = est.scenario.bid
    if est.monte_carlo is None and terms.contingency_mode == "montecarlo":
        return replace(terms, contingency_mode="normal")
    return terms


class RiskAnswers(NamedTuple):
    """What an estimator asks of the trials at the bid's price (docs/model.md, "At the bid's
    price"): the job loses money when its direct cost plus the overhead on it (the bid's rate)
    is above the price before tax, i.e. when the direct cost is above the break-even."""

    priced: float  # the direct cost the bid prices: TPCOST + contingency
    exceeds: float  # the share of the trials whose direct cost is above it
    price: float  # the bid before tax
    break_even: float  # price / (1 + overhead): the direct cost the price just covers
    loses: float  # the share of the trials above the break-even
    margin: float  # price − (1 + overhead) · the trials' mean direct cost
    low: float  # the 95 % interval of the bid's percentile (the Pricing sheet's) from the trials
    high: float
    trials_needed: int  # the trials for an interval of about ± 1 point of probability


def risk_answers(est: Estimate, terms: BidTerms) -> RiskAnswers:
    """The answers on ``est``'s Monte Carlo (which it needs) under ``terms``."""
    return est.once(("risk_answers", terms), lambda: _risk_answers(est, terms))


def _risk_answers(est: Estimate, terms: BidTerms) -> RiskAnswers:
    mc = est.monte_carlo
    if mc is None:
        raise ValueError("the chance of loss needs an estimate with Monte Carlo trials")
    marks = markups(est, terms)
    priced = est.total + marks.contingency
    price = priced + marks.overhead + marks.profit
    break_even = price / (1 + terms.overhead)
    p = terms.contingency_percentile / 100
    low, high, needed = percentile_precision(mc, p)
    return RiskAnswers(
        priced,
        mc.share_above(priced),
        price,
        break_even,
        mc.share_above(break_even),
        price - (1 + terms.overhead) * float(mc.outcomes.mean()) if mc.kept else math.nan,
        low,
        high,
        needed,
    )


def percentile_precision(mc: MonteCarloResult, p: float) -> tuple[float, float, int]:
    """Percentile ``p`` (0-1)'s 95 % interval from the counted trials' order statistics (an
    end among the unpriced infinite) and the trials for ± 1 point: known whatever the price."""
    low, high = (_counted(mc, rank) for rank in interval_ranks(mc.counted, p))
    return low, high, trials_for(p)


def _counted(mc: MonteCarloResult, rank: int) -> float:
    """The outcome at ``rank`` (1 to the counted trials) of the counted outcomes: a priced
    one, or infinite among the trials the model cannot price (they cost more than any)."""
    return float(mc.outcomes[rank - 1]) if rank <= mc.kept else math.inf


def answers_json(est: Estimate) -> dict[str, Any]:
    """What the text says at the bid's price and of the percentile's precision, for
    ``estimate --json`` beside :meth:`Estimate.to_json` (issue 42, item 3): the same answers,
    from :func:`risk_answers`; none, and why, when the bid's percentile cannot be priced."""
    terms = est.scenario.bid
    try:
        a = risk_answers(est, terms)
    except UnpricedError as error:
        return {"at_bid_price": None, "percentile_interval": None, "unpriced": error.message}
    return {
        "at_bid_price": {
            "price_before_tax": _finite(a.price),
            "basis": terms.contingency_words,
            "overhead": terms.overhead,
            "profit": terms.profit,
            "priced_direct_cost": _finite(a.priced),
            "exceeds": a.exceeds,
            "break_even": _finite(a.break_even),
            "loses": a.loses,
            "expected_margin": _finite(a.margin),
            "trials": est.monte_carlo.n,  # type: ignore[union-attr]
        },
        "percentile_interval": {
            "percentile": terms.contingency_percentile,
            "low": _finite(a.low),
            "high": _finite(a.high),
            "confidence": CONFIDENCE,
            "from": "the trials' order statistics (distribution-free)",
            "trials_for_one_point": a.trials_needed,
        },
    }


def _finite(value: float) -> float | None:
    """A JSON number: none (``null``) for an interval's end among the unpriced trials."""
    return value if math.isfinite(value) else None
