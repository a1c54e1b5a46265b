"""Charts compared element by element: each series' cells and how it is drawn, the axes and
their scaling, data labels, the legend, and where each chart stands and how large (issue 39,
item 4). Each forgery is made in the chart parts of the committed file LibreOffice saved, whose
honest form verifies clean (LibreOffice rewrites every chart part: its spellings, widths in
1/100 mm, two-cell anchors); Gnumeric's committed save verifies clean too
(test_verify_trust.test_committed_files_saved_by_other_programs_verify_clean)."""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import pytest
from openpyxl import Workbook

from photocost.verify.structure.chart_place import EMU_PER_PX, Anchor, cells_extent
from photocost.verify.verifier import Verifier
from photocost.workbook import layout as L

from ..conftest import FIXTURES

SAVED = FIXTURES / "libreoffice-saved.xlsx"
S_CURVE, HISTOGRAM, SAVINGS = "xl/charts/chart1.xml", "xl/charts/chart2.xml", "xl/charts/chart6.xml"
RISK_DRAWING = "xl/drawings/drawing1.xml"


def _first(pattern: str, replacement: str):
    def edit(text: str) -> str:
        changed, count = re.subn(pattern, replacement, text, count=1)
        assert count == 1, pattern
        return changed

    return edit


#: what a forger does to a chart → (part, edit, the finding's words)
FORGERIES = {
    "the S-curve's line made invisible": (
        S_CURVE,
        _first(r'<a:ln w="28440"><a:solidFill><a:srgbClr val="1f4e79"/></a:solidFill>',
               '<a:ln w="28440"><a:noFill/>'),
        "series 1's line drawn",
    ),
    "the S-curve's line in the background's white": (
        S_CURVE,
        _first(r'(<a:ln w="28440"><a:solidFill><a:srgbClr val=")1f4e79', r"\1ffffff"),
        "series 1's line's colour",
    ),
    "the S-curve's line a hairline": (
        S_CURVE, _first(r'<a:ln w="28440">', '<a:ln w="360">'), "series 1's line's width",
    ),
    "the cost axis reversed": (
        S_CURVE, _first(r'<c:orientation val="minMax"/>', '<c:orientation val="maxMin"/>'),
        "axis 1 (valAx)'s orientation",
    ),
    "the cost axis cut below the P80": (
        S_CURVE,
        _first(r'<c:orientation val="minMax"/></c:scaling>',
               '<c:orientation val="minMax"/><c:max val="100000"/></c:scaling>'),
        "axis 1 (valAx)'s maximum",
    ),
    "the cost axis's labels hidden": (
        S_CURVE, _first(r'<c:tickLblPos val="nextTo"/>', '<c:tickLblPos val="none"/>'),
        "axis 1 (valAx)'s tick labels",
    ),
    "the cost axis in thousands": (
        S_CURVE,
        _first(r"<c:majorTickMark", '<c:dispUnits><c:builtInUnit val="thousands"/></c:dispUnits>'
               "<c:majorTickMark"),
        "axis 1 (valAx)'s display units",
    ),
    "the trials' series pointed at the normal curve's cells": (
        S_CURVE, _first(r"Risk!\$J\$5:\$J\$27", "Risk!$K$5:$K$27"), "series 1's cells",
    ),
    "values shown as data labels": (
        S_CURVE, _first(r'<c:showVal val="0"/>', '<c:showVal val="1"/>'),
        "series 1's data labels",
    ),
    "the legend moved over the plot": (
        S_CURVE, _first(r'<c:legendPos val="b"/>', '<c:legendPos val="tr"/>'),
        "the legend's position",
    ),
    "the histogram's bars made transparent": (
        HISTOGRAM,
        _first(r'(<c:ser>.*?<c:spPr><a:solidFill><a:srgbClr val="1f4e79")/>',
               r'\1><a:alpha val="0"/></a:srgbClr>'),
        "series 1's fill's opacity",
    ),
    "a bar chart turned into lines": (
        SAVINGS, lambda t: t.replace("c:barChart>", "c:lineChart>"), "the chart's kinds",
    ),
    "the savings' bars without fill": (
        SAVINGS, _first(r'<a:solidFill><a:srgbClr val="1f4e79"/></a:solidFill>', "<a:noFill/>"),
        "series 1's fill drawn",
    ),
    "the S-curve anchored over the results table": (
        RISK_DRAWING, _first(r"<xdr:row>32</xdr:row>", "<xdr:row>3</xdr:row>"),
        "its top-left cell",
    ),
    "the S-curve shrunk to a dot": (
        RISK_DRAWING,
        lambda t: _first(r'<a:ext cx="5759640" cy="3239640"/>', '<a:ext cx="9525" cy="9525"/>')(
            _first(r"<xdr:to><xdr:col>2</xdr:col><xdr:colOff>692280</xdr:colOff>"
                   r"<xdr:row>49</xdr:row><xdr:rowOff>1080</xdr:rowOff></xdr:to>",
                   "<xdr:to><xdr:col>0</xdr:col><xdr:colOff>9525</xdr:colOff>"
                   "<xdr:row>32</xdr:row><xdr:rowOff>9525</xdr:rowOff></xdr:to>")(t)),
        "its size",
    ),
}  # fmt: skip

