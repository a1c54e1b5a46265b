"""The live-formula workbook: generator, layout, and the hand-written formula table."""

from .build import DEFAULT_WORKBOOK, build_workbook, write_workbook
from .formula_table import FORMULAS

__all__ = ["DEFAULT_WORKBOOK", "FORMULAS", "build_workbook", "write_workbook"]
