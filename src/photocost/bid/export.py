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
from ..core.montecarlo import DEFAULT_TRIALS
from ..project.estimate import run_estimate
from ..project.scenario import Scenario
from ..workbook import layout as L
from ..workbook.build import build_workbook, save_workbook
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


def _bid_workbook(scenario: Scenario, only_bid: bool = False):  # type: ignore[no-untyped-def]
    wb = build_workbook(scenario)
    wb.active = wb.sheetnames.index(L.BID)
    if only_bid:  # what a PDF export prints: the Bid sheet alone
        for ws in wb.worksheets:
            ws.sheet_state = "visible" if ws.title == L.BID else "hidden"
            if ws.title != L.BID:
                ws.print_area = None  # LibreOffice prints a hidden sheet's print area
    return wb


def _write_pdf(scenario: Scenario, tmp: Path) -> None:
    with tempfile.TemporaryDirectory(prefix="photocost-bid-") as work:
        source = Path(work) / f"{tmp.stem}.xlsx"
        _bid_workbook(scenario, only_bid=True).save(source)
        (pdf,) = libreoffice_recalculate([source], Path(work) / "out", to="pdf")
        shutil.copyfile(pdf, tmp)


def write_bid(
    scenario: Scenario, path: Path, force: bool = False, inputs: Iterable[Path] = ()
) -> Path:
    """Write the bid in the format of ``path``'s extension, atomically, never clobbering and
    never over one of the run's ``inputs``."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".xlsx":
        wb = _bid_workbook(scenario)
        return save_workbook(wb, path, force, inputs)
    if suffix == ".csv":
        text = bid_csv(run_estimate(scenario, mc_samples=DEFAULT_TRIALS), scenario.bid)
        return write_text(path, text, force, inputs)
    if suffix == ".pdf":
        return atomic_write(path, lambda tmp: _write_pdf(scenario, tmp), force, same_pdf, inputs)
    raise BidFormatError(
        str(path), f"the format is chosen by the extension: {', '.join(BID_FORMATS)}"
    )
