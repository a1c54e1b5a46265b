"""Numbers as a person reads them: thousands separators, units, sensible digits."""

from __future__ import annotations

import math

__all__ = ["money", "number", "percent"]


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


def percent(value: float, decimals: int = 1) -> str:
    """``12.3 %``; ``–`` for undefined."""
    if not math.isfinite(value):
        return "–"
    return f"{value:.{decimals}f} %"
