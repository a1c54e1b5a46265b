"""The elements of a workbook's sheets and workbook part, by allow-list.

openpyxl reads what it models and drops the rest without a word, so a part can carry what the
audit of cells never sees: a scenario that swaps the inputs, a protected range that opens the
formulas to editing, an AutoFilter or a custom view that hides rows, a hyperlink, an ActiveX
control, an XLM macro sheet's function group. Every element of the SpreadsheetML namespace in
a worksheet or the workbook part must therefore be one the generator writes or one an honest
save by Excel, LibreOffice or Gnumeric writes for such a workbook (:data:`WORKSHEET`,
:data:`WORKBOOK`, each list tested against the generator's files and the programs' saves);
anything else is ``unknown-content``, naming the part and the element. A few attributes change
what a formula or a name is, or what a view shows: their values are allowed by list
(:data:`VALUES`; a data table's formula, an XLM macro name, a sheet showing its formulas or
hiding its zeros or rows, a hidden workbook window).

A drawing (:data:`DRAWING`) holds a chart in its frame and nothing else: no shape, text box,
picture or hyperlink, no macro on the frame. Elements of other namespaces are the programs'
extensions (Excel's ``x14ac``, ``xr``, ``mc``, ``a16``): what of them can change what shows or
what a cell accepts, a conditional format or a data validation in an extension list, is
audited apart (:mod:`.package_audit`).
"""

from __future__ import annotations

import re

from .findings import Finding

__all__ = ["DRAWING", "VALUES", "WATCHED", "WORKBOOK", "WORKSHEET", "audit_elements"]

MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
XDR = "http://schemas.openxmlformats.org/drawingml/2006/spreadsheetDrawing"
DRAWINGML = "http://schemas.openxmlformats.org/drawingml/2006/main"
CHART = "http://schemas.openxmlformats.org/drawingml/2006/chart"
#: a chart's own drawing (its "user shapes": text boxes and pictures drawn over the chart)
CHART_DRAWING = "http://schemas.openxmlformats.org/drawingml/2006/chartDrawing"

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
#: a drawing's elements: a chart in its frame, anchored to cells, and nothing else (no shape,
#: text box, picture, connector, group, ink; no hyperlink on the frame)
DRAWING = {
    XDR: frozenset({
        "wsDr", "twoCellAnchor", "oneCellAnchor", "absoluteAnchor", "from", "to", "pos", "ext",
        "col", "colOff", "row", "rowOff", "graphicFrame", "nvGraphicFramePr", "cNvPr",
        "cNvGraphicFramePr", "xfrm", "clientData",
    }),
    DRAWINGML: frozenset({"graphic", "graphicData", "off", "ext", "graphicFrameLocks", "extLst"}),
    CHART: frozenset({"chart"}),
    CHART_DRAWING: frozenset(),  # a drawing over a chart: none of ours has one
}  # fmt: skip

#: (element, attribute) → the values allowed, and the kind of a finding: a formula is normal,
#: an array or shared (not a what-if data table's TABLE()); a defined name is no XLM or VBA
#: function name; a view shows values, zeros and rows, and the workbook's window
_FALSE, _TRUE = frozenset({"0", "false"}), frozenset({"1", "true"})
VALUES: dict[tuple[str, str], tuple[frozenset[str], str]] = {
    ("f", "t"): (frozenset({"normal", "array", "shared"}), "unknown-content"),
    ("definedName", "function"): (_FALSE, "unknown-content"),
    ("definedName", "vbProcedure"): (_FALSE, "unknown-content"),
    ("definedName", "xlm"): (_FALSE, "unknown-content"),
    ("sheetView", "showFormulas"): (_FALSE, "presentation"),
    ("sheetView", "showZeros"): (_TRUE, "presentation"),
    ("sheetFormatPr", "zeroHeight"): (_FALSE, "presentation"),
    ("workbookView", "visibility"): (frozenset({"visible"}), "presentation"),
    ("workbookView", "minimized"): (_FALSE, "presentation"),
    # a chart's frame runs no macro when clicked, holds a chart and is not hidden
    ("graphicFrame", "macro"): (frozenset({""}), "macro-content"),
    ("graphicData", "uri"): (frozenset({CHART}), "unknown-content"),
    ("cNvPr", "hidden"): (_FALSE, "presentation"),
}
#: the attributes whose values the untrusted read records for this audit
WATCHED = frozenset(VALUES)

#: the parts audited by element: pattern → namespace → the elements allowed
_PARTS = (
    (re.compile(r"xl/worksheets/sheet\d+\.xml"), {MAIN: WORKSHEET}),
    (re.compile(r"xl/workbook\.xml"), {MAIN: WORKBOOK}),
    (re.compile(r"xl/drawings/drawing\d+\.xml"), DRAWING),
)


def _allowed(part: str) -> dict[str, frozenset[str]] | None:
    return next((lists for pattern, lists in _PARTS if pattern.fullmatch(part)), None)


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
            names = allowed.get(namespace.lstrip("{"))
            if names is not None and local not in names:
                findings.append(
                    Finding("unknown-content", "", "", f"an element of {part}", "none", local)
                )
    for part, element, attribute, value in sorted(values):
        allowed, kind = VALUES[(element, attribute)]
        if value.strip().lower() not in allowed:
            what = f"{element}'s {attribute} in {part}"
            findings.append(Finding(kind, "", "", what, "as built", value))
    return findings
