"""The element allow-list: what openpyxl drops without a word is a finding naming its part and
element; what the generator and the programs' honest saves write is not."""

from __future__ import annotations

import contextlib
import re
import warnings
from pathlib import Path

import pytest

from photocost.boundary.untrusted import inspect_untrusted
from photocost.verify.package.element_audit import audit_elements
from photocost.verify.package.element_tables import ATTRIBUTES, MAIN, WATCHED, WORKBOOK, WORKSHEET

from ..conftest import FIXTURES
from ..verify.test_verify_trust import _with_parts

INPUTS = "xl/worksheets/sheet1.xml"  # the Inputs sheet: the generator writes it first
CHART1 = "xl/charts/chart1.xml"  # the Risk sheet's S-curve


@pytest.fixture
def auditor(verifier, monkeypatch):
    """The default verifier, its audit only: these tests ask what the audit finds, not what
    LibreOffice recomputes of a file with findings (a run of seconds each; the recomputation
    of such a file is test_verify_bounds' and test_verify_trust's)."""
    monkeypatch.setattr("photocost.verify.verifier.find_soffice", lambda: None)
    return verifier


def _rewrite(path: Path, part: str, change) -> Path:
    """The workbook with one part's text changed by ``change`` (the tamperer's zip tool)."""

    def edit(name: str, data: bytes) -> bytes:
        if name != part:
            return data
        changed = change(data.decode()).encode()
        assert changed != data, "the tamper changed nothing"
        return changed

    return _with_parts(path, path.with_name(f"tampered-{path.name}"), {}, edit)


def _before(tag: str, insert: str):
    """Insert ``insert`` before the part's first ``<tag``."""
    return lambda text: re.sub(f"(<{tag}\\b)", lambda m: insert + m.group(1), text, count=1)


X14 = "http://schemas.microsoft.com/office/spreadsheetml/2009/9/main"
C15 = "http://schemas.microsoft.com/office/drawing/2012/chart"
SPARKLINES = "{05C60535-1F16-4fd2-B633-F4F36F0B64E0}"
FORM_CONTROL = "{63B3BB69-23CF-44E3-9099-C40C66FF867C}"
LEADER_LINES = "{CE6537A1-D6FC-4f65-9D91-7224C49458BB}"


def _extension(uri: str, body: str, namespaces: str = "", prefix: str = "") -> str:
    """An extension list holding one extension, the list declaring ``namespaces`` (``prefix``:
    the list's own namespace prefix)."""
    return (f"<{prefix}extLst {namespaces}><{prefix}ext uri=\"{uri}\">{body}</{prefix}ext>"
            f"</{prefix}extLst>")  # fmt: skip


def _at_end(root: str, insert: str):
    """Insert ``insert`` as the last child of the part's root element ``root``."""
    return lambda text: text.replace(f"</{root}>", f"{insert}</{root}>", 1)


