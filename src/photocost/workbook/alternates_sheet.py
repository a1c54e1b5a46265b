"""The Alternates sheet: what the bid's alternates (``[bid] alternates``) were priced from.

The sheet (hidden, protected, text and numbers only) keeps the settings the alternates were
priced at and each alternate's plan as photocost reads it (its scenario written whole, its
calibration inline), one line a row, a column each: ``extract`` and ``verify`` read the plans
from it, and verify prices them again. Their rows on the Pricing sheet are
:mod:`.alternate_rows`'.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import COMPONENTS
from ..core.errors import InputError, Problem, ScenarioFileError
from ..project.alternates import PricedAt
from ..project.bid_terms import BASIS_LABELS, BidTerms
from ..project.estimate import Estimate
from ..project.scenario import Firm, InputValue, Scenario, parse_scenario
from ..project.scenario_toml import scenario_toml
from . import layout as L
from .style import footer, protect, text, title

__all__ = [
    "alternate_files",
    "alternate_plans",
    "alternates_priced_at",
    "alternates_sheet",
    "plan_text",
]

ITEM, AMOUNT = L.PRICING_COLUMNS.item, L.AMOUNT_COL
#: an alternate's figures, under the line items' components
DIRECT, CONTINGENCY, PRICE = (getattr(L.PRICING_COLUMNS, part) for part in COMPONENTS)

TITLE = "The alternates' plans, as photocost priced them"
SUBTITLE = (
    "What the alternates were priced at, then each alternate's file and its plan, one line a "
    "row: verify prices them again from here, extract names their files."
)


def _at_values(at: PricedAt) -> dict[str, Any]:
    basis = BASIS_LABELS[at.mode]
    values = (at.seed, at.delta, basis, at.percentile, at.sigmas, at.trials)
    return dict(zip(L.ALTERNATES_AT, values, strict=True))


def alternates_sheet(ws: Worksheet, est: Estimate, at: PricedAt) -> None:
    """The Alternates sheet of ``est``'s scenario, priced ``at`` (hidden, text and numbers)."""
    title(ws, TITLE, SUBTITLE)
    for label, value in _at_values(at).items():
        cell = L.alternates_at_cell(label)
        ws[L.SETTING_LABEL_COL(cell.row)] = f"priced at: {label}"
        ws[cell] = value
    for k, alternate in enumerate(est.scenario.alternates, start=1):
        column = L.alternate_column(k)
        text(ws[column(L.ALTERNATE_FILE_ROW)], alternate.file)
        for i, line in enumerate(plan_text(alternate.plan).splitlines()):
            if line:
                text(ws[column(L.ALTERNATE_PLAN_FIRST_ROW + i)], line)
        ws.column_dimensions[str(column)].width = L.ALTERNATE_PLAN_WIDTH
    ws.sheet_state = "hidden"
    footer(ws)
    protect(ws)


def plan_text(plan: Scenario) -> str:
    """A plan as the sheet keeps it: whole, every number in the model's unit (to the last bit:
    a unit's conversion there and back is not exact), without the bid terms it does not use."""

    def exact(entries: Mapping[str, InputValue]) -> dict[str, InputValue]:
        return {s: replace(e, unit=None) for s, e in entries.items()}

    control = replace(plan.control, given=exact(plan.control.given))
    block = replace(plan.block, length_unit=None, width_unit=None)
    kept = Scenario(
        plan.project, exact(plan.inputs), "", BidTerms(), Firm(), block, plan.correlation,
        plan.calibration, sides=exact(plan.sides), control=control,
    )  # fmt: skip
    return scenario_toml(kept)


def _column_text(ws: Worksheet, column: int, first: int) -> str:
    cells = ws._cells  # read, never made
    lines = []
    for row in range(first, ws.max_row + 1):
        cell = cells.get((row, column))
        is_text = cell is not None and isinstance(cell.value, str) and cell.data_type == "s"
        lines.append(cell.value if is_text else "")
    return "\n".join(lines).rstrip("\n") + "\n"


def alternate_plans(wb: Workbook) -> dict[str, Scenario | Problem]:
    """Each alternate's plan the Alternates sheet keeps, by its file's name (a plan the sheet
    keeps wrong: the problem that names it)."""
    if L.ALTERNATES not in wb.sheetnames:
        return {}
    ws = wb[L.ALTERNATES]
    plans: dict[str, Scenario | Problem] = {}
    for k in range(1, ws.max_column + 1):
        name = ws.cell(row=L.ALTERNATE_FILE_ROW, column=k).value
        if not isinstance(name, str) or not name:
            continue
        where = f"{L.ALTERNATES}!{L.alternate_column(k)}"
        try:
            plans[name] = parse_scenario(_column_text(ws, k, L.ALTERNATE_PLAN_FIRST_ROW), where)
        except (InputError, ScenarioFileError) as error:
            plans[name] = Problem(where, name, f"not a plan: {error.message.splitlines()[0]}")
    return plans


def alternate_files(wb: Workbook) -> list[str]:
    """The alternates' files the Alternates sheet names, in order."""
    if L.ALTERNATES not in wb.sheetnames:
        return []
    ws = wb[L.ALTERNATES]
    names = (ws.cell(row=L.ALTERNATE_FILE_ROW, column=k).value for k in range(1, ws.max_column + 1))
    return [n for n in names if isinstance(n, str) and n]


def alternates_priced_at(wb: Workbook) -> PricedAt | None:
    """What the Alternates sheet says they were priced at; None without the sheet, or where a
    setting is not what the generator writes there (the audit finds it)."""
    if L.ALTERNATES not in wb.sheetnames:
        return None
    ws = wb[L.ALTERNATES]
    got = {label: ws[L.alternates_at_cell(label)].value for label in L.ALTERNATES_AT}
    modes = {label: mode for mode, label in BASIS_LABELS.items()}
    numbers = [got[k] for k in ("seed", "delta", "percentile", "sigmas", "trials")]
    if got["contingency basis"] not in modes or not all(
        isinstance(v, (int, float)) and not isinstance(v, bool) for v in numbers
    ):
        return None
    return PricedAt(
        int(got["seed"]), float(got["delta"]), modes[got["contingency basis"]],
        float(got["percentile"]), float(got["sigmas"]), int(got["trials"]),
    )  # fmt: skip
