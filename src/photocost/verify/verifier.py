"""Is this workbook still the model, and are its numbers right? Without changing the file.

Two parts. The *structure audit* (:mod:`.audit`) compares the file with what the generator
builds now. The *numbers* recompute the workbook (with ``formulas``, LibreOffice or both) at the
file's own inputs and compare every result with the reference (:mod:`.compare`); values saved in
the file (as Excel or LibreOffice left them) must agree with the recomputation. The default
engine, ``auto``, takes a clean file's numbers from the reference (its formulas are the
generator's, which the test harness ties to the reference) and checks its saved values
against them; a file with findings is recomputed from its own formulas.
"""

from __future__ import annotations

import datetime
import hashlib
import io
import tempfile
import zipfile
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from contextlib import ExitStack
from dataclasses import replace
from pathlib import Path
from typing import Any

from openpyxl.workbook.workbook import Workbook

from ..boundary.collector import let_go
from ..boundary.open_workbook import (
    sheet_parts,
    workbook_from_checked,
)
from ..boundary.recalc import Ref, find_soffice, libreoffice_recalculate, read_values
from ..boundary.untrusted import Checked, inspect_untrusted
from ..core.errors import InputError, PhotocostError
from ..core.montecarlo import DEFAULT_TRIALS
from ..core.uncertainty import DEFAULT_DELTA
from ..project.contingency import UnpricedError
from ..project.estimate import Estimate
from ..project.scenario import Scenario, default_scenario
from ..workbook import layout as L
from ..workbook.alternates_sheet import alternates_priced_at
from ..workbook.build import build_workbook, workbook_estimate
from ..workbook.read import scenario_from_tables, scenario_tables, sheet_inputs_from_workbook
from ..workbook.sheet_inputs import SheetInputs
from .case import Case, Read
from .engines import EARLY_CELLS, ENGINES, RECOMPUTE_LIMITS
from .findings import Finding, Report
from .numbers.chart_caches import cached_refs, check_chart_caches
from .numbers.compare import (
    RESULT_REFS,
    RISK_RESULT_REFS,
    RTOL,
    reference_cells,
    risk_cells,
)
from .numbers.recompute import Recalculation
from .numbers.saved_values import (
    check_cached,
    check_risk_saved,
    check_undated,
)
from .numbers.stage import (
    check_saved_everywhere,
    engine_numbers,
    engines_for,
    numbers_checkable,
    read_saved,
    saved_cells,
)
from .package.element_audit import WATCHED
from .package.forbidden import SUSPECT
from .package.package_audit import is_xlsm
from .package.reach_audit import ODF_REACH, odf_reach, recompute_hazard
from .package.stage import first_findings
from .structure.audit import moved, risk_settings, trials_of
from .structure.editable_audit import spread_findings
from .structure.refused import Replaced, collapse_consequences, replace_refused
from .structure.stage import audited

__all__ = [
    "ENGINES",
    "RTOL",
    "Finding",
    "Report",
    "Verifier",
    "verify_workbook",
]


#: the sheets the scenario is read from (:func:`~photocost.workbook.read.scenario_tables`)
READ_SHEETS = (L.INPUTS_SHEET, L.PRICING, L.CALIBRATION)


#: the generator's workbooks of files' own scenarios a verifier keeps (each about 6 MB held)
BUILT_KEPT = 4


