"""Office's file limits, over every workbook photocost generates (MS-OI29500, Excel's specs).

Excel repairs a file that breaks one of them on open and drops what broke it (a data-validation
title of 33 characters loses the Inputs sheet's validation), so each is checked on the saved
parts themselves, not on openpyxl's objects.
"""

from __future__ import annotations

import re
import zipfile
from xml.etree import ElementTree

import openpyxl
import pytest
from openpyxl.worksheet.datavalidation import DataValidation

from photocost.bid.export import write_bid
from photocost.project.scenario import load_scenario
from photocost.workbook.build import build_camera_workbook

from ..bid.test_alternates import _job
from ..conftest import ROOT

NS = {"m": "http://schemas.openxmlformats.org/spreadsheetml/2006/main"}
#: attribute → its limit in characters (ECMA-376 / MS-OI29500 §2.1.613 for data validation)
VALIDATION_LIMITS = {"errorTitle": 32, "promptTitle": 32, "error": 225, "prompt": 255}
MAX_FORMULA, MAX_NESTING, MAX_CELL_TEXT, MAX_HEADER, MAX_LITERAL = 8192, 64, 32767, 255, 255
SHEET_NAME = re.compile(r"^[^\[\]:*?/\\']{1,31}$")


@pytest.fixture(scope="module")
def workbooks(tmp_path_factory, built, ada):
    folder = tmp_path_factory.mktemp("limits")
    camera = folder / "camera.xlsx"
    build_camera_workbook().save(camera)
    bid = write_bid(ada, folder / "bid.xlsx")
    firm = write_bid(load_scenario(_job(folder)), folder / "firm.xlsx", internal=True)
    return {
        "photocost": built["ada"], "brown": built["brown"], "camera": camera, "bid": bid,
        "alternates": firm,
    }  # fmt: skip


def parts(path):
    with zipfile.ZipFile(path) as zf:
        return {name: zf.read(name) for name in zf.namelist() if name.endswith((".xml", ".rels"))}


def nesting(formula: str) -> int:
    depth = deepest = 0
    in_text = False
    for ch in formula:
        if ch == '"':
            in_text = not in_text
        elif not in_text and ch == "(":
            depth += 1
            deepest = max(deepest, depth)
        elif not in_text and ch == ")":
            depth -= 1
    return deepest


def office_problems(path) -> list[str]:
    """Every place in the file's parts that breaks one of Office's limits."""
    problems = []
    for part, data in parts(path).items():
        root = ElementTree.fromstring(data)  # every part well-formed
        for dv in root.iter(f"{{{NS['m']}}}dataValidation"):
            for attribute, limit in VALIDATION_LIMITS.items():
                text = dv.get(attribute) or ""
                if len(text) > limit:
                    problems.append(f"{part} {dv.get('sqref')} {attribute} {len(text)} > {limit}")
        for f in root.iter(f"{{{NS['m']}}}f"):
            formula = f.text or ""
            if len(formula) > MAX_FORMULA or nesting(formula) > MAX_NESTING:
                problems.append(
                    f"{part} formula of {len(formula)} chars, nesting {nesting(formula)}"
                )
            # Excel: "Text values in formulas are limited to 255 characters" (its quotes doubled)
            for literal in re.findall(r'"((?:[^"]|"")*)"', formula):
                if len(literal.replace('""', '"')) > MAX_LITERAL:
                    problems.append(f"{part} a text of {len(literal)} characters in a formula")
        for t in root.iter(f"{{{NS['m']}}}t"):
            if len(t.text or "") > MAX_CELL_TEXT:
                problems.append(f"{part} cell text of {len(t.text)} characters")
        for tag in ("oddHeader", "oddFooter", "evenHeader", "evenFooter"):
            for h in root.iter(f"{{{NS['m']}}}{tag}"):
                if len(h.text or "") > MAX_HEADER:
                    problems.append(f"{part} {tag} of {len(h.text)} characters")
        for sheet in root.iter(f"{{{NS['m']}}}sheet"):
            if not SHEET_NAME.match(sheet.get("name", "")):
                problems.append(f"sheet name {sheet.get('name')!r}")
        for name in root.iter(f"{{{NS['m']}}}definedName"):
            if not valid_name(name.get("name", "")):
                problems.append(f"defined name {name.get('name')!r}")
    return problems + untyped_parts(path)


