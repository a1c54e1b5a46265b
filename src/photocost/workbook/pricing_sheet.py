"""The Pricing sheet, what the firm keeps: the project's metadata, line items at cost by task,
the markups and their basis, the bid in words, the Risk figures, and the bid's details (the
firm, number, scope, assumptions, ...) that the client's Bid sheet shows.

Live formulas over the model. The markups follow
:mod:`photocost.bid.lines`: the contingency (by default the Trials sheet's Monte Carlo
percentile less TPCOST; or z·sigma, z a number of sigmas or NORMSINV of a percentile), overhead
on direct cost plus contingency, profit on all of that. Whatever the basis, the sheet states
the share of the simulated outcomes the contingency covers.
"""

from __future__ import annotations

import datetime
import math
from statistics import NormalDist

from openpyxl.styles import Alignment
from openpyxl.utils import column_index_from_string
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import COMPONENTS
from ..project.alternates import PricedAt
from ..project.bid_terms import BASIS_LABELS, LIST_SLOTS, UNIT_SYSTEMS, BidTerms
from ..project.contingency import coverage, markups, risk_answers, terms_of
from ..project.estimate import Estimate
from . import layout as L
from .address import Column, span
from .alternate_rows import alternates_rows
from .cached_values import NOT_AVAILABLE, fixed, general, live, record
from .cells import define, priced_names, task_rows
from .counted import COUNTED, UNPRICED, counted_percentile, share_at_most
from .layout import (
    BASIS_ROW,
    BID_TOTAL_NAME,
    CONTINGENCY_ROW,
    DIRECT_ROW,
    FIRST_TASK_ROW,
    OVERHEAD_ROW,
    PERCENTILE_ROW,
    PROFIT_ROW,
    SIGMAS_ROW,
    TOTAL_ROW,
    UNITS_DETAIL,
)
from .sheet_formulas import normal_cdf
from .style import (
    FRACTION,
    HEADER_FONT,
    TITLE_FONT,
    WRAP,
    editable,
    header,
    money_format,
    printed,
    protect,
    text,
    widths,
    wrapped,
)
from .text_fit import LINE_POINTS, fit_row

__all__ = ["pricing_sheet"]

#: the columns of the settings and of the amounts
ITEM, SETTING, AMOUNT = L.PRICING_COLUMNS.item, L.SETTING_COL, L.AMOUNT_COL


#: a rate is typed as the fraction it is, in every spreadsheet the same (style.FRACTION)
AS_FRACTION = " (0.15 = 15 %)"
RATE_RULE = "A rate is a fraction from 0 to 1: type 0.15 (or 15%) for 15 %."


def _validated(ws: Worksheet, cell: str, dv: DataValidation, message: str) -> None:
    dv.error = message
    dv.errorTitle = "value outside its valid range"
    dv.showErrorMessage = True
    dv.add(cell)
    ws.add_data_validation(dv)


def pricing_sheet(
    wb: Workbook, ws: Worksheet, est: Estimate, trials: int, at: PricedAt | None = None
) -> None:
    """The Pricing sheet; with ``trials`` 0 (no Risk sheet) the contingency is the normal's;
    the bid's alternates priced ``at`` (by default at the workbook's own settings)."""
    terms = terms_of(est)
    money = money_format(terms.currency)
    _metadata(ws, est, terms)
    _direct_cost(ws, est, money)
    labels = _contingency_settings(ws, terms, trials)
    bid, reserve, covers = _markups(wb, ws, est, terms, labels, money)
    _bid_in_words(ws, est, terms, bid, reserve, covers)
    if trials:
        _risk_words(ws, est)
    for row in (L.WORDS_ROW, L.WORDS_ROW + 1, L.RISK_WORDS_ROW):
        ws.merge_cells(ITEM(row).to(AMOUNT(row)))
        ws[ITEM(row)].alignment = WRAP
    ws.row_dimensions[L.WORDS_ROW].height = 64
    ws.row_dimensions[L.WORDS_ROW + 1].height = 30
    ws.row_dimensions[L.RISK_WORDS_ROW].height = 45
    last = _details(ws, est)
    widths(ws, L.PRICING_COLUMNS)
    last = alternates_rows(ws, est, at or PricedAt.of(est), trials) or last
    # the title wraps on the page: a project's name at its limit ran off its edge (issue 43)
    wrapped(ws, L.TITLE_CELL, AMOUNT, LINE_POINTS)
    fit_row(ws, L.TITLE_CELL, AMOUNT)
    for cell in [*map(L.bid_meta_cell, L.BID_META), *map(L.detail_cell, L.BID_DETAILS)]:
        fit_row(ws, cell, AMOUNT)  # a three-line address clear of the attention line
    for row in (L.WORDS_ROW, L.WORDS_ROW + 1, L.RISK_WORDS_ROW):
        fit_row(ws, ITEM(row), AMOUNT)
    printed(ws, AMOUNT(last), title_rows="1:2")  # one page wide, as many down as it takes
    protect(ws)


