"""The numbers stage: whether the file's numbers can be recomputed, the engines that recompute
them, each engine's numbers against the reference, and every saved value against them."""

from __future__ import annotations

from concurrent.futures import Future
from typing import Any

from openpyxl.workbook.workbook import Workbook

from ...boundary.open_workbook import formula_saved_values, saved_values
from ...boundary.recalc import Ref, find_soffice
from ...boundary.untrusted import Census, Checked
from ...core.errors import PhotocostError
from ...workbook import layout as L
from ...workbook.sheet_inputs import SheetInputs
from ..case import Case
from ..engines import RECOMPUTE_LIMITS
from ..findings import Report
from ..package.reach_audit import recompute_hazard
from ..structure.cell_audit import cell_formula, editable_cells
from .compare import RESULT_REFS, RISK_RESULT_REFS, RTOL, Expected
from .recompute import recompute
from .saved_values import as_serial, check_everywhere, record
from .trials import check_trials

__all__ = [
    "NOT_FROM_THE_FILE",
    "TEXT_NOT_FROM_THE_FILE",
    "check_saved_everywhere",
    "engine_numbers",
    "engines_for",
    "numbers_checkable",
    "read_saved",
    "saved_cells",
]


#: what a calibrated file holds that nothing in the file can confirm (issue 39, item 3)
NOT_FROM_THE_FILE = (
    "not verifiable from the file alone: the Calibration sheet's factors and its record of "
    "completed jobs (their actuals, where each fell, their sources and ids) are the firm's "
    "ledger's, not anything the file computes; verify checks the numbers they give, not "
    "the numbers themselves: compare them with the ledger (photocost calibrate)"
)

TEXT_NOT_FROM_THE_FILE = (
    "not verifiable from the file alone: the hidden Scenario sheet's text (the scenario file "
    "it was built from, comments and all) is what photocost extract writes the values into, "
    "and the About sheet's scenario file is the name it was read from; verify checks that "
    "they are text only, in their place, and that nothing reads them, not what they say: "
    "extract writes every value from the workbook's own cells"
)


def numbers_checkable(case: Case) -> bool:
    """Whether the numbers can be recomputed; the notes say what the file cannot confirm, and
    why the numbers are not checked when they are not."""
    report = case.read.report
    stop = recompute_hazard(case.read.checked.census, report.findings)
    if stop is not None:  # e.g. recomputing would follow a link or a WEBSERVICE call
        report.notes.append(f"numbers not checked: {stop}")
        return False
    if case.scenario is not None and case.scenario.calibration is not None:
        report.notes.append(NOT_FROM_THE_FILE)
    if L.SCENARIO_TEXT in case.found.sheetnames:
        report.notes.append(TEXT_NOT_FROM_THE_FILE)
    if case.scenario is None or case.estimate is None:
        report.notes.append(
            "numbers not checked: the file's inputs are not all valid (each refused value is a "
            "finding at its cell)"
        )
        return False
    return True


def read_saved(case: Case, asked: set) -> dict | None:
    """The saved values of every cell checked: from what the reads so far hold, else one
    read-only pass (the Trials sheet unread either way); None when the file refuses it."""
    read = case.read
    try:
        cached = formula_saved_values(read.checked.census, case.found, read.package, asked)
        if cached is None:
            cached = saved_values(read.checked.data, asked, read.report.path)
    except PhotocostError as error:
        read.report.refused = error.message
        return None
    return {ref: as_serial(value) for ref, value in cached.items()}


def engine_numbers(
    report: Report,
    checked: Checked,
    shown: str,
    engines: tuple[str, ...],
    clean: bool,
    expected: tuple[dict[Ref, Expected], dict[Ref, Expected]],
    trials: int,
    libreoffice: Future | None,
) -> dict[Ref, Any]:
    """Each engine's numbers against the reference (``expected``: the model's results and the
    Risk sheet's); the last engine's, which the saved values are then compared with."""
    want, risk = expected
    recomputed: dict[Ref, Any] = {}
    for name in engines:
        if name == "auto":  # a clean file: the reference's numbers
            recomputed = {ref: e.value for ref, e in want.items()}
            report.notes.append(
                "its formulas and names are the generator's (the audit is clean), which the "
                "test harness ties to the reference: its numbers are the reference's at the "
                "file's inputs, and its saved values are checked against them "
                "(--engine formulas or libreoffice recomputes its formulas)"
            )
        elif name == "formulas":  # the file's own formulas, recomputed
            refs = RESULT_REFS if clean else [*RESULT_REFS, *RISK_RESULT_REFS]
            recomputed = recompute(checked.data, shown, refs)
        else:  # one LibreOffice run gives every cell: the saved values' check reads it too
            assert libreoffice is not None
            recomputed = libreoffice.result()
        checked = {**want, **risk} if not clean or name == "libreoffice" else want
        if risk and clean and name != "libreoffice":  # 100,000 trial cells: seconds more
            report.notes.append(
                f"the Risk sheet's and the bid's formulas over its {trials:,} trials are the "
                "generator's: their saved values are checked against the reference on the "
                "file's trials and seed (--engine libreoffice recomputes them)"
            )
        record(report, recomputed, checked, name, "numbers", RTOL)
    return recomputed


