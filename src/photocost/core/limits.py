"""The model's limits of validity (docs/spec/crossfield-1985.md §6) as warnings.

Inputs outside these limits are not refused: the model still gives a number, but the paper does
not vouch for it, and the user must be told so, in the CLI and in the workbook.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from .control import CONVENTIONAL, ground_control_needed, method_of
from .model import whole_count

__all__ = [
    "AIRBASES_PER_CONTROL_POINT",
    "LIMITS",
    "MAX_FLYING_HEIGHT",
    "MIN_FLIGHT_LINES",
    "MONUMENT_DAY_RULE",
    "NO_EFFECT_NOTE",
    "Limit",
    "ValidityWarning",
    "limit_warnings",
    "metres",
    "monument_day_broken",
    "tied_to",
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
    "TLM (hours to locate one station) has no effect in this model: equation [10] as printed "
    "(Crossfield 1985; the reading is in the transcription's §4)."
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


def _control_needed(x: Mapping[str, float], out: Mapping[str, float]) -> float:
    """Existing control points the model needs: one per 5 primary airbases of (1 − 0.67)·G
    around the perimeter of the block flown (2·(LF + WF); 4·√A on the paper's square)."""
    airbase = (1 - PRIMARY_OVERLAP) * out["G"]
    return 2 * (out["LF"] + out["WF"]) / airbase / AIRBASES_PER_CONTROL_POINT


#: how a warning writes a length in m: the model's own unit (a US job passes its own)
Length = Callable[[float], str]


def metres(length: float) -> str:
    """A length in m, to the metre: the warnings' unit unless the job's text is in US units."""
    return f"{length:,.0f} m"


def _control_words(x: Mapping[str, float], out: Mapping[str, float], length: Length) -> str:
    airbase = (1 - PRIMARY_OVERLAP) * out["G"]
    needed = _control_needed(x, out)
    return (
        f"too little existing control: NSI = {x['NSI']:g} points, but the model needs "
        f"one per {AIRBASES_PER_CONTROL_POINT} primary airbases around the perimeter "
        f"({needed * AIRBASES_PER_CONTROL_POINT:,.1f} airbases of {length(airbase)} → "
        f"{needed:,.1f} points)"
    )


def _flight_lines(x: Mapping[str, float], out: Mapping[str, float]) -> float:
    """The primary flight lines: the model's strips NST (3·√A/G + 1 on the paper's square)."""
    return out["NST"]


def _count(value: float) -> str:
    """A count as the Checks sheet shows it: whole strips whole, the paper's to 2 decimals."""
    return f"{value:.0f}" if float(value).is_integer() else f"{value:.2f}"


def _day_left(x: Mapping[str, float], out: Mapping[str, float]) -> float:
    """Hours of the 8-hour day left after driving there and back."""
    return 8 - 2 * x["DGT"] / x["R"]


def _monument_words(x: Mapping[str, float], out: Mapping[str, float], _: Length) -> str:
    return (
        f"monumentation does not fit the 8-hour day: 2·DGT/R = "
        f"{2 * x['DGT'] / x['R']:.1f} h of driving leaves {_day_left(x, out):.2f} h, less than one "
        f"monument (TSM = {x['TSM']:g} h), so equation [23] (monumentation days MD) has "
        "no meaning"
    )


def _flown(out: Mapping[str, float]) -> tuple[int, int]:
    """The flight's whole strips and photos per strip (the paper's count rounded up)."""
    return whole_count(out["NST"]), whole_count(out["NPS"])


def _ground_control(x: Mapping[str, float], out: Mapping[str, float]) -> float:
    """The ground control the report's control plan (HR-342 §4.6, §7) needs for the flight
    priced, by the job's control method."""
    return ground_control_needed(*_flown(out), method_of(x))


def tied_to(x: Mapping[str, float]) -> tuple[str, float]:
    """The control the block is tied to, and its count: the NSI existing points (the paper),
    or a method's NGPS GPS ground control points."""
    if method_of(x) == CONVENTIONAL:
        return "NSI", x["NSI"]
    return "NGPS", x["NGPS"]


def _ground_control_words(x: Mapping[str, float], out: Mapping[str, float], _: Length) -> str:
    strips, photos = _flown(out)
    (symbol, count), method = tied_to(x), method_of(x)
    what = "existing control points" if symbol == "NSI" else f"GPS ground control points ({method})"
    where = "§4.6" if symbol == "NSI" else "§4.6, §7"
    return (
        f"too little ground control for the flight: the report's control plan (HR-342 {where}) "
        f"needs {_ground_control(x, out):.0f} points for {strips} strip(s) of {photos} photos, "
        f"but {symbol} = {count:g} {what}"
    )


@dataclass(frozen=True)
class Limit:
    """One limit of validity: its code, the quantity it checks (what the Checks sheet shows
    beside it), whether the inputs break it, and the warning's words (its lengths written by
    the :data:`Length` it is given)."""

    code: str
    quantity: Callable[[Mapping[str, float], Mapping[str, float]], float]
    broken: Callable[[Mapping[str, float], Mapping[str, float]], bool]
    words: Callable[[Mapping[str, float], Mapping[str, float], Length], str]


#: The model's limits of validity (spec §6), in the Checks sheet's order: the one table the
#: estimate's warnings and the Checks sheet's reference values read.
LIMITS = (
    Limit(
        "control",
        _control_needed,
        # the paper's rule for existing control; a method by GPS has the report's (below)
        lambda x, out: method_of(x) == CONVENTIONAL and x["NSI"] < _control_needed(x, out),
        _control_words,
    ),
    Limit(
        "height",
        lambda x, out: out["H"],
        lambda x, out: out["H"] > MAX_FLYING_HEIGHT,
        lambda x, out, length: (
            f"flying height H = {length(out['H'])} is over about {length(MAX_FLYING_HEIGHT)}: "
            "the aircraft costs need re-evaluation"
        ),
    ),
    Limit(
        "flight_lines",
        _flight_lines,
        lambda x, out: _flight_lines(x, out) < MIN_FLIGHT_LINES,
        lambda x, out, _: (
            f"only {_count(_flight_lines(x, out))} primary flight lines (strips NST): the "
            "measurement, reduction and adjustment cost PMRAC is reliable only with at least "
            f"{MIN_FLIGHT_LINES:g}"
        ),
    ),
    Limit(
        "monument_day",
        _day_left,
        lambda x, out: bool(monument_day_broken(x)),
        _monument_words,
    ),
    Limit(
        "ground_control",
        _ground_control,
        lambda x, out: tied_to(x)[1] < _ground_control(x, out),
        _ground_control_words,
    ),
)


def limit_warnings(
    x: Mapping[str, float], out: Mapping[str, float], length: Length = metres
) -> list[ValidityWarning]:
    """The limits of validity that inputs ``x`` with model outputs ``out`` break, their lengths
    written by ``length`` (in m unless the job's text is in US units)."""
    return [
        ValidityWarning(limit.code, limit.words(x, out, length))
        for limit in LIMITS
        if limit.broken(x, out)
    ]
