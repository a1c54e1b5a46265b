"""The element audit's allow-lists, as data: for each part the audit reads (:data:`PARTS`),
the elements of each namespace it may hold, each element's attributes (:data:`ATTRIBUTES`), and
the attributes whose values are allowed by list (:data:`VALUES`). Each list is tested against the
generator's files and the programs' saves; :mod:`.element_audit` applies them.
"""

from __future__ import annotations

import re

__all__ = [
    "ANY_ELEMENT",
    "ATTRIBUTES",
    "ATTRIBUTES_ELSE",
    "CHART_PART",
    "DRAWING",
    "EXTENSION",
    "LOOSE",
    "MAIN",
    "OWN_ATTRIBUTES",
    "PARTS",
    "PREFIXES",
    "RICH",
    "STYLES",
    "VALUES",
    "WATCHED",
    "WORKBOOK",
    "WORKSHEET",
]

MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
XDR = "http://schemas.openxmlformats.org/drawingml/2006/spreadsheetDrawing"
DRAWINGML = "http://schemas.openxmlformats.org/drawingml/2006/main"
CHART = "http://schemas.openxmlformats.org/drawingml/2006/chart"
#: Excel 2013's chart extensions (in a chart's extension list)
C15 = "http://schemas.microsoft.com/office/drawing/2012/chart"
#: Excel 2013's chart styles and colours (parts of their own beside a chart)
CS = "http://schemas.microsoft.com/office/drawing/2012/chartStyle"
#: a chart's own drawing (its "user shapes": text boxes and pictures drawn over the chart)
CHART_DRAWING = "http://schemas.openxmlformats.org/drawingml/2006/chartDrawing"
_PROPERTIES = "http://schemas.openxmlformats.org/officeDocument/2006/"
EXTENDED, VT = f"{_PROPERTIES}extended-properties", f"{_PROPERTIES}docPropsVTypes"
CUSTOM = f"{_PROPERTIES}custom-properties"
CORE = "http://schemas.openxmlformats.org/package/2006/metadata/core-properties"
DC, DCTERMS = "http://purl.org/dc/elements/1.1/", "http://purl.org/dc/terms/"
CONTENT_TYPES = "http://schemas.openxmlformats.org/package/2006/content-types"
RELATIONSHIPS = "http://schemas.openxmlformats.org/package/2006/relationships"

_CELLS = {"c", "f", "v", "is", "r", "rPr", "t", "rFont", "b", "i", "u", "strike", "sz",
          "color", "family", "charset", "scheme", "vertAlign", "outline", "shadow",
          "condense", "extend", "rPh", "phoneticPr"}  # fmt: skip
