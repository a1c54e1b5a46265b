"""``photocost verify``: every tamper kind found at its exact cell; the file never written."""

from __future__ import annotations

import io
import json
import re
import shutil
import time
import tracemalloc
import zipfile
from pathlib import Path

import openpyxl
import pytest

from photocost.boundary.open_workbook import load_untrusted, workbook_from_bytes
from photocost.boundary.untrusted import WorkbookRefused, read_untrusted
from photocost.core.catalogue import INPUT_SYMBOLS, OUTPUTS
from photocost.verify.structure.audit import audit, trials_of
from photocost.verify.verifier import verify_workbook
from photocost.workbook import layout as L
from photocost.workbook.counted import counted_percentile

from ..conftest import SAVED_GROUP, run
from ..harness import require_libreoffice, tamper
from ..lo_edit import libreoffice_edit
from ..tamper_catalogue import TPHC_ROW


@pytest.fixture
def verified(verifier):
    """Verify, and check that the file's bytes are exactly what they were."""

    def verify(path: Path, engine: str = "auto"):
        before = path.read_bytes()
        report = verifier.verify(path) if engine == "auto" else verify_workbook(path, engine)
        assert path.read_bytes() == before, "verification changed the file"
        return report

    return verify


@pytest.fixture
def audited(verifier):
    """The structure audit alone (no recomputation), for tests about what the audit finds."""

    def audit_only(path: Path) -> set[tuple[str, str, str]]:
        before = path.read_bytes()
        found = workbook_from_bytes(before)
        findings = audit(found, verifier.expected_for(trials_of(found)))
        assert path.read_bytes() == before
        return {(f.kind, f.sheet, f.cell) for f in findings}

    return audit_only


def kinds_at(report) -> set[tuple[str, str, str]]:
    return {(f.kind, f.sheet, f.cell) for f in report.findings}


def row_of(symbol: str) -> int:
    return L.input_row(INPUT_SYMBOLS.index(symbol))


def test_a_fresh_workbook_is_clean(copy, verified):
    report = verified(copy)
    assert report.status == 0, [f.message for f in report.findings]
    assert report.largest_difference <= 1e-9
    assert set(report.differences) >= {"TPCOST", "sigma of TPCOST", "share of ROP"}


@pytest.mark.parametrize(
    ("change", "kind", "sheet", "cell"),
    [
        # TPHC ([5]) replaced by its value
        (lambda wb: wb["Model"].__setitem__("F10", 13809.37), "formula-constant", "Model", "F10"),
        # a changed coefficient, and a changed operator, in H ([3])
        (lambda wb: wb["Model"].__setitem__("F5", "=7500*SD*AE"), "formula-changed", "Model", "F5"),
        (
            lambda wb: wb["Model"].__setitem__("F5", "=75000*SD/AE"),
            "formula-changed",
            "Model",
            "F5",
        ),
        # H pointing at another cell than SD
        (
            lambda wb: wb["Model"].__setitem__("F5", "=75000*Inputs!E9*AE"),
            "formula-retargeted",
            "Model",
            "F5",
        ),
        # a re-evaluation of the error routine changed
        (
            lambda wb: wb["Uncertainty"].__setitem__(
                f"{L.REEVAL_COLUMNS['H']}{L.unc_row(1)}", "=75000*SD*AE"
            ),
            "formula-retargeted",
            "Uncertainty",
            f"{L.REEVAL_COLUMNS['H']}{L.unc_row(1)}",
        ),
    ],
)
def test_formula_tampering(copy, audited, change, kind, sheet, cell):
    assert (kind, sheet, cell) in audited(tamper(copy, change))


@pytest.mark.libreoffice
def test_changed_formula_also_fails_the_numbers(small_copy, verified):
    # a file with findings: LibreOffice recomputes its own formulas
    require_libreoffice()
    report = verified(tamper(small_copy, lambda wb: wb["Model"].__setitem__("F5", "=7500*SD*AE")))
    numbers = {f.cell for f in report.findings if f.kind == "numbers" and f.sheet == "Model"}
    assert "F5" in numbers and "F36" in numbers  # H and TPCOST recomputed wrong
    assert report.differences["H"] == pytest.approx(0.9)