class Verifier:
    """Verifies workbooks one after another, reusing what stays the same between them.

    That is the generator's own workbook, which every file is audited against (one per trial
    count), and the list of the formula cells whose saved values are checked.

    With ``auto`` a clean file's numbers are the reference's (its formulas are the generator's);
    with ``formulas`` its own formulas are recomputed. The Risk sheet's statistics and the bid
    are compared with the reference on the file's own trials and seed: ``formulas`` recomputes
    them for a file with findings (the trials' 100,000 cells take it seconds); for a clean file
    their formulas are the generator's, and the values saved in the file are compared with the
    reference. LibreOffice recomputes them always.
    """

    def __init__(self, engine: str = "auto", allow_cosmetic: bool = False) -> None:
        if engine not in ENGINES:
            raise ValueError(f"engine {engine!r}: use one of {', '.join(ENGINES)}")
        self.engine = engine
        self.allow_cosmetic = allow_cosmetic
        self._expected: dict[int, Workbook] = {}
        #: the generator's workbooks of the last files' own scenarios: a folder of one job's
        #: returned copies is built for once (origin aside, as for the default: the About
        #: sheet's file name is not compared)
        self._built: list[tuple[tuple[Scenario, int, SheetInputs], Workbook]] = []
        #: the default scenario, as a file's own compares with it (wherever it came from)
        self._default = replace(default_scenario(), origin="")
        #: each file of a folder → the digest of the bytes LibreOffice recalculated (None: the
        #: file is its output) and its recalculated copy (one soffice run for all)
        self._recalculated: dict[Path, tuple[bytes | None, Path]] = {}

    def verify_all(
        self, paths: list[Path], progress: Callable[[int], None] | None = None
    ) -> list[Report]:
        """Verify many workbooks; with LibreOffice, one soffice process recalculates them all
        (each file checked as untrusted first), not one process a file."""
        with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
            if self.engine in ("libreoffice", "both") and len(paths) > 1:
                self._recalculate_all(paths, Path(tmp))
            try:
                reports = []
                for n, path in enumerate(paths):
                    if n:
                        let_go()  # the workbooks of the file before (the collector paused)
                    reports.append(self.verify(path))
                    if progress is not None:
                        progress(1)
                return reports
            finally:
                self._recalculated = {}

    def _recalculate_all(self, paths: list[Path], tmp: Path) -> None:
        """One LibreOffice run for the folder's files, each checked first as verify checks
        it: a file refused, or one that anything found so far says LibreOffice may not open
        (:func:`.reach_audit.recompute_hazard`), is left out. Each result is kept with the
        digest of the bytes it recalculated: verify uses it only for the same bytes."""
        copies, digests = {}, {}
        for i, path in enumerate(paths):
            if Path(path).suffix.lower() != ".xlsx":
                continue  # an .ods goes its own way (converted first)
            try:
                checked = inspect_untrusted(Path(path), watch=WATCHED, suspect=SUSPECT)
            except PhotocostError:
                continue  # refused: verify says why, and LibreOffice never opens it
            if recompute_hazard(checked.census, first_findings(checked)) is not None:
                continue  # verify says why its numbers are not checked
            copy = tmp / "in" / f"{i:05d}-{Path(path).name}"  # two folders may share a name
            copy.parent.mkdir(exist_ok=True)
            copy.write_bytes(checked.data)
            copies[Path(path)], digests[Path(path)] = copy, _digest(checked.data)
        if not copies:
            return
        try:
            outs = libreoffice_recalculate(list(copies.values()), tmp / "out")
        except PhotocostError:
            return  # each file is then recalculated on its own, and a failure is its own
        self._recalculated = {
            path: (digests[path], out) for path, out in zip(copies, outs, strict=True)
        }

    def _libreoffice(
        self, path: Path, checked: Checked, early: Recalculation | None, refs: list[Ref]
    ) -> dict:
        """The cells ``refs`` as LibreOffice recalculates the file: from the folder's one run
        when there was one, else from the run started early, else in a run of its own."""
        digest, done = self._recalculated.get(Path(path), (None, None))
        if done is not None and done.is_file() and digest in (None, _digest(checked.data)):
            return read_values(done, refs)
        if early is not None:
            return early.values(refs)
        run = Recalculation(checked.data, Path(path).name)
        try:
            return run.values(refs)
        finally:
            run.close()

    @property
    def expected(self) -> Workbook:
        """The generator's workbook with the default trials (what ``photocost build`` writes)."""
        return self.expected_for(DEFAULT_TRIALS)

    def expected_for(self, trials: int) -> Workbook:
        """The generator's workbook with ``trials`` trials, built once."""
        if trials not in self._expected:
            self._expected[trials] = build_workbook(default_scenario(), trials)
        return self._expected[trials]

    def _scenario_of(
        self, found: Workbook, shown: str, report: Report, trials: int
    ) -> tuple[Scenario | None, Replaced | None]:
        """The scenario the file's editable cells hold, or None when they hold no valid one;
        a distribution's number or a group's correlation that breaks its rule is a finding
        at its cell (the value and sigma cells have their own audit). Then the numbers are
        still compared, at the file's valid values and the generator's for each refused one
        (:mod:`.refused`): the scenario that makes, and what it replaced."""
        if L.INPUTS_SHEET not in found.sheetnames:
            return None, None  # a sheet missing: the audit says so
        tables = scenario_tables(found)
        try:
            return scenario_from_tables(found, tables, shown), None
        except InputError as error:
            report.findings += spread_findings(found, error.problems)
            default = self.expected_for(trials)
            read = [s for s in READ_SHEETS if s in default and s in found]
            if any(moved(s, default[s], found[s]) for s in read):
                return None, None  # rows moved: no value is where it is read (the audit's)
            replaced = replace_refused(
                tables,
                error.problems,
                self._default,
                lambda t: scenario_from_tables(found, t, shown),
            )
            if replaced is None:
                return None, None
            report.notes.append(replaced.note)
            return replaced.scenario, replaced

    def _generator(
        self,
        scenario: Scenario | None,
        trials: int,
        sheet: SheetInputs,
        estimate: Estimate | None,
    ) -> Workbook:
        """What the generator writes for the file's own inputs (its scenario, trials and other
        editable cells), built once: the audit compares the file with it, and the saved values
        are its values. The default scenario's workbook, kept for the folder, when the file
        holds that, or holds no valid scenario."""
        if scenario is None:
            return self.expected_for(trials)
        plain = sheet.plain(estimate) if estimate is not None else sheet
        if plain == SheetInputs() and replace(scenario, origin="") == self._default:
            return self.expected_for(trials)
        key = (replace(scenario, origin=""), trials, sheet)
        for known, workbook in self._built:
            if known == key:
                return workbook
        same_run = (estimate is not None and estimate.trial_table is not None) or not trials
        workbook = build_workbook(
            scenario, trials, sheet=sheet, estimate=estimate if same_run else None
        )
        self._built = [*self._built[-(BUILT_KEPT - 1) :], (key, workbook)]
        return workbook

    def verify(self, path: Path) -> Report:
        """Verify one workbook; the file is only ever read.

        An OpenDocument file (.ods) is checked, converted to .xlsx by LibreOffice in a private
        folder and verified with LibreOffice, or refused with what to do when LibreOffice is
        not installed.
        """
        path = Path(path)
        if path.suffix.lower() != ".ods":
            return self._verify(path, str(path), self.engine)
        report = Report(str(path), allow_cosmetic=self.allow_cosmetic)
        if find_soffice() is None:
            report.refused = (
                f"{path}: an OpenDocument (.ods) workbook is read through LibreOffice, which is "
                "not installed: install LibreOffice, or save the file as .xlsx"
            )
            return report
        try:
            checked = inspect_untrusted(path, "ods", suspect=ODF_REACH)
            if (reach := odf_reach(checked.census)) is not None:  # converting recalculates it
                report.refused = (
                    f"{path}: refused: {reach} when it converts it (nothing was converted)"
                )
                return report
            data = checked.data
            with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
                copy = Path(tmp) / "in" / path.name
                copy.parent.mkdir()
                copy.write_bytes(data)  # the bytes checked, not the file read again
                (converted,) = libreoffice_recalculate([copy], Path(tmp) / "out")
                # the conversion is LibreOffice's recalculation: its values, not a second run
                self._recalculated[converted] = (None, converted)
                try:
                    report = self._verify(converted, str(path), "libreoffice")
                finally:
                    del self._recalculated[converted]
        except PhotocostError as error:
            report.refused = error.message
            return report
        report.notes.append("an .ods workbook: converted to .xlsx and recomputed by LibreOffice")
        return report

    def _verify(self, path: Path, shown: str, engine: str) -> Report:
        report = Report(shown, allow_cosmetic=self.allow_cosmetic)
        try:
            checked = inspect_untrusted(path, vba=is_xlsm(path), watch=WATCHED, suspect=SUSPECT)
        except PhotocostError as error:
            report.refused = error.message
            return report
        package = zipfile.ZipFile(io.BytesIO(checked.data))
        # what decides whether LibreOffice may open the file at all, read first
        report.findings += first_findings(checked, package, vba=is_xlsm(path))
        with ExitStack() as stack:
            early = self._early(path, engine, checked, package, report.findings)
            if early is not None:
                stack.callback(early.close)
            self._audit_and_check(report, path, engine, checked, package, early)
        return report

    def _early(
        self,
        path: Path,
        engine: str,
        checked: Checked,
        package: zipfile.ZipFile,
        findings: list[Finding],
    ) -> Recalculation | None:
        """LibreOffice started now, to recalculate while the file is read and audited: when
        it is asked for (``--engine libreoffice`` or ``both``) or likely (more cells outside
        the Trials sheet than :data:`EARLY_CELLS`, which the generator's own file never
        holds: cells it leaves empty hold something), and nothing found so far says it may
        not open the file. It is stopped, unread, if the audit then says it is not wanted."""
        census = checked.census
        if engine == "formulas" or Path(path) in self._recalculated or find_soffice() is None:
            return None
        if census.computed > RECOMPUTE_LIMITS["libreoffice"]:
            return None
        if recompute_hazard(census, findings) is not None:
            return None
        if engine == "auto":  # likely: the Trials sheet's part read only when it matters
            in_trials = census.part_cells.get(sheet_parts(package).get(L.TRIALS, ""), 0)
            if census.cells - in_trials <= EARLY_CELLS:
                return None
        return Recalculation(checked.data, Path(path).name)

    def _audit_and_check(
        self,
        report: Report,
        path: Path,
        engine: str,
        checked: Checked,
        package: zipfile.ZipFile,
        early: Recalculation | None,
    ) -> None:
        """The file's audit against the generator's, then its numbers and saved values, in
        stages over one case: read, audited, numbers recomputed, saved values checked."""
        case = self._case(Read(report, path, engine, checked, package, early))
        if case is None:
            return
        charts = audited(case)
        if not numbers_checkable(case):
            return
        self._check_numbers(case, charts)

    def _case(self, read: Read) -> Case | None:
        """The file read as a workbook, its scenario and settings, its estimate and the
        generator's workbook at them; None when the file ends here (refused, or a bid its
        trials cannot price: the finding says so)."""
        report, shown = read.report, read.report.path
        try:
            found = workbook_from_checked(read.checked, shown=shown)
        except PhotocostError as error:
            report.refused = error.message
            return None
        except (OSError, ValueError, KeyError) as error:  # openpyxl on a damaged part
            report.refused = f"{shown}: cannot be read as a workbook ({error})"
            return None
        trials = trials_of(found)
        scenario, replaced = self._scenario_of(found, shown, report, trials)
        causes = len(report.findings)
        seed, chosen = risk_settings(found)
        delta = _delta(found)
        sheet = sheet_inputs_from_workbook(found, delta) if _has_sheet_inputs(found) else None
        # what the generator writes at the file's own settings: its seed and percentile too
        settings = replace(
            sheet or SheetInputs(delta),
            seed=seed,
            chosen=chosen,
            alternates_at=alternates_priced_at(found),
        )
        estimate = None
        if scenario is not None:
            # the trials kept: the generator's workbook reuses this estimate, at the file's seed
            estimate = workbook_estimate(scenario, trials, settings)
        try:
            generator = self._generator(scenario, trials, settings, estimate)
        except UnpricedError as error:  # a bid the trials cannot price
            report.notes.append("numbers not checked: the bid cannot be priced at its percentile")
            if replaced is None:  # else at the refused values' replacements: those are the
                cell = L.SETTING_COL(L.PERCENTILE_ROW)  # findings
                report.findings.append(
                    Finding(
                        "unpriced",
                        L.PRICING,
                        cell,
                        "the bid's percentile",
                        error.message,
                        error.percentile,
                    )
                )
            return None
        return Case(
            read, found, trials, scenario, replaced, causes, chosen, sheet, estimate, generator
        )

    def _check_numbers(self, case: Case, charts: Any) -> None:
        """Recompute the file's numbers (LibreOffice in a process of its own while the saved
        values are read) and check every saved value against them and the reference."""
        read, report, estimate, scenario = case.read, case.read.report, case.estimate, case.scenario
        if estimate is None or scenario is None:  # numbers_checkable says so
            return
        clean = all(f.kind.cosmetic for f in report.findings)  # the formulas are intact
        engines = engines_for(read.engine, clean, read.checked.census, report)
        report.engines = engines
        if not engines:
            return  # the findings stand; a note says why nothing recomputed them
        generator, trials = case.generator, case.trials
        formula_cells = saved_cells(generator)
        everywhere = [ref for refs in formula_cells for ref in refs]
        with ThreadPoolExecutor(max_workers=1) as pool:
            libreoffice = None
            if "libreoffice" in engines:
                lo_refs = [*RESULT_REFS, *RISK_RESULT_REFS, *everywhere]
                libreoffice = pool.submit(
                    self._libreoffice, read.path, read.checked, read.early, lo_refs
                )
            want = reference_cells(estimate)
            risk = risk_cells(estimate, case.chosen) if trials else {}
            undated = {(L.BID, L.CLIENT_HEAD_CELLS[k]) for k in ("date", "valid until")}
            anchors = {
                (L.TRIALS, a) for a in getattr(generator, "cached_arrays", {}).get(L.TRIALS, {})
            }
            asked = {*want, *risk, *everywhere, *cached_refs(charts), *undated, *anchors}
            cached = read_saved(case, asked)
            if cached is None:
                return
            recomputed = engine_numbers(
                report, read.checked, report.path, engines, clean, (want, risk), trials, libreoffice
            )
            lo_values = libreoffice.result() if libreoffice is not None else None
        check_cached(report, cached, want, recomputed)
        check_chart_caches(report, charts, cached)
        if risk:
            check_risk_saved(report, cached, risk)
        if not scenario.bid.date:  # dated the day it is opened: TODAY() in the file
            today = datetime.date.today()
            valid = scenario.bid.valid_days
            check_undated(report, cached, valid, case.found.properties.created, today)
        check_saved_everywhere(
            report, case.found, cached, clean, lo_values, generator, case.sheet, formula_cells
        )
        if case.replaced is not None:
            collapse_consequences(report, case.causes, case.replaced.numeric)


def _digest(data: bytes) -> bytes:
    return hashlib.sha256(data).digest()


def _has_sheet_inputs(found: Workbook) -> bool:
    """Whether the file has the sheets of the editable cells outside the scenario."""
    return L.FLIGHT in found.sheetnames and L.SAVINGS in found.sheetnames


def _delta(found: Workbook) -> float:
    """The workbook's own relative step of the error routine (an editable cell)."""
    sheet, cell = L.DELTA_CELL
    value = found[sheet][cell].value if sheet in found.sheetnames else None
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0
    return float(value) if ok else DEFAULT_DELTA


def verify_workbook(path: Path, engine: str = "auto") -> Report:
    """Verify one workbook (see :class:`Verifier` to verify many); the file is only read."""
    return Verifier(engine).verify(path)
