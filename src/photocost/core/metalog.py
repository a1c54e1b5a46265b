"""The three-term metalog (Keelin 2016): the distribution of a quantile-given input.

It passes through the estimator's P10, P50 and P90 exactly and its quantile function is closed
form (a spreadsheet formula); bounded below (the log metalog) or on both sides (the logit
metalog), so every draw is a valid input. Its mean and standard deviation come from a
double-exponential quadrature the workbook computes from the same steps.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "METALOG_FEASIBLE",
    "METALOG_NODES",
    "METALOG_P",
    "METALOG_STEPS",
    "METALOG_WEIGHTS",
    "MIN_TAIL_DECAY",
    "metalog_coefficients",
    "metalog_moments",
    "metalog_nodes",
    "metalog_quantile",
]

#: a three-term metalog is a distribution (its quantile function increasing) exactly when
#: a2 > 0 and |a3| / a2 < 1 / max |y(1 − y)·ln(y / (1 − y)) + y − 1/2| = 1.66711... (Keelin 2016)
METALOG_FEASIBLE = 1.6671131192
#: a metalog bounded below only has a finite standard deviation when its upper tail's weight
#: falls off as e^(−k·s) with k > 0; below this k it is refused (its sigma would be dominated
#: by trials beyond any job's reach)
MIN_TAIL_DECAY = 0.05
#: ln 9: the logit of P90 (of P10, negated)
_LN9 = math.log(9.0)


def _metalog_z(x: float, low: float, high: float | None) -> float:
    """The metalog's variable for ``x``: ln(x − low), or ln((x − low)/(high − x)) if bounded."""
    return math.log(x - low) if high is None else math.log((x - low) / (high - x))


def metalog_coefficients(
    p10: float, p50: float, p90: float, low: float, high: float | None
) -> tuple[float, float, float]:
    """``a1, a2, a3`` of the three-term metalog through P10, P50 and P90 (in its z)."""
    z10, z50, z90 = (_metalog_z(x, low, high) for x in (p10, p50, p90))
    return z50, (z90 - z10) / (2.0 * _LN9), (z90 + z10 - 2.0 * z50) / (0.8 * _LN9)


def metalog_quantile(
    p: np.ndarray,
    coefficients: tuple[float, float, float],
    low: float,
    high: float | None,
    logit: np.ndarray | None = None,
) -> np.ndarray:
    """The metalog's quantile at ``p``: M = a1 + a2·L + a3·(p − ½)·L with L = ln(p/(1 − p))
    (``logit``, when the caller has it exactly), then x = low + e^M, or, bounded above,
    (low + high·e^M)/(1 + e^M) written as high − (high − low)/(1 + e^M) (no ∞/∞ far out)."""
    a1, a2, a3 = coefficients
    if logit is None:
        logit = np.log(p / (1.0 - p))
    e = np.exp(a1 + a2 * logit + a3 * (p - 0.5) * logit)
    return low + e if high is None else high - (high - low) / (1.0 + e)


#: the double-exponential rule's steps t (written to the workbook as they are: −5, −4.95, ...)
METALOG_STEPS = np.round(np.linspace(-5.0, 5.0, 201), 2)


def metalog_nodes(t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The nodes (the logit s, and p) and weights of the double-exponential rule for ∫₀¹ f dp
    at steps ``t``: s = 8·sinh(t), weight p(1 − p)·8·cosh(t)·0.05. The integrands here are
    smooth and fall off exponentially in s, so 201 steps from −5 to 5 give the mean and sd to
    about 1e-15. The workbook computes the same from the same steps, in formulas (a stored
    weight of 1e-250 is not kept by every engine)."""
    s = 8.0 * np.sinh(t)
    far = np.exp(-np.abs(s))
    weight = far / (1.0 + far) ** 2 * 8.0 * np.cosh(t) * 0.05  # p(1 − p) without cancelling
    return s, 1.0 / (1.0 + np.exp(-s)), weight


METALOG_NODES, METALOG_P, METALOG_WEIGHTS = metalog_nodes(METALOG_STEPS)


def metalog_moments(
    coefficients: tuple[float, float, float], low: float, high: float | None
) -> tuple[float, float] | None:
    """The metalog's mean and standard deviation by the rule of :data:`METALOG_NODES`;
    ``None`` if its upper tail is too heavy for a finite standard deviation.

    Bounded above, its tails are short. Bounded below only, x − low grows as e^(c·s) with
    c = a2 + a3/2 while the weight falls as e^(−s): the variance is finite for 2c < 1, and
    refused unless it falls at least as e^(−:data:`MIN_TAIL_DECAY`·s)."""
    if high is None and 1.0 - 2.0 * (coefficients[1] + coefficients[2] / 2.0) < MIN_TAIL_DECAY:
        return None
    with np.errstate(over="ignore"):
        x = metalog_quantile(METALOG_P, coefficients, low, high, logit=METALOG_NODES)
    weight = METALOG_WEIGHTS
    mean = float(np.sum(weight * x))
    variance = float(np.sum(weight * (x - mean) ** 2))
    return (mean, math.sqrt(variance)) if math.isfinite(variance) else None
