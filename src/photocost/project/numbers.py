"""Numbers as a person reads them: thousands separators, units, sensible digits."""

from __future__ import annotations

import math
from decimal import ROUND_HALF_UP, Decimal

__all__ = ["fixed", "money", "number", "percent", "rounded"]


def money(value: float, currency: str = "$") -> str:
    """Whole currency units with thousands separators: ``$127,754``; ``–`` for undefined."""
    if not math.isfinite(value):
        return "–"
    sign = "-" if value < 0 else ""
    return f"{sign}{currency}{abs(value):,.0f}"


def number(value: float, digits: int = 6) -> str:
    """``value`` to ``digits`` significant digits, separators, no trailing zeros.

    ``906,500,000``, ``0.000031``, ``1.19``; very small or large magnitudes in scientific
    notation; ``–`` for an undefined value.
    """
    if not math.isfinite(value):
        return "–"
    if value == 0:
        return "0"
    magnitude = math.floor(math.log10(abs(value)))
    decimals = digits - 1 - magnitude
    if decimals > 12 or magnitude >= 15:
        return f"{value:.{digits - 1}e}"
    text = f"{value:,.{max(decimals, 0)}f}"
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return text


def count(n: int, noun: str, nouns: str | None = None) -> str:
    """``n`` things, the noun singular for one: "1 finding", "2 findings", "1,200 trials"."""
    return f"{n:,} {noun if n == 1 else nouns or noun + 's'}"


def percent(value: float, decimals: int = 1) -> str:
    """``12.3 %``; ``–`` for undefined."""
    if not math.isfinite(value):
        return "–"
    return f"{value:.{decimals}f} %"


def rounded(value: float, decimals: int = 0) -> float:
    """``value`` rounded as the spreadsheet function ROUND rounds: half away from zero, of the
    number as a spreadsheet holds it (15 significant digits: 100 × 0.0725 is 7.25, not
    7.2499999999999991)."""
    return float(_decimal(value).quantize(Decimal(1).scaleb(-decimals), ROUND_HALF_UP))


def fixed(value: float, decimals: int = 0) -> str:
    """``value`` as the spreadsheet function FIXED (and TEXT with ``#,##0``) writes it: rounded
    half away from zero, with thousands separators."""
    exact = _decimal(value).quantize(Decimal(1).scaleb(-decimals), ROUND_HALF_UP)
    return f"{exact.copy_abs() if exact == 0 else exact:,}"


def _decimal(value: float) -> Decimal:
    return Decimal(f"{float(value):.15g}")