CASES = {
    "a protected range that opens the formulas to editing": (
        INPUTS,
        _before("pageMargins", '<protectedRanges><protectedRange sqref="A1:Z99" name="open"/>'
                "</protectedRanges>"),
        "an element of xl/worksheets/sheet1.xml",
        "protectedRanges",
    ),
    "a scenario that swaps the inputs": (
        INPUTS,
        _before("pageMargins", '<scenarios><scenario name="s" count="1"><inputCells r="E5" '
                'val="1"/></scenario></scenarios>'),
        "an element of xl/worksheets/sheet1.xml",
        "scenarios",
    ),
    "an AutoFilter that hides rows": (
        INPUTS,
        _before("pageMargins", '<autoFilter ref="A4:F41"/>'),
        "an element of xl/worksheets/sheet1.xml",
        "autoFilter",
    ),
    "a hyperlink": (
        INPUTS,
        _before("pageMargins", '<hyperlinks><hyperlink ref="A1" location="Bid!A1"/></hyperlinks>'),
        "an element of xl/worksheets/sheet1.xml",
        "hyperlinks",
    ),
    "a custom view": (
        INPUTS,
        _before("pageMargins", '<customSheetViews><customSheetView guid="{00000000-0000-0000-'
                '0000-000000000001}"/></customSheetViews>'),
        "an element of xl/worksheets/sheet1.xml",
        "customSheetViews",
    ),
    "an element no program writes, hidden in markup compatibility": (
        INPUTS,
        _before("pageMargins", '<mc:AlternateContent xmlns:mc="http://schemas.openxmlformats.'
                'org/markup-compatibility/2006"><mc:Choice Requires="x14"><oleObjects/>'
                "</mc:Choice></mc:AlternateContent>"),
        "an element of xl/worksheets/sheet1.xml",
        "oleObjects",
    ),
    "a custom workbook view (sheets hidden in it)": (
        "xl/workbook.xml",
        _before("definedNames", "<customWorkbookViews/>"),
        "an element of xl/workbook.xml",
        "customWorkbookViews",
    ),
    "an XLM function group": (
        "xl/workbook.xml",
        _before("definedNames", '<functionGroups builtInGroupCount="18"/>'),
        "an element of xl/workbook.xml",
        "functionGroups",
    ),
    "a defined name made an XLM function": (
        "xl/workbook.xml",
        lambda text: text.replace('<definedName name="AE"', '<definedName function="1" name="AE"'),
        "definedName's function in xl/workbook.xml",
        "1",
    ),
    "a formula made a what-if data table": (
        INPUTS,
        lambda text: re.sub(r"<f>", '<f t="dataTable" ref="A1" dt2D="0" dtr="0" r1="E5">', text,
                            count=1),
        "f's t in xl/worksheets/sheet1.xml",
        "dataTable",
    ),
    "a sheet showing its formulas, not their values": (
        INPUTS,
        lambda text: text.replace("<sheetView ", '<sheetView showFormulas="1" ', 1),
        "sheetView's showFormulas in xl/worksheets/sheet1.xml",
        "1",
    ),
    "a sheet hiding its zeros": (
        INPUTS,
        lambda text: text.replace("<sheetView ", '<sheetView showZeros="0" ', 1),
        "sheetView's showZeros in xl/worksheets/sheet1.xml",
        "0",
    ),
    "rows hidden unless written": (
        INPUTS,
        lambda text: re.sub(r"<sheetFormatPr ", '<sheetFormatPr zeroHeight="1" ', text, count=1),
        "sheetFormatPr's zeroHeight in xl/worksheets/sheet1.xml",
        "1",
    ),
    "the workbook's window hidden": (
        "xl/workbook.xml",
        lambda text: text.replace('visibility="visible"', 'visibility="hidden"', 1),
        "workbookView's visibility in xl/workbook.xml",
        "hidden",
    ),
    "a cell made a dynamic array by metadata": (
        INPUTS,
        lambda text: text.replace('<c r="A1" ', '<c cm="1" r="A1" ', 1),
        "an attribute of c in xl/worksheets/sheet1.xml",
        "cm",
    ),
    "a cell's value made a picture by metadata": (
        INPUTS,
        lambda text: text.replace('<c r="A1" ', '<c vm="1" r="A1" ', 1),
        "an attribute of c in xl/worksheets/sheet1.xml",
        "vm",
    ),
    "Lotus 1-2-3's rules of evaluation": (
        INPUTS,
        lambda text: text.replace("<sheetPr>", '<sheetPr transitionEvaluation="1">', 1),
        "an attribute of sheetPr in xl/worksheets/sheet1.xml",
        "transitionEvaluation",
    ),
    "a formula that assigns a value to a name (a macro sheet's)": (
        INPUTS,
        lambda text: re.sub(r"<f>", '<f bx="1">', text, count=1),
        "an attribute of f in xl/worksheets/sheet1.xml",
        "bx",
    ),
    "an attribute no program writes, in a namespace of its own": (
        INPUTS,
        lambda text: text.replace("<worksheet ", '<worksheet xmlns:z="urn:z" ', 1).replace(
            "<row ", '<row z:hide="1" ', 1),
        "an attribute of row in xl/worksheets/sheet1.xml",
        "urn:z:hide",
    ),
    "printed errors shown blank": (
        INPUTS,
        lambda text: text.replace("<pageSetup ", '<pageSetup errors="blank" ', 1),
        "pageSetup's errors in xl/worksheets/sheet1.xml",
        "blank",
    ),
    "a name given a macro's shortcut key": (
        "xl/workbook.xml",
        lambda text: text.replace('<definedName name="AE"', '<definedName shortcutKey="q" '
                                  'name="AE"'),
        "an attribute of definedName in xl/workbook.xml",
        "shortcutKey",
    ),
    "a date base other than 1900's (the leap-year rule)": (
        "xl/workbook.xml",
        lambda text: text.replace("<workbookPr/>", '<workbookPr dateCompatibility="0"/>', 1),
        "an attribute of workbookPr in xl/workbook.xml",
        "dateCompatibility",
    ),
    "the workbook's charts hidden": (
        "xl/workbook.xml",
        lambda text: text.replace("<workbookPr/>", '<workbookPr showObjects="none"/>', 1),
        "workbookPr's showObjects in xl/workbook.xml",
        "none",
    ),
    "a chart left out of print": (
        "xl/drawings/drawing1.xml",
        lambda text: text.replace("<clientData/>", '<clientData fPrintsWithSheet="0"/>', 1),
        "clientData's fPrintsWithSheet in xl/drawings/drawing1.xml",
        "0",
    ),
    "a chart's numbers taken from another workbook (its external data)": (
        CHART1,
        lambda text: text.replace("</chartSpace>", '<externalData xmlns:r="http://schemas.'
                                  'openxmlformats.org/officeDocument/2006/relationships" '
                                  'r:id="rId9"/></chartSpace>'),
        "an element of xl/charts/chart1.xml",
        "externalData",
    ),
    "a hyperlink in a chart's title": (
        CHART1,
        lambda text: text.replace("<a:r><a:t>", "<a:r><a:rPr><a:hlinkClick/></a:rPr><a:t>", 1),
        "an element of xl/charts/chart1.xml",
        "hlinkClick",
    ),
    "a chart's title rewritten": (
        CHART1,
        lambda text: text.replace("S-curve of TPCOST", "S-curve of TPCOST: approved", 1),
        "a text of xl/charts/chart1.xml",
        "S-curve of TPCOST: approved",
    ),
    "an attribute a chart's element does not hold": (
        CHART1,
        lambda text: text.replace('<scatterStyle val="line"/>',
                                  '<scatterStyle val="line" hidden="1"/>', 1),
        "an attribute of scatterStyle in xl/charts/chart1.xml",
        "hidden",
    ),
    "a text made rich, a run of it white": (
        INPUTS,
        lambda text: re.sub(r'(<c r="A2"(?: s="\d+")? t="inlineStr"><is>)<t>Edit',  # wrapped
                            r'\1<r><rPr><color rgb="FFFFFFFF"/></rPr><t>Edit</t></r><r><t>',
                            text, count=1).replace(
            "Units as given; fractions as decimals.</t></is>",
            "Units as given; fractions as decimals.</t></r></is>", 1),
        "rich text in xl/worksheets/sheet1.xml",
        "runs of their own format",
    ),
    "a document property no program of ours writes": (
        "docProps/app.xml",
        lambda text: text.replace("</Properties>",
                                  "<HyperlinkBase>http://example.com/</HyperlinkBase>"
                                  "</Properties>"),
        "an element of docProps/app.xml",
        "HyperlinkBase",
    ),
    "a theme holding a picture fill": (
        "xl/theme/theme1.xml",
        lambda text: text.replace('<a:fmtScheme name="Office">',
                                  '<a:fmtScheme name="Office"><a:blipFill/>', 1),
        "an element of xl/theme/theme1.xml",
        "blipFill",
    ),
    "a picture in a drawing": (
        "xl/drawings/drawing1.xml",
        lambda text: text.replace("</wsDr>", "<oneCellAnchor><pic/><clientData/></oneCellAnchor>"
                                  "</wsDr>"),
        "an element of xl/drawings/drawing1.xml",
        "pic",
    ),
    "a macro run by a click on a chart": (
        "xl/drawings/drawing1.xml",
        lambda text: text.replace("<graphicFrame>", '<graphicFrame macro="[0]!Payload">', 1),
        "graphicFrame's macro in xl/drawings/drawing1.xml",
        "[0]!Payload",
    ),
    "a hyperlink on a chart's frame": (
        "xl/drawings/drawing1.xml",
        lambda text: text.replace('name="Chart 1"/>', 'name="Chart 1"><a:hlinkClick xmlns:a='
                                  '"http://schemas.openxmlformats.org/drawingml/2006/main" '
                                  'xmlns:r="http://schemas.openxmlformats.org/officeDocument/'
                                  '2006/relationships" r:id="rId9"/></cNvPr>', 1),
        "an element of xl/drawings/drawing1.xml",
        "hlinkClick",
    ),
    "a chart's frame holding something else than a chart": (
        "xl/drawings/drawing1.xml",
        lambda text: text.replace('uri="http://schemas.openxmlformats.org/drawingml/2006/chart"',
                                  'uri="http://schemas.openxmlformats.org/drawingml/2006/diagram"',
                                  1),
        "graphicData's uri in xl/drawings/drawing1.xml",
        "http://schemas.openxmlformats.org/drawingml/2006/diagram",
    ),
    "a text box drawn over a chart (the chart's user shapes)": (
        "xl/drawings/drawing1.xml",
        lambda text: '<c:userShapes xmlns:c="http://schemas.openxmlformats.org/drawingml/2006/'
        'chart" xmlns:cdr="http://schemas.openxmlformats.org/drawingml/2006/chartDrawing">'
        "<cdr:relSizeAnchor><cdr:sp/></cdr:relSizeAnchor></c:userShapes>",
        "an element of xl/drawings/drawing1.xml",
        "userShapes",
    ),
    "sparklines drawn in a sheet's cells (an extension of Excel 2010)": (
        INPUTS,
        _at_end("worksheet", _extension(
            SPARKLINES, '<x14:sparklineGroups xmlns:xm="http://schemas.microsoft.com/office/'
            'excel/2006/main"><x14:sparklineGroup><x14:sparklines><x14:sparkline>'
            "<xm:f>Inputs!E5:E9</xm:f><xm:sqref>A1</xm:sqref></x14:sparkline></x14:sparklines>"
            "</x14:sparklineGroup></x14:sparklineGroups>", f'xmlns:x14="{X14}"')),
        "an extension in xl/worksheets/sheet1.xml",
        f"{SPARKLINES} (sparklines drawn in cells)",
    ),
    "an element of Excel 2010's namespace outside any extension (sparklines, loose)": (
        INPUTS,
        _at_end("worksheet", f'<x14:sparklineGroups xmlns:x14="{X14}"><x14:sparklineGroup/>'
                "</x14:sparklineGroups>"),
        "an element of xl/worksheets/sheet1.xml, outside any extension",
        f"{{{X14}}}sparklineGroups",
    ),
    "an extension nobody listed, in the workbook part": (
        "xl/workbook.xml",
        _at_end("workbook", _extension("{0BADC0DE-0000-4000-8000-000000000000}",
                                       '<x:anything xmlns:x="urn:x"/>')),
        "an extension in xl/workbook.xml",
        "{0BADC0DE-0000-4000-8000-000000000000}",
    ),
    "a slicer cache inside the slicer styles' extension (its URI allowed)": (
        "xl/styles.xml",
        _at_end("styleSheet", _extension(
            "{EB79DEF2-80B8-43e5-95BD-54CBDDF9020C}", '<x14:slicerStyles defaultSlicerStyle='
            '"SlicerStyleLight1"/><x14:slicerCaches/>', f'xmlns:x14="{X14}"')),
        "an element of xl/styles.xml",
        "slicerCaches",
    ),
    "an element of a namespace no extension holds, inside an allowed one": (
        "xl/workbook.xml",
        _at_end("workbook", _extension("{140A7094-0E35-4892-8432-C4D2E57EDEB5}",
                                       '<x:payload xmlns:x="urn:x"/>')),
        "an element of xl/workbook.xml, in an extension",
        "{urn:x}payload",
    ),
    "an attribute of no such element, inside an allowed extension": (
        "xl/workbook.xml",
        _at_end("workbook", _extension(
            "{140A7094-0E35-4892-8432-C4D2E57EDEB5}", '<x15:workbookPr chartTrackingRefBase="1" '
            'hidden="1"/>', 'xmlns:x15="http://schemas.microsoft.com/office/spreadsheetml/2010/'
            '11/main"')),
        "an attribute of workbookPr in xl/workbook.xml",
        "hidden",
    ),
    "a form control behind a chart's frame": (
        "xl/drawings/drawing1.xml",
        lambda text: text.replace('name="Chart 1"/>', 'name="Chart 1">' + _extension(
            FORM_CONTROL, '<a14:compatExt xmlns:a14="http://schemas.microsoft.com/office/'
            'drawing/2010/main" spid="_x0000_s1025"/>',
            'xmlns:a="http://schemas.openxmlformats.org/drawingml/2006/main"', "a:")
            + "</cNvPr>", 1),
        "an extension in xl/drawings/drawing1.xml",
        f"{FORM_CONTROL} (a form control (a14:compatExt))",
    ),
    "a chart's data labels taken from cells, in an extension that is allowed": (
        CHART1,
        lambda text: text.replace("<smooth val=\"0\"/></ser>", "<smooth val=\"0\"/>" + _extension(
            LEADER_LINES, "<c15:datalabelsRange><c15:f>Inputs!$A$5:$A$27</c15:f>"
            "</c15:datalabelsRange>", f'xmlns:c15="{C15}"') + "</ser>", 1),
        "an element of xl/charts/chart1.xml",
        "datalabelsRange",
    ),
}  # fmt: skip
#: the cases whose finding is a presentation warning (what shows), not unknown content
PRESENTATION = {
    "a text of",
    "rich text",
    "showFormulas",
    "showZeros",
    "zeroHeight",
    "visibility",
    "showObjects",
    "errors",
    "fPrintsWithSheet",
}