def valid_name(name: str) -> bool:
    """Excel's rules for a defined name: a letter, _ or \\ first, then letters, digits, _ . \\;
    at most 255 characters; not a cell reference (A1 or R1C1); Excel's own _xlnm. names."""
    if name.startswith("_xlnm."):
        return True
    return (
        len(name) <= 255
        and re.fullmatch(r"[A-Za-z_\\][A-Za-z0-9_.\\]*", name) is not None
        and re.fullmatch(r"[A-Za-z]{1,3}[0-9]+", name) is None
        and re.fullmatch(r"[RrCc]|[Rr][0-9]*[Cc][0-9]*|[Rr][0-9]+|[Cc][0-9]+", name) is None
    )


def untyped_parts(path) -> list[str]:
    """Every part of the package without a content type (by extension or by name)."""
    with zipfile.ZipFile(path) as zf:
        types = ElementTree.fromstring(zf.read("[Content_Types].xml"))
        names = [n for n in zf.namelist() if not n.endswith("/") and n != "[Content_Types].xml"]
    ct = "{http://schemas.openxmlformats.org/package/2006/content-types}"
    defaults = {d.get("Extension", "").lower() for d in types.iter(f"{ct}Default")}
    overrides = {o.get("PartName", "").lstrip("/") for o in types.iter(f"{ct}Override")}
    return [
        f"{name} has no content type"
        for name in names
        if name not in overrides and name.rsplit(".", 1)[-1].lower() not in defaults
    ]


@pytest.mark.parametrize("name", ["photocost", "brown", "camera", "bid", "alternates"])
def test_office_limits_hold(workbooks, name):
    assert office_problems(workbooks[name]) == []


def test_the_check_sees_a_long_title(workbooks, tmp_path):
    # the check must be able to fail: the title that made Excel repair the file (35 characters)
    wb = openpyxl.load_workbook(workbooks["photocost"])
    dv = DataValidation(type="decimal", operator="greaterThan", formula1="0")
    dv.errorTitle = "CBWN: value outside its valid range"
    dv.add("E11")
    wb["Inputs"].add_data_validation(dv)
    wb.save(tmp_path / "long.xlsx")
    assert any("errorTitle 35 > 32" in p for p in office_problems(tmp_path / "long.xlsx"))
    assert nesting('IF(A1="((",(1),2)') == 2
    wb = openpyxl.load_workbook(workbooks["photocost"])
    wb["Costs"]["H1"] = '="' + "x" * 256 + '"'
    wb.save(tmp_path / "literal.xlsx")
    assert any("a text of 256" in p for p in office_problems(tmp_path / "literal.xlsx"))
    assert not valid_name("R") and not valid_name("AB12") and not valid_name("N D")
    assert valid_name("RV") and valid_name("sigma_A") and valid_name("N_MD")


def schema_errors(path) -> list[str]:
    """What the Open XML SDK's validation (openxml-audit) finds wrong in the file."""
    from openxml_audit import FileFormat, OpenXmlValidator, ValidationSeverity

    result = OpenXmlValidator(file_format=FileFormat.OFFICE_2010, max_errors=50).validate(path)
    return [
        f"{e.part_uri} {e.path}: {e.description}"
        for e in result.errors
        if e.severity != ValidationSeverity.WARNING
    ]


@pytest.mark.parametrize("name", ["photocost", "brown", "camera", "bid", "alternates"])
def test_schema_valid_for_excel_2010(workbooks, name):
    assert schema_errors(workbooks[name]) == []


def test_the_schema_check_sees_a_bad_part(workbooks, tmp_path):
    # the check must be able to fail: the scatter chart without its style (as openpyxl writes
    # it unless told), which the schema requires
    bad = tmp_path / "bad.xlsx"
    with zipfile.ZipFile(workbooks["photocost"]) as src, zipfile.ZipFile(bad, "w") as dst:
        for info in src.infolist():
            data = src.read(info.filename)
            if info.filename.startswith("xl/charts/"):
                data = re.sub(rb"<(c:)?scatterStyle [^>]*/>", b"", data)
            dst.writestr(info, data)
    assert any("scatterStyle" in e for e in schema_errors(bad))


