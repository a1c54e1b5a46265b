"""The allow-list audit: what slipped through before is a finding at its cell; honest re-saves
by LibreOffice and Gnumeric are clean."""

from __future__ import annotations

import io
import re
import shutil
import zipfile
from pathlib import Path

import openpyxl
import pytest
from openpyxl.utils import get_column_letter

from photocost.boundary.open_workbook import workbook_from_bytes
from photocost.boundary.recalc import gnumeric_recalculate, libreoffice_recalculate
from photocost.boundary.untrusted import inspect_untrusted
from photocost.verify.findings import KINDS
from photocost.verify.package.element_audit import WATCHED, audit_elements
from photocost.verify.package.package_audit import audit_parts
from photocost.verify.structure.audit import audit, trials_of
from photocost.verify.verifier import Verifier
from photocost.workbook import layout as L

from ..conftest import FIXTURES, SAVED_GROUP, TESTS
from ..harness import require_gnumeric, require_libreoffice, tamper
from ..lo_edit import libreoffice_type
from ..tamper_catalogue import CATALOGUE, FILE_LEVEL, LO, setter


@pytest.fixture(scope="module")
def expected(verifier):
    return verifier.expected


def found_at(path: Path, expected) -> set[tuple[str, str, str]]:
    before = path.read_bytes()
    findings = audit(workbook_from_bytes(before), expected)
    assert path.read_bytes() == before
    return {(f.kind, f.sheet, f.cell) for f in findings}


@pytest.mark.parametrize("case", CATALOGUE, ids=[t.what for t in CATALOGUE])
def test_every_tamper_of_the_catalogue_is_found_at_its_cell(copy, expected, case):
    assert (case.kind, case.sheet, case.cell) in found_at(tamper(copy, case.change), expected)


def test_the_catalogue_is_the_issue_s_adversarial_set():
    # the first verify issue's 46 tampers and 3 file-level cases, and 40 kinds since
    assert len(CATALOGUE) + len(FILE_LEVEL) >= 46 + 3 + 40
    assert len({t.what for t in CATALOGUE}) == len(CATALOGUE)
    assert len({what for what, _, _ in FILE_LEVEL}) == len(FILE_LEVEL)


def test_each_file_level_case_names_the_test_that_makes_it():
    # a row of the README's table is a claim: the test it names exists and is collected
    source = "".join(path.read_text() for path in TESTS.rglob("test_*.py"))
    for what, kind, test in FILE_LEVEL:
        assert f"def {test}(" in source, (what, test)
        assert kind == "refused" or kind in KINDS, (what, kind)


def test_an_external_link_part_is_a_finding(copy):
    data = io.BytesIO(copy.read_bytes())
    with zipfile.ZipFile(data, "a") as z:
        z.writestr("xl/externalLinks/externalLink1.xml", "<externalLink/>")
    package = zipfile.ZipFile(io.BytesIO(data.getvalue()))
    assert [(f.kind, f.found) for f in audit_parts(package)] == [
        ("external-link", "xl/externalLinks/externalLink1.xml")
    ]


OLE = bytes.fromhex("D0CF11E0A1B11AE1") + bytes(504)


@pytest.mark.parametrize(
    ("parts", "kind", "found"),
    [
        ({"customXml/item1.xml": b"<a/>"}, "unknown-content", "customXml/item1.xml"),
        ({"xl/notes.xml": b"<a/>"}, "unknown-content", "xl/notes.xml"),
        # a legacy drawing (VML): a comment's box shown over the sheet, a form control's
        # button running a macro or its box writing into a cell; no workbook of ours has one
        (
            {
                "xl/drawings/vmlDrawing1.vml": b'<xml xmlns:x="urn:schemas-microsoft-com:office:'
                b'excel"><x:ClientData ObjectType="Button"><x:FmlaMacro>[0]!Run</x:FmlaMacro>'
                b"</x:ClientData></xml>"
            },
            "unknown-content",
            "xl/drawings/vmlDrawing1.vml",
        ),
        ({"xl/media/image1.png": OLE}, "macro-content", "xl/media/image1.png"),  # VBA renamed
        ({"xl/printerSettings/printerSettings1.bin": OLE}, "macro-content", None),
    ],
)
def test_a_part_no_workbook_of_ours_holds_is_a_finding(copy, tmp_path, parts, kind, found):
    package = zipfile.ZipFile(_with_parts(copy, tmp_path / "parts.xlsx", parts))
    assert (kind, found or next(iter(parts))) in {(f.kind, f.found) for f in audit_parts(package)}


