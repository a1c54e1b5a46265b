"""The terms of a bid (a scenario's ``[firm]`` and ``[bid]``): who bids, the markups, and what
the client reads: number, dates, scope, assumptions, exclusions, schedule, payment and tax."""

from __future__ import annotations

import datetime
import math
from collections.abc import Mapping
from dataclasses import dataclass
from statistics import NormalDist
from typing import Any

from ..core.errors import Problem
from ..core.validation import brief
from .fields import (
    read_date,
    read_flag,
    read_fraction,
    read_text,
    read_texts,
    read_whole,
    unknown_keys,
)

__all__ = [
    "BASIS_LABELS",
    "DATE_FORMATS",
    "LIST_SLOTS",
    "MAX_ALTERNATES",
    "BidTerms",
    "Firm",
    "bid_terms",
    "contingency_spelled",
    "firm",
    "shown_date",
]

#: each contingency basis and its name on the Pricing sheet (the list the user picks from)
BASIS_LABELS = {"montecarlo": "Monte Carlo", "normal": "normal", "sigmas": "sigmas"}

#: the dates a bid may print: the scenario's name → (spreadsheet number format, an example)
DATE_FORMATS = {
    "ISO": ("yyyy-mm-dd", "2026-12-15"),
    "DMY": ("dd/mm/yyyy", "15/12/2026"),
    "MDY": ("mm/dd/yyyy", "12/15/2026"),
    "long": ("d mmmm yyyy", "15 December 2026"),
}

#: the workbook keeps this many assumptions and this many exclusions (editable slots)
LIST_SLOTS = 6
#: a bid offers at most this many alternates (``[bid] alternates``: the workbook's rows)
MAX_ALTERNATES = 3

DEFAULT_ASSUMPTIONS = (
    "The client grants right of entry to every station.",
    "The stations are reached by road or on foot; no helicopter or boat access is included.",
)
DEFAULT_EXCLUSIONS = (
    "Mapping, orthophotos and topographic compilation.",
    "Permits, traffic control and compensation of landowners.",
    "Re-flights and standby caused by events outside our control.",
)
DEFAULT_PAYMENT = "Invoiced monthly as the work progresses; payable within 30 days of invoice."


def contingency_spelled(mode: str, sigmas: Any, percentile: Any) -> str:
    """A contingency as a scenario file spells it (``P80``, ``P80 normal``, ``1 sigma``), the
    syntax :func:`bid_terms` parses. The figures may be what a workbook cell holds: anything
    but a number is spelled as it is, for the parser to refuse by name."""

    def shown(figure: Any) -> str:
        number = isinstance(figure, (int, float)) and not isinstance(figure, bool)
        return f"{figure:g}" if number else str(figure)

    if mode == "sigmas":
        return f"{shown(sigmas)} sigma"
    return f"P{shown(percentile)}{' normal' if mode == 'normal' else ''}"


def shown_date(iso: str, date_format: str) -> str:
    """An ISO date as the bid prints it in one of :data:`DATE_FORMATS`."""
    day = datetime.date.fromisoformat(iso)
    if date_format == "DMY":
        return f"{day.day:02d}/{day.month:02d}/{day.year}"
    if date_format == "MDY":
        return f"{day.month:02d}/{day.day:02d}/{day.year}"
    if date_format == "long":
        return f"{day.day} {day.strftime('%B')} {day.year}"
    return day.isoformat()


@dataclass(frozen=True)
class Firm:
    """The firm that bids, as the bid's letterhead shows it."""

    name: str = ""
    address: str = ""  # may span lines
    registration: str = ""  # licence or registration number
    contact: str = ""  # telephone, e-mail


