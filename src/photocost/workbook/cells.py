"""What the sheet writers share beyond style: defined names, formula literals, the task rows,
and text written as a formula and as its value together (:class:`Words`)."""

from __future__ import annotations

from openpyxl.workbook.defined_name import DefinedName
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import COMPONENTS, TASKS, input_spec, output_spec
from ..core.plausibility import PLAUSIBLE
from ..project.estimate import Estimate
from . import layout as L
from .address import Cell, cell
from .cached_values import fixed, live

__all__ = [
    "Words",
    "define",
    "given_inputs_only",
    "implausible",
    "priced_names",
    "quoted",
    "task_rows",
]


def priced_names(est: Estimate) -> tuple[str, str]:
    """The names of the direct cost the bid prices and of its sigma: TPCOST's, or CTPCOST's
    (the Calibration sheet) when the scenario has the firm's factors."""
    if est.priced_budget is None:
        return "TPCOST", L.SIGMA_NAME
    return L.PRICED_NAME, L.PRICED_SIGMA_NAME


def define(wb: Workbook, name: str, sheet: str, cell: str) -> None:
    """A workbook-scope defined name for one cell (absolute reference)."""
    wb.defined_names[name] = DefinedName(name, attr_text=Cell(cell).on(sheet))


def given_inputs_only(expression: str) -> str:
    """``expression`` (a formula without its "=") while every input has a value, #N/A when one
    is left empty: a spreadsheet reads an empty cell as 0, and a total computed with a crew's
    day rate of 0 would be a price, silently wrong (the check beside the input says missing)."""
    return f"IF(COUNTBLANK({L.INPUT_VALUES})>0,NA(),{expression})"


#: the longest string literal a formula may hold in Excel ("Text values in formulas are
#: limited to 255 characters"); LibreOffice and Gnumeric take longer ones
MAX_LITERAL = 255


def quoted(literal: str) -> str:
    """Text as a formula's string literal (its quotes doubled); a text longer than Excel's
    :data:`MAX_LITERAL` as literals of that length at most, joined with ``&``."""
    pieces = [literal[i : i + MAX_LITERAL] for i in range(0, len(literal), MAX_LITERAL)] or [""]
    return "&".join('"' + piece.replace('"', '""') + '"' for piece in pieces)


def implausible(symbol: str | None = None) -> list[tuple[str, str, str]]:
    """Each plausibility rule's bound (of ``symbol``'s, or of every input) as a formula over
    the input's name: (symbol, the test that holds when it is broken, the words as a formula
    text, as :func:`~photocost.core.plausibility.broken_text` writes them)."""
    found = []
    for each, rule in PLAUSIBLE.items():
        if symbol is not None and each != symbol:
            continue
        name = input_spec(each).excel_name
        for bound, test, why in rule.limits():
            words = quoted(f"{each} = ") + f"&{name}&" + quoted(f" {rule.shown} is {why}")
            found.append((each, f"{name}{test}{bound:.0f}", words))
    return found


def task_rows(
    ws: Worksheet,
    est: Estimate,
    first_row: int,
    first_col: int,
    number_format: str,
    priced: bool = False,
) -> int:
    """One row per task: its name in column A, a live cell per component from ``first_col``
    on, and their sum in the next column. Returns the column of the sums. ``priced``: each
    cost times the firm's factor on its task (the Calibration sheet's), as the bid prices it."""
    total_col = first_col + len(COMPONENTS)
    costs = est.priced_task_costs() if priced else est.task_costs()
    calibration = est.scenario.calibration if priced else None
    on = calibration.factor_on() if calibration else {}
    times = {task: f"*{f.symbol}" for task, f in on.items()}
    for i, (task, parts) in enumerate(TASKS.items()):
        row = first_row + i
        ws.cell(row=row, column=1, value=task)  # its name in column A, on both sheets
        for j, component in enumerate(COMPONENTS):
            coord = cell(first_col + j, row)
            if component in parts:
                name = output_spec(parts[component]).excel_name
                live(ws, coord, f"={name}{times.get(task, '')}", costs[task][component])
            else:
                ws[coord] = 0
            ws[coord].number_format = number_format
        parts = cell(first_col, row).to(cell(total_col - 1, row))
        coord = cell(total_col, row)
        live(ws, coord, f"=SUM({parts})", sum(costs[task].values())).number_format = number_format
    return total_col


class Words:
    """Text built as a formula and as its value together, piece by piece."""

    def __init__(self, *literals: str) -> None:
        self.formula: list[str] = []
        self.value: list[str] = []
        for literal in literals:
            self.say(literal)

    def say(self, literal: str) -> Words:
        self.formula.append(quoted(literal))
        self.value.append(literal)
        return self

    def number(self, expression: str, value: float, decimals: int = 0) -> Words:
        self.formula.append(f"FIXED({expression},{decimals})")
        self.value.append(fixed(value, decimals))
        return self

    def count(self, expression: str, value: float, one: str, many: str) -> Words:
        """A whole number and its noun, singular when it shows as 1 ("1 day", "2 days")."""
        self.number(expression, value)
        self.formula.append(f"IF(ROUND({expression},0)=1,{quoted(one)},{quoted(many)})")
        self.value.append(one if fixed(value, 0) == "1" else many)
        return self

    def text(self, expression: str, value: str) -> Words:
        self.formula.append(expression)
        self.value.append(value)
        return self

    def then(self, words: Words) -> Words:
        """``words`` after these."""
        self.formula += words.formula
        self.value += words.value
        return self

    def when(self, condition: str, holds: bool, words: Words) -> Words:
        self.formula.append(f'IF({condition},{words.expression},"")')
        self.value.append(words.shown if holds else "")
        return self

    @property
    def expression(self) -> str:
        return "&".join(self.formula) or '""'

    @property
    def shown(self) -> str:
        return "".join(self.value)
