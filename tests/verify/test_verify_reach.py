"""Nothing recomputes a file that could make it reach outside: every formula text of the
package is read for it before LibreOffice may open the file (cells, defined names,
conditional formats, validations, chart series), in a single file, early or late, and in a
folder's one LibreOffice run. LibreOffice started early, while a large file is audited, is
stopped and its folder removed when the audit says it is not wanted."""

from __future__ import annotations

import re
import shutil
import time
import zipfile
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from openpyxl.formatting.rule import FormulaRule
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.worksheet.datavalidation import DataValidation

from photocost.boundary.untrusted import inspect_untrusted
from photocost.verify.engines import EARLY_CELLS
from photocost.verify.package.forbidden import FORBIDDEN_FUNCTIONS, SUSPECT, forbidden
from photocost.verify.verifier import Verifier
from photocost.workbook import layout as L

from ..harness import require_libreoffice, tamper

WEB = '_xlfn.WEBSERVICE("http://example.invalid/x")'


def _named(wb) -> None:
    wb.defined_names["Fetched"] = DefinedName("Fetched", attr_text=WEB)
    wb[L.MODEL]["F5"] = "=Fetched*75000*AE"  # a formula that only names it


def _conditional(wb) -> None:
    rule = FormulaRule(formula=[f"LEN({WEB})>0"], font=None)
    wb[L.COSTS].conditional_formatting.add("B5:B9", rule)


def _validation(wb) -> None:
    check = DataValidation(type="custom", formula1='INDIRECT("Inputs!E7")>0')
    check.add("D40")
    wb[L.COSTS].add_data_validation(check)


#: the formulas outside the cells that reach outside: what each is, and what it calls
OUTSIDE_THE_CELLS = {
    "a defined name": (_named, "the defined name Fetched", "WEBSERVICE()"),
    "a conditional format": (_conditional, "a conditional format's formula", "WEBSERVICE()"),
    "a data validation": (_validation, "a data validation's formula", "INDIRECT()"),
}


class Spy:
    """Counts what LibreOffice is asked to do: the verifier's runs (early or late, through
    :class:`Recalculation`) and a folder's one run, each with the files it was given."""

    def __init__(self, monkeypatch) -> None:
        import photocost.verify.numbers.recompute as recompute_module
        import photocost.verify.verifier as verifier_module

        self.runs: list[list[str]] = []
        self.recalculations: list = []
        real_run = verifier_module.libreoffice_recalculate
        real_class = verifier_module.Recalculation

        def run(paths, *args, **kwargs):
            self.runs.append([Path(p).name for p in paths])
            return real_run(paths, *args, **kwargs)

        def recalculation(data, name):
            made = real_class(data, name)
            self.recalculations.append(made)
            return made

        monkeypatch.setattr(verifier_module, "libreoffice_recalculate", run)
        monkeypatch.setattr(recompute_module, "libreoffice_recalculate", run)
        monkeypatch.setattr(verifier_module, "Recalculation", recalculation)


def _kinds(report) -> set[tuple[str, str]]:
    return {(f.kind, f.what) for f in report.findings}


@pytest.mark.parametrize("case", list(OUTSIDE_THE_CELLS))
def test_a_formula_outside_the_cells_reaching_outside_is_never_recomputed(
    small_copy, monkeypatch, case
):
    change, what, called = OUTSIDE_THE_CELLS[case]
    tamper(small_copy, change)
    spy = Spy(monkeypatch)
    report = Verifier("libreoffice").verify(small_copy)
    found = [f for f in report.findings if f.kind == "formula-forbidden"]
    assert [(f.what.startswith(what), f.found) for f in found] == [(True, called)], found
    assert report.engines == () and "reaches outside the workbook" in report.notes[-1]
    assert spy.runs == [] and spy.recalculations == []  # LibreOffice never opened it


def test_the_census_reads_every_formula_text_for_a_reach_outside(small_copy):
    # each where it is: the cell of a cell's formula, the name of a defined name's
    for change, _, _ in OUTSIDE_THE_CELLS.values():
        tamper(small_copy, change)
    tamper(small_copy, lambda wb: wb[L.MODEL].__setitem__("F6", f"={WEB}"))
    census = inspect_untrusted(small_copy, suspect=SUSPECT).census
    where = {(s.tag, s.cell, s.name) for s in census.suspects if forbidden(s.text)}
    assert where == {
        ("definedName", None, "Fetched"),
        ("formula", None, None),
        ("formula1", None, None),
        ("f", (6, 6), None),  # F6
    }
    # without the pattern nothing is recorded; the generator's own formulas reach nowhere
    assert inspect_untrusted(small_copy).census.suspects == []


def test_the_generators_own_file_has_no_formula_that_reaches_outside(built):
    census = inspect_untrusted(built["ada"], suspect=SUSPECT).census
    assert census.suspects  # a text with a bracket, in a check's message
    assert [s for s in census.suspects if forbidden(s.text)] == []


