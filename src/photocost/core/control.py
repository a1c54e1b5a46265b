"""The report's control rules (Iowa DOT HR-342 §4.6, ``docs/spec/gps-photogrammetry.md`` §2).

The pass, tie and ground control points a strip and a block of photos need, conventionally and
with GPS, as counted rows; and the ground control alone, which the limits of validity compare
with the control the job is tied to (the flight plan's sheet and command show the rows). And
the control methods a scenario's ``[control]`` prices (docs/model.md, "Control by GPS"): which
inputs each states, and the ground control each needs by default.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

__all__ = [
    "AIRBORNE",
    "CONVENTIONAL",
    "GPS_CONTROL",
    "METHODS",
    "ControlRow",
    "control_plan",
    "ground_control_needed",
    "method_of",
]

#: the control methods, as HR-342 names them: the paper's (the block tied to existing
#: control), GPS for the ground control, and airborne GPS (camera positions at exposure)
CONVENTIONAL, GPS_CONTROL, AIRBORNE = "conventional", "GPS ground control", "airborne GPS"
#: each method's inputs beyond the paper's (the catalogue's GPS_INPUTS), in catalogue order
_GROUND = ("NGPS", "GSPD", "CGSD", "CGR", "GPRO")
METHODS: dict[str, tuple[str, ...]] = {
    CONVENTIONAL: (),
    GPS_CONTROL: _GROUND,
    AIRBORNE: (*_GROUND, "FHPD", "ATC"),  # and the flight's receivers and cut
}
#: the model's coverage: primary photos and strips a third of a photo apart (67 %, [4])
MODEL_OVERLAP = 2 / 3
#: HR-342 §7: six GPS ground control points for block triangulation
SIX_GPS_POINTS = 6


def method_of(x: Mapping[str, Any]) -> str:
    """The control method a job's inputs price: by the inputs it states (the last method
    whose inputs are all there), so the model, the routine and every trial read one fact."""
    return next(m for m in reversed(METHODS) if all(s in x for s in METHODS[m]))


@dataclass(frozen=True)
class ControlRow:
    """One count of the control plan: what, how many conventionally and with GPS, and why."""

    item: str
    conventional: int
    gps: int
    rule: str


def control_plan(strips: int, photos: int, forward: float, lateral: float) -> dict[str, list]:
    """The report's control rules (spec §2) for one strip and for the block, as counted rows."""
    pairs, triples = max(photos - 1, 0), max(photos - 2, 0)
    strip = [
        ControlRow(
            "pass points common to 2 adjacent photos",
            6 * pairs,
            6 * pairs,
            "6 per pair of adjacent photos",
        ),
        ControlRow(
            "pass points common to 3 adjacent photos",
            3 * triples,
            3 * triples,
            "3 per 3 adjacent photos",
        ),
        ControlRow(
            "horizontal ground control",
            4 + 2 * (photos // 5),
            0,
            "2 at the start, 2 at the end, 2 in every 5th photo; with GPS camera positions none",
        ),
        ControlRow(
            "vertical (height) ground control",
            math.ceil(photos / 2),
            1,
            "along the centre line in every other photo; with GPS camera positions at "
            "least 1 (the report adds centre-line elevation control)",
        ),
    ]
    no_ground = forward >= 0.6 and lateral >= 0.6
    block = [
        ControlRow(
            "pass points (the strip rules, every strip)",
            strips * (strip[0].conventional + strip[1].conventional),
            strips * (strip[0].gps + strip[1].gps),
            "as in each strip",
        ),
        ControlRow(
            "tie points between adjacent strips",
            3 * pairs * max(strips - 1, 0),
            3 * pairs * max(strips - 1, 0),
            "3 per 2 adjacent models in 2 adjacent strips",
        ),
        ControlRow(
            "ground control (horizontal and vertical)",
            4,
            0 if no_ground else SIX_GPS_POINTS,
            "4 at the corners; with GPS 6 GPS ground control points, none with GPS "
            "camera positions at 60 % forward and lateral overlap",
        ),
    ]
    return {"strip": strip, "block": block}


def ground_control_needed(strips: int, photos: int, method: str = CONVENTIONAL) -> int:
    """The ground control points the report's rules need for the model's flight: a block's
    (two strips or more) 4 at the corners, a single strip's horizontal and vertical control;
    with GPS ground control the report's six GPS points a block (§7), with airborne GPS none
    at the model's 67 % forward and lateral coverage (§7: possible from 60 %), a strip's one
    height control."""
    if method == GPS_CONTROL:
        return SIX_GPS_POINTS
    plan = control_plan(strips, photos, MODEL_OVERLAP, MODEL_OVERLAP)
    column = "gps" if method == AIRBORNE else "conventional"
    if strips >= 2:
        row = next(r for r in plan["block"] if r.item.startswith("ground control"))
        return getattr(row, column)
    return sum(getattr(r, column) for r in plan["strip"] if "ground control" in r.item)
