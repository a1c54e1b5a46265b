"""The file's inputs with each value its rule refuses replaced by the generator's own, so that
a refused value never switches the numbers off (issue 39, item 1).

A refused value is a finding at its cell (:func:`.editable_audit.spread_findings` and the
inputs' audit). The numbers are then still compared: at the file's inputs where they are
valid, and at the generator's default for each refused one, named in the report. A date
typed "soon" or a line break in a name changes no number, so every saved total is still
compared exactly; a refused input value changes the numbers that depend on it, which are
then reported as one count (the consequence of the named cause), not one by one.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

from ...core.catalogue import GPS_SYMBOLS, INPUT_SYMBOLS
from ...core.control import AIRBORNE, METHODS
from ...core.errors import InputError, Problem
from ...project.control_table import control_defaults
from ...project.input_value import InputValue
from ...project.scenario import Scenario, load_control, template_path
from ..findings import Finding, Report

__all__ = ["Replaced", "collapse_consequences", "replace_refused"]

#: rounds of replacing: a replaced value may reveal one more refusal beneath it (a
#: distribution's bound checked once its value is valid), never more than a few
MAX_ROUNDS = 4
#: the tables whose values are the project's words and the bid's details
WORDS = ("project", "firm", "bid")
#: the values that change no number but their own cells' texts (and a date's valid-until):
#: the project's words, the firm's, the bid's texts and its date
TEXTS = ("project.", "firm.", *(f"bid.{key}" for key in (
    "estimator", "date", "number", "scope", "schedule", "payment_terms", "assumptions",
    "exclusions", "tax_name",
)))  # fmt: skip
#: an input's entry apart from its distribution
_NOT_SPREAD = ("value", "sigma", "unit", "source", "note")


@dataclass(frozen=True)
class Replaced:
    """The scenario the numbers are compared at, and what was replaced to make it."""

    scenario: Scenario
    #: each refused value's path (``bid.date``, ``A.sigma``) and what stands in its place
    replaced: tuple[tuple[str, str], ...]
    #: True when a replaced value feeds the model's numbers (an input, the block, a group)
    numeric: bool

    @property
    def note(self) -> str:
        listed = "; ".join(f"{path} by {by}" for path, by in self.replaced)
        return (
            "numbers compared at the file's valid inputs, each refused value replaced by the "
            f"generator's: {listed}"
        )


def replace_refused(
    tables: dict[str, Any],
    problems: tuple[Problem, ...],
    default: Scenario,
    read: Any,
) -> Replaced | None:
    """The scenario of ``tables`` with each refused value replaced by ``default``'s (``read``:
    tables → scenario, raising :class:`InputError`); None when no replacing makes it valid."""
    tables = copy.deepcopy(tables)
    replaced: dict[str, str] = {}
    for _ in range(MAX_ROUNDS):
        for problem in problems:
            path = problem.input
            if path not in replaced:
                replaced[path] = _replace(tables, path, default)
        try:
            scenario = read(tables)
        except InputError as error:
            problems = error.problems
            if all(p.input in replaced for p in problems):
                return None  # replacing what was refused did not help
            continue
        numeric = any(not p.startswith(TEXTS) for p in replaced)
        return Replaced(scenario, tuple(replaced.items()), numeric)
    return None


def _replace(tables: dict[str, Any], path: str, default: Scenario) -> str:
    """Put the generator's own value at ``path`` in ``tables``; what now stands there."""
    symbol, _, rest = path.partition(".")
    if symbol in INPUT_SYMBOLS:
        given = default.inputs[symbol]
        key = rest or "value"
        entry = tables.setdefault("inputs", {}).get(symbol)
        if key in ("value", "sigma") and isinstance(entry, dict):
            entry.pop("unit", None)  # the default is in the model's unit
            entry["value"], entry["sigma"] = given.value, given.sigma
            return f"its default {given.value:g} ± {given.sigma:g}"
        if isinstance(entry, dict):  # a distribution's number: the paper's normal instead
            kept = {k: v for k, v in entry.items() if k in _NOT_SPREAD}
            tables["inputs"][symbol] = kept
            return "the paper's normal distribution"
        tables["inputs"][symbol] = {"value": given.value, "sigma": given.sigma}
        return f"its default {given.value:g} ± {given.sigma:g}"
    name = rest.partition(".")[0]
    if symbol == "control" and name in GPS_SYMBOLS and isinstance(tables.get("control"), dict):
        method = tables["control"].get("method")  # a method by GPS: its own input replaced
        given = _control_default(name, method if method in METHODS else AIRBORNE)
        tables["control"][name] = {"value": given.value, "sigma": given.sigma}
        return f"its default {given.value:g} ± {given.sigma:g} ({GPS_TEMPLATE})"
    table = symbol.strip("[]")  # not an input's: a table's (``[block]``, ``bid.date``)
    if table in WORDS and rest and isinstance(tables.get(table), dict):
        tables[table].pop(rest.partition(".")[0], None)
        return "the default"
    if table == "correlation" and rest and isinstance(tables.get(table), dict):
        group = next((g for g in tables[table] if rest.startswith(f"{g}.") or rest == g), None)
        if group is not None:
            tables[table].pop(group)
            return "none (the group left out)"
    tables.pop(table, None)
    return f"none (the [{table}] table left out)"


#: where a control method's inputs have the defaults a refused one is replaced by
GPS_TEMPLATE = "templates/gps_control_2024.toml"


def _control_default(symbol: str, method: str) -> InputValue:
    """A control method's input as the generator gives it: the report's (NGPS, ATC) for the
    method, or the shipped template's (the firm's costs and rates have no default of their
    own)."""
    shipped = load_control(template_path(GPS_TEMPLATE.rsplit("/", 1)[1]))
    return {**shipped.given, **control_defaults(method)}[symbol]


#: the findings a refused number makes everywhere its value reaches: the numbers recomputed
#: from the file's formulas and the values it saved, against the generator's at the default
CONSEQUENCES = frozenset({"stale-values", "numbers"})


def collapse_consequences(report: Report, causes: int, numeric: bool) -> None:
    """The refused values first, each at its cell (the inputs' own audit finds a value or a
    sigma later than the first ``causes`` findings); then, after a refused number (an input,
    the block, a group), one finding counting the saved and recomputed values that follow
    from it and differ from the generator's at its replacement, instead of a screen of
    consequences hiding the cause (issue 41, item 4)."""
    later = report.findings[causes:]
    rules = [f for f in later if f.kind.startswith("input-")]
    consequences = [f for f in later if numeric and f.kind in CONSEQUENCES]
    placed = {id(f) for f in (*rules, *consequences)}  # by identity: 14,000 findings, once
    kept = [f for f in later if id(f) not in placed]
    summary = []
    if consequences:
        cells = sorted({f"{f.sheet}!{f.cell}" if f.cell else f.sheet for f in consequences})
        shown = ", ".join(cells[:3]) + (", …" if len(cells) > 3 else "")
        summary.append(
            Finding(
                "refused-consequences",
                "",
                "",
                "saved or recomputed values that follow from the refused values above",
                "the generator's at the replaced values",
                f"{len(consequences):,} differ, in {len(cells):,} cells ({shown})",
            )
        )
    report.findings[:] = [*report.findings[:causes], *rules, *kept, *summary]
