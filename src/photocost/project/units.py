"""Inputs in the units a person types, converted to the model's own units through pint.

A scenario may give an input its unit: ``A = { value = 30, sigma = 2, unit = "km2" }`` is
30 ± 2 km², which the model reads as 3.0e7 ± 2.0e6 m². Anything pint reads works (ha, mi², ft,
mi, mph, knot, US gallons, %), with a few spellings a person types added: ``km2``, ``sq mi``,
``US gal``, ``L/100 km`` (a fuel consumption, the inverse of the model's mi/gal: the value is
inverted and its sigma carried to first order). A currency in a unit (``$/L``, ``€/h``) is a
count of the scenario's money: no exchange rate is applied. Without a unit the input is in the
model's unit, as the catalogue gives it.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import Any

from ..core.catalogue import input_spec

__all__ = [
    "ACRE",
    "FOOT",
    "INCH",
    "MILE",
    "Conversion",
    "UnitError",
    "conversion",
    "convert",
    "from_model_unit",
    "to_model_unit",
    "us_length",
]

#: exact definitions (NIST): the international foot, inch, mile and acre in metres
FOOT, INCH, MILE, ACRE = 0.3048, 0.0254, 1609.344, 4046.8564224

#: each catalogue unit as pint reads it (money is a pure number: the scenario has one currency)
_PINT = {
    "m²": "m**2",
    "m": "m",
    "km": "km",
    "km/h": "km/h",
    "h": "hour",
    "days": "day",
    "mi/gal": "mile/gallon",
    "$": "1",
    "$/h": "1/hour",
    "$/day": "1/day",
    "$/km": "1/km",
    "$/gal": "1/gallon",
    "points": "1",
    "copies": "1",
    "ratio": "1",
    "fraction (0–1)": "1",
    "pointings/day": "1/day",
    "points/h": "1/hour",
    "points/day": "1/day",
    "h/day": "hour/day",
    "office days/day": "day/day",
}
#: spellings a person types that pint does not read, and what they mean
_SPELLINGS = (
    (re.compile(r"\bsq\.?\s*(mi|km|m|ft)\b"), r"\1**2"),
    (re.compile(r"\b(US|U\.S\.)\s*gal(lons?)?\b", re.I), "gallon"),
    (re.compile(r"\b(L|l)\s*/\s*100\s*km\b"), "L/(100*km)"),
    (re.compile(r"\b([a-zA-Z]+)([23])\b"), r"\1**\2"),  # km2, mi2, m3
    # the acre of the international foot (NIST, since 2023: 4,046.8564224 m², the bid's); pint
    # reads "acre" as the retired US survey acre, 4,046.8726 m²
    (re.compile(r"\bacres?\b"), "(43560*international_foot**2)"),
    (re.compile(r"(\$|€|£|¥|\bUSD\b|\bEUR\b|\bGBP\b|\bCAD\b|\bAUD\b)"), "1"),
)


class UnitError(ValueError):
    """A unit that does not read, or that measures something else than the input."""


@functools.lru_cache(maxsize=1)
def _registry() -> Any:
    """pint's unit registry, made once and only when a scenario gives a unit (it takes a
    fraction of a second)."""
    import pint

    return pint.UnitRegistry()


def _quantity(text: str) -> Any:
    normalized = text.strip()
    for pattern, replacement in _SPELLINGS:
        normalized = pattern.sub(replacement, normalized)
    import pint

    try:
        return _registry().parse_expression(normalized)
    except (pint.errors.PintError, SyntaxError, TypeError, ValueError, AttributeError) as exc:
        raise UnitError(f"unknown unit {text!r}") from exc


@dataclass(frozen=True)
class Conversion:
    """From one unit to another: ``x · factor``, or ``factor / x`` for an inverse (a fuel
    consumption for a fuel economy), its sigma carried to first order."""

    factor: float
    inverse: bool = False

    def __call__(self, value: float, sigma: float) -> tuple[float, float]:
        if not self.inverse:
            return _tidy(value * self.factor), _tidy(sigma * self.factor)
        if value == 0:
            raise UnitError("a zero cannot be inverted into the other unit")
        inverted = self.factor / value
        return _tidy(inverted), _tidy(abs(sigma * inverted / value))  # d(k/x) = k dx / x²


def conversion(unit: str, target: str, what: str) -> Conversion:
    """How a value in ``unit`` becomes one in ``target``, a catalogue unit (``m``,
    ``mi/gal``...); ``what`` names the quantity when the units do not fit. The catalogue's own
    unit is itself ("points" is a count, not pint's typographic point)."""
    if unit.strip() == target:
        return Conversion(1.0)
    wanted, given = _quantity(_PINT[target]), _quantity(unit)
    if given.dimensionality == wanted.dimensionality:
        if None not in (base := (_time_base(unit), _time_base(target))) and len(set(base)) > 1:
            raise UnitError(
                f"{unit!r} is by the {base[0]} and {what} by the {base[1]} (in {target}): the "
                f"model's day is a working day, not 24 hours; give it in {target} (8 hours "
                "at $100/h are $800 a day)"
            )
        return Conversion(float((given / wanted).to("dimensionless").magnitude))
    if _fuel_consumption(given) and (1 / given).dimensionality == wanted.dimensionality:
        return Conversion(float((1 / given / wanted).to("dimensionless").magnitude), True)
    raise UnitError(f"{unit!r} does not measure {what} (in {target})")


#: a rate's time, as a person types it: by the hour (speeds too) or by the day (a week)
_BY_HOUR = re.compile(
    r"/\s*(h|hr|hrs|hours?|min|minutes?|s|sec|seconds?)\b|\b(mph|kph|knots?|kn|kt)\b"
)
_BY_DAY = re.compile(r"/\s*(d|days?|wk|weeks?|months?|yr|years?)\b")


def _time_base(unit: str) -> str | None:
    """Whether a unit counts its time in hours or in days (None: neither, or both): the two
    do not convert, the model's day being a working day, not 24 hours."""
    hours, days = bool(_BY_HOUR.search(unit)), bool(_BY_DAY.search(unit))
    return None if hours == days else "hour" if hours else "day"


def _fuel_consumption(quantity: Any) -> bool:
    """Whether ``quantity``'s unit is a volume over a length (``L/100 km``, ``gal/mi``): the one
    inverse a person types, a fuel consumption for the model's fuel economy. An area has the
    same dimension and a length its inverse's, but neither is one (an acre for mi/gal, a km for
    $/km: refused, never inverted)."""
    registry = _registry()
    volume, length = registry.liter.dimensionality, registry.meter.dimensionality
    powers = sorted(
        (exponent, registry.Unit(name).dimensionality) for name, exponent in quantity.unit_items()
    )
    return [p for p, _ in powers] == [-1, 1] and powers[0][1] == length and powers[1][1] == volume


def convert(value: float, sigma: float, unit: str, target: str, what: str) -> tuple[float, float]:
    """``value ± sigma`` in ``unit`` as a value and sigma in ``target``, a catalogue unit."""
    return conversion(unit, target, what)(value, sigma)


def from_model_unit(symbol: str, value: float, sigma: float, unit: str) -> tuple[float, float]:
    """The model's ``value ± sigma`` of ``symbol`` back in ``unit``, the one a person typed."""
    spec = input_spec(symbol)
    there = conversion(unit, spec.unit, spec.meaning)
    back = Conversion(1 / there.factor) if not there.inverse else there  # k/x undoes itself
    return tuple(float(f"{x:.12g}") for x in back(value, sigma))  # type: ignore[return-value]


def to_model_unit(symbol: str, value: float, sigma: float, unit: str) -> tuple[float, float]:
    """``value ± sigma`` in ``unit`` as the model's value and sigma of ``symbol``."""
    spec = input_spec(symbol)
    return convert(value, sigma, unit, spec.unit, spec.meaning)


def _tidy(number: float) -> float:
    """A converted number without the float noise of its factor (1523.9999999999998 → 1524)."""
    return float(f"{number:.15g}")


#: a US length's units, in m
US_LENGTHS = {"mi": MILE, "ft": FOOT, "in": INCH}


def us_length(metres: float, number: Any, unit: str | None = None) -> str:
    """A length in US ``unit`` (``mi``, ``ft``, ``in``), ``number`` formatting the figure;
    without a unit, miles from a mile up, feet from a foot, inches below."""
    if unit is None:
        unit = next((u for u, m in US_LENGTHS.items() if abs(metres) >= m), "in")
    return f"{number(metres / US_LENGTHS[unit])} {unit}"
