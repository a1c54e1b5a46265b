"""The prices the client reads: whole currency units, line by line, then tax and the total.

Each task's price carries its share of the markups (its direct cost × bid ÷ direct cost),
unless the terms show the markups, when the tasks are at cost and contingency, overhead and
profit are lines of their own. Every line is rounded to whole units as a spreadsheet's ROUND
rounds, and the rounding's residue (a few units at most) is carried on the first line, so the
lines add up exactly to the bid rounded to whole units, the Pricing sheet's BID TOTAL as it
shows; tax is on that subtotal, to the cent.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.catalogue import TASKS
from .bid_terms import BidTerms
from .contingency import markups
from .estimate import Estimate
from .numbers import rounded

__all__ = ["CLIENT_MARKUPS", "CLIENT_TASKS", "ClientBid", "client_bid", "task_code"]

#: each task as the client reads it
CLIENT_TASKS = {
    "photography and flight": "Aerial photography and flight",
    "targeting": "Targeting of the control stations",
    "planning": "Planning",
    "monumentation": "Monumentation of the new points",
    "measurement, reduction and adjustment": "Photo measurement, reduction and adjustment",
}
assert list(CLIENT_TASKS) == list(TASKS)
#: the markups as the client reads them (with ``show_markups``)
CLIENT_MARKUPS = {"contingency": "Contingency", "overhead": "Overhead", "profit": "Profit"}


@dataclass(frozen=True)
class ClientBid:
    """Lines of (code, description, amount in whole units), their subtotal, tax and total."""

    lines: tuple[tuple[str, str, float], ...]
    subtotal: float
    tax: float
    total: float


def task_code(task: str) -> str:
    """A task's short code in exports: ``task:photography``, ``task:measurement``."""
    return "task:" + task.split(",")[0].split(" ")[0]


def client_bid(est: Estimate, terms: BidTerms) -> ClientBid:
    """The client's prices on ``est`` under ``terms``."""
    costs = {task: sum(parts.values()) for task, parts in est.task_costs().items()}
    marks = dict(zip(CLIENT_MARKUPS, markups(est, terms), strict=True))
    bid = est.total + sum(marks.values())
    factor = 1.0 if terms.show_markups else bid / est.total
    lines = [(task_code(t), CLIENT_TASKS[t], rounded(c * factor)) for t, c in costs.items()]
    if terms.show_markups:
        lines += [(code, CLIENT_MARKUPS[code], rounded(v)) for code, v in marks.items()]
    subtotal = rounded(bid)
    code, words, _ = lines[0]  # the residue of the rounding, on the first line
    lines[0] = (code, words, subtotal - sum(amount for _, _, amount in lines[1:]))
    tax = rounded(subtotal * terms.tax_rate, 2)
    return ClientBid(tuple(lines), subtotal, tax, subtotal + tax)
