"""Randomly damaged workbooks: refused or audited, never a traceback."""

from __future__ import annotations

import io
import zipfile

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from photocost.boundary.open_workbook import workbook_from_bytes
from photocost.boundary.untrusted import WorkbookRefused, read_untrusted
from photocost.project.scenario import default_scenario
from photocost.verify.structure.audit import audit
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    """A 10-trial workbook without the tornado (its bytes, and the generator's workbook to
    audit against): every kind of part and cell of the full one, read in two thirds the time."""
    wb = build_workbook(default_scenario(), 10, tornado=False)
    buffer = io.BytesIO()
    wb.save(buffer)
    return buffer.getvalue(), wb


def damaged_part(data: bytes, part_index: int, position: float, junk: bytes) -> bytes:
    """The workbook with junk written into one of its XML parts (re-zipped: CRCs hold)."""
    with zipfile.ZipFile(io.BytesIO(data)) as src:
        names = src.namelist()
        name = names[part_index % len(names)]
        out = io.BytesIO()
        with zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as dst:  # the junk is in the XML
            for item in names:
                body = src.read(item)
                if item == name:
                    at = int(position * len(body))
                    body = body[:at] + junk + body[at + len(junk) :]
                dst.writestr(item, body)
    return out.getvalue()


def refused_or_audited(path, data: bytes, expected) -> None:
    path.write_bytes(data)
    try:
        found = workbook_from_bytes(read_untrusted(path), shown=str(path))
    except WorkbookRefused as error:
        assert error.message  # refused, and says why
        return
    assert isinstance(audit(found, expected), list)


#: the same examples on every run (CI lands or not on the code, not on luck); run with
#: derandomize=False (locally) to look further
FUZZ = {
    "deadline": None,
    "derandomize": True,
    "suppress_health_check": [HealthCheck.function_scoped_fixture],
}


@settings(max_examples=200, **FUZZ)
@given(
    part=st.integers(min_value=0, max_value=60),
    position=st.floats(min_value=0, max_value=1),
    junk=st.binary(min_size=1, max_size=40)
    | st.sampled_from([b'"', b"<", b' r="ZZZ9"', b' s="99"', b' t="e"', b"</c>", b"&amp;"]),
)
def test_a_damaged_part_is_refused_or_audited(tmp_path, small, part, position, junk):
    data, expected = small
    refused_or_audited(tmp_path / "fuzz.xlsx", damaged_part(data, part, position, junk), expected)


@settings(max_examples=100, **FUZZ)
@given(cut=st.floats(min_value=0, max_value=1), flip=st.integers(min_value=0, max_value=255))
def test_truncated_or_flipped_bytes_are_refused(tmp_path, small, cut, flip):
    data, expected = small
    at = int(cut * (len(data) - 1))
    refused_or_audited(tmp_path / "cut.xlsx", data[:at], expected)
    flipped = data[:at] + bytes([data[at] ^ (flip or 1)]) + data[at + 1 :]
    refused_or_audited(tmp_path / "flip.xlsx", flipped, expected)


@pytest.mark.parametrize(("offset", "byte"), [(10, 99), (8, 1)])
def test_an_unknown_compression_method_or_encryption_is_refused(tmp_path, small, offset, byte):
    # found by the fuzz test: a flipped byte in the central directory names a compression
    # method zipfile does not know (NotImplementedError) or marks a member encrypted
    data = bytearray(small[0])
    directory = data.find(b"PK\x01\x02")
    data[directory + offset] = byte
    (tmp_path / "odd.xlsx").write_bytes(bytes(data))
    with pytest.raises(WorkbookRefused, match="damaged"):
        read_untrusted(tmp_path / "odd.xlsx")


def test_well_formed_xml_that_lxml_refuses_is_refused_not_raised(tmp_path, small):
    # found by the fuzz test above: a namespace URI broken by one byte ('http://purl.o%g/...')
    # is well formed for the checks, but lxml (openpyxl's parser when installed) refuses it
    data, _ = small
    with zipfile.ZipFile(io.BytesIO(data)) as src:
        core = src.read("docProps/core.xml")
    assert b"http://purl.org/dc/terms/" in core
    at = core.index(b"http://purl.org/dc/terms/") + len("http://purl.o")
    damaged = damaged_part(data, sorted_index(data, "docProps/core.xml"), at / len(core), b"%")
    path = tmp_path / "namespace.xlsx"
    path.write_bytes(damaged)
    try:
        workbook_from_bytes(read_untrusted(path), shown=str(path))
    except WorkbookRefused as error:
        assert "cannot be read as a workbook" in error.message
    else:  # without lxml, the standard library's parser reads it: then it is simply read
        pytest.importorskip("lxml")
        pytest.fail("lxml refuses this namespace: the workbook should have been refused")


def sorted_index(data: bytes, name: str) -> int:
    with zipfile.ZipFile(io.BytesIO(data)) as src:
        return src.namelist().index(name)


def test_a_formula_cell_gone_from_the_file_is_a_finding_not_a_traceback(small):
    # found by the fuzz test: a cell reference damaged to r="ZZZ9" takes a formula cell away
    data, expected = small
    found = workbook_from_bytes(data)
    sheet = found[L.MODEL]
    coord = L.OUTPUT_REFS["TPCOST"][1]
    cell = sheet[coord]
    del sheet._cells[(cell.row, cell.column)]
    findings = audit(found, expected)
    gone = [f for f in findings if (f.sheet, f.cell) == (L.MODEL, coord)]
    assert gone and gone[0].kind == "formula-constant" and gone[0].found is None


def test_a_validation_formula_that_does_not_read_is_a_finding(tmp_path, small):
    # hypothesis's find (a quote written into an input's validation rule): verify audited
    # it with openpyxl's tokenizer, which raised; an unreadable rule is now a changed one
    from photocost.verify.findings import Finding

    data, expected = small
    with zipfile.ZipFile(io.BytesIO(data)) as src:
        sheet = src.read("xl/worksheets/sheet1.xml").decode()
    assert "<formula1>AND(ISNUMBER(" in sheet  # an input's rule
    broken = sheet.replace("<formula1>AND(ISNUMBER(", '<formula1>AND(ISNUMBER("', 1).encode()
    out = io.BytesIO()
    with zipfile.ZipFile(io.BytesIO(data)) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.namelist():
            dst.writestr(item, broken if item == "xl/worksheets/sheet1.xml" else src.read(item))
    path = tmp_path / "quoted.xlsx"
    path.write_bytes(out.getvalue())
    found = workbook_from_bytes(read_untrusted(path), shown=str(path))
    findings = audit(found, expected)
    assert any(isinstance(f, Finding) and f.kind == "validation-changed" for f in findings)
