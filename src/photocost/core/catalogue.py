"""The catalogue: every input and every output of the model, with its meaning and unit.

This is the one place that says what an input is called, what it means, in which unit it is
given, which values are physically meaningful and whether the paper marks such values (R) or (E).
The CLI, the validation, the workbook generator and the docs all read it; the equations
themselves are in :mod:`photocost.core.model` (and, written independently, in the workbook's formula
table).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

__all__ = [
    "BLOCK_SIDES",
    "COMPONENTS",
    "EVERY_INPUT",
    "EXTENSIONS",
    "GPS_CHANGED",
    "GPS_EQUATIONS",
    "GPS_INPUTS",
    "GPS_OUTPUTS",
    "GPS_OUTPUT_SYMBOLS",
    "GPS_SYMBOLS",
    "INPUTS",
    "INPUT_SYMBOLS",
    "OUTPUTS",
    "OUTPUT_SYMBOLS",
    "SIDES",
    "TASKS",
    "InputSpec",
    "OutputSpec",
    "input_spec",
    "output_spec",
    "variable",
]


#: the longest meaning a label shows in full (charts have room for about this many characters)
LABEL_WORDS = 40


@dataclass(frozen=True)
class InputSpec:
    """One of the model's 37 inputs.

    ``lower``/``upper`` bound the physically meaningful values; ``lower_open`` makes the lower
    bound strict (a speed or a rate of zero would divide by zero). ``paper_label`` is the paper's
    (R)/(E) mark for such values where our copy of the paper shows it, else ``None``.
    ``excel_name`` is the workbook's defined name: the symbol itself, or a documented alias
    where Excel forbids the symbol (``R``).
    """

    symbol: str
    meaning: str
    unit: str
    kind: str
    lower: float = 0.0
    lower_open: bool = False
    upper: float | None = None
    paper_label: str | None = None
    excel_name: str = ""

    def __post_init__(self) -> None:
        if not self.excel_name:
            object.__setattr__(self, "excel_name", self.symbol)

    @property
    def rule(self) -> str:
        """The validity rule in words, as error messages and the workbook state it."""
        if self.upper is not None and self.lower_open:
            return f"must be > {self.lower:g} and ≤ {self.upper:g}"
        if self.upper is not None:
            return f"must be between {self.lower:g} and {self.upper:g}"
        return f"must be {'>' if self.lower_open else '≥'} {self.lower:g}"

    def admits(self, value: float) -> bool:
        """Whether ``value`` is physically meaningful for this input."""
        if not math.isfinite(value):
            return False
        if value < self.lower or (self.lower_open and value == self.lower):
            return False
        return self.upper is None or value <= self.upper

    @property
    def label(self) -> str:
        """A short name a chart or table can show: the meaning's first words, then the symbol
        in brackets (``image pointings per office-person day (ROP)``)."""
        words = re.split(r" \(|[,:]", self.meaning)[0]
        if len(words) > LABEL_WORDS:
            words = words[: LABEL_WORDS - 1].rsplit(" ", 1)[0] + "…"
        return f"{words} ({self.symbol})"

    @property
    def must_be_positive(self) -> bool:
        """Whether zero is excluded (speeds, rates, ratios the model divides by)."""
        return self.lower_open and self.lower == 0


def _cost(symbol: str, meaning: str, unit: str = "$") -> InputSpec:
    return InputSpec(symbol, meaning, unit, "cost")


#: the unit of an input that is a share of something, written as a decimal (0.25, not 25 %)
FRACTION_UNIT = "fraction (0–1)"


def _fraction(symbol: str, meaning: str) -> InputSpec:
    return InputSpec(symbol, meaning, FRACTION_UNIT, "fraction", upper=1.0)


def _positive(symbol: str, meaning: str, unit: str, kind: str, **kw: object) -> InputSpec:
    return InputSpec(symbol, meaning, unit, kind, lower_open=True, **kw)  # type: ignore[arg-type]


def _nonnegative(symbol: str, meaning: str, unit: str, kind: str) -> InputSpec:
    return InputSpec(symbol, meaning, unit, kind)


INPUTS: tuple[InputSpec, ...] = (
    _positive("A", "project area (nearly rectangular)", "m²", "area"),
    _positive(
        "AE",
        "allowable horizontal error ratio between adjacent points (1:50,000 → 0.00002)",
        "ratio",
        "ratio",
        upper=1.0,
        paper_label="R",
    ),
    _positive("SD", "spacing between new points", "m", "distance"),
    _nonnegative("NSI", "existing usable geodetic control points", "points", "count"),
    _nonnegative("NSJ", "new points to be positioned", "points", "count"),
    _cost("CCP", "one colour print"),
    _cost("CBWN", "one black-and-white negative"),
    _nonnegative("NPM", "copies of target-identification prints", "copies", "count"),
    _cost("CAH", "aircraft cost per hour", "$/h"),
    _positive("RA", "aircraft speed", "km/h", "speed"),
    _nonnegative("DAC", "air distance, airfield to project centroid", "m", "distance"),
    _cost("FCPG", "vehicle fuel cost per gallon", "$/gal"),
    _positive("TMPG", "vehicle miles per gallon", "mi/gal", "rate"),
    _cost("CPKM", "vehicle cost per kilometre", "$/km"),
    _cost("TRPD", "vehicle rental per day", "$/day"),
    _positive("R", "vehicle rate of travel", "km/h", "speed", excel_name="RV"),
    _nonnegative("DGT", "ground distance, office to project area", "km", "distance"),
    _fraction("PPT", "fraction of stations needing painted targets"),
    _fraction("PDT", "fraction of stations needing double targets"),
    _nonnegative("TLM", "hours to locate one station (no effect in this model)", "h", "duration"),
    _nonnegative("TSPT", "hours to set one painted target", "h", "duration"),
    _nonnegative("TSLT", "hours to set one paneled target", "h", "duration"),
    _fraction("PPLD", "fraction of panels lost per day while waiting for the flight"),
    _nonnegative("DUF", "days from targets set until the flight", "days", "duration"),
    _nonnegative("PUPT", "hours to pick up one panel", "h", "duration"),
    _cost("CPT", "one painted target"),
    _cost("CLT", "one paneled target"),
    _cost("DCTC", "daily targeting crew cost", "$/day"),
    _cost("PR", "planning cost per day", "$/day"),
    _nonnegative(
        "TSM", "hours to set one monument with accessories (0 = no monumentation)", "h", "duration"
    ),
    _cost("CCD", "daily monumentation crew cost", "$/day"),
    _cost("SMEC", "daily monumentation support equipment cost", "$/day"),
    _cost("CMM", "materials for one monument with accessories"),
    _cost("CPOP", "daily photogrammetric office person cost", "$/day"),
    _positive("ROP", "image pointings per office-person day", "pointings/day", "rate"),
    _positive("RPP", "points plotted on maps per hour", "points/h", "rate"),
    _nonnegative(
        "PFAF",
        "final adjustment factor: adjustment and data-handling time / measurement time",
        "ratio",
        "ratio",
    ),
)

INPUT_SYMBOLS: tuple[str, ...] = tuple(spec.symbol for spec in INPUTS)

#: Inputs beyond the paper's 37, each a job's only when it states it. The block's sides, when
#: they carry an uncertainty of their own (docs/model.md, "Blocks"): the area A is then their
#: product and the block's aspect their ratio, in the model, the routine and every trial.
#: the block's sides by their ``[block]`` key, as the model's inputs
SIDES = {"length": "BLOCK_L", "width": "BLOCK_W"}
BLOCK_SIDES: tuple[InputSpec, ...] = tuple(
    _positive(symbol, f"block {key} {where} the flight lines", "m", "distance")
    for (key, symbol), where in zip(SIDES.items(), ("along", "across"), strict=True)
)
#: the inputs a control method by GPS prices (``[control]``, HR-342; docs/model.md, "Control by
#: GPS"): the ground control it sets and surveys, and what it adds to the flight and the office
GPS_INPUTS: tuple[InputSpec, ...] = (
    _nonnegative("NGPS", "GPS ground control points the block needs", "points", "count"),
    _positive("GSPD", "GPS points observed per survey day", "points/day", "rate"),
    _cost("CGSD", "daily GPS ground-survey crew cost", "$/day"),
    _cost("CGR", "one GPS receiver per day (receiver, antenna, tripod)", "$/day"),
    _nonnegative(
        "GPRO",
        "office-person days to process one day of GPS observations",
        "office days/day",
        "ratio",
    ),
    _positive("FHPD", "hours flown per flight day", "h/day", "duration"),
    _fraction(
        "ATC",
        "aerial triangulation cut by airborne GPS (a share of measurement, reduction, adjustment)",
    ),
)
GPS_SYMBOLS: tuple[str, ...] = tuple(spec.symbol for spec in GPS_INPUTS)
EXTENSIONS: tuple[InputSpec, ...] = (*BLOCK_SIDES, *GPS_INPUTS)
#: every input a job may price, in catalogue order: the paper's 37, then the extensions
EVERY_INPUT: tuple[InputSpec, ...] = (*INPUTS, *EXTENSIONS)
_BY_SYMBOL = {spec.symbol: spec for spec in EVERY_INPUT}
#: each input's number in the catalogue: the paper's 1-37, then the extensions from 38
_VARIABLE = {spec.symbol: k for k, spec in enumerate(EVERY_INPUT, start=1)}


def input_spec(symbol: str) -> InputSpec:
    """The catalogue entry for ``symbol`` (one of the 37 or an extension); ``KeyError`` for a
    symbol the model does not have."""
    return _BY_SYMBOL[symbol]


def variable(symbol: str) -> int:
    """The input's number in the catalogue, the HDR variable its trials draw from: the
    paper's 37 are 1-37 in the paper's order, the extensions follow (38, 39, ...)."""
    return _VARIABLE[symbol]


@dataclass(frozen=True)
class OutputSpec:
    """One intermediate or total of the model: acronym, the paper's equation number, meaning."""

    symbol: str
    equation: str
    meaning: str
    unit: str
    excel_name: str = ""

    def __post_init__(self) -> None:
        if not self.excel_name:
            object.__setattr__(self, "excel_name", self.symbol)


