"""A scenario's ``[calibration]`` table: the firm's cost factors that price its next bid.

Either a firm profile that ``photocost calibrate LEDGER -o firm.toml`` wrote, by its path
(relative to the scenario's folder)::

    [calibration]
    profile = "firm.toml"

or the factors themselves, by the task they are on (the profile's ``[factors]`` table; a
factor on ``"all the work"`` is one factor for every task)::

    [calibration]
    source = "our 12 jobs, 2015-2024"
    factors = { "measurement, reduction and adjustment" = { median = 1.15, log_sd = 0.1 } }

Each factor is lognormal: ``median`` from :data:`MEDIAN_RANGE`, ``log_sd`` from 0 to
:data:`MAX_LOG_SD`; ``jobs`` and ``years`` say what it rests on. Without the table the scenario
is priced as the paper prices it (:mod:`photocost.core.calibration`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from ..boundary.untrusted import read_limited
from ..core.calibration import ALL_WORK, Calibration, CostFactor, PastJob
from ..core.catalogue import TASKS
from ..core.errors import Problem
from ..core.validation import brief, control_character
from .fields import beside, unknown, unknown_keys
from .toml_read import tomllib

__all__ = ["MAX_LOG_SD", "MAX_RECORD", "MEDIAN_RANGE", "read_calibration"]

#: a factor's median: a firm's task costs within a tenth and ten times the model's
MEDIAN_RANGE = (0.1, 10.0)
#: a factor's log-sd: at most 1 (a factor of e either way at one sd)
MAX_LOG_SD = 1.0
#: the longest source text (the Calibration sheet's provenance line)
MAX_SOURCE = 200
#: the largest profile file read, in bytes
MAX_PROFILE_BYTES = 100_000
#: the most completed jobs a record holds (the Calibration sheet's table has a row for each)
MAX_RECORD = 200
#: the longest job id (as the ledger allows)
MAX_JOB_ID = 40
#: a record's job: its keys, the numbers in the order they must rise
_JOB_KEYS = ("id", "year", "p10", "p50", "p80", "p90", "actual", "where")
#: what a factor may cover: a task, or all the work at once
COVERS = (*TASKS, ALL_WORK)
_FACTOR_KEYS = ("median", "log_sd", "jobs", "years", "scatter", "bias_low", "bias_high")
_YEARS = (1900, 2200)


def read_calibration(raw: Any, origin: str, problems: list[Problem]) -> Calibration | None:
    """The calibration of ``[calibration]`` (None without the table), problems appended; a
    profile's path is relative to the folder of the scenario file ``origin``."""
    if raw is None:
        return None
    if not isinstance(raw, Mapping):
        problems.append(
            Problem("[calibration]", brief(raw), 'must be a table: profile = "firm.toml"')
        )
        return None
    unknown_keys("calibration", raw, ("profile", "source", "factors", "record"), problems)
    if "profile" in raw:
        if "factors" in raw:
            problems.append(
                Problem("calibration.factors", brief(raw["factors"]), "give a profile or factors")
            )
            return None
        if "record" in raw:
            problems.append(
                Problem("calibration.record", "[...]", "the profile's record is read from it")
            )
        return _profile(raw["profile"], origin, problems)
    source = raw.get("source", "")
    if not isinstance(source, str) or len(source) > MAX_SOURCE or control_character(source, True):
        problems.append(
            Problem("calibration.source", brief(source), f"one line of text, {MAX_SOURCE} at most")
        )
        source = ""
    found = _factors(raw.get("factors"), "calibration.factors", source, None, problems)
    record = _record(raw.get("record", []), "calibration.record", problems)
    return None if found is None else Calibration(found.factors, found.source, record)


def _profile(path: Any, origin: str, problems: list[Problem]) -> Calibration | None:
    where = "calibration.profile"
    if not isinstance(path, str) or not path.strip() or control_character(path, True):
        problems.append(Problem(where, brief(path), 'the profile\'s path: "firm.toml"'))
        return None
    file = beside(origin) / path
    try:
        data = tomllib.loads(read_limited(file, MAX_PROFILE_BYTES).decode("utf-8"))
    except (OSError, ValueError, RecursionError) as exc:  # unreadable, too large, not TOML
        problems.append(Problem(where, path, f"cannot read the profile {file}: {exc}"))
        return None
    head = data.get("profile", {})
    years = head.get("years") if isinstance(head, Mapping) else None
    ledger = head.get("ledger", "") if isinstance(head, Mapping) else ""
    jobs = head.get("jobs") if isinstance(head, Mapping) else None
    source = f"{path}, learnt from {ledger} ({jobs} jobs)" if ledger else path
    found = _factors(data.get("factors"), f"{path}: factors", source[:MAX_SOURCE], years, problems)
    record = _record(data.get("record", []), f"{path}: record", problems)
    return None if found is None else Calibration(found.factors, found.source, record)


