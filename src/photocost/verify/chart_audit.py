"""The charts, as a reader draws them: each series over the generator's cells, each text the
generator's, and each cached point its cell's saved value.

A chart part holds, beside each series' reference, a cache of the values it drew when it was
saved (``numCache``, ``strCache``): what a reader that does not calculate (a preview, Protected
View) draws. The cells' own saved values are compared with a recomputation
(:mod:`.saved_values`); a point of a cache is compared here with its cell's saved value, so a
chart forged to draw other numbers than its cells is a ``stale-values`` finding like a forged
cell. The generator writes no caches; Excel and LibreOffice write their own on a save. A
category's label of a number is cached as the number formatted (``$100,000``): labels are
compared where the cell holds text, numbers where the series draws numbers.
"""

from __future__ import annotations

import math
import zipfile
from dataclasses import dataclass
from typing import Any

from openpyxl.utils.cell import get_column_letter, range_boundaries

from ..boundary.recalc import Ref
from .chart_shape import canonical_ref
from .findings import Finding, Report
from .saved_values import STALE_RTOL, _is_number, as_serial

__all__ = [
    "ChartPart",
    "audit_charts",
    "cached_refs",
    "chart_references",
    "check_chart_caches",
    "read_charts",
]

_CHART = "{http://schemas.openxmlformats.org/drawingml/2006/chart}"
#: the cells whose cached points are compared, all charts together (the generator's series
#: span a few hundred; a series over others is the series audit's finding, and a file of many
#: charts over large ranges must not make verify read sheets it otherwise skips)
MAX_POINTS = 10_000


@dataclass(frozen=True)
class Series:
    """One reference of a chart (a series' values or categories) and the points it cached."""

    formula: str
    numeric: bool  # a numRef's cache (numbers), else a strRef's (texts)
    points: tuple[tuple[int, str], ...]  # (index, cached text)


@dataclass(frozen=True)
class ChartPart:
    """A chart part, read once: its texts (references, titles) and its series' caches."""

    name: str
    texts: tuple[tuple[str, str], ...]  # (tag: f or t, text)
    series: tuple[Series, ...]


def read_charts(package: zipfile.ZipFile) -> list[ChartPart]:
    """Every chart part of the package, parsed once (defusedxml: the file is untrusted)."""
    from defusedxml.ElementTree import fromstring

    charts = []
    for name in package.namelist():
        if not (name.startswith("xl/charts/chart") and name.endswith(".xml")):
            continue
        root = fromstring(package.read(name))
        texts = tuple(
            (tag, element.text)
            for element in root.iter()
            if (tag := element.tag.rpartition("}")[2]) in ("f", "t") and element.text
        )
        series = []
        for kind in ("numRef", "strRef"):
            for ref in root.iter(f"{_CHART}{kind}"):
                formula = ref.findtext(f"{_CHART}f") or ""
                points = tuple(
                    (int(pt.get("idx", "-1")), pt.findtext(f"{_CHART}v") or "")
                    for cache in ref
                    if cache.tag in (f"{_CHART}numCache", f"{_CHART}strCache")
                    for pt in cache.iter(f"{_CHART}pt")
                    if (pt.get("idx") or "").isdigit()
                )
                series.append(Series(formula, kind == "numRef", points))
        charts.append(ChartPart(name, texts, tuple(series)))
    return charts


def chart_references(generator: Any) -> set[str]:
    """Every reference, series title and text of the generator's charts, canonical (an honest
    save writes a title as a text formula: ``"trials"``)."""
    found = set()
    for ws in generator.worksheets:
        for chart in ws._charts:
            for element in chart._write().iter():
                tag = element.tag.rpartition("}")[2]
                if tag in ("f", "v", "t") and element.text:
                    found.add(canonical_ref(element.text))
    return found


