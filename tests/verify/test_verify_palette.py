"""How verify resolves a cell's colours: through the file's own palette and theme, tinted as
spreadsheets tint them. The expected colours are Excel's own theme picker's (its "Lighter" and
"Darker" rows, saved with these tints) and the legacy palette's published values."""

from __future__ import annotations

import pytest
from openpyxl import Workbook
from openpyxl.styles import Color

from photocost.verify.structure.presentation_audit import Palette

#: Excel's picker: (theme index, tint saved, the RGB it shows)
PICKER = [
    (0, -0.0499893185216834, "F2F2F2"),  # White, Background 1, Darker 5%
    (0, -0.1499984740745262, "D9D9D9"),  # White, Background 1, Darker 15%
    (0, -0.499984740745262, "808080"),  # White, Background 1, Darker 50%
    (1, 0.0499893185216834, "0D0D0D"),  # Black, Text 1, Lighter 5%
    (1, 0.34998626667073579, "595959"),  # Black, Text 1, Lighter 35%
    (1, 0.499984740745262, "7F7F7F"),  # Black, Text 1, Lighter 50%
]


@pytest.mark.parametrize(("theme", "tint", "rgb"), PICKER)
def test_a_theme_colour_is_tinted_as_excel_shows_it(theme, tint, rgb):
    palette = Palette.of(Workbook())  # openpyxl's own theme: white lt1, black dk1
    assert palette.rgb(Color(theme=theme, tint=tint)) == rgb


def test_indexed_colours_resolve_through_the_files_palette():
    legacy = Palette.of(Workbook())
    assert legacy.rgb(Color(indexed=2)) == "FF0000"  # the legacy palette's red
    assert legacy.rgb(Color(indexed=64)) == "000000"  # the system's text colour
    assert legacy.rgb(Color(indexed=99)) is None  # no such colour: nothing assumed
    wb = Workbook()
    wb._colors = ["00FFFFFF"] * 56  # a styles part with a palette of its own
    assert Palette.of(wb).rgb(Color(indexed=2)) == "FFFFFF"


def test_theme_colours_come_from_the_files_theme():
    wb = Workbook()
    assert Palette.of(wb).theme[1] == "000000" and Palette.of(wb).theme[0] == "FFFFFF"
    wb.loaded_theme = (
        b'<a:theme xmlns:a="http://schemas.openxmlformats.org/drawingml/2006/main">'
        b"<a:themeElements><a:clrScheme name='x'><a:dk1><a:srgbClr val='FEFEFE'/></a:dk1>"
        b"<a:lt1><a:sysClr val='window' lastClr='FFFFFF'/></a:lt1></a:clrScheme>"
        b"</a:themeElements></a:theme>"
    )
    palette = Palette.of(wb)
    assert palette.rgb(Color(theme=1)) == "FEFEFE" and palette.rgb(Color(theme=0)) == "FFFFFF"
    assert palette.rgb(Color(theme=5)) is None  # a slot the theme does not fill


def test_a_theme_without_its_elements_resolves_no_colour():
    # a theme part emptied: no colour or font is assumed for it, and nothing fails
    wb = Workbook()
    wb.loaded_theme = b'<a:theme xmlns:a="http://schemas.openxmlformats.org/drawingml/2006/main"/>'
    palette = Palette.of(wb)
    assert palette.theme == {} and palette.fonts == {}
    assert palette.rgb(Color(theme=1)) is None and palette.rgb(Color(indexed=2)) == "FF0000"
