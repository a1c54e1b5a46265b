"""The tornado: an output with each input, alone, at the low and the high end of its 1-sigma band.

Each uncertain input moves to the 15.9th and the 84.1st percentile of its distribution: the
normal of its value and sigma truncated to its valid range, as Monte Carlo draws it (or the
distribution the scenario names, :mod:`photocost.core.distributions`). Where the
range allows that is value − sigma and value + sigma; near a bound it stays inside the range (a
cost never goes negative, a speed never to zero). The model is re-evaluated at each point with
every other input at its value. Unlike the error routine's linear terms the two sides need not
be equal: the model is convex, so the high side usually swings further.
"""

from __future__ import annotations

from dataclasses import dataclass
from statistics import NormalDist

import numpy as np

from .catalogue import input_spec
from .distributions import NORMAL, Spread, quantile
from .job import Job
from .model import evaluate
from .montecarlo import range_mass
from .normal import inv_cdf
from .uncertainty import ranked_by

__all__ = ["BAND_HIGH", "BAND_LOW", "Swing", "band", "ranked", "tornado"]

#: the share of a normal below value − sigma and below value + sigma: the band's ends
BAND_LOW, BAND_HIGH = NormalDist().cdf(-1.0), NormalDist().cdf(1.0)


@dataclass(frozen=True)
class Swing:
    """One input's band and the output at either end of it."""

    symbol: str
    low_input: float
    high_input: float
    low: float
    high: float

    @property
    def swing(self) -> float:
        return abs(self.high - self.low)


def band(symbol: str, value: float, sigma: float, spread: Spread = NORMAL) -> tuple[float, float]:
    """The input's 15.9th and 84.1st percentiles (``value`` itself without a sigma)."""
    if sigma == 0:
        return value, value
    lo, hi = range_mass(symbol, value, sigma, spread)
    p = np.array([lo + BAND_LOW * (hi - lo), lo + BAND_HIGH * (hi - lo)])
    if not spread.is_normal:
        x = quantile(input_spec(symbol), value, sigma, spread, p)
        return float(x[0]), float(x[1])
    z = inv_cdf(p)
    return float(value + sigma * z[0]), float(value + sigma * z[1])


def tornado(job: Job, output: str = "TPCOST") -> tuple[Swing, ...]:
    """Every input's swing of ``output`` on the job's block, in input order (see
    :func:`ranked` for the chart), each input's band from its distribution."""
    values, shape, swings = job.values, job.shape, []
    for symbol, value in values.items():
        low_x, high_x = band(symbol, value, job.sigmas[symbol], job.draws.spread(symbol))
        low = float(evaluate({**values, symbol: low_x}, shape)[output])
        high = float(evaluate({**values, symbol: high_x}, shape)[output])
        swings.append(Swing(symbol, low_x, high_x, low, high))
    return tuple(swings)


#: swings (in the currency) closer than this are a tie in the ranking, kept in input order
SWING_TOLERANCE = 1e-6


def ranked(swings: tuple[Swing, ...]) -> list[Swing]:
    """Largest swing first; swings within :data:`SWING_TOLERANCE` keep input order."""
    return ranked_by(swings, [s.swing for s in swings], SWING_TOLERANCE)