# Excel's structural rules, which the Open XML SDK's schema validation does not check (a file
# that breaks one is "repaired" by Excel on open, and what broke the rule is dropped)

CELL_REF = re.compile(r"\$?([A-Z]{1,3})\$?([0-9]+)")
#: a chart's or a validation's reference to a sheet: 'Flight plan'!$B$5 or Risk!$J$5:$J$30
SHEET_REF = re.compile(r"(?:'((?:[^']|'')+)'|([A-Za-z0-9_.]+))!\$?[A-Z]{1,3}\$?[0-9]+")
REL = "{http://schemas.openxmlformats.org/officeDocument/2006/relationships}id"


def _column(letters: str) -> int:
    number = 0
    for ch in letters:
        number = number * 26 + ord(ch) - 64
    return number


def _box(ref: str) -> tuple[int, int, int, int]:
    """A range (``A1:C3``, or one cell) as (first column, first row, last column, last row)."""
    ends = [CELL_REF.fullmatch(end) for end in ref.split(":")]
    (c1, r1), (c2, r2) = ((_column(m.group(1)), int(m.group(2))) for m in (ends[0], ends[-1]))
    return min(c1, c2), min(r1, r2), max(c1, c2), max(r1, r2)


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int]) -> bool:
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def _sheet_problems(part: str, root: ElementTree.Element, styles: int) -> list[str]:
    m = f"{{{NS['m']}}}"
    problems: list[str] = []
    last_row = 0
    cells: dict[tuple[int, int], ElementTree.Element] = {}
    for row in root.iter(f"{m}row"):
        number = int(row.get("r", "0"))
        if number <= last_row:
            problems.append(f"{part}: row {number} after row {last_row}")
        last_row, last_col = number, 0
        for cell in row.iter(f"{m}c"):
            found = CELL_REF.fullmatch(cell.get("r", ""))
            if found is None or int(found.group(2)) != number:
                problems.append(f"{part}: cell {cell.get('r')!r} in row {number}")
                continue
            col = _column(found.group(1))
            if col <= last_col:
                problems.append(f"{part}: cell {cell.get('r')} repeated or out of order")
            last_col = col
            cells[(col, number)] = cell
            if int(cell.get("s", "0")) >= styles:
                problems.append(f"{part}: {cell.get('r')} style {cell.get('s')} of {styles}")
    arrays = [
        (_box(f.get("ref")), anchor)
        for anchor, cell in cells.items()
        for f in cell.iter(f"{m}f")
        if f.get("t") == "array" and f.get("ref")
    ]
    merges = [_box(mc.get("ref")) for mc in root.iter(f"{m}mergeCell")]
    for box, anchor in arrays:  # inside an array, only its anchor holds a formula
        for (col, number), cell in cells.items():
            inside = box[0] <= col <= box[2] and box[1] <= number <= box[3]
            if inside and (col, number) != anchor and cell.find(f"{m}f") is not None:
                problems.append(f"{part}: {cell.get('r')} has a formula inside an array")
    for i, box in enumerate(merges):  # a merged range's other cells hold nothing
        for (col, number), cell in cells.items():
            inside = box[0] <= col <= box[2] and box[1] <= number <= box[3]
            held = any(cell.find(f"{m}{tag}") is not None for tag in ("v", "f", "is"))
            if inside and (col, number) != (box[0], box[1]) and held:
                problems.append(f"{part}: {cell.get('r')} holds something inside a merge")
        others = merges[i + 1 :] + [b for b, _ in arrays]
        problems += [f"{part}: merge {box} overlaps {o}" for o in others if _overlap(box, o)]
    return problems