@dataclass(frozen=True)
class BidTerms:
    """The markups and the bid's own content.

    Overhead, profit and tax are fractions. The contingency is the Monte Carlo percentile of
    TPCOST less TPCOST (``montecarlo``, the default: ``"P80"``), the normal approximation's
    z·sigma at that percentile (``normal``: ``"P80 normal"``), or a number of sigmas
    (``sigmas``: ``"1.5 sigma"``). An empty ``date`` dates the bid the day it is opened or
    printed. The client sees the markups only with ``show_markups``.
    """

    estimator: str = ""
    date: str = ""  # ISO, or "" for the day it is printed
    currency: str = "$"
    overhead: float = 0.15
    profit: float = 0.10
    contingency_mode: str = "montecarlo"  # or "normal" or "sigmas"
    contingency_sigmas: float = 1.0
    contingency_percentile: float = 80.0
    number: str = ""
    valid_days: int = 30
    date_format: str = "ISO"
    show_markups: bool = False
    tax_name: str = "Tax"
    tax_rate: float = 0.0
    scope: str = ""
    schedule: str = ""
    #: the risk as the client reads it: "plain" (the sentence from the trials), "none", or the
    #: firm's own words
    risk_statement: str = "plain"
    #: the units of the client's text: "metric" (m, km², cm) or "US" (ft, acres, mi, in)
    units: str = "metric"
    #: the tasks as a schedule of quantity × unit price (photos, stations, monuments, points)
    unit_prices: bool = False
    payment_terms: str = DEFAULT_PAYMENT
    assumptions: tuple[str, ...] = DEFAULT_ASSUMPTIONS
    exclusions: tuple[str, ...] = DEFAULT_EXCLUSIONS
    #: the alternative plans the client may choose instead (their scenario files, beside this
    #: one), each priced as an additive or deductive alternate on the same trials
    alternates: tuple[str, ...] = ()

    @property
    def z(self) -> float:
        """The number of sigmas the contingency adds (on the normal and sigmas bases)."""
        if self.contingency_mode == "sigmas":
            return self.contingency_sigmas
        return NormalDist().inv_cdf(self.contingency_percentile / 100)

    @property
    def contingency_words(self) -> str:
        if self.contingency_mode == "sigmas":
            return f"{self.contingency_sigmas:g} sigma"
        if self.contingency_mode == "normal":
            return f"P{self.contingency_percentile:g} of the normal approximation"
        return f"Monte Carlo P{self.contingency_percentile:g}"

    @property
    def contingency_text(self) -> str:
        """The contingency as a scenario file writes it: ``P80``, ``P80 normal``, ``1 sigma``."""
        return contingency_spelled(
            self.contingency_mode, self.contingency_sigmas, self.contingency_percentile
        )

    @property
    def number_format(self) -> str:
        """The spreadsheet number format of the bid's dates."""
        return DATE_FORMATS[self.date_format][0]


_FIRM_KEYS = ("name", "address", "registration", "contact")
_BID_KEYS = (
    "estimator", "date", "date_format", "number", "valid_days", "currency", "overhead",
    "profit", "contingency", "show_markups", "tax_name", "tax_rate", "scope", "schedule",
    "payment_terms", "assumptions", "exclusions", "risk_statement", "units", "unit_prices",
    "alternates",
)  # fmt: skip
#: the units the client's text may be in (``[bid] units``)
UNIT_SYSTEMS = ("metric", "US")


def _table(name: str, raw: Any, problems: list[Problem]) -> Mapping[str, Any]:
    if raw is None:
        return {}
    if not isinstance(raw, Mapping):
        problems.append(Problem(f"[{name}]", brief(raw), "must be a table of key = value lines"))
        return {}
    return raw


def firm(raw: Any, problems: list[Problem]) -> Firm:
    """The ``[firm]`` table of a scenario (every key optional), problems appended."""
    raw = _table("firm", raw, problems)
    unknown_keys("firm", raw, _FIRM_KEYS, problems)
    return Firm(
        *(read_text("firm", raw, k, "", problems, one_line=k != "address") for k in _FIRM_KEYS)
    )