OUTPUTS: tuple[OutputSpec, ...] = (
    OutputSpec("H", "3", "flying height", "m"),
    OutputSpec("G", "", "ground side of one photo", "m"),
    OutputSpec("S", "1", "photo scale", "ratio"),
    OutputSpec("EE", "2", "expected error between adjacent points", "m"),
    OutputSpec("NPS", "4", "photos per strip of primary coverage", "photos"),
    OutputSpec("NST", "4", "strips (primary flight lines)", "strips"),
    OutputSpec("LF", "4", "length flown along the flight lines", "m"),
    OutputSpec("WF", "4", "width flown across the flight lines", "m"),
    OutputSpec("NPPC", "4", "photos of primary coverage", "photos"),
    OutputSpec("TPHC", "5", "photographic materials cost", "$"),
    OutputSpec("CFT", "6", "flight cost", "$"),
    OutputSpec("TCHP", "7", "vehicle cost per kilometre, fuel included", "$/km"),
    OutputSpec("NS", "", "stations to target (existing + new)", "points"),
    OutputSpec("PPS", "8", "painted targets per station", "targets"),
    OutputSpec("PDS", "9", "paneled targets per station", "targets"),
    OutputSpec("TCD", "10", "targeting crew shifts", "shifts"),
    OutputSpec("TTD", "11", "targeting travel distance", "km"),
    OutputSpec("TD", "12", "targeting days", "days"),
    OutputSpec("NCREW", "13", "crews to maintain targets until the flight", "crews"),
    OutputSpec("TTCD", "14", "target-maintenance travel distance", "km"),
    OutputSpec("TPUD", "15", "target pick-up days", "days"),
    OutputSpec("TPTTC", "16", "targeting transportation cost", "$"),
    OutputSpec("TPTEC", "17", "targeting equipment (target) cost", "$"),
    OutputSpec("TPTLC", "18", "targeting labour cost", "$"),
    OutputSpec("PPLC", "19", "planning labour cost", "$"),
    OutputSpec("MD", "23", "monumentation days", "days"),
    OutputSpec("N", "21", "stations monumented per day", "stations/day", excel_name="N_MD"),
    OutputSpec("TMDT", "24", "monumentation travel distance", "km"),
    OutputSpec("PMLC", "25", "monumentation labour cost", "$"),
    OutputSpec("PMEC", "26", "monumentation equipment and materials cost", "$"),
    OutputSpec("PMTC", "27", "monumentation transportation cost", "$"),
    OutputSpec("PMRAC", "28", "measurement, reduction and adjustment cost", "$"),
    OutputSpec("TPTC", "", "total transportation cost", "$"),
    OutputSpec("TPLC", "", "total labour cost", "$"),
    OutputSpec("TPEC", "", "total equipment cost", "$"),
    OutputSpec("TPCOST", "", "total project cost", "$"),
)

