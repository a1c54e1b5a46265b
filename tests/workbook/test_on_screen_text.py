"""Text on screen: no header word broken across lines, no title cut at its row's foot.

Measured with the fonts LibreOffice draws with here (``fc-match`` resolves Cambria and Calibri
as LibreOffice's substitution does: DejaVu on a Debian machine without Microsoft's fonts) and
Pillow's advance widths, at 100 % zoom (11 pt = 14.67 px): a column is as wide as its width in
the default font's digits, as LibreOffice and Excel size it. Issue 38 saw "paramet / er 1" on
the Inputs sheet and the firm's name cut at the foot on the Bid sheet.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from functools import cache

import openpyxl
import pytest
from PIL import ImageFont

from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..workbook.test_window_recalc import ZOO, _scenario

PX_PER_PT = 96 / 72


@cache
def _font(name: str, bold: bool, size: float, italic: bool = False) -> ImageFont.FreeTypeFont:
    if shutil.which("fc-match") is None:
        pytest.skip("fontconfig (fc-match) is not installed")
    pattern = name + (":bold" if bold else "") + (":italic" if italic else "")
    path = subprocess.run(
        ["fc-match", "-f", "%{file}", pattern], capture_output=True, text=True, check=True
    ).stdout
    return ImageFont.truetype(path, size=round(size * PX_PER_PT))


def _digit_px(wb) -> float:
    """The width of a digit in the workbook's default font: a column's unit."""
    default = wb._fonts[0]
    return _font(default.name or "Calibri", False, default.sz or 11).getlength("0")


def _width(ws, letter: str) -> float:
    """A column's width as the file gives it (its own or its group's), else Excel's default
    (openpyxl invents 13 for a column the file does not list)."""
    index = openpyxl.utils.column_index_from_string(letter)
    for dim in ws.column_dimensions.values():
        if (dim.min or 0) <= index <= (dim.max or 0) and dim.customWidth:
            return float(dim.width)
    return float(ws.sheet_format.defaultColWidth or 8.43)


def _merged(ws) -> set[str]:
    return {
        cell.coordinate
        for area in ws.merged_cells.ranges
        for row in ws.iter_rows(
            min_row=area.min_row, max_row=area.max_row, min_col=area.min_col, max_col=area.max_col
        )
        for cell in row
    }


def _book(tmp_path, name: str):
    """The scenario's workbook as saved and read back, and its default font's digit width."""
    path = tmp_path / f"{name}.xlsx"
    build_workbook(_scenario(name), 50).save(path)
    wb = openpyxl.load_workbook(path)
    return wb, _digit_px(wb)


def _labels(tmp_path, name: str):
    """Each text the generator writes (not a formula's result) outside merged cells, of the
    scenario's workbook: (sheet, cell, text, the room its column gives it in pixels)."""
    wb, digit = _book(tmp_path, name)
    for ws in wb.worksheets:
        merged = _merged(ws)
        for row in ws.iter_rows():
            for cell in row:
                text = cell.value
                if (
                    isinstance(text, str)
                    and not text.startswith("=")
                    and (cell.coordinate not in merged)
                ):
                    yield ws, cell, text, _width(ws, cell.column_letter) * digit - 3


@pytest.mark.parametrize("name", ZOO)
def test_no_bold_wrapped_header_breaks_a_word(tmp_path, name):
    broken = []
    for ws, cell, text, room in _labels(tmp_path, name):
        if not (cell.font.b and cell.alignment.wrap_text):
            continue
        font = _font(cell.font.name or "Calibri", True, cell.font.sz or 11)
        wide = [w for w in text.split() if font.getlength(w) > room]
        broken += [(ws.title, cell.coordinate, w) for w in wide]
    assert broken == []


def test_the_bid_s_firm_name_is_not_cut_at_its_row_s_foot(tmp_path):
    path = tmp_path / "bid.xlsx"
    build_workbook(_scenario("ada_county_1978.toml"), 50).save(path)
    ws = openpyxl.load_workbook(path)[L.BID]
    title = ws["A1"]
    line = _font(title.font.name or "Calibri", bool(title.font.b), title.font.sz).getbbox("Eg")
    needed_pt = (line[3] - line[1]) / PX_PER_PT  # from the cap's top to the descender's foot
    height = ws.row_dimensions[1].height
    assert height is not None and height >= needed_pt * 1.2, (height, needed_pt)


def _filled(ws, row: int, column: int) -> bool:
    return column >= 1 and ws.cell(row=row, column=column).value not in (None, "")


@pytest.mark.parametrize("name", ZOO)
def test_no_label_is_cut_by_its_neighbour(tmp_path, name):
    # a text on one line runs over into empty neighbours and is cut where one holds something:
    # every label the generator writes (not a formula's result) fits where it is shown
    cut = []
    for ws, cell, text, room in _labels(tmp_path, name):
        if "\n" in text or cell.alignment.wrap_text:
            continue
        side = {"right": -1, "center": 0}.get(cell.alignment.horizontal, 1)
        if side == 0 or not _filled(ws, cell.row, cell.column + side):
            continue  # centred (none is written so), or running over into an empty neighbour
        font = _font(cell.font.name or "Calibri", bool(cell.font.b), cell.font.sz or 11)
        if font.getlength(text) > room:
            cut.append((ws.title, cell.coordinate, text[:40]))
    assert cut == [], "\n".join(map(str, cut))


#: LibreOffice's window at 1366 × 768 (default toolbars, the sheet tabs and status bar) shows
#: the grid from y = 124 to y = 700 px (measured on a screenshot under Xvfb, issue 38)
GRID_PX = 700 - 124
ROW_PX = 20  # a row of the default font (11 pt, 15 pt high)
IN_VIEW = 10  # rows of the table below the frozen ones, at least


def _row_px(ws, row: int) -> float:
    """A row's height on screen: its own, else the tallest font's line (15 pt at least)."""
    given = ws.row_dimensions[row].height if row in ws.row_dimensions else None
    if given:
        return given * PX_PER_PT
    sizes = [c.font.sz or 11 for c in ws[row] if c.value is not None]
    return max(15.0, 1.3 * max(sizes, default=11)) * PX_PER_PT


@pytest.mark.parametrize("name", ["ada_county_1978.toml", "ada_county_risk.toml", "skewed"])
def test_frozen_panes_leave_the_table_in_view_on_a_laptop(tmp_path, name):
    wb, digit = _book(tmp_path, name)
    crowded = []
    for ws in wb.worksheets:
        pane = ws.sheet_view.pane
        if pane is None or pane.state != "frozen":
            continue
        rows, columns = int(pane.ySplit or 0), int(pane.xSplit or 0)  # how many are frozen
        frozen_px = sum(_row_px(ws, r) for r in range(1, rows + 1))
        if frozen_px + IN_VIEW * ROW_PX > GRID_PX:
            crowded.append((ws.title, "rows", round(frozen_px)))
        letters = [openpyxl.utils.get_column_letter(c) for c in range(1, columns + 1)]
        if sum(_width(ws, c) * digit for c in letters) > 1366 / 2:
            crowded.append((ws.title, "columns", letters))
    assert crowded == []


def _lines(font: ImageFont.FreeTypeFont, text: str, room: float) -> int:
    """How many lines ``text`` wraps to in ``room`` pixels, word by word as a cell wraps."""
    lines, line = 0, ""
    for paragraph in text.split("\n"):
        lines, line = lines + 1, ""
        for word in paragraph.split():
            longer = f"{line} {word}".strip()
            if line and font.getlength(longer) > room:
                lines, line = lines + 1, word
            else:
                line = longer
    return lines


@pytest.mark.parametrize("name", ["ada_county_1978.toml", "ada_county_risk.toml", "skewed"])
def test_wrapped_text_fits_its_row_s_given_height(tmp_path, name):
    # a row given a height (LibreOffice keeps it, not fitting its text) shows its wrapped texts
    # whole: the Trials sheet's meanings, the subtitles
    wb, digit = _book(tmp_path, name)
    cut = []
    for ws in wb.worksheets:
        merged = _merged(ws)
        for row, dim in ws.row_dimensions.items():
            if not dim.height:
                continue
            for cell in ws[row]:
                text = cell.value
                if not isinstance(text, str) or text.startswith("="):
                    continue
                if not cell.alignment.wrap_text or cell.coordinate in merged:
                    continue
                size = cell.font.sz or 11
                font = _font(cell.font.name or "Calibri", bool(cell.font.b), size, cell.font.i)
                room = _width(ws, cell.column_letter) * digit - 3
                ascent, descent = font.getmetrics()
                needed_pt = _lines(font, text, room) * (ascent + descent) / PX_PER_PT
                if needed_pt > dim.height:
                    cut.append((ws.title, cell.coordinate, round(needed_pt), dim.height))
    assert cut == [], cut


def _shown(value: float, code: str) -> str | None:
    """A number as a fixed-format code of the generator's shows it (None: General or a date,
    which LibreOffice fits to the column or which are not numbers on screen)."""
    if code == "General" or any(c in code for c in "ymd"):
        return None
    section = code.split(";")[1 if value < 0 and ";" in code else 0]
    literal = "".join(re.findall(r'"([^"]*)"', section))
    digits = re.sub(r'"[^"]*"', "", section).replace("-", "")
    percent = "%" in digits
    decimals = digits.partition(".")[2].partition("E")[0]
    fixed, optional = decimals.count("0"), decimals.count("#")
    size = abs(value) * (100 if percent else 1)
    if "E+" in digits:
        number = f"{size:.{fixed}E}"
    else:
        whole, _, part = f"{size:{',' if ',' in digits else ''}.{fixed + optional}f}".partition(".")
        part = part.rstrip("0").ljust(fixed, "0") if optional else part
        number = whole + ("." + part if part else "")
    return ("-" if value < 0 else "") + literal + number + ("%" if percent else "")


@pytest.mark.parametrize("name", ["ada_county_1978.toml", "ada_county_risk.toml", "skewed"])
def test_no_number_shows_as_hashes(tmp_path, name):
    # a number wider than its column shows as ### (issue 38 saw the photo scale so): every
    # number in a fixed format, value or saved result, fits its column in the font it is in
    wb, digit = _book(tmp_path, name)
    values = openpyxl.load_workbook(tmp_path / f"{name}.xlsx", data_only=True)
    hashed = []
    for ws in wb.worksheets:
        merged = _merged(ws)
        for row in values[ws.title].iter_rows():
            for saved in row:
                if not isinstance(saved.value, (int, float)) or isinstance(saved.value, bool):
                    continue
                cell = ws[saved.coordinate]
                text = _shown(float(saved.value), cell.number_format)
                if text is None or cell.coordinate in merged:
                    continue
                font = _font(cell.font.name or "Calibri", bool(cell.font.b), cell.font.sz or 11)
                if font.getlength(text) > _width(ws, cell.column_letter) * digit - 3:
                    hashed.append((ws.title, cell.coordinate, text))
    assert hashed == [], hashed[:10]


def test_a_column_is_measured_as_it_shows_and_measuring_sizes_nothing():
    from photocost.workbook.style import columns_points
    from photocost.workbook.text_fit import DEFAULT_WIDTH, column_points, column_width, fit_row

    ws = openpyxl.Workbook().active
    ws.column_dimensions["B"].width = 20
    ws.column_dimensions["C"].hidden = True
    # an unsized column is the programs' default (openpyxl's record of one would say 13)
    assert [column_width(ws, c) for c in "ABCD"] == [DEFAULT_WIDTH, 20, 0.0, DEFAULT_WIDTH]
    assert columns_points(ws, "A", "D") == pytest.approx(
        2 * column_points(DEFAULT_WIDTH) + column_points(20)
    )
    ws["A1"] = "a text long enough to wrap over the two unsized columns it is measured across"
    fit_row(ws, "A1", "D")
    assert ws.row_dimensions[1].height > 15  # wrapped: the row grew
    assert sorted(ws.column_dimensions) == ["B", "C"]  # and no column was sized by measuring
