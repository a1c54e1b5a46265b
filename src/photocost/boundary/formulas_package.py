"""The ``formulas`` package, with the one worksheet function it lacks that the workbook used,
and its arrays readable as its compiled models read a fixed node.

``formulas`` knows no OFFSET. The generator wrote it only as ``OFFSET(ref,0,0)``, the same
cells read as a volatile reference (:mod:`photocost.workbook.array_reads`, which now reads them
through ``IF(NOW()>0,ref)``), so that is what is added, for the files built so: the reference
itself, for a zero offset and no new size; anything else is ``#VALUE!`` here (verify refuses
any OFFSET as a changed formula before it computes a file).
"""

from __future__ import annotations

import os
from functools import cache
from types import ModuleType
from typing import Any

__all__ = ["formulas_package"]


def _offset(ref: Any, rows: Any, cols: Any, height: Any = None, width: Any = None) -> Any:
    """OFFSET(ref, 0, 0): ``ref``; any other offset or size is not computed here."""
    import numpy as np
    from formulas.functions import Error

    zero = all(np.size(v) == 1 and np.ravel(v)[0] == 0 for v in (rows, cols))
    if zero and height is None and width is None:
        return ref
    return Error.errors["#VALUE!"]


@cache
def formulas_package() -> ModuleType:
    """``formulas``, imported once, with OFFSET(ref,0,0) among its functions."""
    os.environ.setdefault("TQDM_DISABLE", "1")  # formulas draws progress bars while loading
    import formulas
    from formulas.functions import FUNCTIONS, wrap_func

    FUNCTIONS.setdefault("OFFSET", wrap_func(_offset, ranges=True))
    _arrays_hold_their_value()
    return formulas


def _arrays_hold_their_value() -> None:
    """formulas' ``compile`` fixes each node that no input moves at its value, read as
    ``.value``: its ranges have one, its arrays not. A name whose expression gives an array
    (the workbook's volatile reads, ``IF(NOW()>0,range)``: :mod:`photocost.workbook.
    array_reads`) is such a node; an array is its own value."""
    from formulas.functions import Array

    if not hasattr(Array, "value"):
        Array.value = property(lambda self: self)  # type: ignore[attr-defined]