#: where each part's chart stands: its sheet and top-left cell
PLACES = {
    S_CURVE: (L.RISK, L.RISK_CURVE_CHART_CELL),
    HISTOGRAM: (L.RISK, L.RISK_HISTOGRAM_CELL),
    SAVINGS: (L.SAVINGS, L.SAVINGS_CHART_CELL),
    RISK_DRAWING: (L.RISK, L.RISK_CURVE_CHART_CELL),
}


def _forged(tmp_path: Path, part: str, edit) -> Path:
    path = tmp_path / "forged.xlsx"
    with zipfile.ZipFile(SAVED) as src, zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == part:
                data = edit(data.decode()).encode()
            dst.writestr(item, data)
    return path


@pytest.fixture(scope="module")
def verifier():
    return Verifier()


def test_the_committed_libreoffice_save_has_every_chart_as_the_generator_draws_it(verifier):
    assert not [f for f in verifier.verify(SAVED).findings if "chart" in f.what]


@pytest.mark.parametrize("what", list(FORGERIES))
def test_a_chart_drawn_otherwise_is_a_finding_at_its_place(tmp_path, verifier, what):
    part, edit, words = FORGERIES[what]
    report = verifier.verify(_forged(tmp_path, part, edit))
    sheet, cell = PLACES[part]
    found = [f for f in report.findings if f.kind == "presentation" and words in f.what]
    assert [(f.sheet, f.cell) for f in found][:1] == [(sheet, cell)], (what, report.findings)
    assert report.status == 1


def test_a_two_cell_anchor_s_size_is_its_cells_by_excel_s_rule():
    # ECMA-376 18.3.1.13: a column of width w (characters) is trunc((256 w + trunc(128/7))
    # / 256 × 7) pixels in Calibri 11; a 15-point row 190,500 EMU. By hand: columns of 42 and
    # 15 characters are 294 and 105 pixels; a chart from A1 to C3 + 100 px, 20,000 EMU is
    # (294 + 105 + 100) px wide and 2 × 190,500 + 20,000 EMU high
    ws = Workbook().active
    ws.column_dimensions["A"].width, ws.column_dimensions["B"].width = 42, 15
    anchor = Anchor(0, 0, 0, 0, None, (2, 100 * EMU_PER_PX, 2, 20_000))
    assert cells_extent(ws, anchor) == ((294 + 105 + 100) * EMU_PER_PX, 2 * 190_500 + 20_000)


def test_the_calibration_record_s_error_bars_removed_is_a_finding(tmp_path, verifier):
    # the record's chart draws each job's P10 to P90 as error bars; Gnumeric drops them on an
    # honest save (test_honest_edits: every scenario saved by Gnumeric verifies clean), a
    # file of any other program that drops them is a finding
    from photocost.workbook.build import build_workbook

    from ..workbook.test_window_recalc import _scenario

    built = tmp_path / "calibrated.xlsx"
    build_workbook(_scenario("ada_county_calibrated.toml"), 30).save(built)
    assert not verifier.verify(built).findings
    path = tmp_path / "no-bars.xlsx"
    with zipfile.ZipFile(built) as src, zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename.startswith("xl/charts/chart") and b"errBars" in data:
                data = re.sub(rb"<errBars>.*?</errBars>", b"", data)
            dst.writestr(item, data)
    found = [f for f in verifier.verify(path).findings if "error bars" in f.what]
    assert [(f.sheet, f.cell) for f in found] == [(L.CALIBRATION, f"A{L.CAL_RECORD_CHART_ROW}")]