def test_deleted_and_retargeted_names(copy):
    def change(wb):
        del wb.defined_names["SD"]
        wb.defined_names["AE"].attr_text = "Inputs!$E$9"

    findings = {(f.kind, f.what) for f in audit(load_untrusted(tamper(copy, change)))}
    assert ("name-missing", "name SD") in findings
    assert ("name-retargeted", "name AE") in findings


def test_renamed_sheet(copy, verified):
    report = verified(tamper(copy, lambda wb: setattr(wb["Checks"], "title", "Checks2")))
    assert ("sheet-missing", "Checks", "") in kinds_at(report)
    assert "Checks2" in report.findings[0].message


def test_inserted_rows(copy, verified):
    report = verified(tamper(copy, lambda wb: wb["Model"].insert_rows(TPHC_ROW)))
    # [5] TPHC's row moved down
    assert ("cells-moved", "Model", f"A{TPHC_ROW}") in kinds_at(report)
    assert f"row {TPHC_ROW + 1}" in report.findings[0].message


def test_deleted_rows(copy, verified):
    report = verified(tamper(copy, lambda wb: wb["Inputs"].delete_rows(7)))
    assert ("cells-moved", "Inputs", "A7") in kinds_at(report)  # SD's row was deleted


@pytest.mark.parametrize(
    ("content", "kind"),
    [("big", "input-text"), (None, "input-text"), ("=1+1", "input-formula"), (-5.0, "input-range")],
)
def test_input_cells(copy, content, kind, verified):
    cell = f"{L.VALUE_COL}{row_of('CCP')}"
    report = verified(tamper(copy, lambda wb: wb["Inputs"].__setitem__(cell, content)))
    assert (kind, "Inputs", cell) in kinds_at(report)


def test_fraction_outside_its_range(copy, verified):
    cell = f"{L.VALUE_COL}{row_of('PPT')}"
    report = verified(tamper(copy, lambda wb: wb["Inputs"].__setitem__(cell, 1.5)))
    assert ("input-range", "Inputs", cell) in kinds_at(report)
    finding = next(f for f in report.findings if f.kind == "input-range")
    assert "between 0 and 1" in finding.message and "1.5" in finding.message


def test_manual_calculation(copy, audited):
    change = lambda wb: setattr(wb.calculation, "calcMode", "manual")  # noqa: E731
    assert ("calc-manual", "", "") in audited(tamper(copy, change))


@SAVED_GROUP
@pytest.mark.libreoffice
def test_a_workbook_saved_by_libreoffice_is_clean(saved_by_libreoffice, tmp_path, verified):
    path = tmp_path / "saved.xlsx"
    shutil.copyfile(saved_by_libreoffice["ada"], path)
    report = verified(path)
    assert report.status == 0, [f.message for f in report.findings]
    assert not any("no values are saved" in n for n in report.notes)


@SAVED_GROUP
@pytest.mark.libreoffice
def test_stale_saved_values(saved_by_libreoffice, tmp_path, verified, monkeypatch):
    # the area is changed in the file's XML, as a tool that does not recalculate would do;
    # the flight plan still holds the old area's figures (its own editable cells): the
    # reference gives their values too, without formulas
    import photocost.boundary.recalc as recalc

    monkeypatch.setattr(recalc.FormulasEngine, "__init__", None)  # never called here
    path = tmp_path / "stale.xlsx"
    with zipfile.ZipFile(saved_by_libreoffice["ada"]) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "xl/worksheets/sheet1.xml":  # the Inputs sheet
                text = data.decode()
                text, count = re.subn(
                    r'(<c r="E5"[^>]*><v>)[^<]*(</v>)', r"\g<1>1000000000\2", text
                )
                assert count == 1
                data = text.encode()
            dst.writestr(item, data)
    report = verified(path)
    assert ("stale-values", "Model", "F36") in kinds_at(report)  # TPCOST as saved is stale
    assert not [f for f in report.findings if f.kind == "numbers"]  # the formulas are right


