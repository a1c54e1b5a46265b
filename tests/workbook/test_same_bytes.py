"""Same scenario, same bytes: ``build`` writes the same file whatever optional packages the
machine has (issue 40). openpyxl serialises with lxml when it can import it and with the
standard library otherwise, and the two forms differed in nearly every part; the generator
writes one form (``photocost.workbook.canonical_xml``), zip entries dated alike, and the
package's stated times from ``SOURCE_DATE_EPOCH`` when it is set. Each build here is a whole
``photocost build`` process, as a user runs it."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile

import pytest

#: run before photocost: makes "import lxml" fail, as on a machine without it
_HIDE_LXML = """
import builtins, sys
_real = builtins.__import__
def _import(name, *args, **kwargs):
    if name == "lxml" or name.startswith("lxml."):
        raise ImportError(name)
    return _real(name, *args, **kwargs)
builtins.__import__ = _import
import openpyxl.xml
assert not openpyxl.xml.LXML
from photocost.cli import cli
cli(prog_name="photocost")
"""
_WITH_LXML = """
import openpyxl.xml
assert openpyxl.xml.LXML
from photocost.cli import cli
cli(prog_name="photocost")
"""


def _build(tmp_path, program: str, name: str, epoch: str = "1700000000") -> bytes:
    out = tmp_path / name
    env = {**os.environ, "SOURCE_DATE_EPOCH": epoch}
    scenario = "templates/ada_county_risk.toml"
    done = subprocess.run(
        [sys.executable, "-c", program, "build", scenario, "-o", str(out)],
        capture_output=True, text=True, env=env, timeout=300,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    return out.read_bytes()


def test_a_build_with_lxml_and_one_without_are_the_same_bytes(tmp_path):
    pytest.importorskip("lxml")
    with_lxml = _build(tmp_path, _WITH_LXML, "with.xlsx")
    without = _build(tmp_path, _HIDE_LXML, "without.xlsx")
    assert with_lxml == without
    with zipfile.ZipFile(tmp_path / "with.xlsx") as zf:
        core = zf.read("docProps/core.xml").decode()
        assert {i.date_time for i in zf.infolist()} == {(1980, 1, 1, 0, 0, 0)}
    # 1700000000 s after 1970 is 2023-11-14 22:13:20 UTC (by hand: 19,675 days and 80,000 s)
    assert "<dcterms:created" in core and core.count(">2023-11-14T22:13:20Z<") == 2


def test_the_stated_time_is_the_only_difference_between_two_epochs(tmp_path):
    first = _build(tmp_path, _WITH_LXML, "first.xlsx", "1700000000")
    second = _build(tmp_path, _WITH_LXML, "second.xlsx", "1700086400")
    with (
        zipfile.ZipFile(tmp_path / "first.xlsx") as a,
        zipfile.ZipFile(tmp_path / "second.xlsx") as b,
    ):
        differ = [n for n in a.namelist() if a.read(n) != b.read(n)]
    assert first != second and differ == ["docProps/core.xml"]
