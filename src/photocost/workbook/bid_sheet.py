"""The Bid sheet, what the client reads: the firm, the bid's number and dates, the scope and
deliverables generated from the model, prices by task, tax and total, the risk in plain words,
assumptions, exclusions, schedule, terms and acceptance.

Every cell is a formula over the model and over the Pricing sheet, where the firm edits the
bid's details; nothing here is shaded or says how to edit it, so it prints as it is sent. The
client reads no rate or markup unless the scenario shows them (``[bid] show_markups``). An
empty issue date is the day the bid is opened or printed (TODAY()).
"""

from __future__ import annotations

import datetime
import math
from collections.abc import Sequence
from statistics import NormalDist

from openpyxl.styles import Alignment, Border, Font, Side
from openpyxl.utils.datetime import to_excel
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.pagebreak import Break
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import TASKS
from ..core.control import AIRBORNE, CONVENTIONAL
from ..project.alternates import PricedAt, alternate_prices, alternate_words
from ..project.block import Block
from ..project.client_prices import (
    CLIENT_MARKUPS,
    CLIENT_TASKS,
    LUMP_SUM_TASK,
    QUANTITIES,
    ClientBid,
    client_bid,
    quantity,
)
from ..project.contingency import coverage, terms_of
from ..project.estimate import Estimate
from ..project.units import ACRE, FOOT, INCH, MILE
from . import layout as L
from .address import Cell
from .cached_values import NOT_AVAILABLE, live
from .cells import Words, define, priced_names
from .counted import COUNTED
from .style import (
    FOOTER_FIRM,
    FOOTER_NAME,
    HEADER_FONT,
    MIN_SCALE,
    PAGE_POINTS,
    TITLE_FONT,
    WRAP,
    columns_points,
    cut_name,
    header,
    printed,
    protect,
    widths,
)
from .text_fit import LINE_POINTS, fit_row, row_points

__all__ = ["bid_sheet"]

_COL = L.CLIENT_COLUMNS

_RULE = Border(top=Side(style="thin"))
_LINE = "_" * 16  # a signature's line, the same length on both sides


class Item:
    """One item of a list: its words, and the condition it is shown on (None: always)."""

    def __init__(self, words: Words, condition: str | None = None, holds: bool = True) -> None:
        self.words, self.condition, self.holds = words, condition, holds


def _listed(items: Sequence[Item], bullet: str = "• ") -> Words:
    """Items one per line (a line break between them), each shown only when it holds."""
    out = Words()
    parts, shown = [], []
    for item in items:
        piece = f'CHAR(10)&"{bullet}"&{item.words.expression}'
        parts.append(piece if item.condition is None else f'IF({item.condition},{piece},"")')
        if item.holds:
            shown.append(bullet + item.words.shown)
    # MID drops the line break before the first item shown
    out.formula = [f"MID({'&'.join(parts)},2,32767)"] if parts else []
    out.value = ["\n".join(shown)]
    return out


def _slot(label: str, value: str) -> Item:
    """One of the bid's details as an item, shown when the firm has written it."""
    ref = L.detail_ref(label)
    return Item(Words().text(ref, value), f'{ref}<>""', bool(value))


def _write(
    ws: Worksheet, coord: str, words: Words, font: Font | None = None, span: bool = True
) -> None:
    """A text formula with its value; ``span``: across the page (A to C), else its cell only.
    Its row is made tall enough for the text (:mod:`.text_fit`), at the widths already set."""
    cell = live(ws, coord, f"={words.expression}", words.shown)
    cell.alignment = WRAP
    if font is not None:
        cell.font = font
    row = Cell(coord).row
    columns = _COL.letters if span else (Cell(coord).column,)
    width = sum(ws.column_dimensions[c].width for c in columns)
    if span:
        ws.merge_cells(_COL.item(row).to(_COL.amount(row)))
    size, bold = (font.sz or 11, bool(font.b)) if font is not None else (11, False)
    height = row_points(words.shown, width, size, bold)
    # a title's 14 pt line is 21 pt tall: the default row cut the firm's name at its foot
    if height > LINE_POINTS or font is TITLE_FONT:
        ws.row_dimensions[row].height = max(ws.row_dimensions[row].height or 0, height)


