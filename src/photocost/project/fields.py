"""Reading one field of a scenario table: the value if it is valid, else a problem and the default.

Every table of a scenario (``[project]``, ``[firm]``, ``[bid]``) reads its keys through these,
so a wrong key, a wrong type or a control character gets the same message everywhere.
"""

from __future__ import annotations

import datetime
import difflib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from ..core.errors import Problem
from ..core.validation import brief, control_character
from .text_limits import ITEM_CHARACTERS, too_long

__all__ = [
    "beside",
    "read_date",
    "read_flag",
    "read_fraction",
    "read_text",
    "read_texts",
    "read_whole",
    "unknown",
    "unknown_keys",
]


def unknown(key: str, known: tuple[str, ...], what: str) -> str:
    """The rule for an unknown key: the known ones, and the closest if there is one."""
    close = difflib.get_close_matches(key, known, n=1)
    hint = f" (did you mean {close[0]}?)" if close else ""
    return f"unknown {what}: use {', '.join(known)}{hint}"


def unknown_keys(
    table: str, raw: Mapping[str, Any], known: tuple[str, ...], problems: list[Problem]
) -> None:
    """A problem for each key of ``raw`` that the table does not know."""
    for key in raw:
        if key not in known:
            problems.append(Problem(f"{table}.{key}", brief(raw[key]), unknown(key, known, "key")))


def read_text(
    table: str,
    raw: Mapping[str, Any],
    key: str,
    default: str,
    problems: list[Problem],
    one_line: bool = False,
) -> str:
    """A text field; ``one_line`` text (a name, a number) may not break lines."""
    value = raw.get(key, default)
    if not isinstance(value, str):
        problems.append(Problem(f"{table}.{key}", brief(value), "must be text (in quotes)"))
        return default
    if (bad := control_character(value, one_line)) is not None:
        problems.append(Problem(f"{table}.{key}", value, bad))
        return default
    if (long := too_long(f"{table}.{key}", value)) is not None:
        problems.append(Problem(f"{table}.{key}", brief(value), long))
        return default
    return value


def read_texts(
    table: str,
    raw: Mapping[str, Any],
    key: str,
    default: tuple[str, ...],
    most: int,
    problems: list[Problem],
) -> tuple[str, ...]:
    """A list of one-line texts, at most ``most`` of them (the workbook's slots)."""
    value = raw.get(key, default)
    if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
        problems.append(
            Problem(f"{table}.{key}", brief(value), 'must be a list of texts: ["...", "..."]')
        )
        return default
    if len(value) > most:
        problems.append(Problem(f"{table}.{key}", f"{len(value)} items", f"at most {most} items"))
        return default
    for item in value:
        if (bad := control_character(item, one_line=True)) is not None:
            problems.append(Problem(f"{table}.{key}", item, bad))
            return default
        if len(item) > ITEM_CHARACTERS:
            rule = f"{len(item):,} characters: at most {ITEM_CHARACTERS} an item"
            problems.append(Problem(f"{table}.{key}", brief(item), rule))
            return default
    return tuple(v.strip() for v in value if v.strip())


def read_fraction(
    table: str, raw: Mapping[str, Any], key: str, default: float, problems: list[Problem]
) -> float:
    """A fraction between 0 and 1 (a rate: 15 % is 0.15)."""
    value = raw.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 <= value <= 1:
        problems.append(
            Problem(
                f"{table}.{key}", brief(value), "must be a fraction between 0 and 1 (15 % → 0.15)"
            )
        )
        return default
    return float(value)


def read_whole(
    table: str,
    raw: Mapping[str, Any],
    key: str,
    default: int,
    bounds: tuple[int, int],
    problems: list[Problem],
) -> int:
    """A whole number within ``bounds`` (a number of days)."""
    value = raw.get(key, default)
    low, high = bounds
    if isinstance(value, float) and value.is_integer():
        value = int(value)  # a workbook's cell gives 30.0
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        problems.append(
            Problem(f"{table}.{key}", brief(value), f"must be a whole number from {low} to {high}")
        )
        return default
    return value


def read_flag(
    table: str, raw: Mapping[str, Any], key: str, default: bool, problems: list[Problem]
) -> bool:
    """A yes/no setting: ``true`` or ``false``."""
    value = raw.get(key, default)
    if not isinstance(value, bool):
        problems.append(Problem(f"{table}.{key}", brief(value), "must be true or false"))
        return default
    return value


def read_date(table: str, raw: Mapping[str, Any], key: str, problems: list[Problem]) -> str:
    """A calendar date as ISO text (``2026-12-15``), from a TOML date or ISO text; ``""`` none."""
    value = raw.get(key, "")
    if isinstance(value, datetime.datetime):
        value = value.date()
    if isinstance(value, datetime.date):
        return value.isoformat()
    if isinstance(value, str):
        try:
            return datetime.date.fromisoformat(value.strip()).isoformat() if value.strip() else ""
        except ValueError:
            pass
    problems.append(
        Problem(f"{table}.{key}", brief(value), 'must be a date such as 2026-12-15 (or "")')
    )
    return ""


def beside(origin: str) -> Path:
    """The folder a file a scenario names is read in: beside the scenario file ``origin``; in
    ``origin`` when it is a folder (a file about to be written there); else the working one."""
    if origin and Path(origin).is_dir():
        return Path(origin)
    return Path(origin).parent if Path(origin).is_file() else Path.cwd()
