"""The workbook's sheets: Inputs, Costs, Model, Checks, About (Uncertainty is its own module)."""

from __future__ import annotations

from openpyxl.styles import Font
from openpyxl.utils import get_column_letter, quote_sheetname
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.datavalidation import DataValidation
from openpyxl.worksheet.worksheet import Worksheet

from .._version import __version__
from ..core.catalogue import (
    COMPONENTS,
    INPUTS,
    OUTPUTS,
    TASKS,
    InputSpec,
    input_spec,
    output_spec,
)
from ..core.limits import LIMITS, NO_EFFECT_NOTE
from ..core.plausibility import HINT, PLAUSIBLE, PREFIX, broken_text
from ..core.validation import LIMITS_RULE, MAX_MAGNITUDE, MIN_POSITIVE
from ..project.block import MAX_RATIO, block_warnings
from ..project.estimate import Estimate
from ..project.scenario import Scenario
from . import layout as L
from .cached_values import fixed, live, record
from .formula_table import FORMULAS
from .style import (
    COUNT,
    WRAP,
    YES_NO,
    currency_of,
    editable,
    fit_rows,
    header,
    input_format,
    magnitude_format,
    money_format,
    number_format,
    printed,
    protect,
    shown_unit,
    text,
    title,
    widths,
)

__all__ = [
    "about_sheet",
    "checks_sheet",
    "costs_sheet",
    "define",
    "inputs_sheet",
    "model_sheet",
    "task_rows",
]

CHECK_FLAG_COL = L.CHECK_FLAG_COL


def define(wb: Workbook, name: str, sheet: str, cell: str) -> None:
    """A workbook-scope defined name for one cell (absolute reference)."""
    column = "".join(ch for ch in cell if ch.isalpha())
    row = "".join(ch for ch in cell if ch.isdigit())
    where = sheet if sheet.replace("_", "").isalnum() else quote_sheetname(sheet)
    wb.defined_names[name] = DefinedName(name, attr_text=f"{where}!${column}${row}")


def task_rows(
    ws: Worksheet, est: Estimate, first_row: int, first_col: int, number_format: str
) -> int:
    """One row per task: its name in column A, a live cell per component from ``first_col``
    on, and their sum in the next column. Returns the column of the sums."""
    total_col = first_col + len(COMPONENTS)
    costs = est.task_costs()
    for i, (task, parts) in enumerate(TASKS.items()):
        row = first_row + i
        ws[f"A{row}"] = task
        for j, component in enumerate(COMPONENTS):
            coord = f"{get_column_letter(first_col + j)}{row}"
            if component in parts:
                name = output_spec(parts[component]).excel_name
                live(ws, coord, f"={name}", costs[task][component])
            else:
                ws[coord] = 0
            ws[coord].number_format = number_format
        span = f"{get_column_letter(first_col)}{row}:{get_column_letter(total_col - 1)}{row}"
        coord = f"{get_column_letter(total_col)}{row}"
        live(ws, coord, f"=SUM({span})", sum(costs[task].values())).number_format = number_format
    return total_col


#: the model's physical limits (core.validation) as formula literals
#: (written out, as LibreOffice writes them back: 1000000000000, 0.000000000001)
_MAX, _MIN = f"{MAX_MAGNITUDE:.0f}", f"{MIN_POSITIVE:.12f}"


def _range_condition(spec: InputSpec, cell: str) -> str:
    """A formula condition that holds when ``cell`` is a valid value of ``spec``: in its
    range and within the model's physical limits (at most 1e12, and 0 or at least 1e-12)."""
    parts = [f"ISNUMBER({cell})", f"{cell}{'>' if spec.lower_open else '>='}{spec.lower:g}"]
    if spec.upper is not None:
        parts.append(f"{cell}<={spec.upper:g}")
    parts += [f"ABS({cell})<={_MAX}", f"OR({cell}=0,ABS({cell})>={_MIN})"]
    return f"AND({','.join(parts)})"


def _validation(spec: InputSpec, cell: str) -> DataValidation:
    """Data validation that refuses an out-of-range entry with a message naming the rule."""
    dv = DataValidation(type="custom", formula1=_range_condition(spec, cell))
    dv.error = f"{spec.symbol} ({spec.meaning}, {spec.unit}) {spec.rule}; {LIMITS_RULE}."
    dv.errorTitle = f"{spec.symbol}: outside its valid range"  # Office: at most 32
    dv.prompt = f"{spec.unit}; {spec.rule}"
    dv.promptTitle = spec.symbol
    dv.showErrorMessage = True
    dv.showInputMessage = True
    dv.allow_blank = False
    dv.add(cell)
    return dv


