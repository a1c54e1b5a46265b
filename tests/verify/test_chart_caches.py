"""A chart's cached points (what a reader that does not calculate draws) are its cells' saved
values: a chart forged to draw other numbers is a finding at the cell it misdraws."""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import openpyxl
import pytest

from photocost.boundary.open_workbook import saved_values
from photocost.verify.findings import Report
from photocost.verify.numbers.chart_caches import cached_refs, check_chart_caches
from photocost.verify.structure.chart_audit import read_charts

from ..conftest import FIXTURES
from ..verify.test_verify_trust import _with_parts

SAVED = FIXTURES / "libreoffice-saved.xlsx"
CHART1 = "xl/charts/chart1.xml"  # the Risk sheet's S-curve: its first series over Risk!J5:J27


def _checked(path: Path) -> Report:
    """The caches' check alone, over the file's own saved values."""
    charts = read_charts(zipfile.ZipFile(path))
    report = Report(str(path))
    saved = saved_values(path.read_bytes(), cached_refs(charts), str(path))
    check_chart_caches(report, charts, saved)
    return report


def _forged(tmp_path: Path, change) -> Path:
    def edit(name: str, data: bytes) -> bytes:
        if name != CHART1:
            return data
        changed = change(data.decode()).encode()
        assert changed != data
        return changed

    return _with_parts(SAVED, tmp_path / "forged.xlsx", {}, edit)


def test_libreoffice_s_caches_are_its_cells_values():
    charts = read_charts(zipfile.ZipFile(SAVED))
    refs = cached_refs(charts)
    # every chart LibreOffice saved caches its points: the S-curve, the histogram, the
    # tornado's and the GPS savings' bars (counted in the file: 13 series over 8 sheets' cells)
    assert len(charts) >= 5 and ("Risk", "J5") in refs and len(refs) > 100
    assert _checked(SAVED).findings == []


_FIRST = re.compile(r'(<c:numCache>.*?<c:pt idx="0"><c:v>)([^<]+)(</c:v>)', re.S)


def _first_point_as(text: str, value) -> str:
    """The chart with its first cached number (the S-curve's x at Risk!J5) replaced by
    ``value(old)``."""
    found = _FIRST.search(text)
    assert found, "LibreOffice's chart caches its first series' points"
    new = value(float(found.group(2)))
    return text[: found.start(2)] + new + text[found.end(2) :]


def test_a_point_forged_is_a_finding_at_its_cell(tmp_path):
    risk = openpyxl.load_workbook(SAVED, data_only=True, read_only=True)["Risk"]
    cell = next(risk.iter_rows(min_row=5, max_row=5, min_col=10, max_col=10))[0].value  # J5
    report = _checked(_forged(tmp_path, lambda t: _first_point_as(t, lambda v: repr(2 * v))))
    found = [(f.kind, f.sheet, f.cell, f.expected, f.found) for f in report.findings]
    assert found == [("stale-values", "Risk", "J5", pytest.approx(cell), repr(2 * cell))]


def test_a_point_beyond_its_range_or_over_an_empty_cell_is_a_finding(tmp_path):
    def extra(text: str) -> str:  # a 24th point on the 23 cells J5:J27
        return text.replace("</c:numCache>", '<c:pt idx="23"><c:v>1</c:v></c:pt></c:numCache>', 1)

    report = _checked(_forged(tmp_path, extra))
    assert [(f.sheet, f.cell, f.found) for f in report.findings] == [
        ("Risk", "J27 (point 24 of 23)", "1")
    ]


def test_verify_reports_a_forged_chart(tmp_path, verifier):
    report = verifier.verify(_forged(tmp_path, lambda t: _first_point_as(t, lambda v: "0")))
    assert ("stale-values", "Risk", "J5") in {(f.kind, f.sheet, f.cell) for f in report.findings}
    assert report.status == 1


def test_a_date_is_drawn_as_its_serial_number():
    # openpyxl reads a date-formatted number as a date; a chart caches the number: 2026-12-21
    # is day 46,377 of Excel's 1900 system (45,658 is 2025-01-01; + 365 days of 2025, + 354 of
    # 2026 before 21 December)
    import datetime

    from photocost.verify.structure.chart_audit import ChartPart, Series

    chart = ChartPart(
        "xl/charts/chart1.xml",
        (),
        (
            Series(
                "Bid!$B$3:$B$4",
                True,
                ((0, "46377"), (1, "46378")),
            ),
        ),
    )
    report = Report("dated")
    saved = {("Bid", "B3"): datetime.datetime(2026, 12, 21), ("Bid", "B4"): 46379.0}
    check_chart_caches(report, [chart], saved)
    assert [(f.cell, f.expected, f.found) for f in report.findings] == [("B4", 46379.0, "46378")]


def test_the_caches_compared_are_bounded_for_all_charts_together():
    # a file of many charts over large ranges would make verify read sheets it skips
    from photocost.verify.numbers.chart_caches import MAX_POINTS
    from photocost.verify.structure.chart_audit import ChartPart, Series

    charts = [
        ChartPart(
            f"xl/charts/chart{n}.xml",
            (),
            (Series(f"Trials!${col}$1:${col}$5000", True, ((0, "1"),)),),
        )
        for n, col in enumerate("ABCD", start=1)
    ]
    refs = cached_refs(charts)
    assert MAX_POINTS == 10_000 and len(refs) == 10_000  # the first two charts' columns
    assert {cell[0] for _, cell in refs} == {"A", "B"}
    wide = Series("Trials!$A$1:$B$5001", True, ((0, "1"),))
    assert cached_refs([ChartPart("xl/charts/chart1.xml", (), (wide,))]) == set()
