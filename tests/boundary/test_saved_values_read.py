"""The values a file saves, read from what the untrusted read recorded, are what openpyxl's own
``data_only`` read gives (the read-only pass verify made before, kept as the fallback)."""

from __future__ import annotations

import re
import warnings
import zipfile
from pathlib import Path

import openpyxl
import pytest

from photocost.boundary.open_workbook import (
    formula_saved_values,
    saved_values,
    workbook_from_bytes,
)
from photocost.boundary.untrusted import inspect_untrusted

from ..conftest import FIXTURES, ROOT
from ..verify.test_verify_trust import _with_parts


def _every_cell(path: Path) -> list[tuple[str, str]]:
    """Every written cell of every sheet but the trials' table, and one beyond each sheet."""
    with warnings.catch_warnings():  # Gnumeric's save has no default style: harmless
        warnings.filterwarnings("ignore", "Workbook contains no default style")
        wb = openpyxl.load_workbook(path, read_only=True)
    refs = []
    for ws in wb.worksheets:
        if ws.title == "Trials":
            continue
        for row in ws.iter_rows():
            refs += [(ws.title, c.coordinate) for c in row if hasattr(c, "coordinate")]
        refs.append((ws.title, f"A{(ws.max_row or 0) + 5}"))
    wb.close()
    return refs


def _both(path: Path, refs):
    checked = inspect_untrusted(path)
    found = workbook_from_bytes(checked.data)
    census = formula_saved_values(checked.census, found, zipfile.ZipFile(path), refs)
    return census, saved_values(checked.data, refs)


def _same(a: dict, b: dict) -> list:
    return [
        (k, a.get(k), b.get(k))
        for k in {*a, *b}
        if (a.get(k), type(a.get(k))) != (b.get(k), type(b.get(k)))
    ]


COMMITTED = ROOT / "workbook" / "photocost.xlsx"


@pytest.mark.parametrize("path", [FIXTURES / "libreoffice-saved.xlsx", COMMITTED])
def test_what_the_census_holds_is_what_openpyxl_reads(path):
    refs = _every_cell(path)
    census, openpyxl_read = _both(path, refs)
    assert census is not None and len(census) == len(openpyxl_read) > 3000
    assert _same(census, openpyxl_read) == []


def test_a_shared_string_s_result_falls_back_to_openpyxl(tmp_path):
    # Gnumeric saves a formula's text result as a shared string: the census leaves it to openpyxl
    refs = _every_cell(FIXTURES / "gnumeric-saved.xlsx")
    census, _ = _both(FIXTURES / "gnumeric-saved.xlsx", refs)
    assert census is None


#: the Checks sheet's first verdict and the Bid's date (a formula in a date format), saved as
#: each of the types a program may write
TYPED = [
    ("b", "1"),
    ("b", "0"),
    ("e", "#N/A"),
    ("str", "OK"),
    ("n", "46377"),
    ("n", "1.5E3"),
    ("d", "2026-12-21T00:00:00"),
    ("n", ""),
]


@pytest.mark.parametrize(("kind", "text"), TYPED, ids=[f"{k}={t or 'empty'}" for k, t in TYPED])
def test_every_type_of_saved_value_reads_as_openpyxl_reads_it(tmp_path, kind, text):
    saved = FIXTURES / "libreoffice-saved.xlsx"
    index = openpyxl.load_workbook(saved, read_only=True).sheetnames.index("Bid") + 1
    part = f"xl/worksheets/sheet{index}.xml"

    def edit(name: str, data: bytes) -> bytes:
        if name != part:
            return data
        value = f"<v>{text}</v>" if text else ""
        changed, count = re.subn(rb'<c r="C3"([^>]*?)( t="\w+")?>(<f[^>]*>[^<]*</f>)<v>[^<]*</v>',
                                 lambda m: b'<c r="C3"' + m.group(1) + f' t="{kind}">'.encode()
                                 + m.group(3) + value.encode(), data, count=1)  # fmt: skip
        assert count == 1, "the Bid's date is a formula with a saved value"
        return changed

    path = _with_parts(saved, tmp_path / "typed.xlsx", {}, edit)
    census, openpyxl_read = _both(path, [("Bid", "C3"), ("Bid", "C4")])
    assert census is not None
    assert _same(census, openpyxl_read) == []