def inputs_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """One row per input; value and sigma are the only editable cells, each with a name."""
    scenario = est.scenario
    title(
        ws,
        f'="Inputs: "&{L.bid_meta_ref("project")}',  # the project's name, live
        "Edit the yellow cells only: each input's value and its 1-sigma. Every other sheet "
        "follows. Units as given; fractions as decimals.",
    )
    record(ws, "A1", f"Inputs: {scenario.project.name}")
    header(ws, L.INPUT_FIRST_ROW - 1, L.INPUT_COLUMNS)
    sigma_dv = DataValidation(type="decimal", operator="between", formula1="0", formula2=_MAX)
    sigma_dv.error = (
        "A sigma is the input's 1-sigma uncertainty in its own unit: it must be ≥ 0 and at "
        f"most {MAX_MAGNITUDE:g}."
    )
    sigma_dv.errorTitle = "sigma outside its valid range"
    sigma_dv.showErrorMessage = True
    ws.add_data_validation(sigma_dv)
    for i, spec in enumerate(INPUTS):
        row = L.input_row(i)
        entry = scenario.inputs[spec.symbol]
        value_ref = f"{L.VALUE_COL}{row}"
        sigma_ref = f"{L.SIGMA_COL}{row}"
        ws[f"A{row}"] = spec.symbol
        ws[f"B{row}"] = spec.excel_name
        ws[f"C{row}"] = spec.meaning
        ws[f"D{row}"] = shown_unit(spec.unit, currency_of(ws))
        ws[value_ref] = entry.value
        ws[sigma_ref] = entry.sigma
        ws[value_ref].number_format = input_format(spec.unit, entry.value, currency_of(ws))
        ws[sigma_ref].number_format = input_format(spec.unit, entry.sigma, currency_of(ws))
        text(ws[f"{L.SOURCE_COL}{row}"], entry.source or spec.paper_label)
        ws[f"H{row}"] = spec.rule
        outside = f"outside its valid range: {spec.rule}, {LIMITS_RULE}; sigma ≥ 0"
        live(
            ws,
            f"{L.CHECK_COL}{row}",
            f"=IF(AND({_range_condition(spec, value_ref)},ISNUMBER({sigma_ref}),"
            f'{sigma_ref}>=0,{sigma_ref}<={_MAX}),"OK","{outside}")',
            "OK" if spec.admits(entry.value) and entry.sigma >= 0 else outside,
        )
        text(ws[f"{L.NOTE_COL}{row}"], entry.note)
        for ref in (value_ref, sigma_ref, f"{L.SOURCE_COL}{row}", f"{L.NOTE_COL}{row}"):
            editable(ws[ref])
        ws.add_data_validation(_validation(spec, value_ref))
        sigma_dv.add(sigma_ref)
        define(wb, spec.excel_name, L.INPUTS_SHEET, value_ref)
        define(wb, L.sigma_name(spec.excel_name), L.INPUTS_SHEET, sigma_ref)
    last = L.INPUT_FIRST_ROW + len(INPUTS) - 1
    _block_rows(wb, ws, est)
    widths(ws, A=7, B=10, D=14, E=13, F=14, G=10, H=21)
    fit_rows(ws, {"C": 46, "I": 12, "J": 30}, L.INPUT_FIRST_ROW, last)
    ws.row_dimensions[L.INPUT_FIRST_ROW - 1].height = 30
    ws.freeze_panes = f"A{L.INPUT_FIRST_ROW}"
    printed(
        ws,
        f"A1:J{L.BLOCK_ROWS['width']}",
        landscape=True,
        title_rows=f"{L.INPUT_FIRST_ROW - 1}:{L.INPUT_FIRST_ROW - 1}",
    )
    protect(ws)