def _ref(text: str, value: str) -> Words:
    """A text of the Pricing sheet as the Bid shows it (empty, not 0, when it is empty)."""
    return Words().text(f'""&{text}', value)


def bid_sheet(
    wb: Workbook, ws: Worksheet, est: Estimate, trials: int, at: PricedAt | None = None
) -> None:
    """The client's Bid sheet (over the Pricing sheet, which ``trials`` also shapes); its
    alternates as the Pricing sheet prices them ``at``."""
    scenario = est.scenario
    bidder, terms, project = scenario.firm, terms_of(est), scenario.project
    x, y = scenario.values(), est.outputs
    money = '"{0}"#,##0.00;-"{0}"#,##0.00;"—"'.format(terms.currency.replace('"', ""))

    # with unit prices, column B holds "292 photos at $130.34": wider, the page as wide
    widths(ws, L.CLIENT_SCHEDULE_COLUMNS if terms.unit_prices else _COL)  # what _write fits to
    _letterhead(ws, est)
    _addressee(ws, est)

    header(ws, L.row_of(L.CLIENT_SCOPE_CELL) - 1, ["Scope and deliverables", "", ""])
    _write(ws, L.CLIENT_SCOPE_CELL, _scope(est, x, y))

    rows = L.CLIENT_ROWS
    _prices(wb, ws, est, rows, money)
    _alternates(ws, est, rows, money, at or PricedAt.of(est))
    _write(ws, _COL.item(rows["risk"]), _risk_as_chosen(est, trials))

    header(ws, rows["assumptions"], ["Assumptions", "", ""])
    _write(ws, _COL.item(rows["assumptions"] + 1), _assumptions(est))
    header(ws, rows["exclusions"], ["Exclusions", "", ""])
    _write(ws, _COL.item(rows["exclusions"] + 1), _exclusions(est))
    header(ws, rows["schedule"], ["Schedule", "", ""])
    _write(ws, _COL.item(rows["schedule"] + 1), _schedule(est, x, y))
    header(ws, rows["terms"], ["Terms", "", ""])
    days = L.detail_ref("valid for (days)")
    payment = Words().text(L.detail_ref("payment terms"), terms.payment_terms)
    validity = Words("This bid is valid for ").count(days, terms.valid_days, " day", " days")
    validity.say(" from its date.")
    _write(ws, _COL.item(rows["terms"] + 1), _listed([Item(payment), Item(validity)], ""))
    _acceptance(ws, est, rows["acceptance"])

    _pages(ws, rows)
    # the bid's number and the firm, the project, not the sheet's name: each name cut so the
    # three sections stay clear of each other (issue 43; the number is short by its limit)
    number_words = f"bid {terms.number}" if terms.number else ""
    whose = (number_words, cut_name(bidder.name, FOOTER_FIRM))
    ws.oddFooter.right.text = " · ".join(t for t in whose if t).replace("&", "&&")
    ws.print_options.horizontalCentered = True  # the margins balanced on the page
    ws.oddFooter.left.text = cut_name(project.name, FOOTER_NAME).replace("&", "&&")
    protect(ws)


#: the height of an empty row between two parts of the bid: half a line
GAP_POINTS = 7.5
#: the sections a page may begin with, each a header row: the scope, the prices, then the rest
_SECTIONS = ("assumptions", "exclusions", "schedule", "terms", "acceptance")


def _height(ws: Worksheet, first: int, last: int) -> float:
    """Rows ``first`` to ``last`` as tall as they print (a row of no height of its own: Excel's
    default 15 pt, the taller; a hidden row none)."""
    rows = (ws.row_dimensions[r] for r in range(first, last + 1))
    return sum(0.0 if d.hidden else (d.height or 15.0) for d in rows)


