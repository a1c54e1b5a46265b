"""How precise a Monte Carlo percentile is: a distribution-free interval from order statistics.

Of ``n`` independent trials, the number below the true percentile ξ_p is binomial (n, p), so the
l-th and u-th smallest outcomes bracket ξ_p with probability F(u − 1) − F(l − 1), F the binomial
distribution function, whatever the distribution of the cost. With l the smallest k where
F(k) ≥ (1 − c)/2 and u − 1 the smallest where F(k) ≥ (1 + c)/2 (the spreadsheets' CRITBINOM),
the bracket holds with probability at least c. Nothing here assumes a normal cost.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import lru_cache

__all__ = ["CONFIDENCE", "binomial_quantile", "interval", "interval_ranks", "trials_for"]

#: the interval's confidence
CONFIDENCE = 0.95


@lru_cache(maxsize=256)
def binomial_quantile(n: int, p: float, q: float) -> int:
    """The smallest k with P(B ≤ k) ≥ q for B ~ binomial(n, p): Excel's CRITBINOM(n, p, q).
    Kept for each (n, p, q) asked: the Risk sheet and the bid ask the same, and at 100,000
    trials each is a sum of up to 100,000 terms."""
    if p <= 0:
        return 0
    if p >= 1:
        return n
    log_p, log_q = math.log(p), math.log1p(-p)
    base = math.lgamma(n + 1)
    total = 0.0
    for k in range(n + 1):
        total += math.exp(base - math.lgamma(k + 1) - math.lgamma(n - k + 1) + k * log_p
                          + (n - k) * log_q)  # fmt: skip
        if total >= q * (1 - 1e-12):
            return k
    return n


def interval_ranks(n: int, p: float, confidence: float = CONFIDENCE) -> tuple[int, int]:
    """The ranks (1 to n) of the smallest and the largest outcome that bracket percentile
    ``p`` (0-1) of ``n`` trials with at least ``confidence``, clamped to the trials there are."""
    low = binomial_quantile(n, p, (1 - confidence) / 2)
    high = binomial_quantile(n, p, (1 + confidence) / 2) + 1
    return max(1, low), min(n, high)


def interval(sorted_outcomes: Sequence[float], p: float) -> tuple[float, float]:
    """The outcomes at :func:`interval_ranks` of the sorted outcomes."""
    low, high = interval_ranks(len(sorted_outcomes), p)
    return float(sorted_outcomes[low - 1]), float(sorted_outcomes[high - 1])


def trials_for(p: float, points: float = 0.01, confidence: float = CONFIDENCE) -> int:
    """The trials for which the interval of percentile ``p`` spans about ± ``points`` of
    probability (P79 to P81 for P80 and 0.01), by the binomial's normal approximation."""
    z = _z(confidence)
    return math.ceil(z * z * p * (1 - p) / (points * points))


def _z(confidence: float) -> float:
    from statistics import NormalDist

    return NormalDist().inv_cdf((1 + confidence) / 2)
