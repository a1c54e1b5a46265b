"""Every trial counts (issue 42): the formula twins of the Monte Carlo's counted statistics
(:func:`~photocost.core.montecarlo.counted_percentile`, ``share_at_most``, ``share_above``).

A trial the model cannot price (its monument day broken, the Risk sheet says which) counts as
costing more than every priced one: the percentiles, the shares and the interval's order
statistics are over the trials counted, the priced and the unpriced, and a percentile that
falls among the unpriced is ``#N/A`` (the reference's infinity): the bid cannot be priced
there. With every trial priced each formula is the paper's classic one (PERCENTILE, COUNTIF
over the kept trials), chosen by an IF on the unpriced count, so the default workbook computes
what it always did.
"""

from __future__ import annotations

import math
from typing import Any

from . import layout as L
from .cached_values import NOT_AVAILABLE

__all__ = ["COUNTED", "PRICED", "UNPRICED", "counted_percentile", "ranked", "share_above",
           "share_at_most", "shown"]  # fmt: skip

#: the priced trials' TPCOST (a name over the Trials sheet), how many there are, how many the
#: model cannot price, and the trials counted: each as any sheet refers to it
KEPT = L.TRIAL_COST_NAME
PRICED = f"{L.RISK}!{L.absolute(L.RISK_KEPT_CELL)}"
UNPRICED = f"{L.RISK}!{L.absolute(L.RISK_EXCLUDED_CELL)}"
COUNTED = f"({PRICED}+{UNPRICED})"


def shown(value: float) -> Any:
    """The reference's counted outcome as its formula shows it: #N/A for the infinity of a
    percentile among the unpriced trials."""
    return NOT_AVAILABLE if math.isinf(value) else value


def ranked(rank: str) -> str:
    """The counted outcome at ``rank`` (1 to the trials counted): a priced one, or ``#N/A``
    among the unpriced."""
    return f"IF({rank}>{PRICED},NA(),SMALL({KEPT},{rank}))"


def counted_percentile(p: str) -> str:
    """Percentile ``p`` (0-1) of the counted trials, interpolated as PERCENTILE does at rank
    (n − 1)·p from 0 (PERCENTILE itself when every trial is priced)."""
    rank = f"(({COUNTED}-1)*{p})"
    below = f"INT({rank})"
    share = f"({rank}-{below})"
    low, high = ranked(f"{below}+1"), ranked(f"{below}+2")
    interpolated = f"IF({share}=0,{low},{low}+{share}*({high}-{low}))"
    return f"IF({UNPRICED}=0,PERCENTILE({KEPT},{p}),{interpolated})"


def share_at_most(amount: str) -> str:
    """The share of the counted trials at or below ``amount`` (an unpriced one never is);
    #N/A for an amount that is (an unpriced percentile: COUNTIF would count it as 0)."""
    return f'IF(ISNUMBER({amount}),COUNTIF({KEPT},"<="&{amount})/{COUNTED},NA())'


def share_above(amount: str) -> str:
    """The share of the counted trials above ``amount``, the unpriced ones all of them."""
    return f'IF(ISNUMBER({amount}),(COUNTIF({KEPT},">"&{amount})+{UNPRICED})/{COUNTED},NA())'
