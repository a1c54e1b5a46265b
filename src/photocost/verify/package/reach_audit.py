"""Whatever could make recomputing a file reach outside it, found before anything recomputes it.

LibreOffice recomputes a file with findings, and it may start while the file is still being
audited: so what decides whether it may open the file at all is read first, from the census
(every formula text of the package as the file streamed by, cells, defined names, conditional
formats, validations and chart series alike) and from the package's and the elements' audits.
A formula that reaches outside the workbook or builds references (:func:`.forbidden.forbidden`)
is a finding wherever it is; a cell's is the cell audit's, with its cell, and any other's is
found here.
"""

from __future__ import annotations

import re

from ...boundary.untrusted import Census, FormulaText
from ..findings import KINDS, Finding, stopping
from .forbidden import FORBIDDEN_FUNCTIONS, forbidden

__all__ = ["ODF_REACH", "odf_reach", "reach_findings", "recompute_hazard"]

#: what in an OpenDocument file could make LibreOffice reach outside as it converts it (which
#: recalculates it, before any audit): an element that links a table or a DDE source, a link
#: with a scheme (another file, the web), a reference into another file ('file:///x.ods'#$A.B1),
#: a forbidden function or DDE called in any attribute (a formula, a validation's condition;
#: a style named Hyperlink is no call). Read without a parse, so it may refuse a file that only
#: writes such a call in a text
ODF_REACH = re.compile(
    r"^<(?:table-source|cell-range-source|dde-source|dde-links?)$"
    r"|^href=[A-Za-z][A-Za-z0-9+.-]*:"
    r"|'#"
    r"|(?<![A-Za-z0-9_])(?:"
    + "|".join(re.escape(name) for name in sorted({*FORBIDDEN_FUNCTIONS, "DDE"}))
    + r")\s*\(",
    re.IGNORECASE,
)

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


def odf_reach(census: Census) -> str | None:
    """What an OpenDocument file's census (read with :data:`ODF_REACH`) holds that could make
    LibreOffice reach outside as it converts it, in words, or None."""
    if not census.suspects:
        return None
    first = census.suspects[0]
    shown = first.text if len(first.text) <= 80 else first.text[:77] + "..."
    return f"{first.part} holds {shown!r}, which could make LibreOffice reach outside the workbook"
