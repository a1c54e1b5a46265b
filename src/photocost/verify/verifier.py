"""Is this workbook still the model, and are its numbers right? Without changing the file.

Two parts. The *structure audit* (:mod:`.audit`) compares the file with what the generator
builds now. The *numbers* recompute the workbook (with ``formulas``, LibreOffice or both) at the
file's own inputs and compare every result with the reference (:mod:`.compare`); values saved in
the file (as Excel or LibreOffice left them) must agree with the recomputation.
"""

from __future__ import annotations

import io
import tempfile
import zipfile
from pathlib import Path

from openpyxl.workbook.workbook import Workbook

from ..core.errors import InputError, PhotocostError
from ..core.montecarlo import DEFAULT_TRIALS
from ..core.uncertainty import DEFAULT_DELTA
from ..io.recalc import FormulasEngine
from ..io.untrusted import read_untrusted
from ..project.estimate import run_estimate
from ..project.scenario import default_scenario
from ..workbook import layout as L
from ..workbook.build import build_workbook
from .audit import audit, audit_parts, risk_settings, trials_of
from .compare import (
    RESULT_REFS,
    RISK_RESULT_REFS,
    RTOL,
    Expected,
    differences,
    reference_cells,
    risk_cells,
)
from .extract import scenario_from_workbook, workbook_from_bytes
from .findings import COSMETIC, Finding, Report
from .recompute import recompute

__all__ = [
    "ENGINES",
    "RTOL",
    "Finding",
    "Report",
    "Verifier",
    "verify_workbook",
]

#: saved values count as stale beyond this: engines agree far better, and an edit moves far more
STALE_RTOL = 1e-6
ENGINES = ("formulas", "libreoffice", "both")

#: the cells a recomputation of the results depends on: every input's value and sigma, and delta
INPUT_CELLS = [*L.VALUE_REFS, *L.SIGMA_REFS, L.DELTA_CELL]


class Verifier:
    """Verifies workbooks one after another, reusing what stays the same between them.

    That is the generator's own workbook, which every file is audited against (one per trial
    count), and its model compiled by ``formulas``: a file whose audit finds nothing holds
    exactly the generator's formulas and names, so recomputing it is evaluating that compiled
    model at the file's inputs (loading each file's formulas again would give the same numbers,
    slowly). A file with any finding is recomputed from its own formulas.

    The Risk sheet's statistics and the bid are compared with the reference on the file's own
    trials and seed. ``formulas`` recomputes them only for a file with findings (the trials'
    100,000 cells take it seconds); for a clean file their formulas are the generator's, and
    the values saved in the file are compared with the reference. LibreOffice recomputes them
    always.
    """

    def __init__(self, engine: str = "formulas", allow_cosmetic: bool = False) -> None:
        if engine not in ENGINES:
            raise ValueError(f"engine {engine!r}: use one of {', '.join(ENGINES)}")
        self.engine = engine
        self.allow_cosmetic = allow_cosmetic
        self._expected: dict[int, Workbook] = {}
        self._compiled: FormulasEngine | None = None

    @property
    def expected(self) -> Workbook:
        """The generator's workbook with the default trials (what ``photocost build`` writes)."""
        return self.expected_for(DEFAULT_TRIALS)

    def expected_for(self, trials: int) -> Workbook:
        """The generator's workbook with ``trials`` trials, built once."""
        if trials not in self._expected:
            self._expected[trials] = build_workbook(default_scenario(), trials)
        return self._expected[trials]

    def _generator_model(self) -> FormulasEngine:
        if self._compiled is None:
            with tempfile.TemporaryDirectory(prefix="photocost-verify-") as tmp:
                path = Path(tmp) / "generator.xlsx"
                # without the trials: the model's results do not depend on them
                self.expected_for(0).save(path)
                self._compiled = FormulasEngine(path, INPUT_CELLS, RESULT_REFS)
        return self._compiled

    def _formulas(self, path: Path, found: Workbook, clean: bool, report: Report) -> dict:
        if not clean:
            return recompute(path, "formulas", [*RESULT_REFS, *RISK_RESULT_REFS])
        values = [found[sheet][cell].value for sheet, cell in INPUT_CELLS]
        report.notes.append(
            "its formulas are the generator's: recomputed with the generator's "
            "model compiled by formulas, at the file's inputs"
        )
        return self._generator_model().evaluate(values)

    def verify(self, path: Path) -> Report:
        """Verify one workbook; the file is only ever read."""
        path = Path(path)
        report = Report(str(path), allow_cosmetic=self.allow_cosmetic)
        try:
            data = read_untrusted(path)
            found = workbook_from_bytes(data)
            cached = workbook_from_bytes(data, data_only=True)
        except PhotocostError as error:
            report.refused = error.message
            return report
        except (OSError, ValueError, KeyError) as error:  # openpyxl on a damaged part
            report.refused = f"{path}: cannot be read as a workbook ({error})"
            return report

        trials = trials_of(found)
        report.findings += audit_parts(zipfile.ZipFile(io.BytesIO(data)).namelist())
        report.findings += audit(found, self.expected_for(trials))
        clean = all(f.kind in COSMETIC for f in report.findings)  # the formulas are intact
        if {f.kind for f in report.findings} & {"sheet-missing", "cells-moved"}:
            report.notes.append("numbers not checked: the workbook's layout has changed")
            return report
        try:
            scenario = scenario_from_workbook(found, str(path))
        except InputError:
            report.notes.append("numbers not checked: the inputs are not all valid numbers")
            return report
        seed, chosen = risk_settings(found)
        estimate = run_estimate(scenario, _delta(found), trials or None, seed)
        want = reference_cells(estimate)
        risk = risk_cells(estimate, chosen) if trials else {}
        engines = ("formulas", "libreoffice") if self.engine == "both" else (self.engine,)
        report.engines = engines
        recomputed: dict = {}
        for name in engines:
            if name == "formulas":
                recomputed = self._formulas(path, found, clean, report)
            else:
                recomputed = recompute(path, name, [*RESULT_REFS, *RISK_RESULT_REFS])
            checked = {**want, **risk} if not clean or name != "formulas" else want
            if risk and clean and name == "formulas":
                report.notes.append(
                    f"the Risk sheet's and the bid's formulas over its {trials:,} trials are the "
                    "generator's: their saved values are checked against the reference on the "
                    "file's trials and seed (--engine libreoffice recomputes them)"
                )
            _record(report, recomputed, checked, name, "numbers", RTOL)
        _check_cached(report, cached, want, recomputed)
        if risk:
            _check_risk_saved(report, cached, risk)
        return report


