"""Protection compared exactly: which cells a user may change, and what the sheet forbids.

The generator locks every formula and label and unlocks the cells a user edits, under sheet
protection without a password. A formula cell unlocked, a locked input made hidden, or a
protection flag changed (formatting cells allowed, rows deletable) lets a user or a macro
change what the workbook computes without a trace, so each is a finding of its own kind
(protection turned off altogether: the presentation audit's). LibreOffice and Gnumeric keep
both on an honest save.
"""

from __future__ import annotations

from typing import Any

from ..findings import Finding
from .cell_audit import style_key

__all__ = ["audit_protection"]

#: the sheet protection's flags, each set where its action is forbidden (``sheet`` itself is
#: the presentation audit's)
FLAGS = (
    "objects", "scenarios", "formatCells", "formatColumns", "formatRows", "insertColumns",
    "insertRows", "insertHyperlinks", "deleteColumns", "deleteRows", "selectLockedCells",
    "selectUnlockedCells", "sort", "autoFilter", "pivotTables",
)  # fmt: skip


def _flags(ws: Any) -> dict[str, bool]:
    return {flag: bool(getattr(ws.protection, flag)) for flag in FLAGS}


def _cell_protection(cell: Any) -> tuple[bool, bool]:
    """Locked and hidden (a cell the file does not write: Excel's default, locked, shown)."""
    if cell is None:
        return True, False
    return bool(cell.protection.locked), bool(cell.protection.hidden)


def _merged_away(ws: Any) -> set[tuple[int, int]]:
    """The cells a merge covers but its top-left (what they hold and how they are protected is
    the top-left's: programs write them differently)."""
    away = set()
    for merged in ws.merged_cells.ranges:
        for row in range(merged.min_row, merged.max_row + 1):
            for col in range(merged.min_col, merged.max_col + 1):
                if (row, col) != (merged.min_row, merged.min_col):
                    away.add((row, col))
    return away


def audit_protection(sheet: str, want_ws: Any, got_ws: Any) -> list[Finding]:
    """The sheet's protection flags and every generator cell's locked and hidden, as built."""
    findings = []
    want_flags, got_flags = _flags(want_ws), _flags(got_ws)
    for flag in FLAGS:
        # a flag set forbids its action: the file may forbid more (an .ods round trip
        # protects the drawings), not less
        if want_ws.protection.sheet and want_flags[flag] and not got_flags[flag]:
            findings.append(
                Finding(
                    "protection-changed",
                    sheet,
                    "",
                    f"the sheet protection's {flag}",
                    want_flags[flag],
                    got_flags[flag],
                )
            )
    covered = _merged_away(want_ws)
    seen: dict[Any, tuple[bool, bool]] = {}  # a style's protection (a sheet has few styles)

    def protection(cell: Any, side: str) -> tuple[bool, bool]:
        if cell is None:
            return _cell_protection(cell)
        style = (side, style_key(cell))
        if style not in seen:
            seen[style] = _cell_protection(cell)
        return seen[style]

    for key, want in want_ws._cells.items():
        if key in covered:
            continue
        got = got_ws._cells.get(key)
        expected, found = protection(want, "want"), protection(got, "got")
        if expected != found:
            findings.append(
                Finding(
                    "protection-changed",
                    sheet,
                    want.coordinate,
                    f"{sheet} {want.coordinate} locked, hidden",
                    expected,
                    found,
                )
            )
    return findings
