"""The bid's alternates on the Pricing sheet (``[bid] alternates``): a row of figures each, its
plan in words below it, and a note on when they were priced.

An alternate is another plan, in a file of its own, so the workbook cannot compute it live:
photocost prices it at build (:mod:`photocost.project.alternates`) and the Pricing sheet holds
its direct cost and contingency as figures, its price and its amount against the bid live on
the overhead and profit typed there. Its contingency is the bid's basis at the build's seed,
step and percentile (the Alternates sheet keeps them, :mod:`.alternates_sheet`): change one of
them and the amount is #N/A until the bid is built again (a price at one percentile against a
price at another is no alternate). An input edited on the Inputs sheet changes the base, never
the alternate, which is its file's plan.
"""

from __future__ import annotations

import math

from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import COMPONENTS
from ..project.alternates import AlternatePrice, PricedAt, alternate_prices, control_words
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import NOT_AVAILABLE, general, live
from .cells import quoted
from .style import HEADER_FONT, WRAP, header, money_format, text, wrapped
from .text_fit import LINE_POINTS, fit_row

__all__ = ["FRESH", "STALE", "alternates_rows"]

ITEM, AMOUNT = L.PRICING_COLUMNS.item, L.AMOUNT_COL
#: an alternate's figures, under the line items' components
DIRECT, CONTINGENCY, PRICE = (getattr(L.PRICING_COLUMNS, part) for part in COMPONENTS)

#: the note when the settings have changed since the build
STALE = (
    "The contingency's basis, percentile or sigmas, the Risk sheet's seed or the Uncertainty "
    "sheet's step have changed since the alternates were priced: their amounts are #N/A. "
    "Build the bid again (photocost bid) to price them at the new settings."
)
FRESH = (
    "Each alternate is the plan in its file, priced by photocost at build on the same trials "
    "as the bid (each input the plans share drawn alike), at the bid's contingency basis; its "
    "amount is its price less the bid's, in whole units, before tax. An input edited here "
    "changes the bid, not the alternates."
)


def _stale(at: PricedAt, trials: int) -> str:
    """The formula that is TRUE when a setting the alternates were priced at has changed."""
    at_ref = {label: f"{L.ALTERNATES}!{L.absolute(L.alternates_at_cell(label))}"
              for label in L.ALTERNATES_AT}  # fmt: skip
    pairs = [
        (L.SETTING_COL(L.BASIS_ROW), at_ref["contingency basis"]),
        (L.SETTING_COL(L.PERCENTILE_ROW), at_ref["percentile"]),
        (L.SETTING_COL(L.SIGMAS_ROW), at_ref["sigmas"]),
        (L.DELTA_NAME, at_ref["delta"]),
    ]
    if trials:
        pairs.append((L.SEED_NAME, at_ref["seed"]))
    return "OR(" + ",".join(f"{a}<>{b}" for a, b in pairs) + ")"


def _words(alternate: AlternatePrice) -> str:
    # not how often it is the cheaper: that pairs it with the base's trials, which an edit of
    # an input here moves (photocost bid and compare say it)
    said = [f"its file: {alternate.file}", control_words(alternate.method)]
    broken = alternate.warnings
    said.append(
        f"{len(broken)} limit(s) of validity broken: " + "; ".join(broken)
        if broken
        else "all limits of validity of the model hold"
    )
    return "; ".join(said) + "."


def alternates_rows(ws: Worksheet, est: Estimate, at: PricedAt, trials: int) -> int:
    """The alternates' rows on the Pricing sheet (none without alternates); the last row."""
    priced = alternate_prices(est, at)
    if not priced:
        return 0
    money = money_format(est.scenario.bid.currency)
    labels = ["alternates (priced at build)", "", "direct cost", "contingency", "its bid",
              "against the bid"]  # fmt: skip
    header(ws, L.ALTERNATES_HEADER_ROW, labels, numbers_from=2)
    over, profit = L.SETTING_COL(L.OVERHEAD_ROW), L.SETTING_COL(L.PROFIT_ROW)
    stale = _stale(at, trials)
    for alternate in priced:
        row = L.alternate_row(alternate.number)
        text(ws[ITEM(row)], alternate.name)
        ws[ITEM(row)].alignment = WRAP
        # each figure in the 15 digits a spreadsheet keeps of a number (as saved, exactly)
        ws[DIRECT(row)] = float(general(alternate.direct))
        ws[CONTINGENCY(row)] = float(general(alternate.contingency))
        cost = f"({DIRECT(row)}+{CONTINGENCY(row)})"
        live(ws, PRICE(row), f"={cost}*(1+{over})*(1+{profit})", alternate.price)
        amount = f"=IF({stale},NA(),ROUND({PRICE(row)},0)-ROUND({L.BID_TOTAL_NAME},0))"
        shown = NOT_AVAILABLE if math.isnan(alternate.amount) else alternate.amount
        live(ws, AMOUNT(row), amount, shown)
        for column in (DIRECT, CONTINGENCY, PRICE, AMOUNT):
            ws[column(row)].number_format = money
        ws[AMOUNT(row)].font = HEADER_FONT
        text(ws[ITEM(row + 1)], _words(alternate))
        ws.merge_cells(f"{ITEM(row + 1)}:{AMOUNT(row + 1)}")
        wrapped(ws, ITEM(row + 1), AMOUNT, LINE_POINTS)
        fit_row(ws, ITEM(row + 1), AMOUNT)
    note = L.ALTERNATES_NOTE_ROW
    fresh = at == PricedAt.of(est)
    live(ws, ITEM(note), f"=IF({stale},{quoted(STALE)},{quoted(FRESH)})", FRESH if fresh else STALE)
    ws.merge_cells(f"{ITEM(note)}:{AMOUNT(note)}")
    wrapped(ws, ITEM(note), AMOUNT, LINE_POINTS)
    fit_row(ws, ITEM(note), AMOUNT)
    return note
