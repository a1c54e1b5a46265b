"""Values saved in a file must be what its formulas give now: stale or forged, they are findings.

Excel and LibreOffice save each formula's value with the formula; a mail or phone preview shows
the saved value, not a recalculation. Each check compares saved values with a recomputation (or
with the reference) and records every difference beyond :data:`STALE_RTOL` as a finding.
"""

from __future__ import annotations

import datetime
import math
from typing import Any

from openpyxl.utils.datetime import to_excel

from ...workbook import layout as L
from ..findings import Finding, Report
from .compare import RESULT_REFS, RISK_RESULT_REFS, Expected, differences

__all__ = [
    "STALE_RTOL",
    "as_serial",
    "check_cached",
    "check_everywhere",
    "check_risk_saved",
    "check_undated",
    "record",
]

#: saved values count as stale beyond this: engines agree far better, and an edit moves far more
STALE_RTOL = 1e-6
#: near zero a saved number's tolerance is this, absolute: the float noise of a partial
#: that cancels (Gnumeric gives 1.2e-6 for the exact 0 of ∂TPCOST/∂TLM, a difference of two
#: totals of $150,000 over a step of 0.0005) is the same value
ABSOLUTE_TOLERANCE = 1e-5
#: the error routines' partials and what is made of them (layout.DIFFERENCE_COLUMNS): a
#: difference of two totals of $150,000 over a step of 0.1 % loses digits to cancellation, so
#: two engines agree on it to this share of itself, and near zero to DIFFERENCE_ABSOLUTE
DIFFERENCE_RTOL, DIFFERENCE_ABSOLUTE = 1e-4, 1e-3


def record(
    report: Report, actual: dict, want: dict[tuple, Expected], engine: str, kind: str, rtol: float
) -> None:
    """Findings of ``kind`` for every cell of ``actual`` off the reference by more than ``rtol``."""
    for ref, rel in differences(actual, want).items():
        label = want[ref].label
        if kind == "numbers":
            report.differences[label] = max(report.differences.get(label, 0.0), rel)
        if rel > rtol:
            report.findings.append(
                Finding(
                    kind, ref[0], ref[1], f"{label}, {engine}", want[ref].value, actual.get(ref)
                )
            )


def as_serial(value: Any) -> Any:
    """A saved value as the cell holds it: a date (openpyxl reads a date-formatted number as
    one) as its serial number, anything else as it is. The reference's dates are serials: a
    dated bid's date and valid-until compared as numbers, not as "another type"."""
    if isinstance(value, (datetime.datetime, datetime.date, datetime.time)):
        return to_excel(value)
    if isinstance(value, str) and type(value) is not str:
        return str(value)  # an error the generator recorded (#N/A) is the text a file holds
    return value


def _is_number(value: object) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_other_values(
    report: Report, saved: dict, recomputed: dict, blank_ok: frozenset, skip: set
) -> None:
    """Saved text, booleans and errors must be the recomputation's exactly, and a saved value
    must be of the recomputation's type (a text or a boolean where a number belongs)."""
    before = len(report.findings)
    for ref, now in recomputed.items():
        got = saved.get(ref)
        if ref in skip or got is None or now is None:
            continue
        if _is_number(now) and _is_number(got):
            continue  # the numbers' own check, with its tolerance
        if isinstance(now, float) and not math.isfinite(now):
            continue  # an undefined number: an engine's error or blank, as it spells it
        if type(got) is type(now) and got == now:
            continue
        if got == "" and ref in blank_ok:
            continue
        report.findings.append(
            Finding(
                "stale-values", ref[0], ref[1], f"{ref[0]}!{ref[1]}, saved in the file", now, got
            )
        )
    if len(report.findings) > before:
        report.notes.append(
            f"{len(report.findings) - before} saved texts or values of another type disagree "
            "with the workbook's formulas (stale, or forged)"
        )


def check_cached(
    report: Report, cached: dict, want: dict[tuple, Expected], recomputed: dict
) -> None:
    """Values saved by Excel or LibreOffice (``cached``: (sheet, cell) → the saved value, the
    file's sheets only) must be what the workbook computes now."""
    now = {ref: e._replace(value=recomputed.get(ref)) for ref, e in want.items()}
    saved = {ref: cached[ref] for ref in want if ref in cached}
    if all(v is None for v in saved.values()):
        report.notes.append(
            "no values are saved in the file (not yet opened in Excel or "
            "LibreOffice): nothing can be stale"
        )
        return
    before = len(report.findings)
    record(report, saved, now, "saved in the file", "stale-values", STALE_RTOL)
    stale = len(report.findings) - before
    if stale:
        report.notes.append(
            f"{stale} saved values are stale: the file was edited without recalculating"
        )


def check_risk_saved(report: Report, cached: dict, risk: dict[tuple, Expected]) -> None:
    """The Risk sheet's and the bid's saved values must be the reference's on the same trials."""
    saved = {ref: cached[ref] for ref in risk if ref in cached}
    if all(v is None for v in saved.values()):
        return
    before = len(report.findings)
    record(report, saved, risk, "saved in the file", "stale-values", STALE_RTOL)
    if len(report.findings) > before:
        report.notes.append(
            f"{len(report.findings) - before} saved Monte Carlo values disagree with the "
            "reference on the file's own trials and seed"
        )


