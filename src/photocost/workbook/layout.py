"""Where things are in the generated workbook: sheet names, rows and columns, defined names.

The generator writes to these places and the harness (and ``photocost verify``) reads from
them, so both agree by construction on *where*; *what* the cells compute is the formula table.
"""

from __future__ import annotations

from ..core.calibration import PRICED
from ..core.catalogue import (
    COMPONENTS,
    EVERY_INPUT,
    GPS_INPUTS,
    INPUT_SYMBOLS,
    INPUTS,
    OUTPUTS,
    SIDES,
    TASKS,
)
from ..core.limits import LIMITS
from ..project.bid_terms import LIST_SLOTS, MAX_ALTERNATES
from ..project.correlation_table import MAX_GROUPS
from .address import Cell, Column, Columns, qualified

__all__ = [
    "CHECKS",
    "COSTS",
    "DELTA_NAME",
    "INPUTS_SHEET",
    "INPUT_FIRST_ROW",
    "MODEL",
    "MODEL_FIRST_ROW",
    "SIGMA_NAME",
    "UNCERTAINTY",
    "UNC_FIRST_ROW",
    "WARNINGS_NAME",
    "input_row",
    "output_row",
    "sigma_name",
]

INPUTS_SHEET = "Inputs"
COSTS = "Costs"
MODEL = "Model"
UNCERTAINTY = "Uncertainty"
CHECKS = "Checks"
ADDIN = "Add-in"
ABOUT = "About"
BID, PRICING = "Bid", "Pricing"  # what the client reads; what the firm keeps
FLIGHT, CAMERA, SAVINGS = "Flight plan", "Camera", "GPS savings"
RISK, TRIALS = "Risk", "Trials"
CALIBRATION = "Calibration"  # the firm's factors: only in a calibrated scenario's workbook
SCENARIO_TEXT = "Scenario"  # the scenario file's text, for extract: hidden, never printed
ALTERNATES = "Alternates"  # the bid's alternates' plans as priced: only with alternates, hidden
#: every sheet's title and its subtitle (``style.title`` writes them); a print area starts at
#: the title
TITLE_CELL, SUBTITLE_CELL = "A1", "A2"
#: the column of the labels beside a sheet's settings (seed, delta, baseline, ...)
SETTING_LABEL_COL = Column("A")


def beside(cell: str) -> str:
    """The label cell of a setting: column :data:`SETTING_LABEL_COL` of the setting's row."""
    return f"{SETTING_LABEL_COL}{row_of(cell)}"


def sheet_ref(sheet: str, col: str, row: int) -> str:
    """A cell of ``sheet`` as another sheet's formula reads it, absolute: ``Pricing!$C$12``."""
    return Column(col)(row).on(sheet)


def pricing_ref(col: str, row: int) -> str:
    """A cell of the Pricing sheet, which the Bid and Risk sheets read: ``Pricing!$C$12``."""
    return sheet_ref(PRICING, col, row)


def row_of(cell: str) -> int:
    """The row of a cell address (``"B12"`` → 12, ``"$B$12"`` → 12)."""
    return Cell(cell).row


def absolute(cell: str) -> str:
    """A cell address as an absolute reference (``"B12"`` → ``"$B$12"``)."""
    return Cell(cell).absolute


#: the camera-position sheet is a workbook of its own (``photocost camera-workbook``): its
#: formulas over long pasted ranges would slow every recalculation of the cost model

# Inputs: one row per input from INPUT_FIRST_ROW, in catalogue order
INPUT_FIRST_ROW = 5
INPUT_COLUMNS = Columns(
    symbol=Column("A", "symbol", 7),
    name=Column("B", "name in formulas", 10),
    meaning=Column("C", "meaning", 46),  # wrapped at its width, its rows fitted to it
    unit=Column("D", "unit", 14),
    value=Column("E", "value", 13),
    sigma=Column("F", "sigma (1σ)", 14),
    source=Column("G", "source (R/E)", 10),
    range=Column("H", "valid range", 21),
    check=Column("I", "check", 14),
    note=Column("J", "note", 30),  # wrapped, as the meaning
    entered=Column("K", "as entered", 26),
)
VALUE_COL, SIGMA_COL, SOURCE_COL = INPUT_COLUMNS.value, INPUT_COLUMNS.sigma, INPUT_COLUMNS.source
CHECK_COL, NOTE_COL = INPUT_COLUMNS.check, INPUT_COLUMNS.note
#: printed across pages (issue 43: one page wide was 5 pt type), each begins with these
INPUT_TITLE_COLS = "A:C"
#: an input typed in another unit: its value and sigma in that unit, live (the unit last)
ENTERED_COL = INPUT_COLUMNS.entered
#: every input's value cell: a cleared one makes TPCOST #N/A, not a cost computed with 0
_LAST_INPUT_ROW = INPUT_FIRST_ROW + len(INPUTS) - 1
INPUT_VALUES = qualified(INPUTS_SHEET, VALUE_COL.absolute_span(INPUT_FIRST_ROW, _LAST_INPUT_ROW))
#: the block's length and width (optional: empty is the model's square), below the inputs
BLOCK_ROWS = {
    "length": INPUT_FIRST_ROW + len(INPUTS) + 1,
    "width": INPUT_FIRST_ROW + len(INPUTS) + 2,
    "strips": INPUT_FIRST_ROW + len(INPUTS) + 3,
}
BLOCK_NAMES = {**SIDES, "strips": "STRIPS"}  # a side named as its input
#: the block's control (``[control]``, HR-342), below the groups of inputs that move together:
#: its method (named METHOD), then a row per input of a method by GPS, in catalogue order,
#: written when the job's method states it
CORRELATION_HEADING_ROW = BLOCK_ROWS["strips"] + 2  # the groups' heading, their rows below it
CONTROL_METHOD_ROW = CORRELATION_HEADING_ROW + MAX_GROUPS + 2  # a row clear of the groups' room
CONTROL_ROWS = {spec.symbol: CONTROL_METHOD_ROW + 1 + k for k, spec in enumerate(GPS_INPUTS)}
METHOD_NAME = "METHOD"
#: the inputs beyond the paper's 37 (the catalogue's EXTENSIONS) have their rows here: the
#: block's sides, uncertain, are its length and width rows (their sigma beside the value); a
#: control method's, the control rows
_EXTENSION_ROWS = {
    **{symbol: BLOCK_ROWS[key] for key, symbol in SIDES.items()},
    **CONTROL_ROWS,
}


