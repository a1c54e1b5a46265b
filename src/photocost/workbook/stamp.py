"""The generator's stamp: which layout and formula table a workbook was built with.

A workbook built by another version of photocost has its cells where that version put them,
so verify's audit of it against today's generator is a cascade of moved cells and retargeted
formulas that says nothing of edits. The About sheet's generator cell names the version and a
stamp of the layout (every address, span and column of :mod:`.layout`) and of the formula
table, computed from them (so no change can forget to bump it); verify reads it first and, when
it is not this photocost's, says so before anything else, and how to rebuild. The stamp only
explains: a forged one never makes a file pass (every cell is still audited).
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from typing import Any

from .._version import __version__
from . import array_reads, formula_table, sheet_formulas
from . import layout as L
from .address import Cell, Column, Columns

__all__ = ["GENERATOR", "LAYOUT_STAMP", "stamp_of"]


def _canonical(value: Any) -> str | None:
    """A text that is the same in every process for the same layout fact; None for what is
    not one (functions, the limits' table)."""
    if value is None or isinstance(value, (bool, int, float)):
        return repr(value)
    if isinstance(value, Columns):
        return "Columns(" + ",".join(_canonical(c) or "" for c in value.letters) + ")"
    if isinstance(value, Column):
        return f"Column({str(value)!r},{value.label!r},{value.width!r})"
    if isinstance(value, (Cell, str)):
        return repr(str(value))
    if isinstance(value, (tuple, list)):
        parts = [_canonical(v) for v in value]
        return None if None in parts else "(" + ",".join(parts) + ")"  # type: ignore[arg-type]
    if isinstance(value, frozenset):
        parts = sorted(_canonical(v) or "" for v in value)
        return "{" + ",".join(parts) + "}"
    if isinstance(value, Mapping):
        items = [(repr(k), _canonical(v)) for k, v in value.items()]
        return (
            None
            if any(v is None for _, v in items)
            else "{" + ",".join(f"{k}:{v}" for k, v in items) + "}"
        )
    return None


def _layout_text() -> str:
    """Every public layout constant, the formula table and the constructs the sheets' formulas
    share (the HDR uniform, the normal distribution, the volatile read), canonically."""
    facts = []
    for module in (L, formula_table, array_reads, sheet_formulas):
        for name, value in sorted(vars(module).items()):
            layout_fact = isinstance(value, (Column, Columns)) or not callable(value)
            if name.startswith("_") or not layout_fact:
                continue
            text = _canonical(value)
            if text is not None:
                facts.append(f"{module.__name__.rsplit('.', 1)[-1]}.{name}={text}")
    return "\n".join(facts)


#: the layout's and the formula table's SHA-256, its first eight hex digits written as letters
#: (a to p): a word no reader takes for a number glued to text ("3760bee")
LAYOUT_STAMP = "".join(
    "abcdefghijklmnop"[int(digit, 16)]
    for digit in hashlib.sha256(_layout_text().encode("utf-8")).hexdigest()[:8]
)
#: what the About sheet's generator cell says
GENERATOR = f"photocost {__version__}, layout {LAYOUT_STAMP}"


def stamp_of(generator: Any) -> str | None:
    """The layout stamp a generator cell names (``photocost 0.1.0, layout 3f9a2c1e``); None
    when it names none (a workbook built before the stamp, or a cell edited)."""
    if not isinstance(generator, str) or ", layout " not in generator:
        return None
    return generator.rsplit(", layout ", 1)[1].strip() or None
