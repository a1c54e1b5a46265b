"""The Risk sheet's answers at the bid's price: what an estimator asks of the trials.

The chance that the direct cost exceeds the direct cost the bid prices (TPCOST + contingency),
the chance that the job loses money at the bid's price (its direct cost plus the overhead on it,
at the bid's rate, above the price before tax), the expected margin, and how precise the bid's
percentile is: a distribution-free 95 % interval from the trials' order statistics (CRITBINOM),
and the trials that would pin it to about ± 1 point of probability. Live formulas over the
Trials and Pricing sheets; the reference is :func:`~photocost.project.contingency.risk_answers`.
"""

from __future__ import annotations

from openpyxl.worksheet.worksheet import Worksheet

from ..core.precision import CONFIDENCE
from ..project.contingency import RiskAnswers, risk_answers, terms_of
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import live
from .cells import priced_names
from .counted import COUNTED, ranked, share_above, shown
from .style import currency_of, header, money_format

__all__ = ["price_answers"]


def price_answers(ws: Worksheet, est: Estimate) -> RiskAnswers:
    """The answers, one a row from :data:`~L.RISK_ANSWER_FIRST_ROW`: label, value(s); returned
    for the S-curve's marks."""
    answers = risk_answers(est, terms_of(est))
    cell = {a: L.risk_answer_cell(a) for a in L.RISK_ANSWERS}
    kept, n = L.TRIAL_COST_NAME, COUNTED
    tpcost = priced_names(est)[0]
    rate = L.pricing_ref(L.SETTING_COL, L.OVERHEAD_ROW)
    p = f"{L.pricing_ref(L.SETTING_COL, L.PERCENTILE_ROW)}/100"
    tail = (1 - CONFIDENCE) / 2
    rows = {
        "priced": (
            f"priced direct cost ({tpcost} + contingency)",
            f"={tpcost}+{L.pricing_ref(L.AMOUNT_COL, L.CONTINGENCY_ROW)}",
        ),
        "exceeds": (
            "chance the direct cost exceeds it",
            f"={share_above(cell['priced'])}",
        ),
        "price": ("the bid's price before tax", f"={L.BID_TOTAL_NAME}"),
        "break_even": (
            "break-even: price ÷ (1 + overhead)",
            f"={cell['price']}/(1+{rate})",
        ),
        "loses": (
            "chance of a loss (cost + overhead > price)",
            f"={share_above(cell['break_even'])}",
        ),
        "margin": (
            "expected margin at the bid's price",
            f"={cell['price']}-(1+{rate})*AVERAGE({kept})",
        ),
        "low": (
            "95 % interval of the bid's percentile from these trials",
            f"={ranked(f'MAX(1,CRITBINOM({n},{p},{tail:g}))')}",
        ),
        "trials_needed": (
            "trials for ± 1 point of probability",
            f"=ROUNDUP(NORMSINV({1 - tail:g})^2*{p}*(1-{p})/0.01^2,0)",
        ),
    }
    money = money_format(currency_of(ws))
    # the interval's top beside its bottom: the trials', not the normal approximation's column
    header(ws, L.RISK_ANSWER_FIRST_ROW - 1, ("at the bid's price", "the trials", "interval's top"))
    for answer, (label, formula) in rows.items():
        ws[L.RISK_TABLE.what(cell[answer].row)] = label
        live(ws, cell[answer], formula, shown(getattr(answers, answer))).number_format = (
            "0.0%"
            if answer in ("exceeds", "loses")
            else "#,##0"
            if answer == "trials_needed"
            else money
        )
    label = L.RISK_TABLE.what(cell["low"].row)
    live(
        ws,
        label,
        f'="95 % interval of the bid\'s P"&{L.pricing_ref(L.SETTING_COL, L.PERCENTILE_ROW)}'
        '&" (from the trials)"',
        f"95 % interval of the bid's P{est.scenario.bid.contingency_percentile:g} (from the "
        "trials)",
    )
    top = L.risk_answer_cell("low", L.RISK_TABLE.normal)
    high = ranked(f"MIN({n},CRITBINOM({n},{p},{1 - tail:g})+1)")
    live(ws, top, f"={high}", shown(answers.high))
    ws[top].number_format = money
    return answers
