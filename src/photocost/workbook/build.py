"""Build the live-formula workbook from a scenario and write it safely."""

from __future__ import annotations

import io
from collections.abc import Iterable
from pathlib import Path

from openpyxl import Workbook
from openpyxl.workbook.properties import CalcProperties

from ..boundary.atomic_write import write_bytes
from ..core.control import CONVENTIONAL, METHODS
from ..core.errors import InputError, Problem
from ..core.montecarlo import DEFAULT_TRIALS
from ..project.estimate import Estimate, run_estimate
from ..project.scenario import Scenario
from . import layout as L
from .cached_values import CachedWorkbook
from .camera_sheet import CAMERA_EXPOSURES, CAMERA_TRAJECTORY_ROWS, camera_sheet
from .defaults import DEFAULT_WORKBOOK
from .job import Job
from .sheet_inputs import SheetInputs
from .sheets import SHEETS

__all__ = [
    "DEFAULT_WORKBOOK",
    "build_camera_workbook",
    "build_workbook",
    "save_workbook",
    "workbook_estimate",
    "write_workbook",
]


def build_workbook(
    scenario: Scenario,
    trials: int = DEFAULT_TRIALS,
    tornado: bool = True,
    sheet: SheetInputs | None = None,
    estimate: Estimate | None = None,
) -> CachedWorkbook:
    """The workbook for ``scenario``: every equation a live formula over named input cells,
    and the whole model over ``trials`` Monte Carlo trials (0: no Risk and Trials sheets).

    Saved, every formula carries the value the Python reference computes for it. Without
    ``tornado`` the Uncertainty sheet leaves its tornado out (its two copies of the model per
    input are a third of the workbook's formulas). ``sheet``: the editable cells outside the
    scenario (delta, the flight plan, the GPS savings) as a user left them; the generator's
    start by default. ``estimate``: the scenario's estimate at that delta with ``trials``
    Monte Carlo trials, when the caller has already run it (it is not run twice).
    """
    sheet = sheet or SheetInputs()
    refuse_gps_control(scenario)
    est = estimate or workbook_estimate(scenario, trials, sheet)
    _check_estimate(est, scenario, sheet, trials)
    # every sheet's money in its currency (style.currency_of); its pages name the project and
    # the firm (style.printed)
    wb = CachedWorkbook(scenario.bid.currency, scenario.project.name, scenario.firm.name)
    by_gps = scenario.control.method != CONVENTIONAL
    calibrated, alternates = scenario.calibration is not None, bool(scenario.alternates)
    wanted = [s for s in SHEETS if s.wanted(trials, calibrated, by_gps, alternates)]
    tabs = [wb.active if i == 0 else wb.create_sheet() for i in range(len(wanted))]
    for record, ws in zip(wanted, tabs, strict=True):
        ws.title = record.name
    job = Job(wb, est, trials, tornado, sheet)
    for record, ws in sorted(zip(wanted, tabs, strict=True), key=lambda pair: pair[0].turn):
        record.write(ws, job)
    # automatic calculation, and a full recalculation on open (Excel recomputes the saved values)
    wb.calculation = CalcProperties(calcMode="auto", fullCalcOnLoad=True)
    wb.properties.title = f"photocost: {scenario.project.name}"
    wb.properties.creator = "photocost"
    return wb


def workbook_estimate(
    scenario: Scenario, trials: int = DEFAULT_TRIALS, sheet: SheetInputs | None = None
) -> Estimate:
    """The estimate a workbook of ``trials`` trials holds (0: none), at the delta and seed of
    ``sheet`` (the generator's by default), its trials kept for the Trials sheet: the one
    recipe ``build``, ``bid`` and verify's comparison workbook use."""
    sheet = sheet or SheetInputs()
    return run_estimate(
        scenario, sheet.delta, mc_samples=trials or None, seed=sheet.seed, keep_trials=True
    )


#: why a workbook refuses a [control] input its method does not price: it has no cell for it,
#: so an extract of the workbook would lose it
UNPRICED_CONTROL = (
    "the workbook holds the inputs its control method ({method}) prices, and no other: an "
    "extract of it would lose these; remove them, or keep them in a file of their own for "
    "compare --control"
)


def refuse_gps_control(scenario: Scenario) -> None:
    """Refuse a scenario whose ``[control]`` gives inputs its method does not price (the
    paper's conventional control prices none), naming them and why."""
    control = scenario.control
    unpriced = [s for s in control.given if s not in METHODS[control.method]]
    if unpriced:
        rule = UNPRICED_CONTROL.format(method=control.method)
        problem = Problem("[control]", ", ".join(unpriced), rule)
        raise InputError([problem], scenario.origin)


def _check_estimate(est: Estimate, scenario: Scenario, sheet: SheetInputs, trials: int) -> None:
    """A given estimate must be the one the workbook would run: else its saved values lie."""
    mc = est.monte_carlo
    same = (
        est.scenario is scenario
        and est.budget.delta == sheet.delta
        and (mc.n if mc is not None else 0) == trials
        and (mc is None or mc.seed == sheet.seed)
    )
    if not same:
        raise ValueError("the estimate given is not the workbook's (scenario, delta, trials, seed)")


def build_camera_workbook(
    epochs: int = CAMERA_TRAJECTORY_ROWS, exposures: int = CAMERA_EXPOSURES
) -> Workbook:
    """The camera-position workbook: paste a trajectory and exposure times, read positions."""
    wb = CachedWorkbook()
    wb.active.title = L.CAMERA
    camera_sheet(wb.active, epochs, exposures)
    wb.calculation = CalcProperties(calcMode="auto", fullCalcOnLoad=True)
    wb.properties.title = "photocost: camera positions from airborne GPS"
    wb.properties.creator = "photocost"
    return wb


def write_workbook(
    scenario: Scenario,
    path: Path = DEFAULT_WORKBOOK,
    force: bool = False,
    trials: int = DEFAULT_TRIALS,
    inputs: Iterable[Path] = (),
    estimate: Estimate | None = None,
) -> Path:
    """Build and save the workbook for ``scenario`` at ``path`` (atomically, never clobbering,
    never over one of the run's ``inputs``); ``estimate`` as for :func:`build_workbook`. A file
    that already holds this workbook is left as it is, and nothing is written."""
    return save_workbook(build_workbook(scenario, trials, estimate=estimate), path, force, inputs)


def save_workbook(
    wb: Workbook, path: Path, force: bool = False, inputs: Iterable[Path] = ()
) -> Path:
    """Save a built workbook at ``path`` atomically, never clobbering a file that holds
    something else (without ``force``) nor one of the run's ``inputs``; a file that already
    holds the same workbook (:func:`~.fingerprint.same_workbook`) is left untouched."""
    from .fingerprint import same_workbook

    buffer = io.BytesIO()
    wb.save(buffer)
    return write_bytes(Path(path), buffer.getvalue(), force, same_workbook, inputs)