def input_row_of(symbol: str) -> int:
    """The Inputs sheet's row of input ``symbol``: one of the 37 in catalogue order, or an
    extension's (a block side's row, a control method's)."""
    return _EXTENSION_ROWS.get(symbol) or input_row(INPUT_SYMBOLS.index(symbol))


#: the inputs a workbook prices: the paper's 37, then the extensions (the block's sides, a
#: control method's) its job states
WORKBOOK_INPUTS = EVERY_INPUT
#: every table with a row or column per input keeps room for all of them, used or not, so
#: nothing moves with a job that states them; its spans end at the job's own
PRICED_ROOM = len(WORKBOOK_INPUTS)
#: each input's distribution (core.distributions), right of "as entered": its name (from the
#: scenario), its own numbers (editable where the distribution uses them) and its group
SPREAD_COLUMNS = Columns(
    distribution=Column("L", "distribution", 12),
    min=Column("M", "min", 9),
    max=Column("N", "max", 9),
    p10=Column("O", "P10", 9),
    p90=Column("P", "P90", 9),
    moves_with=Column("Q", "moves with", 14),
)
SPREAD_FIRST_COL = SPREAD_COLUMNS.distribution
#: a distribution's numbers (core.distributions.Spread's fields) → their column's label above
SPREAD_LABELS = {"min": "min", "max": "max", "p10": "P10", "p90": "P90"}
#: the distribution's parameters computed from those numbers (beyond the printed columns), for
#: the draws of the Trials sheet, the tornado and the sigma of a stated distribution; 12 wide:
#: "parameter" whole in its bold header, not broken "paramet / er"
PARAMETER_COLUMNS = Columns(
    parameter_1=Column("S", "parameter 1", 12),  # lognormal μ; PERT α; metalog a1
    parameter_2=Column("T", "parameter 2", 12),  # lognormal s; PERT β; metalog a2
    parameter_3=Column("U", "parameter 3", 12),  # triangular (value − min)/(max − min); a3
    lower_bound=Column("V", "lower bound", 12),  # the metalog's
    upper_bound=Column("W", "upper bound", 12),  # the metalog's ("" when bounded below only)
    mean=Column("X", "mean", 12),  # the metalog's mean, by the nodes below
)
#: the metalog's quadrature (core.metalog.metalog_nodes): step, logit, p and weight per
#: row from INPUT_FIRST_ROW, written when an input is quantile-given
NODE_COLUMNS = Columns(
    step=Column("Z", "step t"),
    node=Column("AA", "node s"),
    p=Column("AB", "node p"),
    weight=Column("AC", "weight"),
)
#: the groups of inputs that move together (their heading row above): one row per group; the
#: name in column A, its inputs in C, the rank correlation (editable) in E, the normal scores' in F
CORRELATION_COLUMNS = Columns(
    group=Column("A", "group"),
    inputs=Column("C", "inputs that move together"),
    rank=Column("E", "rank correlation"),
    normal=Column("F", "normal scores' (the draws')"),
)
CORRELATION_RANK_COL = CORRELATION_COLUMNS.rank
CORRELATION_NORMAL_COL = CORRELATION_COLUMNS.normal


def correlation_row(group: int) -> int:
    """The Inputs sheet's row of group number ``group`` (1, 2, ...)."""
    return CORRELATION_HEADING_ROW + group


# Model: one row per equation from MODEL_FIRST_ROW, in catalogue order
MODEL_FIRST_ROW = 5
MODEL_COLUMNS = Columns(
    equation=Column("A", "equation", 9),
    symbol=Column("B", "symbol", 9),
    name=Column("C", "name in formulas", 10),
    meaning=Column("D", "meaning", 48),
    unit=Column("E", "unit", 13),
    value=Column("F", "value", 18),
)
MODEL_VALUE_COL = MODEL_COLUMNS.value

# Uncertainty: one row per input from UNC_FIRST_ROW, its header frozen above it, then two
# charts from UNC_CHART_ROW (below the table: above it they left one row of the table in view
# on a 1366 × 768 screen, issue 38)
UNC_FIRST_ROW = 6
UNC_TABLE = Columns(
    input=Column("A", "input", 15),
    value=Column("B", "value", 13),
    sigma=Column("C", "sigma", 11),
    step=Column("D", "step", 11),
    stepped=Column("E", "TPCOST stepped", 13),
    partial=Column("F", "partial ∂TPCOST/∂x", 15),
    term=Column("G", "partial × sigma", 13),
    squared=Column("H", "(partial × sigma)²", 12),
    share=Column("I", "share %", 9),
    rank=Column("J", "rank", 6),
    label=Column("K", "label", 44),
)
UNC_COLUMNS = UNC_TABLE.labels
SHARE_COL, RANK_COL, LABEL_COL = UNC_TABLE.share, UNC_TABLE.rank, UNC_TABLE.label
#: the contribution table sorted by share, largest first (the share chart's data), and the
#: input's label beside the sorted share
SORTED_SHARES = Columns(
    rank=Column("L", "rank", 6),
    symbol=Column("M", "input", 8),
    share=Column("N", "share %", 9),
    label=Column("O", "label", 44),
)
SORTED_COLS = (SORTED_SHARES.rank, SORTED_SHARES.symbol, SORTED_SHARES.share)
SORTED_LABEL_COL = SORTED_SHARES.label
#: the tornado, one row per input: the band's low and high input, TPCOST there, the swing
#: and its rank; then sorted, largest swing first: rank, label, the two changes of TPCOST
TORNADO_COLUMNS = Columns(
    low_input=Column("Q", "low input", 13),
    high_input=Column("R", "high input", 13),
    tpcost_low=Column("S", "TPCOST low", 13),
    tpcost_high=Column("T", "TPCOST high", 13),
    swing=Column("U", "swing", 12),
    rank=Column("V", "rank", 6),
)
TORNADO_SORTED = Columns(
    rank=Column("X", "rank", 6),
    label=Column("Y", "input", 44),
    low=Column("Z", "TPCOST change at −1σ", 16),
    high=Column("AA", "TPCOST change at +1σ", 16),
)
TORNADO_SORTED_COLS = TORNADO_SORTED.letters
#: the inputs each chart shows, largest first (at most; those with a share or a swing)
CHART_INPUTS = 12
REEVAL_FIRST_COL = 30  # column AD: the re-evaluations' outputs, one row per stepped input
#: the tornado's re-evaluations: the model at each input's low end, then at its high end
TORNADO_LOW_FIRST_COL = REEVAL_FIRST_COL + len(OUTPUTS) + 1
TORNADO_HIGH_FIRST_COL = TORNADO_LOW_FIRST_COL + len(OUTPUTS) + 1
#: the columns the tornado fills (``build_workbook(tornado=False)`` leaves them out): its table
#: and sorted copy (Q to AA), and its two copies of the model per input
TORNADO_COL_SPANS = (
    (17, 27),  # Q to AA
    (TORNADO_LOW_FIRST_COL, TORNADO_HIGH_FIRST_COL + len(OUTPUTS) - 1),
)


