"""What the commands share: the error wrapper's exit status, option types, small helpers.

Light on purpose: every command's module imports this at start-up, so it loads nothing but
click and the core's constants (each command imports its own work when it runs).
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

import click

if TYPE_CHECKING:
    from ..project.scenario import Scenario

__all__ = [
    "EXIT_REFUSED",
    "OVERLAP",
    "SIZE",
    "PercentileList",
    "output_option",
    "progress",
    "scenario_at",
    "written",
]

#: Exit status for a refused scenario or file (click uses the same for usage errors).
EXIT_REFUSED = 2


def scenario_at(path: Path | None) -> Scenario:
    """The scenario in ``path``, or the embedded default without one."""
    from ..project.scenario import default_scenario, load_scenario

    return default_scenario() if path is None else load_scenario(path)


@contextmanager
def progress(total: int, label: str) -> Iterator[Callable[[int], None] | None]:
    """A progress bar on stderr when it is a terminal; nothing otherwise."""
    if not sys.stderr.isatty():
        yield None
        return
    with click.progressbar(length=total, label=label, file=sys.stderr) as bar:
        yield bar.update


def written(path: Path, existed: bool, force: bool, name: str) -> str:
    """What a writing command did: wrote a new file, replaced one (--force), or left alone a
    file that already held exactly this (an existing file that differs is refused before)."""
    if existed and not force:
        return f"unchanged: {path} already holds this ({name})"
    return f"{'replaced' if existed else 'wrote'} {path} ({name})"


def output_option(**kwargs: object):  # type: ignore[no-untyped-def]
    """The ``-o/--output FILE`` option the writing commands share."""
    return click.option("-o", "--output", type=click.Path(path_type=Path, dir_okay=False), **kwargs)


class _Finite(click.FloatRange):
    """A finite number within a range (click's FloatRange lets NaN through)."""

    def convert(self, value: object, param: object, ctx: object) -> float:
        number = super().convert(value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number", param, ctx)
        return number


#: a length, height or accuracy of a real survey (m, rad): positive, and not astronomical
SIZE = _Finite(min=0, min_open=True, max=1e7)
OVERLAP = _Finite(min=0, max=1, max_open=True)


class PercentileList(click.ParamType):
    """A comma-separated list of percentiles, each from 1 to 99 (decimals allowed)."""

    name = "P,P,..."

    def convert(self, value: object, param: object, ctx: object) -> tuple[float, ...]:
        if isinstance(value, tuple):
            return value
        try:
            numbers = tuple(
                float(part.strip().upper().removeprefix("P")) for part in str(value).split(",")
            )
        except ValueError:
            self.fail(f"{value!r}: give percentiles as numbers, e.g. 10,50,80,90", param, ctx)
        for p in numbers:
            if not 1 <= p <= 99:
                self.fail(f"{p:g}: a percentile must be between 1 and 99", param, ctx)
        return numbers