#: the currency's label: not editable in the workbook, where every money format and unit
#: label ("$/h") is written in it; the scenario's [bid] currency sets it (issue 39)
FIXED_CURRENCY = "currency (the scenario's: rebuild to change)"


def _metadata(ws: Worksheet, est: Estimate, terms: BidTerms) -> None:
    """The title, and the project's metadata: editable, the one place the workbook keeps it."""
    project = est.scenario.project
    live(ws, L.TITLE_CELL, f'="Pricing: "&{L.bid_meta_cell("project")}', f"Pricing: {project.name}")
    ws[L.TITLE_CELL].font = TITLE_FONT
    ws[L.SUBTITLE_CELL] = (
        "Internal: the firm's costs, markups and risk (Crossfield's 1985 cost model and its "
        "error routine). Yellow cells are editable; the Bid sheet is what the client reads."
    )
    wrapped(ws, L.SUBTITLE_CELL, AMOUNT, 30)
    meta = {
        "project": project.name,
        "client": project.client or None,
        "client address": project.client_address or None,
        "attention": project.attention or None,
        "estimator": terms.estimator or None,
        "date": datetime.date.fromisoformat(terms.date) if terms.date else None,
        "cost year": project.cost_year,
        "currency": terms.currency,
        "notes": project.notes or None,
    }
    for label in L.BID_META:
        cell = L.bid_meta_cell(label)
        ws[ITEM(L.row_of(cell))] = FIXED_CURRENCY if label == "currency" else label
        ws[ITEM(L.row_of(cell))].alignment = Alignment(vertical="top")
        if isinstance(meta[label], str):
            text(ws[cell], meta[label])  # a client's name is text, even one that starts with =
        else:
            ws[cell] = meta[label]
        if label != "currency":  # every money format and unit label is written in it
            editable(ws[cell])
        ws[cell].alignment = WRAP
        ws.merge_cells(span(cell, AMOUNT(L.row_of(cell))))
    ws[L.bid_meta_cell("date")].number_format = terms.number_format
    ws[L.bid_meta_cell("date")].alignment = Alignment(horizontal="left", vertical="top")
    _validated(
        ws,
        L.bid_meta_cell("date"),
        DataValidation(type="date", operator="greaterThan", formula1="1"),
        "The date is a date (empty: the bid is dated the day it is printed).",
    )
    # the notes wrap across the merged cells: about 55 characters a line, at least 3 lines
    lines = max(3, math.ceil(len(project.notes or "") / 55))
    ws.row_dimensions[L.row_of(L.bid_meta_cell("notes"))].height = 15 * lines


def _direct_cost(ws: Worksheet, est: Estimate, money: str) -> None:
    """The line items at cost, one row per task by component, and their sums: TPCOST."""
    header(ws, FIRST_TASK_ROW - 1, ["line item", "", *COMPONENTS, "amount"], numbers_from=2)
    last_task = DIRECT_ROW - 1
    first_col = column_index_from_string(L.SETTING_COL)
    task_rows(ws, est, FIRST_TASK_ROW, first_col, money, priced=True)
    direct = DIRECT_ROW
    ws[ITEM(direct)] = (
        "direct cost ("
        + ("TPCOST" if est.priced == "TPCOST" else "CTPCOST: with the firm's factors")
        + ")"
    )
    costs = est.priced_task_costs().values()
    sums = [sum(parts[c] for parts in costs) for c in COMPONENTS]
    for j, value in enumerate([*sums, sum(sum(parts.values()) for parts in costs)]):
        col = Column(first_col + j)  # the components, then the amount
        live(ws, col(direct), f"=SUM({col.span(FIRST_TASK_ROW, last_task)})", value)
        ws[col(direct)].number_format = money
        ws[col(direct)].font = HEADER_FONT
    ws[ITEM(direct)].font = HEADER_FONT