def in_tornado(column: int) -> bool:
    """Whether an Uncertainty sheet column (1 = A) is the tornado's."""
    return any(first <= column <= last for first, last in TORNADO_COL_SPANS)


DELTA_NAME = "DELTA_STEP"  # 'DELTA' is a worksheet function
SIGMA_NAME = "SIGMA_TPCOST"
WARNINGS_NAME = "WARNINGS_COUNT"

DELTA_CELL = (UNCERTAINTY, "B2")
DELTA_NOTE_CELL = "C2"  # what delta means, beside it
SMOOTH_NOTE_CELL = "C3"  # beside sigma: how the partials see a block's whole counts
#: the Scenario sheet: the file's first line in column A of this row, one line a row
SCENARIO_TEXT_FIRST_ROW = 4
SCENARIO_TEXT_COL = Column("A", "line", 120)
#: the Alternates sheet: what the alternates were priced at (a label in A, its value in B, one
#: a row from ALTERNATES_AT_FIRST_ROW); each alternate's file (ALTERNATE_FILE_ROW) and plan
#: (one line a row from ALTERNATE_PLAN_FIRST_ROW) in a column of its own from A
ALTERNATES_AT = ("seed", "delta", "contingency basis", "percentile", "sigmas", "trials")
ALTERNATES_AT_FIRST_ROW = 4
ALTERNATES_AT_COL = Column("B")
ALTERNATE_FILE_ROW = ALTERNATES_AT_FIRST_ROW + len(ALTERNATES_AT) + 1
ALTERNATE_PLAN_FIRST_ROW = ALTERNATE_FILE_ROW + 1
ALTERNATE_PLAN_WIDTH = 60


def alternates_at_cell(label: str) -> Cell:
    """The Alternates sheet's cell of one setting the alternates were priced at."""
    return ALTERNATES_AT_COL(ALTERNATES_AT_FIRST_ROW + ALTERNATES_AT.index(label))


def alternate_column(number: int) -> Column:
    """The Alternates sheet's column of alternate ``number`` (1 to MAX_ALTERNATES)."""
    return Column(number)


ABOUT_FIRST_ROW = 3  # project, client, cost year, notes, scenario file, generator, model
#: each item (project, client, ..., how to use, ...) and what it says
ABOUT_COLUMNS = Columns(item=Column("A", "item", 16), says=Column("B", "says", 100))
ABOUT_ORIGIN_CELL = ABOUT_COLUMNS.says(ABOUT_FIRST_ROW + 4)  # where the inputs came from
ABOUT_GENERATOR_CELL = ABOUT_COLUMNS.says(ABOUT_FIRST_ROW + 5)  # the version and layout stamp

# Pricing: the project's metadata (editable, the one place it is kept), then the line items
BID_META_FIRST_ROW = 4
BID_META = (
    "project", "client", "client address", "attention", "estimator", "date", "cost year",
    "currency", "notes",
)  # fmt: skip
BID_VALUE_COL = Column("C")  # the metadata's and the bid details' values, on the Pricing sheet


def bid_meta_cell(label: str) -> Cell:
    """The Pricing sheet's cell that holds one metadata item (``project``, ``currency``, ...)."""
    return BID_VALUE_COL(BID_META_FIRST_ROW + BID_META.index(label))


def bid_meta_ref(label: str) -> str:
    """An absolute reference to it from another sheet."""
    return bid_meta_cell(label).on(PRICING)


SIGMA_CELL = (UNCERTAINTY, "B3")


def sigma_name(excel_name: str) -> str:
    """The defined name of an input's sigma cell."""
    return f"sigma_{excel_name}"


def input_row(index: int) -> int:
    return INPUT_FIRST_ROW + index


def output_row(index: int) -> int:
    return MODEL_FIRST_ROW + index


def unc_row(index: int) -> int:
    return UNC_FIRST_ROW + index


def unc_last_row(inputs: int) -> int:
    """The error routine's last row for a job of ``inputs`` inputs (37, or with extensions)."""
    return UNC_FIRST_ROW + inputs - 1


#: the routine's room (the rows of a job that states every extension)
UNC_LAST_ROW = unc_last_row(PRICED_ROOM)
#: below the stepped copies: the model at the inputs on the block's continuous counts, where
#: each partial starts (core.uncertainty), labelled below it
SMOOTH_ROW = UNC_LAST_ROW + 1
SMOOTH_LABEL = (
    "↑ the model at the inputs with the block's counts smooth: each partial is the stepped "
    "TPCOST less this one (a whole count does not move over a step; on the paper's square it "
    "is the model itself)"
)
#: below it, what rounding up adds to the block's counts at the inputs, under NPS and NST
SHIFT_ROW = SMOOTH_ROW + 2
SHIFT_LABEL = "the whole counts less the continuous ones at the inputs, under NPS and NST →"
UNC_CHART_ROW = UNC_LAST_ROW + 3
UNC_CHART_CM = 12.5  # tall enough for every label at 9 pt (at 10.5 cm LibreOffice left out half)
UNC_CHART_LAST_ROW = UNC_CHART_ROW + 24  # the charts' height in rows


