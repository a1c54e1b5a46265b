"""Bounds that hold: verify counts the cells a reader makes, refuses a file past the limits with
the limit named, and recomputes a file with findings only within its engine's limit."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import openpyxl
import pytest

from photocost.boundary import untrusted
from photocost.boundary.untrusted import MAX_CELLS, MAX_FORMULAS, inspect_untrusted
from photocost.verify import verifier as verifier_module
from photocost.verify.engines import RECOMPUTE_LIMITS
from photocost.verify.numbers import stage as numbers_stage
from photocost.verify.report import LISTED_PER_KIND, report_text
from photocost.verify.structure.audit import audit
from photocost.workbook import layout as L

from ..conftest import run
from ..harness import require_libreoffice, tamper
from ..tamper_catalogue import setter
from ..verify.test_verify import _sheet, minimal_parts
from ..verify.test_verify_trust import _with_parts


def _book(rows: str) -> bytes:
    """A one-sheet package of ``rows``: enough for the checks before any parsing."""
    return minimal_parts(_sheet(rows))


def _rows(cells: int, per_row: int = 100, cell: str = "<c><v>{}</v></c>") -> str:
    """``cells`` cells written without an ``r`` (readers place each after the one before),
    each its own number (a sheet of one repeated cell would be refused as a zip bomb)."""
    chunks = [cell.format(i) for i in range(cells)]
    return "".join(
        "<row>" + "".join(chunks[at : at + per_row]) + "</row>" for at in range(0, cells, per_row)
    )


def test_the_census_counts_where_readers_put_cells_and_what_arrays_fill(tmp_path):
    path = tmp_path / "counted.xlsx"
    # 3 cells without r, then an array formula over B1:B1000 (its first cell written) and a
    # LibreOffice-style array over C1:C3 whose every cell is written: 997 + 999 + 0 filled
    rows = (
        "<row><c><v>1</v></c><c><v>2</v></c><c><v>3</v></c></row>"
        '<row r="5"><c r="B5"><f t="array" ref="B5:B1004">A1*2</f></c>'
        '<c r="C5"><f t="array" ref="C5:C7">A1*3</f><v>3</v></c></row>'
        '<row r="6"><c r="C6"><v>3</v></c></row><row r="7"><c r="C7"><v>3</v></c></row>'
    )
    path.write_bytes(_book(rows))
    census = inspect_untrusted(path).census
    assert (census.cells, census.formulas) == (3 + 2 + 2, 2)
    assert census.arrays == 999  # B6:B1004; C6 and C7 are written, not filled
    assert census.computed == 7 + 999


@pytest.mark.parametrize(
    ("rows", "words"),
    [
        (_rows(MAX_CELLS + 1), f"more than {MAX_CELLS:,} cells"),
        (
            _rows(MAX_FORMULAS + 1, cell="<c><f>1+{}</f></c>"),
            f"more than {MAX_FORMULAS:,} formulas",
        ),
    ],
    ids=["cells without r past the cell limit", "formulas past the formula limit"],
)
def test_a_file_past_the_limits_is_refused_as_too_large_with_the_limit(tmp_path, rows, words):
    path = tmp_path / "large.xlsx"
    path.write_bytes(_book(rows))
    before = path.read_bytes()
    report = verifier_module.verify_workbook(path)
    assert report.status == 2 and words in report.refused and "too large" in report.refused
    assert path.read_bytes() == before
    result = run("verify", str(path))
    assert result.exit_code == 2 and words in result.output and "Traceback" not in result.output


def test_a_file_at_the_limits_is_read(tmp_path):
    path = tmp_path / "at.xlsx"
    path.write_bytes(
        _book(_rows(MAX_CELLS - MAX_FORMULAS) + _rows(MAX_FORMULAS, cell="<c><f>{}</f></c>"))
    )
    census = inspect_untrusted(path).census
    assert (census.cells, census.formulas) == (MAX_CELLS, MAX_FORMULAS)


@pytest.mark.libreoffice
def test_the_largest_templates_saved_by_libreoffice_are_read_and_verify_clean(tmp_path, verifier):
    # LibreOffice writes every trial cell: the templates with the most cells (a firm's
    # record, the risk distributions), at the default 1,000 trials, still verify clean
    require_libreoffice()
    from photocost.boundary.recalc import libreoffice_recalculate
    from photocost.project.scenario import load_scenario
    from photocost.workbook.build import write_workbook

    from ..conftest import template_path

    built = [
        write_workbook(
            load_scenario(template_path(name)), tmp_path / name.replace(".toml", ".xlsx")
        )
        for name in ("ada_county_calibrated.toml", "ada_county_risk.toml")
    ]
    for path in libreoffice_recalculate(built, tmp_path / "saved"):
        census = inspect_untrusted(path).census
        assert census.cells > 120_000  # every trial cell written
        assert census.cells <= MAX_CELLS and census.computed <= RECOMPUTE_LIMITS["libreoffice"]
        report = verifier.verify(path)
        assert report.status == 0, [f.message for f in report.findings]


def _cells_added(path: Path, count: int) -> Path:
    def change(wb):
        for i in range(count):
            wb["Model"].cell(300 + i, 30).value = i + 0.5

    return tamper(path, change)


def _soffice(monkeypatch, found: str | None) -> None:
    """LibreOffice installed at ``found``, or not (None), wherever verify asks."""
    for module in (verifier_module, numbers_stage):
        monkeypatch.setattr(module, "find_soffice", lambda: found)


def test_a_file_with_findings_past_the_recompute_limit_keeps_its_findings(
    copy, monkeypatch, verifier
):
    _cells_added(copy, 3)
    monkeypatch.setitem(RECOMPUTE_LIMITS, "libreoffice", 1_000)
    _soffice(monkeypatch, "/usr/bin/soffice")
    report = verifier.verify(copy)
    assert report.status == 1 and report.engines == ()
    assert any("more than the 1,000 libreoffice recomputes" in note for note in report.notes)
    assert {f.kind for f in report.findings} == {"cell-added"}


def test_without_libreoffice_a_file_with_findings_is_not_recomputed_and_says_so(
    copy, monkeypatch, verifier
):
    _cells_added(copy, 1)
    _soffice(monkeypatch, None)
    report = verifier.verify(copy)
    assert report.status == 1 and report.engines == ()
    assert "LibreOffice" in report.notes[-1] and "--engine formulas" in report.notes[-1]


@pytest.mark.libreoffice
def test_a_file_with_findings_is_recomputed_by_libreoffice(small_copy, verifier):
    require_libreoffice()
    path = tamper(small_copy, lambda wb: wb["Model"].__setitem__("F5", "=7500*SD*AE"))
    report = verifier.verify(path)
    assert report.engines == ("libreoffice",)
    assert ("numbers", "Model", "F5") in {(f.kind, f.sheet, f.cell) for f in report.findings}


def test_the_text_report_lists_a_kind_s_findings_up_to_a_cap_and_json_all(
    copy, verifier, monkeypatch
):
    _soffice(monkeypatch, None)  # the audit is the point
    _cells_added(copy, LISTED_PER_KIND + 7)
    report = verifier.verify(copy)
    text = report_text(report)
    assert text.count("a cell the generator leaves empty holds something") == LISTED_PER_KIND
    assert "… and 7 more cell-added findings (--json lists all)" in text
    listed = json.loads(json.dumps(report.to_json()))["findings"]
    assert sum(f["kind"] == "cell-added" for f in listed) == LISTED_PER_KIND + 7


def test_the_audit_reads_the_file_without_making_cells(copy, verifier):
    found = openpyxl.load_workbook(copy)
    before = {ws.title: len(ws._cells) for ws in found.worksheets}
    audit(found, verifier.expected)
    assert {ws.title: len(ws._cells) for ws in found.worksheets} == before


def test_the_limits_are_one_table(monkeypatch, tmp_path):
    # the refusal reads the limit where it is written: lowering it refuses a small file
    monkeypatch.setattr(untrusted, "MAX_CELLS", 10)
    path = tmp_path / "eleven.xlsx"
    path.write_bytes(_book(_rows(11)))
    assert "more than 10 cells" in verifier_module.verify_workbook(path).refused


def test_a_folder_with_formulas_nested_beyond_any_limit_is_reported_whole(tmp_path, copy):
    # 130 parentheses or 2,000 unary minus signs once raised RecursionError: a traceback, and
    # the folder's run stopped with no report; now each is a finding at its cell and every
    # file of the folder is in the report and the JUnit file
    folder = tmp_path / "returned"
    folder.mkdir()
    shutil.copy(copy, folder / "a_clean.xlsx")
    deep = {
        "b_parentheses.xlsx": "=" + "(" * 130 + "75000*SD*AE" + ")" * 130,
        "c_minus.xlsx": "=" + "-" * 2000 + "75000*SD*AE",
    }
    for name, formula in deep.items():
        shutil.copy(tamper(copy, setter(L.MODEL, "F5", formula)), folder / name)
    junit = tmp_path / "report.xml"
    result = run("verify", str(folder), "--junit", str(junit))
    assert result.exception is None or isinstance(result.exception, SystemExit), result.output
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output
    for name in deep:
        assert f"{name}: FINDINGS" in result.output
        assert "Model!F5" in result.output.split(f"{name}: FINDINGS")[1][:400]
    assert "a_clean.xlsx: OK" in result.output
    assert junit.read_text(encoding="utf-8").count("<testcase") == 3


@pytest.mark.parametrize(
    ("element", "holder"), [("mergeCell", "mergeCells"), ("hyperlink", "hyperlinks")]
)
def test_a_range_over_the_whole_sheet_is_refused_before_a_reader_makes_its_cells(
    tmp_path, copy, element, holder
):
    # a reader makes a cell for each cell of a merged range or a hyperlink: one over the
    # whole Trials sheet (17 billion cells) hung verify in openpyxl; now the check refuses it
    # with the limit named, in seconds, and the file is not changed
    import time

    trials = "xl/worksheets/sheet9.xml"
    assert openpyxl.load_workbook(copy, read_only=True).sheetnames[8] == L.TRIALS
    huge = f'<{holder}><{element} ref="A1:XFD1048576"/></{holder}>'.encode()

    def edit(name: str, data: bytes) -> bytes:
        return data.replace(b"</sheetData>", b"</sheetData>" + huge, 1) if name == trials else data

    path = _with_parts(copy, tmp_path / "huge.xlsx", {}, edit)
    before = path.read_bytes()
    start = time.perf_counter()
    result = run("verify", str(path))
    assert time.perf_counter() - start < 30
    assert result.exit_code == 2 and "Traceback" not in result.output, result.output
    assert f"over more than {MAX_CELLS:,} cells (A1:XFD1048576" in result.output
    assert path.read_bytes() == before