def _contingency_settings(ws: Worksheet, terms: BidTerms, trials: int) -> dict[str, str]:
    """The contingency's basis, percentile and sigmas (editable, validated); the bases the
    list offers (no Monte Carlo without trials)."""
    header(ws, BASIS_ROW - 1, ["markups", "", "setting", "", "", "amount"])
    labels = {k: v for k, v in BASIS_LABELS.items() if trials or k != "montecarlo"}
    rows = {
        BASIS_ROW: (
            f"contingency basis: {', '.join(labels.values())}".replace(", sigmas", " or sigmas"),
            labels.get(terms.contingency_mode, labels["normal"]),
        ),
        PERCENTILE_ROW: (
            "contingency percentile P (Monte Carlo, or of the normal)",
            terms.contingency_percentile,
        ),
        SIGMAS_ROW: ("contingency in sigmas (when the basis is sigmas)", terms.contingency_sigmas),
    }
    for row, (label, value) in rows.items():
        ws[ITEM(row)] = label
        ws[SETTING(row)] = value
        editable(ws[SETTING(row)])
    _validated(
        ws,
        SETTING(BASIS_ROW),
        DataValidation(type="list", formula1='"' + ",".join(labels.values()) + '"'),
        "The basis is " + ", ".join(labels.values()) + ".",
    )
    _validated(
        ws,
        SETTING(PERCENTILE_ROW),
        DataValidation(type="decimal", operator="between", formula1="50", formula2="99.9"),
        "The percentile is between 50 and 99.9.",
    )
    _validated(
        ws,
        SETTING(SIGMAS_ROW),
        DataValidation(type="decimal", operator="between", formula1="0", formula2="10"),
        "The sigmas are between 0 and 10.",
    )
    return labels


def _markups(
    wb: Workbook,
    ws: Worksheet,
    est: Estimate,
    terms: BidTerms,
    labels: dict[str, str],
    money: str,
) -> tuple[float, float, tuple[str, str]]:
    """The contingency (with the share it covers), overhead, profit and the BID TOTAL; the
    bid, the contingency, and the coverage's words (formula, value)."""
    basis, percentile, sigmas = map(SETTING, (BASIS_ROW, PERCENTILE_ROW, SIGMAS_ROW))
    direct, cont, over, profit, total = map(
        AMOUNT, (DIRECT_ROW, CONTINGENCY_ROW, OVERHEAD_ROW, PROFIT_ROW, TOTAL_ROW)
    )
    covered_cell = SETTING(CONTINGENCY_ROW)
    z = f'IF({basis}="{labels["sigmas"]}",{sigmas},NORMSINV({percentile}/100))'
    tpcost, sigma_name = priced_names(est)
    reserve, overhead, profit_amount = markups(est, terms)
    if "montecarlo" in labels:
        ws[ITEM(CONTINGENCY_ROW)] = "contingency (setting: the share of trials it covers)"
        ws[cont] = (
            f'=IF({basis}="{labels["montecarlo"]}",{counted_percentile(f"{percentile}/100")}'
            f"-{tpcost},"
            f"{z}*{sigma_name})"
        )
        covered = coverage(est, terms)
        live(ws, covered_cell, f"={share_at_most(f'({tpcost}+{cont})')}", covered)
        covers = (
            f'" covers the direct cost in "&FIXED(100*{covered_cell},1)&" % of "&FIXED('
            f'{COUNTED},0)&" simulated outcomes"&IF({basis}="{labels["normal"]}"," (the normal '
            f'approximation claims "&{percentile}&" %)","")&"."'
        )
        claims = f" (the normal approximation claims {general(terms.contingency_percentile)} %)"
        covers_words = (
            f" covers the direct cost in {fixed(100 * covered, 1)} % of "
            f"{fixed(est.monte_carlo.counted)} simulated outcomes"
            f"{claims if terms.contingency_mode == 'normal' else ''}."
        )
    else:
        ws[ITEM(CONTINGENCY_ROW)] = (
            "contingency (setting: the share it covers, normal approximation)"
        )
        ws[cont] = f"={z}*{sigma_name}"
        covered = NormalDist().cdf(terms.z)
        live(ws, covered_cell, f"={normal_cdf(z)}", covered)
        covers = (
            f'" covers the direct cost in about "&FIXED(100*{covered_cell},0)&" % of outcomes '
            '(normal approximation)."'
        )
        covers_words = (
            f" covers the direct cost in about {fixed(100 * covered)} % of outcomes "
            "(normal approximation)."
        )
    record(ws, cont, reserve)
    ws[covered_cell].number_format = "0.0%"
    rates = {OVERHEAD_ROW: terms.overhead, PROFIT_ROW: terms.profit}
    ws[ITEM(OVERHEAD_ROW)] = f"overhead on direct cost and contingency{AS_FRACTION}"
    ws[SETTING(OVERHEAD_ROW)] = rates[OVERHEAD_ROW]
    live(ws, over, f"={SETTING(OVERHEAD_ROW)}*({direct}+{cont})", overhead)
    ws[ITEM(PROFIT_ROW)] = f"profit on all of the above{AS_FRACTION}"
    ws[SETTING(PROFIT_ROW)] = rates[PROFIT_ROW]
    live(ws, profit, f"={SETTING(PROFIT_ROW)}*({direct}+{cont}+{over})", profit_amount)
    for row in rates:
        editable(ws[SETTING(row)])
        ws[SETTING(row)].number_format = FRACTION
        _validated(
            ws,
            SETTING(row),
            DataValidation(type="decimal", operator="between", formula1="0", formula2="1"),
            RATE_RULE,
        )
    for cell in (cont, over, profit):
        ws[cell].number_format = money
    ws[ITEM(TOTAL_ROW)] = "BID TOTAL"
    bid = est.total + reserve + overhead + profit_amount
    live(ws, total, f"={direct}+{cont}+{over}+{profit}", bid)
    ws[ITEM(TOTAL_ROW)].font = ws[total].font = TITLE_FONT
    ws[total].number_format = money
    define(wb, BID_TOTAL_NAME, L.PRICING, total)
    return bid, reserve, (covers, covers_words)