def block_columns(first_col: int) -> dict[str, Column]:
    """A re-evaluation block from ``first_col``: output's defined name → its column."""
    return {spec.excel_name: Column(first_col + i) for i, spec in enumerate(OUTPUTS)}


#: the error routine's re-evaluation block: output's defined name → its column
REEVAL_COLUMNS: dict[str, Column] = block_columns(REEVAL_FIRST_COL)
#: TPCOST there: what each partial of the Uncertainty sheet is a difference from
SMOOTH_TPCOST = REEVAL_COLUMNS["TPCOST"].absolute(SMOOTH_ROW)


#: where the workbook keeps each input's value and sigma, each output, sigma and each share:
#: the generator writes there, and verification and the tests read from there
VALUE_REFS = [(INPUTS_SHEET, f"{VALUE_COL}{input_row(i)}") for i in range(len(INPUTS))]
SIGMA_REFS = [(INPUTS_SHEET, f"{SIGMA_COL}{input_row(i)}") for i in range(len(INPUTS))]
OUTPUT_REFS = {
    spec.symbol: (MODEL, f"{MODEL_VALUE_COL}{output_row(i)}") for i, spec in enumerate(OUTPUTS)
}
SHARE_REFS = {
    spec.symbol: (UNCERTAINTY, f"{SHARE_COL}{unc_row(i)}") for i, spec in enumerate(INPUTS)
}


# Checks: one row per limit of validity from CHECKS_FIRST_ROW, in this order; the flag column
# holds 1 where the limit is broken
CHECKS_FIRST_ROW = 5
#: Costs: each task by component, its total and share; below them the total's figures (label
#: in A, amount in B)
COSTS_COLUMNS = Columns(
    task=Column("A", "task", 40),
    **{part: Column(2 + j, part, 16) for j, part in enumerate(COMPONENTS)},  # B to D
    total=Column("E", "total", 16),
    share=Column("F", "share", 10),
)
COSTS_FIRST_ROW = 5
#: each check: what it measures, its value, its limit in words, OK or the warning, the flag
CHECK_COLUMNS = Columns(
    check=Column("A", "check", 46),
    value=Column("B", "value", 14),
    limit=Column("C", "limit", 24),  # its indent too
    status=Column("D", "status", 60),
    broken=Column("E", "broken", 9),
)
CHECK_FLAG_COL = CHECK_COLUMNS.broken
#: the limits of validity (their one table), then the inputs' ranges, unit mistakes, the block
CHECK_CODES = (*(limit.code for limit in LIMITS), "inputs", "units", "block")
FLAG_REFS = {
    code: (CHECKS, CHECK_FLAG_COL(CHECKS_FIRST_ROW + i)) for i, code in enumerate(CHECK_CODES)
}
CHECK_QUANTITY_COL = CHECK_COLUMNS.value  # what each check measures, beside its limit
QUANTITY_REFS = {
    code: (CHECKS, CHECK_QUANTITY_COL(CHECKS_FIRST_ROW + i)) for i, code in enumerate(CHECK_CODES)
}

# Pricing: line items from FIRST_TASK_ROW, one per task, then the direct cost and the markups;
# settings in SETTING_COL, amounts in AMOUNT_COL; the bid in words, the Risk figures, then the
# bid's details (editable, in BID_VALUE_COL) from DETAILS_FIRST_ROW
BID_TOTAL_NAME = "BID_TOTAL"
FIRST_TASK_ROW = 14
DIRECT_ROW = FIRST_TASK_ROW + len(TASKS)
BASIS_ROW, PERCENTILE_ROW, SIGMAS_ROW = DIRECT_ROW + 3, DIRECT_ROW + 4, DIRECT_ROW + 5
CONTINGENCY_ROW, OVERHEAD_ROW, PROFIT_ROW = SIGMAS_ROW + 1, SIGMAS_ROW + 2, SIGMAS_ROW + 3
TOTAL_ROW = SIGMAS_ROW + 5
WORDS_ROW, LIMITS_ROW, RISK_WORDS_ROW = TOTAL_ROW + 2, TOTAL_ROW + 3, TOTAL_ROW + 4
#: the line items by component (transportation, labour, equipment) and their amount; below
#: them the markups, each its setting in the first component's column and its amount
PRICING_COLUMNS = Columns(
    item=Column("A", "line item", 44),
    gap=Column("B", "", 2),
    # the components C to E, the first of them wider: the markups' settings below
    **{part: Column(3 + j, part, 15 if j == 0 else 13) for j, part in enumerate(COMPONENTS)},
    amount=Column("F", "amount", 15),
)
SETTING_COL, AMOUNT_COL = PRICING_COLUMNS.transportation, PRICING_COLUMNS.amount
BID_TOTAL_REF = (PRICING, AMOUNT_COL(TOTAL_ROW))
#: the bid's detail that chooses the units of the client's text
UNITS_DETAIL = "units of the client's text (metric or US)"
#: the bid's details, each the [firm] or [bid] key it holds (the numbered slots: the lists)
BID_DETAILS = {
    "firm": "firm.name",
    "address": "firm.address",
    "registration": "firm.registration",
    "contact": "firm.contact",
    "bid number": "bid.number",
    "valid for (days)": "bid.valid_days",
    "tax name": "bid.tax_name",
    "tax rate": "bid.tax_rate",
    "scope (your own text)": "bid.scope",
    "schedule (your own text)": "bid.schedule",
    "payment terms": "bid.payment_terms",
    **{f"assumption {i + 1}": f"bid.assumptions.{i}" for i in range(LIST_SLOTS)},
    **{f"exclusion {i + 1}": f"bid.exclusions.{i}" for i in range(LIST_SLOTS)},
    "risk statement (plain, none or your own words)": "bid.risk_statement",
    UNITS_DETAIL: "bid.units",
    "markups shown to the client": "bid.show_markups",  # set in the scenario: not editable
    "unit prices shown to the client": "bid.unit_prices",  # likewise
}
#: the details that say how the Bid sheet is laid out: yes or no, set in the scenario
LAYOUT_DETAILS = ("markups shown to the client", "unit prices shown to the client")
DETAILS_FIRST_ROW = RISK_WORDS_ROW + 3
#: the alternates (with ``[bid] alternates``): a header row, two rows each (its figures, then
#: its plan in words), then a note on when they were priced
ALTERNATES_HEADER_ROW = DETAILS_FIRST_ROW + len(BID_DETAILS) + 1


