"""The cyclic garbage collector around a process's bulk work (issue 39: verify in at most
half of LibreOffice's recalculation, whole processes).

openpyxl makes some hundred thousand objects for a workbook, nearly all alive until the file
is done with; the collector, run every 700 allocations, would walk them again and again for
nothing. And a process that ends needs none of its objects collected, which at exit took
tenths of a second: everything still tracked is frozen (:func:`gc.freeze`) for the end, so
the interpreter's last collection passes it by. Neither changes what any object holds.
"""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator

__all__ = ["left_for_the_exit", "let_go", "paused"]


@contextlib.contextmanager
def paused() -> Iterator[None]:
    """The collector paused while a command's bulk work runs; :func:`let_go` between its
    pieces (a folder's workbooks) collects what each left."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def let_go() -> None:
    """Collect what the work done so far left (a workbook verified: its cycles of objects)."""
    gc.collect()


def left_for_the_exit() -> None:
    """The process is ending: what is left is not collected (frozen), only let go."""
    gc.freeze()
