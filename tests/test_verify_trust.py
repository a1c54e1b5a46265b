"""The allow-list audit: what slipped through before is a finding at its cell; honest re-saves
by LibreOffice and Gnumeric are clean."""

from __future__ import annotations

import io
import shutil
import zipfile
from pathlib import Path

import openpyxl
import pytest
from openpyxl.workbook.defined_name import DefinedName

from photocost.io.recalc import gnumeric_recalculate, libreoffice_recalculate
from photocost.verify.audit import audit, audit_parts
from photocost.verify.extract import workbook_from_bytes
from photocost.verify.verifier import Verifier
from photocost.workbook import layout as L

from .harness import require_gnumeric, require_libreoffice

BASIS = f"C{L.BASIS_ROW}"
CONT = f"F{L.CONTINGENCY_ROW}"


@pytest.fixture
def copy(tmp_path, built):
    path = tmp_path / "job.xlsx"
    shutil.copyfile(built["ada"], path)
    return path


@pytest.fixture(scope="module")
def expected():
    return Verifier().expected


def tamper(path: Path, change) -> Path:
    wb = openpyxl.load_workbook(path)
    change(wb)
    wb.save(path)
    return path


def found_at(path: Path, expected) -> set[tuple[str, str, str]]:
    before = path.read_bytes()
    findings = audit(workbook_from_bytes(before), expected)
    assert path.read_bytes() == before
    return {(f.kind, f.sheet, f.cell) for f in findings}


def local_name(sheet: str, name: str, target: str):
    def change(wb):
        wb[sheet].defined_names[name] = DefinedName(name, attr_text=target)

    return change


def as_text(sheet: str, cell: str):
    """The cell's formula replaced by a text cell holding the same characters."""

    def change(wb):
        ws = wb[sheet]
        formula = ws[cell].value
        ws[cell].value = formula
        ws[cell].data_type = "s"

    return change


def setter(sheet: str, cell: str, value):
    return lambda wb: wb[sheet].__setitem__(cell, value)


def literal(sheet: str, cell: str, old: str, new: str):
    def change(wb):
        ws = wb[sheet]
        assert old in ws[cell].value
        ws[cell] = ws[cell].value.replace(old, new)

    return change


CASES = [
    # names at sheet scope shadow the workbook's: a Bid-local sigma of 0, a Model-local AE
    (local_name(L.BID, "SIGMA_TPCOST", "0"), ("name-added", L.BID, "")),
    (local_name(L.MODEL, "AE", "Inputs!$E$9"), ("name-added", L.MODEL, "")),
    # a formula replaced by text that reads the same hides a validity warning
    (as_text(L.CHECKS, "E5"), ("formula-as-text", L.CHECKS, "E5")),
    # whitespace inside a string literal changes which basis the bid takes
    (literal(L.BID, CONT, '"Monte Carlo"', '"Monte  Carlo"'), ("formula-changed", L.BID, CONT)),
    # editable cells that are not inputs, out of their range
    (setter(L.UNCERTAINTY, "B2", 100), ("input-range", L.UNCERTAINTY, "B2")),
    (setter(L.BID, f"C{L.OVERHEAD_ROW}", -0.9), ("input-range", L.BID, f"C{L.OVERHEAD_ROW}")),
    (setter(L.BID, f"C{L.PERCENTILE_ROW}", 5), ("input-range", L.BID, f"C{L.PERCENTILE_ROW}")),
    (setter(L.BID, BASIS, "lots"), ("input-range", L.BID, BASIS)),
    (setter(L.FLIGHT, "B5", -2), ("input-range", L.FLIGHT, "B5")),
    (setter(L.SAVINGS, "B12", 1.5), ("input-range", L.SAVINGS, "B12")),
    (setter(L.RISK, L.RISK_SEED_CELL, 2.5), ("input-range", L.RISK, L.RISK_SEED_CELL)),
    # a formula where a value belongs, and one that reaches outside
    (
        setter(L.FLIGHT, "B5", '=WEBSERVICE("http://example.invalid/x")'),
        ("formula-forbidden", L.FLIGHT, "B5"),
    ),
    (
        setter(L.FLIGHT, "B5", '=WEBSERVICE("http://example.invalid/x")'),
        ("input-formula", L.FLIGHT, "B5"),
    ),
    (
        setter(L.BID, "C4", '=HYPERLINK("http://example.invalid/"&Inputs!E5,"x")'),
        ("input-formula", L.BID, "C4"),
    ),
    # a cell the generator leaves empty, an extra sheet
    (setter(L.MODEL, "H40", "=TPCOST*0"), ("cell-added", L.MODEL, "H40")),
    (setter(L.COSTS, "G3", "not part of the model"), ("cell-added", L.COSTS, "G3")),
    (lambda wb: wb.create_sheet("Notes"), ("sheet-added", "Notes", "")),
    # an INDIRECT reference built at run time in a formula of the model
    (
        setter(L.MODEL, "F5", '=INDIRECT("Inputs!E7")*75000*AE'),
        ("formula-forbidden", L.MODEL, "F5"),
    ),
]


