"""A large sheet's plain number cells are read once (by the untrusted check) and put into
openpyxl's worksheet as its own reader makes them: the workbook is the same, cell for cell, as
openpyxl's whole read of the file, for an honest LibreOffice save and for every shape of cell
the shortcut must leave to openpyxl (merged, linked, commented, dated, out of order, prefixed,
spaced, typed otherwise)."""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import openpyxl
import pytest
from openpyxl.comments import Comment
from openpyxl.styles import Border, Side

from photocost.boundary.open_workbook import workbook_from_bytes, workbook_from_checked
from photocost.boundary.plain_cells import BULK_CELLS, MAX_RANGED
from photocost.boundary.untrusted import MAX_CELLS, WorkbookRefused, inspect_untrusted
from photocost.workbook import layout as L

from ..conftest import SAVED_GROUP
from ..verify.test_verify_trust import _with_parts

SHEET = "xl/worksheets/sheet1.xml"


def _value(value):
    """A cell's value as comparable text (an array formula is an object without equality)."""
    return (type(value).__name__, getattr(value, "text", value), getattr(value, "ref", None))


def _dump(wb) -> dict:
    """Everything of each sheet's cells a reader of the workbook sees, in order."""
    sheets = {}
    for ws in wb._sheets:
        cells = [
            (
                key,
                type(c).__name__,
                _value(c.value),
                c.data_type,
                tuple(c._style or ()),
                repr(c.comment and c.comment.text),
                repr(c.hyperlink and c.hyperlink.target),
            )
            for key, c in getattr(ws, "_cells", {}).items()
        ]
        merged = sorted(str(r) for r in ws.merged_cells.ranges) if hasattr(ws, "_cells") else []
        sheets[ws.title] = (cells, merged, getattr(ws, "max_row", None))
    return sheets


def _both(path: Path):
    """The check's census, and the workbook read with and without the shortcut."""
    checked = inspect_untrusted(path)
    return checked.census, workbook_from_checked(checked), workbook_from_bytes(checked.data)