def alternate_row(number: int) -> int:
    """The Pricing sheet's row of alternate ``number``'s figures (its words below it)."""
    return ALTERNATES_HEADER_ROW + 2 * number - 1


ALTERNATES_NOTE_ROW = alternate_row(MAX_ALTERNATES) + 2


def alternate_name_ref(number: int) -> str:
    """The Pricing sheet's cell of alternate ``number``'s name, as the Bid sheet reads it."""
    return f"{PRICING}!{absolute(PRICING_COLUMNS.item(alternate_row(number)))}"


def alternate_amount_ref(number: int) -> str:
    """The Pricing sheet's cell of alternate ``number``'s amount, as the Bid sheet reads it."""
    return f"{PRICING}!{absolute(AMOUNT_COL(alternate_row(number)))}"


def detail_cell(label: str) -> Cell:
    """The Pricing sheet's cell that holds one of the bid's details (``firm``, ``tax rate``)."""
    return BID_VALUE_COL(DETAILS_FIRST_ROW + list(BID_DETAILS).index(label))


def detail_ref(label: str) -> str:
    """An absolute reference to it from the Bid sheet."""
    return detail_cell(label).on(PRICING)


# Bid (the client's): the firm and the bid's number and dates at the top, the scope, the
# prices (one row per task, then the markups when they are shown), subtotal, tax and total,
# then the risk in words, assumptions, exclusions, schedule, terms and acceptance
BID_PAYABLE_NAME = "BID_PAYABLE"
#: the client's Bid: what each line is, its details (a quantity × unit price, a label), amount
CLIENT_COLUMNS = Columns(
    item=Column("A", "item", 64), detail=Column("B", "detail", 14), amount=Column("C", "amount", 18)
)
#: the same with unit prices shown: "292 photos at $130.34" wider, the words narrower
CLIENT_SCHEDULE_COLUMNS = Columns(
    item=Column("A", "item", 48), detail=Column("B", "detail", 30), amount=Column("C", "amount", 18)
)
CLIENT_AMOUNT_COL = CLIENT_COLUMNS.amount
CLIENT_HEAD_CELLS = {"number": "C2", "date": "C3", "valid until": "C4"}
#: the letterhead: the firm and its details (the rows printed on every page), "BID" beside it
CLIENT_LETTERHEAD = {"firm": "A1", "address": "A2", "registration": "A3", "contact": "A4"}
CLIENT_BID_WORD_CELL = "B1"
#: to whom, for what, and the scope (its header in the row above)
CLIENT_TO_CELL, CLIENT_PROJECT_CELL, CLIENT_SCOPE_CELL = "A6", "A7", "A10"
CLIENT_FIRST_PRICE_ROW = 13
#: the client's rows of the alternates, one each
CLIENT_ALTERNATES = tuple(f"alternate {k}" for k in range(1, MAX_ALTERNATES + 1))


def _client_rows() -> dict[str, int]:
    last = CLIENT_FIRST_PRICE_ROW + len(TASKS) + 3 - 1  # the markups' rows: hidden, or shown
    # the alternates' header, rows and the gap below them: hidden when the bid offers none
    alternates = ("alternates", *CLIENT_ALTERNATES, "alternates gap")
    parts = ("subtotal", "tax", "total", "", *alternates, "risk", "")
    rows = {part: last + 1 + i for i, part in enumerate(parts) if part}
    after = last + len(parts) + 2
    for i, part in enumerate(("assumptions", "exclusions", "schedule", "terms", "", "acceptance")):
        if part:
            rows[part] = after + 2 * i  # a header row, then the text
    rows["end"] = rows["acceptance"] + 4
    return rows


#: where each part of the client's bid sits below its prices (one row per task, then three
#: for the markups, hidden unless they are shown): a header row or the part's own row
CLIENT_ROWS = _client_rows()
BID_PAYABLE_REF = (BID, f"{CLIENT_AMOUNT_COL}{CLIENT_ROWS['total']}")


# Add-in: the add-in's calls in column B from row 5, then its contribution table (an array of
# a header row and one row per input, columns A-C) from ADDIN_CONTRIBUTIONS_FIRST_ROW
ADDIN_CALLS_FIRST_ROW = 5
#: each call: what it computes, the add-in's value, the pure formulas' and their difference;
#: below, the add-in's contribution table (A to C) beside the formulas' (E, F)
ADDIN_COLUMNS = Columns(
    quantity=Column("A", "quantity", 44),
    addin=Column("B", "add-in", 20),
    formulas=Column("C", "pure formulas", 18),
    difference=Column("D", "difference", 14),
    symbol=Column("E", "input", 10),
    share=Column("F", "share %", 10),
)
ADDIN_CONTRIBUTIONS_FIRST_ROW = 13

