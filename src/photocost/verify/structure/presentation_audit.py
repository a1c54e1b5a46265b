"""Presentation changes that can hide a result: reported as warnings of their own kind.

A number stays right but nobody sees it: a hidden row, column or sheet; a number format that
shows no number (``;;;``); text the colour of its background; a conditional format (which can
do either); a data validation or a sheet's protection removed. Spreadsheet programs rewrite
formats and colours on every save (LibreOffice writes ``"$"#,##0`` as ``\\$#,##0``, fonts as
explicit black), so only what can hide is compared, not the spelling of a style.
"""

from __future__ import annotations

import colorsys
import re
from dataclasses import dataclass, field
from typing import Any

from openpyxl.styles.colors import COLOR_INDEX
from openpyxl.utils import column_index_from_string

from ...workbook.address import cell as cell_at
from ...workbook.style import FOOTER_FIRM, FOOTER_NAME, FRACTION, cut_name
from ..findings import Finding
from .cell_audit import style_key
from .editable_audit import validation_map
from .format_codes import canonical, plain_number

__all__ = ["Palette", "audit_presentation", "hides_numbers", "shows_another_number"]

_QUOTED = re.compile(r'"[^"]*"|\\.|\[[^\]]*\]|_.|\*.')


def hides_numbers(number_format: str | None) -> bool:
    """Whether a number format shows no digits for a positive number (``;;;``, ``"OK"``)."""
    if not number_format or number_format.upper() == "GENERAL":
        return False
    positive = _positive(number_format)
    if "GENERAL" in positive.upper():
        return False
    return not re.search(r"[0#?]", _QUOTED.sub("", positive))


#: the theme's colours in the order a cell's ``theme`` index counts them (light before dark)
_THEME_ORDER = ("lt1", "dk1", "lt2", "dk2", "accent1", "accent2", "accent3", "accent4",
                "accent5", "accent6", "hlink", "folHlink")  # fmt: skip
_A = "{http://schemas.openxmlformats.org/drawingml/2006/main}"
#: the indexes past the palette: the system's text and background colours
_SYSTEM = {64: "000000", 65: "FFFFFF"}
#: two colours closer than this on every channel cannot be told apart on paper or screen
_NEAR = 0x18
#: the smallest font a person reads (points)
_LEGIBLE = 6


def _theme(theme: bytes | str | None) -> tuple[dict[int, str], dict[str, str]]:
    """A theme part's colour scheme by a cell's theme index (RRGGBB; a system colour by the
    colour it was saved with) and its fonts by scheme; openpyxl's own theme when the workbook
    has none."""
    from defusedxml.ElementTree import fromstring

    if not theme:
        from openpyxl.writer.theme import theme_xml as theme
    root = fromstring(theme)
    colours: dict[int, str] = {}
    for index, name in enumerate(_THEME_ORDER):
        value = None
        for child in root.iterfind(f"{_A}themeElements/{_A}clrScheme/{_A}{name}/*"):
            value = child.get("lastClr") if child.tag == f"{_A}sysClr" else child.get("val")
        if value and re.fullmatch(r"[0-9A-Fa-f]{6}", value):
            colours[index] = value.upper()
    fonts = {}
    for scheme_name in ("minor", "major"):
        latin = root.find(f"{_A}themeElements/{_A}fontScheme/{_A}{scheme_name}Font/{_A}latin")
        if latin is not None and latin.get("typeface"):
            fonts[scheme_name] = latin.get("typeface")
    return colours, fonts


def _tinted(rgb: str, tint: float) -> str:
    """A colour lightened (``tint`` > 0) or darkened (< 0) as spreadsheets apply a tint: by
    its luminance in HLS."""
    if not tint:
        return rgb
    hue, light, saturation = colorsys.rgb_to_hls(
        *(int(rgb[i : i + 2], 16) / 255 for i in (0, 2, 4))
    )
    light = light * (1 + tint) if tint < 0 else light * (1 - tint) + tint
    red, green, blue = colorsys.hls_to_rgb(hue, min(max(light, 0.0), 1.0), saturation)
    return "".join(f"{round(c * 255):02X}" for c in (red, green, blue))