OUTPUT_SYMBOLS: tuple[str, ...] = tuple(spec.symbol for spec in OUTPUTS)
#: what a control method by GPS adds to the outputs (docs/model.md, "Control by GPS"): a job's
#: only when it states a method by GPS
GPS_OUTPUTS: tuple[OutputSpec, ...] = (
    OutputSpec("NC", "", "control points the block is tied to (NSI, or NGPS by GPS)", "points"),
    OutputSpec("GSD", "G1", "GPS ground-survey days", "days"),
    OutputSpec("FD", "G2", "flight days with airborne GPS receivers", "days"),
)
#: the equations of docs/model.md's reading of HR-342 into the model
GPS_EQUATIONS = "G1-G7"
#: with a control method by GPS, each output whose formula it changes: its equations and what
#: it then holds (docs/model.md, "Control by GPS")
GPS_CHANGED: dict[str, tuple[str, str]] = {
    "TPHC": ("5, G6", "photographic materials cost, and airborne GPS receivers"),
    "NS": ("", "stations to target (the control points NC + the new points)"),
    "TPTTC": ("16, G3", "targeting transportation, and the GPS survey's vehicle"),
    "TPTEC": ("17, G4", "targeting equipment (targets), and GPS survey receivers"),
    "TPTLC": ("18, G5", "targeting labour cost, and the GPS crew"),
    "PMRAC": ("28, G7", "measurement and adjustment less ATC's cut, GPS processing"),
}
GPS_OUTPUT_SYMBOLS: tuple[str, ...] = tuple(spec.symbol for spec in GPS_OUTPUTS)
_OUTPUT_BY_SYMBOL = {spec.symbol: spec for spec in (*OUTPUTS, *GPS_OUTPUTS)}


def output_spec(symbol: str) -> OutputSpec:
    """The catalogue entry of output ``symbol``; ``KeyError`` for one the model lacks."""
    return _OUTPUT_BY_SYMBOL[symbol]


#: The three cost components and the output that totals each.
COMPONENTS: dict[str, str] = {
    "transportation": "TPTC",
    "labour": "TPLC",
    "equipment": "TPEC",
}

#: Each task's cost outputs by component (the terms of TPTC, TPLC and TPEC, grouped by task).
TASKS: dict[str, dict[str, str]] = {
    "photography and flight": {"transportation": "CFT", "equipment": "TPHC"},
    "targeting": {"transportation": "TPTTC", "labour": "TPTLC", "equipment": "TPTEC"},
    "planning": {"labour": "PPLC"},
    "monumentation": {"transportation": "PMTC", "labour": "PMLC", "equipment": "PMEC"},
    "measurement, reduction and adjustment": {"labour": "PMRAC"},
}