def _contingency(raw: Mapping[str, Any], problems: list[Problem]) -> tuple[str, float, float]:
    mode, sigmas, percentile = "montecarlo", BidTerms.contingency_sigmas, 80.0
    contingency = raw.get("contingency", "P80")
    text = str(contingency).strip().lower().replace(" ", "")
    try:
        if text.startswith("p"):
            if text.endswith("normal"):
                mode, text = "normal", text.removesuffix("normal")
            percentile = float(text[1:])
            if not 50 <= percentile <= 99.9:
                raise ValueError
        elif text.endswith(("sigma", "sigmas")):
            mode, sigmas = "sigmas", float(text.removesuffix("s").removesuffix("sigma"))
            if not 0 <= sigmas <= 10 or not math.isfinite(sigmas):
                raise ValueError
        else:
            raise ValueError
    except ValueError:
        problems.append(
            Problem(
                "bid.contingency",
                contingency,
                "must be a percentile such as "
                '"P80" (50 to 99.9) or a number of sigmas such as "1.5 sigma"',
            )
        )
        return "montecarlo", BidTerms.contingency_sigmas, 80.0
    return mode, sigmas, percentile


def bid_terms(raw: Any, problems: list[Problem]) -> BidTerms:
    """The ``[bid]`` table of a scenario (every key optional), problems appended."""
    raw = _table("bid", raw, problems)
    unknown_keys("bid", raw, _BID_KEYS, problems)
    d = BidTerms()

    def line(key: str) -> str:
        return read_text("bid", raw, key, getattr(d, key), problems, one_line=True)

    def lines(key: str) -> str:
        return read_text("bid", raw, key, getattr(d, key), problems)

    date_format = line("date_format")
    if date_format not in DATE_FORMATS:
        problems.append(
            Problem("bid.date_format", date_format, f"must be one of {', '.join(DATE_FORMATS)}")
        )
        date_format = d.date_format
    mode, sigmas, percentile = _contingency(raw, problems)
    return BidTerms(
        estimator=line("estimator"),
        date=read_date("bid", raw, "date", problems),
        currency=line("currency"),
        overhead=read_fraction("bid", raw, "overhead", d.overhead, problems),
        profit=read_fraction("bid", raw, "profit", d.profit, problems),
        contingency_mode=mode,
        contingency_sigmas=sigmas,
        contingency_percentile=percentile,
        number=line("number"),
        valid_days=read_whole("bid", raw, "valid_days", d.valid_days, (1, 3650), problems),
        date_format=date_format,
        show_markups=read_flag("bid", raw, "show_markups", d.show_markups, problems),
        unit_prices=read_flag("bid", raw, "unit_prices", d.unit_prices, problems),
        tax_name=line("tax_name"),
        tax_rate=read_fraction("bid", raw, "tax_rate", d.tax_rate, problems),
        scope=lines("scope"),
        schedule=lines("schedule"),
        payment_terms=lines("payment_terms"),
        assumptions=read_texts("bid", raw, "assumptions", d.assumptions, LIST_SLOTS, problems),
        exclusions=read_texts("bid", raw, "exclusions", d.exclusions, LIST_SLOTS, problems),
        risk_statement=lines("risk_statement") or d.risk_statement,
        units=_units(line("units") or d.units, problems),
        alternates=_alternates(raw, problems),
    )


def _alternates(raw: Mapping[str, Any], problems: list[Problem]) -> tuple[str, ...]:
    """The alternates' scenario files, each once (:data:`MAX_ALTERNATES` at most)."""
    names = read_texts("bid", raw, "alternates", (), MAX_ALTERNATES, problems)
    for name in {n for n in names if names.count(n) > 1}:
        problems.append(Problem("bid.alternates", name, "each alternate once"))
    bad = [n for n in names if not n.lower().endswith(".toml")]
    for name in bad:
        rule = 'a scenario file of the alternative plan, beside this one: "airborne-gps.toml"'
        problems.append(Problem("bid.alternates", name, rule))
    return () if bad or len(set(names)) < len(names) else names


def _units(text: str, problems: list[Problem]) -> str:
    """``metric`` or ``US`` (in any case), else a problem."""
    for system in UNIT_SYSTEMS:
        if text.strip().lower() == system.lower():
            return system
    problems.append(Problem("bid.units", text, 'must be "metric" or "US"'))
    return BidTerms.units
