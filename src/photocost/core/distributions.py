"""How an input's uncertainty is distributed: the paper's normal, or one an estimator states.

Every distribution is drawn by its inverse CDF (quantile function) from the trial's uniform, in
closed form where one exists, so the workbook's Trials sheet writes the same draws as formulas:

- ``normal`` (the paper's, the default): value + sigma·Φ⁻¹(p), truncated to the input's range;
- ``lognormal``: mean ``value`` and standard deviation ``sigma`` (as @RISK's RiskLognorm), that
  is exp(μ + s·Φ⁻¹(p)) with s² = ln(1 + sigma²/value²) and μ = ln(value) − s²/2, truncated to
  the input's range (only a fraction's top cuts it: a lognormal is above 0);
- ``triangular``: ``min``, most likely ``value``, ``max``;
- ``pert``: ``min``, most likely ``value``, ``max``: a beta on (min, max) with
  α = 1 + 4·(value − min)/(max − min), β = 1 + 4·(max − value)/(max − min) (BETAINV);
- ``quantiles``: the estimator's ``p10``, P50 = ``value`` and ``p90``, drawn from the three-term
  metalog that passes through them (Keelin 2016, "The Metalog Distributions", Decision Analysis
  13(4); its symmetric-percentile-triplet form). The metalog is chosen because its quantile
  function is closed-form (a spreadsheet formula) and fits the three percentiles exactly, where a
  beta or a lognormal needs a solver. It is bounded below by ``min`` (default: the input's lower
  bound) and above by ``max`` (default: the input's upper bound, if any): the log or logit
  metalog, so every draw is a valid input.

The paper's error routine uses each distribution's own standard deviation as the input's sigma
(:func:`standard_deviation`); for ``normal`` and ``lognormal`` that is the sigma typed.

The core runs where scipy does not (xlwings Lite), so the beta's inverse is computed here
(:func:`beta_quantile`); the tests compare every quantile function with scipy's.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np

from .catalogue import InputSpec
from .errors import Problem
from .normal import cdf, inv_cdf

__all__ = [
    "KINDS",
    "METALOG_FEASIBLE",
    "PARAMETERS",
    "REQUIRED",
    "Spread",
    "beta_quantile",
    "check_spread",
    "lognormal_parameters",
    "metalog_coefficients",
    "metalog_moments",
    "metalog_nodes",
    "pert_shape",
    "quantile",
    "spread_mass",
    "standard_deviation",
]

#: the distributions an input may have, in the order the workbook's list shows them
KINDS = ("normal", "lognormal", "triangular", "pert", "quantiles")
#: the kinds whose spread is stated by numbers other than sigma (their sigma is computed)
STATED = ("triangular", "pert", "quantiles")
#: the numbers (a :class:`Spread`'s fields) each kind takes, and those it cannot do without
PARAMETERS = {
    "normal": (),
    "lognormal": (),
    "triangular": ("min", "max"),
    "pert": ("min", "max"),
    "quantiles": ("p10", "p90", "min", "max"),
}
REQUIRED = {kind: numbers[:2] for kind, numbers in PARAMETERS.items()}
#: a three-term metalog is a distribution (its quantile function increasing) exactly when
#: a2 > 0 and |a3| / a2 < 1 / max |y(1 − y)·ln(y / (1 − y)) + y − 1/2| = 1.66711... (Keelin 2016)
METALOG_FEASIBLE = 1.6671131192
#: a metalog bounded below only has a finite standard deviation when its upper tail's weight
#: falls off as e^(−k·s) with k > 0; below this k it is refused (its sigma would be dominated
#: by trials beyond any job's reach)
MIN_TAIL_DECAY = 0.05
#: ln 9: the logit of P90 (of P10, negated)
_LN9 = math.log(9.0)


@dataclass(frozen=True)
class Spread:
    """How one input's uncertainty is distributed beyond value ± sigma (``normal``: not)."""

    kind: str = "normal"
    min: float | None = None
    max: float | None = None
    p10: float | None = None
    p90: float | None = None

    @property
    def is_normal(self) -> bool:
        return self.kind == "normal"


NORMAL = Spread()