def engines_for(engine: str, clean: bool, census: Census, report: Report) -> tuple[str, ...]:
    """The engines that recompute this file: ``auto`` is the reference for a clean file and
    LibreOffice for one with findings (its own formulas, in seconds; ``formulas`` would take
    half a minute); each engine within its limit of cells (a note says which was left out)."""
    if engine == "auto" and clean:
        return ("auto",)
    if engine == "auto":
        if find_soffice() is None:
            report.notes.append(
                "numbers not recomputed: the file has findings and LibreOffice, which recomputes "
                "its own formulas in seconds, is not installed (--engine formulas recomputes "
                "them in Python, in about half a minute)"
            )
            return ()
        wanted: tuple[str, ...] = ("libreoffice",)
    else:
        wanted = ("formulas", "libreoffice") if engine == "both" else (engine,)
    kept = tuple(name for name in wanted if census.computed <= RECOMPUTE_LIMITS[name])
    for name in wanted:
        if name not in kept:
            report.notes.append(
                f"numbers not recomputed by {name}: its formulas fill about "
                f"{census.computed:,} cells, more than the {RECOMPUTE_LIMITS[name]:,} {name} "
                "recomputes within verify's time (the audit's findings stand)"
            )
    return kept


def saved_cells(generator: Workbook) -> tuple[list[Ref], list[Ref]]:
    """The generator's formula cells whose saved values are checked, on every sheet but the
    Trials sheet's table (:func:`check_trials` compares it) and the bid's dates when it is
    dated the day it is opened (TODAY(): :func:`.saved_values.check_undated`); and apart, the
    tornado's (the Uncertainty sheet's columns it fills)."""
    everywhere, tornado = [], []
    volatile = set()
    if L.PRICING in generator.sheetnames and generator[L.PRICING][
        L.bid_meta_cell("date")
    ].value in (
        None,
        "",
    ):
        volatile = {(L.BID, L.CLIENT_HEAD_CELLS[k]) for k in ("date", "valid until")}
    for ws in generator.worksheets:
        if ws.title == L.TRIALS:
            continue
        unlocked = editable_cells(ws)
        for key, cell in ws._cells.items():
            if key in unlocked or not isinstance(cell.value, str) or cell_formula(cell) is None:
                continue
            if (ws.title, cell.coordinate) in volatile:
                continue
            in_tornado = ws.title == L.UNCERTAINTY and L.in_tornado(key[1])
            (tornado if in_tornado else everywhere).append((ws.title, cell.coordinate))
    return everywhere, tornado


def check_saved_everywhere(
    report: Report,
    found: Workbook,
    cached: dict[Ref, Any],
    clean: bool,
    lo_values: dict | None,
    generator: Workbook,
    sheet: SheetInputs | None,
    checked: tuple[list[Ref], list[Ref]],
) -> None:
    """Values saved on every sheet must be what the formulas give now (forged or stale):
    ``checked`` the generator's cells whose values are (:func:`saved_cells`, found once).

    For a clean file that is what the generator saves for its scenario and its other
    editable cells as the file holds them (delta, the flight plan, the GPS savings, the
    Risk sheet's seed and percentile): the reference's values, which the harness ties to
    the formulas. Every editable cell a formula reads is one of those (the notes are text
    no formula reads); the trials too are the generator's, at the file's seed.
    """
    outputs, tornado = checked
    if L.TRIALS in found.sheetnames:
        check_trials(report, found, generator, cached)
    if L.UNCERTAINTY not in found.sheetnames:
        tornado = []
    saved = {ref: cached.get(ref) for ref in [*outputs, *tornado]}
    # the Add-in sheet's results (the add-in's functions, and what they compare) are blank
    # where the program has no add-in
    addin = frozenset(ref for ref in outputs if ref[0] == L.ADDIN)
    if all(v is None for v in saved.values()):
        return  # nothing saved (a file from openpyxl): nothing can be stale
    if lo_values is not None:
        check_everywhere(report, saved, lo_values, addin)
        return
    if not clean:
        return  # a file with findings: its own recomputation is what the findings are about
    if sheet is None:  # the audit admits only numbers there: not reached for a clean file
        report.notes.append("saved values beside the flight plan and GPS savings not checked")
        return
    recomputed = {ref: generator.cached.get(ref[0], {}).get(ref[1]) for ref in saved}
    check_everywhere(report, saved, recomputed, addin)
