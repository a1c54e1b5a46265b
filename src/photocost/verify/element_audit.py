"""The elements of a workbook's sheets and workbook part, by allow-list.

openpyxl reads what it models and drops the rest without a word, so a part can carry what the
audit of cells never sees: a scenario that swaps the inputs, a protected range that opens the
formulas to editing, an AutoFilter or a custom view that hides rows, a hyperlink, an ActiveX
control, an XLM macro sheet's function group. Every element of the SpreadsheetML namespace in
a worksheet or the workbook part must therefore be one the generator writes or one an honest
save by Excel, LibreOffice or Gnumeric writes for such a workbook (:data:`WORKSHEET`,
:data:`WORKBOOK`, each list tested against the generator's files and the programs' saves);
anything else is ``unknown-content``, naming the part and the element. A few attributes change
what a formula or a name is: their values are allowed by list (:data:`VALUES`; a data table's
formula, an XLM macro name).

Elements of other namespaces are the programs' extensions (Excel's ``x14ac``, ``xr``, ``mc``):
what of them can change what shows or what a cell accepts, a conditional format or a data
validation in an extension list, is audited apart (:mod:`.package_audit`).
"""

from __future__ import annotations

import re

from .findings import Finding

__all__ = ["VALUES", "WATCHED", "WORKBOOK", "WORKSHEET", "audit_elements"]

MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"

_CELLS = {"c", "f", "v", "is", "r", "rPr", "t", "rFont", "b", "i", "u", "strike", "sz",
          "color", "family", "charset", "scheme", "vertAlign", "outline", "shadow",
          "condense", "extend", "rPh", "phoneticPr"}  # fmt: skip
#: a worksheet's elements: the generator's, and what Excel, LibreOffice and Gnumeric write for
#: a workbook like it (views, print settings, comments' drawing, dismissed error markers)
WORKSHEET = frozenset({
    "worksheet", "sheetPr", "tabColor", "outlinePr", "pageSetUpPr", "dimension", "sheetViews",
    "sheetView", "pane", "selection", "sheetFormatPr", "cols", "col", "sheetData", "row",
    *_CELLS, "sheetCalcPr", "sheetProtection", "mergeCells", "mergeCell",
    "conditionalFormatting", "cfRule", "formula", "colorScale", "dataBar", "iconSet", "cfvo",
    "dataValidations", "dataValidation", "formula1", "formula2", "printOptions",
    "pageMargins", "pageSetup", "headerFooter", "oddHeader", "oddFooter", "evenHeader",
    "evenFooter", "firstHeader", "firstFooter", "rowBreaks", "colBreaks", "brk",
    "ignoredErrors", "ignoredError", "drawing", "legacyDrawing", "extLst", "ext",
})  # fmt: skip
#: the workbook part's elements, likewise
WORKBOOK = frozenset({
    "workbook", "fileVersion", "fileSharing", "workbookPr", "workbookProtection", "bookViews",
    "workbookView", "sheets", "sheet", "definedNames", "definedName", "calcPr",
    "fileRecoveryPr", "webPublishing", "extLst", "ext",
})  # fmt: skip
#: (element, attribute) → the values allowed: a formula is normal, an array or shared (not a
#: what-if data table's TABLE()); a defined name is no XLM or VBA function name
_FALSE = frozenset({"0", "false"})
VALUES: dict[tuple[str, str], frozenset[str]] = {
    ("f", "t"): frozenset({"normal", "array", "shared"}),
    ("definedName", "function"): _FALSE,
    ("definedName", "vbProcedure"): _FALSE,
    ("definedName", "xlm"): _FALSE,
}
#: the attributes whose values the untrusted read records for this audit
WATCHED = frozenset(VALUES)

_WORKSHEET_PART = re.compile(r"xl/worksheets/sheet\d+\.xml")


def _allowed(part: str) -> frozenset[str] | None:
    if _WORKSHEET_PART.fullmatch(part):
        return WORKSHEET
    if part == "xl/workbook.xml":
        return WORKBOOK
    return None


def audit_elements(
    elements: dict[str, set[str]], values: set[tuple[str, str, str, str]]
) -> list[Finding]:
    """Findings of the elements (part → qualified tags) and watched attribute values (part,
    element, attribute, value) the untrusted read recorded."""
    findings = []
    for part, tags in sorted(elements.items()):
        allowed = _allowed(part)
        if allowed is None:
            continue
        for tag in sorted(tags):
            namespace, _, local = tag.rpartition("}")
            if namespace.lstrip("{") == MAIN and local not in allowed:
                findings.append(
                    Finding("unknown-content", "", "", f"an element of {part}", "none", local)
                )
    for part, element, attribute, value in sorted(values):
        if value.strip().lower() not in VALUES[(element, attribute)]:
            what = f"{element}'s {attribute} in {part}"
            findings.append(Finding("unknown-content", "", "", what, "none", value))
    return findings