def _factors(
    raw: Any, where: str, source: str, years: Any, problems: list[Problem]
) -> Calibration | None:
    if not isinstance(raw, Mapping) or not raw:
        problems.append(
            Problem(where, brief(raw), 'a table of factors: "planning" = { median, log_sd }')
        )
        return None
    start = len(problems)
    factors = []
    for covers, entry in raw.items():
        if covers not in COVERS:
            problems.append(
                Problem(f"{where}.{covers}", brief(entry), unknown(covers, COVERS, "task"))
            )
            continue
        factor = _factor(f"{where}.{covers}", covers, entry, years, problems)
        if factor is not None:
            factors.append(factor)
    if ALL_WORK in raw and len(raw) > 1:
        problems.append(Problem(where, list(raw), f'"{ALL_WORK}" covers every task: give it alone'))
    if len(problems) > start:
        return None
    return Calibration(tuple(sorted(factors, key=lambda f: COVERS.index(f.covers))), source)


def _number(raw: Any) -> bool:
    return isinstance(raw, (int, float)) and not isinstance(raw, bool) and math.isfinite(raw)


def _factor(
    where: str, covers: str, entry: Any, years: Any, problems: list[Problem]
) -> CostFactor | None:
    if not isinstance(entry, Mapping):
        problems.append(Problem(where, brief(entry), "must be a table { median, log_sd }"))
        return None
    start = len(problems)
    unknown_keys(where, entry, _FACTOR_KEYS, problems)
    median, log_sd = entry.get("median"), entry.get("log_sd")
    low, high = MEDIAN_RANGE
    if not _number(median) or not low <= median <= high:
        problems.append(
            Problem(f"{where}.median", brief(median), f"the factor's median, {low:g} to {high:g}")
        )
    if not _number(log_sd) or not 0 <= log_sd <= MAX_LOG_SD:
        problems.append(
            Problem(f"{where}.log_sd", brief(log_sd), f"the factor's log-sd, 0 to {MAX_LOG_SD:g}")
        )
    jobs = entry.get("jobs", 0)
    if isinstance(jobs, bool) or not isinstance(jobs, int) or not 0 <= jobs <= 100_000:
        problems.append(Problem(f"{where}.jobs", brief(jobs), "a whole number of jobs, 0 or more"))
    years = entry.get("years", years)
    if years is not None and not _years(years):
        problems.append(
            Problem(f"{where}.years", brief(years), "the first and last year: [2015, 2024]")
        )
    if len(problems) > start:
        return None
    span = (int(years[0]), int(years[1])) if years is not None else None
    return CostFactor(covers, float(median), float(log_sd), int(jobs), span)


def _years(raw: Any) -> bool:
    return (
        isinstance(raw, (list, tuple))
        and len(raw) == 2
        and all(isinstance(y, int) and not isinstance(y, bool) for y in raw)
        and _YEARS[0] <= raw[0] <= raw[1] <= _YEARS[1]
    )


def _record(raw: Any, where: str, problems: list[Problem]) -> tuple[PastJob, ...]:
    """The record of completed jobs (none without one), problems appended."""
    if not isinstance(raw, (list, tuple)) or len(raw) > MAX_RECORD:
        problems.append(
            Problem(where, brief(raw), f"a list of at most {MAX_RECORD} jobs {{ id, year, ... }}")
        )
        return ()
    jobs = []
    for k, entry in enumerate(raw, start=1):
        job = _job(f"{where}[{k}]", entry, problems)
        if job is not None:
            jobs.append(job)
    return tuple(jobs)


def _job(where: str, entry: Any, problems: list[Problem]) -> PastJob | None:
    if not isinstance(entry, Mapping):
        problems.append(Problem(where, brief(entry), "must be a table { id, year, p10, ... }"))
        return None
    start = len(problems)
    unknown_keys(where, entry, _JOB_KEYS, problems)
    job_id, year = entry.get("id"), entry.get("year")
    if not isinstance(job_id, str) or not 0 < len(job_id) <= MAX_JOB_ID:
        problems.append(Problem(f"{where}.id", brief(job_id), f"text, 1 to {MAX_JOB_ID} long"))
    elif (bad := control_character(job_id, True)) is not None:
        problems.append(Problem(f"{where}.id", job_id, bad))
    if isinstance(year, bool) or not isinstance(year, int) or not _YEARS[0] <= year <= _YEARS[1]:
        problems.append(
            Problem(f"{where}.year", brief(year), f"a year, {_YEARS[0]} to {_YEARS[1]}")
        )
    numbers = [entry.get(k) for k in ("p10", "p50", "p80", "p90")]
    if not all(_number(x) and x > 0 for x in numbers) or numbers != sorted(numbers):
        problems.append(
            Problem(f"{where}.p10", brief(numbers), "the estimate's 0 < P10 ≤ P50 ≤ P80 ≤ P90")
        )
    actual, fell = entry.get("actual"), entry.get("where")
    if not _number(actual) or not actual > 0:
        problems.append(Problem(f"{where}.actual", brief(actual), "the cost, above 0"))
    if not _number(fell) or not 0 <= fell <= 1:
        problems.append(Problem(f"{where}.where", brief(fell), "a share of the trials, 0 to 1"))
    if len(problems) > start:
        return None
    return PastJob(job_id, year, *(float(x) for x in numbers), float(actual), float(fell))
