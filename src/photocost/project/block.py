"""The block's shape: a scenario's optional ``[block]`` length, width and strip rule.

The paper's equations see only the area A and lay it out as a square of side √A: NPPC =
(3·√A/G + 1)² photos. A highway corridor of 60 km × 0.5 km has the area of a 5.5 km square
but is flown as a few long strips. Given a length and a width, the model lays A out as that
rectangle (:class:`~photocost.core.model.Shape`, docs/model.md "Blocks"): its photos per strip,
strips, flight lines and control around the perimeter, in whole strips unless
``strips = "paper"`` asks for the paper's continuous counts. Without them it is the paper's
square, exactly as printed.

One source of the block's size (issue 41): with a block the area A *is* length × width. A's
value may be left out (its sigma, unit and distribution stay A's: the block's size is uncertain
through its area, laid out in the block's shape); a value given must agree within
:data:`AREA_TOLERANCE` and is replaced by the product, so the model, the workbook (where A's
cell is the formula ``=BLOCK_L*BLOCK_W``) and the bid price one block.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ..core.distributions import NUMBERS
from ..core.errors import Problem
from ..core.model import Shape
from ..core.validation import brief
from .fields import unknown_keys
from .units import UnitError, conversion, convert, from_model_unit, to_model_unit

__all__ = [
    "AREA_TOLERANCE",
    "STRIP_RULES",
    "UNCERTAINTY_KEYS",
    "Block",
    "as_input",
    "block_area",
    "in_unit",
    "mismatch",
    "read_block",
]

#: length × width may differ from A by this share (rounding of the dimensions)
AREA_TOLERANCE = 0.05
#: how strips and photos per strip are counted: whole (as flown, the default) or the paper's
STRIP_RULES = ("whole", "paper")
#: a side's keys beyond its value and unit that make it an uncertain input of its own
#: (BLOCK_L, BLOCK_W: read as any input is, its sigma and distribution in the side's unit)
UNCERTAINTY_KEYS = ("sigma", "distribution", "p50", *NUMBERS)


def as_input(raw: Any) -> bool:
    """Whether a side is given as an input is: a table with a sigma or a distribution's key
    (then read by the input reader, keys and all)."""
    return isinstance(raw, Mapping) and any(k in raw for k in UNCERTAINTY_KEYS)


@dataclass(frozen=True)
class Block:
    """The block's length (along the flight lines) and width, in m (None: the paper's
    square), and how its strips are counted (:data:`STRIP_RULES`); each side's unit when it
    was typed in another than m (``"20 mi"``), in which it is shown and written back."""

    length: float | None = None
    width: float | None = None
    strips: str = "whole"
    length_unit: str | None = None
    width_unit: str | None = None

    def typed(self, key: str) -> tuple[float, str]:
        """Side ``key`` ("length", "width") in the unit it was typed in (m when none)."""
        metres, unit = float(getattr(self, key)), getattr(self, f"{key}_unit")
        return (metres, "m") if unit is None else (in_unit(metres, unit), unit)

    @property
    def given(self) -> bool:
        return self.length is not None and self.width is not None

    @property
    def area(self) -> float | None:
        """length × width in m² (None: the paper's square, whose area is A as typed)."""
        if not self.given:
            return None
        return float(self.length) * float(self.width)  # type: ignore[arg-type]

    @property
    def ratio(self) -> float:
        """How many times longer than wide (1 for the model's square)."""
        if not self.given:
            return 1.0
        return max(self.length, self.width) / min(self.length, self.width)  # type: ignore[type-var,operator]

    @property
    def shape(self) -> Shape | None:
        """What the model lays A out as: the block's rectangle, or None for the paper's square."""
        if not self.given:
            return None
        return Shape(float(self.length) / float(self.width), self.strips == "whole")  # type: ignore[arg-type]

    def dimensions(self, area: float) -> tuple[float, float]:
        """Length and width: the block's, or the side √A of the model's square twice."""
        if self.given:
            return float(self.length), float(self.width)  # type: ignore[arg-type]
        side = math.sqrt(area)
        return side, side


def in_unit(metres: float, unit: str) -> float:
    """A length in m as a number of ``unit`` (``mi``, ``ft``), to the 12 digits a typed number
    keeps (UnitError for a unit that is not a length)."""
    return float(f"{metres / conversion(unit, 'm', 'a length').factor:.12g}")


#: a length typed as text: a number, then its unit ("20 km", "600 m", "1,200 ft")
_TYPED = re.compile(r"^\s*(\d[\d,]*(?:\.\d*)?(?:[eE][-+]?\d+)?)\s*(\S.*?)?\s*$")


def _dimension(key: str, raw: Any, problems: list[Problem]) -> tuple[float, str | None] | None:
    """Side ``key`` in m, and the unit it was typed in (None: m); None when it does not read."""
    unit = None
    if isinstance(raw, Mapping):
        if not as_input(raw):  # else read as an input, keys and all
            unknown_keys(f"block.{key}", raw, ("value", "unit", *UNCERTAINTY_KEYS), problems)
        raw, unit = raw.get("value", raw.get("p50")), raw.get("unit")
    elif isinstance(raw, str) and (typed := _TYPED.match(raw)):
        raw, unit = float(typed.group(1).replace(",", "")), typed.group(2)
    ok = isinstance(raw, (int, float)) and not isinstance(raw, bool) and math.isfinite(raw)
    if not ok or raw <= 0:
        problems.append(
            Problem(
                f"block.{key}",
                brief(raw),
                'must be a length > 0 in m, "60 km" or { value = 60, unit = "km" }',
            )
        )
        return None
    if unit is None or unit == "m":
        return float(raw), None
    if not isinstance(unit, str):
        problems.append(Problem(f"block.{key}.unit", brief(unit), 'must be text such as "km"'))
        return None
    try:
        return convert(float(raw), 0.0, unit, "m", "a length")[0], unit
    except UnitError as exc:
        problems.append(Problem(f"block.{key}.unit", unit, str(exc)))
        return None


def read_block(raw: Any, problems: list[Problem]) -> Block:
    """The ``[block]`` table: both length and width, or neither (its area is A's value:
    :func:`block_area`)."""
    if raw is None:
        return Block()
    if not isinstance(raw, Mapping):
        problems.append(
            Problem("[block]", brief(raw), "must be a table: length = ..., width = ...")
        )
        return Block()
    unknown_keys("block", raw, ("length", "width", "strips"), problems)
    strips = raw.get("strips", "whole")
    if strips not in STRIP_RULES:
        problems.append(
            Problem(
                "block.strips",
                brief(strips),
                'must be "whole" (strips as flown) or "paper" (the paper\'s continuous count)',
            )
        )
        strips = "whole"
    if ("length" in raw) != ("width" in raw):
        missing = "width" if "length" in raw else "length"
        problems.append(Problem(f"block.{missing}", None, "missing: give both length and width"))
        return Block()
    if "length" not in raw:
        if "strips" in raw:
            problems.append(
                Problem("block.strips", brief(raw["strips"]), "needs a length and a width")
            )
        return Block()
    sides = [_dimension(key, raw[key], problems) for key in ("length", "width")]
    if sides[0] is None or sides[1] is None:
        return Block()
    (length, length_unit), (width, width_unit) = sides
    return Block(length, width, strips, length_unit, width_unit)


def mismatch(length: float, width: float, area: float) -> Problem | None:
    """The rule a block breaks when its length × width is not the area A (beyond
    :data:`AREA_TOLERANCE`), in the words every command and the workbook's checks use."""
    if abs(length * width - area) <= AREA_TOLERANCE * area:
        return None
    return Problem(
        "[block]",
        f"{length:,.0f} m × {width:,.0f} m",
        f"makes {length * width:,.0f} m², but A = {area:,.0f} m²: with a block the area is "
        "length × width; give A that (or leave its value out), or correct the block",
    )


def block_area(entry: Any, block: Block, problems: list[Problem]) -> Any:
    """A's entry with its value the block's length × width (in the entry's unit, when it has
    one), for the input reader; a value typed there that disagrees is a problem."""
    if not block.given or not isinstance(entry, Mapping):
        return entry
    area = block.area
    assert area is not None
    unit, key = entry.get("unit"), "p50" if "p50" in entry and "value" not in entry else "value"
    typed = entry.get(key)
    try:
        if isinstance(typed, (int, float)) and not isinstance(typed, bool) and math.isfinite(typed):
            metres = typed if unit is None else to_model_unit("A", typed, 0.0, unit)[0]
            if metres > 0 and (problem := mismatch(block.length, block.width, metres)):  # type: ignore[arg-type]
                problems.append(problem)
                return entry
        product = area if unit is None else from_model_unit("A", area, 0.0, unit)[0]
    except (UnitError, TypeError):
        return entry  # a unit that does not read: the input reader names it
    return {**entry, key: product}
