"""No silent factor of 100: a fraction typed into the workbook means the same everywhere.

In a cell formatted as a percent, a typed 0.2 is 0.2 % in LibreOffice and 20 % in Excel (or
0.2 % there too when typed "0.2" with its leading zero, Microsoft KB 215203); a General cell
typed "15%" becomes a percent cell in both, and the next 0.25 is 0.25 % in LibreOffice
(issue 38). So no editable cell is a percent, and every editable fraction (the model's
fraction inputs, their sigmas and distribution numbers, the Pricing sheet's rates, the
flight plan's overlaps) carries an explicit decimal format, which LibreOffice keeps when
"15%" is typed. Seen in the LibreOffice window under Xvfb (``test_typed_in_window``); here
the rule over every scenario of the zoo, read from the saved file, and verify's part: a
fraction shown as a percent (Excel may give a cell typed "15%" that format) shows the same
value, so it verifies clean, where a percent on any other cell is a finding.
"""

from __future__ import annotations

import openpyxl
import pytest

from photocost.core.catalogue import INPUTS
from photocost.gps.flightplan import FLIGHT_INPUTS
from photocost.verify.verifier import verify_workbook as verify
from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook

from ..workbook.test_window_recalc import ZOO, _scenario

#: the unit the catalogue gives the model's fractions, as the Inputs sheet shows it
FRACTION_UNIT = "fraction (0–1)"


def _editable(wb):
    for ws in wb.worksheets:
        for row in ws.iter_rows():
            for cell in row:
                if cell.protection.locked is False:
                    yield ws.title, cell


def _fraction_cells(wb) -> set[tuple[str, str]]:
    """The editable cells that hold a fraction, found by their rows' units and labels."""
    found = set()
    inputs = wb[L.INPUTS_SHEET]
    for row in inputs.iter_rows(min_row=L.INPUT_FIRST_ROW):
        if row[3].value == FRACTION_UNIT:  # column D: the unit
            for cell in row:
                if cell.protection.locked is False and isinstance(cell.value, int | float):
                    found.add((L.INPUTS_SHEET, cell.coordinate))
    pricing = wb[L.PRICING]
    for row in pricing.iter_rows():
        label = str(row[0].value or "")
        if label.startswith(("overhead", "profit", "tax rate")):
            found |= {(L.PRICING, c.coordinate) for c in row if c.protection.locked is False}
    savings = wb[L.SAVINGS]  # the report's rates, in the rows under a "rate" header
    head = next(
        c for row in savings.iter_rows() for c in row if str(c.value or "").startswith("rate")
    )
    for row in savings.iter_rows(min_row=head.row + 1, min_col=head.column, max_col=head.column):
        if row[0].value is None:
            break
        found.add((L.SAVINGS, row[0].coordinate))
    flight = wb[L.FLIGHT]
    for row in flight.iter_rows():
        if row[0].value in FLIGHT_INPUTS and FLIGHT_INPUTS[row[0].value][1] == "fraction":
            found |= {(L.FLIGHT, c.coordinate) for c in row if c.protection.locked is False}
    return {(s, c) for s, c in found if isinstance(wb[s][c].value, int | float)}


@pytest.mark.parametrize("name", ZOO)
def test_no_editable_cell_reads_a_typed_number_as_a_percent(tmp_path, name):
    path = tmp_path / f"{name}.xlsx"
    build_workbook(_scenario(name), 50).save(path)
    wb = openpyxl.load_workbook(path)
    percent = [(s, c.coordinate) for s, c in _editable(wb) if "%" in c.number_format]
    assert percent == []
    fractions = _fraction_cells(wb)
    symbols = sum(spec.unit == FRACTION_UNIT for spec in INPUTS)
    # every fraction input's value and sigma, two rates and the tax rate, the report's four
    # rates, two overlaps
    assert len(fractions) >= 2 * symbols + 3 + 4 + 2
    general = sorted(
        (s, cell) for s, cell in fractions if wb[s][cell].number_format.upper() == "GENERAL"
    )
    assert general == []
    for sheet, cell in fractions:  # a decimal showing every digit typed, 0 as "0.0"
        fmt = wb[sheet][cell].number_format
        assert fmt.startswith("0.0") and set(fmt[3:]) <= {"#"} and len(fmt) >= 12, (cell, fmt)


def test_a_fraction_shown_as_a_percent_verifies_clean_a_cost_does_not(tmp_path):
    built = tmp_path / "built.xlsx"
    build_workbook(_scenario("ada_county_1978.toml"), 50).save(built)
    wb = openpyxl.load_workbook(built)
    ppt_row = L.INPUT_FIRST_ROW + [s.symbol for s in INPUTS].index("PPT")
    wb[L.INPUTS_SHEET][f"{L.VALUE_COL}{ppt_row}"].number_format = "0.00%"
    wb[L.PRICING][f"{L.SETTING_COL}{L.OVERHEAD_ROW}"].number_format = "0%"
    honest = tmp_path / "typed-percent.xlsx"
    wb.save(honest)
    report = verify(honest)
    assert report.status == 0, report.findings
    a_row = L.INPUT_FIRST_ROW + [s.symbol for s in INPUTS].index("A")
    wb[L.INPUTS_SHEET][f"{L.VALUE_COL}{a_row}"].number_format = "0%"
    forged = tmp_path / "area-percent.xlsx"
    wb.save(forged)
    found = verify(forged).findings
    assert [f.cell for f in found if "number format" in str(f)] == [f"{L.VALUE_COL}{a_row}"]