@pytest.mark.parametrize("case", CASES.values(), ids=CASES)
def test_what_openpyxl_drops_is_a_finding_naming_part_and_element(copy, auditor, case):
    part, change, what, found = case
    with warnings.catch_warnings():  # openpyxl warns of an extension it drops: not the user's
        warnings.simplefilter("error")
        report = auditor.verify(_rewrite(copy, part, change))
    kind = "presentation" if any(a in what for a in PRESENTATION) else "unknown-content"
    kind = "macro-content" if "'s macro" in what else kind
    assert (kind, what, found) in {(f.kind, f.what, f.found) for f in report.findings}
    assert report.status == 1


def test_excel_s_extension_attributes_are_not_findings(copy, verifier):
    # Excel writes x14ac:dyDescent on rows and xr:uid on the sheet: other namespaces, harmless
    ns = 'xmlns:x14ac="http://schemas.microsoft.com/office/spreadsheetml/2009/9/ac"'
    change = lambda text: text.replace("<worksheet ", f"<worksheet {ns} ", 1).replace(  # noqa: E731
        "<row ", '<row x14ac:dyDescent="0.25" ', 1
    )
    report = verifier.verify(_rewrite(copy, INPUTS, change))
    assert report.status == 0, [f.message for f in report.findings]


#: what Excel 2016 and later add to a workbook like ours on a save, as other programs document
#: it (no Excel here to save one: this is a synthetic stand-in, part by part)
EXCEL_EXTENSIONS = {
    "xl/workbook.xml": _at_end("workbook", (
        '<extLst><ext uri="{140A7094-0E35-4892-8432-C4D2E57EDEB5}" xmlns:x15="http://schemas.'
        'microsoft.com/office/spreadsheetml/2010/11/main"><x15:workbookPr chartTrackingRefBase='
        '"1"/></ext><ext uri="{B58B0392-4F1F-4190-BB64-5DF3571DCE5F}" xmlns:xcalcf="http://'
        'schemas.microsoft.com/office/spreadsheetml/2018/calcfeatures"><xcalcf:calcFeatures>'
        '<xcalcf:feature name="microsoft.com:RD"/></xcalcf:calcFeatures></ext></extLst>')),
    "xl/styles.xml": _at_end("styleSheet", _extension(
        "{46F421CA-312F-682f-3DD2-61675219B42D}", '<x14:dxfs count="0"/>', f'xmlns:x14="{X14}"')),
    "xl/drawings/drawing1.xml": lambda text: text.replace('name="Chart 1"/>', 'name="Chart 1">'
        + _extension("{FF2B5EF4-FFF2-40B4-BE49-F238E27FC236}", '<a16:creationId xmlns:a16="'
                     'http://schemas.microsoft.com/office/drawing/2014/main" id="{00000000-0008-'
                     '0000-0100-000002000000}"/>', 'xmlns:a="http://schemas.openxmlformats.org/'
                     'drawingml/2006/main"', "a:") + "</cNvPr>", 1),
    CHART1: lambda text: text.replace("<chart>", '<mc:AlternateContent xmlns:mc="http://'
        'schemas.openxmlformats.org/markup-compatibility/2006"><mc:Choice Requires="c14" '
        'xmlns:c14="http://schemas.microsoft.com/office/drawing/2007/8/2/chart"><c14:style '
        'val="102"/></mc:Choice><mc:Fallback><style val="2"/></mc:Fallback>'
        "</mc:AlternateContent><chart>", 1).replace(
            "<smooth val=\"0\"/></ser>", "<smooth val=\"0\"/>"
        + _extension("{C3380CC4-5D6E-409C-BE32-E72D297353CC}", '<c16:uniqueId val="{00000000-'
                     '0001-0000-0000-000000000000}"/>', 'xmlns:c16="http://schemas.microsoft.com/'
                     'office/drawing/2014/chart"') + "</ser>", 1),
    "xl/theme/theme1.xml": lambda text: text.replace("</a:theme>", _extension(
        "{05A4C25C-085E-4340-85A3-A5531E510DB2}", '<thm15:themeFamily xmlns:thm15="http://'
        'schemas.microsoft.com/office/thememl/2012/main" name="Office Theme" id="{62F939B6-93AF-'
        '4DB8-9C6B-D6C7DFDC589F}" vid="{4A3C46E8-61CC-4603-A589-7422A47A8E4A}"/>', "", "a:")
        + "</a:theme>", 1),
}  # fmt: skip