def _pages(ws: Worksheet, rows: dict[str, int]) -> None:
    """One page when the bid fits one at a readable scale (:data:`MIN_SCALE`); else two,
    broken before the last section that still fits the first page, so that a heading is never
    parted from its text and the second page holds more than the signatures; the letterhead is
    printed once, the footer naming the bid on every page."""
    for r in range(1, rows["end"] + 1):  # a row between parts: a gap, not a blank band
        if not ws.row_dimensions[r].hidden and all(c.value is None for c in ws[r][:3]):
            ws.row_dimensions[r].height = GAP_POINTS
    wide = columns_points(ws, _COL.item, _COL.amount)
    scale = min(1.0, PAGE_POINTS[False][0] / wide)  # the scale the page's width allows
    if min(scale, PAGE_POINTS[False][1] / _height(ws, 1, rows["end"])) >= MIN_SCALE:
        printed(ws, _COL.amount(rows["end"]), pages_tall=1)
        return
    room = PAGE_POINTS[False][1] / scale
    starts = [rows[part] for part in _SECTIONS[:-1]]  # acceptance alone is not a page
    fits = [row for row in starts if _height(ws, 1, row - 1) <= room]
    breaks = fits[-1:] or starts[:1]
    printed(ws, _COL.amount(rows["end"]), pages_tall=0)
    for row in breaks:
        ws.row_breaks.append(Break(id=row - 1))


def _letterhead(ws: Worksheet, est: Estimate) -> None:
    """The firm, and the bid's number and dates (the rows printed on every page)."""
    bidder, terms = est.scenario.firm, terms_of(est)
    head = L.CLIENT_LETTERHEAD
    _write(ws, head["firm"], _ref(L.detail_ref("firm"), bidder.name), TITLE_FONT, span=False)
    for label, value in (
        ("address", bidder.address),
        ("registration", bidder.registration),
        ("contact", bidder.contact),
    ):
        _write(ws, head[label], _ref(L.detail_ref(label), value), span=False)
    ws[L.CLIENT_BID_WORD_CELL] = "BID"
    ws[L.CLIENT_BID_WORD_CELL].font = TITLE_FONT
    number, dated, until = (L.CLIENT_HEAD_CELLS[k] for k in ("number", "date", "valid until"))
    for coord, label in ((number, "bid no."), (dated, "date"), (until, "valid until")):
        ws[_COL.detail(Cell(coord).row)] = label
        ws[_COL.detail(Cell(coord).row)].font = HEADER_FONT
        ws[_COL.detail(Cell(coord).row)].alignment = Alignment(vertical="top")
    _write(ws, number, _ref(L.detail_ref("bid number"), terms.number), span=False)
    date_ref = L.bid_meta_ref("date")
    day = datetime.date.fromisoformat(terms.date) if terms.date else datetime.date.today()
    live(ws, dated, f"=IF(ISNUMBER({date_ref}),{date_ref},TODAY())", to_excel(day))
    valid = datetime.timedelta(days=terms.valid_days)
    live(ws, until, f"={dated}+{L.detail_ref('valid for (days)')}", to_excel(day + valid))
    for coord in (dated, until):
        ws[coord].number_format = terms.number_format
        ws[coord].alignment = Alignment(horizontal="left", vertical="top")


def _addressee(ws: Worksheet, est: Estimate) -> None:
    """To whom (the client, an attention line, the address) and for what (the project)."""
    project = est.scenario.project
    client = L.bid_meta_ref("client")
    attention, address = L.bid_meta_ref("attention"), L.bid_meta_ref("client address")
    to = [  # the client, then the attention line and the address when they are given
        Item(Words("To: ").text(client, project.client)),
        Item(
            Words("Attention: ").text(attention, project.attention),
            f'{attention}<>""',
            bool(project.attention),
        ),
        Item(
            Words().text(f'""&{address}', project.client_address),
            f'{address}<>""',
            bool(project.client_address),
        ),
    ]
    _write(ws, L.CLIENT_TO_CELL, _listed(to, ""), HEADER_FONT)
    project_words = Words("Project: ").text(L.bid_meta_ref("project"), project.name)
    _write(ws, L.CLIENT_PROJECT_CELL, project_words)


