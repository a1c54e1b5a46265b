"""The model's limits of validity (docs/spec/crossfield-1985.md §6) as warnings.

Inputs outside these limits are not refused: the model still gives a number, but the paper does
not vouch for it, and the user must be told so, in the CLI and in the workbook.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

__all__ = [
    "AIRBASES_PER_CONTROL_POINT",
    "MAX_FLYING_HEIGHT",
    "MIN_FLIGHT_LINES",
    "MONUMENT_DAY_RULE",
    "NO_EFFECT_NOTE",
    "ValidityWarning",
    "limit_warnings",
    "monument_day_broken",
]

#: One good existing horizontal control point is needed per this many primary airbases.
AIRBASES_PER_CONTROL_POINT = 5
#: Aircraft costs need re-evaluation above about this flying height, in metres.
MAX_FLYING_HEIGHT = 10_000.0
#: PMRAC is reliable only with at least this many primary flight lines.
MIN_FLIGHT_LINES = 3.0
#: Primary coverage overlap (67 % endlap and sidelap).
PRIMARY_OVERLAP = 0.67

NO_EFFECT_NOTE = (
    "TLM (hours to locate one station) has no effect in this model "
    "(docs/spec/crossfield-1985.md §4)."
)


@dataclass(frozen=True)
class ValidityWarning:
    """A limit of the model that the inputs break: which one (``code``) and why, in words."""

    code: str
    message: str

    def __str__(self) -> str:
        return self.message


def monument_day_broken(x: Mapping[str, Any]) -> Any:
    """Where fewer than one monument fits the 8-hour day: [23] is then meaningless.

    Table 1 of the paper derives [23] from N = (8 − 2·DGT/R + SD/(1000·R)) / (TSM + SD/(1000·R))
    stations a day; N < 1 is the day left after driving there and back (8 − 2·DGT/R) shorter
    than one monument (TSM), which also covers the spec's "travel must fit in the day". Works
    on scalars and on arrays of samples alike.
    """
    return (x["TSM"] > 0) & (8 - 2 * x["DGT"] / x["R"] < x["TSM"])


#: the rule of :func:`monument_day_broken`, in words
MONUMENT_DAY_RULE = "fewer than one monument fits the 8-hour day (8 − 2·DGT/R < TSM)"


def limit_warnings(x: Mapping[str, float], out: Mapping[str, float]) -> list[ValidityWarning]:
    """The limits of validity that inputs ``x`` with model outputs ``out`` break."""
    warnings: list[ValidityWarning] = []
    G, H = out["G"], out["H"]

    airbase = (1 - PRIMARY_OVERLAP) * G
    airbases = 4 * x["A"] ** 0.5 / airbase
    needed = airbases / AIRBASES_PER_CONTROL_POINT
    if x["NSI"] < needed:
        warnings.append(
            ValidityWarning(
                "control",
                f"too little existing control: NSI = {x['NSI']:g} points, but the model needs "
                f"one per {AIRBASES_PER_CONTROL_POINT} primary airbases around the perimeter "
                f"({airbases:,.1f} airbases of {airbase:,.0f} m → {needed:,.1f} points)",
            )
        )
    if H > MAX_FLYING_HEIGHT:
        warnings.append(
            ValidityWarning(
                "height",
                f"flying height H = {H:,.0f} m is over about {MAX_FLYING_HEIGHT:,.0f} m: "
                "the aircraft costs need re-evaluation",
            )
        )
    lines = 3 * x["A"] ** 0.5 / G + 1
    if lines < MIN_FLIGHT_LINES:
        warnings.append(
            ValidityWarning(
                "flight_lines",
                f"only {lines:.2f} primary flight lines (3·√A/G + 1): the measurement, reduction "
                f"and adjustment cost PMRAC is reliable only with at least {MIN_FLIGHT_LINES:g}",
            )
        )
    left = 8 - 2 * x["DGT"] / x["R"]
    if monument_day_broken(x):
        warnings.append(
            ValidityWarning(
                "monument_day",
                f"monumentation does not fit the 8-hour day: 2·DGT/R = "
                f"{2 * x['DGT'] / x['R']:.1f} h of driving leaves {left:.2f} h, less than one "
                f"monument (TSM = {x['TSM']:g} h), so equation [23] (monumentation days MD) has "
                "no meaning",
            )
        )
    return warnings
