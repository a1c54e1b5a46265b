"""A zoo of scenarios over what a user can write (issue 40): every shipped template; units
metric, US and mixed; no block, a rectangle and a corridor; each distribution; a correlated
group; a calibration profile; a dated and an undated bid, US units, unit prices, markups
shown, each risk statement; long firm texts and a three-line address.

Each member is drawn from :data:`SEED` by :func:`members` (the same seed, the same zoo), written
as a user writes a file: the template's own text with its tables edited in place, comments
kept, a comment on each line the zoo adds. ``PHOTOCOST_ZOO`` sets how many members the tests
take (all of :data:`SIZE` by default, as CI runs them; a quick run takes a few).
"""

from __future__ import annotations

import math
import os
import random
from dataclasses import dataclass

import tomlkit

from photocost.core.catalogue import input_spec
from photocost.project.scenario import template_path
from photocost.project.units import from_model_unit, to_model_unit

#: the zoo's seed: printed by every test that fails on a member
SEED = 40
#: how many members the whole zoo has
SIZE = 8

TEMPLATES = (
    "ada_county_1978.toml",
    "ada_county_2024.toml",
    "brown_1976.toml",
    "brown_2024.toml",
    "ada_county_risk.toml",
    "ada_county_calibrated.toml",
)
#: an input typed in another unit, by unit system (symbol → unit)
TYPED = {
    "metric": {},
    "US": {"A": "acres", "SD": "ft", "R": "mph", "CPKM": "$/mi", "DGT": "mi", "DAC": "ft"},
    "mixed": {"A": "km2", "R": "mph", "TMPG": "L/100 km"},
}
#: each distribution on an input it suits (the value its most likely, mean or P50)
SPREADS = {  # symbol, the distribution's bounds as shares of the value (none: the sigma)
    "lognormal": ("CAH", {}),
    "triangular": ("DCTC", {"min": 0.9, "max": 1.4}),
    "pert": ("PFAF", {"min": 0.85, "max": 1.5}),
    "quantiles": ("ROP", {"p10": 0.75, "p90": 1.12}),
}
#: each member's control: the paper's, or a method by GPS with the template's inputs (a
#: calibrated member and a corridor with uncertain sides among them)
CONTROLS = ("conventional", "airborne GPS", "conventional", "GPS ground control")
GPS_TEMPLATE = template_path("gps_control_2024.toml")
RISK_STATEMENTS = (
    "plain",
    "none",
    "We price this job at a level it falls below four times in five.",
)
LONG_FIRM = {
    "name": "Snake River Geomatics and Photogrammetric Control Surveys, LLC",
    "address": "1200 W Front Street, Suite 400\nBoise, ID 83702\nUnited States of America",
    "registration": "Idaho PLS 12345 · Professional Land Surveyors licensed in ID, OR, WA and UT",
    "contact": "(208) 555-0142 · estimating@snakerivergeo.example · www.snakerivergeo.example",
}


@dataclass(frozen=True)
class Member:
    """One scenario of the zoo: its name (what it holds) and its file's text."""

    name: str
    template: str
    text: str
    #: the alternates its bid offers: each file's name and text, written beside it
    alternates: tuple[tuple[str, str], ...] = ()


def _typed(symbol: str, entry: dict, unit: str) -> None:
    """``entry`` (an input's inline table, in the model's unit) typed in ``unit`` instead."""
    value, sigma = from_model_unit(symbol, float(entry["value"]), float(entry["sigma"]), unit)
    entry["value"], entry["sigma"] = float(f"{value:.6g}"), float(f"{sigma:.4g}")
    entry["unit"] = unit


def _uncertain_side(sides: dict, index: int, units: str, length: float, width: float) -> None:
    """A corridor's width with a sigma (8 %), or its length with a triangular distribution
    (−5 % to +10 %), in the units the side is typed in."""
    table = tomlkit.inline_table()
    if index % 2 == 0:
        feet = units == "US"
        value = width / 0.3048 if feet else width
        table.update({"value": float(f"{value:.5g}"), "sigma": float(f"{0.08 * value:.3g}")})
        if feet:
            table["unit"] = "ft"
        table.comment("the corridor's width as designed, ± 8 %")
        sides["width"] = table
        return
    unit, per = ("mi", 1609.344) if units == "US" else ("km", 1000.0)
    value = float(f"{length / per:.5g}")
    table.update({"value": value, "distribution": "triangular"})
    table.update({"min": float(f"{0.95 * value:.5g}"), "max": float(f"{1.1 * value:.5g}")})
    table["unit"] = unit
    table.comment("along the flight lines: the route may grow")
    sides["length"] = table