_LEN, _WID = L.BLOCK_NAMES["length"], L.BLOCK_NAMES["width"]
#: the client's text in US units ([bid] units, the Pricing sheet's choice), or metric
_US = f'{L.detail_ref(L.UNITS_DETAIL)}="US"'
_METRIC = f'{L.detail_ref(L.UNITS_DETAIL)}<>"US"'


def _side(name: str, metres: float, long: tuple[float, str], short: tuple[float, str]) -> Words:
    """A block's side in the long unit (``long``: its metres and name, mi or km) from one of
    them up, else in the short one (ft or m), whole: a 3,900 ft corridor is 3,900 ft, not
    0.7 mi."""
    (big, big_unit), (small, small_unit) = long, short
    over = Words().number(f"{name}/{big!r}", metres / big, 1).say(big_unit)  # exact: 1609.344
    under = Words().number(f"{name}/{small!r}", metres / small).say(small_unit)
    return (
        Words()
        .when(f"{name}>={big!r}", metres >= big, over)
        .when(f"{name}<{big!r}", metres < big, under)
    )


def _block_words(
    expression: str,
    value: float,
    decimals: int,
    unit: str,
    block: Block,
    long: tuple[float, str],
    short: tuple[float, str],
) -> Words:
    """The area in ``unit`` and, for a block, each side in the long unit or the short one."""
    sides = (
        Words(" (")
        .then(_side(_LEN, block.length or 0.0, long, short))
        .say(" × ")
        .then(_side(_WID, block.width or 0.0, long, short))
        .say(")")
    )
    area = Words().number(expression, value, decimals).say(unit)
    return area.when(f"ISNUMBER({_LEN})", block.given, sides)


def _scope(est: Estimate, x: dict, y: dict) -> Words:
    """What the work is and delivers, in the model's own numbers."""
    monumented = x["TSM"] > 0
    block, us = est.scenario.block, est.scenario.bid.units == "US"
    area = (
        Words("Survey area of ")
        .when(
            _US,
            us,
            _block_words(
                f"A/{ACRE}", x["A"] / ACRE, 0, " acres", block, (MILE, " mi"), (FOOT, " ft")
            ),
        )
        .when(
            _METRIC,
            not us,
            _block_words("A/1000000", x["A"] / 1e6, 1, " km²", block, (1000, " km"), (1, " m")),
        )
        .say(".")
    )
    photos = (
        Words("Aerial photography at a scale of 1:")
        .number("1/S", 1 / y["S"])
        .say(" from a flying height of ")
        .when(_US, us, Words().number(f"H/{FOOT}", y["H"] / FOOT).say(" ft"))
        .when(_METRIC, not us, Words().number("H", y["H"]).say(" m"))
        .say(": about ")
        .number("NPPC", y["NPPC"])
        .say(" photographs in about ")
        .number("NST", y["NST"])
        .say(" strips.")
    )
    control = (
        Words("Control: ")
        .number("NSJ", x["NSJ"])
        .say(" new points")
        .when("TSM>0", monumented, Words(", monumented,"))
        .say(" positioned from ")
        .then(_tied_to(est))
        .say(", about ")
        .when(_US, us, Words().number(f"SD/{FOOT}", x["SD"] / FOOT).say(" ft"))
        .when(_METRIC, not us, Words().number("SD", x["SD"]).say(" m"))
        .say(" apart.")
    )
    targets = (
        Words("Targets: ")
        .number("NS", y["NS"])
        .say(" stations targeted (about ")
        .number("NS*PPS", y["NS"] * y["PPS"])
        .say(" painted and ")
        .number("NS*PDS", y["NS"] * y["PDS"])
        .say(" paneled targets), set before the flight and picked up after it.")
    )
    accuracy = (
        Words("Accuracy: 1:")
        .number("1/AE", 1 / x["AE"])
        .say(" between adjacent points (an expected error of ")
        .when(_US, us, Words().number(f"EE/{INCH}", y["EE"] / INCH, 1).say(" in"))
        .when(_METRIC, not us, Words().number("100*EE", 100 * y["EE"], 1).say(" cm"))
        .say(").")
    )
    delivered = (
        Words("Deliverables: the photo measurements and the adjusted coordinates of all ")
        .number("NS", y["NS"])
        .say(" points, with the adjustment report.")
    )
    items = [Item(w) for w in (area, photos, control, targets, accuracy, delivered)]
    return _listed([*items, _slot("scope (your own text)", est.scenario.bid.scope)])


