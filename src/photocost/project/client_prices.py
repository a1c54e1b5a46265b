"""The prices the client reads: whole currency units, line by line, then tax and the total.

Each task's price carries its share of the markups (its direct cost × bid ÷ direct cost),
unless the terms show the markups, when the tasks are at cost and contingency, overhead and
profit are lines of their own. Every line is rounded to whole units as a spreadsheet's ROUND
rounds, and the rounding's residue (a few units at most) is carried on the first line, so the
lines add up exactly to the bid rounded to whole units, the Pricing sheet's BID TOTAL as it
shows; tax is on that subtotal, to the cent.

With ``[bid] unit_prices`` the tasks that have a quantity in the model (photos, stations,
monuments, points: :data:`QUANTITIES`) are a schedule: the unit price is the task's price over
its quantity, to the cent, and the line is quantity × unit price, to the cent; planning, a
lump sum, carries the residue instead of the first line, so the total is still the bid's.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.catalogue import TASKS
from ..core.model import whole_count
from .bid_terms import BidTerms
from .contingency import markups
from .estimate import Estimate
from .numbers import rounded

__all__ = [
    "CLIENT_MARKUPS",
    "CLIENT_TASKS",
    "LUMP_SUM_TASK",
    "QUANTITIES",
    "ClientBid",
    "client_bid",
    "quantity",
    "task_code",
]

#: each task as the client reads it
CLIENT_TASKS = {
    "photography and flight": "Aerial photography and flight",
    "targeting": "Targeting of the control stations",
    "planning": "Planning",
    "monumentation": "Monumentation of the new points",
    "measurement, reduction and adjustment": "Photo measurement, reduction and adjustment",
}
assert list(CLIENT_TASKS) == list(TASKS)
#: each scheduled task's quantity: its unit and the spreadsheet formula the Bid sheet counts it
#: with (the photos whole; monuments only where there is monumentation, TSM > 0)
QUANTITIES = {
    "photography and flight": ("photos", "ROUNDUP(ROUND(NPPC,9),0)"),
    "targeting": ("stations", "NS"),
    "monumentation": ("monuments", "IF(TSM>0,NSJ,0)"),
    "measurement, reduction and adjustment": ("points", "NS"),
}
#: the task priced as a lump sum, which carries the unit prices' residue
LUMP_SUM_TASK = "planning"
assert set(QUANTITIES) | {LUMP_SUM_TASK} == set(TASKS)
#: the markups as the client reads them (with ``show_markups``)
CLIENT_MARKUPS = {"contingency": "Contingency", "overhead": "Overhead", "profit": "Profit"}


@dataclass(frozen=True)
class ClientBid:
    """Lines of (code, description, amount in whole units), their subtotal, tax and total."""

    lines: tuple[tuple[str, str, float], ...]
    subtotal: float
    tax: float
    total: float
    #: with unit prices, each line's (quantity, unit, unit price); None for a lump sum
    schedule: tuple[tuple[float, str, float] | None, ...] = ()


def task_code(task: str) -> str:
    """A task's short code in exports: ``task:photography``, ``task:measurement``."""
    return "task:" + task.split(",")[0].split(" ")[0]


def quantity(est: Estimate, task: str) -> float:
    """The task's quantity in the model, as :data:`QUANTITIES` counts it (0: none)."""
    x, y = est.scenario.values(), est.outputs
    counts = {
        "photography and flight": whole_count(y["NPPC"]),
        "targeting": y["NS"],
        "monumentation": x["NSJ"] if x["TSM"] > 0 else 0.0,
        "measurement, reduction and adjustment": y["NS"],
    }
    return float(counts[task])


def client_bid(est: Estimate, terms: BidTerms) -> ClientBid:
    """The client's prices on ``est`` under ``terms``."""
    return est.once(("client bid", terms), lambda: _client_bid(est, terms))


def _client_bid(est: Estimate, terms: BidTerms) -> ClientBid:
    costs = {task: sum(parts.values()) for task, parts in est.priced_task_costs().items()}
    marks = dict(zip(CLIENT_MARKUPS, markups(est, terms), strict=True))
    bid = est.total + sum(marks.values())
    factor = 1.0 if terms.show_markups else bid / est.total
    lines = [(task_code(t), CLIENT_TASKS[t], rounded(c * factor)) for t, c in costs.items()]
    schedule: list[tuple[float, str, float] | None] = [None] * len(lines)
    residue = 0  # the line that carries the rounding's residue
    if terms.unit_prices:
        residue = list(TASKS).index(LUMP_SUM_TASK)
        for i, (task, cost) in enumerate(costs.items()):
            q = quantity(est, task) if task in QUANTITIES else 0.0
            if q > 0:
                unit = rounded(cost * factor / q, 2)
                schedule[i] = (q, QUANTITIES[task][0], unit)
                lines[i] = (*lines[i][:2], rounded(q * unit, 2))
    if terms.show_markups:
        lines += [(code, CLIENT_MARKUPS[code], rounded(v)) for code, v in marks.items()]
        schedule += [None] * len(marks)
    subtotal = rounded(bid)
    others = sum(amount for i, (_, _, amount) in enumerate(lines) if i != residue)
    lines[residue] = (*lines[residue][:2], rounded(subtotal - others, 2))
    tax = rounded(subtotal * terms.tax_rate, 2)
    return ClientBid(tuple(lines), subtotal, tax, subtotal + tax, tuple(schedule))
