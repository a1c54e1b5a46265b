"""A chart as a reader sees it, in one canonical form for the generator's chart and a file's:
its kinds, each series' cells and how it is drawn, its axes and their scaling, its legend
(issue 39, item 4); where it stands and how large is :mod:`.chart_place`'s.

What an honest save by LibreOffice or Excel rewrites is left out or read as the same: the
spellings (namespaces, a colour's case, ``"$"`` or ``\\$`` in a format), the styles they
add (fonts, an outline, a plot area's fill), the axes' ids and the one-cell or two-cell
anchor; a line's width rounded to 1/100 mm (LibreOffice: 28,575 EMU → 28,440) within
:data:`WIDTH_RTOL`; a colour none is stated for (Gnumeric states none: the program's own).
A series made invisible, white or a hairline, an axis reversed, cut or unlabelled, data
labels shown: each a difference of this form.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from typing import Any

from .format_codes import canonical

__all__ = ["ChartShape", "canonical_ref", "chart_shape", "differences", "read_chart_part"]

C = "{http://schemas.openxmlformats.org/drawingml/2006/chart}"
A = "{http://schemas.openxmlformats.org/drawingml/2006/main}"
#: a line's width: LibreOffice keeps it in 1/100 mm (360 EMU)
WIDTH_RTOL = 0.02
#: the plot kinds of a chart part (the elements of a plot area that hold series)
KINDS = frozenset({
    "areaChart", "area3DChart", "lineChart", "line3DChart", "stockChart", "radarChart",
    "scatterChart", "pieChart", "pie3DChart", "doughnutChart", "barChart", "bar3DChart",
    "ofPieChart", "surfaceChart", "surface3DChart", "bubbleChart",
})  # fmt: skip
#: the kinds whose series are drawn as filled shapes (a bar, an area, a slice)
FILLED = frozenset({
    "barChart", "bar3DChart", "areaChart", "area3DChart", "pieChart", "pie3DChart",
    "doughnutChart", "ofPieChart",
})  # fmt: skip
#: the roles of a series' references
ROLES = ("tx", "cat", "val", "xVal", "yVal", "bubbleSize")
#: a data label's parts, each shown or not (the generator shows none)
SHOWN = ("showLegendKey", "showVal", "showCatName", "showSerName", "showPercent", "showBubbleSize")
#: the extension Gnumeric writes in the chart parts it saves
GNUMERIC_EXTENSION = "http://www.gnumeric.org/ext/spreadsheetml"
#: EMU in a centimetre (openpyxl's chart sizes)
EMU_PER_CM = 360_000


def _val(element: Any, path: str, default: str | None = None) -> str | None:
    found = element.find(path) if element is not None else None
    return found.get("val", default) if found is not None else default


def canonical_ref(text: str) -> str:
    """A reference or a literal text as every program spells it (``'Risk'!$J$5`` → ``RISK!J5``,
    a title's ``"trials"`` → ``TRIALS``)."""
    return text.replace("$", "").replace("'", "").replace('"', "").strip().upper()


@dataclass(frozen=True)
class Line:
    """How a series' line (or a bar's outline) is drawn: None for what the reader's default
    draws (the generator leaves it to the program)."""

    visible: bool
    colour: str | None
    width: float | None  # EMU
    dash: str | None
    alpha: float | None  # a colour's opacity, 0 to 1


@dataclass(frozen=True)
class SeriesShape:
    refs: tuple[tuple[str, str], ...]  # (role, reference or literal text)
    line: Line
    fill: Line  # a bar's or an area's fill (its width None)
    marker: str | None
    marker_fill: Line  # a marker's fill (its width None)
    labels: tuple[str, ...]  # the parts of its data labels shown
    #: its error bars: direction, type, values' kind, and the plus and minus references
    error_bars: tuple[str, ...] = ()


@dataclass(frozen=True)
class AxisShape:
    tag: str  # valAx, catAx, dateAx, serAx
    deleted: bool
    orientation: str
    minimum: float | None
    maximum: float | None
    log_base: float | None
    number_format: str | None
    tick_labels: str
    crosses_at: float | None
    display_units: str | None


@dataclass(frozen=True)
class PlotShape:
    kind: str
    direction: str | None  # a bar chart's bar or col
    grouping: str | None
    series: tuple[SeriesShape, ...]


@dataclass(frozen=True)
class ChartShape:
    plots: tuple[PlotShape, ...]
    axes: tuple[AxisShape, ...]
    legend: str | None  # its position, None without one
    #: saved by Gnumeric (its extension in the part), which drops a series' error bars, draws
    #: the series' line in their colour and titles it with their cells
    gnumeric: bool = False


def _number(text: str | None) -> float | None:
    try:
        return float(text) if text is not None else None
    except ValueError:
        return float("nan")  # a number no reader reads: never the generator's


def _line(properties: Any, which: str) -> Line:
    """A shape's line (``which`` = "ln") or fill ("fill") from its ``spPr``."""
    if properties is None:
        return Line(True, None, None, None, None)
    holder = properties.find(f"{A}ln") if which == "ln" else properties
    if holder is None:
        return Line(True, None, None, None, None)
    visible = holder.find(f"{A}noFill") is None
    colour, alpha = None, None
    solid = holder.find(f"{A}solidFill")
    if solid is not None and len(solid):
        first = solid[0]
        colour = f"{first.tag.rpartition('}')[2]}:{(first.get('val') or '').lower()}"
        for part in first:
            if part.tag == f"{A}alpha":
                alpha = (_number(part.get("val")) or 0.0) / 100_000
    elif holder.find(f"{A}gradFill") is not None or holder.find(f"{A}pattFill") is not None:
        colour = "a gradient or pattern"
    width = _number(holder.get("w")) if which == "ln" else None
    dash = _val(holder, f"{A}prstDash") if which == "ln" else None
    return Line(visible, colour, width, dash, alpha)


def _series(element: Any) -> SeriesShape:
    refs = []
    for role in ROLES:
        holder = element.find(f"{C}{role}")
        if holder is None:
            continue
        formula = holder.findtext(f".//{C}f")
        literal = holder.findtext(f"{C}v")
        refs.append((role, canonical_ref(formula if formula is not None else literal or "")))
    properties = element.find(f"{C}spPr")
    labels = element.find(f"{C}dLbls")
    shown = tuple(
        part for part in SHOWN if labels is not None and _val(labels, f"{C}{part}") in ("1", "true")
    )
    delete = labels is not None and _val(labels, f"{C}delete") in ("1", "true")
    return SeriesShape(
        refs=tuple(refs),
        line=_line(properties, "ln"),
        fill=_line(properties, "fill"),
        marker=_val(element, f"{C}marker/{C}symbol"),
        marker_fill=_line(element.find(f"{C}marker/{C}spPr"), "fill"),
        labels=() if delete else shown,
        error_bars=_error_bars(element.find(f"{C}errBars")),
    )


def _error_bars(element: Any) -> tuple[str, ...]:
    if element is None:
        return ()
    refs = (canonical_ref(element.findtext(f"{C}{k}//{C}f") or "") for k in ("plus", "minus"))
    kinds = (_val(element, f"{C}{k}") or "" for k in ("errDir", "errBarType", "errValType"))
    return (*kinds, *refs)


def _axis(element: Any) -> AxisShape:
    scaling = element.find(f"{C}scaling")
    number = element.find(f"{C}numFmt")
    units = element.find(f"{C}dispUnits")
    return AxisShape(
        tag=element.tag.rpartition("}")[2],
        deleted=_val(element, f"{C}delete", "0") in ("1", "true"),
        orientation=_val(scaling, f"{C}orientation", "minMax") or "minMax",
        minimum=_number(_val(scaling, f"{C}min")),
        maximum=_number(_val(scaling, f"{C}max")),
        log_base=_number(_val(scaling, f"{C}logBase")),
        number_format=canonical(number.get("formatCode", "")) if number is not None else None,
        tick_labels=_val(element, f"{C}tickLblPos", "nextTo") or "nextTo",
        crosses_at=_number(_val(element, f"{C}crossesAt")),
        display_units=None if units is None else "set",
    )


def chart_shape(root: Any) -> ChartShape:
    """The canonical form of a chart part's root (``chartSpace``)."""
    area = root.find(f"{C}chart/{C}plotArea")
    plots, axes = [], []
    for element in area if area is not None else ():
        tag = element.tag.rpartition("}")[2]
        if tag in KINDS:
            plots.append(
                PlotShape(
                    kind=tag,
                    direction=_val(element, f"{C}barDir"),
                    grouping=_val(element, f"{C}grouping"),
                    series=tuple(_series(s) for s in element.findall(f"{C}ser")),
                )
            )
        elif tag in ("valAx", "catAx", "dateAx", "serAx"):
            axes.append(_axis(element))
    legend = root.find(f"{C}chart/{C}legend")
    position = None if legend is None else _val(legend, f"{C}legendPos", "r")
    gnumeric = any(e.get("uri") == GNUMERIC_EXTENSION for e in root.iter(f"{A}ext"))
    return ChartShape(tuple(plots), tuple(axes), position, gnumeric)


def _close(a: float | None, b: float | None, rtol: float) -> bool:
    if a is None or b is None:
        return a is b
    return abs(a - b) <= rtol * max(abs(a), abs(b))


def _line_differences(want: Line, got: Line, what: str) -> list[tuple[str, Any, Any]]:
    found = []
    if want.visible != got.visible:
        found.append((f"{what} drawn", want.visible, got.visible))
    if want.colour is not None and got.colour not in (want.colour, None):
        # none stated is the program's own colour (Gnumeric writes none on a save)
        found.append((f"{what}'s colour", want.colour, got.colour))
    if want.colour is None and got.colour is not None and not want.visible:
        found.append((f"{what}'s colour", None, got.colour))
    if (got.alpha if got.alpha is not None else 1.0) < (want.alpha or 1.0):
        found.append((f"{what}'s opacity", want.alpha or 1.0, got.alpha))
    if want.width is not None and not _close(want.width, got.width, WIDTH_RTOL):
        found.append((f"{what}'s width (EMU)", want.width, got.width))
    if want.width is None and got.width is not None and got.width < 6_350:  # under 0.5 pt
        found.append((f"{what}'s width (EMU)", None, got.width))
    if want.dash not in (None, "solid") and want.dash != got.dash:
        found.append((f"{what}'s dash", want.dash, got.dash))
    if want.dash in (None, "solid") and got.dash not in (None, "solid"):
        found.append((f"{what}'s dash", want.dash, got.dash))
    return found


def differences(want: ChartShape, got: ChartShape) -> list[tuple[str, Any, Any]]:
    """Each way ``got`` (a file's chart) is drawn otherwise than ``want`` (the generator's):
    (what, the generator's, the file's)."""
    found: list[tuple[str, Any, Any]] = []
    kinds = [(p.kind, p.direction, p.grouping, len(p.series)) for p in want.plots]
    got_kinds = [(p.kind, p.direction, p.grouping, len(p.series)) for p in got.plots]
    if kinds != got_kinds:
        return [("the chart's kinds and series", kinds, got_kinds)]
    # a reference of the chart's in a role: LibreOffice gives a combined chart's bars the
    # categories of its line
    shared = {ref for plot in want.plots for series in plot.series for ref in series.refs}
    for plot, other in zip(want.plots, got.plots, strict=True):
        for n, (series, theirs) in enumerate(zip(plot.series, other.series, strict=True), 1):
            what = f"series {n}"
            # Gnumeric's loss on an honest save (ChartShape.gnumeric): the bars, the title
            # and the line; the series' cells and markers still compared
            lossy = got.gnumeric and bool(series.error_bars) and not theirs.error_bars
            if series.error_bars != theirs.error_bars and not lossy:
                found.append((f"{what}'s error bars", series.error_bars, theirs.error_bars))
            refs, their_refs = dict(series.refs), dict(theirs.refs)
            if lossy:
                refs.pop("tx", None)
                their_refs.pop("tx", None)
            added = {role: ref for role, ref in their_refs.items() if role not in refs}
            if {r: their_refs.get(r) for r in refs} != refs or any(
                (role, ref) not in shared for role, ref in added.items()
            ):
                found.append((f"{what}'s cells", refs, their_refs))
            if plot.kind in FILLED:  # a bar is its fill; its outline the program's
                found += _line_differences(series.fill, theirs.fill, f"{what}'s fill")
            elif not lossy:
                found += _line_differences(series.line, theirs.line, f"{what}'s line")
            if (series.marker or "none") != (theirs.marker or "none") and series.marker:
                found.append((f"{what}'s marker", series.marker, theirs.marker))
            if series.marker not in (None, "none"):
                found += _line_differences(
                    series.marker_fill, theirs.marker_fill, f"{what}'s marker's fill"
                )
            if series.labels != theirs.labels:
                found.append((f"{what}'s data labels", series.labels, theirs.labels))
    if [a.tag for a in want.axes] != [a.tag for a in got.axes]:
        found.append(("the axes", [a.tag for a in want.axes], [a.tag for a in got.axes]))
        return found
    for n, (axis, theirs) in enumerate(zip(want.axes, got.axes, strict=True), 1):
        for field in AxisShape.__dataclass_fields__:
            a, b = getattr(axis, field), getattr(theirs, field)
            if field == "number_format" and (a is None or b is None):
                continue  # the format of the series' cells, written or not
            if field == "tick_labels" and "none" not in (a, b):
                continue  # beside the axis or at its low end: Gnumeric writes the one
            if a != b and not (isinstance(a, float) and _close(a, b, 1e-9)):
                found.append((f"axis {n} ({axis.tag})'s {field.replace('_', ' ')}", a, b))
    if want.legend != got.legend:
        found.append(("the legend's position", want.legend, got.legend))
    return found


def read_chart_part(package: zipfile.ZipFile, name: str) -> ChartShape:
    """A chart part of the package in its canonical form (defusedxml: the file is untrusted)."""
    from defusedxml.ElementTree import fromstring

    return chart_shape(fromstring(package.read(name)))