def lognormal_parameters(value: float, sigma: float) -> tuple[float, float]:
    """``μ, s``: the mean and standard deviation of ln x for a lognormal of this mean and sd."""
    s = math.sqrt(math.log(1.0 + (sigma / value) ** 2))
    return math.log(value) - s * s / 2.0, s


def pert_shape(low: float, mode: float, high: float) -> tuple[float, float]:
    """``α, β`` of the PERT beta on (low, high) with this mode (α + β = 6)."""
    return 1.0 + 4.0 * (mode - low) / (high - low), 1.0 + 4.0 * (high - mode) / (high - low)


def metalog_bounds(spec: InputSpec, spread: Spread) -> tuple[float, float | None]:
    """The quantile-given input's bounds: its own ``min``/``max``, else the input's range."""
    low = spec.lower if spread.min is None else spread.min
    return low, spec.upper if spread.max is None else spread.max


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


def quantile(
    spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
) -> np.ndarray:
    """The input's draw at uniform ``p`` (already mapped into :func:`spread_mass`'s band)."""
    kind = spread.kind
    if kind == "normal":
        z = inv_cdf(p)
        return value + sigma * z
    if kind == "lognormal":
        mu, s = lognormal_parameters(value, sigma)
        return np.exp(mu + s * inv_cdf(p))
    if kind == "triangular":
        a, c, b = spread.min, value, spread.max
        assert a is not None and b is not None
        rising = np.sqrt(p * (b - a) * (c - a))
        falling = np.sqrt((1.0 - p) * (b - a) * (b - c))
        return np.where(p < (c - a) / (b - a), a + rising, b - falling)
    if kind == "pert":
        a, b = spread.min, spread.max
        assert a is not None and b is not None
        alpha, beta = pert_shape(a, value, b)
        return a + (b - a) * beta_quantile(p, alpha, beta)
    low, high = metalog_bounds(spec, spread)
    assert spread.p10 is not None and spread.p90 is not None
    coefficients = metalog_coefficients(spread.p10, value, spread.p90, low, high)
    return metalog_quantile(p, coefficients, low, high)


def spread_mass(spec: InputSpec, value: float, sigma: float, spread: Spread) -> tuple[float, float]:
    """``lo, hi``: the distribution's CDF at the input's lower and upper bound, so that a draw
    at ``lo + u·(hi − lo)`` is the distribution truncated to the input's valid range. Only the
    normal and the lognormal reach past it; the others are validated to lie inside."""
    if spread.kind == "normal":
        lo = cdf((spec.lower - value) / sigma)
        return lo, 1.0 if spec.upper is None else cdf((spec.upper - value) / sigma)
    if spread.kind == "lognormal":
        mu, s = lognormal_parameters(value, sigma)
        lo = 0.0 if spec.lower <= 0 else cdf((math.log(spec.lower) - mu) / s)
        return lo, 1.0 if spec.upper is None else cdf((math.log(spec.upper) - mu) / s)
    return 0.0, 1.0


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


def _metalog_moments(spec: InputSpec, value: float, spread: Spread) -> tuple[float, float] | None:
    low, high = metalog_bounds(spec, spread)
    assert spread.p10 is not None and spread.p90 is not None
    coefficients = metalog_coefficients(spread.p10, value, spread.p90, low, high)
    return metalog_moments(coefficients, low, high)


def standard_deviation(spec: InputSpec, value: float, sigma: float, spread: Spread) -> float:
    """The distribution's own standard deviation (before truncation to the input's range, as
    the paper's sigma is): the sigma the error routine propagates."""
    if spread.kind in ("normal", "lognormal"):
        return sigma
    a, b = spread.min, spread.max
    if spread.kind == "triangular":
        assert a is not None and b is not None
        c = value
        return math.sqrt((a * a + b * b + c * c - a * b - a * c - b * c) / 18.0)
    if spread.kind == "pert":
        assert a is not None and b is not None
        alpha, beta = pert_shape(a, value, b)
        return (b - a) * math.sqrt(alpha * beta / ((alpha + beta) ** 2 * (alpha + beta + 1.0)))
    moments = _metalog_moments(spec, value, spread)
    return math.nan if moments is None else moments[1]