# Flight plan: its inputs from FLIGHT_INPUT_FIRST_ROW (values in column B), the control plan
# from CONTROL_FIRST_ROW, the antenna calculator at ANTENNA_ROW
FLIGHT_INPUT_FIRST_ROW = 5
#: what each row is, its value (the flight plan's inputs, its results and the antenna's
#: figures; the control plan's conventional count), its unit (the control plan's count with
#: GPS) and what it means (the control plan's rule)
FLIGHT_COLUMNS = Columns(
    what=Column("A", "input", 46),
    value=Column("B", "value", 14),
    unit=Column("C", "unit", 13),
    meaning=Column("D", "meaning", 43),
)
FLIGHT_VALUE_COL = FLIGHT_COLUMNS.value
#: the flight plan's seven inputs (L, W, H, f, D, FO, LO), one a row
FLIGHT_INPUT_ROWS = tuple(range(FLIGHT_INPUT_FIRST_ROW, FLIGHT_INPUT_FIRST_ROW + 7))
#: the flight plan's results, one a row, and the cost model's geometry beside NPPC
FLIGHT_PLAN_ROWS = dict(
    zip(
        (
            "F", "scale", "scale_words", "strips_exact", "strips", "photos_per_strip_exact",
            "photos_per_strip", "photos", "line_length",
        ),
        range(14, 23),
        strict=True,
    )
)  # fmt: skip
CROSSFIELD_ROWS = dict(
    zip(
        (
            "length",
            "width",
            "F",
            "strips",
            "photos_per_strip",
            "NPPC",
            "line_length",
            "control_needed",
            "NSI",
            "NSJ",
        ),
        range(26, 36),
        strict=True,
    )
)
CONTROL_FIRST_ROW = 39
ANTENNA_ROW = 51
#: the antenna calculator's user figures (s_rel, s_ang, an installation's L and its accuracy)
ANTENNA_INPUT_ROWS = (ANTENNA_ROW, ANTENNA_ROW + 1, ANTENNA_ROW + 3, ANTENNA_ROW + 4)

# GPS savings: the baseline's kind (model or entered), the entered baseline in column C from
# SAVINGS_ENTERED_FIRST_ROW, the report's four rates in column B from SAVINGS_RATE_FIRST_ROW
SAVINGS_BASELINE_CELL = "B4"
SAVINGS_ENTERED_FIRST_ROW = 6
SAVINGS_RATE_FIRST_ROW = 12
#: the baseline by part: from the model, entered (editable) and the one used; below it the
#: rates (each in column B); then the scenarios: each part's cost, the total and the saving
SAVINGS_BASELINE_COLUMNS = Columns(
    part=Column("A", "baseline"),
    model=Column("B", "from the model"),
    entered=Column("C", "entered"),
    used=Column("D", "used"),
)
SAVINGS_COLUMNS = Columns(
    scenario=Column("A", "scenario", 41),
    photography=Column("B", "photography", 16),
    ground_control=Column("C", "ground control", 16),
    triangulation=Column("D", "aerial triangulation", 18),
    total=Column("E", "total", 14),
    saving=Column("F", "saving", 10),
)
SAVINGS_ENTERED_COL, SAVINGS_RATE_COL = SAVINGS_BASELINE_COLUMNS.entered, Column("B")
SAVINGS_NOTE_ROW = 9  # where the entered baseline comes from
SAVINGS_SCENARIO_FIRST_ROW = 18  # the report's scenarios, one a row; the chart below them
SAVINGS_CHART_CELL = "A23"
#: with a control method by GPS: the workbook's own plan priced through the model, below the
#: report's scenarios; and, right of the page, the same job with the paper's control (the
#: report's baseline: its percentages are of a conventional job), a copy of the model
SAVINGS_MODEL_ROW = SAVINGS_SCENARIO_FIRST_ROW + 4
SAVINGS_PAPER_COLUMNS = Columns(
    symbol=Column("H", "with the paper's control", 12),
    value=Column("I", "value", 16),
)
SAVINGS_PAPER_FIRST_ROW = 5

# Camera (a workbook of its own): the pasted trajectory and exposures from CAMERA_FIRST_ROW
CAMERA_FIRST_ROW = 9
#: the pasted trajectory (A to D), the exposures (F), the camera positions and what the
#: report's variant differs by, the epoch at or before each exposure and the time since it
CAMERA_COLUMNS = Columns(
    time=Column("A", "time", 14),
    x=Column("B", "x", 14),
    y=Column("C", "y", 14),
    z=Column("D", "z", 12),
    gap=Column("E", "", 2),
    exposure=Column("F", "exposure", 12),
    camera_x=Column("G", "camera x", 14),
    camera_y=Column("H", "camera y", 14),
    camera_z=Column("I", "camera z", 12),
    difference=Column("J", "exact − report, m", 16),
    epoch=Column("K", "epoch", 7),
    dt=Column("L", "dt", 10),
)
CAMERA_METHOD_CELL = "B3"  # exact or report
CAMERA_OFFSET_CELLS = ("B4", "C4", "D4")  # the antenna-to-camera offset dx, dy, dz
CAMERA_NOTE_CELL = "A5"

# Trials: per input, its draw's parameters in rows TRIAL_PARAM_ROWS (over its sampled column);
# one row per trial from TRIAL_FIRST_ROW: the trial number, a uniform per input, the sampled
# inputs, the model's outputs, the exclusion flag and the cost kept
TRIAL_PARAM_ROWS = {
    "input number": 4,
    "value": 5,
    "sigma": 6,
    "P(below range)": 7,
    "P(up to range top)": 8,
    "ρ with its group": 9,
    "rank correlation with TPCOST": 10,  # core.sensitivity, over the rank columns
    "its size (−1: none)": 11,
    "order by size": 12,  # 1 = the largest, for the Risk sheet's table
}
TRIAL_HEADER_ROW = 14
TRIALS_NOTE_CELL = "A3"  # the printout's note: the trials are read on screen
TRIALS_PRINTED_COL = Column("L")  # the note and the subtitle print through it, at 7 pt and more
TRIAL_FIRST_ROW = 15
TRIAL_NUMBER_COL = Column("A")  # the trial's number, 1 to the trials
UNIFORM_FIRST_COL = 2
SAMPLE_FIRST_COL = UNIFORM_FIRST_COL + PRICED_ROOM
TRIAL_OUTPUT_FIRST_COL = SAMPLE_FIRST_COL + PRICED_ROOM
EXCLUDED_COL = Column(TRIAL_OUTPUT_FIRST_COL + len(OUTPUTS))
KEPT_COL = Column(TRIAL_OUTPUT_FIRST_COL + len(OUTPUTS) + 1)
#: RANK of TPCOST over the trials (core.sensitivity), right of the cost kept
TPCOST_RANK_COL = Column(TRIAL_OUTPUT_FIRST_COL + len(OUTPUTS) + 2)
#: each group's common factor's uniform (core.draws), right of the ranks; then each group
#: member's uniform moved with its factor, in catalogue order
FACTOR_FIRST_COL = TRIAL_OUTPUT_FIRST_COL + len(OUTPUTS) + 3
TRIAL_COST_NAME = "TRIAL_COST"  # the kept trials' TPCOST ("" for an excluded trial)
SEED_NAME = "RISK_SEED"


