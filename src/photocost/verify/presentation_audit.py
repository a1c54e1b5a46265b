"""Presentation changes that can hide a result: reported as warnings of their own kind.

A number stays right but nobody sees it: a hidden row, column or sheet; a number format that
shows no number (``;;;``); text the colour of its background; a conditional format (which can
do either); a data validation or a sheet's protection removed. Spreadsheet programs rewrite
formats and colours on every save (LibreOffice writes ``"$"#,##0`` as ``\\$#,##0``, fonts as
explicit black), so only what can hide is compared, not the spelling of a style.
"""

from __future__ import annotations

import re
from typing import Any

from .editable_audit import validation_map
from .findings import Finding

__all__ = ["audit_presentation", "hides_numbers"]

_QUOTED = re.compile(r'"[^"]*"|\\.|\[[^\]]*\]|_.|\*.')


def hides_numbers(number_format: str | None) -> bool:
    """Whether a number format shows no digits for a positive number (``;;;``, ``"OK"``)."""
    if not number_format or number_format.upper() == "GENERAL":
        return False
    positive = number_format.split(";")[0]
    if "GENERAL" in positive.upper():
        return False
    return not re.search(r"[0#?]", _QUOTED.sub("", positive))


def _rgb(colour: Any) -> str | None:
    rgb = getattr(colour, "rgb", None)
    return rgb[-6:].upper() if isinstance(rgb, str) and len(rgb) >= 6 else None


def _invisible(cell: Any) -> bool:
    """Text the colour of the cell's background (white on no fill counts)."""
    font = _rgb(getattr(cell.font, "color", None))
    fill = cell.fill
    background = _rgb(fill.fgColor) if fill is not None and fill.fill_type == "solid" else "FFFFFF"
    return font is not None and font == background


def _finding(sheet: str, cell: str, what: str, expected: Any, found: Any) -> Finding:
    return Finding("presentation", sheet, cell, what, expected, found)


def audit_presentation(sheet: str, want_ws: Any, got_ws: Any) -> list[Finding]:
    """What the file hides that the generator shows, on one sheet."""
    findings = []
    if want_ws.sheet_state == "visible" and got_ws.sheet_state != "visible":
        findings.append(_finding(sheet, "", "the sheet", "visible", got_ws.sheet_state))
    if want_ws.protection.sheet and not got_ws.protection.sheet:
        findings.append(_finding(sheet, "", "sheet protection", "on", "off"))
    for row, dim in got_ws.row_dimensions.items():
        if (dim.hidden or (dim.ht is not None and dim.ht < 1)) and not want_ws.row_dimensions[
            row
        ].hidden:
            findings.append(_finding(sheet, f"A{row}", f"row {row}", "shown", "hidden"))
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
    for key, want in want_ws._cells.items():
        got = got_ws._cells.get(key)
        if want.value is None or got is None or got.value is None:
            continue
        if hides_numbers(got.number_format) and not hides_numbers(want.number_format):
            findings.append(
                _finding(
                    sheet, got.coordinate, "number format", want.number_format, got.number_format
                )
            )
        elif _invisible(got) and not _invisible(want):
            findings.append(_finding(sheet, got.coordinate, "font colour", "visible", "invisible"))
    return findings