@pytest.mark.libreoffice
def test_tampering_done_in_libreoffice_itself(built_small, tmp_path, audited):
    require_libreoffice()
    path = libreoffice_edit(built_small, tmp_path / "lo.xlsx", "Model", "F10", "13809")
    assert ("formula-constant", "Model", "F10") in audited(path)


@pytest.mark.libreoffice
def test_engine_libreoffice(small_copy, verified):
    # --engine both: test_verify_trust, which sees each engine recompute the file itself
    report = verified(small_copy, "libreoffice")
    assert report.status == 0, [f.message for f in report.findings]
    assert report.engines == ("libreoffice",)


# ---- hostile files -----------------------------------------------------------------------


def minimal_parts(extra: dict[str, bytes]) -> bytes:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("[Content_Types].xml", '<?xml version="1.0"?><Types/>')
        zf.writestr("xl/workbook.xml", '<?xml version="1.0"?><workbook/>')
        for name, data in extra.items():
            zf.writestr(name, data)
    return buffer.getvalue()


def refused_quickly(path: Path, words: str) -> None:
    before = path.read_bytes()
    tracemalloc.start()
    start = time.perf_counter()
    report = verify_workbook(path)
    elapsed = time.perf_counter() - start
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert report.status == 2 and words in report.refused, report.refused
    assert elapsed < 5 and peak < 30_000_000, (elapsed, peak)
    assert path.read_bytes() == before
    result = run("verify", path)
    assert result.exit_code == 2 and words in result.output


def test_not_a_workbook(tmp_path):
    path = tmp_path / "notes.xlsx"
    path.write_text("just some text")
    refused_quickly(path, "not an .xlsx workbook")


def test_zip_bomb(tmp_path):
    path = tmp_path / "bomb.xlsx"
    path.write_bytes(minimal_parts({"xl/media/zeros.bin": bytes(60_000_000)}))
    assert path.stat().st_size < 200_000
    refused_quickly(path, "zip bomb")


def test_too_many_bytes_unpacked(tmp_path, monkeypatch):
    import photocost.boundary.untrusted as safety

    monkeypatch.setattr(safety, "MAX_UNPACKED_BYTES", 10_000)
    path = tmp_path / "large.xlsx"
    path.write_bytes(minimal_parts({"xl/a.bin": bytes(20_000)}))
    refused_quickly(path, "unpacks to 20,")


def test_entity_bomb(tmp_path, built):
    entities = "".join(
        f'<!ENTITY lol{i} "{(f"&lol{i - 1};" if i else "&lol;") * 10}">' for i in range(9)
    )
    laughs = f'<?xml version="1.0"?><!DOCTYPE lolz [<!ENTITY lol "lol">{entities}]>'
    laughs += "<workbook>&lol8;</workbook>"
    path = tmp_path / "laughs.xlsx"
    with zipfile.ZipFile(built["ada"]) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = laughs.encode() if item.filename == "xl/workbook.xml" else src.read(item)
            dst.writestr(item, data)
    refused_quickly(path, "entities or a DTD")


@pytest.mark.parametrize(
    "head, body, said",
    [
        ('<!DOCTYPE workbook SYSTEM "http://example.invalid/x.dtd">', "", "entities or a DTD"),
        ("<!DOCTYPE workbook>", "", "entities or a DTD"),
        ("", "&undeclared;", "not well-formed XML"),
        ("", "<x:sheets/>", "not well-formed XML"),  # a prefix no namespace is bound to
    ],
    ids=["external DTD", "empty DTD", "undeclared entity", "unbound prefix"],
)
def test_what_the_xml_parser_forbids(tmp_path, built, head, body, said):
    # the checks parse with expat itself, with what defusedxml forbids forbidden
    text = f'<?xml version="1.0"?>{head}<workbook>{body}</workbook>'
    path = tmp_path / "dtd.xlsx"
    with zipfile.ZipFile(built["ada"]) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            data = text.encode() if item.filename == "xl/workbook.xml" else src.read(item)
            dst.writestr(item, data)
    refused_quickly(path, said)