_PIECES = st.sampled_from(
    [
        *sorted(FORBIDDEN_FUNCTIONS),
        *(name.lower() for name in FORBIDDEN_FUNCTIONS),
        "_xlfn.",
        "(",
        ")",
        ",",
        "[1]",
        "Sheet1!A1",
        "'a b'!B2",
        "|",
        "!",
        '"',
        "+",
        "SUM",
        "A1",
        "x",
        "1",
        " ",
        ".",
        "_",
    ]
)


@settings(max_examples=400, deadline=None)
@given(st.lists(_PIECES, max_size=12))
def test_the_quick_look_misses_nothing_the_parse_finds(pieces):
    # the census and the cell audit skip the parse of a formula the pattern finds nothing in:
    # that is only right if it finds something in every formula the parse would refuse
    formula = "=" + "".join(pieces)
    if forbidden(formula) is not None:
        assert SUSPECT.search(formula), formula


def _large(path: Path, extra: int = EARLY_CELLS + 1000) -> Path:
    """The file with ``extra`` numbers in cells the generator leaves empty (findings)."""

    def fill(wb) -> None:
        ws = wb[L.MODEL]
        for n in range(extra):
            ws.cell(200 + n // 50, 30 + n % 50).value = n * 1.5

    return tamper(path, fill)


@pytest.mark.libreoffice
def test_a_large_file_with_findings_is_recalculated_while_it_is_audited(small_copy, monkeypatch):
    require_libreoffice()
    import photocost.verify.verifier as verifier_module

    _large(small_copy)
    spy, order = Spy(monkeypatch), []
    real_load = verifier_module.workbook_from_checked

    def load(*args, **kwargs):
        order.append(len(spy.recalculations))  # how many runs had started by then
        return real_load(*args, **kwargs)

    monkeypatch.setattr(verifier_module, "workbook_from_checked", load)
    report = Verifier().verify(small_copy)
    assert order == [1] and len(spy.recalculations) == 1  # started before the load, once
    assert report.engines == ("libreoffice",) and "cell-added" in {f.kind for f in report.findings}
    assert not any(f.kind == "numbers" for f in report.findings)
    assert not Path(spy.recalculations[0]._folder.name).exists()


@pytest.mark.libreoffice
def test_a_large_file_reaching_outside_is_never_opened_early(small_copy, monkeypatch):
    require_libreoffice()
    _large(small_copy)
    tamper(small_copy, lambda wb: wb[L.MODEL].__setitem__("F5", f"={WEB}*75000*AE"))
    spy = Spy(monkeypatch)
    report = Verifier().verify(small_copy)
    assert spy.runs == [] and spy.recalculations == []
    found = {(f.kind, f.sheet, f.cell) for f in report.findings}
    assert ("formula-forbidden", L.MODEL, "F5") in found


def _gone(process, wait: float = 5.0) -> bool:
    """Whether no process of the run's session lives on (a zombie, dead but not yet reaped by
    whatever adopted it, does not count), within ``wait`` seconds."""
    deadline = time.monotonic() + wait
    while True:
        living = []
        for stat in Path("/proc").glob("[0-9]*/stat"):
            try:
                fields = stat.read_text().rpartition(")")[2].split()
            except OSError:
                continue  # gone while read
            if int(fields[3]) == process.pid and fields[0] != "Z":  # its process group
                living.append(stat.parent.name)
        if not living or time.monotonic() > deadline:
            return not living
        time.sleep(0.05)


@pytest.mark.libreoffice
def test_libreoffice_started_early_is_stopped_when_the_audit_says_no(small_copy, monkeypatch):
    # a renamed sheet is found by the audit, after LibreOffice started: it is not wanted
    require_libreoffice()
    tamper(small_copy, lambda wb: setattr(wb[L.COSTS], "title", "Kosten"))
    spy = Spy(monkeypatch)
    report = Verifier("libreoffice").verify(small_copy)
    assert "numbers not checked" in report.notes[-1] and report.engines == ()
    (run,) = spy.recalculations
    assert run._process is not None and _gone(run._process)
    assert not Path(run._folder.name).exists()


@pytest.mark.libreoffice
def test_a_recalculation_closed_while_libreoffice_runs_stops_it(small_copy):
    require_libreoffice()
    from photocost.verify.numbers.recompute import Recalculation

    run = Recalculation(small_copy.read_bytes(), small_copy.name)
    deadline = time.monotonic() + 30
    while run._process is None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert run._process is not None and not _gone(run._process, wait=0)
    run.close()
    assert _gone(run._process) and run._process.returncode == -9  # killed, not finished
    assert not Path(run._folder.name).exists()


@pytest.mark.libreoffice
def test_a_folder_run_leaves_out_a_file_reaching_outside(tmp_path, small_copy, monkeypatch):
    require_libreoffice()
    second, third = tmp_path / "job2.xlsx", tmp_path / "job3.xlsx"
    shutil.copyfile(small_copy, second)
    shutil.copyfile(small_copy, third)
    tamper(third, _named)
    spy = Spy(monkeypatch)
    reports = Verifier("libreoffice").verify_all([small_copy, second, third])
    assert [r.status for r in reports] == [0, 0, 1]
    assert [len(run) for run in spy.runs] == [2]  # the third never opened by LibreOffice
    assert "reaches outside the workbook" in reports[2].notes[-1]


@pytest.mark.libreoffice
def test_a_file_changed_after_the_folder_run_is_recalculated_as_it_is_now(
    tmp_path, small_copy, monkeypatch
):
    # the folder's result stands for the bytes LibreOffice recalculated, not for the file's
    # name: a file changed in between is recalculated on its own, as verify read it
    require_libreoffice()
    import photocost.verify.verifier as verifier_module

    second = tmp_path / "job2.xlsx"
    shutil.copyfile(small_copy, second)
    spy = Spy(monkeypatch)
    folder_run = verifier_module.libreoffice_recalculate

    def then_changed(paths, *args, **kwargs):
        done = folder_run(paths, *args, **kwargs)
        tamper(second, lambda wb: wb[L.MODEL].__setitem__("F5", "=7500*SD*AE"))
        return done

    monkeypatch.setattr(verifier_module, "libreoffice_recalculate", then_changed)
    reports = Verifier("libreoffice").verify_all([small_copy, second])
    assert reports[0].status == 0 and ("formula-changed", L.MODEL, "F5") in {
        (f.kind, f.sheet, f.cell) for f in reports[1].findings
    }
    assert [len(run) for run in spy.runs] == [2, 1]  # the folder's, then the changed file's
    assert any(f.kind == "numbers" for f in reports[1].findings)  # H is a tenth: caught


@pytest.mark.libreoffice
def test_unknown_content_is_never_recomputed(small_copy, monkeypatch):
    require_libreoffice()
    data = small_copy.read_bytes()
    with zipfile.ZipFile(small_copy, "a") as zf:
        zf.writestr("xl/unknown/thing.xml", "<thing/>")
    assert small_copy.read_bytes() != data
    spy = Spy(monkeypatch)
    report = Verifier("libreoffice").verify(small_copy)
    assert "unknown-content" in {f.kind for f in report.findings}
    assert re.search("content verify does not know", report.notes[-1])
    assert spy.runs == [] and spy.recalculations == []


@pytest.mark.libreoffice
@pytest.mark.parametrize(
    "formula, shown",
    [(f"={WEB}*75000*AE", "WEBSERVICE"), ('=DDE("soffice";"x.ods";"A1")', "DDE")],
    ids=["webservice", "dde"],
)
def test_an_ods_reaching_outside_is_refused_before_libreoffice_converts_it(
    tmp_path, small_copy, monkeypatch, formula, shown
):
    # converting an .ods recalculates it, before any audit: what could reach outside is read
    # in its attributes first, and the file refused (an honest .ods: test_verify_trust)
    require_libreoffice()
    from photocost.boundary.recalc import libreoffice_recalculate

    tamper(small_copy, lambda wb: wb[L.MODEL].__setitem__("F5", formula))
    (ods,) = libreoffice_recalculate([small_copy], tmp_path / "ods", to="ods")
    assert shown.encode() in zipfile.ZipFile(ods).read("content.xml")
    spy = Spy(monkeypatch)
    report = Verifier().verify(ods)
    assert report.status == 2 and shown in report.refused and "reach outside" in report.refused
    assert spy.runs == [] and spy.recalculations == []


def test_the_ods_look_finds_links_and_outside_references():
    from photocost.verify.package.reach_audit import ODF_REACH

    found = [
        "<table-source",
        "<dde-source",
        "href=file:///home/x/other.ods",
        "href=https://example.invalid/x",
        "formula=of:=['file:///x.ods'#$Sheet1.A1]",
        'formula=of:=WEBSERVICE("http://x")',
        "condition=of:INDIRECT([.A1])",
    ]
    honest = [
        "<table",
        "href=./Object 1",
        "href=#Model.A1",
        "formula=of:=75000*[$Inputs.E5]*[.F3]",
        "class=chart:bar",
        "style-name=Information",
        "name=Hyperlink",
    ]
    assert [t for t in found if not ODF_REACH.search(t)] == []
    assert [t for t in honest if ODF_REACH.search(t)] == []


def test_a_forbidden_call_inside_a_formula_our_parser_refuses_is_still_found():
    # an unprefixed newer name or a prefix on a classic function is no formula of ours, but
    # LibreOffice may still run what it calls: the call is found token by token
    from photocost.verify.package.forbidden import forbidden

    assert forbidden('=NORM.S.INV(WEBSERVICE("http://127.0.0.1/"))') == "WEBSERVICE()"
    assert forbidden('=_xlfn.ROUND(WEBSERVICE("http://127.0.0.1/"),0)') == "WEBSERVICE()"
    assert forbidden('=_xlfn._xlws.SUM(INDIRECT("Inputs!E5"))') == "INDIRECT()"
    assert forbidden("=_xlfn.NORM.S.INV(0.5)") is None
