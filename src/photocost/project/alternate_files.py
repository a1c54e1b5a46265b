"""A bid's alternates (``[bid] alternates``, issue 46 item 4): the alternative plans' scenario
files, read beside the scenario that names them.

An alternate is a whole plan (its block, inputs, control, calibration); what the client is
offered is its price against the base's, under the base's bid terms, so its own ``[bid]`` and
``[firm]`` are not read, and an alternate that names alternates of its own is refused (one
level: a plan and its alternates, no chain or cycle).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..core.errors import InputError, Problem, ScenarioFileError

__all__ = ["NESTED", "Alternate", "read_alternates"]

#: why an alternate may not name alternates of its own
NESTED = "an alternate's own [bid] alternates are not read: remove them from its file"


@dataclass(frozen=True)
class Alternate:
    """One alternate: its file as ``[bid] alternates`` names it, and the plan it holds."""

    file: str
    #: a :class:`~.scenario.Scenario` (which reads its alternates through this module)
    plan: Any


def read_alternates(
    names: tuple[str, ...], load: Callable[[str], Any], problems: list[Problem]
) -> tuple[Alternate, ...]:
    """Each alternate named, its plan read with ``load`` (a file beside the scenario, or the
    plan a workbook keeps); a file that cannot be read or holds an invalid plan is a problem
    named ``bid.alternates``, the plan's own problems each under the file's name."""
    found = []
    for name in names:
        try:
            plan = load(name)
        except ScenarioFileError as exc:
            problems.append(
                Problem("bid.alternates", name, f"cannot read {exc.where}: {exc.reason}")
            )
            continue
        except InputError as exc:
            for p in exc.problems:
                problems.append(Problem(f"bid.alternates: {name}: {p.input}", p.value, p.rule))
            continue
        if plan.bid.alternates:
            problems.append(Problem(f"bid.alternates: {name}", list(plan.bid.alternates), NESTED))
            continue
        found.append(Alternate(name, plan))
    return tuple(found)