def test_what_an_honest_save_adds_is_harmless(copy, tmp_path):
    # Excel's calculation chain, chart styles and colours, a printer's settings, a thumbnail
    parts = {
        "xl/calcChain.xml": b"<calcChain/>",
        "xl/charts/style1.xml": b"<cs/>",
        "xl/charts/colors1.xml": b"<cs/>",
        "xl/printerSettings/printerSettings1.bin": bytes(64),
        "docProps/thumbnail.jpeg": b"\xff\xd8\xff",
    }
    package = zipfile.ZipFile(_with_parts(copy, tmp_path / "honest.xlsx", parts))
    assert audit_parts(package) == []


def test_a_macro_content_type_and_an_outside_relationship_are_findings(copy, tmp_path):
    def edit(name: str, data: bytes) -> bytes:
        if name == "[Content_Types].xml":
            return data.replace(
                b"</Types>",
                b'<Override PartName="/xl/styles2.xml" ContentType="application/vnd.ms-office.'
                b'vbaProject"/></Types>',
            )
        if name == "xl/_rels/workbook.xml.rels":
            return data.replace(
                b"</Relationships>",
                b'<Relationship Id="rIdX" Type="http://schemas.openxmlformats.org/'
                b'officeDocument/2006/relationships/attachedTemplate" '
                b'Target="http://example.invalid/t.dotm" TargetMode="External"/></Relationships>',
            )
        return data

    package = zipfile.ZipFile(_with_parts(copy, tmp_path / "code.xlsx", {}, edit))
    found = {(f.kind, f.found) for f in audit_parts(package)}
    assert ("macro-content", "vbaProject") in found
    assert ("external-link", "http://example.invalid/t.dotm") in found


def test_a_text_box_or_a_series_pointed_elsewhere_is_a_finding(copy, tmp_path, expected):
    from photocost.verify.structure.chart_audit import audit_charts, read_charts

    def edit(name: str, data: bytes) -> bytes:
        if name == "xl/drawings/drawing1.xml":  # a text box, as Excel writes one, over a total
            box = (
                b'<xdr:twoCellAnchor xmlns:xdr="http://schemas.openxmlformats.org/drawingml/2006/'
                b'spreadsheetDrawing"><xdr:sp><xdr:txBody/></xdr:sp></xdr:twoCellAnchor>'
            )
            assert b"</wsDr>" in data
            return data.replace(b"</wsDr>", box + b"</wsDr>")
        if name == "xl/charts/chart1.xml":
            return re.sub(rb"(<(?:\w+:)?f>)[^<]*", rb"\1'Risk'!$A$1:$A$2", data, count=1)
        return data

    drawn = _with_parts(copy, tmp_path / "drawn.xlsx", {}, edit)
    package = zipfile.ZipFile(drawn)
    found = {
        (f.kind, f.what.split(" in ")[0].split(" of ")[0])
        for f in audit_charts(read_charts(package), expected)
    }
    assert ("presentation", "a series") in found
    census = inspect_untrusted(drawn, watch=WATCHED).census  # the text box: not a chart's
    elements = {(f.kind, f.what, f.found) for f in audit_elements(census)}
    assert ("unknown-content", "an element of xl/drawings/drawing1.xml", "sp") in elements
    clean = zipfile.ZipFile(copy)
    assert audit_charts(read_charts(clean), expected) == []


