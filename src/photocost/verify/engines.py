"""What recomputes a workbook for ``photocost verify`` (free of any engine, for the CLI)."""

from __future__ import annotations

__all__ = ["ENGINES"]

#: ``auto`` (the default): an audit-clean file's numbers are the reference's at its inputs, a
#: file with findings is recomputed from its own formulas by ``formulas``
ENGINES = ("auto", "formulas", "libreoffice", "both")
