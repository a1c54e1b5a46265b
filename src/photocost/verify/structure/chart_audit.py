"""The charts, as a reader draws them: each series over the generator's cells and each text
the generator's. A chart part is read once (:func:`read_charts`), with the values it cached
when it was saved, which the numbers stage compares with its cells' saved values
(:mod:`..numbers.chart_caches`).
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from typing import Any

from ..findings import Finding
from .chart_shape import canonical_ref

__all__ = [
    "ChartPart",
    "audit_charts",
    "chart_references",
    "read_charts",
]

_CHART = "{http://schemas.openxmlformats.org/drawingml/2006/chart}"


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
