"""A bid's markups on an estimate: the contingency, on its basis, then overhead and profit.

The contingency is the Monte Carlo percentile of TPCOST less TPCOST (the default), or z·sigma
(the normal approximation's percentile, or a number of sigmas); overhead is a rate on direct
cost plus contingency, profit a rate on all of that:

    bid = (TPCOST + contingency) · (1 + overhead) · (1 + profit)
"""

from __future__ import annotations

from dataclasses import replace
from typing import NamedTuple

from .bid_terms import BidTerms
from .estimate import Estimate

__all__ = ["Markups", "contingency", "coverage", "markups", "terms_of"]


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
