"""The block's shape: a scenario's optional ``[block]`` length and width.

The paper's equations see only the area A and lay it out as a square of side √A: NPPC =
(3·√A/G + 1)² photos. A highway corridor of 60 km × 0.5 km has the area of a 5.5 km square
but is flown as one or two long strips, so the square's photo count and its control around the
perimeter do not fit it. The model keeps √A (it is the paper's), the flight plan uses the
block's own length and width, and a block far from square (length/width over
:data:`MAX_RATIO`) is a warning, in the CLI and on the workbook's Checks sheet.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ..core.errors import Problem
from ..core.limits import ValidityWarning
from ..core.validation import brief
from .fields import unknown_keys
from .numbers import fixed
from .units import UnitError, convert

__all__ = ["MAX_RATIO", "Block", "block_warnings", "read_block"]

#: a block longer than this many times its width is a corridor, not the model's square
MAX_RATIO = 3.0
#: length × width may differ from A by this share (rounding of the dimensions)
AREA_TOLERANCE = 0.05


@dataclass(frozen=True)
class Block:
    """The block's length (along the flight lines) and width, in m; None: the model's square."""

    length: float | None = None
    width: float | None = None

    @property
    def given(self) -> bool:
        return self.length is not None and self.width is not None

    @property
    def ratio(self) -> float:
        """How many times longer than wide (1 for the model's square)."""
        if not self.given:
            return 1.0
        return max(self.length, self.width) / min(self.length, self.width)  # type: ignore[type-var,operator]

    def dimensions(self, area: float) -> tuple[float, float]:
        """Length and width: the block's, or the side √A of the model's square twice."""
        if self.given:
            return float(self.length), float(self.width)  # type: ignore[arg-type]
        side = math.sqrt(area)
        return side, side


def _dimension(key: str, raw: Any, problems: list[Problem]) -> float | None:
    unit = None
    if isinstance(raw, Mapping):
        raw, unit = raw.get("value"), raw.get("unit")
    ok = isinstance(raw, (int, float)) and not isinstance(raw, bool) and math.isfinite(raw)
    if not ok or raw <= 0:
        problems.append(
            Problem(
                f"block.{key}",
                brief(raw),
                'must be a length > 0 in m, or { value = 60, unit = "km" }',
            )
        )
        return None
    if unit is None:
        return float(raw)
    if not isinstance(unit, str):
        problems.append(Problem(f"block.{key}.unit", brief(unit), 'must be text such as "km"'))
        return None
    try:
        return convert(float(raw), 0.0, unit, "m", "a length")[0]
    except UnitError as exc:
        problems.append(Problem(f"block.{key}.unit", unit, str(exc)))
        return None


def read_block(raw: Any, area: float | None, problems: list[Problem]) -> Block:
    """The ``[block]`` table: both length and width, or neither; their product near A."""
    if raw is None:
        return Block()
    if not isinstance(raw, Mapping):
        problems.append(
            Problem("[block]", brief(raw), "must be a table: length = ..., width = ...")
        )
        return Block()
    unknown_keys("block", raw, ("length", "width"), problems)
    if ("length" in raw) != ("width" in raw):
        missing = "width" if "length" in raw else "length"
        problems.append(Problem(f"block.{missing}", None, "missing: give both length and width"))
        return Block()
    if "length" not in raw:
        return Block()
    length = _dimension("length", raw["length"], problems)
    width = _dimension("width", raw["width"], problems)
    if length is None or width is None:
        return Block()
    if area is not None and abs(length * width - area) > AREA_TOLERANCE * area:
        problems.append(
            Problem(
                "[block]",
                f"{length:,.0f} m × {width:,.0f} m",
                f"makes {length * width:,.0f} m², but A = {area:,.0f} m²: give A = length × "
                "width, or correct the block",
            )
        )
    return Block(length, width)


def block_warnings(block: Block) -> list[ValidityWarning]:
    """The corridor warning, when the block is far from the model's square."""
    if block.ratio <= MAX_RATIO:
        return []
    length, width = block.length, block.width
    return [
        ValidityWarning(
            "corridor",
            f"the block ({fixed(length)} m × {fixed(width)} m) is {fixed(block.ratio, 1)} times "
            "as long as it is wide: the model lays A out as a square (√A), which does not fit a "
            "corridor; "
            "read the strips and photos on the Flight plan sheet (photocost flightplan --scenario)",
        )
    ]
