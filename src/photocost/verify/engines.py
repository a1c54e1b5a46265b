"""What recomputes a workbook for ``photocost verify`` (free of any engine, for the CLI)."""

from __future__ import annotations

__all__ = ["EARLY_CELLS", "ENGINES", "RECOMPUTE_LIMITS"]

#: ``auto`` (the default): an audit-clean file's numbers are the reference's at its inputs, a
#: file with findings is recomputed from its own formulas by LibreOffice when it is installed
ENGINES = ("auto", "formulas", "libreoffice", "both")

#: the most cells (the census's ``computed``: every array formula's range filled) each engine
#: recomputes; a larger file keeps its audit's findings without that recomputation. The
#: default workbook fills 121,490 (its 1,000 trials), a calibrated job by airborne GPS about
#: 147,000; LibreOffice takes about 3 s over the default,
#: ``formulas`` about 25 s (the slow engine, on request)
RECOMPUTE_LIMITS = {"libreoffice": 160_000, "formulas": 160_000}

#: a file of more cells than this outside its Trials sheet has LibreOffice start recalculating
#: it while it is still audited, when nothing found so far forbids it: the generator writes
#: about 6,800 there at any number of trials (LibreOffice's save of it about 7,000), so such a
#: file has findings (cells the generator leaves empty hold something), and its audit takes
#: seconds
EARLY_CELLS = 20_000
