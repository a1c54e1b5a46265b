"""The programs' extensions of a part (``<extLst><ext uri="…">``), by allow-list of their URIs.

An extension list is where Excel, LibreOffice and the others keep what the 2006 schema has no
element for, each extension named by a URI. openpyxl reads none of them, and what one holds is
in a namespace of its own, so an extension's elements are not on the part's lists
(:mod:`.element_audit`): the extension is allowed or refused by its URI. Allowed are those an
honest save of a workbook like ours writes, each of which changes nothing the workbook computes
or shows (:data:`HARMLESS`), and the two audited apart for what they do, a conditional format
and a data validation (:data:`AUDITED_APART`, :mod:`.package_audit`). Any other is
``unknown-content`` naming its URI, and, when it is one of the known others
(:data:`REFUSED`), what it is: a sparkline drawn in cells, a slicer or a timeline that filters
what shows, a protected range that opens cells to editing, a data model or a link's properties
that fetch data, an add-in's web extension, a form control. What an allowed extension holds
is on a list of its own, by element and attribute (:data:`CONTENT`), which the element audit
reads beside each part's lists.
"""

from __future__ import annotations

__all__ = ["AUDITED_APART", "CONTENT", "GNUMERIC", "HARMLESS", "REFUSED", "allowed", "named"]

GNUMERIC = "http://www.gnumeric.org/ext/spreadsheetml"
#: the extensions an honest save writes, by URI, and where each was seen; none of them
#: changes what is computed or shown
HARMLESS = {
    # Excel, in the workbook part (the xlwings quickstart, saved by Excel, has the first two)
    "{79F54976-1DA5-4618-B147-4CDE4B953A38}": "Excel 2010's workbook properties (x14:workbookPr)",
    "{7523E5D3-25F3-A5E0-1632-64F254C22452}": "Excel for Mac's architecture flags (mx:ArchID)",
    "{140A7094-0E35-4892-8432-C4D2E57EDEB5}": "Excel 2013's workbook properties (x15:workbookPr)",
    "{B58B0392-4F1F-4190-BB64-5DF3571DCE5F}": "the calculation features the values were "
    "computed with (xcalcf:calcFeatures)",
    # Excel, in the styles part (the quickstart has the first two)
    "{EB79DEF2-80B8-43e5-95BD-54CBDDF9020C}": "slicer styles (x14:slicerStyles)",
    "{9260A510-F301-46a8-8635-F512D64BE5F5}": "timeline styles (x15:timelineStyles)",
    "{46F421CA-312F-682f-3DD2-61675219B42D}": "Excel 2010's differential formats (x14:dxfs)",
    # Excel, in a sheet
    "{01252117-D84E-4E92-8308-4BE1C098FCBB}": "dismissed error markers (x14 ignoredErrors)",
    "{64002731-A6B0-56B0-2670-7721B7C09600}": "Excel for Mac's page layout view (mx:PLV)",
    # LibreOffice, in the workbook part (its committed save has it)
    "{7626C862-2A13-11E5-B345-FEFF819CDC9F}": "LibreOffice's reference syntax for text "
    "(loext:extCalcPr)",
    # a chart's data labels' leader lines (LibreOffice's save writes one on every chart)
    "{CE6537A1-D6FC-4f65-9D91-7224C49458BB}": "data labels' leader lines (c15)",
    # Excel, in a chart or a drawing: ids and display options
    "{C3380CC4-5D6E-409C-BE32-E72D297353CC}": "a series' id (c16:uniqueId)",
    "{56B9EC1D-385E-4148-901F-78D8002777C0}": "how a chart shows #N/A (c16r3)",
    "{6F2FDCE9-48DA-4B69-8628-5D25D57E5C99}": "a negative bar's fill (c14:invertSolidFillFmt)",
    "{FF2B5EF4-FFF2-40B4-BE49-F238E27FC236}": "a drawing object's id (a16:creationId)",
    "{C183D7F6-B498-43B3-948B-1728B52AA6E4}": "a drawing object marked decorative (adec)",
    # Gnumeric, in a chart: the pattern of a chart element's fill, as goffice styles it (its
    # save of the committed workbook writes one on each chart's area, plot area and legend)
    GNUMERIC: "Gnumeric's fill pattern of a chart element (gnmx:gostyle, solid only)",
    # a theme's family (Excel 2013's)
    "{05A4C25C-085E-4340-85A3-A5531E510DB2}": "a theme's family (thm15:themeFamily)",
}
#: the extensions that change what shows or what a cell accepts, audited for what they do
AUDITED_APART = {
    "{78C0D931-6437-407d-A8EE-F0AAD7539E65}": "conditional formats (x14)",
    "{CCE6A557-97BC-4b89-ADB6-D9C93CAAB3DF}": "data validations (x14)",
}
#: the extensions known and refused, by what they are (a finding names it)
REFUSED = {
    "{05C60535-1F16-4fd2-B633-F4F36F0B64E0}": "sparklines drawn in cells",
    "{A8765BA9-456A-4dab-B4F3-ACF838C121DE}": "slicers (x14)",
    "{3A4CF648-6AED-40f4-86FF-DC5316D8AED3}": "slicers (x15)",
    "{BBE1A952-AA13-448e-AADC-164F8A28A991}": "slicer caches (x14)",
    "{46BE6895-7355-4a93-B00E-2C351335B9C9}": "slicer caches (x15)",
    "{7E03D99C-DC04-49d9-9315-930204A7B6E9}": "timelines",
    "{D0CA8CA8-9F24-4464-BF8E-62219DCF47F9}": "timeline caches",
    "{A2CB5862-8E78-49c6-8D9D-AF26E26ADB89}": "timelines' pivot caches",
    "{FC87AEE6-9EDD-4A0A-B7FB-166176984837}": "protected ranges (cells open to editing)",
    "{F7C9EE02-42E1-4005-9D12-6889AFFD525C}": "an add-in's web extensions",
    "{FCE2AD5D-F65C-4FA6-A056-5C36A1767C68}": "a data model (data from elsewhere)",
    "{FCE6A71B-6B00-49CD-AB44-F6B1AE7CDE65}": "an external link's properties",
    "{876F7934-8845-4945-9796-88D515C7AA90}": "pivot caches (x14)",
    "{841E416B-1EF1-43b6-AB56-02D37102CBD5}": "pivot caches (x15)",
    "{983426D0-5260-488c-9760-48F4B6AC55F4}": "pivot tables' references",
    "{63B3BB69-23CF-44E3-9099-C40C66FF867C}": "a form control (a14:compatExt)",
    "{28A0092B-C50C-407E-A947-70E740481C1C}": "a picture's alternative (a14)",
    "{96DAC541-7B7A-43D3-8B79-37D633B846F1}": "an SVG picture",
    "{02D57815-91ED-43cb-92C2-25804820EDAC}": "a series' labels from cells, or a series "
    "hidden by a filter (c15)",
}