def _bid_in_words(
    ws: Worksheet,
    est: Estimate,
    terms: BidTerms,
    bid: float,
    reserve: float,
    covers: tuple[str, str],
) -> None:
    """The bid, the direct cost's estimate and the contingency in a sentence; the limits of
    validity in another."""
    c = L.bid_meta_cell("currency")
    m, t, sd = terms.currency, est.total, est.sigma
    total, cont = AMOUNT(TOTAL_ROW), AMOUNT(CONTINGENCY_ROW)
    tpcost, sigma = priced_names(est)
    live(
        ws,
        ITEM(L.WORDS_ROW),
        f'="The bid is "&{c}&FIXED({total},0)&". The direct cost is estimated at "&{c}'
        f'&FIXED({tpcost},0)&" ± "&{c}&FIXED({sigma},0)&" (1 sigma), likely between "'
        f'&{c}&FIXED({tpcost}-{sigma},0)&" and "&{c}&FIXED({tpcost}+{sigma},0)'
        f'&". The contingency of "&{c}&FIXED({cont},0)&{covers[0]}',
        f"The bid is {m}{fixed(bid)}. The direct cost is estimated at {m}{fixed(t)} ± "
        f"{m}{fixed(sd)} (1 sigma), likely between {m}{fixed(t - sd)} and {m}{fixed(t + sd)}. "
        f"The contingency of {m}{fixed(reserve)}{covers[1]}",
    )
    count = len(est.warnings)
    live(
        ws,
        ITEM(L.WORDS_ROW + 1),
        f'=IF({L.WARNINGS_NAME}=0,"All limits of validity of the model hold.",'
        f'{L.WARNINGS_NAME}&" limit(s) of validity broken: see the Checks sheet.")',
        f"{count} limit(s) of validity broken: see the Checks sheet."
        if count
        else "All limits of validity of the model hold.",
    )