@pytest.mark.parametrize("suffix", [".xlsx", ".xlsm"])
def test_macro_enabled(tmp_path, built, suffix):
    # in an .xlsx a VBA project is refused; an .xlsm's is audited, and this one is not one
    path = tmp_path / f"macros{suffix}"
    with zipfile.ZipFile(built["ada"]) as src, zipfile.ZipFile(path, "w") as dst:
        for item in src.infolist():
            dst.writestr(item, src.read(item))
        dst.writestr("xl/vbaProject.bin", b"\xd0\xcf\x11\xe0 not really VBA")
    if suffix == ".xlsx":
        refused_quickly(path, "macro-enabled")
        return
    report = verify_workbook(path)
    assert report.status == 1 and "numbers not checked" in report.notes[-1]
    assert [f.what for f in report.findings if f.kind == "macro-content"] == [
        "xl/vbaProject.bin: not an OLE compound file"
    ]


def test_read_untrusted_raises_a_value_error(tmp_path):
    path = tmp_path / "x.xlsx"
    path.write_bytes(b"PK\x03\x04 broken")
    with pytest.raises(WorkbookRefused) as caught:
        read_untrusted(path)
    assert isinstance(caught.value, ValueError)


# ---- the command line --------------------------------------------------------------------


def test_cli_json_and_exit_status(copy):
    result = run("verify", copy, "--json")
    assert result.exit_code == 0
    data = json.loads(result.output)
    assert data["status"] == "ok" and data["findings"] == []
    cell = f"{L.VALUE_COL}{row_of('PPT')}"
    tamper(copy, lambda wb: wb["Inputs"].__setitem__(cell, 1.5))
    result = run("verify", copy, "--json")
    assert result.exit_code == 1
    data = json.loads(result.output)
    first = data["findings"][0]
    assert (first["kind"], first["sheet"], first["cell"]) == ("input-range", "Inputs", cell)


def test_cli_folder_summary_and_junit(tmp_path, built):
    folder = tmp_path / "jobs"
    folder.mkdir()
    for name in ("a", "b"):
        shutil.copyfile(built["ada"], folder / f"{name}.xlsx")
    tamper(folder / "b.xlsx", lambda wb: wb["Inputs"].__setitem__("E5", -1.0))
    (folder / "c.xlsx").write_text("not a workbook")
    before = {p.name: p.read_bytes() for p in folder.iterdir()}
    junit = tmp_path / "report.xml"
    result = run("verify", folder, "--junit", junit)
    assert result.exit_code == 2  # one file refused
    assert "3 files: 1 OK, 1 with findings, 1 refused" in result.output
    assert {p.name: p.read_bytes() for p in folder.iterdir()} == before
    xml = junit.read_text()
    assert 'tests="3"' in xml and 'failures="1"' in xml and 'errors="1"' in xml


def test_junit_never_replaces_the_workbook_or_a_file_without_force(copy, tmp_path):
    before = copy.read_bytes()
    result = run("verify", copy, "--junit", copy)
    assert result.exit_code == 2 and "is an input of this run" in result.output
    assert copy.read_bytes() == before
    result = run("verify", copy, "--junit", copy, "--force")  # not even with --force
    assert result.exit_code == 2 and copy.read_bytes() == before
    other = tmp_path / "notes.xml"
    other.write_text("somebody's file")
    result = run("verify", copy, "--junit", other)
    assert result.exit_code == 2 and "--force" in result.output
    assert other.read_text() == "somebody's file"


def _array_edit(sheet: str, cell: str, old: str, new: str):
    """A change to one array formula's text (its range kept), as a careful tamperer would."""
    from openpyxl.worksheet.formula import ArrayFormula

    def change(wb):
        formula = wb[sheet][cell].value
        assert old in formula.text
        wb[sheet][cell] = ArrayFormula(formula.ref, formula.text.replace(old, new, 1))

    return change


U_A = f"{openpyxl.utils.get_column_letter(L.UNIFORM_FIRST_COL)}{L.TRIAL_FIRST_ROW}"
NPPC_COL = openpyxl.utils.get_column_letter(
    L.TRIAL_OUTPUT_FIRST_COL + [s.symbol for s in OUTPUTS].index("NPPC")
)