def _scheduled(
    ws: Worksheet, row: int, task: str, price: str, est: Estimate, priced: ClientBid, i: int
) -> str:
    """A task as quantity × unit price (both to the cent): the words in column B, and the
    line's formula; without a quantity (no monuments), the task's price as it is."""
    unit, count = QUANTITIES[task]
    each = f"ROUND({price}/({count}),2)"
    schedule, currency = priced.schedule[i], est.scenario.bid.currency
    shown = (
        Words()
        .number(count, quantity(est, task))
        .say(f" {unit} at {currency}")
        .number(each, schedule[2] if schedule else 0.0, 2)
    )
    words = Words().when(f"({count})>0", schedule is not None, shown)
    live(ws, _COL.detail(row), "=" + words.expression, words.shown).alignment = Alignment(
        horizontal="right"
    )
    return f"=IF(({count})>0,ROUND(({count})*{each},2),ROUND({price},0))"


def _prices(wb: Workbook, ws: Worksheet, est: Estimate, rows: dict, money: str) -> None:
    """The client's prices: whole units line by line, the subtotal, tax and total."""
    terms = terms_of(est)
    priced = client_bid(est, terms)
    head = L.CLIENT_FIRST_PRICE_ROW - 1
    header(ws, head, ["Prices", "", f"amount ({terms.currency})"])
    ws[_COL.amount(head)].alignment = Alignment(horizontal="right", wrap_text=True)
    factor = (
        ""
        if terms.show_markups
        else f"*{L.BID_TOTAL_NAME}/{L.pricing_ref(L.AMOUNT_COL, L.DIRECT_ROW)}"
    )
    sources = [L.pricing_ref(L.AMOUNT_COL, L.FIRST_TASK_ROW + i) for i in range(len(TASKS))]
    descriptions = list(CLIENT_TASKS.values())
    if terms.show_markups:
        markup_rows = (L.CONTINGENCY_ROW, L.OVERHEAD_ROW, L.PROFIT_ROW)
        sources += [L.pricing_ref(L.AMOUNT_COL, row) for row in markup_rows]
        descriptions += list(CLIENT_MARKUPS.values())
    first = L.CLIENT_FIRST_PRICE_ROW
    for row in range(first + len(descriptions), rows["subtotal"]):
        ws.row_dimensions[row].hidden = True  # the markups' rows, when the client sees none
    last = first + len(descriptions) - 1
    # the rounding's residue: the lines add up to the bid in whole units
    residue = list(TASKS).index(LUMP_SUM_TASK) if terms.unit_prices else 0
    if terms.unit_prices:
        ws[_COL.detail(head)] = "quantity × unit price"
        ws[_COL.detail(head)].alignment = Alignment(horizontal="right")
    for i, (source, words, line) in enumerate(
        zip(sources, descriptions, priced.lines, strict=True)
    ):
        row = first + i
        ws[_COL.item(row)] = words
        formula = f"=ROUND({source}{factor if i < len(TASKS) else ''},0)"
        if i == residue:
            if terms.unit_prices:
                ws[_COL.detail(row)] = "lump sum"
                ws[_COL.detail(row)].alignment = Alignment(horizontal="right")
            others = [_COL.amount(r) for r in range(first, last + 1) if r != row]
            formula = f"=ROUND({L.BID_TOTAL_NAME},0)-SUM({','.join(others)})"
        elif terms.unit_prices and i < len(TASKS) and list(TASKS)[i] in QUANTITIES:
            formula = _scheduled(ws, row, list(TASKS)[i], f"{source}{factor}", est, priced, i)
        live(ws, _COL.amount(row), formula, line[2]).number_format = money
    sub, tax, total = rows["subtotal"], rows["tax"], rows["total"]
    ws[_COL.item(sub)] = "Subtotal"
    live(ws, _COL.amount(sub), f"=SUM({_COL.amount.span(first, sub - 1)})", priced.subtotal)
    name, rate = L.detail_ref("tax name"), L.detail_ref("tax rate")
    tax_words = (
        Words().text(name, terms.tax_name).say(" (").number(f"100*{rate}", 100 * terms.tax_rate, 1)
    )
    # no tax line at a rate of 0: its words empty, its amount shown as nothing
    no_tax = Words().when(f"{rate}<>0", terms.tax_rate != 0, tax_words.say(" %)"))
    _write(ws, _COL.item(tax), no_tax, span=False)
    live(ws, _COL.amount(tax), f"=ROUND({_COL.amount(sub)}*{rate},2)", priced.tax)
    ws[_COL.item(total)] = "Total"
    live(ws, _COL.amount(total), f"={_COL.amount(sub)}+{_COL.amount(tax)}", priced.total)
    for row in (sub, tax, total):
        ws[_COL.amount(row)].number_format = money
    ws[_COL.amount(tax)].number_format = money.rsplit(";", 1)[0] + ";"  # zero: nothing
    for column in _COL.letters:
        ws[column(sub)].border = _RULE
    ws[_COL.item(total)].font = ws[_COL.amount(total)].font = TITLE_FONT
    define(wb, L.BID_PAYABLE_NAME, L.BID, _COL.amount(total))


