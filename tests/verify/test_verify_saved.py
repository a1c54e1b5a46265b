"""What a file saves, read as every program reads it (issue 39, items 5 and 6; issue 40).

A dated bid verifies clean and its dates are still checked: the Bid sheet's date and
valid-until are formulas whose saved values are serial numbers in a date format; openpyxl
reads them as datetimes, which verify compared with the reference's serials as "another
type", and every build with ``[bid] date`` was flagged. A number saved in another syntax than
Excel's, a cell written twice and a zip entry twice are findings or refusals whichever copy
comes first: each program reads its own.
"""

from __future__ import annotations

import datetime
import re
import warnings
import zipfile

import openpyxl
import pytest
from openpyxl.utils.datetime import to_excel

from photocost.project.scenario import parse_scenario, template_path
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..conftest import SAVED_GROUP
from ..verify.test_verify_trust import _with_parts, forge

DATE = datetime.date(2026, 12, 1)
VALID_DAYS = 30


def _dated(tmp_path):
    text = template_path("ada_county_1978.toml").read_text(encoding="utf-8")
    text = text.replace('estimator = "A. Estimator"', f'estimator = "A. Estimator"\ndate = {DATE}')
    path = tmp_path / "dated.xlsx"
    build_workbook(parse_scenario(text, "dated.toml"), 50).save(path)
    return path


def test_a_dated_build_verifies_clean(tmp_path, verifier):
    report = verifier.verify(_dated(tmp_path))
    assert report.status == 0, [f.message for f in report.findings][:3]


@pytest.mark.libreoffice
def test_a_dated_build_saved_and_recomputed_by_libreoffice_verifies_clean(tmp_path):
    # LibreOffice's recomputation read back gave the bid's date as a datetime, which the
    # reader turned into its text ('2026-03-02 00:00:00'), against the serial the file saves:
    # a finding on every dated bid verified with --engine libreoffice
    from photocost.boundary.recalc import libreoffice_recalculate
    from photocost.verify.verifier import verify_workbook

    from ..harness import require_libreoffice

    require_libreoffice()
    (saved,) = libreoffice_recalculate([_dated(tmp_path)], tmp_path / "saved")
    report = verify_workbook(saved, "libreoffice")
    assert report.status == 0 and report.engines == ("libreoffice",), report.findings[:3]


def test_a_dated_bid_s_saved_dates_are_compared(tmp_path, verifier):
    path = _dated(tmp_path)
    date_cell, until_cell = (L.CLIENT_HEAD_CELLS[label] for label in ("date", "valid until"))
    serial = to_excel(datetime.datetime.combine(DATE, datetime.time()))
    for cell, saved in ((date_cell, serial), (until_cell, serial + VALID_DAYS)):
        moved = forge(path, tmp_path / f"moved-{cell}.xlsx", L.BID, cell, repr(saved + 365.0))
        report = verifier.verify(moved)
        assert [(f.sheet, f.cell) for f in report.findings] == [(L.BID, cell)], report.findings


# --- numbers saved in another syntax than Excel's (issue 39, item 5) -----------------------

MISSPELT = [
    ("1_8_8_5_7_2.0", "digits grouped with underscores (188,572 to Python, $1.00 to LibreOffice)"),
    ("".join(chr(0xFF10 + int(d)) for d in "188572"), "full-width digits"),
    ("inf", "infinity"),
    ("+188572", "a sign Excel never writes"),
]


def test_a_saved_number_in_another_syntax_is_a_finding_at_its_cell(tmp_path, verifier):
    built = tmp_path / "built.xlsx"
    text = template_path("ada_county_1978.toml").read_text(encoding="utf-8")
    build_workbook(parse_scenario(text, "ada.toml"), 50).save(built)
    sheet, cell = L.BID_TOTAL_REF
    input_cell = f"{L.VALUE_COL}{L.INPUT_FIRST_ROW}"  # A: a constant, read by every program
    for k, (saved, _what) in enumerate(MISSPELT):
        for where in ((sheet, cell), (L.INPUTS_SHEET, input_cell)):
            path = forge(built, tmp_path / f"misspelt{k}-{where[0]}.xlsx", *where, saved)
            report = verifier.verify(path)
            found = {(f.kind, f.sheet, f.cell) for f in report.findings}
            assert ("number-syntax", *where) in found, (saved, where, report.findings[:3])
            assert report.status != 0


# --- a cell or a zip entry twice --------------------------------------------------------------


def _built(tmp_path):
    path = tmp_path / "built.xlsx"
    text = template_path("ada_county_1978.toml").read_text(encoding="utf-8")
    build_workbook(parse_scenario(text, "ada.toml"), 50).save(path)
    return path