def test_the_extensions_excel_writes_are_not_findings(copy, auditor, tmp_path):
    def edit(name: str, data: bytes) -> bytes:
        change = EXCEL_EXTENSIONS.get(name)
        if change is None:
            return data
        changed = change(data.decode()).encode()
        assert changed != data, name
        return changed

    saved = _with_parts(copy, tmp_path / "excel-like.xlsx", {}, edit)
    census = inspect_untrusted(saved, watch=WATCHED).census
    assert audit_elements(census) == []
    assert {v for _, e, _, v in census.values if e == "ext"} >= {  # the census saw them
        "{140A7094-0E35-4892-8432-C4D2E57EDEB5}", "{05A4C25C-085E-4340-85A3-A5531E510DB2}",
        "{C3380CC4-5D6E-409C-BE32-E72D297353CC}", "{FF2B5EF4-FFF2-40B4-BE49-F238E27FC236}",
    }  # fmt: skip
    report = auditor.verify(saved)
    assert report.status == 0, [f.message for f in report.findings]


CALC_CHAIN = "xl/calcChain.xml"


@pytest.mark.parametrize(
    ("cell", "found"),
    [
        ('<c r="B5" i="2" l="1"/><c r="C7" s="1" a="1" t="1"/>', set()),
        (
            '<c r="B5" i="2" x="1"/>',
            {("unknown-content", f"an attribute of c in {CALC_CHAIN}", "x")},
        ),
        (
            '<c r="B5"/><formula>1</formula>',
            {("unknown-content", f"an element of {CALC_CHAIN}", "formula")},
        ),
    ],
    ids=["as Excel writes it", "an attribute no chain has", "an element no chain has"],
)
def test_excel_s_calculation_chain_is_audited_by_element_and_attribute(copy, tmp_path, cell, found):
    chain = f'<calcChain xmlns="{MAIN}">{cell}</calcChain>'.encode()
    saved = _with_parts(copy, tmp_path / "chained.xlsx", {CALC_CHAIN: chain})
    census = inspect_untrusted(saved, watch=WATCHED).census
    assert CALC_CHAIN in census.elements  # the chain was read
    assert {(f.kind, f.what, f.found) for f in audit_elements(census)} == found


