"""A scenario's ``[correlation]`` table: the groups of inputs that move together.

::

    [correlation]
    "day rates" = { inputs = ["CAH", "DCTC", "CPOP"], rank = 0.6 }
    "production" = { inputs = ["ROP", "RPP"], rank = 0.5 }

Each group is one common factor (:mod:`photocost.core.draws`): ``rank`` is the rank (Spearman)
correlation of any two of its inputs, from 0 (independent, the paper's assumption) to 1; a
pair is a group of two. An input belongs to one group at most.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from ..core.catalogue import EXTENSIONS, INPUT_SYMBOLS
from ..core.draws import Group
from ..core.errors import Problem
from ..core.validation import brief, control_character, unknown_rule
from .fields import unknown_keys

__all__ = ["MAX_GROUPS", "MAX_NAME", "read_correlation"]

#: the most groups a scenario holds (the workbook's table has a row for each)
MAX_GROUPS = 8
#: the longest group name (a label on the Inputs sheet)
MAX_NAME = 40


EXTENSION_SYMBOLS = tuple(spec.symbol for spec in EXTENSIONS)
#: why an input beyond the paper's 37 (a block's side, a control method's) is in no group
_SIDE_ALONE = (
    "an input beyond the paper's 37 (a block's side, a control method's) is drawn alone: a "
    "group moves inputs of the paper's 37 together (its uncertainty is its own sigma or "
    "distribution, in [block] or [control])"
)


def read_correlation(raw: Any, problems: list[Problem]) -> tuple[Group, ...]:
    """The groups of ``[correlation]`` (none without the table), problems appended."""
    if raw is None:
        return ()
    if not isinstance(raw, Mapping):
        problems.append(
            Problem("[correlation]", brief(raw), 'must be a table of "name" = { inputs, rank }')
        )
        return ()
    if len(raw) > MAX_GROUPS:
        problems.append(
            Problem("[correlation]", f"{len(raw)} groups", f"at most {MAX_GROUPS} groups")
        )
        return ()
    groups: list[Group] = []
    owner: dict[str, str] = {}
    for name, entry in raw.items():
        group = _read_group(str(name), entry, problems)
        if group is None:
            continue
        for symbol in group.inputs:
            if symbol in owner:
                problems.append(
                    Problem(
                        f"correlation.{name}.inputs",
                        symbol,
                        f'already in the group "{owner[symbol]}": an input moves with one '
                        "group at most",
                    )
                )
            owner.setdefault(symbol, group.name)
        groups.append(group)
    return tuple(groups)


def _read_group(name: str, entry: Any, problems: list[Problem]) -> Group | None:
    where = f"correlation.{name}"
    start = len(problems)
    if not name.strip() or len(name) > MAX_NAME:
        problems.append(Problem(where, name, f"a group's name is 1 to {MAX_NAME} characters"))
    elif (bad := control_character(name, one_line=True)) is not None:
        problems.append(Problem(where, name, bad))
    if not isinstance(entry, Mapping):
        problems.append(Problem(where, brief(entry), "must be a table { inputs = [...], rank }"))
        return None
    unknown_keys(where, entry, ("inputs", "rank"), problems)
    members = entry.get("inputs")
    if not isinstance(members, (list, tuple)) or not all(isinstance(m, str) for m in members):
        problems.append(
            Problem(f"{where}.inputs", brief(members), 'must be a list of inputs: ["CAH", "PR"]')
        )
        members = []
    else:
        for symbol in members:
            if symbol in EXTENSION_SYMBOLS:  # beyond the 37: drawn alone, from its own variable
                problems.append(Problem(f"{where}.inputs", symbol, _SIDE_ALONE))
            elif symbol not in INPUT_SYMBOLS:
                problems.append(Problem(f"{where}.inputs", symbol, unknown_rule(symbol)))
        if len(set(members)) != len(members):
            problems.append(Problem(f"{where}.inputs", members, "names an input twice"))
        elif len(members) < 2:
            problems.append(
                Problem(f"{where}.inputs", members, "a group moves two inputs or more together")
            )
    rank = entry.get("rank")
    if (
        isinstance(rank, bool)
        or not isinstance(rank, (int, float))
        or not math.isfinite(rank)
        or not 0 <= rank <= 1
    ):
        problems.append(
            Problem(
                f"{where}.rank",
                brief(rank),
                "the rank correlation of any two of the group's inputs, from 0 (independent) "
                "to 1 (in step)",
            )
        )
    if len(problems) > start:
        return None
    return Group(name, tuple(members), float(rank))
