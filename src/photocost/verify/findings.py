"""What verification reports: findings (one thing wrong, at its cell) and a file's report."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

__all__ = ["COSMETIC", "KINDS", "Finding", "Report"]

#: finding kinds, and what each says in words
KINDS = {
    "sheet-missing": "a sheet is renamed or missing",
    "sheet-added": "a sheet was added",
    "name-missing": "a defined name is deleted",
    "name-retargeted": "a defined name points at another cell",
    "name-added": "a defined name was added (at workbook or sheet scope)",
    "external-link": "the file links to or fetches from outside the workbook",
    "cells-moved": "rows were inserted or deleted, so cells moved",
    "formula-constant": "a formula was replaced by a constant",
    "formula-changed": "a formula's coefficient or operator changed",
    "formula-retargeted": "a formula points at other cells",
    "formula-as-text": "a formula was replaced by text that reads like it",
    "formula-forbidden": "a formula reaches outside the workbook or builds references",
    "cell-added": "a cell the generator leaves empty holds something",
    "label-changed": "a label or fixed value changed",
    "input-text": "an input cell holds text or is empty",
    "input-formula": "an input cell holds a formula",
    "input-range": "an input is outside its valid range",
    "trials-changed": "the trial count disagrees with the Trials sheet's rows",
    "calc-manual": "calculation is set to manual",
    "presentation": "a presentation change that can hide a result",
    "stale-values": "values saved in the file disagree with a recomputation",
    "numbers": "a recomputed output disagrees with the reference model",
}


#: the kinds that are warnings: the numbers hold, but something can hide them
COSMETIC = frozenset({"presentation"})


@dataclass(frozen=True)
class Finding:
    """One thing wrong: its kind, where, which equation or input, what was expected and found."""

    kind: str
    sheet: str
    cell: str
    what: str
    expected: Any
    found: Any

    @property
    def message(self) -> str:
        where = f"{self.sheet}!{self.cell}" if self.cell else self.sheet
        return (
            f"{where}: {KINDS[self.kind]} ({self.what}): expected {_show(self.expected)}, "
            f"found {_show(self.found)}"
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "sheet": self.sheet,
            "cell": self.cell,
            "what": self.what,
            "expected": _jsonable(self.expected),
            "found": _jsonable(self.found),
            "message": self.message,
        }


def _show(value: Any) -> str:
    if value is None:
        return "(empty)"
    if isinstance(value, float):
        return f"{value:.10g}"
    return repr(value) if isinstance(value, str) else str(value)


def _jsonable(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value if isinstance(value, (str, int, float, bool, type(None))) else str(value)


@dataclass
class Report:
    """What verifying one file found."""

    path: str
    findings: list[Finding] = field(default_factory=list)
    differences: dict[str, float] = field(default_factory=dict)  # output → largest rel diff
    engines: tuple[str, ...] = ()
    refused: str | None = None  # why the file was not read at all
    notes: list[str] = field(default_factory=list)
    allow_cosmetic: bool = False  # presentation findings are reported but do not fail

    @property
    def status(self) -> int:
        """0 all holds, 1 findings, 2 the file was refused or unreadable."""
        if self.refused:
            return 2
        failing = [f for f in self.findings if not (self.allow_cosmetic and f.kind in COSMETIC)]
        return 1 if failing else 0

    @property
    def largest_difference(self) -> float:
        return max(self.differences.values(), default=0.0)

    def to_json(self) -> dict[str, Any]:
        return {
            "file": self.path,
            "status": ("ok", "findings", "refused")[self.status],
            "refused": self.refused,
            "engines": list(self.engines),
            "findings": [f.to_json() for f in self.findings],
            "largest_relative_difference": {k: _jsonable(v) for k, v in self.differences.items()},
            "notes": self.notes,
        }
