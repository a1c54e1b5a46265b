"""The Add-in sheet: cells that call the photocost add-in, beside the pure-formula results.

Each call is wrapped in IFERROR so that, without the add-in (in LibreOffice, Gnumeric, or in
Excel before the add-in is installed), the cell stays blank instead of showing #NAME?; the note
at the top says once what the cells need and what everyone has without it. Saved with the
file, each call's value is what the add-in computes (so a preview shows it).
"""

from __future__ import annotations

from typing import Any

from openpyxl.worksheet.worksheet import Worksheet

from ..addin import udfs
from ..core.catalogue import INPUTS, SIDES
from ..core.uncertainty import DEFAULT_DELTA
from ..project.estimate import Estimate
from . import layout as L
from .address import qualified, span
from .cached_values import live, live_array
from .style import (
    HEADER_FONT,
    SHARE,
    WRAP,
    currency_of,
    fit_rows,
    header,
    money_format,
    printed,
    protect,
    title,
    widths,
    wrapped,
)
from .text_fit import fit_row

__all__ = ["ADDIN_SHEET_NOTE", "addin_sheet"]

_COL = L.ADDIN_COLUMNS

#: what the sheet says once, at the top, instead of a warning in every cell
ADDIN_SHEET_NOTE = (
    "Column B and the table below call the photocost add-in (xlwings: the classic add-in in "
    "Windows Excel, or xlwings Lite; see the README). Without it they stay blank, as in "
    "LibreOffice, Gnumeric or an Excel without the add-in: nothing is lost, column C and the "
    "Costs, Uncertainty, Risk and Checks sheets compute the same results in plain formulas."
)
#: Monte Carlo samples and seed of the sheet's calls (reproducible)
MC_SAMPLES, MC_SEED = 10_000, 1
#: the standard normal's 80th percentile, for the normal approximation of P80
Z80 = 0.841621233572914  # 15 digits: what a spreadsheet keeps of a literal


def _ranges() -> tuple[str, str, str]:
    first, last = L.INPUT_FIRST_ROW, max(L.BLOCK_ROWS.values())  # the block's rows too
    sheet = L.INPUTS_SHEET
    columns = (L.INPUT_COLUMNS.symbol, L.VALUE_COL, L.SIGMA_COL)
    return tuple(qualified(sheet, column.absolute_span(first, last)) for column in columns)


def _spread_ranges(est: Estimate) -> tuple[str, str]:
    """The Inputs sheet's distribution columns (on the rows of the symbols) and its groups
    table's rows, as PHOTOCOST_MONTECARLO takes them."""
    first, last = L.INPUT_FIRST_ROW, max(L.BLOCK_ROWS.values())
    columns = L.SPREAD_COLUMNS.letters
    groups = max(1, len(est.scenario.correlation))
    top, bottom = L.correlation_row(1), L.correlation_row(groups)
    return (
        qualified(L.INPUTS_SHEET, span(columns[0].absolute(first), columns[-1].absolute(last))),
        qualified(
            L.INPUTS_SHEET,
            span(
                L.CORRELATION_COLUMNS.group.absolute(top), L.CORRELATION_RANK_COL.absolute(bottom)
            ),
        ),
    )


def _spreads_of(est: Estimate) -> tuple[Any, Any]:
    """What :func:`_spread_ranges` holds, as the add-in's functions receive it (None for the
    paper's independent normals)."""
    scenario = est.scenario
    if scenario.draws.is_paper:
        return None, None
    groups = {s: g.name for g in scenario.correlation for s in g.inputs}
    rows: list[list[Any]] = []
    for spec in INPUTS:
        spread = scenario.inputs[spec.symbol].spread
        numbers = [spread.min, spread.max, spread.p10, spread.p90]
        rows.append([spread.kind, *numbers, groups.get(spec.symbol)])
    rows += [[None] * 6 for _ in L.BLOCK_ROWS]  # as _inputs_of gives the block's rows
    table = [[g.name, None, ", ".join(g.inputs), None, g.rank] for g in scenario.correlation]
    return rows, table or [[None] * 5]


def _wrapped(call: str) -> str:
    return f'=IFERROR({call},"")'


def addin_sheet(ws: Worksheet, est: Estimate) -> None:
    title(
        ws, "Add-in: the same routine from Python (xlwings), beside the formulas", ADDIN_SHEET_NOTE
    )
    wrapped(ws, L.SUBTITLE_CELL, "F", 48)
    header(ws, L.ADDIN_CALLS_FIRST_ROW - 1, _COL.labels[:4], numbers_from=1)
    row = _calls(ws, est)
    last = _contributions(ws, est)
    widths(ws, _COL)  # a portrait page at 7 pt and more
    texts = (_COL.quantity, _COL.addin, _COL.formulas)
    fit_rows(ws, texts, L.ADDIN_CALLS_FIRST_ROW, row)
    fit_row(ws, L.SUBTITLE_CELL, "F")
    printed(ws, _COL.share(last))
    protect(ws)


def _inputs_of(est: Estimate) -> tuple[list[str], list[Any], list[Any]]:
    """The estimate's symbols, values and sigmas, and its block's rows, as the add-in's
    functions take them from the Inputs sheet."""
    x = [spec.symbol for spec in INPUTS]
    values: list[Any] = [est.scenario.inputs[s].value for s in x]
    sigmas: list[Any] = [est.scenario.inputs[s].sigma for s in x]
    block, sides = est.scenario.block, est.scenario.sides
    side_sigmas = [sides[s].sigma if s in sides else None for s in SIDES.values()]
    return (
        [*x, *L.BLOCK_ROWS],
        [*values, block.length, block.width, block.strips],
        [*sigmas, *side_sigmas, None],
    )