def _risk_words(ws: Worksheet, est: Estimate) -> None:
    """The Risk sheet's figures in one sentence, for the firm (the client reads none of them)."""
    mc, m = est.monte_carlo, est.scenario.bid.currency
    cur = L.bid_meta_cell("currency")
    stats = ("P50", "P80", "P90")
    low, high, loses = (
        f"{L.RISK}!{L.absolute(L.risk_answer_cell(a, c))}"
        for a, c in (("low", "B"), ("low", "C"), ("loses", "B"))
    )
    formula = (
        f'="Risk: over "&FIXED({COUNTED},0)&" simulated outcomes"&IF({UNPRICED}>0," ("'
        f'&FIXED({UNPRICED},0)&" the model cannot price, counted as costing more than any '
        f'priced one), the priced ones average "," the direct cost averages ")&{cur}&FIXED('
        f"{_risk_ref('mean')},0)"
        + "".join(f'&", {s} "&{cur}&FIXED({_risk_ref(s)},0)' for s in stats)
        + f'&". The bid\'s P"&{L.SETTING_COL(L.PERCENTILE_ROW)}&" is "&{cur}&FIXED({low},0)&'
        f'" to "&{cur}&FIXED({high},0)&" (95 %, from these trials); the job loses money at '
        f'the price in "&FIXED(100*{loses},1)&" % of them."'
    )
    answers = risk_answers(est, terms_of(est))
    shown = [mc.mean, *(mc.percentile(float(s[1:])) for s in stats), answers.low, answers.high]
    if any(math.isinf(v) for v in shown):  # FIXED of a percentile among the unpriced: #N/A
        live(ws, ITEM(L.RISK_WORDS_ROW), formula, NOT_AVAILABLE)
        return
    value = (
        f"Risk: over {fixed(mc.counted)} simulated outcomes"
        + (
            f" ({fixed(mc.excluded)} the model cannot price, counted as costing more than any "
            "priced one), the priced ones average "
            if mc.excluded
            else " the direct cost averages "
        )
        + f"{m}{fixed(mc.mean)}"
        + "".join(f", {s} {m}{fixed(mc.percentile(float(s[1:])))}" for s in stats)
        + f". The bid's P{est.scenario.bid.contingency_percentile:g} is {m}"
        f"{fixed(answers.low)} to {m}{fixed(answers.high)} (95 %, from these trials); the job "
        f"loses money at the price in {fixed(100 * answers.loses, 1)} % of them."
    )
    live(ws, ITEM(L.RISK_WORDS_ROW), formula, value)


def _risk_ref(stat: str) -> str:
    return L.risk_stat_cell(stat).on(L.RISK)


def _details(ws: Worksheet, est: Estimate) -> int:
    """The bid's details, editable, from :data:`~L.DETAILS_FIRST_ROW`; the last row."""
    bidder, terms = est.scenario.firm, est.scenario.bid
    header(
        ws, L.DETAILS_FIRST_ROW - 1, ["bid details (the Bid sheet shows them)", "", "", "", "", ""]
    )
    values: dict[str, object] = {
        "firm": bidder.name,
        "address": bidder.address,
        "registration": bidder.registration,
        "contact": bidder.contact,
        "bid number": terms.number,
        "valid for (days)": terms.valid_days,
        "tax name": terms.tax_name,
        "tax rate": terms.tax_rate,
        "scope (your own text)": terms.scope,
        "schedule (your own text)": terms.schedule,
        "payment terms": terms.payment_terms,
        "risk statement (plain, none or your own words)": terms.risk_statement,
        UNITS_DETAIL: terms.units,
        "markups shown to the client": "yes" if terms.show_markups else "no",
        "unit prices shown to the client": "yes" if terms.unit_prices else "no",
    }
    for kind, items in (("assumption", terms.assumptions), ("exclusion", terms.exclusions)):
        for i in range(LIST_SLOTS):
            values[f"{kind} {i + 1}"] = items[i] if i < len(items) else ""
    for label in L.BID_DETAILS:
        cell = L.detail_cell(label)
        row = cell[1:]
        ws[ITEM(row)] = label + (AS_FRACTION if cell == L.detail_cell("tax rate") else "")
        ws[ITEM(row)].alignment = Alignment(vertical="top")
        value = values[label]
        if isinstance(value, str):
            text(ws[cell], value or None)
        else:
            ws[cell] = value
        ws.merge_cells(span(cell, AMOUNT(row)))
        ws[cell].alignment = WRAP
        if label not in L.LAYOUT_DETAILS:
            editable(ws[cell])
    for label, key in zip(L.LAYOUT_DETAILS, ("show_markups", "unit_prices"), strict=True):
        ws[ITEM(L.row_of(L.detail_cell(label)))] = f"{label} ([bid] {key})"
    days, rate = L.detail_cell("valid for (days)"), L.detail_cell("tax rate")
    _validated(
        ws,
        days,
        DataValidation(type="whole", operator="between", formula1="1", formula2="3650"),
        "The bid is valid for 1 to 3,650 days.",
    )
    _validated(
        ws,
        rate,
        DataValidation(type="decimal", operator="between", formula1="0", formula2="1"),
        RATE_RULE,
    )
    _validated(
        ws,
        L.detail_cell(UNITS_DETAIL),
        DataValidation(type="list", formula1=f'"{",".join(UNIT_SYSTEMS)}"'),
        'The client\'s text is in "metric" or "US" units.',
    )
    ws[rate].number_format = FRACTION
    ws[days].alignment = ws[rate].alignment = Alignment(horizontal="left", vertical="top")
    return int(L.detail_cell(list(L.BID_DETAILS)[-1])[1:])
