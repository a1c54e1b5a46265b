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
    return problems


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
