"""The beta distribution's CDF and its inverse (BETAINV), without scipy.

The core runs where scipy does not (xlwings Lite), so the regularized incomplete beta and its
inverse are computed here: the PERT distribution draws through :func:`beta_quantile`, and the
history's intervals use it too. The tests compare both with scipy's to the last digits.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["beta_cdf", "beta_quantile"]


def _betacf(a: float, b: float, x: np.ndarray) -> np.ndarray:
    """The continued fraction of the regularized incomplete beta (modified Lentz)."""
    tiny = 1e-300
    c = np.ones_like(x)
    d = 1.0 - (a + b) * x / (a + 1.0)
    d = 1.0 / np.where(np.abs(d) < tiny, tiny, d)
    h = d.copy()
    for m in range(1, 301):
        for numerator in (
            m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
            -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1)),
        ):
            d = 1.0 + numerator * d
            d = 1.0 / np.where(np.abs(d) < tiny, tiny, d)
            c = 1.0 + numerator / c
            c = np.where(np.abs(c) < tiny, tiny, c)
            step = d * c
            h *= step
        if np.all(np.abs(step - 1.0) < 1e-15):
            break
    return h


def beta_cdf(x: np.ndarray, a: float, b: float) -> np.ndarray:
    """The regularized incomplete beta I_x(a, b) for 0 ≤ x ≤ 1."""
    x = np.clip(np.asarray(x, dtype=float), 0.0, 1.0)
    log_front = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
    with np.errstate(divide="ignore"):
        front = np.exp(log_front + a * np.log(x) + b * np.log1p(-x))
    direct = x < (a + 1.0) / (a + b + 2.0)
    out = np.empty_like(x)
    out[direct] = front[direct] * _betacf(a, b, x[direct]) / a
    flip = ~direct
    out[flip] = 1.0 - front[flip] * _betacf(b, a, 1.0 - x[flip]) / b
    return out


def beta_quantile(p: np.ndarray, a: float, b: float) -> np.ndarray:
    """The x in (0, 1) with I_x(a, b) = p (BETAINV), to the last digits.

    Above the median it solves I_(1−x)(b, a) = 1 − p instead (1 − p is exact there), where the
    CDF's slope keeps its digits; each solve is Newton's steps on the CDF kept inside a bracket
    that bisection narrows whenever a step would leave it, each element until its step is
    below a few units in its last place.
    """
    p = np.asarray(p, dtype=float)
    upper = p > 0.5
    if upper.any():
        x = np.empty_like(p)
        x[~upper] = _beta_solve(p[~upper], a, b)
        x[upper] = 1.0 - _beta_solve(1.0 - p[upper], b, a)
        return x
    return _beta_solve(p, a, b)


def _beta_solve(p: np.ndarray, a: float, b: float) -> np.ndarray:
    x = np.full_like(p, a / (a + b))
    low, high = np.zeros_like(p), np.ones_like(p)
    log_front = math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b)
    active = np.arange(p.size)
    for _ in range(100):
        if not active.size:
            break
        xa = x[active]
        error = beta_cdf(xa, a, b) - p[active]
        low[active] = np.where(error < 0, xa, low[active])
        high[active] = np.where(error > 0, xa, high[active])
        density = np.exp(log_front + (a - 1) * np.log(xa) + (b - 1) * np.log1p(-xa))
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            step = xa - error / density
        la, ha = low[active], high[active]
        new = np.where((step > la) & (step < ha), step, (la + ha) / 2.0)
        x[active] = new
        settled = (np.abs(new - xa) <= 2e-15 * new) | (error == 0)
        active = active[~settled]
    return x