def structure_problems(path) -> list[str]:
    """Every place that breaks one of Excel's structural rules: rows and the cells of a row
    strictly ascending and unique, each cell in its row; style indexes within the styles'
    cell formats; no formula inside another array's range, nothing inside a merged range's
    other cells, no merged range over another or over an array; every sheet that a chart, a
    data validation or a defined name refers to exists."""
    found = parts(path)
    m = f"{{{NS['m']}}}"
    styles = len(ElementTree.fromstring(found["xl/styles.xml"]).find(f"{m}cellXfs"))
    book = ElementTree.fromstring(found["xl/workbook.xml"])
    sheets = {s.get("name") for s in book.iter(f"{m}sheet")}
    problems = []
    for part, data in found.items():
        root = ElementTree.fromstring(data)
        if part.startswith("xl/worksheets/sheet"):
            problems += _sheet_problems(part, root, styles)
        texts = [
            e.text or ""
            for e in root.iter()
            if e.tag.endswith("}f") and part.startswith("xl/charts/")
        ]
        texts += [e.text or "" for e in root.iter(f"{m}formula1")]
        texts += [e.text or "" for e in root.iter(f"{m}definedName")]
        for text in texts:
            for quoted, plain in SHEET_REF.findall(text):
                name = quoted.replace("''", "'") if quoted else plain
                if name not in sheets:
                    problems.append(f"{part}: a reference to no sheet {name!r} ({text[:60]})")
    return problems


@pytest.fixture(scope="module")
def more_workbooks(tmp_path_factory, built_small, brown):
    from photocost.workbook.build import write_workbook

    folder = tmp_path_factory.mktemp("structure")
    return {
        "25 trials": built_small,
        "no trials": write_workbook(brown, folder / "light.xlsx", trials=0),
        "committed": ROOT / "workbook" / "photocost.xlsx",
        "committed camera": ROOT / "workbook" / "camera.xlsx",
    }


@pytest.mark.parametrize("name", ["photocost", "brown", "camera", "bid", "alternates"])
def test_excels_structural_rules_hold(workbooks, name):
    assert structure_problems(workbooks[name]) == []


@pytest.mark.parametrize("name", ["25 trials", "no trials", "committed", "committed camera"])
def test_excels_structural_rules_hold_for_the_other_builds(more_workbooks, name):
    assert structure_problems(more_workbooks[name]) == []


def _changed(source, target, part: str, change) -> None:
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(target, "w") as dst:
        for info in src.infolist():
            data = src.read(info.filename)
            dst.writestr(info, change(data) if info.filename == part else data)


GONE = re.compile(rb"(<(?:c:)?f>)[^<!]*!")  # a chart's first reference, its sheet renamed


def test_the_structure_check_sees_each_breach(workbooks, tmp_path):
    # the check must be able to fail: a repeated cell (the Add-in sheet's bug), a style index
    # out of range, a value inside a merged range, and a chart on a missing sheet
    source = workbooks["photocost"]
    sheet = "xl/worksheets/sheet1.xml"
    merge = b'<mergeCell ref="A5:B5"/>'

    def merged(data: bytes) -> bytes:
        if b"</mergeCells>" in data:
            return data.replace(b"</mergeCells>", merge + b"</mergeCells>", 1)
        return data.replace(b"</sheetData>", b"</sheetData><mergeCells>" + merge + b"</mergeCells>")

    cases = {
        "repeated": (sheet, lambda d: d.replace(b'<c r="A5"', b'<c r="A5" s="1"/><c r="A5"', 1)),
        "style": (sheet, lambda d: d.replace(b'<c r="A5"', b'<c r="A5" s="9999"', 1)),
        "merge": (sheet, merged),
        "chart": ("xl/charts/chart1.xml", lambda d: GONE.sub(rb"\1Gone!", d, count=1)),
    }
    seen = {}
    for label, (part, change) in cases.items():
        target = tmp_path / f"{label}.xlsx"
        _changed(source, target, part, change)
        seen[label] = structure_problems(target)
    assert any("repeated or out of order" in p for p in seen["repeated"]), seen["repeated"]
    assert any("style 9999" in p for p in seen["style"]), seen["style"]
    assert any("inside a merge" in p for p in seen["merge"]), seen["merge"]
    assert any("no sheet 'Gone'" in p for p in seen["chart"]), seen["chart"]
