"""What recomputes a workbook for ``photocost verify`` (free of any engine, for the CLI)."""

from __future__ import annotations

__all__ = ["ENGINES", "RECOMPUTE_LIMITS"]

#: ``auto`` (the default): an audit-clean file's numbers are the reference's at its inputs, a
#: file with findings is recomputed from its own formulas by LibreOffice when it is installed
ENGINES = ("auto", "formulas", "libreoffice", "both")

#: the most cells (the census's ``computed``: every array formula's range filled) each engine
#: recomputes; a larger file keeps its audit's findings without that recomputation. The
#: default workbook fills 121,377 (its 1,000 trials); LibreOffice takes about 3 s over it,
#: ``formulas`` about 25 s (the slow engine, on request)
RECOMPUTE_LIMITS = {"libreoffice": 140_000, "formulas": 140_000}
