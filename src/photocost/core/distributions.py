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

Each distribution is one class here (its numbers, quantile, truncation mass, standard deviation,
checks and the words the estimate states it in), registered in :data:`DISTRIBUTIONS`, with its
formula twin in :mod:`photocost.workbook.spread_formulas`: a new distribution is one class in
each of the two files. The beta and the metalog's mathematics are :mod:`.beta` and
:mod:`.metalog`; the tests compare every quantile function with scipy's.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from .beta import beta_quantile
from .catalogue import InputSpec
from .errors import Problem
from .metalog import (
    METALOG_FEASIBLE,
    metalog_coefficients,
    metalog_moments,
    metalog_quantile,
)
from .normal import cdf, inv_cdf

__all__ = [
    "DISTRIBUTIONS",
    "KINDS",
    "NORMAL",
    "NUMBERS",
    "PARAMETERS",
    "REQUIRED",
    "STATED",
    "Distribution",
    "Spread",
    "check_spread",
    "lognormal_parameters",
    "metalog_bounds",
    "pert_shape",
    "quantile",
    "spread_mass",
    "standard_deviation",
]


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
#: the numbers a distribution may be stated by: a :class:`Spread`'s fields beside its kind
NUMBERS = ("min", "max", "p10", "p90")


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


def _metalog_fit(
    spec: InputSpec, value: float, spread: Spread
) -> tuple[tuple[float, float, float], float, float | None]:
    """A quantile-given input's metalog: its coefficients and bounds."""
    low, high = metalog_bounds(spec, spread)
    assert spread.p10 is not None and spread.p90 is not None
    return metalog_coefficients(spread.p10, value, spread.p90, low, high), low, high


def _ends(spread: Spread) -> tuple[float, float]:
    """A bounded distribution's ``min`` and ``max`` (validated present)."""
    assert spread.min is not None and spread.max is not None
    return spread.min, spread.max


class Distribution:
    """One kind of distribution an input may have. ``parameters``: the :class:`Spread` fields
    it takes, the first two of them required; ``stated``: its spread is stated by those numbers
    and its sigma computed from them; ``words``: how the estimate states its numbers
    (:meth:`describe`)."""

    kind: ClassVar[str]
    parameters: ClassVar[tuple[str, ...]] = ()
    stated: ClassVar[bool] = True
    words: ClassVar[str] = ""
    #: its value is its P50, so a scenario may give ``p50`` for it
    p50_is_value: ClassVar[bool] = False

    def describe(self, numbers: dict[str, str]) -> str:
        """Its numbers in the estimate's words (``numbers``: value, sd, min, max, p10, p90 as
        the scenario typed them); a stated distribution's computed sd beside them."""
        text = self.words.format(**numbers)
        return text if "{sd}" in self.words else f"{text} (sd {numbers['sd']})"

    def quantile(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
    ) -> np.ndarray:
        """The draw at uniform ``p`` (already in :meth:`mass`'s band)."""
        raise NotImplementedError

    def mass(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread
    ) -> tuple[float, float]:
        """The CDF at the input's bounds (the truncation's band); inside them: all of it."""
        return 0.0, 1.0

    def sd(self, spec: InputSpec, value: float, sigma: float, spread: Spread) -> float:
        """Its own standard deviation: the sigma the error routine propagates."""
        return sigma

    def check(
        self, spec: InputSpec, value: float, sigma: float | None, spread: Spread,
        problems: list[Problem],
    ) -> None:  # fmt: skip
        """The problems of its numbers together, once each is valid alone."""


class Normal(Distribution):
    """The paper's: value + sigma·Φ⁻¹(p), truncated to the input's range."""

    kind = "normal"
    stated = False

    def quantile(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
    ) -> np.ndarray:
        return value + sigma * inv_cdf(p)

    def mass(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread
    ) -> tuple[float, float]:
        lo = cdf((spec.lower - value) / sigma)
        return lo, 1.0 if spec.upper is None else cdf((spec.upper - value) / sigma)


class Lognormal(Distribution):
    """Mean ``value`` and sd ``sigma`` (@RISK's RiskLognorm), truncated to the input's range."""

    kind = "lognormal"
    stated = False
    words = "mean {value}, sd {sd}"

    def quantile(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
    ) -> np.ndarray:
        mu, s = lognormal_parameters(value, sigma)
        return np.exp(mu + s * inv_cdf(p))

    def mass(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread
    ) -> tuple[float, float]:
        mu, s = lognormal_parameters(value, sigma)
        lo = 0.0 if spec.lower <= 0 else cdf((math.log(spec.lower) - mu) / s)
        return lo, 1.0 if spec.upper is None else cdf((math.log(spec.upper) - mu) / s)

    def check(
        self, spec: InputSpec, value: float, sigma: float | None, spread: Spread,
        problems: list[Problem],
    ) -> None:  # fmt: skip
        if sigma and value <= 0:
            problems.append(
                Problem(spec.symbol, value, "a lognormal input's value (its mean) must be above 0")
            )