def _block_rows(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """The block's length and width below the inputs: empty, the model's square of side √A."""
    block = est.scenario.block
    meanings = {
        "length": "the block's length along the flight lines (optional: empty is a square of "
        "side √A)",
        "width": "the block's width (optional; length × width must be A within 5 %)",
    }
    for key, row in L.BLOCK_ROWS.items():
        value = getattr(block, key)
        ws[f"A{row}"] = key
        ws[f"B{row}"] = L.BLOCK_NAMES[key]
        ws[f"C{row}"] = meanings[key]
        ws[f"D{row}"] = "m"
        ws[f"{L.VALUE_COL}{row}"] = value
        ws[f"{L.VALUE_COL}{row}"].number_format = COUNT
        editable(ws[f"{L.VALUE_COL}{row}"])
        dv = DataValidation(type="decimal", operator="between", formula1=_MIN, formula2=_MAX)
        dv.error = f"The block's {key} is a length in m, > 0 (or empty: the model's square)."
        dv.errorTitle, dv.showErrorMessage = "length outside its valid range", True
        dv.add(f"{L.VALUE_COL}{row}")
        ws.add_data_validation(dv)
        define(wb, L.BLOCK_NAMES[key], L.INPUTS_SHEET, f"{L.VALUE_COL}{row}")
        ws[f"C{row}"].alignment = WRAP
        ws.row_dimensions[row].height = 30


def model_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """One row per equation, each a live formula over the defined names."""
    title(
        ws,
        "Model: Crossfield (1985), equations 1-28",
        "Each value is a live formula over the inputs' names, as the paper writes it.",
    )
    header(ws, L.MODEL_FIRST_ROW - 1, L.MODEL_COLUMNS)
    for i, spec in enumerate(OUTPUTS):
        row = L.output_row(i)
        ws[f"A{row}"] = f"[{spec.equation}]" if spec.equation else None
        ws[f"B{row}"] = spec.symbol
        ws[f"C{row}"] = spec.excel_name
        ws[f"D{row}"] = spec.meaning
        ws[f"E{row}"] = shown_unit(spec.unit, currency_of(ws))
        cell = live(
            ws, f"{L.MODEL_VALUE_COL}{row}", "=" + FORMULAS[spec.symbol], est.outputs[spec.symbol]
        )
        cell.number_format = number_format(spec.unit, est.outputs[spec.symbol], currency_of(ws))
        define(wb, spec.excel_name, L.MODEL, f"{L.MODEL_VALUE_COL}{row}")
    widths(ws, A=9, B=9, C=10, D=48, E=13, F=18)
    ws.freeze_panes = f"A{L.MODEL_FIRST_ROW}"
    header_row = f"{L.MODEL_FIRST_ROW - 1}:{L.MODEL_FIRST_ROW - 1}"
    printed(ws, f"A1:F{L.MODEL_FIRST_ROW + len(OUTPUTS) - 1}", title_rows=header_row)
    protect(ws)


def costs_sheet(ws: Worksheet, est: Estimate) -> None:
    """The breakdown by task and component, the total, its sigma and range, and the checks."""
    money = money_format(currency_of(ws))
    title(ws, "Costs", "Cost by task and component, the total and its 1-sigma uncertainty.")
    labels = ["task", *COMPONENTS, "total", "share"]
    header(ws, 4, labels)
    first = 5
    task_rows(ws, est, first, 2, money)
    tpcost, sigma = est.total, est.sigma
    for i, parts in enumerate(est.task_costs().values()):
        share = sum(parts.values()) / tpcost
        live(ws, f"F{first + i}", f"=E{first + i}/TPCOST", share).number_format = "0.0%"
    total = first + len(TASKS)
    ws[f"A{total}"] = "total"
    for j, name in enumerate(COMPONENTS.values()):
        column = get_column_letter(2 + j)
        value = est.outputs[name]
        live(ws, f"{column}{total}", f"={name}", value).number_format = money_format(
            currency_of(ws)
        )
        share = live(ws, f"{column}{total + 1}", f"={name}/TPCOST", value / tpcost)
        share.number_format = "0.0%"
    live(ws, f"E{total}", "=TPCOST", tpcost).number_format = money
    shares = sum(sum(parts.values()) / tpcost for parts in est.task_costs().values())
    live(ws, f"F{total}", f"=SUM(F{first}:F{total - 1})", shares).number_format = "0.0%"
    ws[f"A{total + 1}"] = "share"

    row = total + 3
    rows = [
        ("Total project cost (TPCOST)", "=TPCOST", money, tpcost),
        ("1-sigma uncertainty", f"={L.SIGMA_NAME}", money, sigma),
        (
            "likely range, low (TPCOST − sigma)",
            f"=TPCOST-{L.SIGMA_NAME}",
            money,
            tpcost - sigma,
        ),
        (
            "likely range, high (TPCOST + sigma)",
            f"=TPCOST+{L.SIGMA_NAME}",
            money,
            tpcost + sigma,
        ),
        ("relative uncertainty", f"={L.SIGMA_NAME}/TPCOST", "0.0%", sigma / tpcost),
    ]
    for k, (label, formula, fmt, value) in enumerate(rows):
        ws[f"A{row + k}"] = label
        live(ws, f"B{row + k}", formula, value).number_format = fmt
    ws[f"A{row}"].font = ws[f"B{row}"].font = Font(bold=True, size=12)
    row += len(rows) + 1
    ws[f"A{row}"] = "validity checks"
    count = len(est.warnings)
    live(
        ws,
        f"B{row}",
        f'=IF({L.WARNINGS_NAME}=0,"all limits of the model hold",'
        f'{L.WARNINGS_NAME}&" warning(s): see the Checks sheet")',
        "all limits of the model hold"
        if not count
        else f"{count} warning(s): see the Checks sheet",
    )
    ws[f"A{row + 1}"] = NO_EFFECT_NOTE
    widths(ws, A=40, B=16, C=16, D=16, E=16, F=10)
    printed(ws, f"A1:F{row + 1}")
    protect(ws)


def _check_values(est: Estimate) -> list[tuple[float, bool, str]]:
    """The reference's quantity, flag and warning sentence for each of :data:`CHECK_ROWS`:
    the quantities and flags of the limits of validity from their one table
    (:data:`~photocost.core.limits.LIMITS`), the sentences as the sheet's formulas word them."""
    x, out = est.scenario.values(), est.outputs
    quantity = {limit.code: limit.quantity(x, out) for limit in LIMITS}
    broken = {limit.code: bool(limit.broken(x, out)) for limit in LIMITS}
    outside = sum(
        not (spec.admits(e.value) and e.sigma >= 0)
        for spec, e in ((spec, est.scenario.inputs[spec.symbol]) for spec in INPUTS)
    )
    implausible = [t for symbol in PLAUSIBLE if (t := broken_text(symbol, x[symbol]))]
    corridor = block_warnings(est.scenario.block)
    return [
        (
            quantity["control"],
            broken["control"],
            f"too little existing control: NSI = {fixed(x['NSI'])}, but the model needs "
            f"{fixed(quantity['control'], 1)} (one per 5 primary airbases around the perimeter)",
        ),
        (
            quantity["height"],
            broken["height"],
            f"flying height H = {fixed(out['H'])} m is over about 10,000 m: the aircraft costs "
            "need re-evaluation",
        ),
        (
            quantity["flight_lines"],
            broken["flight_lines"],
            f"only {fixed(quantity['flight_lines'], 2)} primary flight lines: PMRAC is reliable "
            "only with at least 3",
        ),
        (
            quantity["monument_day"],
            broken["monument_day"],
            "monumentation does not fit the 8-hour day (less than one monument a day): "
            "equation [23] has no meaning",
        ),
        (
            outside,
            outside > 0,
            f"{outside} input(s) outside their valid range: the results are not meaningful",
        ),
        (len(implausible), bool(implausible), PREFIX + "; ".join(implausible) + HINT),
        (
            est.scenario.block.ratio,
            est.scenario.block.ratio > MAX_RATIO,
            corridor[0].message if corridor else "",
        ),
    ]


_LEN, _WID = L.BLOCK_NAMES["length"], L.BLOCK_NAMES["width"]


def quoted(literal: str) -> str:
    """Text as a formula's string literal (its quotes doubled)."""
    return '"' + literal.replace('"', '""') + '"'


def _implausible() -> list[tuple[str, str]]:
    """Each plausibility rule's bound as a formula test, and the words it adds when broken
    (after "; ", as :func:`~photocost.core.plausibility.broken_text` writes them)."""
    found = []
    for symbol, rule in PLAUSIBLE.items():
        name = input_spec(symbol).excel_name
        for bound, test, why in rule.limits():
            words = quoted(f"; {symbol} = ") + f"&{name}&" + quoted(f" {rule.shown} is {why}")
            found.append((f"{name}{test}{bound:.0f}", words))
    return found


#: The limits of validity (spec §6), written as formulas: label, quantity, limit in words,
#: warning test (1 = warning), the warning sentence (a formula expression). The reference's
#: side of each is :func:`_check_values`, in the same order.
CHECK_ROWS: tuple[tuple[str, str, str, str, str], ...] = (
    (
        "existing control: points needed (one per 5 primary airbases around the perimeter)",
        "4*SQRT(A)/((1-0.67)*G)/5",
        "NSI ≥ this",
        "IF(NSI<B{row},1,0)",
        '"too little existing control: NSI = "&FIXED(NSI,0)&", but the model needs "'
        '&FIXED(B{row},1)&" (one per 5 primary airbases around the perimeter)"',
    ),
    (
        "flying height H, m",
        "H",
        "≤ about 10,000 m",
        "IF(H>10000,1,0)",
        '"flying height H = "&FIXED(H,0)&" m is over about 10,000 m: the aircraft costs need '
        're-evaluation"',
    ),
    (
        "primary flight lines (3·√A/G + 1)",
        "3*SQRT(A)/G+1",
        "≥ 3",
        "IF(B{row}<3,1,0)",
        '"only "&FIXED(B{row},2)&" primary flight lines: PMRAC is reliable only with at least 3"',
    ),
    (
        "hours of the 8-hour day left after driving there and back (8 − 2·DGT/R)",
        "8-2*DGT/RV",
        "≥ TSM (one monument) when TSM > 0",
        "IF(AND(TSM>0,B{row}<TSM),1,0)",
        '"monumentation does not fit the 8-hour day (less than one monument a day): '
        'equation [23] has no meaning"',
    ),
    (
        "inputs outside their valid range (see the Inputs sheet)",
        f"SUMPRODUCT(({L.INPUTS_SHEET}!{L.CHECK_COL}{L.INPUT_FIRST_ROW}:{L.CHECK_COL}"
        f'{L.INPUT_FIRST_ROW + len(INPUTS) - 1}<>"OK")*1)',
        "0",
        "IF(B{row}>0,1,0)",
        'B{row}&" input(s) outside their valid range: the results are not meaningful"',
    ),
    (
        "inputs that look like a unit mistake (A under 1 km², DAC under 100 m, ...)",
        "+".join(f"({test})*1" for test, _ in _implausible()),
        "0",
        "IF(B{row}>0,1,0)",
        f"{quoted(PREFIX)}&MID("
        + "&".join(f'IF({test},{words},"")' for test, words in _implausible())
        + f",3,2000)&{quoted(HINT).replace('{', '{{').replace('}', '}}')}",  # .format(row=)
    ),
    (
        "block length ÷ width (1: the model's square)",
        f"IF(AND(ISNUMBER({_LEN}),ISNUMBER({_WID})),MAX({_LEN},{_WID})/MIN({_LEN},{_WID}),1)",
        f"≤ {MAX_RATIO:g}",
        f"IF(B{{row}}>{MAX_RATIO:g},1,0)",
        f'"the block ("&FIXED({_LEN},0)&" m × "&FIXED({_WID},0)&" m) is "&FIXED(B{{row}},1)&'
        '" times as long as it is wide: the model lays A out as a square (√A), which does not '
        "fit a corridor; read the strips and photos on the Flight plan sheet (photocost "
        'flightplan --scenario)"',
    ),
)


def checks_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """The model's limits of validity as live formulas: OK, or a warning in words."""
    title(
        ws,
        "Checks: the model's limits of validity (docs/spec/crossfield-1985.md §6)",
        "Outside these limits the model still computes, but the paper does not vouch for "
        "the result.",
    )
    header(ws, L.CHECKS_FIRST_ROW - 1, ("check", "value", "limit", "status", "broken"))
    first = L.CHECKS_FIRST_ROW
    values = _check_values(est)
    for i, (label, quantity, limit, test, sentence) in enumerate(CHECK_ROWS):
        row = first + i
        value, broken, words = values[i]
        ws[f"A{row}"] = label
        live(ws, f"B{row}", f"={quantity}", value).number_format = magnitude_format(value)
        ws[f"C{row}"] = limit
        flag = live(ws, f"{CHECK_FLAG_COL}{row}", "=" + test.format(row=row), int(broken))
        flag.number_format = YES_NO
        live(
            ws,
            f"D{row}",
            f'=IF({CHECK_FLAG_COL}{row}=1,"Warning: "&{sentence.format(row=row)},"OK")',
            f"Warning: {words}" if broken else "OK",
        )
    last = first + len(CHECK_ROWS) - 1
    summary = last + 2
    ws[f"A{summary}"] = "warnings"
    live(
        ws,
        f"{CHECK_FLAG_COL}{summary}",
        f"=SUM({CHECK_FLAG_COL}{first}:{CHECK_FLAG_COL}{last})",
        sum(broken for _, broken, _ in values),
    )
    define(wb, L.WARNINGS_NAME, L.CHECKS, f"{CHECK_FLAG_COL}{summary}")
    ws[f"A{summary + 1}"] = "note"
    ws[f"D{summary + 1}"] = NO_EFFECT_NOTE
    ws[f"A{summary + 2}"] = "note"
    ws[f"D{summary + 2}"] = "The project area should be nearly rectangular (not checked)."
    widths(ws, B=14, E=9)
    fit_rows(ws, {"A": 46, "C": 20, "D": 64}, first, summary + 2)
    ws.row_dimensions[L.CHECKS_FIRST_ROW - 1].height = 18
    printed(ws, f"A1:E{summary + 2}", landscape=True)
    protect(ws)


SPEC_READING = (
    "How the paper was read (docs/spec/crossfield-1985.md §4): equation [10]'s locate term is "
    "taken literally, TLM·S/(1000·SD), so TLM has no effect on cost; TSM = 0 means no "
    "monumentation, so MD and every monumentation cost are zero and N is undefined (blank); "
    "[24] uses Table 1's form MD·(2·DGT + (N − 1)·SD/1000); in [28] (PFAF + 1) multiplies the "
    "whole measurement time, at 8 hours a day; fractions are decimals; DAC is in metres. The "
    "error routine steps each input by delta·value (delta on the Uncertainty sheet), or by "
    "delta itself when the value is zero."
)

ADDIN_NOTE = (
    "The photocost add-in (addin/ folder, xlwings) offers the same error routine, Monte Carlo "
    "and the warnings as worksheet functions; see the README. Without it this workbook is "
    "complete: every result here, the uncertainty included, is plain formulas."
)


def about_sheet(ws: Worksheet, scenario: Scenario) -> None:
    """Scenario metadata, the generator, how the paper was read, how to use it."""
    title(ws, "About this workbook")
    project = scenario.project
    shown = {  # what the Bid sheet's metadata cells hold
        "project": project.name,
        "client": project.client or "",
        "cost year": project.cost_year,
        "notes": project.notes or "",
    }
    meta = [  # the project's metadata is kept (and edited) on the Bid sheet
        (label, f'=IF({L.bid_meta_ref(label)}="","",{L.bid_meta_ref(label)})') for label in shown
    ] + [
        ("scenario file", scenario.origin.rsplit("/", 1)[-1] if scenario.origin else None),
        ("generator", f"photocost {__version__}"),
        (
            "model",
            "J. K. Crossfield, A High Precision Photogrammetry Geodetic Positioning Cost "
            "Model, PE&RS 51(12):1953-1962, 1985",
        ),
    ]
    for k, (label, value) in enumerate(meta):
        row = L.ABOUT_FIRST_ROW + k
        ws[f"A{row}"] = label
        ws[f"B{row}"] = value
        if label in shown:
            record(ws, f"B{row}", shown[label])
        if label == "scenario file":
            text(ws[f"B{row}"], value)  # a file name, never a formula
    row = L.ABOUT_FIRST_ROW + len(meta) + 1
    texts = [
        (
            "how to use",
            "Edit the yellow cells of the Inputs sheet (value and sigma of each input): "
            "Costs, Bid, Model, Uncertainty and Checks recalculate. The project's metadata and "
            "the bid's markups are the yellow cells of the Bid sheet; the relative step delta "
            "of the error routine is the yellow cell on Uncertainty; the Risk sheet's seed "
            "chooses another set of Monte Carlo trials (the Trials sheet).",
        ),
        ("reading", SPEC_READING),
        ("TLM", NO_EFFECT_NOTE),
        ("add-in", ADDIN_NOTE),
        (
            "names",
            "Each input's value and sigma cell has a defined name: the paper's symbol "
            "(sigma_SYMBOL for the sigma), except R, which Excel forbids as a name: it "
            "is RV. The output N is N_MD (N is a worksheet function).",
        ),
    ]
    for k, (label, words) in enumerate(texts):
        ws[f"A{row + k}"] = label
        ws[f"B{row + k}"] = words
    ws.column_dimensions["A"].width = 16
    fit_rows(ws, {"B": 100}, L.ABOUT_FIRST_ROW, row + len(texts) - 1)
    printed(ws, f"A1:B{row + len(texts) - 1}")
    protect(ws)
