"""One file as verify checks it, made once and read by every stage: what was read of its bytes
(:class:`Read`), then the workbook, its scenario, settings and estimate, and the generator's
workbook at them (:class:`Case`). Frozen: a stage adds findings and notes to the report, never
to the case.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path

from openpyxl.workbook.workbook import Workbook

from ..boundary.untrusted import Checked
from ..project.estimate import Estimate
from ..project.scenario import Scenario
from ..workbook.sheet_inputs import SheetInputs
from .findings import Report
from .numbers.recompute import Recalculation
from .structure.refused import Replaced

__all__ = ["Case", "Read"]


@dataclass(frozen=True)
class Read:
    """What verify holds of a file once its bytes passed the untrusted checks."""

    report: Report
    path: Path
    engine: str
    checked: Checked
    package: zipfile.ZipFile
    early: Recalculation | None


@dataclass(frozen=True)
class Case:
    """One file as verify checks it, made once: what was read, the workbook, its scenario
    (None: an input it refuses stands in its way), settings and estimate, and the generator's
    workbook at them."""

    read: Read
    found: Workbook
    trials: int
    scenario: Scenario | None
    replaced: Replaced | None
    causes: int  # the findings before the audit: the refused values'
    chosen: float
    sheet: SheetInputs | None
    estimate: Estimate | None
    generator: Workbook