#: a worksheet's elements: the generator's, and what Excel, LibreOffice and Gnumeric write for
#: a workbook like it (views, print settings, a legacy drawing's reference, whose part is a
#: finding of its own, dismissed error markers)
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
#: the styles part's elements: number formats, fonts, fills, borders, cell and differential
#: formats, named styles, table styles and the colour palette (what of them can hide a number
#: is audited by its effect on the cells: :mod:`.presentation_audit`)
STYLES = frozenset({
    "styleSheet", "numFmts", "numFmt", "fonts", "font", "b", "i", "u", "strike", "condense",
    "extend", "outline", "shadow", "vertAlign", "sz", "color", "name", "family", "charset",
    "scheme", "fills", "fill", "patternFill", "fgColor", "bgColor", "gradientFill", "stop",
    "borders", "border", "left", "right", "top", "bottom", "diagonal", "vertical",
    "horizontal", "start", "end", "cellStyleXfs", "cellXfs", "xf", "alignment", "protection",
    "cellStyles", "cellStyle", "dxfs", "dxf", "tableStyles", "tableStyle",
    "tableStyleElement", "colors", "indexedColors", "rgbColor", "mruColors", "extLst", "ext",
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

R = "http://schemas.openxmlformats.org/officeDocument/2006/relationships"
MC = "http://schemas.openxmlformats.org/markup-compatibility/2006"
X14AC = "http://schemas.microsoft.com/office/spreadsheetml/2009/9/ac"
XML = "http://www.w3.org/XML/1998/namespace"
XR = "http://schemas.microsoft.com/office/spreadsheetml/2014/revision"
X15AC = "http://schemas.microsoft.com/office/spreadsheetml/2010/11/ac"
C14 = "http://schemas.microsoft.com/office/drawing/2007/8/2/chart"
#: the prefixes a finding shows an attribute's namespace by
PREFIXES = {R: "r", MC: "mc", X14AC: "x14ac", XML: "xml", XR: "xr", X15AC: "x15ac", C14: "c14"}
#: the elements of the programs' own namespaces an audited part may hold outside an
#: extension list: markup compatibility's choice (whose content is audited as any element),
#: Excel's pointer to its revisions, the folder it last saved in, and a chart's Excel 2010
#: style (in a choice beside the 2006 style); anything else of a namespace not on the part's
#: lists is ``unknown-content``, where a program would read it and openpyxl drops it
LOOSE = {
    MC: frozenset({"AlternateContent", "Choice", "Fallback"}),
    XR: frozenset({"revisionPtr"}),
    X15AC: frozenset({"absPath"}),
    C14: frozenset({"style"}),
}
#: the attributes any element may carry: Excel's revision ids and markup compatibility's
#: ignorable namespaces (what they name is audited as elements of those namespaces)
ANY_ELEMENT = frozenset({
    "{http://schemas.microsoft.com/office/spreadsheetml/2014/revision}uid",
    "{http://schemas.microsoft.com/office/spreadsheetml/2015/revision2}uid",
    "{http://schemas.microsoft.com/office/spreadsheetml/2016/revision3}uid",
    f"{{{MC}}}Ignorable",
})  # fmt: skip
_COLOUR = frozenset({"auto", "indexed", "rgb", "theme", "tint"})
_VAL = frozenset({"val"})
_RID = frozenset({f"{{{R}}}id"})
_COUNT = frozenset({"count"})
_XSI_TYPE = frozenset({"{http://www.w3.org/2001/XMLSchema-instance}type"})
_DESCENT = f"{{{X14AC}}}dyDescent"
#: a text run's properties in a chart (no hyperlink: that is an element, off the list)
_TEXT_RUN = frozenset({
    "lang", "altLang", "sz", "b", "i", "u", "strike", "kern", "cap", "spc", "baseline",
    "dirty", "noProof", "normalizeH", "smtClean", "err",
})  # fmt: skip
#: a text body's properties in a chart (its rotation, margins, wrapping and anchor)
_TEXT_BODY = frozenset({
    "rot", "spcFirstLastPara", "vertOverflow", "horzOverflow", "vert", "wrap", "lIns", "tIns",
    "rIns", "bIns", "numCol", "spcCol", "rtlCol", "fromWordArt", "anchor", "anchorCtr",
    "forceAA", "upright", "compatLnSpc",
})  # fmt: skip
#: a chart style's entries: the format Excel gives each kind of chart element
_STYLE_ENTRIES = (
    "axisTitle", "categoryAxis", "chartArea", "dataLabel", "dataLabelCallout", "dataPoint",
    "dataPoint3D", "dataPointLine", "dataPointMarker", "dataPointWireframe", "dataTable",
    "downBar", "dropLine", "errorBar", "floor", "gridlineMajor", "gridlineMinor", "hiLoLine",
    "leaderLine", "legend", "plotArea", "plotArea3D", "seriesAxis", "seriesLine", "title",
    "trendline", "trendlineLabel", "upBar", "valueAxis", "wall",
)  # fmt: skip
#: each element's attributes, of the elements on the lists above: the schema's for it, less
#: those that change what the workbook computes or runs and that no honest save writes for a
#: workbook like this one (a cell's metadata, which makes a formula a dynamic array or a value
#: a picture; Lotus 1-2-3's rules of evaluation and entry; a name's macro shortcut key); what
#: is left changes only what shows, and what of that can hide a number is allowed by value
#: (:data:`VALUES`) or audited by its effect on the cells (:mod:`.presentation_audit`)
ATTRIBUTES: dict[str, dict[str, frozenset[str]]] = {
    MAIN: {
        # a worksheet
        "c": frozenset({"r", "s", "t", "ph"}),
        "f": frozenset({"t", "ref", "si", "ca", "aca"}),
        "t": frozenset({f"{{{XML}}}space"}),
        "rPh": frozenset({"sb", "eb"}),
        "phoneticPr": frozenset({"fontId", "type", "alignment"}),
        **{tag: _VAL for tag in ("rFont", "b", "i", "u", "strike", "sz", "family", "charset",
                                  "scheme", "vertAlign", "outline", "shadow", "condense",
                                  "extend")},
        "color": _COLOUR,
        "tabColor": _COLOUR,
        "sheetPr": frozenset({"codeName", "filterMode", "published", "syncHorizontal",
                              "syncVertical", "syncRef"}),
        "outlinePr": frozenset({"applyStyles", "summaryBelow", "summaryRight",
                                "showOutlineSymbols"}),
        "pageSetUpPr": frozenset({"autoPageBreaks", "fitToPage"}),
        "dimension": frozenset({"ref"}),
        "sheetView": frozenset({
            "windowProtection", "showFormulas", "showGridLines", "showRowColHeaders",
            "showZeros", "rightToLeft", "tabSelected", "showRuler", "showOutlineSymbols",
            "defaultGridColor", "showWhiteSpace", "view", "topLeftCell", "colorId", "zoomScale",
            "zoomScaleNormal", "zoomScaleSheetLayoutView", "zoomScalePageLayoutView",
            "workbookViewId",
        }),
        "pane": frozenset({"xSplit", "ySplit", "topLeftCell", "activePane", "state"}),
        "selection": frozenset({"pane", "activeCell", "activeCellId", "sqref"}),
        "sheetFormatPr": frozenset({
            "baseColWidth", "defaultColWidth", "defaultRowHeight", "customHeight", "zeroHeight",
            "thickTop", "thickBottom", "outlineLevelRow", "outlineLevelCol", _DESCENT,
        }),
        "col": frozenset({"min", "max", "width", "style", "hidden", "bestFit", "customWidth",
                          "phonetic", "outlineLevel", "collapsed"}),
        "row": frozenset({"r", "spans", "s", "customFormat", "ht", "hidden", "customHeight",
                          "outlineLevel", "collapsed", "thickTop", "thickBot", "ph", _DESCENT}),
        "sheetCalcPr": frozenset({"fullCalcOnLoad"}),
        "sheetProtection": frozenset({
            "password", "algorithmName", "hashValue", "saltValue", "spinCount", "sheet",
            "objects", "scenarios", "formatCells", "formatColumns", "formatRows",
            "insertColumns", "insertRows", "insertHyperlinks", "deleteColumns", "deleteRows",
            "selectLockedCells", "sort", "autoFilter", "pivotTables", "selectUnlockedCells",
        }),
        "mergeCells": _COUNT,
        "mergeCell": frozenset({"ref"}),
        "conditionalFormatting": frozenset({"sqref", "pivot"}),
        "cfRule": frozenset({"type", "dxfId", "priority", "stopIfTrue", "aboveAverage",
                             "percent", "bottom", "operator", "text", "timePeriod", "rank",
                             "stdDev", "equalAverage"}),
        "cfvo": frozenset({"type", "val", "gte"}),
        "dataBar": frozenset({"minLength", "maxLength", "showValue"}),
        "iconSet": frozenset({"iconSet", "showValue", "percent", "reverse"}),
        "dataValidations": frozenset({"count", "disablePrompts", "xWindow", "yWindow"}),
        "dataValidation": frozenset({
            "type", "errorStyle", "imeMode", "operator", "allowBlank", "showDropDown",
            "showInputMessage", "showErrorMessage", "errorTitle", "error", "promptTitle",
            "prompt", "sqref",
        }),
        "printOptions": frozenset({"horizontalCentered", "verticalCentered", "headings",
                                   "gridLines", "gridLinesSet"}),
        "pageMargins": frozenset({"left", "right", "top", "bottom", "header", "footer"}),
        "pageSetup": frozenset({
            "paperSize", "paperHeight", "paperWidth", "scale", "firstPageNumber", "fitToWidth",
            "fitToHeight", "pageOrder", "orientation", "usePrinterDefaults", "blackAndWhite",
            "draft", "cellComments", "useFirstPageNumber", "errors", "horizontalDpi",
            "verticalDpi", "copies", f"{{{R}}}id",
        }),
        "headerFooter": frozenset({"differentOddEven", "differentFirst", "scaleWithDoc",
                                   "alignWithMargins"}),
        "rowBreaks": frozenset({"count", "manualBreakCount"}),
        "colBreaks": frozenset({"count", "manualBreakCount"}),
        "brk": frozenset({"id", "min", "max", "man", "pt"}),
        "ignoredError": frozenset({
            "sqref", "evalError", "twoDigitTextYear", "numberStoredAsText", "formula",
            "formulaRange", "unlockedFormula", "emptyCellReference", "listDataValidation",
            "calculatedColumn",
        }),
        "drawing": _RID,
        "legacyDrawing": _RID,
        "ext": frozenset({"uri"}),
        # the workbook part
        "fileVersion": frozenset({"appName", "lastEdited", "lowestEdited", "rupBuild",
                                  "codeName"}),
        "fileSharing": frozenset({"readOnlyRecommended", "userName", "reservationPassword",
                                  "algorithmName", "hashValue", "saltValue", "spinCount"}),
        "workbookPr": frozenset({
            "date1904", "showObjects", "showBorderUnselectedTables", "filterPrivacy",
            "promptedSolutions", "showInkAnnotation", "backupFile", "saveExternalLinkValues",
            "updateLinks", "codeName", "hidePivotFieldList", "showPivotChartFilter",
            "allowRefreshQuery", "publishItems", "checkCompatibility", "autoCompressPictures",
            "refreshAllConnections", "defaultThemeVersion",
        }),
        "workbookProtection": frozenset({
            "workbookPassword", "workbookPasswordCharacterSet", "revisionsPassword",
            "revisionsPasswordCharacterSet", "lockStructure", "lockWindows", "lockRevision",
            "revisionsAlgorithmName", "revisionsHashValue", "revisionsSaltValue",
            "revisionsSpinCount", "workbookAlgorithmName", "workbookHashValue",
            "workbookSaltValue", "workbookSpinCount",
        }),
        "workbookView": frozenset({
            "visibility", "minimized", "showHorizontalScroll", "showVerticalScroll",
            "showSheetTabs", "xWindow", "yWindow", "windowWidth", "windowHeight", "tabRatio",
            "firstSheet", "activeTab", "autoFilterDateGrouping",
        }),
        "sheet": frozenset({"name", "sheetId", "state", f"{{{R}}}id"}),
        "definedName": frozenset({
            "name", "comment", "customMenu", "description", "help", "statusBar",
            "localSheetId", "hidden", "function", "vbProcedure", "xlm", "publishToServer",
            "workbookParameter",
        }),
        "calcPr": frozenset({
            "calcId", "calcMode", "fullCalcOnLoad", "refMode", "iterate", "iterateCount",
            "iterateDelta", "fullPrecision", "calcCompleted", "calcOnSave", "concurrentCalc",
            "concurrentManualCount", "forceFullCalc",
        }),
        "fileRecoveryPr": frozenset({"autoRecover", "crashSave", "dataExtractLoad",
                                     "repairLoad"}),
        "webPublishing": frozenset({"css", "thicket", "longFileNames", "vml", "allowPng",
                                    "targetScreenSize", "dpi", "codePage", "characterSet"}),
        # the styles part (its fonts' b, i, sz... and color are a cell's rich text's)
        "numFmts": _COUNT,
        "numFmt": frozenset({"numFmtId", "formatCode"}),
        "fonts": frozenset({"count", f"{{{X14AC}}}knownFonts"}),
        "name": _VAL,
        "fills": _COUNT,
        "patternFill": frozenset({"patternType"}),
        "fgColor": _COLOUR,
        "bgColor": _COLOUR,
        "gradientFill": frozenset({"type", "degree", "left", "right", "top", "bottom"}),
        "stop": frozenset({"position"}),
        "borders": _COUNT,
        "border": frozenset({"diagonalUp", "diagonalDown", "outline"}),
        **{side: frozenset({"style"}) for side in ("left", "right", "top", "bottom", "diagonal",
                                                   "vertical", "horizontal", "start", "end")},
        "cellStyleXfs": _COUNT,
        "cellXfs": _COUNT,
        "xf": frozenset({
            "numFmtId", "fontId", "fillId", "borderId", "xfId", "quotePrefix", "pivotButton",
            "applyNumberFormat", "applyFont", "applyFill", "applyBorder", "applyAlignment",
            "applyProtection",
        }),
        "alignment": frozenset({
            "horizontal", "vertical", "textRotation", "wrapText", "indent", "relativeIndent",
            "justifyLastLine", "shrinkToFit", "readingOrder",
        }),
        "protection": frozenset({"locked", "hidden"}),
        "cellStyles": _COUNT,
        "cellStyle": frozenset({"name", "xfId", "builtinId", "iLevel", "hidden",
                                "customBuiltin"}),
        "dxfs": _COUNT,
        "tableStyles": frozenset({"count", "defaultTableStyle", "defaultPivotStyle"}),
        "tableStyle": frozenset({"name", "pivot", "table", "count"}),
        "tableStyleElement": frozenset({"type", "size", "dxfId"}),
        "rgbColor": frozenset({"rgb"}),
        "sst": frozenset({"count", "uniqueCount"}),
    },
    XDR: {
        "twoCellAnchor": frozenset({"editAs"}),
        "pos": frozenset({"x", "y"}),
        "ext": frozenset({"cx", "cy"}),
        "graphicFrame": frozenset({"macro", "fPublished"}),
        "cNvPr": frozenset({"id", "name", "descr", "hidden", "title"}),
        "xfrm": frozenset({"rot", "flipH", "flipV"}),
        "clientData": frozenset({"fLocksWithSheet", "fPrintsWithSheet"}),
    },
    DRAWINGML: {
        # a chart's texts and shapes
        "rPr": _TEXT_RUN,
        "defRPr": _TEXT_RUN,
        "endParaRPr": _TEXT_RUN,
        "pPr": frozenset({"algn", "lvl", "marL", "marR", "indent", "rtl", "defTabSz",
                          "eaLnBrk", "latinLnBrk", "hangingPunct", "fontAlgn"}),
        "bodyPr": _TEXT_BODY,
        **{colour: _VAL for colour in ("srgbClr", "schemeClr", "prstClr", "lumMod", "lumOff",
                                       "alpha", "tint", "shade", "satMod", "prstDash")},
        "sysClr": frozenset({"val", "lastClr"}),
        "ln": frozenset({"w", "cap", "cmpd", "algn"}),
        "gradFill": frozenset({"flip", "rotWithShape"}),
        "gs": frozenset({"pos"}),
        "lin": frozenset({"ang", "scaled"}),
        "path": frozenset({"path"}),
        "ds": frozenset({"d", "sp"}),
        "miter": frozenset({"lim"}),
        "headEnd": frozenset({"type", "w", "len"}),
        "tailEnd": frozenset({"type", "w", "len"}),
        **{face: frozenset({"typeface", "panose", "pitchFamily", "charset"})
           for face in ("latin", "ea", "cs")},
        "outerShdw": frozenset({"blurRad", "dist", "dir", "sx", "sy", "kx", "ky", "algn",
                                "rotWithShape"}),
        "camera": frozenset({"prst", "fov", "zoom"}),
        "lightRig": frozenset({"rig", "dir"}),
        "sp3d": frozenset({"z", "extrusionH", "contourW", "prstMaterial"}),
        "normAutofit": frozenset({"fontScale", "lnSpcReduction"}),
        # a theme's
        **{named: frozenset({"name"}) for named in ("theme", "clrScheme", "fontScheme",
                                                    "fmtScheme", "custClr")},
        "font": frozenset({"script", "typeface"}),
        "rot": frozenset({"lat", "lon", "rev"}),
        "bevelT": frozenset({"w", "h", "prst"}),
        "bevel": frozenset(),
        "fillToRect": frozenset({"l", "t", "r", "b"}),
        **{ref: frozenset({"idx"}) for ref in ("lnRef", "fillRef", "effectRef", "fontRef")},
        "clrMap": frozenset({"bg1", "tx1", "bg2", "tx2", "accent1", "accent2", "accent3",
                             "accent4", "accent5", "accent6", "hlink", "folHlink"}),
        "pattFill": frozenset({"prst"}),
        "graphicData": frozenset({"uri"}),
        "off": frozenset({"x", "y"}),
        "ext": frozenset({"cx", "cy", "uri"}),  # a drawing's size, or an extension's
        "graphicFrameLocks": frozenset({"noGrp", "noDrilldown", "noSelect", "noChangeAspect",
                                        "noMove", "noResize"}),
        "scrgbClr": frozenset({"r", "g", "b"}),
        "hslClr": frozenset({"hue", "sat", "lum"}),
    },
    CS: {
        "chartStyle": frozenset({"id"}),
        "colorStyle": frozenset({"id", "meth"}),
        "styleClr": _VAL,
        "dataPointMarkerLayout": frozenset({"symbol", "size"}),
        **{ref: frozenset({"idx", "mods"}) for ref in ("lnRef", "fillRef", "effectRef",
                                                       "fontRef")},
        **{entry: frozenset({"mods"}) for entry in _STYLE_ENTRIES},
        "spPr": frozenset({"bwMode"}),
        "bodyPr": _TEXT_BODY,
        "defRPr": _TEXT_RUN | {"kumimoji", "bmk", "smtId"},
    },
    VT: {"vector": frozenset({"baseType", "size"}), "array": frozenset({"lBounds", "uBounds",
                                                                         "baseType"})},
    DCTERMS: {"created": _XSI_TYPE, "modified": _XSI_TYPE},
    CUSTOM: {"property": frozenset({"fmtid", "pid", "name", "linkTarget"})},
    CONTENT_TYPES: {"Default": frozenset({"Extension", "ContentType"}),
                    "Override": frozenset({"PartName", "ContentType"})},
    RELATIONSHIPS: {"Relationship": frozenset({"Id", "Type", "Target", "TargetMode"})},
    CHART: {
        "chart": _RID,  # in a drawing (in a chart part it has none)
        "chartSpace": frozenset(), "numFmt": frozenset({"formatCode", "sourceLinked"}),
        "pt": frozenset({"idx", "formatCode"}), "pageMargins": frozenset({
            "l", "r", "t", "b", "header", "footer"}),
        "pageSetup": frozenset({"paperSize", "firstPageNumber", "orientation", "blackAndWhite",
                                "draft", "useFirstPageNumber", "horizontalDpi",
                                "verticalDpi", "copies"}),
        "headerFooter": frozenset({"alignWithMargins", "differentOddEven", "differentFirst"}),
        "ext": frozenset({"uri"}),
        # the others each hold one value (``val``) or none
    },
}  # fmt: skip
#: the attributes of a namespace's elements not in :data:`ATTRIBUTES`: a chart's elements
#: hold one value each
ATTRIBUTES_ELSE = {CHART: _VAL, C15: _VAL}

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
    # a chart is printed with its sheet; the workbook shows its charts; printed errors show
    ("clientData", "fPrintsWithSheet"): (_TRUE, "presentation"),
    ("workbookPr", "showObjects"): (frozenset({"all"}), "presentation"),
    ("pageSetup", "errors"): (frozenset({"displayed"}), "presentation"),
    # no filter hides rows (an AutoFilter is no element of the list either)
    ("sheetPr", "filterMode"): (_FALSE, "presentation"),
    # Gnumeric's style of a chart element fills it plainly (a hatch would hide the chart)
    ("gostyle", "pattern"): (frozenset({"solid"}), "presentation"),
    ("gostyle", "auto-pattern"): (_FALSE | _TRUE, "presentation"),
}
#: an extension's URI (``<ext uri>`` in any part), allowed by :func:`.extensions.allowed`
EXTENSION = ("ext", "uri")
#: the attributes whose values the untrusted read records for this audit
WATCHED = frozenset({*VALUES, EXTENSION})

#: a chart part's elements: the chart kinds, axes, series over cells and their caches,
#: titles, legends and the text and shape properties that format them, as the generator,
#: LibreOffice and Excel write them; no external data, pivot source or user shapes (each a
#: part or a link of its own), no hyperlink in a text
CHART_PART = {
    CHART: frozenset({
        "chartSpace", "date1904", "lang", "roundedCorners", "style", "clrMapOvr", "chart",
        "title", "tx", "rich", "strRef", "strCache", "numRef", "numCache", "f", "v", "pt",
        "ptCount", "formatCode", "layout", "manualLayout", "layoutTarget", "xMode", "yMode",
        "x", "y", "w", "h", "overlay", "autoTitleDeleted", "view3D", "rotX", "rotY",
        "rAngAx", "perspective", "floor", "sideWall", "backWall", "thickness", "plotArea",
        "barChart", "lineChart", "scatterChart", "areaChart", "barDir", "grouping",
        "varyColors", "scatterStyle", "ser", "idx", "order", "spPr", "txPr",
        "invertIfNegative", "marker", "symbol", "size", "dPt", "bubble3D", "explosion",
        "dLbls", "dLbl", "numFmt", "showLegendKey", "showVal", "showCatName", "showSerName",
        "showPercent", "showBubbleSize", "separator", "showLeaderLines", "leaderLines",
        "dLblPos", "delete", "trendline", "errBars", "errDir", "errBarType", "errValType",
        "noEndCap", "plus", "minus", "val", "cat", "xVal", "yVal", "smooth", "shape",
        "gapWidth", "overlap", "serLines", "hiLowLines", "upDownBars", "dropLines", "axId",
        "catAx", "valAx", "dateAx", "serAx", "scaling", "logBase", "orientation", "max", "min",
        "axPos", "majorGridlines", "minorGridlines", "majorTickMark",
        "minorTickMark", "tickLblPos", "crossAx", "crosses", "crossesAt", "crossBetween",
        "majorUnit", "minorUnit", "auto", "lblAlgn", "lblOffset", "tickLblSkip",
        "tickMarkSkip", "noMultiLvlLbl", "dispUnits", "builtInUnit", "legend", "legendPos",
        "legendEntry", "plotVisOnly", "dispBlanksAs", "showDLblsOverMax", "printSettings",
        "headerFooter", "oddHeader", "oddFooter", "pageMargins", "pageSetup", "extLst", "ext",
    }),
    DRAWINGML: frozenset({
        "p", "pPr", "r", "rPr", "t", "endParaRPr", "defRPr", "bodyPr", "lstStyle", "solidFill",
        "srgbClr", "schemeClr", "sysClr", "prstClr", "noFill", "gradFill", "gsLst", "gs",
        "lin", "path", "pattFill", "fgClr", "bgClr", "ln", "prstDash", "custDash", "ds",
        "round", "miter", "bevel", "headEnd", "tailEnd", "latin", "ea", "cs", "lumMod",
        "lumOff", "alpha", "tint", "shade", "satMod", "effectLst", "outerShdw", "scene3d",
        "camera", "lightRig", "sp3d", "extLst", "ext", "spAutoFit", "normAutofit",
    }),
    # data labels' leader lines and layout; no labels from cells (``datalabelsRange``), no
    # series hidden by a filter (those are in an extension refused by its URI)
    C15: frozenset({"showLeaderLines", "leaderLines", "layout", "dlblFieldTable",
                    "showDataLabelsRange"}),
}  # fmt: skip

#: the shared strings' elements: texts, and runs of rich text (whose own format is a finding
#: of its own: :func:`audit_elements`)
SHARED_STRINGS = frozenset({"sst", "si", *_CELLS, "extLst", "ext"})
#: a theme's elements: its colours and fonts (which resolve what a cell shows:
#: :class:`~photocost.verify.presentation_audit.Palette`) and its shapes' fills, lines and
#: effects, as openpyxl and Excel write them
THEME = frozenset({
    "theme", "themeElements", "clrScheme", "dk1", "lt1", "dk2", "lt2", "accent1", "accent2",
    "accent3", "accent4", "accent5", "accent6", "hlink", "folHlink", "sysClr", "srgbClr",
    "schemeClr", "fontScheme", "majorFont", "minorFont", "latin", "ea", "cs", "font",
    "fmtScheme", "fillStyleLst", "bgFillStyleLst", "lnStyleLst", "effectStyleLst",
    "effectStyle", "solidFill", "noFill", "gradFill", "gsLst", "gs", "lin", "path",
    "fillToRect", "pattFill", "fgClr", "bgClr", "ln", "prstDash", "round", "miter", "bevel",
    "headEnd", "tailEnd", "effectLst", "outerShdw", "scene3d", "camera", "rot", "lightRig",
    "sp3d", "bevelT", "tint", "shade", "satMod", "lumMod", "lumOff", "alpha",
    "objectDefaults", "spDef", "lnDef", "txDef", "spPr", "bodyPr", "lstStyle", "style",
    "lnRef", "fillRef", "effectRef", "fontRef", "extraClrSchemeLst", "extraClrScheme",
    "clrMap", "custClrLst", "custClr", "extLst", "ext",
})  # fmt: skip
#: a document property's typed values
_VALUES_TYPED = frozenset({
    "variant", "vector", "array", "lpstr", "lpwstr", "bstr", "i1", "i2", "i4", "i8", "int",
    "ui1", "ui2", "ui4", "ui8", "uint", "r4", "r8", "decimal", "bool", "date", "filetime",
    "error", "cy",
})  # fmt: skip
#: the document's properties: the program and its statistics, the title, author and dates,
#: and custom properties (metadata: nothing of them is computed or shown in a sheet)
DOCUMENT_PROPERTIES = {
    EXTENDED: frozenset({
        "Properties", "Template", "Manager", "Company", "Pages", "Words", "Characters",
        "Lines", "Paragraphs", "TotalTime", "ScaleCrop", "HeadingPairs", "TitlesOfParts",
        "LinksUpToDate", "CharactersWithSpaces", "SharedDoc", "HyperlinksChanged",
        "Application", "AppVersion", "DocSecurity",
    }),
    VT: _VALUES_TYPED,
    CORE: frozenset({"coreProperties", "category", "contentStatus", "keywords",
                     "lastModifiedBy", "lastPrinted", "revision", "version"}),
    DC: frozenset({"creator", "description", "identifier", "language", "subject", "title"}),
    DCTERMS: frozenset({"created", "modified"}),
    CUSTOM: frozenset({"Properties", "property"}),
}  # fmt: skip

#: Excel's order of calculation: a cell (by its address and sheet), and whether it starts a
#: new level or an array, or is always recalculated; nothing of it changes a result (Excel
#: rebuilds a chain that disagrees with the formulas)
CALC_CHAIN = frozenset({"calcChain", "c", "extLst", "ext"})
_CALC_CHAIN_ATTRIBUTES = {MAIN: {"c": frozenset({"r", "i", "s", "l", "t", "a"}),
                                 "ext": frozenset({"uri"})}}  # fmt: skip

#: Excel's chart styles and colours (``xl/charts/styleN.xml``, ``colorsN.xml``): the formats and
#: colours Excel gives a chart element a user adds (how a chart is drawn is its own part's);
#: the schema's elements, and the DrawingML of a chart's shapes and texts with two more ways to
#: write a colour; no picture fill, no hyperlink
CHART_STYLE = {
    CS: frozenset({
        "chartStyle", "colorStyle", "variation", "styleClr", *_STYLE_ENTRIES,
        "dataPointMarkerLayout", "lnRef", "lineWidthScale", "fillRef", "effectRef", "fontRef",
        "spPr", "defRPr", "bodyPr", "extLst",
    }),
    DRAWINGML: CHART_PART[DRAWINGML] | {"scrgbClr", "hslClr", "noAutofit"},
}  # fmt: skip

#: the parts audited by element: pattern → namespace → the elements allowed
PARTS = (
    (re.compile(r"xl/worksheets/sheet\d+\.xml"), {MAIN: WORKSHEET}),
    (re.compile(r"xl/workbook\.xml"), {MAIN: WORKBOOK}),
    (re.compile(r"xl/styles\.xml"), {MAIN: STYLES}),
    (re.compile(r"xl/drawings/drawing\d+\.xml"), DRAWING),
    (re.compile(r"xl/charts/chart\d+\.xml"), CHART_PART),
    (re.compile(r"xl/sharedStrings\.xml"), {MAIN: SHARED_STRINGS}),
    (re.compile(r"xl/calcChain\.xml"), {MAIN: CALC_CHAIN}),
    (re.compile(r"xl/charts/(style|colors)\d+\.xml"), CHART_STYLE),
    (re.compile(r"xl/theme/theme\d+\.xml"), {DRAWINGML: THEME}),
    (re.compile(r"docProps/(app|core|custom)\.xml"), DOCUMENT_PROPERTIES),
    (
        re.compile(r"\[Content_Types\]\.xml"),
        {CONTENT_TYPES: frozenset({"Types", "Default", "Override"})},
    ),
    (
        re.compile(r"(.*/)?_rels/.*\.rels"),
        {RELATIONSHIPS: frozenset({"Relationships", "Relationship"})},
    ),
)


#: the parts whose texts may hold runs of rich text, each of its own format: a run the colour
#: of the background or in a typeface of symbols hides part of a text (a digit of a number
#: written as text) where the cell's own format shows it
RICH = re.compile(r"xl/sharedStrings\.xml|xl/worksheets/sheet\d+\.xml")


#: the parts whose elements' attributes are their own, not :data:`ATTRIBUTES` (a calculation
#: chain's ``c`` is no worksheet's cell)
OWN_ATTRIBUTES = {"xl/calcChain.xml": _CALC_CHAIN_ATTRIBUTES}