def _member(rng: random.Random, index: int) -> Member:
    template = TEMPLATES[index % len(TEMPLATES)]
    doc = tomlkit.parse(template_path(template).read_text(encoding="utf-8"))
    # each choice in turn (every one in the zoo, in different pairs), the rest drawn
    units = tuple(TYPED)[index % 3]
    block = ("none", "rectangle", "corridor")[(index // 3) % 3]
    spread = ("none", *SPREADS)[index % 5]
    risk = RISK_STATEMENTS[(index + 1) % 3]
    dated = index % 2 == 1
    grouped = "correlation" not in doc and rng.random() < 0.5
    us_bid = units == "US" or rng.random() < 0.3
    long_firm = rng.random() < 0.5
    inputs = doc["inputs"]
    for symbol, unit in TYPED[units].items():
        entry = inputs[symbol]
        if "distribution" in entry or "unit" in entry:
            continue
        new = {k: v for k, v in entry.unwrap().items()}
        _typed(symbol, new, unit)
        table = tomlkit.inline_table()
        table.update(new)
        table.comment(f"typed in {unit}")
        inputs[symbol] = table
    if spread != "none":
        symbol, shares = SPREADS[spread]
        entry = inputs[symbol].unwrap()
        if "distribution" not in entry and "unit" not in entry:
            value = float(entry["value"])
            table = tomlkit.inline_table()
            table.update({"value": value, "distribution": spread})
            if shares:
                table.update({k: float(f"{share * value:.6g}") for k, share in shares.items()})
            else:
                table["sigma"] = entry["sigma"]
            inputs[symbol] = table
    area = to_model_unit("A", float(inputs["A"]["value"]), 0.0, inputs["A"].get("unit", "m²"))[0]
    if block != "none":
        width = 1200.0 if block == "corridor" else math.sqrt(area / 2)
        length = area / width
        sides = tomlkit.table()
        if units == "US":
            sides.add("length", f"{length / 1609.344:.5g} mi")
            sides.add("width", f"{width / 0.3048:.5g} ft")
        else:
            sides.add("length", f"{length / 1000:.5g} km")
            sides.add("width", float(f"{width:.5g}"))
        sides["length"].comment("along the flight lines")
        if block == "corridor":  # its sides uncertain, inputs of their own (issue 41)
            _uncertain_side(sides, index, units, length, width)
            inputs["A"]["sigma"] = 0  # the size's uncertainty is the sides'
        doc["block"] = sides  # at the end: the reader takes the tables in any order
    control = CONTROLS[index % len(CONTROLS)]
    if control != "conventional":  # the template's inputs, the method's own (issue 46)
        table = tomlkit.parse(GPS_TEMPLATE.read_text(encoding="utf-8"))["control"]
        table["method"] = control
        if control == "GPS ground control":
            del table["FHPD"]  # airborne GPS's: a workbook holds the method's inputs only
        doc["control"] = table
    if grouped:
        group = tomlkit.inline_table()
        group.update({"inputs": ["CAH", "DCTC", "CPOP"], "rank": 0.5})
        doc["correlation"] = {"day rates": group}
    bid = doc.setdefault("bid", tomlkit.table())
    if dated:
        bid["date"] = tomlkit.date("2026-03-02")
        bid["date_format"] = rng.choice(("ISO", "DMY", "MDY", "long"))
    bid["units"] = "US" if us_bid else "metric"
    bid["unit_prices"] = rng.random() < 0.5
    bid["show_markups"] = rng.random() < 0.5
    bid["risk_statement"] = risk
    if long_firm:
        firm = doc.setdefault("firm", tomlkit.table())
        for key, value in LONG_FIRM.items():
            firm[key] = tomlkit.string(value, multiline="\n" in value) if "\n" in value else value
        doc["project"]["client_address"] = (
            "District 3 Design\n8150 Chinden Boulevard\nBoise, ID 83714"
        )
    alternates: tuple[tuple[str, str], ...] = ()
    if index % len(CONTROLS) == 2:  # a conventional job offering airborne GPS (issue 46)
        alternate = tomlkit.parse(tomlkit.dumps(doc))
        alternate["project"]["name"] = f"{doc['project']['name']}, airborne GPS"
        table = tomlkit.parse(GPS_TEMPLATE.read_text(encoding="utf-8"))["control"]
        alternate["control"] = table
        alternates = (("airborne-gps.toml", tomlkit.dumps(alternate)),)
        bid["alternates"] = [name for name, _ in alternates]
        bid["alternates"].comment("the zoo's: the job by airborne GPS, beside it")
    parts = [
        template.removesuffix(".toml"), units, block,
        "uncertain sides" if block == "corridor" else "", spread, "group" if grouped else "",
        "dated" if dated else "undated", "US-bid" if us_bid else "",
        f"risk-{RISK_STATEMENTS.index(risk)}", "long-firm" if long_firm else "",
        "" if control == "conventional" else control.replace(" ", "-"),
        "alternate" if alternates else "",
    ]  # fmt: skip
    head = f"# zoo member {index} of seed {SEED}\n"
    return Member("+".join(p for p in parts if p), template, head + tomlkit.dumps(doc), alternates)


def members(size: int | None = None) -> list[Member]:
    """The zoo's first ``size`` members (``PHOTOCOST_ZOO``, else all :data:`SIZE`)."""
    size = size if size is not None else int(os.environ.get("PHOTOCOST_ZOO", SIZE))
    rng = random.Random(SEED)
    return [_member(rng, k) for k in range(SIZE)][:size]


def spec_unit(symbol: str) -> str:
    """The model's unit of an input (for messages)."""
    return input_spec(symbol).unit
