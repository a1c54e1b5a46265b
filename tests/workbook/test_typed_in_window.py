"""Typed into the LibreOffice window with the keyboard, as issue 38's surveyor did.

The default workbook opened with LibreOffice's default settings (never recalculated on
opening), A and the crew day rate typed: the Risk sheet's Monte Carlo and TPCOST are the
reference's for the edited scenario, without a hard recalculation. Then the percent trap:
0.2 typed into the overhead rate is 0.2, "15%" typed into a fraction input is 0.15 and leaves
the cell a decimal cell, so a later 0.25 is 0.25; 20 typed as a rate is refused by the
cell's validation, in a dialog, and the rate stays.
"""

from __future__ import annotations

import pytest

from photocost.workbook import layout as L
from photocost.workbook.build import build_workbook
from photocost.workbook.style import FRACTION

from ..lo_gui import CalcWindow, require_window
from ..workbook.test_window_recalc import AREA_AND_RATE, _differs, _expected, _scenario
from ..workbook.test_window_recalc import _input_cell as _input


@pytest.mark.libreoffice
@pytest.mark.xdist_group("libreoffice-window")
def test_typed_in_the_window_the_sheets_show_the_model_and_fractions_mean_one_thing(tmp_path):
    require_window()
    path = tmp_path / "typed.xlsx"
    build_workbook(_scenario("ada_county_1978.toml")).save(path)
    want = _expected("ada_county_1978.toml", AREA_AND_RATE, None)
    shown_refs = list(want)  # every output, the Risk sheet's figures, the ranks
    overhead = (L.PRICING, f"{L.SETTING_COL}{L.OVERHEAD_ROW}")
    ppt = (L.INPUTS_SHEET, _input("PPT"))
    with CalcWindow(path) as window:
        window.type(L.INPUTS_SHEET, _input("A"), "1200000000")
        window.type(L.INPUTS_SHEET, _input("DCTC"), "520")
        shown = window.read(shown_refs)
        wrong = [  # an empty text shown is an empty cell
            (ref, text, want[ref][0])
            for ref, (value, text, _) in zip(shown_refs, shown, strict=True)
            if _differs(None if text == "" else value, want[ref])
        ]
        assert len(shown_refs) > 100 and wrong == []
        window.type(*overhead, "0.2")
        window.type(*ppt, "15%")
        (rate, _, rate_format), (fraction, _, fraction_format) = window.read([overhead, ppt])
        assert (rate, fraction) == (0.2, 0.15)
        assert rate_format == fraction_format == FRACTION
        window.type(*ppt, "0.25")
        refused = window.type(*overhead, "20", refused_title="value outside its valid range")
        (fraction, _, _), (rate, _, _) = window.read([ppt, overhead])
        assert (fraction, refused, rate) == (0.25, True, 0.2)