def trial_output_col(index: int) -> Column:
    """The Trials sheet's column of output ``index`` (catalogue order)."""
    return Column(TRIAL_OUTPUT_FIRST_COL + index)


def trial_range(column: str, trials: int) -> str:
    """The absolute reference of one column of the trial table."""
    return Column(column).absolute_span(TRIAL_FIRST_ROW, TRIAL_FIRST_ROW + trials - 1)


# Risk: the settings, then TPCOST's statistics (Monte Carlo in column B, the normal
# approximation in C), then the chart data to the right
RISK_SEED_CELL, RISK_TRIALS_CELL, RISK_EXCLUDED_CELL, RISK_KEPT_CELL = "B4", "B5", "B6", "B7"
RISK_EXCLUDED_NOTE_CELL = "C6"
#: the seed the trials use: the seed cell's when it is in the generator's exact range, else
#: #N/A (a pasted seed bypasses the cell's validation; the trials refuse it themselves)
RISK_SEED_USED_CELL, SEED_USED_NAME = (
    "C4",
    "RISK_SEED_USED",
)  # the rule of the exclusion, beside the count
RISK_LAST_COL = Column("G")  # the settings' notes and the printed page end here
#: the settings, the statistics and the answers: what each row is, Monte Carlo, the normal
RISK_TABLE = Columns(
    what=Column("A", "what", 42),
    trials=Column("B", "Monte Carlo", 15),
    normal=Column("C", "normal approximation", 22),
)
#: the S-curve's data (and its marks' points below it), and the histogram's bins
RISK_CURVE_COLUMNS = Columns(
    p=Column("I", "probability", 12),
    trials=Column("J", "Monte Carlo", 14),
    normal=Column("K", "normal", 14),
)
RISK_BIN_COLUMNS = Columns(
    low=Column("M", "from", 12),
    high=Column("N", "to", 12),
    trials=Column("O", "trials", 8),
    normal=Column("P", "normal", 8),
)
RISK_CURVE_CHART_CELL, RISK_HISTOGRAM_CELL = "A33", "A52"  # the charts' top-left corners
#: what moves the cost in the trials: a heading, then the inputs of the largest rank
#: correlations with TPCOST (label, rank correlation, the linear share), and their chart
RISK_SENSITIVITY_ROW = 72
RISK_SENSITIVITY_INPUTS = 10
RISK_SENSITIVITY_COLUMNS = Columns(
    input=Column("A", "input"),
    correlation=Column("B", "rank correlation"),
    share=Column("C", "linear share %"),
)
RISK_SENSITIVITY_CHART_CELL = Column("A")(RISK_SENSITIVITY_ROW + RISK_SENSITIVITY_INPUTS + 3)
RISK_STATS_FIRST_ROW = 10
RISK_STATS = ("mean", "sd", "P10", "P50", "P80", "P90")
RISK_CHOSEN_P_CELL = "B17"  # a percentile of the user's choice (editable), its values in row 18
RISK_CHOSEN_DEFAULT = 95
RISK_CHOSEN_ROW = 18
RISK_COVERAGE_CELL = "B20"  # the share of the kept trials the normal P80 covers
#: the estimator's answers at the bid's price (:class:`~photocost.project.contingency.
#: RiskAnswers`), one a row under a header; the interval's top ("high") beside its low end
RISK_ANSWER_FIRST_ROW = 24
RISK_ANSWERS = (
    "priced", "exceeds", "price", "break_even", "loses", "margin", "low", "trials_needed",
)  # fmt: skip


def risk_answer_cell(answer: str, column: str = RISK_TABLE.trials) -> Cell:
    """The Risk sheet's cell of one of :data:`RISK_ANSWERS`."""
    return Column(column)(RISK_ANSWER_FIRST_ROW + RISK_ANSWERS.index(answer))


RISK_CURVE_FIRST_ROW = 5  # chart data from here: columns I (p), J (Monte Carlo), K (normal)
RISK_CURVE_PERCENTILES = (1, 2, *range(5, 96, 5), 98, 99)
#: the S-curve's marks (the priced direct cost and the break-even at the bid's price), each two
#: points (probability 0 and 1 in column I, the amount in J) from this row, below the curve
RISK_MARK_FIRST_ROW = RISK_CURVE_FIRST_ROW + len(RISK_CURVE_PERCENTILES) + 1
RISK_MARKS = ("priced", "break_even")
RISK_BINS = 20
RISK_BIN_FIRST_ROW = 5  # histogram bins, in columns M (from), N (to), O (trials), P (normal)
#: the bins' width: a round amount (1, 2, 2.5 or 5 times a power of ten), below the bins
RISK_BIN_WIDTH_CELL = RISK_BIN_COLUMNS.high(RISK_BIN_FIRST_ROW + RISK_BINS + 1)
RISK_BIN_WIDTH_LABEL_CELL = RISK_BIN_COLUMNS.low(RISK_BIN_FIRST_ROW + RISK_BINS + 1)


def risk_stat_cell(stat: str, column: str = RISK_TABLE.trials) -> Cell:
    """The Risk sheet's cell of one statistic: Monte Carlo in B, normal approximation in C."""
    return Column(column)(RISK_STATS_FIRST_ROW + RISK_STATS.index(stat))


