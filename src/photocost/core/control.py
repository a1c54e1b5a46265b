"""The report's control rules (Iowa DOT HR-342 §4.6, ``docs/spec/gps-photogrammetry.md`` §2).

The pass, tie and ground control points a strip and a block of photos need, conventionally and
with GPS, as counted rows; and the ground control alone, which the limits of validity compare
with the scenario's existing control (the flight plan's sheet and command show the rows).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

__all__ = ["ControlRow", "control_plan", "ground_control_needed"]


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
            0 if no_ground else 6,
            "4 at the corners; with GPS 6 GPS ground control points, none with GPS "
            "camera positions at 60 % forward and lateral overlap",
        ),
    ]
    return {"strip": strip, "block": block}


def ground_control_needed(strips: int, photos: int) -> int:
    """The ground control points the report's rules need, conventionally: a block's (two
    strips or more) 4 at the corners; a single strip's horizontal and vertical control."""
    plan = control_plan(strips, photos, 2 / 3, 2 / 3)
    if strips >= 2:
        return next(r.conventional for r in plan["block"] if r.item.startswith("ground control"))
    return sum(r.conventional for r in plan["strip"] if "ground control" in r.item)