@pytest.mark.parametrize(("change", "want"), CASES)
def test_what_slipped_through_is_found_at_its_cell(copy, expected, change, want):
    assert want in found_at(tamper(copy, change), expected)


def test_an_external_link_part_is_a_finding(copy):
    data = io.BytesIO(copy.read_bytes())
    with zipfile.ZipFile(data, "a") as z:
        z.writestr("xl/externalLinks/externalLink1.xml", "<externalLink/>")
    names = zipfile.ZipFile(io.BytesIO(data.getvalue())).namelist()
    assert [(f.kind, f.found) for f in audit_parts(names)] == [
        ("external-link", "xl/externalLinks/externalLink1.xml")
    ]


def test_a_fresh_build_has_nothing_to_find(copy, expected):
    assert found_at(copy, expected) == set()


@pytest.mark.libreoffice
def test_a_workbook_re_saved_by_libreoffice_verifies_clean(tmp_path, copy):
    require_libreoffice()
    (saved,) = libreoffice_recalculate([copy], tmp_path / "lo")
    report = Verifier("formulas").verify(saved)
    assert report.status == 0, [f.message for f in report.findings]


@pytest.mark.gnumeric
def test_a_workbook_re_saved_by_gnumeric_verifies_clean(tmp_path, copy):
    # Gnumeric writes 0.15 as 0.150000000000000000005 and NORMSINV as _xlfn.NORM.S.INV: the
    # audit compares what formulas compute, not their spelling
    require_gnumeric()
    saved = gnumeric_recalculate(copy, tmp_path / "gnumeric")
    report = Verifier("formulas").verify(saved)
    assert report.status == 0, [f.message for f in report.findings][:5]


@pytest.mark.libreoffice
def test_a_forged_saved_bid_total_is_stale(tmp_path, copy):
    # the value a preview shows, forged in the file's XML after LibreOffice saved it
    require_libreoffice()
    (saved,) = libreoffice_recalculate([copy], tmp_path / "lo")
    sheet = f"xl/worksheets/sheet{openpyxl.load_workbook(saved).sheetnames.index(L.BID) + 1}.xml"
    total = f"{L.AMOUNT_COL}{L.TOTAL_ROW}"
    forged = tmp_path / "forged.xlsx"
    with zipfile.ZipFile(saved) as src, zipfile.ZipFile(forged, "w") as out:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == sheet:
                text = data.decode()
                start = text.index(f'<c r="{total}"')
                v = text.index("<v>", start)
                end = text.index("</v>", v)
                data = (text[: v + 3] + "99999" + text[end:]).encode()
            out.writestr(item, data)
    report = Verifier("formulas").verify(forged)
    assert ("stale-values", L.BID, total) in {(f.kind, f.sheet, f.cell) for f in report.findings}