@dataclass(frozen=True)
class Palette:
    """How one workbook's colours resolve: its indexed palette (the legacy one unless the
    styles part gives its own) and its theme's colours, tints applied."""

    indexed: tuple[str, ...]
    theme: dict[int, str]
    #: the theme's fonts by the scheme a cell's font names (``minor``, ``major``)
    fonts: dict[str, str] = field(default_factory=dict)

    @classmethod
    def of(cls, workbook: Any) -> Palette:
        """The workbook's own palette and theme (the tamperer may have redefined either)."""
        custom = [str(c)[-6:].upper() for c in getattr(workbook, "_colors", None) or ()]
        indexed = tuple(custom or (c[-6:].upper() for c in COLOR_INDEX))
        return cls(indexed, *_theme(getattr(workbook, "loaded_theme", None)))

    def font_name(self, font: Any) -> str:
        """The typeface a cell's text shows in: the theme's when the font names its scheme."""
        scheme = getattr(font, "scheme", None)
        return (self.fonts.get(scheme) if scheme else None) or getattr(font, "name", None) or ""

    def rgb(self, colour: Any) -> str | None:
        """A colour as RRGGBB: given as RGB, or resolved through the index or the theme."""
        if colour is None:
            return None
        kind, found = getattr(colour, "type", None), None
        rgb = getattr(colour, "rgb", None)
        if kind == "rgb" and isinstance(rgb, str) and len(rgb) >= 6:
            found = rgb[-6:].upper()
        elif kind == "indexed" and isinstance(colour.indexed, int):
            index = colour.indexed
            found = _SYSTEM.get(index) or (
                self.indexed[index] if 0 <= index < len(self.indexed) else None
            )
        elif kind == "theme":
            found = self.theme.get(colour.theme)
        return _tinted(found, float(getattr(colour, "tint", 0) or 0)) if found else None


def _close(a: str, b: str) -> bool:
    return all(abs(int(a[i : i + 2], 16) - int(b[i : i + 2], 16)) < _NEAR for i in (0, 2, 4))


#: typefaces whose letters and digits are pictures (a number in them reads as symbols)
SYMBOL_FONTS = frozenset({"wingdings", "wingdings 2", "wingdings 3", "webdings", "symbol",
                          "marlett", "zapf dingbats", "dingbats"})  # fmt: skip


def _unreadable(cell: Any, palette: Palette) -> str | None:
    """Why a cell's text cannot be read, if it cannot: the colour of its background or nearly
    (white on no fill counts), too small, or in a typeface of symbols; colours and the
    theme's fonts as the cell's workbook resolves them."""
    size = getattr(cell.font, "sz", None)
    if size is not None and size < _LEGIBLE:
        return f"{size:g} pt, too small to read"
    typeface = palette.font_name(cell.font)
    if typeface.strip().lower() in SYMBOL_FONTS:
        return f"in {typeface} (symbols)"
    colour = getattr(cell.font, "color", None)
    # no colour, or "auto": the window's text colour, black as every program shows it
    automatic = colour is None or getattr(colour, "auto", None) is True
    font = "000000" if automatic else palette.rgb(colour)
    fill = cell.fill
    solid = fill is not None and fill.fill_type == "solid"
    background = (palette.rgb(fill.fgColor) if solid else "FFFFFF") or "FFFFFF"
    if font is not None and _close(font, background):
        return f"#{font} on #{background}"
    return None


def _positive(number_format: str) -> str:
    """The format's section for a positive number (its first)."""
    return number_format.split(";")[0]


#: the percent formats a spreadsheet gives a cell when "15%" is typed into it (Excel ``0%``
#: or ``0.00%``): on an editable fraction (:data:`~photocost.workbook.style.FRACTION`) they
#: show the fraction's own value, as a percent
_TYPED_PERCENT = re.compile(r"0(\.0+)?%")


def shows_another_number(want: str | None, got: str | None) -> bool:
    """Whether the file's format shows a number other than the generator's would: scaled by a
    thousand (a comma after the last digit), by a hundred (a percent the generator lacks, but
    for an editable fraction typed as a percent), or with a digit written in as text (``"1"0``,
    ``\\1#``)."""
    if not got or got == want or got.upper() == "GENERAL":
        return False
    if want == FRACTION and _TYPED_PERCENT.fullmatch(got):
        return False
    positive = _positive(got)
    literals = "".join(m.group(0) for m in _QUOTED.finditer(positive))
    bare = _QUOTED.sub("", positive)
    scaled = re.search(r"[0#?],+(?![0#?])", bare) is not None
    percent = "%" in bare and "%" not in _QUOTED.sub("", _positive(want or ""))
    return scaled or percent or re.search(r"\d", literals) is not None


def _width(ws: Any, letter: str) -> float:
    """A column's width as a reader sees it: its own, or its group's (LibreOffice writes B-E
    as one), or the sheet's default."""
    index = column_index_from_string(letter)
    for dim in ws.column_dimensions.values():
        low, high = dim.min or 0, dim.max or 0
        if low <= index <= high and dim.width:
            return float(dim.width)
    return float(ws.sheet_format.defaultColWidth or 8.43)


def _canonical_area(area: Any) -> str:
    return str(area or "").replace("$", "").replace("'", "").upper()


