"""An input typed in another unit than the model's, shown in that unit beside the model's.

The Inputs sheet's value and sigma are the model's (every formula reads them); the "as entered"
column shows them back in the unit the person typed (``30 ± 2 km2``), live: a formula over the
two cells, the unit its last literal, which is what the reader takes the unit from.
"""

from __future__ import annotations

import math
import re

from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import input_spec
from ..core.distributions import STATED
from ..project.block import Block
from ..project.numbers import fixed
from ..project.scenario import InputValue
from ..project.units import conversion, from_model_unit
from . import layout as L
from .cached_values import live
from .cells import quoted

__all__ = ["entered_cell", "entered_side", "entered_side_unit", "entered_unit"]

MAX_DECIMALS = 6  # an entered number shows at most six decimals
#: a number the person did not type (a block's length × width, a stated distribution's sd)
#: shows at most five significant digits (9,454.5 acres, not 9,454.545455; issue 43); a typed
#: one every digit typed
SIGNIFICANT = 5
#: the unit at the end of an "as entered" formula: its last string literal
_UNIT = re.compile(r'&"((?:[^"]|"")*)"$')
#: a block side's unit: the last literal before the empty text shown for an empty side
_SIDE_UNIT = re.compile(r'&"((?:[^"]|"")*)",""\)$')


def _decimals(x: float, computed: bool = False) -> int:
    """The fewest decimals (at most 6) that show ``x`` as its six-decimal rounding does: what
    :func:`_decimals_formula` gives in the spreadsheet."""
    six = fixed(x, MAX_DECIMALS)
    exact = next(k for k in range(MAX_DECIMALS + 1) if _same(fixed(x, k), six))
    if not computed:
        return exact
    return min(exact, max(0, SIGNIFICANT - 1 - math.floor(math.log10(abs(x) + (x == 0)))))


def _same(shorter: str, six: str) -> bool:
    """Whether two of FIXED's texts are the same number (one with fewer decimals)."""
    return float(shorter.replace(",", "")) == float(six.replace(",", ""))


def _decimals_formula(x: str, computed: bool = False) -> str:
    """The decimals of :func:`_decimals` as a formula over the expression ``x``: worked out
    from the value the cell shows now, never fixed when the workbook is built, so an edit of
    the value leaves the formula as the generator writes it (issue 39)."""
    six = f"ROUND({x},{MAX_DECIMALS})"
    formula = str(MAX_DECIMALS)
    for k in range(MAX_DECIMALS - 1, -1, -1):
        formula = f"IF(ROUND({x},{k})={six},{k},{formula})"
    if not computed:
        return formula
    return f"MIN({formula},MAX(0,{SIGNIFICANT - 1}-INT(LOG10(ABS({x})+({x}=0)))))"


def entered_cell(
    ws: Worksheet, row: int, symbol: str, entry: InputValue, product: bool = False
) -> None:
    """The "as entered" cell of an input typed in ``entry.unit`` (nothing without one);
    ``product``: its value is the block's length × width, not typed."""
    if entry.unit is None:
        return
    spec = input_spec(symbol)
    there = conversion(entry.unit, spec.unit, spec.meaning)
    value, sigma = from_model_unit(symbol, entry.value, entry.sigma, entry.unit)
    v, s = L.VALUE_COL(row), L.SIGMA_COL(row)
    k = f"{there.factor:.15g}"  # the digits a spreadsheet keeps of a literal
    if there.inverse:  # k/x and its first-order sigma k·dx/x²
        shown, spread = f"{k}/{v}", f"{k}*{s}/{v}^2"
    else:
        shown, spread = f"{v}/{k}", f"{s}/{k}"
    stated = entry.spread.kind in STATED  # its sd computed from the numbers typed
    dv, ds = _decimals_formula(shown, product), _decimals_formula(spread, stated)
    formula = f'=FIXED({shown},{dv})&" ± "&FIXED({spread},{ds})&{quoted(" " + entry.unit)}'
    shown_value = fixed(value, _decimals(value, product))
    words = f"{shown_value} ± {fixed(sigma, _decimals(sigma, stated))} {entry.unit}"
    live(ws, L.ENTERED_COL(row), formula, words)


def entered_unit(formula: object) -> str | None:
    """The unit an "as entered" cell's formula shows its numbers in (None: no such formula)."""
    return _unit_at_end(formula, _UNIT)


def entered_side(ws: Worksheet, row: int, key: str, block: Block) -> None:
    """The "as entered" cell of a block side typed in another unit than m (``20 mi``), live,
    empty while the side is (nothing for a side typed in m)."""
    unit = getattr(block, f"{key}_unit")
    if unit is None or getattr(block, key) is None:
        return
    value, _ = block.typed(key)
    k = f"{conversion(unit, 'm', 'a length').factor:.15g}"
    shown, v = f"{L.VALUE_COL(row)}/{k}", L.VALUE_COL(row)
    words = f"FIXED({shown},{_decimals_formula(shown)})&{quoted(' ' + unit)}"
    formula = f'=IF(ISNUMBER({v}),{words},"")'
    live(ws, L.ENTERED_COL(row), formula, f"{fixed(value, _decimals(value))} {unit}")


def entered_side_unit(formula: object) -> str | None:
    """The unit a block side's "as entered" formula shows it in (None: no such formula)."""
    return _unit_at_end(formula, _SIDE_UNIT)


def _unit_at_end(formula: object, pattern: re.Pattern[str]) -> str | None:
    """The unit literal ``pattern`` finds at a formula's end, unquoted (None: none)."""
    if not isinstance(formula, str):
        return None
    found = pattern.search(formula)
    return found.group(1).replace('""', '"').removeprefix(" ") if found else None
