"""A bid from an estimate: line items by task, and the markups a firm adds.

The direct cost is the model's TPCOST; the markups (contingency, overhead, profit) are those of
:mod:`photocost.project.contingency`. By default the contingency is the Monte Carlo P80 less
TPCOST, so the direct cost stays under direct cost + contingency in 80 % of the simulated
outcomes (the Risk sheet's trials).
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping
from dataclasses import dataclass

from ..core.catalogue import COMPONENTS
from ..project.bid_terms import BidTerms
from ..project.contingency import contingency, coverage, markups
from ..project.estimate import Estimate

__all__ = ["CSV_COLUMNS", "BidLine", "bid_csv", "bid_lines", "contingency", "coverage"]

#: the CSV's columns, in order (documented in the README)
CSV_COLUMNS = (
    "project",
    "code",
    "description",
    "transportation",
    "labour",
    "equipment",
    "amount",
    "currency",
)
_UNSAFE_START = ("=", "+", "-", "@", "\t", "\r")


@dataclass(frozen=True)
class BidLine:
    """One line of the bid: a task (by component) or a markup."""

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
    for task, parts in est.task_costs().items():
        code = "task:" + task.split(",")[0].split(" ")[0]
        lines.append(BidLine(code, task, parts, sum(parts.values())))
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
    """The line items as CSV, one row each, in the columns of :data:`CSV_COLUMNS`."""
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for line in bid_lines(est, terms):
        parts = [f"{line.by_component[c]:.2f}" for c in COMPONENTS]
        writer.writerow(
            [
                _safe(est.scenario.project.name),
                _safe(line.code),
                _safe(line.description),
                *parts,
                f"{line.amount:.2f}",
                _safe(terms.currency),
            ]
        )
    return out.getvalue()