def test_a_conditional_format_in_an_extension_list_is_a_finding(copy, tmp_path):
    # openpyxl does not read <extLst>: an Excel 2010 conditional format hidden there
    ext = (
        b'<extLst><ext uri="{78C0D931-6437-407d-A8EE-F0AAD7539E65}" xmlns:x14="http://schemas.'
        b'microsoft.com/office/spreadsheetml/2009/9/main"><x14:conditionalFormattings>'
        b'<x14:conditionalFormatting><x14:cfRule type="expression"/></x14:conditionalFormatting>'
        b"</x14:conditionalFormattings></ext></extLst></worksheet>"
    )

    def edit(name: str, data: bytes) -> bytes:
        return data.replace(b"</worksheet>", ext) if name == "xl/worksheets/sheet2.xml" else data

    package = zipfile.ZipFile(_with_parts(copy, tmp_path / "ext.xlsx", {}, edit))
    found = {(f.kind, f.found) for f in audit_parts(package)}
    assert ("presentation", "xl/worksheets/sheet2.xml") in found


def _definition_again(text: str, opening: str, change) -> str:
    """``text`` (the workbook part) with the definition that begins ``opening`` written a
    second time before itself, ``change`` applied to the copy."""
    start = text.index(opening)
    end = text.index("</definedName>", start) + len("</definedName>")
    return text[:start] + change(text[start:end]) + text[start:]


def _workbook_edited(change):
    """An edit for :func:`_with_parts` applying ``change`` to the workbook part's text."""
    return lambda name, data: change(data.decode()).encode() if name == "xl/workbook.xml" else data


def test_a_name_defined_twice_is_a_finding(copy, tmp_path):
    # openpyxl keeps the last definition, LibreOffice the first: the bid becomes #VALUE!
    another = _workbook_edited(  # another cell, read first
        lambda text: _definition_again(
            text, '<definedName name="AE"', lambda d: d.replace("$E$", "$F$", 1)
        )
    )
    twice = _with_parts(copy, tmp_path / "twice.xlsx", {}, another)
    found = {(f.kind, f.what) for f in audit_parts(zipfile.ZipFile(twice))}
    assert ("name-twice", "the defined name AE") in found

    # LibreOffice's own save: a sheet's print titles twice, the same ranges in either order
    def swapped(definition: str) -> str:
        rows, cols = definition.split(">", 1)[1].split("<")[0].split(",")
        return definition.replace(f"{rows},{cols}", f"{cols},{rows}")

    titles = '<definedName name="_xlnm.Print_Titles" localSheetId="0">'
    edit = _workbook_edited(lambda text: _definition_again(text, titles, swapped))
    same = _with_parts(copy, tmp_path / "same.xlsx", {}, edit)
    assert "name-twice" not in {f.kind for f in audit_parts(zipfile.ZipFile(same))}


def test_a_fresh_build_has_nothing_to_find(copy, expected):
    assert found_at(copy, expected) == set()


@pytest.mark.gnumeric
def test_a_workbook_re_saved_by_gnumeric_verifies_clean(tmp_path, small_copy, verifier):
    # Gnumeric writes 0.15 as 0.150000000000000000005 and NORMSINV as _xlfn.NORM.S.INV: the
    # audit compares what formulas compute, not their spelling
    require_gnumeric()
    saved = gnumeric_recalculate(small_copy, tmp_path / "gnumeric")
    report = verifier.verify(saved)
    assert report.status == 0, [f.message for f in report.findings][:5]


@pytest.mark.parametrize("name", ["libreoffice-saved.xlsx", "gnumeric-saved.xlsx"])
def test_committed_files_saved_by_other_programs_verify_clean(verifier, name):
    # files LibreOffice and Gnumeric really wrote (scripts/make_fixtures.py): their own
    # spelling of numbers and functions, their styles and saved values, all honest
    report = verifier.verify(FIXTURES / name)
    assert report.status == 0, (
        "if the generator changed, run python scripts/make_fixtures.py",
        [f.message for f in report.findings][:5],
    )


