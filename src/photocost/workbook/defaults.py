"""What ``photocost build`` takes when it is not told: where it writes, how many trials it
accepts. Free of the spreadsheet library, so the command line reads them without loading it."""

from __future__ import annotations

from pathlib import Path

__all__ = ["DEFAULT_WORKBOOK", "MAX_TRIALS", "MIN_TRIALS"]

#: Where ``photocost build`` writes without ``-o``.
DEFAULT_WORKBOOK = Path("workbook") / "photocost.xlsx"
#: the Risk sheet's trials that ``photocost build --trials`` accepts (or 0: none)
MIN_TRIALS, MAX_TRIALS = 10, 100_000
