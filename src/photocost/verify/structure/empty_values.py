"""A formula cell saved with an empty value where the generator's formula gives a number or a
text: a preview shows the cell blank. Read from the census (which reads an empty value as none,
as openpyxl does, so the numbers' check never sees it) against the generator's saved values."""

from __future__ import annotations

import zipfile
from typing import Any

from ...boundary.untrusted import Census
from ...workbook import layout as L
from ..findings import Finding
from ..package.cell_syntax import cell_namer

__all__ = ["empty_saved"]


def empty_saved(census: Census, package: zipfile.ZipFile, generator: Any) -> list[Finding]:
    """A formula cell saved with an empty value (``<v></v>``, of any type) where the formula
    gives a number or a text, in a file a program calculated (its other formulas saved): a
    preview shows the cell blank (a task's price blanked). The census reads an empty value
    as none, as openpyxl does, so the numbers' check never sees it. Not one: a file with no
    value saved at all (openpyxl's), the arrays the generator itself saves without values
    (the Trials sheet's) and the Add-in sheet's results (blank without the add-in)."""
    from ...workbook.cached_values import saved_whole

    if not any(text for cells in census.formula_values.values() for _, text in cells.values()):
        return []  # nothing saved anywhere: never calculated
    arrays = getattr(generator, "cached_arrays", {})
    unsaved = {(t, a) for t, found in arrays.items() if not saved_whole(found) for a in found}
    at = cell_namer(package)
    findings = []
    for part, cells in census.formula_values.items():
        for (row, column), (_, text) in cells.items():
            if text is None or text.strip():
                continue
            sheet, cell, what = at(part, row, column, "saved in the file")
            want = getattr(generator, "cached", {}).get(sheet, {}).get(cell)
            if sheet == L.ADDIN or (sheet, cell) in unsaved or want is None or want == "":
                continue
            findings.append(Finding("stale-values", sheet, cell, what, want, "an empty value"))
    return findings
