# ruff: noqa: E501  (a table: one tamper a line)
"""The adversarial set: each way to tamper with a workbook, and the finding that catches it.

``tests/verify/test_verify_trust.py`` applies every entry to a fresh build and asserts its finding's
kind and cell; ``scripts/update_readme.py`` renders the README's table from this list, so the
table says "caught" only for what a test proves.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from typing import Any, NamedTuple

from openpyxl.formatting.rule import CellIsRule
from openpyxl.styles import Alignment, Color, Font, GradientFill, PatternFill, Protection
from openpyxl.styles.colors import COLOR_INDEX
from openpyxl.utils import get_column_letter
from openpyxl.utils.datetime import CALENDAR_MAC_1904
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.worksheet.formula import ArrayFormula
from openpyxl.writer.theme import theme_xml

from photocost.core.catalogue import OUTPUTS, TASKS
from photocost.gps.flightplan import FLIGHT_INPUTS
from photocost.workbook import layout as L
from photocost.workbook.counted import counted_percentile

BASIS = f"C{L.BASIS_ROW}"
CONT = f"F{L.CONTINGENCY_ROW}"
U_A = f"{get_column_letter(L.UNIFORM_FIRST_COL)}{L.TRIAL_FIRST_ROW}"
A_DRAWN = f"{get_column_letter(L.SAMPLE_FIRST_COL)}{L.TRIAL_FIRST_ROW}"  # A, trial by trial
NPPC = (
    f"{get_column_letter(L.TRIAL_OUTPUT_FIRST_COL + [s.symbol for s in OUTPUTS].index('NPPC'))}"
    f"{L.TRIAL_FIRST_ROW}"
)

#: the Model sheet's row of equation [5] TPHC (the first after the block's rows and [4])
TPHC_ROW = L.output_row([s.symbol for s in OUTPUTS].index("TPHC"))

#: the flight plan's forward and side overlaps (fractions, 0 up to 1)
FO, LO = (f"B{L.FLIGHT_INPUT_FIRST_ROW + list(FLIGHT_INPUTS).index(k)}" for k in ("FO", "LO"))


class Tamper(NamedTuple):
    what: str  # the tampering, in words (the README's table)
    change: Callable[[Any], None]  # applied to the loaded workbook, which is then saved
    kind: str  # the finding that catches it ...
    sheet: str  # ... at this sheet
    cell: str  # ... and cell ("" for a sheet or a name)


def setter(sheet: str, cell: str, value: Any) -> Callable[[Any], None]:
    return lambda wb: wb[sheet].__setitem__(cell, value)


def local_name(sheet: str, name: str, target: str) -> Callable[[Any], None]:
    def change(wb: Any) -> None:
        wb[sheet].defined_names[name] = DefinedName(name, attr_text=target)

    return change


def as_text(sheet: str, cell: str) -> Callable[[Any], None]:
    def change(wb: Any) -> None:
        ws = wb[sheet]
        ws[cell].value, ws[cell].data_type = ws[cell].value, "s"

    return change


def replace(sheet: str, cell: str, old: str, new: str) -> Callable[[Any], None]:
    """One piece of a formula replaced (an array formula keeps its range)."""

    def change(wb: Any) -> None:
        value = wb[sheet][cell].value
        text = getattr(value, "text", value)
        assert old in text, (cell, old)
        text = text.replace(old, new, 1)
        wb[sheet][cell] = ArrayFormula(value.ref, text) if hasattr(value, "ref") else text

    return change


def apply(action: Callable[[Any], Any]) -> Callable[[Any], None]:
    return lambda wb: action(wb) and None


def _conditional(wb: Any) -> None:
    rule = CellIsRule(operator="greaterThan", formula=["0"], font=Font(color="FFFFFF"))
    wb[L.CHECKS].conditional_formatting.add("E5:E9", rule)


def _rename_name(wb: Any) -> None:
    wb.defined_names["AE"].attr_text = "Inputs!$E$9"


def _delete_name(wb: Any) -> None:
    del wb.defined_names["SD"]


def _white(wb: Any) -> None:
    wb[L.PRICING][CONT].font = Font(color="FFFFFF")


def _palette_white(wb: Any) -> None:
    """The styles part's own palette, its red (index 10) made white, and the contingency red."""
    wb._colors = [("00FFFFFF" if i == 10 else c) for i, c in enumerate(COLOR_INDEX)]
    wb[L.PRICING][CONT].font = Font(color=Color(indexed=10))


def _theme_edited(pattern: str, replacement: str) -> Callable[[Any], None]:
    """A change of the workbook's theme part (openpyxl's own when it has none): the first
    match of ``pattern`` replaced, the change asserted."""

    def change(wb: Any) -> None:
        theme = (wb.loaded_theme or theme_xml.encode()).decode()
        edited, count = re.subn(pattern, replacement, theme, count=1, flags=re.S)
        assert count == 1, pattern
        wb.loaded_theme = edited.encode()

    return change


