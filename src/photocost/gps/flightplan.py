"""Flight and control planning (Iowa DOT HR-342, 1993: ``docs/spec/gps-photogrammetry.md`` §1-2).

The flight plan covers a rectangular project of length L (along the flight lines) and width W
with photos of ground side F = H/f·D; the control plan counts the ground control, pass and tie
points that the report's practical rules ask for, conventionally and with GPS.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from ..core.control import ControlRow, control_plan
from ..core.errors import InputError, Problem
from ..core.model import whole_count
from ..project.estimate import Estimate

__all__ = [
    "FLIGHT_INPUTS",
    "FLOWN",
    "ControlRow",
    "FlightPlan",
    "antenna_separation",
    "control_plan",
    "crossfield_geometry",
    "flight_plan",
    "inputs_for",
    "model_flight",
    "relative_accuracy",
]

#: input → (meaning, unit, default, rule): the flight plan's inputs
FLIGHT_INPUTS: dict[str, tuple[str, str, float, str]] = {
    "L": ("project length, along the flight lines", "m", 5000.0, "> 0"),
    "W": ("project width", "m", 3000.0, "> 0"),
    "H": ("flying height above ground", "m", 914.4, "> 0"),
    "f": ("camera focal length", "m", 0.152, "> 0"),
    "D": ("photo format side (a 9 in film: 0.2286 m)", "m", 0.2286, "> 0"),
    "FO": ("forward overlap", "fraction", 0.6, "0 to < 1"),
    "LO": ("lateral overlap", "fraction", 0.3, "0 to < 1"),
}


#: the cost model's camera and overlaps (spec §1 of the paper, docs/model.md "Blocks"): a
#: 0.150 m lens, a photo side G = 1.5·H (a 0.225 m format), photos and strips a third apart
MODEL_CAMERA = {"f": 0.150, "D": 0.225, "FO": 2 / 3, "LO": 2 / 3}


def inputs_for(est: Estimate) -> dict[str, float]:
    """The flight plan's inputs for an estimate's project: the block's own length and width
    (the model's square of side √A when the scenario gives none), the model's flying height H
    (from the accuracy AE) and camera (:data:`MODEL_CAMERA`: one job, one camera and one photo
    scale, the bid's), and the report's overlaps; lengths to the decimetre, as a flight plan
    states them."""
    values = {key: default for key, (_, _, default, _) in FLIGHT_INPUTS.items()}
    length, width = est.scenario.block.dimensions(est.scenario.values()["A"])
    values.update(L=round(length, 1), W=round(width, 1), H=round(est.outputs["H"], 1))
    values.update(f=MODEL_CAMERA["f"], D=MODEL_CAMERA["D"])
    return values


@dataclass(frozen=True)
class FlightPlan:
    """A flight plan: the photo's ground side, the scale, strips and photos (exact and whole)."""

    F: float  # ground side of one photo, m
    scale: float  # f / H
    strips_exact: float
    strips: int
    photos_per_strip_exact: float
    photos_per_strip: int
    photos: int
    line_length: float  # total flight-line length, m (strips · L)


def _checked(values: dict[str, float]) -> dict[str, float]:
    problems = []
    for key, (meaning, unit, _, rule) in FLIGHT_INPUTS.items():
        v = values.get(key)
        ok = isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
        if ok and rule == "> 0":
            ok = v > 0
        elif ok:
            ok = 0 <= v < 1
        if not ok:
            problems.append(Problem(key, v, f"must be {rule} ({meaning}, {unit})"))
    if problems:
        raise InputError(problems, "the flight plan")
    return {k: float(values[k]) for k in FLIGHT_INPUTS}


def flight_plan(values: dict[str, float]) -> FlightPlan:
    """The flight plan for L, W, H, f, D, FO and LO (spec §1); whole counts are rounded up."""
    x = _checked(values)
    F = x["H"] / x["f"] * x["D"]
    NS = max(1.0, (x["W"] - F) / ((1 - x["LO"]) * F) + 1)  # a photo wider than W: one strip
    NP = x["L"] / ((1 - x["FO"]) * F) + 1
    strips, photos = max(1, whole_count(NS)), whole_count(NP)
    return FlightPlan(F, x["f"] / x["H"], NS, strips, NP, photos, strips * photos, strips * x["L"])


def crossfield_geometry(outputs: Mapping[str, float]) -> dict[str, float]:
    """The cost model's own flight (67 % endlap and sidelap, photo side G): the block it
    flies, its strips, photos per strip and photos NPPC = NPS · NST, and its flight-line length
    NST · LF. These are the model's outputs, not a second count (docs/model.md, "Blocks")."""
    return {
        "length": outputs["LF"],
        "width": outputs["WF"],
        "F": outputs["G"],
        "strips": outputs["NST"],
        "photos_per_strip": outputs["NPS"],
        "NPPC": outputs["NPPC"],
        "line_length": outputs["NST"] * outputs["LF"],
    }


#: the model's flight's extent, as its inputs L and W state it: the block flown, not the block
FLOWN = {
    "L": "length flown along the flight lines (LF)",
    "W": "width flown across them (WF)",
}


def model_flight(est: Estimate) -> tuple[FlightPlan, dict[str, float]]:
    """The flight the estimate prices, as a flight plan, and its inputs: the model's block
    flown (LF × WF), flying height, camera and overlaps, and its own counts (NST strips of NPS
    photos; whole numbers rounded up where the scenario keeps the paper's continuous count)."""
    y = crossfield_geometry(est.outputs)
    strips, photos = (whole_count(y[k]) for k in ("strips", "photos_per_strip"))
    plan = FlightPlan(
        y["F"], est.outputs["S"], y["strips"], strips, y["photos_per_strip"], photos,
        strips * photos, y["line_length"],
    )  # fmt: skip
    values = {"L": y["length"], "W": y["width"], "H": est.outputs["H"], **MODEL_CAMERA}
    return plan, values


def _positive(**values: float) -> None:
    """Refuse, naming each, the values that are not > 0."""
    problems = [Problem(k, v, "must be > 0") for k, v in values.items() if not v > 0]
    if problems:
        raise InputError(problems)


def antenna_separation(relative_accuracy: float, angular_accuracy: float) -> float:
    """Antenna separation L = s_rel / s_ang (spec §4), metres, for attitude from GPS antennas."""
    _positive(relative_accuracy=relative_accuracy, angular_accuracy=angular_accuracy)
    return relative_accuracy / angular_accuracy


def relative_accuracy(separation: float, angular_accuracy: float) -> float:
    """The converse: s_rel = L · s_ang (metres from metres and radians)."""
    _positive(separation=separation, angular_accuracy=angular_accuracy)
    return separation * angular_accuracy