def test_a_cell_written_twice_is_a_finding_whichever_copy_comes_first(tmp_path, verifier):
    built = _built(tmp_path)
    sheet, cell = L.BID_TOTAL_REF
    index = openpyxl.load_workbook(built).sheetnames.index(sheet) + 1
    part = f"xl/worksheets/sheet{index}.xml"
    for forged_first in (True, False):

        def edit(name: str, data: bytes, forged_first=forged_first) -> bytes:
            if name != part:
                return data
            text = data.decode()
            start = text.index(f'<c r="{cell}"')
            end = text.index("</c>", start) + len("</c>")
            honest = text[start:end]
            forged = re.sub(r"<v>[^<]*</v>", "<v>1.0</v>", honest)
            pair = forged + honest if forged_first else honest + forged
            return (text[:start] + pair + text[end:]).encode()

        path = _with_parts(built, tmp_path / f"twice-{forged_first}.xlsx", {}, edit)
        report = verifier.verify(path)
        found = {(f.kind, f.sheet, f.cell) for f in report.findings}
        assert ("cell-twice", sheet, cell) in found, report.findings[:3]
        assert report.status != 0


@pytest.mark.parametrize(
    ("part", "element", "forged"),
    [
        # a second list of merged ranges: openpyxl reads one, LibreOffice merges both (a merge
        # over trials hides their numbers)
        (
            "xl/worksheets/sheet9.xml",
            "mergeCells",
            '<mergeCells count="1"><mergeCell ref="B15:C16"/></mergeCells>',
        ),
        # a second list of defined names: one program's TPCOST is not another's
        (
            "xl/workbook.xml",
            "definedNames",
            '<definedNames><definedName name="TPCOST">1</definedName></definedNames>',
        ),
        # a second list of cell formats
        ("xl/styles.xml", "cellXfs", '<cellXfs count="1"><xf numFmtId="0"/></cellXfs>'),
    ],
    ids=["merged-ranges", "defined-names", "cell-formats"],
)
def test_an_element_written_twice_that_programs_read_differently_is_refused(
    tmp_path, verifier, part, element, forged
):
    built = _built(tmp_path)
    anchor = {
        "mergeCells": "</sheetData>",
        "definedNames": "</sheets>",
        "cellXfs": "</cellStyleXfs>",
    }

    def edit(name: str, data: bytes) -> bytes:
        if name != part:
            return data
        text = data.decode()
        assert f"<{element}" in text and anchor[element] in text  # the honest one, then ours
        return text.replace(anchor[element], anchor[element] + forged, 1).encode()

    path = _with_parts(built, tmp_path / f"{element}-twice.xlsx", {}, edit)
    report = verifier.verify(path)
    assert report.status == 2, report.findings[:3]
    assert f"{part} has two <{element}> elements" in report.refused


def test_a_zip_entry_twice_is_refused_whichever_copy_comes_first(tmp_path, verifier):
    built = _built(tmp_path)
    part = "xl/worksheets/sheet1.xml"
    with zipfile.ZipFile(built) as zf:
        entries = [(info, zf.read(info.filename)) for info in zf.infolist()]
    for forged_first in (True, False):
        path = tmp_path / f"entries-{forged_first}.xlsx"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # zipfile: "Duplicate name"
            with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
                for info, data in entries:
                    forged = data.replace(b"Ada County", b"Elsewhere County")
                    copies = [forged, data] if forged_first else [data, forged]
                    for copy in copies if info.filename == part else [data]:
                        zf.writestr(info.filename, copy)
        report = verifier.verify(path)
        assert report.status == 2 and "two entries named xl/worksheets/sheet1.xml" in (
            report.refused or ""
        ), report.refused


# --- a value its rule refuses, anywhere the workbook is typed in (issue 39, item 1) ----------

REFUSED = [
    ("cost year in Roman numerals", L.PRICING, L.bid_meta_cell("cost year"), "MCMLXXVIII"),
    ("cost year not whole", L.PRICING, L.bid_meta_cell("cost year"), 1978.5),
    ("a bid date in words", L.PRICING, L.bid_meta_cell("date"), "soon"),
    ("a line break in the estimator's name", L.PRICING, L.bid_meta_cell("estimator"), "A.\nB."),
    ("U+007F in the notes", L.PRICING, L.bid_meta_cell("notes"), "see\x7fhere"),
    ("U+007F in the firm's name", L.PRICING, L.detail_cell("firm"), "Firm\x7f"),
]