RISK_REFS = {
    "excluded trials": (RISK, RISK_EXCLUDED_CELL),
    "trials kept": (RISK, RISK_KEPT_CELL),
    **{f"Monte Carlo {stat}": (RISK, risk_stat_cell(stat)) for stat in RISK_STATS},
    "Monte Carlo at the chosen percentile": (RISK, RISK_TABLE.trials(RISK_CHOSEN_ROW)),
    "share covered by the normal P80": (RISK, RISK_COVERAGE_CELL),
    **{f"at the bid's price: {a}": (RISK, risk_answer_cell(a)) for a in RISK_ANSWERS},
    "at the bid's price: high": (RISK, risk_answer_cell("low", RISK_TABLE.normal)),
}

#: where the sheets of a fixed size stop printing (the others end at their last row)
PRINTED_THROUGH = {
    RISK: f"{RISK_LAST_COL}{RISK_SENSITIVITY_ROW + RISK_SENSITIVITY_INPUTS + 22}",
    SAVINGS: "F41",
    TRIALS: f"{TRIALS_PRINTED_COL}{row_of(TRIALS_NOTE_CELL)}",
}


# Calibration (a calibrated scenario's workbook only): where the factors came from, one row
# per factor (what it is on, its symbol, median and log-sd editable, the lognormal's sd, the
# jobs and years it rests on, its HDR variable, its share of CTPCOST's variance); the direct
# cost with them and its sigma; the error routine on CTPCOST (one row per input, reading the
# Uncertainty sheet's re-evaluations, then per factor); to the right, each trial's factor
# draws and CTPCOST, in the Trials sheet's rows
CAL_SOURCE_CELL = "B3"
CAL_HEADER_ROW = 5
CAL_FACTOR_FIRST_ROW = 6
CAL_MAX_FACTORS = 5  # one per task at most
CAL_COLUMNS = Columns(
    factor_on=Column("A", "factor on", 40),
    symbol=Column("B", "symbol", 16),
    median=Column("C", "median", 13),
    log_sd=Column("D", "log-sd", 11),
    sd=Column("E", "sd", 12),
    jobs=Column("F", "jobs", 11),
    first_year=Column("G", "first year", 12),
    last_year=Column("H", "last year", 10),
    variable=Column("I", "HDR variable", 10),
    share=Column("J", "share %", 9),
)
CAL_TOTAL_ROWS = {"TPCOST": 13, "CTPCOST": 14, "sigma": 15, "smooth": 16}
CAL_TOTAL_COL = CAL_COLUMNS.median  # the totals' values, under the medians
CAL_ROUTINE_HEADER_ROW = 18
CAL_ROUTINE_FIRST_ROW = 19
CAL_ROUTINE_COLUMNS = Columns(
    input=Column("A", "input"),
    value=Column("B", "value"),
    sigma=Column("C", "sigma"),
    step=Column("D", "step"),
    stepped=Column("E", "CTPCOST stepped"),
    partial=Column("F", "partial"),
    squared=Column("G", "(partial × sigma)²"),
    share=Column("H", "share %"),
)
#: the error routines' columns computed from a difference of two re-evaluations of the whole
#: model (the partials, and the terms and shares made of them): engines agree on them to a
#: cancellation's precision, not to the last digits (verify's tolerance for them)
DIFFERENCE_COLUMNS = frozenset(
    {
        (UNCERTAINTY, c)
        for c in (UNC_TABLE.partial, UNC_TABLE.term, UNC_TABLE.squared, UNC_TABLE.share)
    }
    | {(CALIBRATION, CAL_ROUTINE_COLUMNS[k]) for k in ("partial", "(partial × sigma)²", "share %")}
)
#: the trial columns start here: per factor its uniform and its draw, then CTPCOST and the
#: CTPCOST kept (TRIAL_COST names it)
CAL_TRIAL_FIRST_COL = 15  # column O: right of the record's table and its chart columns
PRICED_NAME, PRICED_SIGMA_NAME = PRICED, f"SIGMA_{PRICED}"


def cal_factor_row(index: int) -> int:
    return CAL_FACTOR_FIRST_ROW + index


def cal_routine_row(index: int) -> int:
    """The error routine's row of input ``index`` (then the factors, after the job's inputs)."""
    return CAL_ROUTINE_FIRST_ROW + index


def log_sd_name(symbol: str) -> str:
    """The defined name of a factor's log-sd cell."""
    return f"{symbol}_LOGSD"


#: the record the factors rest on (a profile's backtest), on the Calibration sheet's second
#: page: a heading, the summary (label A, value C) beside the histogram's bins (from, to,
#: jobs in F-H), the two charts, then one row per job
CAL_RECORD_ROW = CAL_ROUTINE_FIRST_ROW + PRICED_ROOM + CAL_MAX_FACTORS + 2
CAL_RECORD_SUMMARY = ("jobs", "under P50", "under P80", "bias")
CAL_BINS = 10  # where the actuals fell, in tenths
CAL_BIN_COLUMNS = Columns(
    start=Column("F", "fell from"), end=Column("G", "to"), count=Column("H", "jobs")
)
CAL_RECORD_CHART_ROW = CAL_RECORD_ROW + CAL_BINS + 2
CAL_RECORD_TABLE_ROW = CAL_RECORD_CHART_ROW + 19  # the table's header
CAL_RECORD_COLUMNS = Columns(
    job=Column("A", "job"),
    year=Column("B", "year"),
    p10=Column("C", "P10"),
    p50=Column("D", "P50"),
    p80=Column("E", "P80"),
    p90=Column("F", "P90"),
    actual=Column("G", "actual"),
    fell_at=Column("H", "fell at"),
    ratio=Column("I", "actual ÷ P50"),
    log_ratio=Column("J", "ln(actual ÷ P50)"),
    # the chart's P10-P90 bars: P50 − P10 and P90 − P50 (not printed)
    bar_below=Column("K", "bar below", 12),
    bar_above=Column("L", "bar above", 12),
)


def cal_summary_cell(what: str) -> str:
    return f"C{CAL_RECORD_ROW + 1 + CAL_RECORD_SUMMARY.index(what)}"
