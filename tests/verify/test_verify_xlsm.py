"""Add-in users' .xlsm: verified when its VBA project is xlwings' wrapper for photocost's UDFs
and empty document modules; anything else in it is a finding. The project is read as data.

The accepted files are SYNTHETIC (tests/vba_project.py writes their VBA project; no Excel
here); the Excel-saved one is xlwings' own quickstart.xlsm, which must not pass.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from photocost.verify.package.xlwings_wrapper import WRAPPER
from photocost.verify.verifier import Verifier

from ..conftest import ROOT
from ..harness import require_libreoffice
from ..vba_project import STDOLE, XLWINGS_REFERENCE, as_xlsm, vba_project

QUICKSTART = ROOT / "tests" / "fixtures" / "xlwings-quickstart.xlsm"
SCRIPTING = (  # the Scripting runtime: files, folders, a shell's reach
    "Scripting",
    "*\\G{420B2830-E718-11CF-893D-00A0C9054228}#1.0#0#C:\\Windows\\System32\\scrrun.dll"
    "#Microsoft Scripting Runtime",
)


def _xlsm(built, tmp_path: Path, name: str = "addin.xlsm", **project) -> Path:
    modules = project.pop("modules", {"xlwings_udfs": WRAPPER})
    return as_xlsm(built["ada"], vba_project(modules, **project), tmp_path / name)


def _macro_findings(report) -> list[tuple[str, object]]:
    return [(f.what, f.found) for f in report.findings if f.kind == "macro-content"]


def test_the_wrapper_verify_accepts_is_what_the_pinned_xlwings_writes():
    # xlwings' own generate_vba_wrapper over addin/photocost_udfs.py, in a process of its own
    done = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "xlwings_wrapper.py"), "--check"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert WRAPPER.count('XLPy.CallUDF("photocost_udfs", "photocost_value"') == 2


def test_an_xlsm_holding_the_wrapper_alone_verifies_clean_and_is_not_changed(
    built, tmp_path, verifier
):
    path = _xlsm(built, tmp_path)
    before = path.read_bytes()
    report = verifier.verify(path)
    assert report.status == 0, [f.message for f in report.findings]
    assert any("xlwings' wrapper" in note and "never run" in note for note in report.notes)
    assert path.read_bytes() == before


def test_the_wrapper_as_the_vba_editor_spaces_it_still_verifies(built, tmp_path, verifier):
    # the editor re-indents, and moves labels to the margin: meaning is in the words
    respaced = "\n\n".join(line.strip() for line in WRAPPER.splitlines())
    report = verifier.verify(_xlsm(built, tmp_path, modules={"xlwings_udfs": respaced}))
    assert report.status == 0, [f.message for f in report.findings]


@pytest.mark.parametrize(
    ("project", "what", "found"),
    [
        (
            {"modules": {"xlwings_udfs": WRAPPER + 'Sub Auto_Open()\nShell "calc.exe"\nEnd Sub\n'}},
            "module xlwings_udfs is not xlwings' wrapper",
            "Sub Auto_Open()",
        ),
        (
            {"modules": {"xlwings_udfs": WRAPPER.replace("photocost_udfs", "other_udfs")}},
            "module xlwings_udfs is not xlwings' wrapper",
            None,
        ),
        (
            {"modules": {"xlwings_udfs": WRAPPER, "Module1": "Sub Hello()\nEnd Sub\n"}},
            "code in module Module1",
            "Sub Hello()",
        ),
        (
            {"modules": {"xlwings_udfs": WRAPPER, "ThisWorkbook": "Private Sub Workbook_Open()\n"}},
            "code in module ThisWorkbook",
            "Private Sub Workbook_Open()",
        ),
        (
            {"references": [STDOLE, ("xlwings", XLWINGS_REFERENCE), SCRIPTING]},
            "a reference to a library or project",
            SCRIPTING[1],
        ),
        (
            {"references": [STDOLE, ("helper", "*\\CC:\\Temp\\helper.xlam")]},
            "a reference to a library or project",
            "*\\CC:\\Temp\\helper.xlam",
        ),
    ],
    ids=[
        "code added to the wrapper",
        "the wrapper calling another module",
        "another standard module",
        "code in a document module",
        "a reference to the Scripting runtime",
        "a reference to another add-in",
    ],
)
def test_anything_else_in_the_vba_project_is_a_finding(
    built, tmp_path, verifier, project, what, found
):
    if "ThisWorkbook" in project.get("modules", {}):  # a document module with code
        project["documents"] = ("Sheet1",)
    report = verifier.verify(_xlsm(built, tmp_path, **project))
    findings = _macro_findings(report)
    assert report.status == 1 and any(what in w for w, _ in findings), findings
    if found is not None:
        assert any(f == found for w, f in findings if what in w), findings
    assert "numbers not checked" in report.notes[-1]  # code is never recomputed around


def test_an_extra_stream_in_the_project_is_a_finding(built, tmp_path, verifier):
    from ..vba_project import compound_file, compress, dir_stream, project_stream

    listed = [("ThisWorkbook", True), ("xlwings_udfs", False)]
    streams = {
        "PROJECT": project_stream(listed),
        "VBA/_VBA_PROJECT": b"\xcc\x61\xff\xff\x00\x00\x00",
        "VBA/dir": compress(dir_stream(listed, [STDOLE, ("xlwings", XLWINGS_REFERENCE)])),
        "VBA/ThisWorkbook": compress(b'Attribute VB_Name = "ThisWorkbook"\r\n'),
        "VBA/xlwings_udfs": compress(WRAPPER.replace("\n", "\r\n").encode("cp1252")),
        "payload": b"MZ" + b"\x00" * 200,  # something no VBA project of ours holds
    }
    path = as_xlsm(built["ada"], compound_file(streams), tmp_path / "extra.xlsm")
    findings = _macro_findings(verifier.verify(path))
    assert ("xl/vbaProject.bin: a stream no VBA project of ours holds", "payload") in findings


def test_xlwings_quickstart_saved_by_excel_is_a_finding_for_its_code_and_references(verifier):
    before = QUICKSTART.read_bytes()
    report = verifier.verify(QUICKSTART)
    findings = _macro_findings(report)
    assert ("xl/vbaProject.bin: code in module Module1", "Sub SampleCall()") in findings
    forms = [f for w, f in findings if "reference" in w and "FM20.DLL" in str(f)]
    assert forms, findings
    assert report.status == 1 and QUICKSTART.read_bytes() == before


def test_a_vba_project_in_an_xlsx_is_still_refused(built, tmp_path, verifier):
    path = _xlsm(built, tmp_path)
    renamed = path.with_suffix(".xlsx")
    shutil.move(path, renamed)
    report = verifier.verify(renamed)
    assert report.status == 2 and "macro-enabled workbooks are not read" in report.refused


@pytest.mark.libreoffice
def test_libreoffice_recomputes_an_xlsm_without_its_vba_project(built, tmp_path):
    require_libreoffice()
    report = Verifier("libreoffice").verify(_xlsm(built, tmp_path))
    assert report.status == 0 and report.engines == ("libreoffice",), [
        f.message for f in report.findings
    ]


def test_a_damaged_vba_project_is_a_finding_not_a_traceback(built, tmp_path, verifier):
    from ..vba_project import compound_file, compress, project_stream

    listed = [("ThisWorkbook", True)]
    streams = {
        "PROJECT": project_stream(listed),
        "VBA/_VBA_PROJECT": b"\xcc\x61\xff\xff\x00\x00\x00",
        "VBA/dir": compress(b"\x0d\x00\xff\xff\xff\x7f\x01"),  # a reference cut short
        "VBA/ThisWorkbook": compress(b'Attribute VB_Name = "ThisWorkbook"\r\n'),
    }
    path = as_xlsm(built["ada"], compound_file(streams), tmp_path / "damaged.xlsm")
    report = verifier.verify(path)
    assert report.status == 1
    assert [w for w, _ in _macro_findings(report)] == [
        "xl/vbaProject.bin: cannot be read as a VBA project"
    ]