#: the alternates' header on the client's bid
ALTERNATES_HEADER = "Alternates: each instead of the plan priced above, against its subtotal"


def _alternates(ws: Worksheet, est: Estimate, rows: dict, money: str, at: PricedAt) -> None:
    """The alternates the bid offers, one row each (their amounts the Pricing sheet's), their
    header and the gap below them; the rows hidden when it offers none."""
    priced = alternate_prices(est, at)
    used = {f"alternate {a.number}" for a in priced}
    for part in ("alternates", *L.CLIENT_ALTERNATES, "alternates gap"):
        if part not in used and (not priced or part in L.CLIENT_ALTERNATES):
            ws.row_dimensions[rows[part]].hidden = True
    if not priced:
        return
    header(ws, rows["alternates"], [ALTERNATES_HEADER, "", f"amount ({est.scenario.bid.currency})"])
    ws[_COL.amount(rows["alternates"])].alignment = Alignment(horizontal="right", wrap_text=True)
    for alternate in priced:
        number = alternate.number
        row, amount = rows[f"alternate {number}"], L.alternate_amount_ref(number)
        kind = f'IF({amount}<0,"deductive",IF({amount}>0,"additive","no change"))'
        kind = f'IF(ISNUMBER({amount}),{kind},"not priced at these settings")'
        stale = math.isnan(alternate.amount)
        words = alternate_words(alternate)
        if stale:
            words = f"Alternate {alternate.number} (not priced at these settings): {alternate.name}"
        label = live(
            ws,
            _COL.item(row),
            f'="Alternate {number} ("&{kind}&"): "&{L.alternate_name_ref(number)}',
            words,
        )
        label.alignment = WRAP
        fit_row(ws, _COL.item(row), _COL.item)
        verb = "deduct" if alternate.amount < 0 else "add" if alternate.amount > 0 else ""
        live(
            ws,
            _COL.detail(row),
            f'=IF(ISNUMBER({amount}),IF({amount}<0,"deduct",IF({amount}>0,"add","")),"")',
            "" if stale else verb,
        ).alignment = Alignment(horizontal="right", vertical="top")
        shown = NOT_AVAILABLE if stale else abs(alternate.amount)
        live(ws, _COL.amount(row), f"=ABS({amount})", shown).number_format = money


