"""Whatever could make recomputing a file reach outside it, found before anything recomputes it.

LibreOffice recomputes a file with findings, and it may start while the file is still being
audited: so what decides whether it may open the file at all is read first, from the census
(every formula text of the package as the file streamed by, cells, defined names, conditional
formats, validations and chart series alike) and from the package's and the elements' audits.
A formula that reaches outside the workbook or builds references (:func:`.cell_audit.forbidden`)
is a finding wherever it is; a cell's is the cell audit's, with its cell, and any other's is
found here.
"""

from __future__ import annotations

from ..boundary.untrusted import Census, FormulaText
from .cell_audit import forbidden
from .findings import KINDS, Finding, stopping

__all__ = ["reach_findings", "recompute_hazard"]

#: what a formula text outside the cells belongs to, by its element's local tag
_HOLDER = {
    "definedName": "the defined name {name}",
    "formula": "a conditional format's formula in {part}",
    "formula1": "a data validation's formula in {part}",
    "formula2": "a data validation's formula in {part}",
    "f": "a formula in {part}, outside its cells (a chart's series, an extension's rule)",
}


def _reasons(census: Census) -> list[tuple[FormulaText, str]]:
    """Each formula text of the census that reaches outside, with what it does."""
    return [(found, why) for found in census.suspects if (why := forbidden(found.text))]


def reach_findings(census: Census) -> list[Finding]:
    """A ``formula-forbidden`` for each formula outside the sheets' cells that reaches outside
    the workbook (a cell's own is found by the cell audit, at its cell)."""
    return [
        Finding(
            "formula-forbidden",
            "",
            "",
            _HOLDER[found.tag].format(name=found.name, part=found.part),
            "none",
            why,
        )
        for found, why in _reasons(census)
        if found.cell is None
    ]


def recompute_hazard(census: Census, findings: list[Finding]) -> str | None:
    """Why no program may recompute the file, when something known so far says so: a finding
    that stops the numbers (a link, macros, content verify does not know, a moved layout), or
    any formula of the file, a cell's included, that reaches outside the workbook."""
    if (stop := stopping(findings)) is not None:
        return stop
    return KINDS["formula-forbidden"].stops if _reasons(census) else None
