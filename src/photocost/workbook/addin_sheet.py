"""The Add-in sheet: cells that call the photocost add-in, beside the pure-formula results.

Each call is wrapped in IFERROR so that, without the add-in (in LibreOffice, or in Excel before
the add-in is installed), the cell says so in words instead of showing #NAME?.
"""

from __future__ import annotations

from openpyxl.worksheet.formula import ArrayFormula
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import INPUTS
from . import layout as L
from .style import HEADER_FONT, MONEY, SHARE, WRAP, header, protect, title, widths

__all__ = ["NEEDS_ADDIN", "addin_sheet"]

NEEDS_ADDIN = "needs the photocost add-in"
#: Monte Carlo samples and seed of the sheet's calls (reproducible)
MC_SAMPLES, MC_SEED = 10_000, 1
#: the standard normal's 80th percentile, for the normal approximation of P80
Z80 = 0.841621233572914  # 15 digits: what a spreadsheet keeps of a literal


def _ranges() -> tuple[str, str, str]:
    first, last = L.INPUT_FIRST_ROW, L.INPUT_FIRST_ROW + len(INPUTS) - 1
    sheet = L.INPUTS_SHEET
    return (
        f"{sheet}!$A${first}:$A${last}",
        f"{sheet}!${L.VALUE_COL}${first}:${L.VALUE_COL}${last}",
        f"{sheet}!${L.SIGMA_COL}${first}:${L.SIGMA_COL}${last}",
    )


def _wrapped(call: str) -> str:
    return f'=IFERROR({call},"{NEEDS_ADDIN}")'


def addin_sheet(ws: Worksheet) -> None:
    symbols, values, sigmas = _ranges()
    both = f"{symbols},{values},{sigmas}"
    mc = f'{both},"{{stat}}",{MC_SAMPLES},{MC_SEED}'
    title(
        ws,
        "Add-in: the same routine from Python (xlwings), beside the formulas",
        "Cells in column B call the photocost add-in (see the README); without it they say "
        f'"{NEEDS_ADDIN}". Column C holds this workbook\'s own pure-formula results.',
    )
    header(ws, 4, ("quantity", "add-in", "pure formulas", "difference"))
    rows = [
        ("total project cost TPCOST", f"PHOTOCOST_VALUE({symbols},{values})", "=TPCOST", MONEY),
        (
            "1-sigma of TPCOST (paper's routine)",
            f'PHOTOCOST_SIGMA({both},"TPCOST",{L.DELTA_NAME})',
            f"={L.SIGMA_NAME}",
            MONEY,
        ),
        (
            f"Monte Carlo mean ({MC_SAMPLES:,} samples, seed {MC_SEED}) | at the mean inputs",
            "PHOTOCOST_MONTECARLO(" + mc.format(stat="mean") + ")",
            "=TPCOST",
            MONEY,
        ),
        (
            "Monte Carlo sd | linear sigma",
            "PHOTOCOST_MONTECARLO(" + mc.format(stat="sd") + ")",
            f"={L.SIGMA_NAME}",
            MONEY,
        ),
        (
            "Monte Carlo P80 | normal approximation TPCOST + 0.8416·sigma",
            "PHOTOCOST_MONTECARLO(" + mc.format(stat="P80") + ")",
            f"=TPCOST+{Z80}*{L.SIGMA_NAME}",
            MONEY,
        ),
    ]
    for k, (label, call, formula, fmt) in enumerate(rows):
        row = 5 + k
        ws[f"A{row}"] = label
        ws[f"B{row}"] = _wrapped(call)
        ws[f"C{row}"] = formula
        ws[f"D{row}"] = f'=IF(ISNUMBER(B{row}),B{row}-C{row},"")'
        for col in "BCD":
            ws[f"{col}{row}"].number_format = fmt
    row = 5 + len(rows)
    ws[f"A{row}"] = "warnings"
    ws[f"B{row}"] = _wrapped(f"PHOTOCOST_WARNINGS({symbols},{values})")
    ws[f"C{row}"] = f'=IF({L.WARNINGS_NAME}=0,"OK",{L.WARNINGS_NAME}&" warning(s): see Checks")'
    ws[f"B{row}"].alignment = ws[f"C{row}"].alignment = WRAP

    top = row + 2
    ws[f"A{top}"] = "contributions, largest first: add-in (input, partial, share %)"
    ws[f"E{top}"] = "pure formulas (input, share %)"
    ws[f"A{top}"].font = ws[f"E{top}"].font = HEADER_FONT
    first = top + 1
    last = first + len(INPUTS)  # a header row and one row per input
    ws[f"A{first}"] = ArrayFormula(
        f"A{first}:C{last}", _wrapped(f'PHOTOCOST_CONTRIBUTIONS({both},"TPCOST",{L.DELTA_NAME})')
    )
    _, symbol_col, share_col = L.SORTED_COLS
    ws[f"E{first}"] = "input"
    ws[f"F{first}"] = "share %"
    for k in range(len(INPUTS)):
        ws[f"E{first + 1 + k}"] = f"={L.UNCERTAINTY}!{symbol_col}{L.UNC_FIRST_ROW + k}"
        ws[f"F{first + 1 + k}"] = f"={L.UNCERTAINTY}!{share_col}{L.UNC_FIRST_ROW + k}"
        ws[f"C{first + 1 + k}"].number_format = SHARE
        ws[f"F{first + 1 + k}"].number_format = SHARE
    widths(ws, A=58, B=26, C=18, D=14, E=10, F=10)
    protect(ws)
