"""The generator's stamp (workbook/stamp.py): a workbook names the layout and formula table it
was built with, and verify names a file built by another version first.

Expected values by construction: the stamp is a hash of the layout's constants, so moving one
row changes it and nothing else does (two processes agree); the About sheet holds it; a file
whose generator cell names another layout (or none, as every workbook built before it) has
that as its first finding, and still fails on its own findings (the stamp only explains).
"""

from __future__ import annotations

import subprocess
import sys

import openpyxl

from photocost.workbook import layout as L
from photocost.workbook import stamp
from photocost.workbook.stamp import GENERATOR, LAYOUT_STAMP, stamp_of

from ..harness import tamper


def test_the_stamp_is_the_layout_s_and_the_same_in_every_process(monkeypatch):
    again = subprocess.run(
        [sys.executable, "-c", "from photocost.workbook import stamp; print(stamp.LAYOUT_STAMP)"],
        capture_output=True, text=True, check=True,
    ).stdout.strip()  # fmt: skip
    assert again == LAYOUT_STAMP and len(LAYOUT_STAMP) == 8 and LAYOUT_STAMP.isalpha()
    text = stamp._layout_text()
    assert "layout.UNC_FIRST_ROW=6" in text and "formula_table.FORMULAS=" in text
    assert "0x" not in text  # no object's address: the same in every process
    monkeypatch.setattr(L, "UNC_FIRST_ROW", L.UNC_FIRST_ROW + 1)  # one row moved
    assert stamp._layout_text() != text
    assert stamp_of(GENERATOR) == LAYOUT_STAMP
    assert stamp_of("photocost 0.1.0") is None and stamp_of(3) is None


def test_a_built_workbook_names_its_generator_and_verifies_clean(built, verifier):
    ws = openpyxl.load_workbook(built["ada"])[L.ABOUT]
    assert ws[L.ABOUT_GENERATOR_CELL].value == GENERATOR
    assert ws[L.beside(L.ABOUT_GENERATOR_CELL)].value == "generator"
    report = verifier.verify(built["ada"])
    assert report.status == 0 and not any(f.kind == "other-generator" for f in report.findings)


def test_a_file_of_another_generator_names_it_first_and_still_fails(copy, verifier):
    for older in ("photocost 0.1.0", "photocost 0.1.0, layout 00000000"):
        tamper(copy, lambda wb, older=older: wb[L.ABOUT].__setitem__(L.ABOUT_GENERATOR_CELL, older))
        report = verifier.verify(copy)
        first = report.findings[0]
        assert (first.kind, first.sheet, first.cell) == (
            "other-generator",
            L.ABOUT,
            L.ABOUT_GENERATOR_CELL,
        )
        assert "photocost build --from FILE" in first.message and report.status == 1
        expected = "no layout stamp" if "layout" not in older else "layout 00000000"
        assert expected in first.message
