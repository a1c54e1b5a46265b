"""The live-formula workbook: generator, layout, and the hand-written formula table.

Its public names load on first use (PEP 562), so importing one light module of the package
(:mod:`.defaults`) does not load the spreadsheet library.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

__all__ = ["DEFAULT_WORKBOOK", "FORMULAS", "build_workbook", "write_workbook"]

#: each public name → the module that defines it
_HOME = {
    "DEFAULT_WORKBOOK": ".defaults",
    "FORMULAS": ".formula_table",
    "build_workbook": ".build",
    "write_workbook": ".build",
}


def __getattr__(name: str) -> Any:
    if name not in _HOME:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(import_module(_HOME[name], __name__), name)


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
