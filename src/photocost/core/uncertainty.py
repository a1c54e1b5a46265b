"""The paper's error routine (its ERRORS program): first-order propagation by numerical partials.

For each input x with 1-sigma s the function is re-evaluated with x stepped by ``delta * x``; the
forward difference is the partial, ``(partial * s)**2`` the input's term, the square root of the
sum of terms the output's sigma, and each term over the sum the input's share of the variance
(the paper's "% contribution to total error"). The routine is generic over any function of
named inputs, so it serves the cost model, any of its intermediates and the paper's worked
example alike.

Inputs equal to zero have no relative step (the paper could not perturb them). Here they are
stepped by ``delta`` itself, in the input's own unit: a forward difference with an absolute step.
With a zero sigma, as in both calibration projects, such an input contributes nothing whatever
its partial. Where the model is discontinuous at zero (TSM = 0 switches monumentation off) that
partial measures the jump, and a sigma on a zero TSM is better studied with Monte Carlo.
When every term is zero, every share is zero (not 0/0).

A block counted in whole strips and photos (docs/model.md, "Blocks") is priced on its whole
counts, but its partials are taken with each count smooth (``slope``,
:func:`~photocost.core.model.continuous`): the paper's continuous count, shifted to pass
through the whole count at the inputs. A whole count does not move over a step of delta, so the
area, the spacing and the flying height would carry no uncertainty at all; the paper's
unshifted count would take the partials at another job's counts and extents (a corridor's 1.3
strips for its 2), which overstates them many times against the trials. Without a block the
forms are one, and the routine is the paper's to the last bit.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import TypeVar

from .model import Shape, continuous, evaluate

__all__ = [
    "DEFAULT_DELTA",
    "RANK_TOLERANCE",
    "Contribution",
    "ErrorBudget",
    "error_budget",
    "model_error_budget",
    "ranked_by",
    "stepped_inputs",
    "tolerant_ranks",
]

#: The paper's relative step.
DEFAULT_DELTA = 1e-5


@dataclass(frozen=True)
class Contribution:
    """One input's part in an output's uncertainty."""

    symbol: str
    partial: float
    sigma: float
    term: float
    share: float  # percent of the output's variance


@dataclass(frozen=True)
class ErrorBudget:
    """An output's value, its 1-sigma, and every input's contribution, in input order."""

    value: float
    sigma: float
    delta: float
    contributions: tuple[Contribution, ...]

    @property
    def partials(self) -> dict[str, float]:
        return {c.symbol: c.partial for c in self.contributions}

    @property
    def shares(self) -> dict[str, float]:
        """Percent of the variance by input symbol."""
        return {c.symbol: c.share for c in self.contributions}

    def ranked(self) -> list[Contribution]:
        """Contributions sorted by share, largest first; shares within :data:`RANK_TOLERANCE`
        of each other are a tie, kept in input order (:func:`tolerant_ranks`)."""
        return ranked_by(self.contributions, [c.share for c in self.contributions], RANK_TOLERANCE)


#: shares (in %) closer than this are a tie in the ranking, kept in input order, so engines
#: whose arithmetic differs in the last bit rank them alike
RANK_TOLERANCE = 1e-9


def tolerant_ranks(values: list[float], tolerance: float) -> list[int]:
    """Each value's rank, largest first, as the workbook's rank formula counts it: the values
    more than ``tolerance`` larger, plus those within ``tolerance`` up to and including it (so
    a tie goes in input order)."""
    return [
        sum(other - value > tolerance for other in values)
        + sum(abs(other - value) <= tolerance for other in values[: i + 1])
        for i, value in enumerate(values)
    ]


#: anything ranked by a value
T = TypeVar("T")


def ranked_by(items: Sequence[T], values: list[float], tolerance: float) -> list[T]:
    """``items`` in the order of their ``values``' :func:`tolerant_ranks`, largest first."""
    ranks = tolerant_ranks(values, tolerance)
    return [item for _, item in sorted(zip(ranks, items, strict=True), key=lambda p: p[0])]


def step_for(value: float, delta: float) -> float:
    """The perturbation of one input: relative ``delta * value``, or ``delta`` at zero."""
    return delta * value if value != 0 else delta


def stepped_inputs(values: Mapping[str, float], delta: float) -> dict[str, dict[str, float]]:
    """For each input, all of ``values`` with that one input stepped (the routine's points)."""
    return {symbol: {**values, symbol: x + step_for(x, delta)} for symbol, x in values.items()}


def error_budget(
    func: Callable[[Mapping[str, float]], float],
    values: Mapping[str, float],
    sigmas: Mapping[str, float],
    delta: float = DEFAULT_DELTA,
    slope: Callable[[Mapping[str, float]], float] | None = None,
) -> ErrorBudget:
    """Propagate ``sigmas`` through ``func`` at ``values`` by the paper's routine; the partials
    are ``slope``'s when given (a smooth form of ``func``: the block's continuous counts)."""
    if not delta > 0:
        raise ValueError(f"delta = {delta!r}: the relative step must be > 0")
    base = dict(values)
    f0 = float(func(base))
    g = func if slope is None else slope
    g0 = f0 if slope is None else float(slope(base))
    partials: list[tuple[str, float]] = []
    for symbol, stepped in stepped_inputs(base, delta).items():
        h = step_for(base[symbol], delta)
        partials.append((symbol, (float(g(stepped)) - g0) / h))
    terms = [(partial * sigmas[symbol]) ** 2 for symbol, partial in partials]
    total = math.fsum(terms)
    contributions = tuple(
        Contribution(symbol, partial, sigmas[symbol], term, 100 * term / total if total else 0.0)
        for (symbol, partial), term in zip(partials, terms, strict=True)
    )
    return ErrorBudget(f0, math.sqrt(total), delta, contributions)


def model_error_budget(
    values: Mapping[str, float],
    sigmas: Mapping[str, float],
    output: str = "TPCOST",
    delta: float = DEFAULT_DELTA,
    shape: Shape | None = None,
) -> ErrorBudget:
    """The error budget of one model output (TPCOST by default, or any intermediate), on the
    block ``shape`` (the paper's square when ``None``), its partials on the block's
    continuous counts."""
    smooth = continuous(shape, values)
    slope = None if smooth == shape else (lambda x: evaluate(x, smooth)[output])
    return error_budget(lambda x: evaluate(x, shape)[output], values, sigmas, delta, slope)
