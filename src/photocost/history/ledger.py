"""The ledger of a firm's completed jobs: one CSV row per job, each with the scenario it was
estimated with and what it really cost.

Columns (a header row names them; order free; unknown columns refused):

====================  ======================================================================
``id``                the job's name, unique in the ledger (text, 1 to 40 characters)
``year``              the year the job was done (a whole year, 1900 to 2100)
``scenario``          the scenario file it was estimated with, relative to the ledger's folder
``actual``            its actual direct cost (TPCOST's scope: no overhead, profit or tax), > 0
``currency``          optional: the actual's currency; must be the scenario's ``[bid]`` one
``cost_year``         optional: the year of the actual's money; must be the scenario's
``photography`` ...   optional: the actual per task (``photography``, ``targeting``,
                      ``planning``, ``monumentation``, ``measurement``), each ≥ 0; all five
                      given, they must add up to ``actual`` within 0.5 %
====================  ======================================================================

A bad row is refused with its line number, the column, the value and the rule, every problem
at once (:class:`LedgerError`), as a scenario is.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from ..boundary.untrusted import read_limited
from ..core.catalogue import TASKS
from ..core.errors import PhotocostError
from ..core.validation import control_character
from ..project.scenario import Scenario, load_scenario

__all__ = ["COLUMNS", "TASK_COLUMNS", "Job", "Ledger", "LedgerError", "read_ledger"]

#: the ledger's task columns → the model's tasks (core.catalogue.TASKS)
TASK_COLUMNS = dict(zip(("photography", "targeting", "planning", "monumentation", "measurement"),
                        TASKS, strict=True))  # fmt: skip
REQUIRED = ("id", "year", "scenario", "actual")
COLUMNS = (*REQUIRED, "currency", "cost_year", *TASK_COLUMNS)
#: the most jobs, and bytes, a ledger holds
MAX_JOBS, MAX_BYTES = 10_000, 5_000_000
#: the tasks' actuals must add up to the job's within this share
SUM_TOLERANCE = 0.005


@dataclass(frozen=True)
class LedgerProblem:
    """One thing wrong with one row: its line, the column, the value found and the rule."""

    line: int
    column: str
    value: object
    rule: str

    @property
    def message(self) -> str:
        value = self.value
        if isinstance(value, str) and len(value) > SHOWN:  # a cell of 5,000 digits, cut short
            value = f"{value[:SHOWN]}… ({len(value):,} characters)"
        shown = "(empty)" if value in (None, "") else repr(value)
        return f"line {self.line}, {self.column} = {shown}: {self.rule}"


#: the most characters of a wrong cell a message shows
SHOWN = 40


class LedgerError(PhotocostError, ValueError):
    """A ledger that cannot be read, or rows that break their rules (all of them named)."""

    def __init__(self, path: str, problems: list[LedgerProblem]) -> None:
        self.path = path
        self.problems = problems
        super().__init__(self.message)

    @property
    def message(self) -> str:
        count = len(self.problems)
        head = f"{count} problem{'s' if count != 1 else ''} in the ledger {self.path}:"
        return "\n  - ".join([head, *(p.message for p in self.problems)])


@dataclass(frozen=True)
class Job:
    """One completed job: what it was estimated with, and what it cost."""

    id: str
    year: int
    scenario: Scenario
    scenario_path: Path
    actual: float
    #: the actual per task (the model's task names), where the ledger gives them
    tasks: Mapping[str, float] = field(default_factory=dict)


@dataclass(frozen=True)
class Ledger:
    path: Path
    jobs: tuple[Job, ...]


def read_ledger(path: str | Path) -> Ledger:
    """Read and validate a ledger (see the module's description)."""
    path = Path(path)
    shown = str(path)
    try:
        text = read_limited(path, MAX_BYTES).decode("utf-8-sig")
    except (OSError, ValueError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
        raise LedgerError(shown, [LedgerProblem(0, "file", shown, reason)]) from exc
    rows = csv.DictReader(io.StringIO(text, newline=""))
    header = rows.fieldnames or []
    problems: list[LedgerProblem] = []
    unknown = [c for c in header if c not in COLUMNS]
    missing = [c for c in REQUIRED if c not in header]
    if unknown or missing:
        rule = f"the columns are {', '.join(COLUMNS)} ({', '.join(REQUIRED)} required)"
        for column in unknown:
            problems.append(LedgerProblem(1, "header", column, f"unknown column: {rule}"))
        for column in missing:
            problems.append(LedgerProblem(1, "header", column, f"missing column: {rule}"))
        raise LedgerError(shown, problems)
    jobs: list[Job] = []
    seen: set[str] = set()
    scenarios: dict[Path, Scenario | None] = {}
    for row in rows:
        line = rows.line_num
        if len(jobs) >= MAX_JOBS:
            problems.append(LedgerProblem(line, "row", "", f"at most {MAX_JOBS:,} jobs"))
            break
        if None in row:  # more cells than the header has
            problems.append(LedgerProblem(line, "row", row[None], "more cells than columns"))
            continue
        job = _job(row, line, path.parent, seen, scenarios, problems)
        if job is not None:
            jobs.append(job)
    if not jobs and not problems:
        problems.append(LedgerProblem(2, "row", "", "the ledger holds no job"))
    if problems:
        raise LedgerError(shown, problems)
    return Ledger(path, tuple(jobs))


def _job(
    row: dict[str, str],
    line: int,
    folder: Path,
    seen: set[str],
    scenarios: dict[Path, Scenario | None],
    problems: list[LedgerProblem],
) -> Job | None:
    start = len(problems)

    def bad(column: str, rule: str) -> None:
        problems.append(LedgerProblem(line, column, row.get(column), rule))

    job_id = (row.get("id") or "").strip()
    if not 1 <= len(job_id) <= 40:
        bad("id", "the job's name, 1 to 40 characters")
    elif (why := control_character(job_id, one_line=True)) is not None:
        bad("id", why)
    elif job_id in seen:
        bad("id", "another job has this name: each job's is its own")
    seen.add(job_id)
    year = _whole(row.get("year"))
    if year is None or not 1900 <= year <= 2100:
        bad("year", "a whole year from 1900 to 2100")
    actual = _number(row.get("actual"))
    if actual is None or actual <= 0:
        bad("actual", "the job's actual direct cost, a number > 0 (no thousands separators)")
    tasks = {}
    for column, task in TASK_COLUMNS.items():
        if row.get(column) in (None, ""):
            continue
        cost = _number(row[column])
        if cost is None or cost < 0:
            bad(column, f"the actual cost of {task}, a number ≥ 0")
        else:
            tasks[task] = cost
    if len(tasks) == len(TASK_COLUMNS) and actual is not None and actual > 0:
        total = sum(tasks.values())
        if abs(total - actual) > SUM_TOLERANCE * actual:
            bad("actual", f"the tasks' actuals add up to {total:,.2f}: within 0.5 % of actual")
    scenario = _scenario(row.get("scenario") or "", folder, scenarios)
    if isinstance(scenario, str):
        bad("scenario", scenario)
    else:
        _same_money(row, scenario, bad)
    if len(problems) > start or isinstance(scenario, str):
        return None
    assert year is not None and actual is not None
    return Job(job_id, year, scenario, folder / row["scenario"], actual, tasks)


def _same_money(row: dict[str, str], scenario: Scenario, bad) -> None:  # type: ignore[no-untyped-def]
    """The actual's currency and cost year, where given, are the scenario's."""
    currency = (row.get("currency") or "").strip()
    if currency and currency != scenario.bid.currency:
        bad("currency", f"the scenario's currency is {scenario.bid.currency}: convert first")
    cost_year = row.get("cost_year") or ""
    if cost_year:
        year = _whole(cost_year)
        if year is None:
            bad("cost_year", "a whole year")
        elif scenario.project.cost_year is not None and year != scenario.project.cost_year:
            bad(
                "cost_year",
                f"the scenario's rates are of {scenario.project.cost_year}: the actual must be "
                "in that year's money",
            )


def _scenario(name: str, folder: Path, cache: dict[Path, Scenario | None]) -> Scenario | str:
    """The job's scenario, loaded once per file; why not, as text."""
    if not name.strip():
        return "the scenario file the job was estimated with, relative to the ledger"
    path = folder / name
    if path not in cache:
        try:
            cache[path] = load_scenario(path)
        except PhotocostError as error:
            cache[path] = None
            return f"not a valid scenario: {error.message.splitlines()[0]}"
    found = cache[path]
    return "not a valid scenario (see its first row)" if found is None else found


def _number(text: str | None) -> float | None:
    try:
        value = float((text or "").strip())
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _whole(text: str | None) -> int | None:
    value = _number(text)
    return int(value) if value is not None and value.is_integer() else None