#: an empty section's code at a text's end (openpyxl reads ``&CPage &P of &N&R`` so when the
#: right-hand section is empty)
_EMPTY_SECTION = re.compile(r"&[LCR]$")
#: (a name now, the name as the file was built) pairs
Renames = tuple[tuple[str, str], ...]


def _escaped(name: str) -> str:
    return name.replace("&", "&&")  # a header's code starts with "&"


def _page(ws: Any, renames: Renames = ()) -> tuple[Any, ...]:
    """What prints: the print area, every header and footer section, the first page's and
    even pages' too (the generator writes none), whether they differ; the rows repeated on
    every page are not: Gnumeric drops them on an honest save, and they hide nothing. The
    footer's left and right sections name the project, the firm and the bid's number as
    they were when the file was built (a footer holds no formula): ``renames`` (each name now
    → as built) gives the generator's footer as it wrote it then."""

    def text(part: Any, side: str) -> str:
        return _EMPTY_SECTION.sub("", getattr(getattr(part, side), "text", None) or "")

    def built(words: str) -> str:
        for now, then in renames:
            for cut in (None, FOOTER_NAME, FOOTER_FIRM):  # a footer cuts a name to fit
                words = words.replace(_escaped(cut_name(now, cut)), _escaped(cut_name(then, cut)))
        return words

    header = tuple(text(ws.oddHeader, side) for side in ("left", "center", "right"))
    footer = tuple(built(text(ws.oddFooter, side)) for side in ("left", "center", "right"))
    # the first page's and the even pages' own, each section (the generator writes none)
    others = tuple(
        text(getattr(ws, part), side)
        for part in ("evenHeader", "evenFooter", "firstHeader", "firstFooter")
        for side in ("left", "center", "right")
    )
    flags = (bool(ws.HeaderFooter.differentFirst), bool(ws.HeaderFooter.differentOddEven))
    texts = (header, footer, others, flags)
    return (_canonical_area(ws.print_area), texts)


def _finding(sheet: str, cell: str, what: str, expected: Any, found: Any) -> Finding:
    return Finding("presentation", sheet, cell, what, expected, found)


#: an honest program may round a width: narrower than this share of the generator's is a
#: change (a wider column is fine)
_SIZE_TOLERANCE = 0.9
#: the lowest a row with content may be: one line of 8-point text (Gnumeric writes 12.8 for
#: the default; the generator fits some rows to their text at the inputs it was built with)
_LOWEST_ROW = 8


def _sizes(sheet: str, want_ws: Any, got_ws: Any) -> list[Finding]:
    """Columns no narrower than the generator's (within the tolerance), and rows with content
    no lower than a line."""
    findings = []
    for letter, dim in list(want_ws.column_dimensions.items()):
        if dim.width and _width(got_ws, letter) < _SIZE_TOLERANCE * dim.width:
            findings.append(
                _finding(
                    sheet,
                    f"{letter}1",
                    f"column {letter}'s width",
                    dim.width,
                    _width(got_ws, letter),
                )
            )
    rows = {cell.row for cell in want_ws._cells.values() if cell.value is not None}
    for row in sorted(rows):
        want = want_ws.row_dimensions[row].ht if row in want_ws.row_dimensions else None
        got = got_ws.row_dimensions[row].ht if row in got_ws.row_dimensions else None
        # a row fit to its text is as tall as the text the file was built with: an honest
        # edit of the inputs leaves it so, so only a row too low to show a line is a change
        if got is not None and got < _LOWEST_ROW and not (want is not None and want < _LOWEST_ROW):
            findings.append(
                _finding(sheet, cell_at(1, row), f"row {row}'s height", want or "the default", got)
            )
    return findings