class _Bounded(Distribution):
    """A distribution on [min, max] with its most likely value between."""

    parameters = ("min", "max")
    words = "min {min}, most likely {value}, max {max}"

    def check(
        self, spec: InputSpec, value: float, sigma: float | None, spread: Spread,
        problems: list[Problem],
    ) -> None:  # fmt: skip
        low, high = _ends(spread)
        if not low <= value <= high or low == high:
            problems.append(
                Problem(
                    f"{spec.symbol}.min",
                    low,
                    f"min ≤ value ≤ max with min < max (value {value:g}, max {high:g})",
                )
            )


class Triangular(_Bounded):
    """``min``, most likely ``value``, ``max``."""

    kind = "triangular"

    def quantile(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
    ) -> np.ndarray:
        (a, b), c = _ends(spread), value
        rising = np.sqrt(p * (b - a) * (c - a))
        falling = np.sqrt((1.0 - p) * (b - a) * (b - c))
        return np.where(p < (c - a) / (b - a), a + rising, b - falling)

    def sd(self, spec: InputSpec, value: float, sigma: float, spread: Spread) -> float:
        (a, b), c = _ends(spread), value
        return math.sqrt((a * a + b * b + c * c - a * b - a * c - b * c) / 18.0)


class Pert(_Bounded):
    """A beta on (min, max) with α = 1 + 4·(value − min)/(max − min), β = 6 − α."""

    kind = "pert"

    def quantile(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
    ) -> np.ndarray:
        a, b = _ends(spread)
        alpha, beta = pert_shape(a, value, b)
        return a + (b - a) * beta_quantile(p, alpha, beta)

    def sd(self, spec: InputSpec, value: float, sigma: float, spread: Spread) -> float:
        a, b = _ends(spread)
        alpha, beta = pert_shape(a, value, b)
        return (b - a) * math.sqrt(alpha * beta / ((alpha + beta) ** 2 * (alpha + beta + 1.0)))


class Quantiles(Distribution):
    """P10, P50 = ``value`` and P90: the three-term metalog through them (:mod:`.metalog`)."""

    kind = "quantiles"
    parameters = ("p10", "p90", "min", "max")
    p50_is_value = True
    words = "P10 {p10}, P50 {value}, P90 {p90}"

    def quantile(
        self, spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
    ) -> np.ndarray:
        return metalog_quantile(p, *_metalog_fit(spec, value, spread))

    def sd(self, spec: InputSpec, value: float, sigma: float, spread: Spread) -> float:
        moments = metalog_moments(*_metalog_fit(spec, value, spread))
        return math.nan if moments is None else moments[1]

    def check(
        self, spec: InputSpec, value: float, sigma: float | None, spread: Spread,
        problems: list[Problem],
    ) -> None:  # fmt: skip
        _check_quantiles(spec, value, spread, problems)


#: the distributions an input may have, in the order the workbook's list shows them
DISTRIBUTIONS: dict[str, Distribution] = {
    d.kind: d for d in (Normal(), Lognormal(), Triangular(), Pert(), Quantiles())
}
KINDS = tuple(DISTRIBUTIONS)
#: the kinds whose spread is stated by numbers other than sigma (their sigma is computed)
STATED = tuple(kind for kind, d in DISTRIBUTIONS.items() if d.stated)
#: the numbers (a :class:`Spread`'s fields) each kind takes, and those it cannot do without
PARAMETERS = {kind: d.parameters for kind, d in DISTRIBUTIONS.items()}
REQUIRED = {kind: numbers[:2] for kind, numbers in PARAMETERS.items()}


def quantile(
    spec: InputSpec, value: float, sigma: float, spread: Spread, p: np.ndarray
) -> np.ndarray:
    """The input's draw at uniform ``p`` (already mapped into :func:`spread_mass`'s band)."""
    return DISTRIBUTIONS[spread.kind].quantile(spec, value, sigma, spread, p)


def spread_mass(spec: InputSpec, value: float, sigma: float, spread: Spread) -> tuple[float, float]:
    """``lo, hi``: the distribution's CDF at the input's lower and upper bound, so that a draw
    at ``lo + u·(hi − lo)`` is the distribution truncated to the input's valid range. Only the
    normal and the lognormal reach past it; the others are validated to lie inside."""
    return DISTRIBUTIONS[spread.kind].mass(spec, value, sigma, spread)


def standard_deviation(spec: InputSpec, value: float, sigma: float, spread: Spread) -> float:
    """The distribution's own standard deviation (before truncation to the input's range, as
    the paper's sigma is): the sigma the error routine propagates."""
    return DISTRIBUTIONS[spread.kind].sd(spec, value, sigma, spread)


def check_spread(
    spec: InputSpec, value: float, sigma: float | None, spread: Spread, problems: list[Problem]
) -> None:
    """Every problem with one input's distribution, appended as the scenario's are: each names
    the key, the number and the rule."""
    symbol, kind = spec.symbol, spread.kind
    needs, allowed = REQUIRED[kind], PARAMETERS[kind]
    start = len(problems)
    for key in NUMBERS:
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
    DISTRIBUTIONS[kind].check(spec, value, sigma, spread, problems)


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
    elif metalog_moments(*_metalog_fit(spec, value, spread)) is None:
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