@pytest.mark.parametrize(
    ("change", "kind", "sheet", "cell"),
    [
        # a generator constant, and a trial's equation [4]
        (_array_edit(L.TRIALS, U_A, "2499997", "2499996"), "formula-changed", L.TRIALS, U_A),
        (
            _array_edit(L.TRIALS, f"{NPPC_COL}{L.TRIAL_FIRST_ROW}", "3*", "2*"),
            "formula-changed",
            L.TRIALS,
            f"{NPPC_COL}{L.TRIAL_FIRST_ROW}",
        ),
        # the seed as text, a seed out of range, a trial count that is not the trials'
        (lambda wb: wb[L.RISK].__setitem__("B4", "seven"), "input-text", L.RISK, "B4"),
        (lambda wb: wb[L.RISK].__setitem__("B4", -3), "input-range", L.RISK, "B4"),
        (lambda wb: wb[L.RISK].__setitem__("B5", 5000), "trials-changed", L.RISK, "B5"),
        # the P80 of the trials, and the bid's Monte Carlo contingency
        (
            lambda wb: wb[L.RISK].__setitem__("B14", f"={counted_percentile('0.7')}"),
            "formula-changed",
            L.RISK,
            "B14",
        ),
        (
            lambda wb: wb[L.PRICING].__setitem__(f"F{L.CONTINGENCY_ROW}", 17554),
            "formula-constant",
            L.PRICING,
            f"F{L.CONTINGENCY_ROW}",
        ),
    ],
)
def test_risk_tampering_is_found_at_its_cell(copy, audited, change, kind, sheet, cell):
    assert (kind, sheet, cell) in audited(tamper(copy, change))


@pytest.mark.libreoffice
def test_a_tampered_trial_formula_also_fails_the_risk_numbers(small_copy, verified):
    require_libreoffice()
    path = small_copy
    clean = verified(path)
    assert clean.status == 0, [f.message for f in clean.findings]
    tamper(path, _array_edit(L.TRIALS, f"{NPPC_COL}{L.TRIAL_FIRST_ROW}", "3*", "2*"))
    report = verified(path)
    numbers = {(f.sheet, f.cell) for f in report.findings if f.kind == "numbers"}
    assert (L.RISK, L.risk_stat_cell("P80")) in numbers
    assert L.BID_TOTAL_REF in numbers


SHEET = (
    '<?xml version="1.0"?><worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/'
    'main"><sheetData>{rows}</sheetData></worksheet>'
)


def _deflate_damaged(tmp_path) -> bytes:
    good = minimal_parts({"xl/worksheets/sheet1.xml": SHEET.format(rows="")})
    index = good.index(b"xl/worksheets/sheet1.xml") + len("xl/worksheets/sheet1.xml")
    return good[:index] + bytes(b ^ 0xFF for b in good[index : index + 8]) + good[index + 8 :]


def _sheet(rows: str) -> dict[str, str]:
    return {"xl/worksheets/sheet1.xml": SHEET.format(rows=rows)}


HOSTILE = {
    # one cell at the sheet's last address: a 1 kB file that made openpyxl build 2 GB
    "last cell": (
        _sheet('<row r="1048576"><c r="XFD1048576"/></row>'),
        "beyond 110,000 rows or 256 columns",
    ),
    "row 110,001": (
        _sheet('<row r="110001"><c r="A110001"><v>1</v></c></row>'),
        "beyond 110,000 rows",
    ),
    # rows and cells without an r attribute go one after the one before, as readers place them
    "rows without r past the limit": (
        _sheet('<row r="109999"><c><v>1</v></c></row>' + "<row><c><v>1</v></c></row>" * 2),
        "has a cell at row 110,001 (where its position puts it)",
    ),
    "cells without r past the last column": (
        _sheet('<row r="1">' + "<c><v>1</v></c>" * 257 + "</row>"),
        "has a cell at row 1, column 257 (where its position puts it)",
    ),
    "1,500 sheets": (
        {
            "xl/sheets.xml": "<workbook><sheets>"
            + "".join(f'<sheet name="s{i}" sheetId="{i}"/>' for i in range(1_500))
            + "</sheets></workbook>"
        },
        "more than 100 sheets",
    ),
    "long formula": (
        _sheet('<row r="1"><c r="A1"><f>' + "+".join(map(str, range(3_000))) + "</f></c></row>"),
        "longer than 8,192 characters",
    ),
    "bad XML": ({"xl/worksheets/sheet1.bin.part": "<not xml"}, "is not well-formed XML"),
}