def _numbers(path: Path, rows: int = BULK_CELLS // 4 + 50, edit=None) -> Path:
    """A sheet of ``rows`` × 5 numbers (each a plain cell), after ``edit`` of the workbook."""
    wb = openpyxl.Workbook()
    ws = wb.active
    for row in range(1, rows + 1):
        for column in range(1, 6):
            ws.cell(row, column, row * 10 + column + (0.5 if column % 2 else 0))
    if edit is not None:
        edit(ws)
    wb.save(path)
    return path


def _rewrite(path: Path, change) -> Path:
    """The file with its first sheet's XML changed by ``change`` (text → text)."""

    def edit(name: str, data: bytes) -> bytes:
        return change(data.decode()).encode() if name == SHEET else data

    return _with_parts(path, path.with_name(f"rewritten-{path.name}"), {}, edit)


def test_a_large_sheet_of_numbers_is_read_once_and_the_same(tmp_path):
    census, once, whole = _both(_numbers(tmp_path / "numbers.xlsx"))
    assert len(census.trimmed[SHEET].cells) == 5 * (BULK_CELLS // 4 + 50)
    xml = census.trimmed[SHEET].xml
    assert b"<c " not in xml and xml.count(b"<row ") == BULK_CELLS // 4 + 50  # rows are left
    assert _dump(once) == _dump(whole)


def test_a_small_sheet_is_left_to_openpyxl(tmp_path):
    census, once, whole = _both(_numbers(tmp_path / "small.xlsx", rows=BULK_CELLS // 5 - 1))
    assert census.trimmed == {}
    assert _dump(once) == _dump(whole)


def _specials(ws) -> None:
    """Merged ranges over numbers (with a border the merge spreads), a hyperlink on one and
    over a range, dates and times by their formats, text, a formula, a boolean."""
    thick = Side(style="thick")
    ws["B3"].border = Border(top=thick, left=thick, right=thick, bottom=thick)
    ws.merge_cells("B3:D5")
    ws.merge_cells("A900:E901")
    ws["C20"].hyperlink = "https://example.com/c20"
    ws["E30"].number_format = "yyyy-mm-dd"
    ws["A31"].number_format = "[h]:mm:ss"
    ws["B32"].number_format = "d-mmm-yy"
    ws["B32"].value = 2_958_466  # past 9999-12-31: openpyxl makes it an error, with a warning
    ws["D40"] = "text"
    ws["D41"] = "=D40&1"
    ws["D42"] = True


def test_cells_openpyxl_redoes_afterwards_are_left_to_it(tmp_path):
    path = _numbers(tmp_path / "specials.xlsx", edit=_specials)
    with pytest.warns(UserWarning, match="B32 is marked as a date"):
        census, once, whole = _both(path)
    cut = {(row, column) for row, column, _, _ in census.trimmed[SHEET].cells}
    assert (3, 2) not in cut and (4, 3) not in cut and (900, 5) not in cut  # merged
    assert (20, 3) not in cut  # its hyperlink
    assert (30, 5) in cut and (32, 2) in cut  # dated by style, cut and made dates alike
    assert _dump(once) == _dump(whole)
    assert once.active["E30"].is_date and once.active["B32"].value == "#VALUE!"


def test_a_comment_sends_the_sheet_back_to_openpyxl(tmp_path):
    def comment(ws):
        ws["B7"].comment = Comment("checked", "estimator")

    census, once, whole = _both(_numbers(tmp_path / "commented.xlsx", edit=comment))
    assert SHEET in census.trimmed  # cut, then read whole: openpyxl made B7 for its comment
    assert _dump(once) == _dump(whole)
    assert once.active["B7"].comment.text == "checked" and once.active["B7"].value == 72


@pytest.mark.parametrize(
    "change, trimmed",
    [
        # two cells swapped (out of order): the whole part is openpyxl's
        (
            lambda x: (
                x.replace('<c r="A2"', '<c r="Z0"')
                .replace('<c r="B2"', '<c r="A2"')
                .replace('<c r="Z0"', '<c r="B2"')
            ),
            False,
        ),
        # a cell written twice: openpyxl keeps the last copy, so the part is its
        (lambda x: x.replace('<c r="B3"', '<c r="B2"', 1), False),
        # a cell without an address: placed by openpyxl's count
        (lambda x: x.replace('<c r="C4" ', "<c ", 1), False),
        # the main namespace under a prefix: not cut as written
        (
            lambda x: re.sub(r"<(/?)(c|v)([ >])", r"<\1x:\2\3", x).replace(
                "<worksheet ",
                '<worksheet xmlns:x="http://schemas.openxmlformats.org/spreadsheetml/2006/main" ',
                1,
            ),
            False,
        ),
        # a hyperlink over 12,500 cells: more than the cells cut around (MAX_RANGED)
        (
            lambda x: x.replace(
                "</sheetData>",
                "</sheetData><hyperlinks><hyperlink "
                'ref="A1:E2500" display="x" location="A1"/></hyperlinks>',
            ),
            False,
        ),
        # spaced, doubled or strange values, other types and attributes stay openpyxl's
        (
            lambda x: (
                x.replace("<v>11.5</v>", "<v> 11.5</v>")
                .replace("<v>12</v>", "<v>12</v><v>13</v>")
                .replace('<c r="C1" t="n"><v>13.5</v>', '<c r="C1" t="n" cm="1"><v>13.5</v>')
                .replace('<c r="D1" t="n"><v>14</v>', '<c r="D1" t="e"><v>#N/A</v>')
                .replace('<c r="E1" t="n"><v>15.5</v>', '<c r="E1" t="n"><v>1_5</v>')
            ),
            True,
        ),
    ],
    ids=["out-of-order", "twice", "unaddressed", "prefixed", "huge-link", "odd-cells"],
)
def test_what_is_not_plain_stays_openpyxls(tmp_path, change, trimmed):
    assert MAX_RANGED < 2500 * 5  # the hyperlink case covers more than is cut around
    path = _rewrite(_numbers(tmp_path / "edited.xlsx"), change)
    census, once, whole = _both(path)
    assert (SHEET in census.trimmed) is trimmed
    if trimmed:
        cut = {(row, column) for row, column, _, _ in census.trimmed[SHEET].cells}
        assert not cut & {(1, 1), (1, 2), (1, 3), (1, 4), (1, 5)}
        assert (2, 1) in cut
    assert _dump(once) == _dump(whole)


@pytest.mark.parametrize("element", ["mergeCell", "hyperlink"])
def test_a_range_over_the_whole_sheet_is_refused_before_anything_makes_its_cells(tmp_path, element):
    # openpyxl makes a cell for each cell a merged range or a hyperlink covers: one over the
    # whole sheet would make 17 billion (verify hung); refused, by the check, in words
    holder = {"mergeCell": "mergeCells", "hyperlink": "hyperlinks"}[element]
    huge = f'<{holder}><{element} ref="A1:XFD1048576"/></{holder}>'
    path = _rewrite(
        _numbers(tmp_path / "huge.xlsx", rows=10),
        lambda x: x.replace("</sheetData>", "</sheetData>" + huge),
    )
    with pytest.raises(WorkbookRefused, match=f"more than {MAX_CELLS:,} cells .A1:XFD1048576"):
        inspect_untrusted(path)


@SAVED_GROUP
@pytest.mark.libreoffice
def test_a_libreoffice_save_reads_the_same_without_parsing_its_trials_twice(
    saved_by_libreoffice,
):
    # the Trials sheet LibreOffice saves holds every trial's numbers: read once, the same.
    # What openpyxl is given of that part is counted: its trimmed XML, under a twentieth of
    # the part (223 KB of 5.96 MB). The time it saves is not asserted: measured alone, 1.3 s
    # of processor time against 2.3 s; beside the rest of the suite the two swung either way
    path = saved_by_libreoffice["ada"]
    checked = inspect_untrusted(path)
    trials = [part for part, t in checked.census.trimmed.items() if len(t.cells) > 100_000]
    assert len(trials) == 1
    with zipfile.ZipFile(path) as zf:
        whole_part = zf.getinfo(trials[0]).file_size
    assert len(checked.census.trimmed[trials[0]].xml) < whole_part / 20
    once, whole = workbook_from_checked(checked), workbook_from_bytes(checked.data)
    assert once.sheetnames == whole.sheetnames and L.TRIALS in once.sheetnames
    assert _dump(once) == _dump(whole)