@pytest.mark.parametrize(
    "name", ["libreoffice-saved.xlsx", "gnumeric-saved.xlsx", "xlwings-quickstart.xlsm"]
)
def test_the_lists_hold_what_the_programs_save(name):
    # the committed saves by LibreOffice and Gnumeric, and Excel's (xlwings' quickstart)
    path = FIXTURES / name
    census = inspect_untrusted(path, vba=name.endswith(".xlsm"), watch=WATCHED).census
    assert audit_elements(census) == []


def test_the_lists_hold_what_the_generator_writes(built, tmp_path):
    from photocost.project.scenario import load_scenario, template_path
    from photocost.workbook.build import write_workbook

    paths = [*built.values()]
    for name in ("ada_county_calibrated.toml", "ada_county_risk.toml", "brown_2024.toml"):
        scenario = load_scenario(template_path(name))
        paths.append(write_workbook(scenario, tmp_path / name.replace(".toml", ".xlsx")))
    for path in paths:
        census = inspect_untrusted(path, watch=WATCHED).census
        assert audit_elements(census) == [], path
        used = {t.rpartition("}")[2] for p, tags in census.elements.items() for t in tags}
        assert "sheetData" in used and "definedName" in used  # the census saw the parts


def test_the_lists_are_not_everything():
    # what the audit exists for is on neither list
    for element in (
        "protectedRanges",
        "scenarios",
        "autoFilter",
        "hyperlinks",
        "oleObjects",
        "controls",
        "customSheetViews",
        "tableParts",
        "picture",
        "webPublishItems",
    ):
        assert element not in WORKSHEET
    for element in ("customWorkbookViews", "functionGroups", "externalReferences", "pivotCaches"):
        assert element not in WORKBOOK
    # nor, in what the allowed extensions hold, what the refused ones are for
    from photocost.verify.package.extensions import CONTENT, X14, X15

    for element in ("sparklineGroups", "slicerList", "protectedRanges", "slicerCaches",
                    "pivotCaches", "timelineRefs", "webExtensions"):  # fmt: skip
        assert element not in CONTENT[X14] and element not in CONTENT[X15], element
    # nor the attributes that make a cell, a formula, a sheet or a name compute or run else
    main = ATTRIBUTES[MAIN]
    for element, attribute in (
        ("c", "cm"),
        ("c", "vm"),
        ("f", "bx"),
        ("f", "dt2D"),
        ("sheetPr", "transitionEvaluation"),
        ("sheetPr", "transitionEntry"),
        ("sheetPr", "enableFormatConditionsCalculation"),
        ("definedName", "shortcutKey"),
        ("definedName", "functionGroupId"),
        ("workbookPr", "dateCompatibility"),
    ):
        assert attribute not in main[element], (element, attribute)


