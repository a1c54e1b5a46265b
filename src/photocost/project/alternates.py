"""A bid's alternates priced (issue 46 item 4): each alternative plan as an additive or
deductive alternate to the base bid, on the same trials.

An alternate's price is the bid the firm would make for its plan under the base's terms: its
direct cost plus its contingency at the bid's basis (its Monte Carlo percentile over the base's
trials, each input the plans share drawn from the same HDR uniform), then overhead and profit
at the base's rates. So the base's price covers the base's cost, and the price with the
alternate the alternative's, each at the bid's percentile, and the alternate's amount is the
difference of the two prices in whole units, the client's: positive an additive alternate,
negative a deductive one. The paired trials also say how often the alternative's direct cost
is below the base's (:mod:`.compare`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..core.control import CONVENTIONAL
from ..core.montecarlo import DEFAULT_SEED
from .bid_terms import BidTerms
from .client_prices import client_bid
from .compare import paired
from .contingency import UnpricedError, markups, terms_of
from .estimate import Estimate, run_estimate
from .numbers import fixed

__all__ = [
    "AlternatePrice",
    "PricedAt",
    "alternate_line",
    "alternate_name",
    "alternate_prices",
    "alternate_words",
    "control_words",
]


@dataclass(frozen=True)
class AlternatePrice:
    """One alternate: what it is, its plan's price and its amount against the base's."""

    number: int  # 1, 2, 3: as the bid numbers it
    file: str
    name: str  # what the client reads
    method: str  # its control method
    direct: float  # its direct cost (TPCOST, or CTPCOST with the firm's factors)
    contingency: float  # on the bid's basis, over its trials
    price: float  # its bid before tax, unrounded
    amount: float  # its price less the base's, both in whole units (the client's subtotals)
    chance_cheaper: float  # the share of the paired trials its direct cost is the lower
    trials: int  # the paired trials (0: the bid's basis is not Monte Carlo's and none run)
    warnings: tuple[str, ...]  # its plan's limits of validity broken, as the Checks say them

    @property
    def kind(self) -> str:
        """``additive``, ``deductive``, or ``no change`` (an amount of 0)."""
        return "additive" if self.amount > 0 else "deductive" if self.amount < 0 else "no change"


def alternate_words(alternate: AlternatePrice) -> str:
    """The alternate as the client's line reads it: ``Alternate 1 (deductive): airborne GPS``."""
    return f"Alternate {alternate.number} ({alternate.kind}): {alternate.name}"


def alternate_line(alternate: AlternatePrice, currency: str) -> str:
    """The alternate as the command line prints it: its words, the amount and its odds."""
    verb = "deduct" if alternate.amount < 0 else "add"
    amount = f"{verb} {currency}{fixed(abs(alternate.amount))}"
    said = amount if alternate.amount else "the same price"
    line = f"{alternate_words(alternate)}: {said}"
    if alternate.trials:
        line += (
            f" (its direct cost the lower in {fixed(100 * alternate.chance_cheaper, 1)} % of "
            f"{fixed(alternate.trials)} paired trials)"
        )
    return line


def alternate_name(base: Estimate, plan_name: str, method: str, file: str) -> str:
    """What the client reads of an alternate: its plan's project name where it is not the
    base's; else its control method where that differs; else its file's name."""
    if plan_name != base.scenario.project.name:
        return plan_name
    if method != base.scenario.control.method:
        return control_words(method)
    return file.rsplit(".", 1)[0]


def control_words(method: str) -> str:
    """A control method as an alternate's words say it: ``control by airborne GPS``."""
    return "conventional control" if method == CONVENTIONAL else f"control by {method}"


@dataclass(frozen=True)
class PricedAt:
    """What the alternates are priced at: the trials' seed and count, the error routine's
    relative step, and the contingency's basis (a workbook keeps it: edit the base's and the
    alternates, priced at build, no longer match it)."""

    seed: int
    delta: float
    mode: str  # the contingency's basis: montecarlo, normal or sigmas
    percentile: float
    sigmas: float
    trials: int

    @classmethod
    def of(cls, est: Estimate) -> PricedAt:
        """The settings of ``est``, the base's bid estimate."""
        mc, terms = est.monte_carlo, terms_of(est)
        return cls(
            mc.seed if mc is not None else DEFAULT_SEED, est.budget.delta,
            terms.contingency_mode, terms.contingency_percentile, terms.contingency_sigmas,
            mc.n if mc is not None else 0,
        )  # fmt: skip

    def terms(self, terms: BidTerms) -> BidTerms:
        """``terms`` with this contingency."""
        return replace(
            terms,
            contingency_mode=self.mode,
            contingency_percentile=self.percentile,
            contingency_sigmas=self.sigmas,
        )


def alternate_prices(est: Estimate, at: PricedAt | None = None) -> tuple[AlternatePrice, ...]:
    """Each of the scenario's alternates priced against ``est``, the base's bid estimate, on
    the trials, step and contingency ``at`` gives (by default the base's own). Priced at other
    settings than the base's, an alternate's amount is NaN: the two prices are not comparable."""
    at = at or PricedAt.of(est)
    return est.once(("alternates", at), lambda: _prices(est, at))


def _prices(est: Estimate, at: PricedAt) -> tuple[AlternatePrice, ...]:
    terms = terms_of(est)
    fresh = at == PricedAt.of(est)
    base = client_bid(est, terms).subtotal
    found = []
    for k, alternate in enumerate(est.scenario.alternates, start=1):
        other = run_estimate(
            alternate.plan,
            at.delta,
            mc_samples=at.trials or None,
            seed=at.seed,
            keep_trials=bool(at.trials),
        )
        found.append(
            _price(k, alternate.file, est, other, at.terms(terms), base if fresh else math.nan)
        )
    return tuple(found)


def _price(
    k: int, file: str, est: Estimate, other: Estimate, terms: BidTerms, base: float
) -> AlternatePrice:
    try:
        marks = markups(other, terms)
    except UnpricedError as exc:
        raise AlternateUnpricedError(file, exc) from exc
    price = other.total + sum(marks)
    chance, trials = 0.0, 0
    if est.monte_carlo is not None and not math.isnan(base):
        x, y, _ = paired(est, other)
        chance, trials = float(np.mean(y < x)), int(x.size)
    method = other.scenario.control.method
    return AlternatePrice(
        k, file, alternate_name(est, other.scenario.project.name, method, file), method,
        other.total, marks.contingency, price, client_bid(other, terms).subtotal - base,
        chance, trials, tuple(w.message for w in other.warnings),
    )  # fmt: skip


class AlternateUnpricedError(UnpricedError):
    """An alternate whose plan the bid's percentile cannot price."""

    def __init__(self, file: str, cause: UnpricedError) -> None:
        self.file = file
        super().__init__(cause.percentile, cause.unpriced, cause.counted)

    @property
    def message(self) -> str:
        return f"the alternate {self.file}: {super().message}"