def _record(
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


def _delta(found: Workbook) -> float:
    """The workbook's own relative step of the error routine (an editable cell)."""
    sheet, cell = L.DELTA_CELL
    value = found[sheet][cell].value if sheet in found.sheetnames else None
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0
    return float(value) if ok else DEFAULT_DELTA


def verify_workbook(path: Path, engine: str = "formulas") -> Report:
    """Verify one workbook (see :class:`Verifier` to verify many); the file is only read."""
    return Verifier(engine).verify(path)


def _check_cached(
    report: Report, cached: Workbook, want: dict[tuple, Expected], recomputed: dict
) -> None:
    """Values saved by Excel or LibreOffice must be what the workbook computes now."""
    now = {ref: e._replace(value=recomputed.get(ref)) for ref, e in want.items()}
    saved = {}
    for sheet, cell in want:
        if sheet in cached.sheetnames:
            saved[(sheet, cell)] = cached[sheet][cell].value
    if all(v is None for v in saved.values()):
        report.notes.append(
            "no values are saved in the file (not yet opened in Excel or "
            "LibreOffice): nothing can be stale"
        )
        return
    before = len(report.findings)
    _record(report, saved, now, "saved in the file", "stale-values", STALE_RTOL)
    stale = len(report.findings) - before
    if stale:
        report.notes.append(
            f"{stale} saved values are stale: the file was edited without recalculating"
        )


def _check_risk_saved(report: Report, cached: Workbook, risk: dict[tuple, Expected]) -> None:
    """The Risk sheet's and the bid's saved values must be the reference's on the same trials."""
    saved = {ref: cached[ref[0]][ref[1]].value for ref in risk if ref[0] in cached.sheetnames}
    if all(v is None for v in saved.values()):
        return
    before = len(report.findings)
    _record(report, saved, risk, "saved in the file", "stale-values", STALE_RTOL)
    if len(report.findings) > before:
        report.notes.append(
            f"{len(report.findings) - before} saved Monte Carlo values disagree with the "
            "reference on the file's own trials and seed"
        )