def audit_charts(charts: list[ChartPart], generator: Any) -> list[Finding]:
    """Each chart's series over the generator's cells and its texts (titles, axis titles) the
    generator's: a series pointed elsewhere or a title rewritten is a finding (a chart that is
    missing is not: Gnumeric drops every chart on an honest save). What a drawing holds
    besides its charts, a text box or a picture, is the element audit's."""
    if not charts:
        return []
    known = chart_references(generator)
    return [
        Finding(
            "presentation",
            "",
            "",
            f"a {'series' if tag == 'f' else 'text'} of {chart.name}",
            "the generator's",
            text,
        )
        for chart in charts
        for tag, text in chart.texts
        if text.strip() and canonical_ref(text) not in known
    ]


def _cells(formula: str) -> tuple[str, list[str]] | None:
    """A series' reference as its sheet and its cells in the order of its points; None for
    what is no range of cells (a title's literal text) or a range too large to compare."""
    sheet, bang, area = formula.rpartition("!")
    if not bang:
        return None
    try:
        first_col, first_row, last_col, last_row = range_boundaries(area.replace("$", ""))
    except (TypeError, ValueError):
        return None
    if None in (first_col, first_row, last_col, last_row):
        return None  # a whole row or column
    if (last_col - first_col + 1) * (last_row - first_row + 1) > MAX_POINTS:
        return None  # before a range's cells are listed
    sheet = sheet.strip()
    if sheet.startswith("'") and sheet.endswith("'"):
        sheet = sheet[1:-1].replace("''", "'")
    cells = [
        f"{get_column_letter(col)}{row}"
        for row in range(first_row, last_row + 1)
        for col in range(first_col, last_col + 1)
    ]
    return sheet, cells


def _cached(charts: list[ChartPart]):
    """(chart, series, sheet, cells) for each series with a cache over a range of cells, up to
    :data:`MAX_POINTS` cells in all."""
    budget = MAX_POINTS
    for chart in charts:
        for series in chart.series:
            where = _cells(series.formula) if series.points else None
            if where is None:
                continue
            budget -= len(where[1])
            if budget < 0:
                return
            yield chart, series, *where


def cached_refs(charts: list[ChartPart]) -> set[Ref]:
    """The cells whose saved values the charts' caches are compared with."""
    return {(sheet, cell) for _, _, sheet, cells in _cached(charts) for cell in cells}


def _number(text: str) -> float | None:
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def check_chart_caches(report: Report, charts: list[ChartPart], saved: dict[Ref, Any]) -> None:
    """Each cached point is its cell's saved value (``saved``: (sheet, cell) → the value the
    file saves there, None for none): a number within :data:`STALE_RTOL` of the series' largest,
    a text exactly; a point beyond its range, or where the cell saves nothing, is a finding."""
    before = len(report.findings)
    for chart, series, sheet, cells in _cached(charts):
        values = [as_serial(saved.get((sheet, cell))) for cell in cells]
        scale = max((abs(v) for v in values if _is_number(v)), default=0.0)
        for index, text in series.points:
            cell = cells[index] if index < len(cells) else None
            value = values[index] if cell is not None else None
            if series.numeric:
                drawn = _number(text)
                if _is_number(value) and drawn is not None:
                    if abs(drawn - value) <= STALE_RTOL * max(abs(value), scale):
                        continue
                elif value is None and drawn is None:
                    continue
            elif isinstance(value, str) and value == text:
                continue
            elif _is_number(value) or (value is None and text == ""):
                continue  # a number's label, formatted: not compared
            what = f"a point cached in {chart.name}, saved in the file"
            shown = cell if cell is not None else f"{cells[-1]} (point {index + 1} of {len(cells)})"
            report.findings.append(Finding("stale-values", sheet, shown, what, value, text))
    if len(report.findings) > before:
        report.notes.append(
            f"{len(report.findings) - before} points the charts cached disagree with their cells' "
            "saved values (what a reader that does not calculate draws)"
        )