@pytest.mark.parametrize("name", ["libreoffice-saved.xlsx", "gnumeric-saved.xlsx"])
def test_a_tampered_fixture_is_caught(tmp_path, verifier, name):
    # the same files with TPCOST's equation changed: the fixtures' cleanliness means something
    change = setter(L.MODEL, L.OUTPUT_REFS["TPCOST"][1], "=TPTC+TPLC")
    path = tamper(_copy(FIXTURES / name, tmp_path), change)
    trials = trials_of(workbook_from_bytes(path.read_bytes()))
    found = found_at(path, verifier.expected_for(trials))
    assert ("formula-retargeted", L.MODEL, L.OUTPUT_REFS["TPCOST"][1]) in found


def _copy(path: Path, folder: Path) -> Path:
    target = folder / path.name
    target.write_bytes(path.read_bytes())
    return target


def _with_parts(source, target, parts: dict[str, bytes], edit=None):
    """``source`` with ``parts`` added (or replaced) and ``edit(name, data)`` applied to each."""
    with zipfile.ZipFile(source) as src, zipfile.ZipFile(target, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename in parts:
                continue
            dst.writestr(item, edit(item.filename, data) if edit else data)
        for name, data in parts.items():
            dst.writestr(name, data)
    return target


def forge(
    saved: Path, out: Path, sheet_name: str, cell: str, value: str, typed: str | None = None
) -> Path:
    """``saved`` with one cell's saved value replaced in the sheet's XML: what a preview shows;
    ``typed``, the value's type too (``str``: a text where a number belongs)."""
    index = openpyxl.load_workbook(saved).sheetnames.index(sheet_name) + 1
    part = f"xl/worksheets/sheet{index}.xml"

    def edit(name: str, data: bytes) -> bytes:
        if name != part:
            return data
        text = data.decode()
        start = text.index(f'<c r="{cell}"')
        if typed is not None:
            close = text.index(">", start)
            head = re.sub(r' t="[^"]*"', "", text[start:close]) + f' t="{typed}"'
            text = text[:start] + head + text[close:]
        v = text.index("<v>", start)
        return (text[: v + 3] + value + text[text.index("</v>", v) :]).encode()

    return _with_parts(saved, out, {}, edit)


@SAVED_GROUP
@pytest.mark.libreoffice
def test_a_clean_file_is_checked_against_the_reference_without_formulas(saved_small, verifier):
    clean = verifier.verify(saved_small)
    assert clean.status == 0 and clean.engines == ("auto",)
    assert any("its numbers are the reference's" in n for n in clean.notes)


@SAVED_GROUP
@pytest.mark.libreoffice
@pytest.mark.parametrize(
    ("sheet", "cell"),
    [
        L.OUTPUT_REFS["TPCOST"],  # a compared result
        (L.PRICING, f"{L.AMOUNT_COL}{L.TOTAL_ROW}"),  # the bid total a mail preview shows
        L.BID_PAYABLE_REF,  # what the client reads
        (L.COSTS, "F10"),  # a task's cost, on a sheet outside the compared results
        (L.UNCERTAINTY, f"{L.SHARE_COL}{L.unc_row(1)}"),  # a share of the variance
    ],
)
def test_a_forged_saved_value_is_stale(tmp_path, saved_small, verifier, sheet, cell):
    # the default engine: a clean file's numbers are the reference's, no formulas involved
    # (the test above), and what the file claims is checked against them
    forged = forge(saved_small, tmp_path / "forged.xlsx", sheet, cell, "99999")
    report = verifier.verify(forged)
    assert report.status == 1
    assert ("stale-values", sheet, cell) in {(f.kind, f.sheet, f.cell) for f in report.findings}


def _small_in_big_columns(path: Path, how_many: int) -> list[tuple[str, str, float, float]]:
    """Saved numbers far smaller than their column's largest (a share beside dollars, a tiny
    partial beside large ones), each with a forged value off by 1e-7 of that largest: within
    the old tolerance (1e-6 of the column's largest), far outside the cell's own."""
    wb = openpyxl.load_workbook(path, data_only=True)
    found = []
    for ws in wb.worksheets:
        if ws.title in (L.TRIALS, L.SCENARIO_TEXT):
            continue
        columns: dict[str, list] = {}
        for row in ws.iter_rows():
            for c in row:
                if isinstance(c.value, float) and c.value != 0:
                    columns.setdefault(c.column_letter, []).append(c)
        for cells in columns.values():
            largest = max(abs(c.value) for c in cells)
            small = [c for c in cells if abs(c.value) < 1e-3 * largest and largest > 1e3]
            if small:
                c = small[0]
                found.append((ws.title, c.coordinate, c.value, c.value + 1e-7 * largest))
    return found[:: max(1, len(found) // how_many)][:how_many]


@SAVED_GROUP
@pytest.mark.libreoffice
def test_a_small_number_forged_within_its_columns_largest_is_stale(tmp_path, saved_small, verifier):
    # issue 39: a tolerance by column passed a share 11.7 % saved as 25 % beside dollars; each
    # saved number now has its own (1e-6 of itself, 1e-6 absolute near zero)
    cases = _small_in_big_columns(saved_small, 4)
    assert len(cases) == 4, cases
    for k, (sheet, cell, value, forged_value) in enumerate(cases):
        forged = forge(saved_small, tmp_path / f"f{k}.xlsx", sheet, cell, repr(forged_value))
        report = verifier.verify(forged)
        assert ("stale-values", sheet, cell) in {
            (f.kind, f.sheet, f.cell) for f in report.findings
        }, (sheet, cell, value)


@pytest.fixture(scope="module")
def reseeded(tmp_path_factory, built_small):
    """The small workbook with another seed and percentile typed through LibreOffice's UNO
    API, which recalculates and saves it (an honest edit)."""
    require_libreoffice()
    folder = tmp_path_factory.mktemp("reseeded")
    edits = [(L.RISK, L.RISK_SEED_CELL, "12345"), (L.RISK, L.RISK_CHOSEN_P_CELL, "90")]
    (saved,) = libreoffice_type([(built_small, folder / "reseeded.xlsx", edits)])
    return saved


@pytest.mark.libreoffice
def test_after_a_seed_edit_the_pricing_and_risk_are_still_compared(tmp_path, reseeded, verifier):
    # issue 39: with another seed or percentile than the generator's, the Bid, Pricing and
    # Risk sheets' saved values were not compared; the generator now writes the file's
    assert verifier.verify(reseeded).status == 0
    wb = openpyxl.load_workbook(reseeded, data_only=True)
    task = (L.PRICING, f"{L.AMOUNT_COL}{L.FIRST_TASK_ROW}")
    risk = (L.PRICING, f"A{L.RISK_WORDS_ROW}")
    chosen = (L.RISK, f"B{L.RISK_CHOSEN_ROW}")
    assert wb[L.RISK][L.RISK_SEED_CELL].value == 12345
    for k, ((sheet, cell), value) in enumerate([
        (task, repr(wb[task[0]][task[1]].value + 10_000)),
        (chosen, repr(wb[chosen[0]][chosen[1]].value * 1.01)),
    ]):  # fmt: skip
        forged = forge(reseeded, tmp_path / f"r{k}.xlsx", sheet, cell, value)
        report = verifier.verify(forged)
        assert ("stale-values", sheet, cell) in {(f.kind, f.sheet, f.cell) for f in report.findings}
    forged = forge(
        reseeded, tmp_path / "words.xlsx", *risk, "It falls below in 99 % of the trials."
    )
    report = verifier.verify(forged)
    assert ("stale-values", *risk) in {(f.kind, f.sheet, f.cell) for f in report.findings}


@SAVED_GROUP
@pytest.mark.libreoffice
@pytest.mark.parametrize("typed", ["str", None])
def test_a_value_saved_empty_is_stale(tmp_path, saved_small, verifier, typed):
    # issue 39: a task's price or a partial saved as empty text (or an empty number) showed
    # blank in a preview and passed: the census reads an empty value as none, as openpyxl does
    for k, (sheet, cell) in enumerate([(L.COSTS, "B5"), (L.UNCERTAINTY, f"E{L.unc_row(1)}")]):
        forged = forge(saved_small, tmp_path / f"e{k}.xlsx", sheet, cell, "", typed=typed)
        report = verifier.verify(forged)
        assert ("stale-values", sheet, cell) in {(f.kind, f.sheet, f.cell) for f in report.findings}


@SAVED_GROUP
@pytest.mark.libreoffice
def test_a_forged_trial_is_stale(tmp_path, saved_small, verifier):
    # issue 39: the Trials sheet's saved values were never compared; a trial's draw (a cell
    # inside an array) and an array's first cell, each forged, are findings at their cells
    wb = openpyxl.load_workbook(saved_small, data_only=True)
    ws = wb[L.TRIALS]
    first = f"{get_column_letter(L.SAMPLE_FIRST_COL)}{L.TRIAL_FIRST_ROW}"
    inside = f"{get_column_letter(L.SAMPLE_FIRST_COL + 1)}{L.TRIAL_FIRST_ROW + 3}"
    for k, cell in enumerate((first, inside)):
        value = ws[cell].value
        assert isinstance(value, float), (cell, value)
        forged = forge(saved_small, tmp_path / f"t{k}.xlsx", L.TRIALS, cell, repr(value * 1.5))
        report = verifier.verify(forged)
        assert ("stale-values", L.TRIALS, cell) in {
            (f.kind, f.sheet, f.cell) for f in report.findings
        }


@SAVED_GROUP
@pytest.mark.libreoffice
@pytest.mark.parametrize(
    ("sheet", "cell", "value"),
    [
        (L.PRICING, f"A{L.WORDS_ROW}", "The bid is $1."),  # the bid in words
        (L.CHECKS, "D6", "fine"),  # a validity check's verdict in words
        (L.RISK, L.risk_stat_cell("P80"), "99999"),  # the trials' P80, read by previews
    ],
)
def test_a_forged_saved_text_is_stale(tmp_path, saved_small, verifier, sheet, cell, value):
    forged = forge(saved_small, tmp_path / "forged.xlsx", sheet, cell, value)
    report = verifier.verify(forged)
    assert ("stale-values", sheet, cell) in {(f.kind, f.sheet, f.cell) for f in report.findings}


@SAVED_GROUP
@pytest.mark.libreoffice
def test_a_saved_text_where_a_number_belongs_is_stale(tmp_path, saved_small, verifier):
    sheet, cell = L.COSTS, "F10"  # a task's cost, saved as the text "0"
    forged = forge(saved_small, tmp_path / "typed.xlsx", sheet, cell, "0", typed="str")
    report = verifier.verify(forged)
    assert ("stale-values", sheet, cell) in {(f.kind, f.sheet, f.cell) for f in report.findings}


@pytest.mark.libreoffice
def test_an_ods_workbook_is_verified_through_libreoffice(tmp_path, small_copy, verifier):
    # LibreOffice's own format: converted back to .xlsx and recomputed by LibreOffice
    require_libreoffice()
    (ods,) = libreoffice_recalculate([small_copy], tmp_path / "ods", to="ods")
    before = ods.read_bytes()
    report = verifier.verify(ods)
    assert ods.read_bytes() == before
    assert report.status == 0, [f.message for f in report.findings][:5]
    assert report.engines == ("libreoffice",) and "an .ods workbook" in report.notes[-1]
    tampered = tmp_path / "tampered.ods"
    with zipfile.ZipFile(ods) as src, zipfile.ZipFile(tampered, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "content.xml":
                data = data.replace(b"75000*", b"7500*", 1)  # [3] H's coefficient
            dst.writestr(item, data)
    found = {(f.kind, f.sheet, f.cell) for f in verifier.verify(tampered).findings}
    assert ("formula-changed", L.MODEL, "F5") in found


def test_an_ods_workbook_without_libreoffice_says_what_to_do(tmp_path, verifier, monkeypatch):
    import photocost.verify.verifier as module

    monkeypatch.setattr(module, "find_soffice", lambda: None)
    path = tmp_path / "job.ods"
    path.write_bytes(b"PK")
    report = verifier.verify(path)
    assert report.status == 2 and "save the file as .xlsx" in report.refused


@pytest.mark.parametrize(
    "formula",
    ['=WEBSERVICE("http://example.invalid/x")', "=[1]Sheet1!A1*75000*SD*AE"],
    ids=["webservice", "external reference"],
)
def test_a_formula_reaching_outside_is_never_recomputed(copy, verifier, formula):
    # neither engine may run it (a request, a file opened); the finding is the answer
    tamper(copy, lambda wb: wb[L.MODEL].__setitem__("F5", formula))
    for engine in ("formulas", "libreoffice"):
        report = Verifier(engine).verify(copy) if engine != "formulas" else verifier.verify(copy)
        assert ("formula-forbidden", L.MODEL, "F5") in {
            (f.kind, f.sheet, f.cell) for f in report.findings
        }
        assert report.engines == () and "reaches outside the workbook" in report.notes[-1]


def test_an_unbalanced_formula_is_a_finding_not_a_traceback(copy, expected):
    # openpyxl's tokenizer raises IndexError on '=SUM(A1))': found by the workbook fuzz test
    tamper(copy, lambda wb: wb[L.MODEL].__setitem__("F5", "=75000*SD*AE)"))
    assert ("formula-changed", L.MODEL, "F5") in found_at(copy, expected)


@pytest.mark.libreoffice
def test_a_folder_is_recalculated_by_one_libreoffice_run(tmp_path, small_copy, monkeypatch):
    require_libreoffice()
    import photocost.verify.numbers.recompute as recompute_module
    import photocost.verify.verifier as verifier_module

    runs = []
    real = verifier_module.libreoffice_recalculate

    def counted(paths, *args, **kwargs):
        runs.append(len(list(paths)))
        return real(paths, *args, **kwargs)

    monkeypatch.setattr(verifier_module, "libreoffice_recalculate", counted)
    monkeypatch.setattr(recompute_module, "libreoffice_recalculate", counted)
    second = tmp_path / "job2.xlsx"
    shutil.copyfile(small_copy, second)
    hostile = tmp_path / "bomb.xlsx"
    hostile.write_bytes(b"PK\x05\x06" + b"\x00" * 18)  # an empty zip: refused, never opened
    reports = Verifier("libreoffice").verify_all([small_copy, second, hostile])
    assert [r.status for r in reports] == [0, 0, 2]
    assert runs == [2]  # one soffice run, for the two files that passed the checks


@pytest.mark.libreoffice
def test_engine_both_recomputes_the_files_own_formulas_on_request(small_copy, monkeypatch):
    # --engine both: formulas and LibreOffice each recompute the file itself
    require_libreoffice()
    copy = small_copy
    import photocost.verify.numbers.stage as numbers_stage
    import photocost.verify.verifier as verifier_module

    asked = []
    real_formulas, real_libreoffice = numbers_stage.recompute, verifier_module.Recalculation

    def formulas(data, name, refs=()):
        asked.append(("formulas", name, data))
        return real_formulas(data, name, refs)

    def libreoffice(data, name):
        asked.append(("libreoffice", name, data))
        return real_libreoffice(data, name)

    monkeypatch.setattr(numbers_stage, "recompute", formulas)
    monkeypatch.setattr(verifier_module, "Recalculation", libreoffice)
    assert Verifier().verify(copy).status == 0 and asked == []  # auto: clean, no formulas
    report = Verifier("both").verify(copy)
    assert report.status == 0 and report.engines == ("formulas", "libreoffice")
    # the file's own bytes, as checked, by formulas and by LibreOffice (which runs while the
    # rest is read)
    data = copy.read_bytes()
    assert sorted(asked) == [("formulas", str(copy), data), ("libreoffice", copy.name, data)]


@pytest.mark.libreoffice
def test_a_file_with_its_own_flight_plan_savings_and_delta_is_checked_without_formulas(
    tmp_path, small_copy, verifier, monkeypatch
):
    # a surveyor's own side overlap, an entered baseline, a rate and delta, recomputed and
    # saved by LibreOffice: every saved value is the reference's at those cells (no formulas),
    # and a forged flight-plan or savings result is caught at its cell
    require_libreoffice()
    import photocost.boundary.recalc as recalc

    def edit(wb):
        wb[L.FLIGHT][LO] = 0.6
        wb[L.SAVINGS][L.SAVINGS_BASELINE_CELL] = "entered"
        wb[L.SAVINGS][f"C{L.SAVINGS_ENTERED_FIRST_ROW + 1}"] = 50_000
        wb[L.SAVINGS][f"B{L.SAVINGS_RATE_FIRST_ROW + 3}"] = 0.4
        wb[L.DELTA_CELL[0]][L.DELTA_CELL[1]] = 1e-5

    (saved,) = libreoffice_recalculate([tamper(small_copy, edit)], tmp_path / "lo")
    monkeypatch.setattr(recalc.FormulasEngine, "__init__", None)  # never called here
    report = verifier.verify(saved)
    assert report.status == 0, [f.message for f in report.findings][:5]
    strips, control = (L.FLIGHT, "B18"), (L.SAVINGS, "C19")  # a count, GPS control's cost
    forged = forge(saved, tmp_path / "forged.xlsx", *strips, "99")
    forged = forge(forged, tmp_path / "forged2.xlsx", *control, "1")
    found = {(f.kind, f.sheet, f.cell) for f in verifier.verify(forged).findings}
    assert {("stale-values", *strips), ("stale-values", *control)} <= found


def test_the_editable_cells_outside_the_scenario_read_back_as_built(ada):
    # what the generator writes for a sheet's own inputs is what verify reads back
    from photocost.core.savings import SavingsRates
    from photocost.workbook.build import build_workbook
    from photocost.workbook.read import sheet_inputs_from_workbook
    from photocost.workbook.sheet_inputs import SheetInputs

    mine = SheetInputs(
        delta=2e-5,
        flight={"L": 9000.0, "W": 3000.0, "H": 900.0, "f": 0.15, "D": 0.23, "FO": 0.65, "LO": 0.4},
        antenna=(0.004, 0.0002, 1.5, 2.5),
        baseline="entered",
        entered={"photography": 1.0, "ground control": 2.0, "aerial triangulation": 3.0},
        rates=SavingsRates(0.1, 0.2, 0.3, 0.4),
    )
    wb = build_workbook(ada, 0, tornado=False, sheet=mine)
    assert sheet_inputs_from_workbook(wb, 2e-5) == mine
    assert wb[L.DELTA_CELL[0]][L.DELTA_CELL[1]].value == 2e-5
    assert sheet_inputs_from_workbook(build_workbook(ada, 0), 1e-6).baseline == "model"


@pytest.mark.parametrize(
    ("ours", "theirs", "same"),
    [
        ("=IF(A1,FALSE,1)", "=IF(A1,FALSE(),1)", True),  # LibreOffice saves FALSE as FALSE()
        ("=IF(A1,TRUE,1)", "=IF(A1,TRUE(),1)", True),
        ("=NORMSINV(A1)", "=_xlfn.NORM.S.INV(A1)", True),  # Gnumeric's newer name
        ("=0.15*A1", "=0.150000000000000000005*A1", True),  # and its 21 digits
        ("=IF(A1,FALSE,1)", "=IF(A1,TRUE(),1)", False),
        ("=IF(A1,FALSE,1)", "=IF(A1,FALSE(A2),1)", False),
    ],
)
def test_spellings_of_one_formula_are_one_formula(ours, theirs, same):
    from photocost.verify.formula_tree import same_formula

    assert same_formula(ours, theirs) is same
