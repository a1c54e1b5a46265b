"""Sensitivity from the trials: each input's rank correlation with the cost over the trials.

The paper's shares (:mod:`photocost.core.uncertainty`) are linear: each input's partial times
its sigma, at the point. Over the trials, a skewed input's long side and inputs that move
together show their real weight; a rank correlation with TPCOST measures it without assuming
a line. Here it is Spearman's with each input's exact percentile in its own distribution (the
uniform that drew it, :attr:`~.montecarlo.TrialTable.percentiles`) in place of its rank among
the trials: the same in the limit, and one RANK column (TPCOST's) instead of 38 on the Trials
sheet. TPCOST's ranks are RANK's (ascending: one more than the trials below), the coefficient
CORREL's (Pearson's), over every trial (an excluded trial's cost is ranked too: a rank, not an
amount, so it cannot dominate). An input without uncertainty has none (NaN).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .montecarlo import TrialTable

__all__ = ["RANK_TOLERANCE", "by_size", "rank_correlation", "rank_correlations", "ranks"]

#: rank correlations closer than this are a tie in the ordering, kept in input order
RANK_TOLERANCE = 1e-12


def ranks(x: np.ndarray) -> np.ndarray:
    """RANK(x, x, 1) element-wise: 1 + the number of elements below each."""
    return np.searchsorted(np.sort(x), x, side="left") + 1.0


def rank_correlations(
    table: TrialTable, sigmas: Mapping[str, float], output: str = "TPCOST"
) -> dict[str, float]:
    """Each input's rank correlation with ``output`` over the table's trials, in the order of
    ``sigmas`` (the job's: the catalogue's; NaN for an input whose sigma is 0)."""
    target = ranks(table.outputs[output])
    return {
        symbol: rank_correlation(table.percentiles[symbol], target)
        if sigmas[symbol]
        else float("nan")
        for symbol in sigmas
    }


def rank_correlation(percentiles: np.ndarray, target: np.ndarray) -> float:
    """An input's rank correlation with an outcome: the correlation of its percentiles in
    its own distribution (its draws' ranks, as uniforms) with the outcome's ``ranks``; NaN
    when either does not vary."""
    spread = percentiles.std() * target.std()
    if not spread:
        return float("nan")
    return float(np.mean((percentiles - percentiles.mean()) * (target - target.mean())) / spread)


def by_size(correlations: dict[str, float]) -> list[str]:
    """The inputs, the largest rank correlation (either sign) first; those within
    :data:`RANK_TOLERANCE` in input order, those without one (constant inputs) last."""
    size = {s: abs(r) if r == r else -1.0 for s, r in correlations.items()}
    symbols = list(correlations)
    order = {
        s: sum(size[t] - size[s] > RANK_TOLERANCE for t in symbols)
        + sum(abs(size[t] - size[s]) <= RANK_TOLERANCE for t in symbols[: k + 1])
        for k, s in enumerate(symbols)
    }
    return sorted(symbols, key=order.__getitem__)
