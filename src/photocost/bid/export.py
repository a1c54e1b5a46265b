"""``photocost bid``: the bid as a workbook (both views), a PDF of the client's Bid sheet, or
the client's line items and tax as CSV."""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Iterable
from pathlib import Path

from ..boundary.atomic_write import atomic_write, write_text
from ..boundary.recalc import libreoffice_recalculate
from ..core.errors import LocatedError
from ..project.estimate import Estimate
from ..project.scenario import Scenario
from ..workbook import layout as L
from ..workbook.build import build_workbook, save_workbook, workbook_estimate
from ..workbook.style import text
from .lines import bid_csv
from .pdf import same_pdf

__all__ = [
    "BID_FORMATS",
    "BidFormatError",
    "write_bid",
]


class BidFormatError(LocatedError, ValueError):
    """An output whose extension names no format a bid is written in."""


BID_FORMATS = (".xlsx", ".pdf", ".csv")


def bid_estimate(scenario: Scenario) -> Estimate:
    """The estimate a bid prices: the scenario's, over the workbook's default trials (kept, so
    the bid's workbook reuses them)."""
    return workbook_estimate(scenario)


def _bid_workbook(  # type: ignore[no-untyped-def]
    scenario: Scenario, only_bid: bool = False, estimate: Estimate | None = None
):
    wb = build_workbook(scenario, estimate=estimate)
    wb.active = wb.sheetnames.index(L.BID)
    if only_bid:  # what a PDF export prints: the Bid sheet alone
        for ws in wb.worksheets:
            ws.sheet_state = "visible" if ws.title == L.BID else "hidden"
            if ws.title != L.BID:
                ws.print_area = None  # LibreOffice prints a hidden sheet's print area
    return wb


def _client_workbook(scenario: Scenario, estimate: Estimate | None = None):  # type: ignore[no-untyped-def]
    """The client's Bid sheet alone, as values: no formula, no other sheet, no defined name
    and nothing of a hidden row (the markups' rows when the client sees none), so nothing of
    the firm's pricing, trials or markups is in the file, hidden or cached."""
    wb = _bid_workbook(scenario, estimate=estimate)
    ws = wb[L.BID]
    saved = wb.cached.get(L.BID, {})
    for row in ws.iter_rows():
        for cell in row:
            if ws.row_dimensions[cell.row].hidden:
                cell.value = None
            elif cell.coordinate in saved:  # a formula: the value it gives, as it is shown
                value = saved[cell.coordinate]
                if isinstance(value, str):
                    text(cell, value)
                else:
                    cell.value = value
    for other in [sheet for sheet in wb.worksheets if sheet is not ws]:
        wb.remove(other)
    for name in list(wb.defined_names):
        del wb.defined_names[name]
    wb.cached, wb.cached_arrays = {}, {}
    wb.active = 0
    return wb


def _write_pdf(scenario: Scenario, tmp: Path, estimate: Estimate | None = None) -> None:
    with tempfile.TemporaryDirectory(prefix="photocost-bid-") as work:
        source = Path(work) / f"{tmp.stem}.xlsx"
        _bid_workbook(scenario, only_bid=True, estimate=estimate).save(source)
        (pdf,) = libreoffice_recalculate([source], Path(work) / "out", to="pdf")
        shutil.copyfile(pdf, tmp)


def write_bid(
    scenario: Scenario,
    path: Path,
    force: bool = False,
    inputs: Iterable[Path] = (),
    internal: bool = False,
    estimate: Estimate | None = None,
) -> Path:
    """Write the bid in the format of ``path``'s extension, atomically, never clobbering and
    never over one of the run's ``inputs``. An ``.xlsx`` is the client's Bid sheet alone, as
    values; ``internal``: the firm's whole workbook, the client's Bid with the Pricing and the
    Risk sheets behind it (never for the client). ``estimate``: the scenario's, with
    :data:`DEFAULT_TRIALS` trials kept (:func:`bid_estimate`), when the caller has run it."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".xlsx":
        if internal:
            wb = _bid_workbook(scenario, estimate=estimate)
        else:
            wb = _client_workbook(scenario, estimate)
        return save_workbook(wb, path, force, inputs)
    if suffix == ".csv":
        text = bid_csv(estimate or bid_estimate(scenario), scenario.bid)
        return write_text(path, text, force, inputs)
    if suffix == ".pdf":
        return atomic_write(
            path, lambda tmp: _write_pdf(scenario, tmp, estimate), force, same_pdf, inputs
        )
    raise BidFormatError(
        str(path), f"the format is chosen by the extension: {', '.join(BID_FORMATS)}"
    )
