"""What every sheet writer may read while a workbook is built (workbook.sheets)."""

from __future__ import annotations

from dataclasses import dataclass

from ..project.estimate import Estimate
from .cached_values import CachedWorkbook
from .sheet_inputs import SheetInputs

__all__ = ["Job"]


@dataclass(frozen=True)
class Job:
    """What every sheet writer may read: the workbook, the estimate and the build's options."""

    wb: CachedWorkbook
    est: Estimate
    trials: int
    tornado: bool
    sheet: SheetInputs