@pytest.mark.parametrize(
    ("part", "element"),
    [("[Content_Types].xml", "Override"), ("xl/_rels/workbook.xml.rels", "Relationship")],
)
def test_an_unknown_attribute_in_the_packages_plumbing_is_named_and_refused(
    copy, auditor, part, element
):
    # the element audit names it; openpyxl, stricter here, cannot read the file at all
    path = _rewrite(
        copy, part, lambda text: text.replace(f"<{element} ", f'<{element} Hidden="1" ', 1)
    )
    census = inspect_untrusted(path, watch=WATCHED).census
    found = {(f.kind, f.what, f.found) for f in audit_elements(census)}
    assert ("unknown-content", f"an attribute of {element} in {part}", "Hidden") in found
    with pytest.warns(UserWarning) if "rels" in part else contextlib.nullcontext():
        report = auditor.verify(path)
    assert report.status == 2 and "cannot be read as a workbook" in report.refused


#: a chart's style and colour parts as Excel 2013 and later write them beside each chart
#: (synthetic: every element and attribute Office's default style uses, as other writers
#: document it; no Excel here to save one)
_CS = 'xmlns:cs="http://schemas.microsoft.com/office/drawing/2012/chartStyle"'
_A = 'xmlns:a="http://schemas.openxmlformats.org/drawingml/2006/main"'
_GREY = '<a:schemeClr val="tx1"><a:lumMod val="65000"/><a:lumOff val="35000"/></a:schemeClr>'
_REFS = (
    '<cs:lnRef idx="0"/><cs:fillRef idx="0"/><cs:effectRef idx="0"/>'
    f'<cs:fontRef idx="minor">{_GREY}</cs:fontRef>'
)
CHART_STYLE = (
    f'<cs:chartStyle {_CS} {_A} id="201"><cs:axisTitle>{_REFS}<cs:defRPr sz="1330" '
    'kern="1200"/></cs:axisTitle><cs:categoryAxis>' + _REFS + '<cs:spPr><a:ln w="9525" '
    'cap="flat" cmpd="sng" algn="ctr"><a:solidFill>' + _GREY + "</a:solidFill><a:round/>"
    '</a:ln></cs:spPr><cs:defRPr sz="1197" kern="1200"/></cs:categoryAxis><cs:chartArea '
    'mods="allowNoFillOverride allowNoLineOverride">' + _REFS + "<cs:spPr><a:solidFill>"
    '<a:schemeClr val="bg1"/></a:solidFill></cs:spPr></cs:chartArea><cs:dataLabelCallout>'
    + _REFS
    + '<cs:bodyPr rot="0" spcFirstLastPara="1" vertOverflow="clip" horzOverflow="clip" '
    'vert="horz" wrap="square" lIns="36576" tIns="18288" rIns="36576" bIns="18288" '
    'anchor="ctr" anchorCtr="1"><a:spAutoFit/></cs:bodyPr></cs:dataLabelCallout><cs:dataPoint>'
    '<cs:lnRef idx="0"/><cs:fillRef idx="1"><cs:styleClr val="auto"/></cs:fillRef>'
    '<cs:effectRef idx="0"/><cs:fontRef idx="minor"><a:schemeClr val="tx1"/></cs:fontRef>'
    '</cs:dataPoint><cs:dataPointMarkerLayout symbol="circle" size="5"/><cs:floor>'
    + _REFS
    + "<cs:spPr><a:noFill/><a:ln><a:noFill/></a:ln></cs:spPr></cs:floor><cs:title>"
    + _REFS
    + '<cs:defRPr sz="1862" b="0" kern="1200" spc="0" baseline="0"/></cs:title><cs:trendline>'
    + _REFS
    + '<cs:spPr><a:ln w="19050" cap="rnd"><a:prstDash val="sysDot"/></a:ln></cs:spPr>'
    "</cs:trendline></cs:chartStyle>"
)
CHART_COLOURS = (
    f'<cs:colorStyle {_CS} {_A} meth="cycle" id="10"><a:schemeClr val="accent1"/>'
    '<a:schemeClr val="accent2"/><cs:variation/><cs:variation><a:lumMod val="60000"/>'
    "</cs:variation></cs:colorStyle>"
)