def audit_presentation(
    sheet: str,
    want_ws: Any,
    got_ws: Any,
    palettes: tuple[Palette, Palette],
    renames: Renames = (),
) -> list[Finding]:
    """What the file hides that the generator shows, on one sheet (``palettes``: how the
    generator's workbook and the file resolve their colours, :meth:`Palette.of` each;
    ``renames``: the names its footers were built with, :func:`_page`)."""
    findings = []
    if want_ws.sheet_state == "visible" and got_ws.sheet_state != "visible":
        findings.append(_finding(sheet, "", "the sheet", "visible", got_ws.sheet_state))
    if want_ws.protection.sheet and not got_ws.protection.sheet:
        findings.append(_finding(sheet, "", "sheet protection", "on", "off"))
    for row, dim in got_ws.row_dimensions.items():
        if (dim.hidden or (dim.ht is not None and dim.ht < 1)) and not want_ws.row_dimensions[
            row
        ].hidden:
            findings.append(_finding(sheet, cell_at(1, row), f"row {row}", "shown", "hidden"))
    for letter, dim in got_ws.column_dimensions.items():
        if (dim.hidden or (dim.width is not None and 0 < dim.width < 0.5)) and not (
            want_ws.column_dimensions[letter].hidden
        ):
            findings.append(_finding(sheet, f"{letter}1", f"column {letter}", "shown", "hidden"))
    if len(got_ws.conditional_formatting) > len(want_ws.conditional_formatting):
        findings.append(_finding(sheet, "", "conditional formatting", "none", "added"))
    found_rules = validation_map(got_ws)
    reported = set()
    for cell, dv in validation_map(want_ws).items():
        if cell not in found_rules and id(dv) not in reported:
            reported.add(id(dv))  # one finding per validation removed, at its first cell
            findings.append(_finding(sheet, cell, "data validation", dv.type, "removed"))
    findings += _sizes(sheet, want_ws, got_ws)
    if _page(got_ws) not in (_page(want_ws), _page(want_ws, renames)):
        findings.append(
            _finding(
                sheet,
                "",
                "what prints (area, titles, header, footer)",
                _page(want_ws),
                _page(got_ws),
            )
        )
    seen: dict[tuple, tuple[str, Any, Any] | None] = {}  # styles in pairs: a sheet has few
    known = {canonical(code) for code in (*want_ws.parent._number_formats, *_BUILT_IN)}
    for key, want in want_ws._cells.items():
        got = got_ws._cells.get(key)
        if want.value is None or got is None or got.value is None:
            continue
        pair = (style_key(want), style_key(got))
        if pair not in seen:
            seen[pair] = _style_change(want, got, palettes, known)
        change = seen[pair]
        if change is not None:
            findings.append(_finding(sheet, got.coordinate, *change))
    return findings


def _style_change(
    want: Any, got: Any, palettes: tuple[Palette, Palette], known: set
) -> tuple[str, Any, Any] | None:
    """How a found cell's style shows less than the generator's (what, expected, found), if
    it does: a number format not the generator's (every section, :mod:`.format_codes`), one
    that hides its number, an invisible font. ``known``: the generator's formats, which a
    program may give a cell the generator leaves General (LibreOffice formats a formula's
    cell as what it reads)."""
    if _format_differs(want.number_format, got.number_format, known) or (
        hides_numbers(got.number_format) and not hides_numbers(want.number_format)
    ):
        return "number format", want.number_format, got.number_format
    if _fill(got) not in ("none", "solid"):  # the generator's fills; a pattern can black out
        return "its fill", _fill(want), _fill(got)
    if _alignment(want) != _alignment(got):
        return "its alignment", _alignment(want), _alignment(got)
    unreadable = _unreadable(got, palettes[1])
    if unreadable and not _unreadable(want, palettes[0]):
        return "its text", "readable", unreadable
    return None


def _fill(cell: Any) -> str:
    """A cell's fill as its kind: none, solid, a pattern's name, or a gradient."""
    fill = cell.fill
    if fill is None:
        return "none"
    if getattr(fill, "tagname", "") == "gradientFill":
        return "gradient"
    return getattr(fill, "fill_type", None) or "none"


def _alignment(cell: Any) -> tuple[Any, ...]:
    """A cell's alignment as it shows: horizontal (general when unset), indent, rotation and
    shrinking (LibreOffice and Gnumeric write the defaults out, the generator leaves them
    unset). Its vertical alignment and wrapping are fitted to the row's texts at the inputs
    it was built with (style.fit_rows), so an honest edit moves them: not compared."""
    a = cell.alignment
    return (
        a.horizontal or "general",
        float(a.indent or 0),
        int(a.textRotation or 0),
        bool(a.shrink_to_fit),
    )


#: the built-in formats a program writes by their number (openpyxl names them by their code)
_BUILT_IN = ("General", "0", "0.00", "#,##0", "#,##0.00", "0%", "0.00%", "0.00E+00")


def _format_differs(want: str | None, got: str | None, known: set) -> bool:
    """Whether the file's number format is another than the generator's, every section read
    (:func:`.format_codes.canonical`); an editable fraction typed as a percent keeps its
    value (Excel and LibreOffice give it ``0%``), and a cell the generator leaves General may
    take one of the generator's own formats that shows the same number."""
    if canonical(want) == canonical(got):
        return False
    if want == FRACTION and _TYPED_PERCENT.fullmatch(got or ""):
        return False
    if plain_number(want) and plain_number(got):
        return False  # the same number to other decimals: the generator's pick by size
    general = canonical(want) == canonical("General")
    return not (general and canonical(got) in known and not shows_another_number(want, got))