def test_a_refused_value_is_a_finding_at_its_cell_never_exit_0(tmp_path, verifier):
    # each once gave no finding, the note "numbers not checked", and exit 0, while every saved
    # total could be forged
    built = _built(tmp_path)
    for k, (what, sheet, cell, value) in enumerate(REFUSED):
        wb = openpyxl.load_workbook(built)
        wb[sheet][cell].value = value
        path = tmp_path / f"refused{k}.xlsx"
        wb.save(path)
        report = verifier.verify(path)
        found = {(f.sheet, f.cell) for f in report.findings if f.kind.startswith("input-")}
        assert (sheet, cell) in found, (what, report.findings[:3])
        assert report.status == 1, what


def test_an_undated_bid_s_saved_dates_are_checked_against_the_file_s_own(tmp_path, verifier):
    # dated the day it is opened (TODAY()), its saved date was skipped: moved a year on, unseen
    built = _built(tmp_path)
    assert verifier.verify(built).status == 0
    date_cell, until_cell = (L.CLIENT_HEAD_CELLS[k] for k in ("date", "valid until"))
    today = to_excel(datetime.datetime.combine(datetime.date.today(), datetime.time()))
    created = openpyxl.load_workbook(built).properties.created
    made = float(int(to_excel(created)))
    forgeries = {
        "a year on": (date_cell, repr(today + 365.0), {date_cell, until_cell}),
        "before the file was made": (date_cell, repr(made - 400.0), {date_cell, until_cell}),
        "a part of a day": (date_cell, repr(today + 0.5), {date_cell, until_cell}),
        "valid a year longer": (until_cell, repr(today + VALID_DAYS + 365.0), {until_cell}),
    }
    for what, (cell, saved, cells) in forgeries.items():
        path = forge(built, tmp_path / f"undated-{cell}-{saved}.xlsx", L.BID, cell, saved)
        report = verifier.verify(path)
        found = {f.cell for f in report.findings if f.sheet == L.BID}
        assert found == cells, (what, report.findings[:3])


# --- beside a refused value, the numbers are still compared (issue 39, item 1) --------------

WORDS_REFUSED = [
    ("U+007F in the project's name", L.bid_meta_cell("project"), "Ada&#127;"),
    ("the cost year in Roman numerals", L.bid_meta_cell("cost year"), "MCMLXXVIII"),
]


@SAVED_GROUP
@pytest.mark.libreoffice
@pytest.mark.parametrize(
    ("what", "cell", "value"), WORDS_REFUSED, ids=[w for w, *_ in WORDS_REFUSED]
)
def test_beside_a_refused_value_the_numbers_are_still_compared(
    tmp_path, saved_small, verifier, what, cell, value
):
    # once: "numbers not checked: the inputs are not all valid numbers", while every saved
    # total was forged; the refused value changes no number, so each forged total is found
    refused = forge(saved_small, tmp_path / "refused.xlsx", L.PRICING, cell, value, "str")
    forged = forge(refused, tmp_path / "forged.xlsx", *L.OUTPUT_REFS["TPCOST"], "99999")
    forged = forge(forged, tmp_path / "forged2.xlsx", *L.BID_PAYABLE_REF, "1")
    report = verifier.verify(forged)
    assert report.status == 1
    assert (report.findings[0].sheet, report.findings[0].cell) == (L.PRICING, cell), what
    stale = {(f.sheet, f.cell) for f in report.findings if f.kind == "stale-values"}
    assert {L.OUTPUT_REFS["TPCOST"], L.BID_PAYABLE_REF} <= stale, (what, report.findings[:4])
    assert any("each refused value replaced by the generator's" in n for n in report.notes)
    assert not any(n.startswith("numbers not checked") for n in report.notes)


@SAVED_GROUP
@pytest.mark.libreoffice
def test_a_refused_number_is_named_first_and_its_consequences_counted(
    tmp_path, saved_small, verifier
):
    # an area of -5 m²: the file's formulas compute something, the reference refuses it; the
    # cause is the first finding, at its cell, in estimate's words, and the thousands of
    # values that follow from it one count, not a screen of stale cells hiding the cause
    cell = f"{L.VALUE_COL}{L.input_row(0)}"
    forged = forge(saved_small, tmp_path / "area.xlsx", L.INPUTS_SHEET, cell, "-5")
    report = verifier.verify(forged)
    first, *rest = report.findings
    assert (first.kind, first.sheet, first.cell) == ("input-range", L.INPUTS_SHEET, cell)
    assert first.expected == "must be > 0"
    counted = [f for f in rest if f.kind == "refused-consequences"]
    assert len(counted) == 1 and not any(f.kind == "stale-values" for f in rest), rest[:3]
    assert int(counted[0].found.split()[0].replace(",", "")) > 1000
    assert any(n.endswith("A by its default 9.065e+08 ± 1e+08") for n in report.notes)
