"""A bid's markups on an estimate: the contingency, on its basis, then overhead and profit.

The contingency is the Monte Carlo percentile of TPCOST less TPCOST (the default), or z·sigma
(the normal approximation's percentile, or a number of sigmas); overhead is a rate on direct
cost plus contingency, profit a rate on all of that:

    bid = (TPCOST + contingency) · (1 + overhead) · (1 + profit)
"""

from __future__ import annotations

from dataclasses import replace
from typing import NamedTuple

import numpy as np

from ..core.precision import interval, trials_for
from .bid_terms import BidTerms
from .estimate import Estimate

__all__ = [
    "Markups",
    "RiskAnswers",
    "contingency",
    "coverage",
    "markups",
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
    if terms.contingency_mode != "montecarlo":
        return terms.z * est.sigma
    if est.monte_carlo is None:
        raise ValueError("a Monte Carlo contingency needs an estimate with Monte Carlo trials")
    return est.monte_carlo.percentile(terms.contingency_percentile) - est.total


def coverage(est: Estimate, terms: BidTerms) -> float | None:
    """The share of the simulated outcomes the direct cost plus contingency covers."""
    if est.monte_carlo is None:
        return None
    return est.monte_carlo.share_at_most(est.total + contingency(est, terms))


def markups(est: Estimate, terms: BidTerms) -> Markups:
    """The contingency, overhead and profit of a bid on ``est``."""
    reserve = contingency(est, terms)
    overhead = terms.overhead * (est.total + reserve)
    profit = terms.profit * (est.total + reserve + overhead)
    return Markups(reserve, overhead, profit)


def terms_of(est: Estimate) -> BidTerms:
    """The estimate's bid terms as its bid can apply them: without trials, a Monte Carlo
    contingency is the normal approximation's at the same percentile."""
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
    mc = est.monte_carlo
    if mc is None:
        raise ValueError("the chance of loss needs an estimate with Monte Carlo trials")
    marks = markups(est, terms)
    priced = est.total + marks.contingency
    price = priced + marks.overhead + marks.profit
    break_even = price / (1 + terms.overhead)
    p = terms.contingency_percentile / 100
    low, high = interval(mc.outcomes, p)
    return RiskAnswers(
        priced,
        _share_above(mc.outcomes, priced),
        price,
        break_even,
        _share_above(mc.outcomes, break_even),
        price - (1 + terms.overhead) * float(mc.outcomes.mean()),
        low,
        high,
        trials_for(p),
    )


def _share_above(outcomes: np.ndarray, amount: float) -> float:
    """The share of the sorted outcomes above ``amount`` (COUNTIF(…, ">"&amount) / n)."""
    above = outcomes.size - int(np.searchsorted(outcomes, amount, side="right"))
    return above / outcomes.size