@pytest.mark.parametrize(
    ("change", "found"),
    [
        (lambda text: text, set()),
        (
            lambda text: text.replace(
                "<cs:floor>",
                '<cs:floor><a:hlinkClick r:id="rId1" '
                'xmlns:r="http://schemas.openxmlformats.org/'
                'officeDocument/2006/relationships"/>',
            ),
            {("an element of xl/charts/style1.xml", "hlinkClick")},
        ),
        (
            lambda text: text.replace("<cs:chartArea mods", '<cs:chartArea hidden="1" mods'),
            {("an attribute of chartArea in xl/charts/style1.xml", "hidden")},
        ),
    ],
    ids=["as Excel writes them", "a hyperlink in a style", "an attribute no style has"],
)
def test_excel_s_chart_styles_and_colours_are_audited_by_element(copy, tmp_path, change, found):
    parts = {
        "xl/charts/style1.xml": change(CHART_STYLE).encode(),
        "xl/charts/colors1.xml": CHART_COLOURS.encode(),
    }
    saved = _with_parts(copy, tmp_path / "styled.xlsx", parts)
    census = inspect_untrusted(saved, watch=WATCHED).census
    assert {"xl/charts/style1.xml", "xl/charts/colors1.xml"} <= set(census.elements)
    assert {(f.what, f.found) for f in audit_elements(census)} == found