def plainly_agrees(saved: Any, value: Any) -> bool:
    """A saved number within :func:`check_everywhere`'s tolerance of an ordinary cell's value
    (not a difference's: :data:`~photocost.workbook.layout.DIFFERENCE_COLUMNS`): what a check
    of many cells may leave out before the full check of the rest."""
    if type(saved) not in (int, float) or not isinstance(value, float | int):
        return False
    return abs(saved - value) <= STALE_RTOL * _own_scale(value)


def _own_scale(value: float) -> float:
    """The size a saved number's tolerance is :data:`STALE_RTOL` of: its own, or the
    absolute floor near zero."""
    return max(abs(value), ABSOLUTE_TOLERANCE / STALE_RTOL)


def check_everywhere(
    report: Report, saved: dict, recomputed: dict, blank_ok: frozenset = frozenset()
) -> None:
    """Every saved value against its recomputation: a number within :data:`STALE_RTOL` of its
    own size (:data:`ABSOLUTE_TOLERANCE` near zero), anything else (text, a boolean, an error)
    the same type and value exactly, and a saved value of another type than the
    recomputation's a finding of its own; the cells of ``blank_ok`` may be saved blank (the
    add-in's, computed by a program without it)."""
    # cells the compared results and the findings so far already speak for (the other values'
    # check and the numbers' take disjoint cells: one skip serves both)
    skip = set(RESULT_REFS) | set(RISK_RESULT_REFS) | {(f.sheet, f.cell) for f in report.findings}
    # a date as its serial on both sides: a recomputation read back reads one as a datetime
    saved = {ref: as_serial(v) for ref, v in saved.items()}
    recomputed = {ref: as_serial(v) for ref, v in recomputed.items()}
    _check_other_values(report, saved, recomputed, blank_ok, skip)
    numbers = {
        ref: v
        for ref, v in recomputed.items()
        if isinstance(v, float) and math.isfinite(v) and _is_number(saved.get(ref))
    }

    # each cell's tolerance is its own: STALE_RTOL of its value, ABSOLUTE_TOLERANCE near
    # zero (a partial that cancels to 0 in one engine and to 1e-6 in another, a histogram's
    # normal count of 1e-11 in a tail bin, is rounding; a share 11.7 % saved as 25 %, a
    # partial 2.6e-05 as 500 or strips 8 as 8.5 is not)
    def scale(ref: tuple[str, str], v: float) -> float:
        """The size STALE_RTOL is taken of: the value, or more for a difference's cells."""
        if (ref[0], ref[1].rstrip("0123456789")) in L.DIFFERENCE_COLUMNS:
            return max(abs(v), DIFFERENCE_ABSOLUTE / DIFFERENCE_RTOL) * DIFFERENCE_RTOL / STALE_RTOL
        return _own_scale(v)

    want = {
        ref: Expected(f"{ref[0]}!{ref[1]}", v, scale(ref, v))
        for ref, v in numbers.items()
        if ref not in skip
    }
    before = len(report.findings)
    record(
        report,
        {r: saved[r] for r in want},
        want,
        "saved in the file",
        "stale-values",
        STALE_RTOL,
    )
    if len(report.findings) > before:
        report.notes.append(
            f"{len(report.findings) - before} saved values elsewhere in the workbook disagree "
            "with its formulas (stale, or forged)"
        )


def check_undated(
    report: Report,
    saved: dict,
    valid_days: int,
    created: datetime.datetime | None,
    today: datetime.date,
) -> None:
    """An undated bid's saved date and valid-until (TODAY() in the file, so never the
    reference's): the date a whole day from the file's creation to today, the valid-until
    that date and the file's validity. Moved a year on, or out of step, they are findings."""
    date_ref, until_ref = ((L.BID, L.CLIENT_HEAD_CELLS[k]) for k in ("date", "valid until"))
    date, until = saved.get(date_ref), saved.get(until_ref)
    if date is None and until is None:
        return  # never opened: nothing saved
    first = math.floor(to_excel(created)) - 1 if created is not None else None  # time zones
    last = to_excel(datetime.datetime.combine(today, datetime.time())) + 1
    whole = _is_number(date) and float(date).is_integer()
    if not (whole and (first is None or date >= first) and date <= last):
        since = f"{created:%Y-%m-%d}" if created is not None else "any day"
        report.findings.append(
            Finding(
                "stale-values",
                *date_ref,
                f"{date_ref[0]}!{date_ref[1]}, the undated bid's date, saved in the file",
                f"a whole day from {since} to {today:%Y-%m-%d}",
                date,
            )
        )
    if not (_is_number(date) and _is_number(until) and until == date + valid_days):
        report.findings.append(
            Finding(
                "stale-values",
                *until_ref,
                f"{until_ref[0]}!{until_ref[1]}, the valid-until, saved in the file",
                f"the date + {valid_days} days",
                until,
            )
        )