X14 = "http://schemas.microsoft.com/office/spreadsheetml/2009/9/main"
X15 = "http://schemas.microsoft.com/office/spreadsheetml/2010/11/main"
XM = "http://schemas.microsoft.com/office/excel/2006/main"
_ANY = None  # the attributes of what is audited apart for what it does
_STYLE_ELEMENT = frozenset({"type", "dxfId"})
#: what the allowed extensions hold, by namespace: element → its attributes (``None``: those
#: of a conditional format or a validation, audited apart for what they do); an element of
#: another namespace inside an extension, or of these not listed, is ``unknown-content``
CONTENT: dict[str, dict[str, frozenset[str] | None]] = {
    X14: {
        "workbookPr": frozenset({"defaultImageDpi", "discardImageEditData", "accuracyVersion"}),
        "slicerStyles": frozenset({"defaultSlicerStyle"}),
        "slicerStyle": frozenset({"name"}),
        "slicerStyleElements": frozenset(),
        "slicerStyleElement": _STYLE_ELEMENT,
        "dxfs": frozenset({"count"}),
        "ignoredErrors": frozenset(),
        "ignoredError": frozenset({
            "evalError", "twoDigitTextYear", "numberStoredAsText", "formula", "formulaRange",
            "unlockedFormula", "emptyCellReference", "listDataValidation", "calculatedColumn",
        }),
        **dict.fromkeys((
            "conditionalFormattings", "conditionalFormatting", "cfRule", "dataBar", "iconSet",
            "cfIcon", "cfvo", "colorScale", "color", "fillColor", "borderColor",
            "negativeFillColor", "negativeBorderColor", "axisColor", "dxf", "dataValidations",
            "dataValidation", "formula1", "formula2",
        ), _ANY),
    },
    X15: {
        "workbookPr": frozenset({"chartTrackingRefBase"}),
        "timelineStyles": frozenset({"defaultTimelineStyle"}),
        "timelineStyle": frozenset({"name"}),
        "timelineStyleElements": frozenset(),
        "timelineStyleElement": _STYLE_ELEMENT,
    },
    XM: {"sqref": frozenset(), "f": frozenset()},
    "http://schemas.microsoft.com/office/spreadsheetml/2018/calcfeatures": {
        "calcFeatures": frozenset(),
        "feature": frozenset({"name"}),
    },
    "http://schemas.microsoft.com/office/mac/excel/2008/main": {
        "ArchID": frozenset({"Flags"}),
        "PLV": frozenset({"Mode", "OnePage", "WScale"}),
    },
    "http://schemas.libreoffice.org/": {"extCalcPr": frozenset({"stringRefSyntax"})},
    "http://schemas.microsoft.com/office/drawing/2007/8/2/chart": {
        "style": frozenset({"val"}),
        "invertSolidFillFmt": frozenset(),
        "spPr": frozenset({"bwMode"}),
    },
    "http://schemas.microsoft.com/office/drawing/2014/chart": {"uniqueId": frozenset({"val"})},
    "http://schemas.microsoft.com/office/drawing/2017/03/chart": {
        "dataDisplayOptions16": frozenset(),
        "dispNaAsBlank": frozenset({"val"}),
    },
    "http://schemas.microsoft.com/office/drawing/2014/main": {"creationId": frozenset({"id"})},
    "http://schemas.microsoft.com/office/drawing/2017/decorative": {
        "decorative": frozenset({"val"}),
    },
    GNUMERIC: {"gostyle": frozenset({"pattern", "auto-pattern"})},  # values: element_audit
    "http://schemas.microsoft.com/office/thememl/2012/main": {
        "themeFamily": frozenset({"name", "id", "vid"}),
    },
}  # fmt: skip


def _folded(table: dict[str, str]) -> dict[str, str]:
    return {uri.lower(): what for uri, what in table.items()}


_ALLOWED = frozenset(_folded({**HARMLESS, **AUDITED_APART}))
_REFUSED = _folded(REFUSED)


def allowed(uri: str) -> bool:
    """Whether an extension of this URI may be in a workbook (GUIDs compare without case)."""
    return uri.strip().lower() in _ALLOWED


def named(uri: str) -> str:
    """The URI as a finding shows it: with what it is, when that is known."""
    what = _REFUSED.get(uri.strip().lower())
    return f"{uri} ({what})" if what else uri