@pytest.mark.parametrize(("parts", "words"), HOSTILE.values(), ids=HOSTILE)
def test_files_beyond_the_bounds_are_refused_before_parsing(tmp_path, parts, words):
    path = tmp_path / "hostile.xlsx"
    path.write_bytes(minimal_parts(parts))
    refused_quickly(path, words)


def test_too_many_shared_strings(tmp_path, monkeypatch):
    import photocost.boundary.untrusted as safety

    monkeypatch.setattr(safety, "MAX_STRINGS", 1_000)  # the mechanism, without 200,000 strings
    strings = "".join(f"<si><t>{i}</t></si>" for i in range(1_001))
    path = tmp_path / "strings.xlsx"
    path.write_bytes(minimal_parts({"xl/sharedStrings.xml": f"<sst>{strings}</sst>"}))
    refused_quickly(path, "more than 1,000 shared strings")


def test_damaged_compressed_data_is_refused(tmp_path):
    path = tmp_path / "damaged.xlsx"
    path.write_bytes(_deflate_damaged(tmp_path))
    refused_quickly(path, "damaged")


def test_a_bad_style_index_is_refused_not_a_traceback(tmp_path, built):
    # a well-formed file whose cell names a style that does not exist: openpyxl's IndexError
    with zipfile.ZipFile(built["ada"]) as src:
        parts = {name: src.read(name) for name in src.namelist()}
    sheet = parts["xl/worksheets/sheet1.xml"].decode()
    parts["xl/worksheets/sheet1.xml"] = sheet.replace(' s="', ' s="9999', 1).encode()
    path = tmp_path / "styles.xlsx"
    with zipfile.ZipFile(path, "w") as out:
        for name, data in parts.items():
            out.writestr(name, data)
    refused_quickly(path, "cannot be read as a workbook")
    result = run("extract", path, "-o", tmp_path / "out.toml")
    assert result.exit_code == 2 and "Traceback" not in result.output


@pytest.mark.parametrize("kind", ["device", "fifo", "symlink to a device"])
def test_only_regular_files_are_read(tmp_path, kind):
    import os

    path = tmp_path / "job.xlsx"
    if kind == "fifo":
        os.mkfifo(path)  # opening it would wait for a writer forever
    elif kind == "symlink to a device":
        path.symlink_to("/dev/zero")
    else:
        path = Path("/dev/zero")
    report = verify_workbook(path)
    assert report.status == 2 and "not a regular file" in report.refused


def test_one_jobs_returned_copies_are_compared_with_one_build(tmp_path, monkeypatch):
    # a folder of one job's copies: the generator's workbook of its scenario is built once,
    # and another job's file is not compared with it
    import photocost.verify.verifier as verifier_module
    from photocost.project.scenario import load_scenario, template_path
    from photocost.workbook.build import build_workbook

    from ..conftest import SCENARIOS

    corridor, brown = (
        load_scenario(SCENARIOS / "us_corridor.toml"),
        load_scenario(template_path("brown_1976.toml")),
    )
    paths = []
    for name, scenario in (("a", corridor), ("b", corridor), ("c", brown), ("d", corridor)):
        build_workbook(scenario, 50).save(tmp_path / f"{name}.xlsx")
        paths.append(tmp_path / f"{name}.xlsx")
    built = []
    real = verifier_module.build_workbook
    monkeypatch.setattr(
        verifier_module,
        "build_workbook",
        lambda s, *a, **k: built.append(s.origin) or real(s, *a, **k),
    )
    reports = verifier_module.Verifier().verify_all(paths)
    assert [r.status for r in reports] == [0, 0, 0, 0], [r.findings[:2] for r in reports]
    assert len(built) == 2  # the corridor once, Brown once
