"""The allow-list audit: what slipped through before is a finding at its cell; honest re-saves
by LibreOffice and Gnumeric are clean."""

from __future__ import annotations

import io
import shutil
import zipfile
from pathlib import Path

import openpyxl
import pytest

from photocost.io.recalc import gnumeric_recalculate, libreoffice_recalculate
from photocost.verify.audit import audit, audit_parts
from photocost.verify.extract import workbook_from_bytes
from photocost.verify.verifier import Verifier
from photocost.workbook import layout as L

from .harness import require_gnumeric, require_libreoffice
from .tamper_catalogue import CATALOGUE, FILE_LEVEL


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


@pytest.mark.parametrize("case", CATALOGUE, ids=[t.what for t in CATALOGUE])
def test_every_tamper_of_the_catalogue_is_found_at_its_cell(copy, expected, case):
    assert (case.kind, case.sheet, case.cell) in found_at(tamper(copy, case.change), expected)


def test_the_catalogue_is_the_issue_s_adversarial_set():
    assert len(CATALOGUE) + len(FILE_LEVEL) >= 40
    assert len({t.what for t in CATALOGUE}) == len(CATALOGUE)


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


def test_presentation_warnings_fail_unless_allowed(copy):
    hide_row = next(t for t in CATALOGUE if t.what.startswith("a row of the Costs")).change
    tamper(copy, hide_row)
    strict, lenient = Verifier("formulas").verify(copy), Verifier("formulas", True).verify(copy)
    assert (
        {f.kind for f in strict.findings} == {"presentation"} == {f.kind for f in lenient.findings}
    )
    assert (strict.status, lenient.status) == (1, 0)