def check_spread(
    spec: InputSpec, value: float, sigma: float | None, spread: Spread, problems: list[Problem]
) -> None:
    """Every problem with one input's distribution, appended as the scenario's are: each names
    the key, the number and the rule."""
    symbol, kind = spec.symbol, spread.kind
    needs, allowed = REQUIRED[kind], PARAMETERS[kind]
    start = len(problems)
    for key in ("min", "max", "p10", "p90"):
        number = getattr(spread, key)
        if number is None and key in needs:
            problems.append(
                Problem(f"{symbol}.{key}", None, f"missing: a {kind} input needs {_and(needs)}")
            )
        elif number is not None and key not in allowed:
            problems.append(
                Problem(f"{symbol}.{key}", number, f"not a parameter of a {kind} input")
            )
        elif number is not None and not spec.admits(number) and key in ("p10", "p90"):
            problems.append(Problem(f"{symbol}.{key}", number, f"{spec.rule}, as the input"))
        elif number is not None and not _inside_range(spec, number):
            problems.append(
                Problem(f"{symbol}.{key}", number, f"{_range_words(spec)}, as the input's range")
            )
    if kind in STATED and sigma is not None:
        problems.append(
            Problem(
                f"{symbol}.sigma",
                sigma,
                f"a {kind} input's spread is its {_and(needs)}: its standard deviation is "
                "computed from them, leave sigma out",
            )
        )
    if len(problems) > start:
        return
    if kind == "lognormal" and sigma and value <= 0:
        problems.append(
            Problem(symbol, value, "a lognormal input's value (its mean) must be above 0")
        )
    elif kind in ("triangular", "pert"):
        assert spread.min is not None and spread.max is not None
        if not spread.min <= value <= spread.max or spread.min == spread.max:
            problems.append(
                Problem(
                    f"{symbol}.min",
                    spread.min,
                    f"min ≤ value ≤ max with min < max (value {value:g}, max {spread.max:g})",
                )
            )
    elif kind == "quantiles":
        _check_quantiles(spec, value, spread, problems)


def _check_quantiles(
    spec: InputSpec, value: float, spread: Spread, problems: list[Problem]
) -> None:
    symbol = spec.symbol
    assert spread.p10 is not None and spread.p90 is not None
    low, high = metalog_bounds(spec, spread)
    order = [low, spread.p10, value, spread.p90] + ([] if high is None else [high])
    if not all(a < b for a, b in itertools.pairwise(order)):
        top = "" if high is None else f" < max {high:g}"
        problems.append(
            Problem(
                f"{symbol}.p10",
                spread.p10,
                f"min {low:g} < p10 < value (the P50, {value:g}) < p90 {spread.p90:g}{top}",
            )
        )
        return
    _, a2, a3 = metalog_coefficients(spread.p10, value, spread.p90, low, high)
    if abs(a3) / a2 >= METALOG_FEASIBLE:
        problems.append(
            Problem(
                f"{symbol}.p10",
                spread.p10,
                f"P10 {spread.p10:g}, P50 {value:g} and P90 {spread.p90:g} are too lopsided for "
                "one distribution through all three (the metalog's |a3|/a2 must stay below "
                f"{METALOG_FEASIBLE:.5f}; it is {abs(a3) / a2:.3g}): move the P50 toward the "
                "middle, or widen the narrower side",
            )
        )
    elif _metalog_moments(spec, value, spread) is None:
        problems.append(
            Problem(
                f"{symbol}.p90",
                spread.p90,
                "so long a tail above P90 has no finite standard deviation for the error "
                "routine: give a max, or bring P90 closer to the P50",
            )
        )


def _inside_range(spec: InputSpec, number: float) -> bool:
    """A bound of a distribution may sit on the input's open lower bound, unlike a value."""
    if not math.isfinite(number) or number < spec.lower:
        return False
    return spec.upper is None or number <= spec.upper


def _range_words(spec: InputSpec) -> str:
    top = "" if spec.upper is None else f" and at most {spec.upper:g}"
    return f"must be at least {spec.lower:g}{top}"


def _and(words: tuple[str, ...]) -> str:
    return " and ".join(words)
