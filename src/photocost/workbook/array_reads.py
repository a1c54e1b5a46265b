"""How a formula outside an array formula reads the array's cells: through
``IF(NOW()>0,ref)``.

LibreOffice never takes an array formula's saved values when it opens an xlsx (with its default
setting, "never recalculate"): it marks every array dirty, to be computed when something reads
it. A change travels to the cells that depend on it only through cells that were clean, so
after an edit of an input, a plain cell that reads the trials (the Risk sheet's mean, P80, the
bid's risk sentence) is never told that its trials changed, and keeps its saved value until a
hard recalculation (Ctrl+Shift+F9), while the arrays themselves are right. A cell whose formula
calls a volatile function is recalculated after every change, in LibreOffice, Excel and
Gnumeric alike, and what depends on it follows; ``IF(NOW()>0,ref)`` is the same range, and
volatile. (It was ``OFFSET(ref,0,0)``, which HyperFormula refuses, "First argument to OFFSET is
not a reference", and ``OFFSET(first,0,0,rows,columns)`` is a reference ``formulas`` cannot
follow: the probe workbook shows each engine on the three; issue 45.) So every reading of an
array from outside the arrays goes through :func:`volatile`
(the Trials' and Calibration's kept costs by their name, the Risk sheet's excluded trials, the
rank correlations), and so does the one-cell array of a metalog's moments, read by plain cells
across the workbook (``tests/workbook/test_window_recalc.py`` holds the rule over the scenario
zoo and types into LibreOffice to show it).

Excel needs none of this (it recalculates the whole file on opening, ``fullCalcOnLoad``); the
cost is that these few formulas, over at most a column of trials each, recompute after every
edit.
"""

from __future__ import annotations

__all__ = ["VOLATILE", "VOLATILE_FUNCTIONS", "volatile"]

#: the functions that make a formula recalculate after every change (those the generator uses)
VOLATILE_FUNCTIONS = frozenset({"NOW"})
#: the volatile reference to a range: a test always true, of a volatile function, around it
VOLATILE = "IF(NOW()>0,{ref})"


def volatile(ref: str) -> str:
    """``ref`` (a range, or a name of one) as a volatile reference to the same cells."""
    return VOLATILE.format(ref=ref)