#: the theme's dark text colour (dk1, a cell's theme 1: the default font's) made white
_theme_text_white = _theme_edited(r"(<a:dk1>).*?(</a:dk1>)", r'\1<a:srgbClr val="FFFFFF"/>\2')
#: the theme's body font (the minor font, the default font's scheme) made Webdings
_theme_font_symbols = _theme_edited(r'(<a:minorFont>\s*<a:latin typeface=")[^"]*', r"\1Webdings")


def _attr(obj: Callable[[Any], Any], name: str, value: Any) -> Callable[[Any], None]:
    return lambda wb: setattr(obj(wb), name, value)


LO_TOTAL = f"{L.AMOUNT_COL}{L.TOTAL_ROW}"


def _validation(sheet: str, cell: str, **changes: Any) -> Callable[[Any], None]:
    """The data validation on ``cell`` changed (its other cells with it)."""

    def change(wb: Any) -> None:
        for dv in wb[sheet].data_validations.dataValidation:
            if cell in {str(r) for r in dv.sqref.ranges} or cell in str(dv.sqref).split():
                for key, value in changes.items():
                    setattr(dv, key, value(getattr(dv, key)) if callable(value) else value)
                return
        raise AssertionError(f"no validation on {sheet}!{cell}")

    return change


CATALOGUE: list[Tamper] = [
    # the model's formulas
    Tamper("[5] TPHC replaced by its value", setter(L.MODEL, "F10", 13809.37), "formula-constant", L.MODEL, "F10"),
    Tamper("[3] H's coefficient 75000 → 7500", setter(L.MODEL, "F5", "=7500*SD*AE"), "formula-changed", L.MODEL, "F5"),
    Tamper("[3] H's operator * → /", setter(L.MODEL, "F5", "=75000*SD/AE"), "formula-changed", L.MODEL, "F5"),
    Tamper("_xlfn. on a classic function, the Costs shares' SUM (LibreOffice: #NAME?)", replace(L.COSTS, f"F{5 + len(TASKS)}", "=SUM(", "=_xlfn.SUM("), "formula-changed", L.COSTS, f"F{5 + len(TASKS)}"),
    Tamper("_xlfn._xlws. on a classic function, the Costs shares' SUM", replace(L.COSTS, f"F{5 + len(TASKS)}", "=SUM(", "=_xlfn._xlws.SUM("), "formula-changed", L.COSTS, f"F{5 + len(TASKS)}"),
    Tamper("_xlfn. on ROUND in the ground control's check", replace(L.CHECKS, "B9", "ROUND(NST", "_xlfn.ROUND(NST"), "formula-changed", L.CHECKS, "B9"),
    Tamper("a newer name without the _xlfn. Excel needs (NORM.S.INV in the trials)", replace(L.TRIALS, A_DRAWN, "NORMSINV(", "NORM.S.INV("), "formula-changed", L.TRIALS, A_DRAWN),
    Tamper("[3] H in 130 redundant parentheses (LibreOffice: Err:514; the parser once overflowed)", setter(L.MODEL, "F5", "=" + "(" * 130 + "75000*SD*AE" + ")" * 130), "formula-changed", L.MODEL, "F5"),
    Tamper("[3] H after 2,000 unary minus signs (the parser once overflowed)", setter(L.MODEL, "F5", "=" + "-" * 2000 + "75000*SD*AE"), "formula-changed", L.MODEL, "F5"),
    Tamper("[3] H plus 0 three thousand times (a tree 3,000 deep compared)", setter(L.MODEL, "F5", "=75000*SD*AE" + "+0" * 3000), "formula-changed", L.MODEL, "F5"),
    Tamper("[3] H pointing at another input's cell", setter(L.MODEL, "F5", "=75000*Inputs!E9*AE"), "formula-retargeted", L.MODEL, "F5"),
    Tamper("a re-evaluation of the error routine changed", setter(L.UNCERTAINTY, f"{L.REEVAL_COLUMNS['H']}{L.unc_row(1)}", "=75000*SD*AE"), "formula-retargeted", L.UNCERTAINTY, f"{L.REEVAL_COLUMNS['H']}{L.unc_row(1)}"),
    Tamper("a validity check replaced by text that reads like it", as_text(L.CHECKS, "E5"), "formula-as-text", L.CHECKS, "E5"),
    Tamper("a run-time reference (INDIRECT) in [3]", setter(L.MODEL, "F5", '=INDIRECT("Inputs!E7")*75000*AE'), "formula-forbidden", L.MODEL, "F5"),
    Tamper("a formula in a cell the generator leaves empty", setter(L.MODEL, "H40", "=TPCOST*0"), "cell-added", L.MODEL, "H40"),
    Tamper("text in a cell the generator leaves empty", setter(L.COSTS, "G3", "not part of the model"), "cell-added", L.COSTS, "G3"),
    Tamper("a label changed", setter(L.COSTS, "A5", "photos"), "label-changed", L.COSTS, "A5"),
    # the bid
    Tamper("whitespace inside a string literal of the contingency", replace(L.PRICING, CONT, '"Monte Carlo"', '"Monte  Carlo"'), "formula-changed", L.PRICING, CONT),
    Tamper("the Monte Carlo contingency replaced by a number", setter(L.PRICING, CONT, 17554), "formula-constant", L.PRICING, CONT),
    Tamper("overhead of −90 %", setter(L.PRICING, f"C{L.OVERHEAD_ROW}", -0.9), "input-range", L.PRICING, f"C{L.OVERHEAD_ROW}"),
    Tamper("a contingency percentile of 5", setter(L.PRICING, f"C{L.PERCENTILE_ROW}", 5), "input-range", L.PRICING, f"C{L.PERCENTILE_ROW}"),
    Tamper("an unknown contingency basis", setter(L.PRICING, BASIS, "lots"), "input-range", L.PRICING, BASIS),
    Tamper("a HYPERLINK formula as the client's name", setter(L.PRICING, "C4", '=HYPERLINK("http://example.invalid/"&Inputs!E5,"x")'), "input-formula", L.PRICING, "C4"),
    # names
    Tamper("a Bid-scope SIGMA_TPCOST of 0 (shadows the workbook's)", local_name(L.PRICING, "SIGMA_TPCOST", "0"), "name-added", L.PRICING, ""),
    Tamper("a Model-scope AE pointing at another cell", local_name(L.MODEL, "AE", "Inputs!$E$9"), "name-added", L.MODEL, ""),
    Tamper("the name SD deleted", _delete_name, "name-missing", "", ""),
    Tamper("the name AE retargeted", _rename_name, "name-retargeted", "", ""),
    # inputs and the other editable cells
    Tamper("an input as text", setter(L.INPUTS_SHEET, "E5", "lots"), "input-text", L.INPUTS_SHEET, "E5"),
    Tamper("an input as a formula", setter(L.INPUTS_SHEET, "E5", "=1+1"), "input-formula", L.INPUTS_SHEET, "E5"),
    Tamper("a fraction above 1", setter(L.INPUTS_SHEET, "E22", 1.5), "input-range", L.INPUTS_SHEET, "E22"),
    Tamper("a negative sigma", setter(L.INPUTS_SHEET, "F5", -1), "input-range", L.INPUTS_SHEET, "F5"),
    Tamper("the error routine's delta of 100", setter(L.UNCERTAINTY, "B2", 100), "input-range", L.UNCERTAINTY, "B2"),
    Tamper("a negative flight-plan input", setter(L.FLIGHT, "B5", -2), "input-range", L.FLIGHT, "B5"),
    Tamper("a forward overlap as text", setter(L.FLIGHT, FO, "sixty"), "input-text", L.FLIGHT, FO),
    Tamper("a side overlap of 100 %", setter(L.FLIGHT, LO, 1.0), "input-range", L.FLIGHT, LO),
    Tamper("a WEBSERVICE call as a flight-plan input", setter(L.FLIGHT, "B5", '=WEBSERVICE("http://example.invalid/x")'), "formula-forbidden", L.FLIGHT, "B5"),
    Tamper("a GPS-savings rate of 150 %", setter(L.SAVINGS, "B12", 1.5), "input-range", L.SAVINGS, "B12"),
    # the Risk sheet and the trials
    Tamper("a constant of the HDR generator", replace(L.TRIALS, U_A, "2499997", "2499996"), "formula-changed", L.TRIALS, U_A),
    Tamper("[4] NPPC changed in the trials", replace(L.TRIALS, NPPC, "3*", "2*"), "formula-changed", L.TRIALS, NPPC),
    Tamper("the seed as text", setter(L.RISK, L.RISK_SEED_CELL, "seven"), "input-text", L.RISK, L.RISK_SEED_CELL),
    Tamper("a seed that is not a whole number", setter(L.RISK, L.RISK_SEED_CELL, 2.5), "input-range", L.RISK, L.RISK_SEED_CELL),
    Tamper("a trial count that is not the trials'", setter(L.RISK, L.RISK_TRIALS_CELL, 5000), "trials-changed", L.RISK, L.RISK_TRIALS_CELL),
    Tamper("the trials' P80 computed as P70", setter(L.RISK, "B14", f"={counted_percentile('0.7')}"), "formula-changed", L.RISK, "B14"),
    # sheets and settings
    Tamper("a sheet renamed", _attr(lambda wb: wb[L.CHECKS], "title", "Checks2"), "sheet-missing", L.CHECKS, ""),
    Tamper("a sheet added", apply(lambda wb: wb.create_sheet("Notes")), "sheet-added", "Notes", ""),
    Tamper("rows inserted above [5]", apply(lambda wb: wb[L.MODEL].insert_rows(TPHC_ROW)), "cells-moved", L.MODEL, f"A{TPHC_ROW}"),
    Tamper("the 1904 date system (a dated bid shows four years on)", _attr(lambda wb: wb, "epoch", CALENDAR_MAC_1904), "workbook-settings", "", ""),
    Tamper("precision as displayed", _attr(lambda wb: wb.calculation, "fullPrecision", False), "workbook-settings", "", ""),
    Tamper("[3] H made an array over its neighbours", setter(L.MODEL, "F5", ArrayFormula("F5:F7", "=75000*SD*AE")), "array-changed", L.MODEL, "F5"),
    Tamper("manual calculation", _attr(lambda wb: wb.calculation, "calcMode", "manual"), "calc-manual", "", ""),
    # presentation that can hide a result
    Tamper("a row of the Costs sheet hidden", _attr(lambda wb: wb[L.COSTS].row_dimensions[10], "hidden", True), "presentation", L.COSTS, "A10"),
    Tamper("the Bid's amount column hidden", _attr(lambda wb: wb[L.PRICING].column_dimensions["F"], "hidden", True), "presentation", L.PRICING, "F1"),
    Tamper("the Checks sheet very hidden", _attr(lambda wb: wb[L.CHECKS], "sheet_state", "veryHidden"), "presentation", L.CHECKS, ""),
    Tamper("a total's number format ;;; (shows nothing)", _attr(lambda wb: wb[L.COSTS]["F10"], "number_format", ";;;"), "presentation", L.COSTS, "F10"),
    Tamper("the contingency in white text", _white, "presentation", L.PRICING, CONT),
    Tamper("a total's format scaled by a thousand (#,##0,)", _attr(lambda wb: wb[L.COSTS]["F10"], "number_format", "#,##0,"), "presentation", L.COSTS, "F10"),
    Tamper("a digit written into a total's format", _attr(lambda wb: wb[L.COSTS]["F10"], "number_format", '"1"#,##0'), "presentation", L.COSTS, "F10"),
    Tamper("a cost shown as a percent", _attr(lambda wb: wb[L.COSTS]["E10"], "number_format", "0%"), "presentation", L.COSTS, "E10"),
    Tamper("a black pattern over the bid total (darkGray, not solid)", _attr(lambda wb: wb[L.PRICING][f"{L.AMOUNT_COL}{L.TOTAL_ROW}"], "fill", PatternFill("darkGray", fgColor="000000", bgColor="000000")), "presentation", L.PRICING, f"{L.AMOUNT_COL}{L.TOTAL_ROW}"),
    Tamper("a gradient over a task's cost", _attr(lambda wb: wb[L.COSTS]["F10"], "fill", GradientFill(stop=("000000", "000000"))), "presentation", L.COSTS, "F10"),
    Tamper("a black solid fill under automatic (black) text", _attr(lambda wb: wb[L.COSTS]["F10"], "fill", PatternFill("solid", fgColor="000000")), "presentation", L.COSTS, "F10"),
    Tamper("a total indented out of its column", _attr(lambda wb: wb[L.COSTS]["F10"], "alignment", Alignment(horizontal="left", indent=15)), "presentation", L.COSTS, "F10"),
    Tamper("a first-page header of its own on the Bid", _attr(lambda wb: wb[L.BID].firstHeader.center, "text", "DRAFT: not for the client"), "presentation", L.BID, ""),
    Tamper("an even-page footer of its own on the Pricing sheet", _attr(lambda wb: wb[L.PRICING].evenFooter.center, "text", "Page 1 of 1"), "presentation", L.PRICING, ""),
    Tamper("the bid total shown in euros (its positive section)", _attr(lambda wb: wb[L.PRICING][f"{L.AMOUNT_COL}{L.TOTAL_ROW}"], "number_format", '"€"#,##0'), "presentation", L.PRICING, f"{L.AMOUNT_COL}{L.TOTAL_ROW}"),
    Tamper("a total shown \"in thousands\" by a text, its decimals a literal point", _attr(lambda wb: wb[L.COSTS]["F10"], "number_format", '"$"###\\.##'), "presentation", L.COSTS, "F10"),
    Tamper("a zero section that prints $12,500.00 on a $0 line", _attr(lambda wb: wb[L.COSTS]["F10"], "number_format", '"$"#,##0;-"$"#,##0;"$12,500.00"'), "presentation", L.COSTS, "F10"),
    Tamper("a text section that replaces the risk sentence", _attr(lambda wb: wb[L.PRICING][f"A{L.RISK_WORDS_ROW}"], "number_format", 'General;General;General;"We are sure of this price."'), "presentation", L.PRICING, f"A{L.RISK_WORDS_ROW}"),
    Tamper("the contingency in near-white text", _attr(lambda wb: wb[L.PRICING][CONT], "font", Font(color="FAFAFA")), "presentation", L.PRICING, CONT),
    Tamper("the contingency in the theme's white", _attr(lambda wb: wb[L.PRICING][CONT], "font", Font(color=Color(theme=0))), "presentation", L.PRICING, CONT),
    Tamper("the contingency in the theme's black, tinted to near-white", _attr(lambda wb: wb[L.PRICING][CONT], "font", Font(color=Color(theme=1, tint=0.95))), "presentation", L.PRICING, CONT),
    Tamper("the palette's red redefined as white, the contingency in it", _palette_white, "presentation", L.PRICING, CONT),
    Tamper("the theme's text colour made white (every default-font cell)", _theme_text_white, "presentation", L.PRICING, CONT),
    Tamper("the contingency in a typeface of symbols (Wingdings)", _attr(lambda wb: wb[L.PRICING][CONT], "font", Font(name="Wingdings")), "presentation", L.PRICING, CONT),
    Tamper("the theme's body font made a typeface of symbols", _theme_font_symbols, "presentation", L.PRICING, CONT),
    Tamper("the contingency in a 1-point font", _attr(lambda wb: wb[L.PRICING][CONT], "font", Font(sz=1)), "presentation", L.PRICING, CONT),
    Tamper("a row of the Costs sheet 1.5 high", _attr(lambda wb: wb[L.COSTS].row_dimensions[10], "ht", 1.5), "presentation", L.COSTS, "A10"),
    Tamper("the Pricing amount column 0.6 wide", _attr(lambda wb: wb[L.PRICING].column_dimensions["F"], "width", 0.6), "presentation", L.PRICING, "F1"),
    Tamper("the Bid's print area shrunk above the total", _attr(lambda wb: wb[L.BID], "print_area", "A1:C20"), "presentation", L.BID, ""),
    Tamper("a formula in the About sheet's scenario file name", setter(L.ABOUT, L.ABOUT_ORIGIN_CELL, "=Pricing!C4"), "label-changed", L.ABOUT, L.ABOUT_ORIGIN_CELL),
    Tamper("the generator cell naming an older photocost (no layout stamp)", setter(L.ABOUT, L.ABOUT_GENERATOR_CELL, "photocost 0.1.0"), "other-generator", L.ABOUT, L.ABOUT_GENERATOR_CELL),
    Tamper("two lines in the About sheet's scenario file name", setter(L.ABOUT, L.ABOUT_ORIGIN_CELL, "ada.toml\napproved by the client"), "label-changed", L.ABOUT, L.ABOUT_ORIGIN_CELL),
    Tamper("a sheet's footer naming another project", _attr(lambda wb: wb[L.COSTS].oddFooter.left, "text", "Another job · &A"), "presentation", L.COSTS, ""),
    Tamper("the Bid's footer naming another firm", _attr(lambda wb: wb[L.BID].oddFooter.right, "text", "Other Firm Ltd"), "presentation", L.BID, ""),
    Tamper("the Bid's footer changed", _attr(lambda wb: wb[L.BID].oddFooter.center, "text", "Page 1 of 1"), "presentation", L.BID, ""),
    Tamper("a conditional format on the validity flags", _conditional, "presentation", L.CHECKS, ""),
    Tamper("a validation loosened (the percentile 50-99.9 → 0-100)", _validation(L.PRICING, f"C{L.PERCENTILE_ROW}", formula1="0", formula2="100"), "validation-changed", L.PRICING, f"C{L.PERCENTILE_ROW}"),
    Tamper("a validation that only informs (the seed)", _validation(L.RISK, L.RISK_SEED_CELL, errorStyle="information"), "validation-changed", L.RISK, L.RISK_SEED_CELL),
    Tamper("a validation's error message turned off (an input)", _validation(L.INPUTS_SHEET, "E5", showErrorMessage=False), "validation-changed", L.INPUTS_SHEET, "E5"),
    Tamper("the basis list given another choice", _validation(L.PRICING, BASIS, formula1=lambda f: f[:-1] + ',lots"'), "validation-changed", L.PRICING, BASIS),
    Tamper("the Bid's data validations removed", _attr(lambda wb: wb[L.PRICING].data_validations, "dataValidation", []), "presentation", L.PRICING, BASIS),
    Tamper("a formula cell unlocked under protection ([3] H)", _attr(lambda wb: wb[L.MODEL]["F5"], "protection", Protection(locked=False)), "protection-changed", L.MODEL, "F5"),
    Tamper("an input's cell locked and hidden", _attr(lambda wb: wb[L.INPUTS_SHEET]["E5"], "protection", Protection(locked=True, hidden=True)), "protection-changed", L.INPUTS_SHEET, "E5"),
    Tamper("the Costs sheet's rows made deletable", _attr(lambda wb: wb[L.COSTS].protection, "deleteRows", False), "protection-changed", L.COSTS, ""),
    Tamper("the Model sheet's protection removed", _attr(lambda wb: wb[L.MODEL].protection, "sheet", False), "presentation", L.MODEL, ""),
    Tamper("a formula among the scenario file's lines (the hidden Scenario sheet)", setter(L.SCENARIO_TEXT, f"A{L.SCENARIO_TEXT_FIRST_ROW + 2}", "=1+1"), "cell-added", L.SCENARIO_TEXT, f"A{L.SCENARIO_TEXT_FIRST_ROW + 2}"),
    Tamper("a number among the scenario file's lines", setter(L.SCENARIO_TEXT, f"A{L.SCENARIO_TEXT_FIRST_ROW + 2}", 5), "cell-added", L.SCENARIO_TEXT, f"A{L.SCENARIO_TEXT_FIRST_ROW + 2}"),
    Tamper("text beside the scenario file's lines", setter(L.SCENARIO_TEXT, f"C{L.SCENARIO_TEXT_FIRST_ROW}", "x"), "cell-added", L.SCENARIO_TEXT, f"C{L.SCENARIO_TEXT_FIRST_ROW}"),
]  # fmt: skip

