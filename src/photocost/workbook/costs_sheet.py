"""The Costs sheet: the cost by task and component, TPCOST, its sigma and likely range."""

from __future__ import annotations

from openpyxl.styles import Font
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import COMPONENTS, TASKS
from ..core.limits import NO_EFFECT_NOTE
from ..project.estimate import Estimate
from . import layout as L
from .cached_values import live
from .cells import task_rows
from .style import currency_of, header, money_format, printed, protect, title, widths

__all__ = ["costs_sheet"]

_C = L.COSTS_COLUMNS


def costs_sheet(ws: Worksheet, est: Estimate) -> None:
    """The breakdown by task and component, the total, its sigma and range, and the checks."""
    money = money_format(currency_of(ws))
    title(ws, "Costs", "Cost by task and component, the total and its 1-sigma uncertainty.")
    first = L.COSTS_FIRST_ROW
    header(ws, first - 1, _C.labels, numbers_from=1)
    task_rows(ws, est, first, _C.transportation.index, money)
    tpcost, sigma = est.tpcost, est.budget.sigma
    for i, parts in enumerate(est.task_costs().values()):
        share = sum(parts.values()) / tpcost
        live(
            ws, _C.share(first + i), f"={_C.total(first + i)}/TPCOST", share
        ).number_format = "0.0%"
    total = first + len(TASKS)
    ws[_C.task(total)] = "total"
    for j, name in enumerate(COMPONENTS.values()):
        column = _C.transportation.shifted(j)
        value = est.outputs[name]
        live(ws, column(total), f"={name}", value).number_format = money_format(currency_of(ws))
        share = live(ws, column(total + 1), f"={name}/TPCOST", value / tpcost)
        share.number_format = "0.0%"
    live(ws, _C.total(total), "=TPCOST", tpcost).number_format = money
    shares = sum(sum(parts.values()) / tpcost for parts in est.task_costs().values())
    live(
        ws, _C.share(total), f"=SUM({_C.share.span(first, total - 1)})", shares
    ).number_format = "0.0%"
    ws[_C.task(total + 1)] = "share"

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
        ws[_C.task(row + k)] = label
        live(ws, _C.transportation(row + k), formula, value).number_format = fmt
    ws[_C.task(row)].font = ws[_C.transportation(row)].font = Font(bold=True, size=12)
    row += len(rows) + 1
    ws[_C.task(row)] = "validity checks"
    count = len(est.warnings)
    live(
        ws,
        _C.transportation(row),
        f'=IF({L.WARNINGS_NAME}=0,"all limits of the model hold",'
        f'{L.WARNINGS_NAME}&" warning(s): see the Checks sheet")',
        "all limits of the model hold"
        if not count
        else f"{count} warning(s): see the Checks sheet",
    )
    ws[_C.task(row + 1)] = NO_EFFECT_NOTE
    widths(ws, _C)
    printed(ws, _C.share(row + 1))
    protect(ws)
