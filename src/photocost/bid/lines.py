"""A bid from an estimate: line items by task, the markups a firm adds, and what the client sees.

The direct cost is the model's TPCOST; the markups (contingency, overhead, profit) are those of
:mod:`photocost.project.contingency`. By default the contingency is the Monte Carlo P80 less
TPCOST, so the direct cost stays under direct cost + contingency in 80 % of the simulated
outcomes (the Risk sheet's trials).

The CSV holds the client's prices (:mod:`photocost.project.client_prices`) and the tax.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping
from dataclasses import dataclass

from ..core.catalogue import COMPONENTS
from ..project.alternates import alternate_prices, alternate_words
from ..project.bid_terms import BidTerms
from ..project.client_prices import client_bid, task_code
from ..project.contingency import contingency, coverage, markups
from ..project.estimate import Estimate
from ..project.numbers import fixed

__all__ = [
    "CSV_COLUMNS",
    "BidLine",
    "bid_csv",
    "bid_lines",
    "client_bid",
    "contingency",
    "coverage",
]

#: the CSV's columns, in order (documented in the README)
CSV_COLUMNS = (
    "project", "bid", "code", "description", "quantity", "unit", "unit_price", "amount",
    "currency",
)  # fmt: skip
_UNSAFE_START = ("=", "+", "-", "@", "\t", "\r")


@dataclass(frozen=True)
class BidLine:
    """One line of the firm's bid: a task (by component) or a markup."""

    code: str
    description: str
    by_component: Mapping[str, float]
    amount: float


def _basis(est: Estimate, terms: BidTerms) -> str:
    words = terms.contingency_words
    if terms.contingency_mode == "montecarlo" and est.monte_carlo is not None:
        words += f" of {est.monte_carlo.n:,} trials"
    return words


def bid_lines(est: Estimate, terms: BidTerms) -> list[BidLine]:
    """The bid's lines: one per task, then contingency, overhead and profit. They sum to the bid."""
    lines = []
    for task, parts in est.priced_task_costs().items():
        lines.append(BidLine(task_code(task), task, parts, sum(parts.values())))
    reserve, overhead, profit = markups(est, terms)
    none = dict.fromkeys(COMPONENTS, 0.0)
    lines.append(BidLine("contingency", f"contingency ({_basis(est, terms)})", none, reserve))
    lines.append(BidLine("overhead", f"overhead ({terms.overhead:.1%})", none, overhead))
    lines.append(BidLine("profit", f"profit ({terms.profit:.1%})", none, profit))
    return lines


def _safe(text: str) -> str:
    """A text cell that cannot be read as a formula by a spreadsheet (CSV injection)."""
    return "'" + text if text.startswith(_UNSAFE_START) else text


def bid_csv(est: Estimate, terms: BidTerms) -> str:
    """The client's line items and the tax as CSV, in the columns of :data:`CSV_COLUMNS`:
    the amounts add up to the total the bid quotes; then each alternate, its amount against
    that total before tax (negative: a deduction)."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    priced = client_bid(est, terms)
    tax = ("tax", f"{terms.tax_name} ({fixed(100 * terms.tax_rate, 1)} %)", priced.tax)
    schedule = priced.schedule or (None,) * len(priced.lines)
    alternates = [
        (f"alternate:{a.number}", alternate_words(a), a.amount) for a in alternate_prices(est)
    ]
    for (code, description, amount), each in zip(
        (*priced.lines, tax, *alternates), (*schedule, None, *[None] * len(alternates)), strict=True
    ):
        quantities = ["", "", ""] if each is None else [f"{each[0]:g}", each[1], f"{each[2]:.2f}"]
        writer.writerow(
            [
                _safe(est.scenario.project.name),
                _safe(terms.number),
                _safe(code),
                _safe(description),
                *quantities,
                f"{amount:.2f}",
                _safe(terms.currency),
            ]
        )
    return out.getvalue()