def _risk(est: Estimate, trials: int) -> Words:
    """The bid's risk in plain words: what the allowance covers, never how it is computed."""
    terms = terms_of(est)
    cover = L.pricing_ref(L.SETTING_COL, L.CONTINGENCY_ROW)
    words = Words(
        "The price includes an allowance for the usual uncertainties of field work (weather, "
        "access, lost targets), large enough to cover the cost of the work in "
    )
    if trials:
        covered = coverage(est, terms)
        words.number(f"100*{cover}", 100 * covered).say(" % of the ")
        words.number(COUNTED, est.monte_carlo.counted).say(" projects our cost model simulated.")
    else:
        covered = NormalDist().cdf(terms.z)
        words.say("about ").number(f"100*{cover}", 100 * covered).say(
            " % of cases, by our cost model."
        )
    if terms.show_markups:
        tpcost, sigma = priced_names(est)
        words.say(" Its direct cost is estimated at ").text(
            L.bid_meta_ref("currency"), terms.currency
        )
        words.number(tpcost, est.total).say(" ± ").text(L.bid_meta_ref("currency"), terms.currency)
        words.number(sigma, est.sigma).say(" (one standard deviation).")
    return words


def _risk_as_chosen(est: Estimate, trials: int) -> Words:
    """The risk as the firm chose to state it (``[bid] risk_statement``, editable on the
    Pricing sheet): the plain sentence, nothing, or the firm's own words."""
    plain, chosen = _risk(est, trials), est.scenario.bid.risk_statement
    choice = L.detail_ref("risk statement (plain, none or your own words)")
    shown = "" if chosen == "none" else plain.shown if chosen == "plain" else chosen
    return Words().text(
        f'IF({choice}="none","",IF(OR({choice}="plain",{choice}=""),{plain.expression},""&{choice}))',
        shown,
    )


def _tied_to(est: Estimate) -> Words:
    """The control the new points are positioned from: the existing points (the paper's), or
    a control method's GPS points (and, airborne, the camera positions)."""
    method, x = est.scenario.control.method, est.input_values()
    if method == CONVENTIONAL:
        return Words().number("NSI", x["NSI"]).say(" existing control points")
    points = Words().number("NGPS", x["NGPS"]).say(" GPS ground control points")
    if method == AIRBORNE:  # the ground control it may still have
        camera = Words("GPS camera positions at exposure (airborne GPS)")
        return camera.when("NGPS>0", x["NGPS"] > 0, Words(" and ").then(points))
    return points


def _control_assumption(est: Estimate) -> Words:
    """What the bid assumes of its control: the existing points' state, or GPS's sky."""
    method, x = est.scenario.control.method, est.input_values()
    if method == CONVENTIONAL:
        return (
            Words("The ")
            .number("NSI", x["NSI"])
            .say(" existing control points are recoverable and of the accuracy required.")
        )
    if method == AIRBORNE:
        return Words(
            "The aircraft's GPS receiver and a base station on a known point record every flight."
        )
    return (
        Words("Each of the ")
        .number("NGPS", x["NGPS"])
        .say(" GPS ground control points has an open sky for its GPS observation.")
    )


def _assumptions(est: Estimate) -> Words:
    x, year = est.scenario.values(), est.scenario.project.cost_year
    control = _control_assumption(est)
    weather = (
        Words("The weather allows the flight within ")
        .count("DUF", x["DUF"], " day", " days")
        .say(" of the targets being set; further standby days are charged at cost.")
    )
    cost_year = L.bid_meta_ref("cost year")
    rates = Words("The rates are those of ").text(cost_year, str(year or "")).say(".")
    items = [Item(control), Item(weather), Item(rates, f'{cost_year}<>""', year is not None)]
    for i in range(L.LIST_SLOTS):
        items.append(_slot(f"assumption {i + 1}", _nth(est.scenario.bid.assumptions, i)))
    return _listed(items)


