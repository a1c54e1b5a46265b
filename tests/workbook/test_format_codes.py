"""Number formats read whole (issue 39, item 4): two spellings of one format are one, learnt
from the committed LibreOffice save (tests/fixtures/libreoffice-saved.xlsx: every pair of
formats it wrote for the generator's), and any other difference, in any section, is one."""

from __future__ import annotations

import io

import openpyxl
import pytest

from photocost.project.scenario import default_scenario
from photocost.verify.structure.format_codes import canonical
from photocost.workbook.build import build_workbook

from ..conftest import FIXTURES


def test_every_format_libreoffice_rewrote_reads_as_the_generators():
    buffer = io.BytesIO()
    build_workbook(default_scenario()).save(buffer)
    want = openpyxl.load_workbook(buffer)
    got = openpyxl.load_workbook(FIXTURES / "libreoffice-saved.xlsx")
    rewritten = set()
    for ws in want.worksheets:
        for key, cell in ws._cells.items():
            other = got[ws.title]._cells.get(key) if ws.title in got.sheetnames else None
            if other is None or cell.value is None or cell.number_format == "General":
                continue  # a General cell takes what LibreOffice gives a formula's cell
            if cell.number_format != other.number_format:
                rewritten.add((cell.number_format, other.number_format))
    # the spellings it uses: \\$ for "$", "-$" for -"$", \\— for "—", \\- in a date, ;; at the end
    assert {"\\$#,##0", "yyyy\\-mm\\-dd"} <= {b for _, b in rewritten}, rewritten
    assert [pair for pair in rewritten if canonical(pair[0]) != canonical(pair[1])] == []


@pytest.mark.parametrize(
    ("one", "other"),
    [
        ('"$"#,##0', '"€"#,##0'),  # another currency
        ('"$"#,##0', "[$€-407]#,##0"),  # a locale's currency
        ('"$"#,##0', '"$"###\\.##'),  # a literal point: $1885.72 for $188,572
        ('"$"#,##0;-"$"#,##0;"—"', '"$"#,##0;-"$"#,##0;"$12,500.00"'),  # the zero section
        ('"$"#,##0;-"$"#,##0', '"$"#,##0;("$"#,##0)'),  # the negative section
        ("General", 'General;General;General;"We are sure."'),  # the text section
        ("General", "General;General;General;"),  # a text hidden
        ("0.0%", "0.0"),
    ],
)
def test_any_other_difference_in_any_section_is_one(one, other):
    assert canonical(one) != canonical(other)


def test_a_code_is_read_into_its_sections_and_tokens():
    # by hand: literal text merged across quotes, escapes and bare literals; a locale's
    # currency as its symbol; a colour as written
    assert canonical('[Red]-"$"\\ #,##0.00_);[$$-409]0') == (
        (("code", "[red]"), ("text", "-$ "), ("code", "#,##0.00_)")),
        (("text", "$"), ("code", "0")),
    )
