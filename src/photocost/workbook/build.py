"""Build the live-formula workbook from a scenario and write it safely."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from openpyxl import Workbook
from openpyxl.workbook.properties import CalcProperties

from ..errors import OutputExistsError
from ..scenario import Scenario
from . import layout as L
from .addin_sheet import addin_sheet
from .bid_sheet import bid_sheet
from .gps_sheets import (
    CAMERA_EXPOSURES,
    CAMERA_TRAJECTORY_ROWS,
    camera_sheet,
    flight_sheet,
    savings_sheet,
)
from .sheets import about_sheet, checks_sheet, costs_sheet, inputs_sheet, model_sheet
from .uncertainty_sheet import uncertainty_sheet

__all__ = [
    "DEFAULT_WORKBOOK",
    "OutputExistsError",
    "atomic_write",
    "build_camera_workbook",
    "build_workbook",
    "write_workbook",
]

#: Where ``photocost build`` writes without ``-o``.
DEFAULT_WORKBOOK = Path("workbook") / "photocost.xlsx"


def build_workbook(scenario: Scenario) -> Workbook:
    """The workbook for ``scenario``: every equation a live formula over named input cells."""
    wb = Workbook()
    sheets = {name: (wb.active if i == 0 else wb.create_sheet()) for i, name in enumerate(L.SHEETS)}
    for name, ws in sheets.items():
        ws.title = name
    inputs_sheet(wb, sheets[L.INPUTS_SHEET], scenario)
    model_sheet(wb, sheets[L.MODEL])
    uncertainty_sheet(wb, sheets[L.UNCERTAINTY])
    checks_sheet(wb, sheets[L.CHECKS])
    costs_sheet(sheets[L.COSTS])
    bid_sheet(wb, sheets[L.BID], scenario)
    flight_sheet(wb, sheets[L.FLIGHT])
    savings_sheet(sheets[L.SAVINGS])
    addin_sheet(sheets[L.ADDIN])
    about_sheet(sheets[L.ABOUT], scenario)
    # automatic calculation, and a full recalculation on open: openpyxl stores no values
    wb.calculation = CalcProperties(calcMode="auto", fullCalcOnLoad=True)
    wb.properties.title = f"photocost: {scenario.project.name}"
    wb.properties.creator = "photocost"
    return wb


def build_camera_workbook(
    epochs: int = CAMERA_TRAJECTORY_ROWS, exposures: int = CAMERA_EXPOSURES
) -> Workbook:
    """The camera-position workbook: paste a trajectory and exposure times, read positions."""
    wb = Workbook()
    wb.active.title = L.CAMERA
    camera_sheet(wb.active, epochs, exposures)
    wb.calculation = CalcProperties(calcMode="auto", fullCalcOnLoad=True)
    wb.properties.title = "photocost: camera positions from airborne GPS"
    wb.properties.creator = "photocost"
    return wb


def atomic_write(path: Path, write, force: bool = False, same=None) -> Path:  # type: ignore[no-untyped-def]
    """Write ``path`` through a temporary file in the same folder and an atomic rename.

    ``write(tmp_path)`` produces the file. An existing ``path`` is replaced only with ``force``,
    or when ``same(existing, new)`` says the two hold the same content (nothing is lost).
    A failure leaves no partial file behind.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # the temporary name keeps the extension: readers such as openpyxl go by it
    fd, tmp_name = tempfile.mkstemp(
        prefix=f".{path.stem}.", suffix=f".tmp{path.suffix}", dir=path.parent
    )
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_umask())
        if path.exists() and not force and not (same is not None and same(path, tmp)):
            raise OutputExistsError(str(path), "differs from what would be written")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_workbook(scenario: Scenario, path: Path = DEFAULT_WORKBOOK, force: bool = False) -> Path:
    """Build and save the workbook for ``scenario`` at ``path`` (atomically, never clobbering)."""
    from .fingerprint import same_workbook

    wb = build_workbook(scenario)
    return atomic_write(Path(path), lambda tmp: wb.save(tmp), force, same_workbook)
