"""The address type (issue 44): each form as openpyxl's own helpers spell it, a sheet's name
quoted where Excel needs it, and a column table that refuses two columns of one label."""

from __future__ import annotations

import pytest
from openpyxl import Workbook
from openpyxl.utils.cell import coordinate_from_string, range_boundaries

from photocost.workbook import layout as L
from photocost.workbook.address import Cell, Column, Columns, cell, qualified, span


@pytest.mark.parametrize("index", [1, 2, 26, 27, 52, 53, 702, 703, 16384])
def test_a_column_is_its_letter_as_a_worksheet_names_it(index):
    ws = Workbook().active
    expected = ws.cell(row=7, column=index).coordinate  # openpyxl's own spelling
    assert Column(index)(7) == expected == cell(index, 7)
    assert Column(index).index == index
    assert Column(expected.rstrip("7")).index == index


def test_each_form_of_a_cell():
    value = Column("E", "value", 13)
    assert value(12) == "E12" and isinstance(value(12), Cell)
    assert value.absolute(12) == "$E$12" == value(12).absolute
    assert value.fixed_column(12) == "$E12" and value.fixed_row(12) == "E$12"
    assert value.span(5, 41) == "E5:E41"
    assert value.absolute_span(5, 41) == "$E$5:$E$41"
    assert range_boundaries(value.absolute_span(5, 41)) == (5, 5, 5, 41)
    assert value.shifted(2) == "G" and value.shifted(-4) == "A"
    assert (value(12).column, value(12).row) == ("E", 12) == coordinate_from_string("E12")
    assert Cell("$AB$7").row == 7 and Cell("AB7").to("AC9") == "AB7:AC9" == span("AB7", "AC9")


@pytest.mark.parametrize(
    ("sheet", "expected"),
    [
        ("Inputs", "Inputs!$E$5"),
        ("GPS_savings", "GPS_savings!$E$5"),
        ("Flight plan", "'Flight plan'!$E$5"),
        ("O'Brien's", "'O''Brien''s'!$E$5"),
    ],
)
def test_another_sheets_cell_is_quoted_only_where_excel_needs_it(sheet, expected):
    assert Column("E")(5).on(sheet) == expected == qualified(sheet, "$E$5")


def test_a_quoted_reference_reads_back_in_openpyxl():
    wb = Workbook()
    ws = wb.create_sheet("Flight plan")
    ws["B5"] = 42
    wb.active["A1"] = "=" + Column("B")(5).on("Flight plan")
    assert wb.active["A1"].value == "='Flight plan'!$B$5"


def test_a_column_table_gives_its_labels_letters_and_widths():
    table = Columns(a=Column("A", "first", 10), b=Column("C", "third"))
    assert table.labels == ("first", "third") and table.letters == ("A", "C")
    assert table["third"] is table.b and table.a.width == 10 and table.b.width is None
    with pytest.raises(ValueError, match="share a label"):
        Columns(a=Column("A", "same"), b=Column("B", "same"))


def test_every_layout_table_has_its_columns_in_order_and_apart():
    tables = [v for v in vars(L).values() if isinstance(v, Columns)]
    assert tables
    for table in tables:
        indexes = [column.index for column in table.letters]
        assert indexes == sorted(set(indexes)), table.labels
