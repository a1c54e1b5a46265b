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
from photocost.workbook.build import build_camera_workbook

NS = {"m": "http://schemas.openxmlformats.org/spreadsheetml/2006/main"}
#: attribute → its limit in characters (ECMA-376 / MS-OI29500 §2.1.613 for data validation)
VALIDATION_LIMITS = {"errorTitle": 32, "promptTitle": 32, "error": 225, "prompt": 255}
MAX_FORMULA, MAX_NESTING, MAX_CELL_TEXT, MAX_HEADER = 8192, 64, 32767, 255
SHEET_NAME = re.compile(r"^[^\[\]:*?/\\']{1,31}$")


@pytest.fixture(scope="module")
def workbooks(tmp_path_factory, built, ada):
    folder = tmp_path_factory.mktemp("limits")
    camera = folder / "camera.xlsx"
    build_camera_workbook().save(camera)
    bid = write_bid(ada, folder / "bid.xlsx")
    return {"photocost": built["ada"], "brown": built["brown"], "camera": camera, "bid": bid}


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


@pytest.mark.parametrize("name", ["photocost", "brown", "camera", "bid"])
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


@pytest.mark.parametrize("name", ["photocost", "brown", "camera", "bid"])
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