def _calls(ws: Worksheet, est: Estimate) -> int:
    """Each add-in function beside the pure formula it should equal, and the warnings; the
    warnings' row."""
    symbols, values, sigmas = _ranges()
    both = f"{symbols},{values},{sigmas}"
    mc = f'{both},"{{stat}}",{MC_SAMPLES},{MC_SEED}'
    if not est.scenario.draws.is_paper:  # the inputs' distributions and groups too
        mc += ',"TPCOST",' + ",".join(_spread_ranges(est))
    # what the add-in computes: its own functions, on this workbook's inputs
    x, v, sd = _inputs_of(est)

    spreads = _spreads_of(est)

    def carlo(stat: str) -> float | str:
        return udfs.photocost_montecarlo(x, v, sd, stat, MC_SAMPLES, MC_SEED, "TPCOST", *spreads)

    tpcost, sigma = est.tpcost, est.budget.sigma
    rows = [
        (
            "total project cost TPCOST",
            f"PHOTOCOST_VALUE({symbols},{values})",
            udfs.photocost_value(x, v),
            "=TPCOST",
            tpcost,
        ),
        (
            "1-sigma of TPCOST (paper's routine)",
            f'PHOTOCOST_SIGMA({both},"TPCOST",{L.DELTA_NAME})',
            udfs.photocost_sigma(x, v, sd, "TPCOST", DEFAULT_DELTA),
            f"={L.SIGMA_NAME}",
            sigma,
        ),
        (
            f"Monte Carlo mean ({MC_SAMPLES:,} samples, seed {MC_SEED}) | TPCOST at the values",
            "PHOTOCOST_MONTECARLO(" + mc.format(stat="mean") + ")",
            carlo("mean"),
            "=TPCOST",
            tpcost,
        ),
        (
            "Monte Carlo sd | linear sigma",
            "PHOTOCOST_MONTECARLO(" + mc.format(stat="sd") + ")",
            carlo("sd"),
            f"={L.SIGMA_NAME}",
            sigma,
        ),
        (
            "Monte Carlo P80 | normal approximation TPCOST + 0.8416·sigma",
            "PHOTOCOST_MONTECARLO(" + mc.format(stat="P80") + ")",
            carlo("P80"),
            f"=TPCOST+{Z80}*{L.SIGMA_NAME}",
            tpcost + Z80 * sigma,
        ),
    ]
    for k, (label, call, addin_value, formula, value) in enumerate(rows):
        row = L.ADDIN_CALLS_FIRST_ROW + k
        addin, formulas = _COL.addin(row), _COL.formulas(row)
        ws[_COL.quantity(row)] = label
        live(ws, addin, _wrapped(call), addin_value)
        live(ws, formulas, formula, value)
        difference = addin_value - value if isinstance(addin_value, float) else ""
        live(ws, _COL.difference(row), f'=IF(ISNUMBER({addin}),{addin}-{formulas},"")', difference)
        for column in (_COL.addin, _COL.formulas, _COL.difference):
            ws[column(row)].number_format = money_format(currency_of(ws))
    row = L.ADDIN_CALLS_FIRST_ROW + len(rows)
    addin, formulas = _COL.addin(row), _COL.formulas(row)
    ws[_COL.quantity(row)] = "warnings"
    warnings = _wrapped(f"PHOTOCOST_WARNINGS({symbols},{values})")
    live(ws, addin, warnings, udfs.photocost_warnings(x, v))
    count, named = len(est.warnings), L.WARNINGS_NAME
    said = f"{count} warning(s): see Checks" if count else "OK"
    live(ws, formulas, f'=IF({named}=0,"OK",{named}&" warning(s): see Checks")', said)
    ws[addin].alignment = ws[formulas].alignment = WRAP
    return row


def _contributions(ws: Worksheet, est: Estimate) -> int:
    """The add-in's contribution table (an array) beside the Uncertainty sheet's sorted shares;
    the last row."""
    symbols, values, sigmas = _ranges()
    x, v, sd = _inputs_of(est)
    top = L.ADDIN_CONTRIBUTIONS_FIRST_ROW - 1
    ws[_COL.quantity(top)] = "contributions, largest first: add-in (input, partial, share %)"
    ws[_COL.symbol(top)] = "pure formulas"
    ws[_COL.quantity(top)].font = ws[_COL.symbol(top)].font = HEADER_FONT
    first = top + 1
    last = first + len(INPUTS)  # a header row and one row per input
    live_array(
        ws,
        _COL.quantity(first).to(_COL.formulas(last)),
        _wrapped(f'PHOTOCOST_CONTRIBUTIONS({symbols},{values},{sigmas},"TPCOST",{L.DELTA_NAME})'),
        udfs.photocost_contributions(x, v, sd, "TPCOST", DEFAULT_DELTA),
    )
    sorted_shares = L.SORTED_SHARES
    ws[_COL.symbol(first)] = "input"
    ws[_COL.share(first)] = "share %"
    for k, c in enumerate(est.budget.ranked()):
        row, read = first + 1 + k, L.UNC_FIRST_ROW + k
        symbol = "=" + qualified(L.UNCERTAINTY, sorted_shares.symbol(read))
        live(ws, _COL.symbol(row), symbol, c.symbol)
        live(
            ws, _COL.share(row), "=" + qualified(L.UNCERTAINTY, sorted_shares.share(read)), c.share
        )
        ws[_COL.formulas(row)].number_format = ws[_COL.share(row)].number_format = SHARE
    return last
