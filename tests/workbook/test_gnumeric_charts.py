"""The charts in Gnumeric: opened, every chart drawn and no dialog; saved, still verified.

openpyxl writes with lxml when it is importable, and lxml declared each namespace on the
element using it; Gnumeric dropped every chart so drawn, in a dialog on opening ("Dropping
missing object", issue 40). The generator writes every part in one form, its declarations
on the root (``photocost.workbook.canonical_xml``); these tests hold that with lxml
installed, as it is here (openpyxl then uses it), and with a part written either way.
"""

from __future__ import annotations

import gzip
import re
import subprocess
import zipfile
from xml.etree import ElementTree

import pytest

from photocost.workbook.build import build_workbook
from photocost.workbook.canonical_xml import canonical

from ..harness import require_gnumeric
from ..workbook.test_window_recalc import _scenario

CHARTS = 6  # the Risk sheet's three, the Uncertainty sheet's two, the GPS savings sheet's one
_DRAWN = re.compile(r"xl/(charts/chart|drawings/drawing)[0-9]+\.xml\Z")


def _tree(element: ElementTree.Element) -> tuple:
    """An element as what it means: names resolved to their namespaces, texts, children."""
    return (
        element.tag,
        sorted(element.attrib.items()),
        (element.text or "").strip(),
        (element.tail or "").strip(),
        [_tree(child) for child in element],
    )


def test_lxml_is_what_openpyxl_writes_with_here():
    # the case these tests are for: without lxml, openpyxl declares namespaces on the root
    from openpyxl.xml import LXML

    assert LXML


def test_a_part_written_either_way_has_one_form_and_means_the_same():
    lxml_form = (
        '<wsDr xmlns="urn:d"><graphicFrame><a:graphic xmlns:a="urn:a"><a:graphicData uri="u">'
        '<c:chart xmlns:c="urn:c" xmlns:r="urn:r" r:id="rId1"></c:chart></a:graphicData>'
        '</a:graphic></graphicFrame><t> xmlns:a="urn:x" is a text &#8594; &amp; stays one</t>'
        '<n v="a&quot;b&#10;c"/></wsDr>'
    )
    stdlib_form = (
        '<wsDr xmlns:a="urn:a" xmlns:c="urn:c" xmlns="urn:d" xmlns:r="urn:r"><graphicFrame>'
        '<a:graphic><a:graphicData uri="u"><c:chart r:id="rId1" /></a:graphicData></a:graphic>'
        '</graphicFrame><t> xmlns:a="urn:x" is a text \u2192 &amp; stays one</t>'
        '<n v="a&quot;b&#10;c" /></wsDr>'
    )
    one = canonical(lxml_form.encode())
    assert one == canonical(stdlib_form.encode())
    assert one.decode().startswith(
        '<wsDr xmlns="urn:d" xmlns:a="urn:a" xmlns:c="urn:c" xmlns:r="urn:r"><graphicFrame>'
    )
    assert '<c:chart r:id="rId1"/>' in one.decode() and "\u2192 &amp;" in one.decode()
    assert _tree(ElementTree.fromstring(one)) == _tree(ElementTree.fromstring(lxml_form))
    # a prefix bound to two namespaces cannot move: each declaration stays where it is
    two = '<r xmlns="urn:d"><a:x xmlns:a="urn:1"/><a:y xmlns:a="urn:2"/></r>'
    assert canonical(two.encode()).decode() == two


def test_every_chart_and_drawing_is_declared_at_its_root(tmp_path):
    path = tmp_path / "book.xlsx"
    build_workbook(_scenario("ada_county_risk.toml"), 50).save(path)
    with zipfile.ZipFile(path) as zf:
        drawn = [name for name in zf.namelist() if _DRAWN.match(name)]
        assert len([n for n in drawn if "/charts/" in n]) == CHARTS
        for name in drawn:
            text = re.sub(r"\A<\?[^>]*\?>\s*", "", zf.read(name).decode("utf-8"))
            assert "xmlns:" not in text[text.index(">") :], name


@pytest.mark.gnumeric
@pytest.mark.parametrize("name", ["ada_county_1978.toml", "ada_county_risk.toml"])
def test_gnumeric_opens_every_chart(tmp_path, name):
    ssconvert = require_gnumeric()
    path, native = tmp_path / "book.xlsx", tmp_path / "book.gnumeric"
    build_workbook(_scenario(name)).save(path)
    done = subprocess.run(
        [ssconvert, str(path), str(native)], capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    assert "Dropping missing object" not in done.stderr  # the dialog Gnumeric's window shows
    xml = gzip.decompress(native.read_bytes()).decode("utf-8")
    assert xml.count("<gnm:SheetObjectGraph") == CHARTS