def _exclusions(est: Estimate) -> Words:
    monumented = est.scenario.values()["TSM"] > 0
    monuments = Words("Monumentation: the new points are marked by targets only.")
    items = [Item(monuments, "TSM=0", not monumented)]
    for i in range(L.LIST_SLOTS):
        items.append(_slot(f"exclusion {i + 1}", _nth(est.scenario.bid.exclusions, i)))
    return _listed(items)


def _nth(items: Sequence[str], i: int) -> str:
    return items[i] if i < len(items) else ""


def _schedule(est: Estimate, x: dict, y: dict) -> Words:
    """The work's duration in the model's days, then the firm's own schedule."""
    pick_up = (
        Words(" and ")
        .count("TPUD", y["TPUD"], " day", " days")
        .say(" of picking up the targets after it")
    )
    field = (
        Words("Field work: about ")
        .count("TD", y["TD"], " day", " days")
        .say(" of targeting before the flight")
        .when("TPUD>=0.5", y["TPUD"] >= 0.5, pick_up)  # never "0 days of picking up"
        .when(
            "MD>0",
            y["MD"] > 0,
            Words("; about ").count("MD", y["MD"], " day", " days").say(" of monumentation"),
        )
        .say(".")
    )
    office = (
        Words("Office work: about ")
        .count("PMRAC/CPOP", y["PMRAC"] / x["CPOP"], " person-day", " person-days")
        .say(" of photo measurement, reduction and adjustment after the flight.")
    )
    own = _slot("schedule (your own text)", est.scenario.bid.schedule)
    return _listed([Item(field), Item(office), own])


def _acceptance(ws: Worksheet, est: Estimate, row: int) -> None:
    """Signature lines: the client's on the left, the firm's on the right."""
    project, bidder, terms = est.scenario.project, est.scenario.firm, est.scenario.bid
    header(ws, row, ["Acceptance", "", ""])
    client, firm = L.bid_meta_ref("client"), L.detail_ref("firm")
    who = Words("Accepted for ").text(
        f'IF({client}="","the client",{client})', project.client or "the client"
    )
    _write(ws, _COL.item(row + 1), who.say(":"), span=False)
    ours = Words("For ").text(f'IF({firm}="","the firm",{firm})', bidder.name or "the firm")
    _write(ws, _COL.detail(row + 1), ours.say(":"), span=False)
    ws.merge_cells(_COL.detail(row + 1).to(_COL.amount(row + 1)))
    ws.row_dimensions[row + 1].height = None  # measured again, the firm's line at B to C
    fit_row(ws, _COL.item(row + 1), _COL.item)
    fit_row(ws, _COL.detail(row + 1), _COL.amount)
    estimator = L.bid_meta_ref("estimator")
    named = Words("Name and title: ").text(
        f'IF({estimator}="","{_LINE}",{estimator})', terms.estimator or _LINE
    )
    for i, label in enumerate(("Signature", "Name and title", "Date")):  # the same both sides
        r = row + 2 + i
        ws[_COL.item(r)] = f"{label}: {_LINE}"
        ours = named if i == 1 else Words(f"{label}: {_LINE}")
        _write(ws, _COL.detail(r), ours, span=False)
        ws.merge_cells(_COL.detail(r).to(_COL.amount(r)))
        ws.row_dimensions[r].height = 24
        fit_row(
            ws, _COL.detail(r), _COL.amount
        )  # a long name and title wraps inside its two columns
        ws[_COL.item(r)].alignment = ws[_COL.detail(r)].alignment = Alignment(
            vertical="bottom", wrap_text=True
        )
