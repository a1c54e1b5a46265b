"""The Calibration sheet: the firm's cost factors, and what they do to the direct cost priced.

Written only for a scenario with a ``[calibration]`` (:mod:`photocost.core.calibration`). At
the top, where the factors came from and one row per factor: the task it is on, its symbol,
its median and log-sd (editable, named, validated like the scenario's), the lognormal's sd,
the jobs and years it rests on, its HDR variable and its share of the variance (and on a
second page the record of completed jobs they rest on: :mod:`.calibration_record`). Then TPCOST,
CTPCOST = TPCOST + Σ (factor − 1) · its task's cost and CTPCOST's sigma by the paper's
routine over the inputs and the factors: one row per input reading the task costs of the
Uncertainty sheet's re-evaluation of its row, one row per factor. To the right, each trial's
factor uniforms (HDR, the factor's own variable) and draws, CTPCOST over the Trials sheet's
task costs, and CTPCOST kept, which the Risk sheet and the contingency read (``TRIAL_COST``).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
from openpyxl.utils import get_column_letter
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.pagebreak import Break
from openpyxl.worksheet.worksheet import Worksheet

from ..core.calibration import Calibration, CostFactor
from ..core.catalogue import OUTPUTS, TASKS, output_spec
from ..core.hdr import TrialBlock
from ..core.uncertainty import step_for
from ..project.calibration_table import MAX_LOG_SD, MEDIAN_RANGE
from ..project.estimate import Estimate
from . import layout as L
from .address import Column
from .array_reads import volatile
from .cached_values import live, live_array
from .calibration_record import record_section
from .cells import define
from .priced import priced_entries, priced_inputs
from .sheet_formulas import hdr_formula
from .style import (
    HEADER_FONT,
    SCIENTIFIC,
    SHARE,
    currency_of,
    editable,
    header,
    magnitude_format,
    money_format,
    printed,
    protect,
    title,
    validate,
    widths,
    wrapped,
)

__all__ = ["calibration_sheet"]

_C, _R = L.CAL_COLUMNS, L.CAL_ROUTINE_COLUMNS


#: an output's reference, by its defined name
Ref = Callable[[str], str]


def _task_sum(task: str, ref: Ref) -> str:
    """A task's cost as the sum of its parts, each part's output at ``ref(excel_name)``."""
    return "+".join(ref(output_spec(s).excel_name) for s in TASKS[task].values())


def _smooth(name: str) -> str:
    """An output on the Uncertainty sheet's copy of the model at the inputs on the block's
    continuous counts (the paper's square: the output itself)."""
    return L.REEVAL_COLUMNS[name](L.SMOOTH_ROW).on(L.UNCERTAINTY)


def _smooth_start(est: Estimate, calibration: Calibration) -> float:
    """CTPCOST on the block's continuous counts, the reference's value of :data:`_START`."""
    return float(calibration.total(est.smooth_outputs(), calibration.values()))  # type: ignore[arg-type]


#: the cell the routine's partials are differences from
_START = L.CAL_TOTAL_COL.absolute(L.CAL_TOTAL_ROWS["smooth"])


def _priced(calibration: Calibration, ref: Ref, factor: Callable[[CostFactor], str]) -> str:
    """CTPCOST as a formula: TPCOST (at ``ref``) plus each factor's task's parts times the
    factor (``factor``) less one."""
    terms = [ref("TPCOST")]
    for f in calibration.factors:
        for task in f.tasks:
            terms.append(f"({factor(f)}-1)*({_task_sum(task, ref)})")
    return "+".join(terms)


def calibration_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """The sheet (see the module's description)."""
    calibration = est.scenario.calibration
    assert calibration is not None and est.priced_budget is not None
    title(
        ws,
        "Calibration: the firm's record on the model's tasks",
        "Each factor multiplies its task's cost in the direct cost the bid prices (CTPCOST), "
        "in the error routine (an input with its sigma) and in every trial (drawn, lognormal, "
        "from the HDR generator at its own variable): so the Risk sheet's P80 and the "
        "contingency carry the firm's completed jobs. Edit a median or a log-sd to try another.",
    )
    wrapped(ws, L.SUBTITLE_CELL, _C.share, 45)
    ws[L.beside(L.CAL_SOURCE_CELL)] = "the factors' source"
    ws[L.CAL_SOURCE_CELL] = calibration.source or "factors typed in the scenario"
    header(ws, L.CAL_HEADER_ROW, list(_C), numbers_from=2)
    for k, factor in enumerate(calibration.factors):
        _factor_row(wb, ws, k, factor, est)
    _totals(wb, ws, est, calibration)
    _routine(ws, est, calibration)
    if est.monte_carlo is not None:
        _trials(wb, ws, est, calibration)
    widths(ws, _C, L.CAL_RECORD_COLUMNS)
    ws.row_dimensions[L.CAL_HEADER_ROW].height = 30
    last = L.cal_routine_row(len(priced_inputs(est)) + len(calibration.factors) - 1)
    if calibration.record:  # on a page of its own
        ws.row_breaks.append(Break(id=L.CAL_RECORD_ROW - 1))
        last = record_section(ws, calibration.record)
    printed(ws, _C.share(last), landscape=True)  # portrait printed it at 5.7 pt
    protect(ws)


def _factor_row(wb: Workbook, ws: Worksheet, k: int, factor: CostFactor, est: Estimate) -> None:
    row = L.cal_factor_row(k)
    ws[_C.factor_on(row)] = factor.covers
    ws[_C.symbol(row)] = factor.symbol
    median, log_sd = _C.median(row), _C.log_sd(row)
    for cell, value, name, (low, high), what in (
        (median, factor.median, factor.symbol, MEDIAN_RANGE, "a factor's median"),
        (log_sd, factor.log_sd, L.log_sd_name(factor.symbol), (0, MAX_LOG_SD), "a log-sd"),
    ):
        ws[cell] = value
        ws[cell].number_format = "0.000"
        editable(ws[cell])
        validate(ws, cell, low, high, what)
        define(wb, name, L.CALIBRATION, cell)
    live(
        ws,
        _C.sd(row),
        f"={median}*EXP({log_sd}^2/2)*SQRT(EXP({log_sd}^2)-1)",
        factor.sd,
    ).number_format = "0.000"
    ws[_C.jobs(row)] = factor.jobs
    if factor.years is not None:
        ws[_C.first_year(row)], ws[_C.last_year(row)] = factor.years
    ws[_C.variable(row)] = factor.variable
    routine = L.cal_routine_row(len(priced_inputs(est)) + k)
    live(
        ws,
        _C.share(row),
        f"={_R.share}{routine}",
        est.priced_budget.shares[factor.symbol],  # type: ignore[union-attr]
    ).number_format = SHARE


def _totals(wb: Workbook, ws: Worksheet, est: Estimate, calibration: Calibration) -> None:
    """TPCOST, CTPCOST and CTPCOST's sigma, the last two named."""
    rows, money = L.CAL_TOTAL_ROWS, money_format(currency_of(ws))
    first, last = (
        L.cal_routine_row(0),
        L.cal_routine_row(len(priced_inputs(est)) + len(calibration.factors) - 1),
    )
    terms = _R.squared.span(first, last)
    cells = (
        ("TPCOST: the paper's direct cost", "=TPCOST", est.tpcost, None),
        (
            "CTPCOST: the direct cost with the firm's factors",
            "=" + _priced(calibration, lambda name: name, lambda f: f.symbol),
            est.total,
            L.PRICED_NAME,
        ),
        (
            "sigma of CTPCOST: the paper's routine over the inputs and the factors",
            f"=SQRT(SUM({terms}))",
            est.sigma,
            L.PRICED_SIGMA_NAME,
        ),
        (
            "CTPCOST on a block's continuous counts, where the partials start",
            "=" + _priced(calibration, _smooth, lambda f: f.symbol),
            _smooth_start(est, calibration),
            None,
        ),
    )
    for (label, formula, value, name), row in zip(cells, rows.values(), strict=True):
        ws[_C.factor_on(row)] = label
        live(ws, L.CAL_TOTAL_COL(row), formula, value).number_format = money
        ws[L.CAL_TOTAL_COL(row)].font = HEADER_FONT
        if name:
            define(wb, name, L.CALIBRATION, L.CAL_TOTAL_COL(row))


def _routine(ws: Worksheet, est: Estimate, calibration: Calibration) -> None:
    """The error routine on CTPCOST: the inputs (their step and copy of the model on the
    Uncertainty sheet), then the factors."""
    budget = est.priced_budget
    assert budget is not None
    header(ws, L.CAL_ROUTINE_HEADER_ROW, list(_R), numbers_from=1)
    stepped = est.stepped_outputs()
    first = L.cal_routine_row(0)
    last = L.cal_routine_row(len(priced_inputs(est)) + len(calibration.factors) - 1)
    terms = _R.squared.absolute_span(first, last)
    medians, u = calibration.values(), L.UNC_TABLE
    smooth, start = est.smooth_outputs(), _smooth_start(est, calibration)
    for i, (spec, entry) in enumerate(priced_entries(est)):
        row, unc = L.cal_routine_row(i), L.unc_row(i)
        c = budget.contributions[i]

        def there(name: str, unc: int = unc) -> str:
            return L.REEVAL_COLUMNS[name](unc).on(L.UNCERTAINTY)

        value = entry.value
        cells = {
            "value": ("=" + u.value(unc).on(L.UNCERTAINTY), value),
            "sigma": ("=" + u.sigma(unc).on(L.UNCERTAINTY), c.sigma),
            "step": ("=" + u.step(unc).on(L.UNCERTAINTY), step_for(value, budget.delta)),
            "CTPCOST stepped": (
                "=" + _priced(calibration, there, lambda f: f.symbol),
                float(calibration.total(stepped[spec.symbol], medians)),  # type: ignore[arg-type]
            ),
        }
        ws[_R.input(row)] = spec.symbol
        _routine_cells(ws, row, cells, c.partial, c.term, c.share, terms)
    for k, factor in enumerate(calibration.factors):
        row = L.cal_routine_row(len(priced_inputs(est)) + k)
        c = budget.contributions[len(priced_inputs(est)) + k]
        step = step_for(factor.median, budget.delta)
        smooth_task = "+".join(_task_sum(t, _smooth) for t in factor.tasks)
        cells = {
            "value": (f"={factor.symbol}", factor.median),
            "sigma": (f"={_C.sd(L.cal_factor_row(k))}", factor.sd),
            "step": (f"={L.DELTA_NAME}*{factor.symbol}", step),
            "CTPCOST stepped": (
                f"={_START}+{_R.step(row)}*({smooth_task})",
                start + step * sum(smooth[s] for t in factor.tasks for s in TASKS[t].values()),
            ),
        }
        ws[_R.input(row)] = factor.symbol
        _routine_cells(ws, row, cells, c.partial, c.term, c.share, terms)


def _routine_cells(
    ws: Worksheet,
    row: int,
    cells: dict[str, tuple[str, float]],
    partial: float,
    term: float,
    share: float,
    terms: str,
) -> None:
    money = money_format(currency_of(ws))
    for label, (formula, value) in cells.items():
        shown = {"CTPCOST stepped": money, "step": SCIENTIFIC}.get(label, magnitude_format(value))
        live(ws, _R[label](row), formula, value).number_format = shown
    stepped, step, sigma = (_R[k](row) for k in ("CTPCOST stepped", "step", "sigma"))
    partial_cell = _R.partial(row)
    live(ws, partial_cell, f"=({stepped}-{_START})/{step}", partial)
    ws[partial_cell].number_format = SCIENTIFIC
    live(ws, _R.squared(row), f"=({partial_cell}*{sigma})^2", term)
    ws[_R.squared(row)].number_format = SCIENTIFIC
    live(
        ws,
        _R.share(row),
        f"=IF(SUM({terms})=0,0,100*{_R.squared(row)}/SUM({terms}))",
        share,
    ).number_format = SHARE


def _trials(wb: Workbook, ws: Worksheet, est: Estimate, calibration: Calibration) -> None:
    """Each trial's factor uniforms and draws, CTPCOST and CTPCOST kept (TRIAL_COST)."""
    table = est.trials()
    n = int(table.excluded.size)
    seed = est.monte_carlo.seed  # type: ignore[union-attr]
    block = TrialBlock(np.arange(1, n + 1))
    trial = L.trial_range(L.TRIAL_NUMBER_COL, n)
    on_trials = f"{L.TRIALS}!{trial}"
    column = L.CAL_TRIAL_FIRST_COL
    draws: dict[str, str] = {}
    labels: list[str] = []

    def array(formula: str, values: np.ndarray) -> str:
        nonlocal column
        letter = Column(column)
        first, last = L.TRIAL_FIRST_ROW, L.TRIAL_FIRST_ROW + n - 1
        live_array(ws, letter.span(first, last), formula, values.tolist())
        column += 1
        return L.trial_range(letter, n)

    for k, factor in enumerate(calibration.factors):
        u = block.uniforms(factor.variable, seed, np.empty(n))
        uniform = array("=" + hdr_formula(on_trials, factor.variable, L.SEED_USED_NAME), u)
        row = L.cal_factor_row(k)
        median, log_sd = _C.median.absolute(row), _C.log_sd.absolute(row)
        draws[factor.symbol] = array(
            f"={median}*EXP({log_sd}*NORMSINV({uniform}))", table.firm[factor.symbol]
        )
        labels += [f"u {factor.symbol}", factor.symbol]
    outputs = {spec.excel_name: L.trial_output_col(i) for i, spec in enumerate(OUTPUTS)}

    def on_sheet(name: str) -> str:
        return f"{L.TRIALS}!{L.trial_range(outputs[name], n)}"

    priced = np.asarray(table.outputs[L.PRICED_NAME], dtype=float)
    total = array("=" + _priced(calibration, on_sheet, lambda f: draws[f.symbol]), priced)
    kept = priced.astype(object)
    kept[table.excluded] = ""
    excluded = f"{L.TRIALS}!{L.trial_range(L.EXCLUDED_COL, n)}"
    kept_range = array(f'=IF({excluded}=1,"",{total})', kept)
    labels += [L.PRICED_NAME, f"{L.PRICED_NAME} kept"]
    header(ws, L.TRIAL_HEADER_ROW, labels, first_col=L.CAL_TRIAL_FIRST_COL)
    for k, label in enumerate(labels):  # a factor's name whole in its bold header
        letter = get_column_letter(L.CAL_TRIAL_FIRST_COL + k)
        longest = max(len(word) for word in label.split())
        ws.column_dimensions[letter].width = max(13, round(1.25 * longest + 1))
    ws.cell(
        row=L.TRIAL_HEADER_ROW - 1,
        column=L.CAL_TRIAL_FIRST_COL,
        value="each trial (the Trials sheet's rows): the factors drawn, and CTPCOST →",
    ).font = HEADER_FONT
    wb.defined_names[L.TRIAL_COST_NAME] = DefinedName(
        L.TRIAL_COST_NAME, attr_text=volatile(f"{L.CALIBRATION}!{kept_range}")
    )
