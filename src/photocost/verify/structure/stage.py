"""The structure stage: the file against the generator's workbook at its own inputs, its
charts and their places too."""

from __future__ import annotations

from typing import Any

from ..case import Case
from ..package.package_audit import VBA_PART, is_xlsm
from .audit import audit
from .chart_audit import audit_charts, read_charts
from .chart_place import audit_chart_places
from .empty_values import empty_saved

__all__ = ["audited"]


def audited(case: Case) -> Any:
    """The audit of the file against the generator's workbook, its charts' too (returned)."""
    read, report = case.read, case.read.report
    macros = any(f.kind == "macro-content" for f in report.findings)
    if is_xlsm(read.path) and VBA_PART in read.package.namelist() and not macros:
        report.notes.append(
            "its VBA project holds xlwings' wrapper for photocost's functions and empty "
            "document modules only (read as data, never run)"
        )
    report.findings += audit(case.found, case.generator)
    report.findings += empty_saved(read.checked.census, read.package, case.generator)
    charts = read_charts(read.package)
    report.findings += audit_charts(charts, case.generator)
    report.findings += audit_chart_places(read.package, case.found, case.generator)
    return charts
