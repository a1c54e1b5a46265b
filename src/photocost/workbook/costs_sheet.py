"""The Costs sheet: the cost by task and component, TPCOST, its sigma and likely range."""

from __future__ import annotations

from openpyxl.styles import Font
from openpyxl.utils import get_column_letter
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import COMPONENTS, TASKS
from ..core.limits import NO_EFFECT_NOTE
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import live
from .cells import task_rows
from .style import currency_of, header, money_format, printed, protect, title, widths

__all__ = ["costs_sheet"]


def costs_sheet(ws: Worksheet, est: Estimate) -> None:
    """The breakdown by task and component, the total, its sigma and range, and the checks."""
    money = money_format(currency_of(ws))
    title(ws, "Costs", "Cost by task and component, the total and its 1-sigma uncertainty.")
    labels = ["task", *COMPONENTS, "total", "share"]
    header(ws, 4, labels, numbers_from=1)
    first = 5
    task_rows(ws, est, first, 2, money)
    tpcost, sigma = est.tpcost, est.budget.sigma
    for i, parts in enumerate(est.task_costs().values()):
        share = sum(parts.values()) / tpcost
        live(ws, f"F{first + i}", f"=E{first + i}/TPCOST", share).number_format = "0.0%"
    total = first + len(TASKS)
    ws[f"A{total}"] = "total"
    for j, name in enumerate(COMPONENTS.values()):
        column = get_column_letter(2 + j)
        value = est.outputs[name]
        live(ws, f"{column}{total}", f"={name}", value).number_format = money_format(
            currency_of(ws)
        )
        share = live(ws, f"{column}{total + 1}", f"={name}/TPCOST", value / tpcost)
        share.number_format = "0.0%"
    live(ws, f"E{total}", "=TPCOST", tpcost).number_format = money
    shares = sum(sum(parts.values()) / tpcost for parts in est.task_costs().values())
    live(ws, f"F{total}", f"=SUM(F{first}:F{total - 1})", shares).number_format = "0.0%"
    ws[f"A{total + 1}"] = "share"

    row = total + 3
    rows = [
        ("Total project cost (TPCOST)", "=TPCOST", money, tpcost),
        ("1-sigma uncertainty", f"={L.SIGMA_NAME}", money, sigma),
        (
            "likely range, low (TPCOST − sigma)",
            f"=TPCOST-{L.SIGMA_NAME}",
            money,
            tpcost - sigma,
        ),
        (
            "likely range, high (TPCOST + sigma)",
            f"=TPCOST+{L.SIGMA_NAME}",
            money,
            tpcost + sigma,
        ),
        ("relative uncertainty", f"={L.SIGMA_NAME}/TPCOST", "0.0%", sigma / tpcost),
    ]
    for k, (label, formula, fmt, value) in enumerate(rows):
        ws[f"A{row + k}"] = label
        live(ws, f"B{row + k}", formula, value).number_format = fmt
    ws[f"A{row}"].font = ws[f"B{row}"].font = Font(bold=True, size=12)
    row += len(rows) + 1
    ws[f"A{row}"] = "validity checks"
    count = len(est.warnings)
    live(
        ws,
        f"B{row}",
        f'=IF({L.WARNINGS_NAME}=0,"all limits of the model hold",'
        f'{L.WARNINGS_NAME}&" warning(s): see the Checks sheet")',
        "all limits of the model hold"
        if not count
        else f"{count} warning(s): see the Checks sheet",
    )
    ws[f"A{row + 1}"] = NO_EFFECT_NOTE
    widths(ws, A=40, B=16, C=16, D=16, E=16, F=10)
    printed(ws, f"F{row + 1}")
    protect(ws)
