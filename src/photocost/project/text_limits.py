"""The longest text each field of a scenario takes: what its bid lays out cleanly.

One table, read by the scenario's reader (a longer text is refused in one line naming the
field, its length and the limit), by the README's list and by the tests, which build a bid
with every field at its limit and check that no two words print over each other and that a
bid of such texts runs to two pages at most (tests/bid/test_bid_layout.py). Texts the bid does
not print (the project's notes) are held to what a cell shows whole.
"""

from __future__ import annotations

__all__ = ["ITEM_CHARACTERS", "TEXT_LIMITS", "too_long"]

#: field → (characters, lines) at most
TEXT_LIMITS: dict[str, tuple[int, int]] = {
    "project.name": (100, 1),
    "project.client": (100, 1),
    "project.attention": (80, 1),
    "project.client_address": (160, 4),
    "project.notes": (2000, 20),
    "firm.name": (70, 1),
    "firm.address": (120, 3),
    "firm.registration": (120, 1),
    "firm.contact": (120, 1),
    "bid.estimator": (60, 1),
    "bid.currency": (8, 1),
    "bid.number": (16, 1),
    "bid.date_format": (8, 1),
    "bid.tax_name": (40, 1),
    "bid.units": (10, 1),
    "bid.scope": (600, 6),
    "bid.schedule": (400, 4),
    "bid.payment_terms": (400, 4),
    "bid.risk_statement": (600, 4),
}
#: one assumption's or exclusion's characters at most (each is one line of the scenario)
ITEM_CHARACTERS = 160


def too_long(field: str, text: str) -> str | None:
    """The rule ``text`` breaks as ``field`` (``firm.registration``), or None."""
    if field not in TEXT_LIMITS:
        return None
    characters, lines = TEXT_LIMITS[field]
    count = text.count("\n") + 1
    if len(text) <= characters and count <= lines:
        return None
    most = f"at most {characters:,} characters" + (f" on {lines} lines" if lines > 1 else "")
    return f"{len(text):,} characters on {count} line{'s' if count > 1 else ''}: {most}"