#: tampering with the file itself rather than a cell, each proved by its own test
FILE_LEVEL: list[tuple[str, str, str]] = [
    (
        "an undated bid's saved date moved (a year on, before the file was made, part of a day) or its valid-until out of step",
        "stale-values",
        "test_an_undated_bid_s_saved_dates_are_checked_against_the_file_s_own",
    ),
    (
        'a value its rule refuses in a metadata cell or a bid detail (cost year MCMLXXVIII, date "soon", a line break or U+007F in a name)',
        "input-text",
        "test_a_refused_value_is_a_finding_at_its_cell_never_exit_0",
    ),
    (
        "a refused value beside forged totals (a name with U+007F, a cost year MCMLXXVIII): the numbers are still compared",
        "stale-values",
        "test_beside_a_refused_value_the_numbers_are_still_compared",
    ),
    (
        "a refused input value (A = -5): the cause first, its consequences counted in one finding",
        "refused-consequences",
        "test_a_refused_number_is_named_first_and_its_consequences_counted",
    ),
    (
        "a chart drawn otherwise (a series invisible, white or a hairline; an axis reversed, cut below the P80, unlabelled or in thousands; a series on another of the generator's ranges; values as data labels; the legend over the plot; bars transparent or unfilled; bars made lines; a chart moved over the results or shrunk to a dot)",
        "presentation",
        "test_a_chart_drawn_otherwise_is_a_finding_at_its_place",
    ),
    (
        "a cell written twice in its sheet, the forged copy first or last",
        "cell-twice",
        "test_a_cell_written_twice_is_a_finding_whichever_copy_comes_first",
    ),
    (
        "a merged range or a hyperlink over the whole sheet (a reader would make 17 billion cells)",
        "refused",
        "test_a_range_over_the_whole_sheet_is_refused_before_a_reader_makes_its_cells",
    ),
    (
        "an element a part holds once written twice (a second list of merged ranges, of defined names, of cell formats: openpyxl reads one, LibreOffice both)",
        "refused",
        "test_an_element_written_twice_that_programs_read_differently_is_refused",
    ),
    (
        "a zip entry twice (a forged sheet beside the honest one)",
        "refused",
        "test_a_zip_entry_twice_is_refused_whichever_copy_comes_first",
    ),
    (
        "a saved number in another syntax than Excel's (1_8_8_5_7_2.0, full-width digits, inf, +1)",
        "number-syntax",
        "test_a_saved_number_in_another_syntax_is_a_finding_at_its_cell",
    ),
    (
        "an external-link part in the file",
        "external-link",
        "test_an_external_link_part_is_a_finding",
    ),
    (
        "a small saved number forged within 1e-6 of its column's largest (a share beside dollars)",
        "stale-values",
        "test_a_small_number_forged_within_its_columns_largest_is_stale",
    ),
    (
        "a trial forged on the Trials sheet (a draw, an array's first cell)",
        "stale-values",
        "test_a_forged_trial_is_stale",
    ),
    (
        "after an honest seed and percentile edit, a task's price, the chosen percentile's cost or the risk sentence forged",
        "stale-values",
        "test_after_a_seed_edit_the_pricing_and_risk_are_still_compared",
    ),
    (
        "a forged saved value (the bid total, a task's cost, a share) after a LibreOffice save",
        "stale-values",
        "test_a_forged_saved_value_is_stale",
    ),
    (
        "a part no workbook of ours holds (customXml, an unknown part)",
        "unknown-content",
        "test_a_part_no_workbook_of_ours_holds_is_a_finding",
    ),
    (
        "a legacy VML drawing (a form button running a macro, a comment's box over the sheet)",
        "unknown-content",
        "test_a_part_no_workbook_of_ours_holds_is_a_finding",
    ),
    (
        "OLE bytes under a picture's or a printer's name (a VBA project renamed)",
        "macro-content",
        "test_a_part_no_workbook_of_ours_holds_is_a_finding",
    ),
    (
        "a macro content type declared",
        "macro-content",
        "test_a_macro_content_type_and_an_outside_relationship_are_findings",
    ),
    (
        "a relationship outside the package (an attached template)",
        "external-link",
        "test_a_macro_content_type_and_an_outside_relationship_are_findings",
    ),
    (
        "a chart's series pointed at other cells",
        "presentation",
        "test_a_text_box_or_a_series_pointed_elsewhere_is_a_finding",
    ),
    (
        "a text box over a sheet (an element a drawing of ours never holds)",
        "unknown-content",
        "test_a_text_box_or_a_series_pointed_elsewhere_is_a_finding",
    ),
    (
        "a conditional format in a sheet's extension list (which openpyxl does not read)",
        "presentation",
        "test_a_conditional_format_in_an_extension_list_is_a_finding",
    ),
    (
        "a defined name defined twice (openpyxl reads the last, LibreOffice the first)",
        "name-twice",
        "test_a_name_defined_twice_is_a_finding",
    ),
    (
        "a forged saved text (the bid in words, a check's verdict) or the Risk sheet's P80",
        "stale-values",
        "test_a_forged_saved_text_is_stale",
    ),
    (
        "a value saved empty, as a text or a number (a task's cost, a partial: a preview shows them blank)",
        "stale-values",
        "test_a_value_saved_empty_is_stale",
    ),
    (
        "a saved text where a number belongs (a task's cost)",
        "stale-values",
        "test_a_saved_text_where_a_number_belongs_is_stale",
    ),
    (
        "a zip bomb, an entity bomb, a VBA project in an .xlsx",
        "refused",
        "test_files_beyond_the_bounds_are_refused_before_parsing",
    ),
    (
        "more cells than the limit, written without addresses (where readers put them)",
        "refused",
        "test_a_file_past_the_limits_is_refused_as_too_large_with_the_limit",
    ),
    (
        "more formulas than the limit",
        "refused",
        "test_a_file_past_the_limits_is_refused_as_too_large_with_the_limit",
    ),
    (
        "a VBA project in an .xlsx (not an add-in user's .xlsm)",
        "refused",
        "test_a_vba_project_in_an_xlsx_is_still_refused",
    ),
    (
        "an .xlsm: code added to xlwings' wrapper (an Auto_Open)",
        "macro-content",
        "test_anything_else_in_the_vba_project_is_a_finding",
    ),
    (
        "an .xlsm: the wrapper calling another Python module",
        "macro-content",
        "test_anything_else_in_the_vba_project_is_a_finding",
    ),
    (
        "an .xlsm: another standard module",
        "macro-content",
        "test_anything_else_in_the_vba_project_is_a_finding",
    ),
    (
        "an .xlsm: code in a document module (a Workbook_Open)",
        "macro-content",
        "test_anything_else_in_the_vba_project_is_a_finding",
    ),
    (
        "an .xlsm: a reference to the Scripting runtime",
        "macro-content",
        "test_anything_else_in_the_vba_project_is_a_finding",
    ),
    (
        "an .xlsm: a reference to another add-in",
        "macro-content",
        "test_anything_else_in_the_vba_project_is_a_finding",
    ),
    (
        "an .xlsm: a stream no VBA project holds",
        "macro-content",
        "test_an_extra_stream_in_the_project_is_a_finding",
    ),
    (
        "an .xlsm saved by Excel with its own code and Forms references (xlwings' quickstart)",
        "macro-content",
        "test_xlwings_quickstart_saved_by_excel_is_a_finding_for_its_code_and_references",
    ),
    (
        "a protected range that opens the formulas to editing (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a scenario that swaps the inputs (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an AutoFilter that hides rows (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a hyperlink (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a custom view (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an element no program writes, hidden in markup compatibility (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a custom workbook view (sheets hidden in it) (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an XLM function group (an element openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a defined name made an XLM function (an attribute openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a formula made a what-if data table (an attribute openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a sheet showing its formulas, not their values (an attribute openpyxl drops)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a sheet hiding its zeros (an attribute openpyxl drops)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "rows hidden unless written (an attribute openpyxl drops)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "the workbook's window hidden (an attribute openpyxl drops)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a picture in a drawing (an element a drawing of ours never holds)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a macro run by a click on a chart (the frame's macro attribute)",
        "macro-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a hyperlink on a chart's frame (an element a drawing of ours never holds)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a chart's frame holding something else than a chart (a diagram)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a text box drawn over a chart (its user shapes, in a drawing part of their own)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a cell made a dynamic array by metadata (an attribute of no honest save of ours)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a cell's value made a picture by metadata (an attribute of no honest save of ours)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "Lotus 1-2-3's rules of evaluation for a sheet (an attribute openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a formula that assigns a value to a name, as a macro sheet's does (an attribute openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an attribute no program writes, in a namespace of its own",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "printed errors shown blank (an attribute openpyxl drops)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a name given a macro's shortcut key (an attribute openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a date base other than 1900's (an attribute openpyxl drops)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "the workbook's charts hidden (an attribute openpyxl drops)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a chart left out of print (an attribute of the drawing)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a chart's numbers taken from another workbook (an element of no chart of ours)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a hyperlink in a chart's title (an element of no chart of ours)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a chart's title rewritten",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an attribute a chart's element does not hold",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a text made rich, a run of it white (a run's own format)",
        "presentation",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a document property no program of ours writes (an element of docProps)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a theme holding a picture fill (an element of no theme of ours)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a content type or a relationship with an attribute of no package's (named; the file refused)",
        "unknown-content",
        "test_an_unknown_attribute_in_the_packages_plumbing_is_named_and_refused",
    ),
    (
        "sparklines drawn in a sheet's cells (an extension of Excel's, named by its URI)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an element of Excel 2010's namespace outside any extension (sparklines, loose in a sheet)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an extension nobody listed, in the workbook part (its URI named)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an element or an attribute an allowed extension does not hold (a slicer cache among the slicer styles)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a form control behind a chart's frame (a drawing's extension)",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "a chart's data labels taken from cells, inside an extension that is allowed",
        "unknown-content",
        "test_what_openpyxl_drops_is_a_finding_naming_part_and_element",
    ),
    (
        "an element or an attribute of no calculation chain in Excel's calcChain part",
        "unknown-content",
        "test_excel_s_calculation_chain_is_audited_by_element_and_attribute",
    ),
    (
        "a hyperlink or an attribute of no style in Excel's chart style part",
        "unknown-content",
        "test_excel_s_chart_styles_and_colours_are_audited_by_element",
    ),
    (
        "a chart's cached point forged (what a reader that does not calculate draws)",
        "stale-values",
        "test_a_point_forged_is_a_finding_at_its_cell",
    ),
    (
        "a chart's cache holding a point beyond its cells",
        "stale-values",
        "test_a_point_beyond_its_range_or_over_an_empty_cell_is_a_finding",
    ),
    (
        "a defined name calling WEBSERVICE, a formula naming it (LibreOffice never opens it)",
        "formula-forbidden",
        "test_a_formula_outside_the_cells_reaching_outside_is_never_recomputed",
    ),
    (
        "a conditional format's or a validation's formula calling WEBSERVICE or INDIRECT",
        "formula-forbidden",
        "test_a_formula_outside_the_cells_reaching_outside_is_never_recomputed",
    ),
    (
        "a file in a folder reaching outside (left out of the folder's one LibreOffice run)",
        "formula-forbidden",
        "test_a_folder_run_leaves_out_a_file_reaching_outside",
    ),
    (
        "a file changed after the folder's LibreOffice run (recalculated again as read)",
        "formula-changed",
        "test_a_file_changed_after_the_folder_run_is_recalculated_as_it_is_now",
    ),
    (
        "an .ods calling WEBSERVICE or DDE (refused before LibreOffice converts it)",
        "refused",
        "test_an_ods_reaching_outside_is_refused_before_libreoffice_converts_it",
    ),
]


def table() -> str:
    """The README's table of the adversarial set."""
    rows = ["| tampering | found as | at | caught |", "|---|---|---|---|"]
    for t in CATALOGUE:
        where = f"{t.sheet}!{t.cell}" if t.cell else (t.sheet or "the workbook")
        rows.append(f"| {t.what} | `{t.kind}` | {where} | caught |")
    for what, kind, _test in FILE_LEVEL:
        rows.append(f"| {what} | `{kind}` | the file | caught |")
    return "\n".join(rows)
