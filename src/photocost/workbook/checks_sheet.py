"""The Checks sheet: the model's limits of validity as live formulas, OK or a warning in words.

The formulas (:data:`CHECK_ROWS`) are written here by hand; the reference's side of each row
(:func:`_check_values`) reads the limits' one table, :data:`photocost.core.limits.LIMITS`."""

from __future__ import annotations

from openpyxl.styles import Alignment
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.worksheet import Worksheet

from ..core.catalogue import INPUTS, input_spec
from ..core.control import CONVENTIONAL, GPS_CONTROL, METHODS, SIX_GPS_POINTS
from ..core.limits import LIMITS, NO_EFFECT_NOTE, tied_to
from ..core.plausibility import HINT, PLAUSIBLE, PREFIX, broken_text
from ..project.block import AREA_TOLERANCE
from ..project.estimate import Estimate
from . import layout as L
from .address import qualified
from .cached_values import fixed, live
from .cells import define, implausible, quoted
from .style import YES_NO, fit_rows, header, magnitude_format, printed, protect, title, widths

__all__ = ["CHECK_ROWS", "checks_sheet"]


_C = L.CHECK_COLUMNS
CHECK_FLAG_COL = L.CHECK_FLAG_COL


def _check_values(est: Estimate) -> list[tuple[float, bool, str]]:
    """The reference's quantity, flag and warning sentence for each of :data:`CHECK_ROWS`:
    the quantities and flags of the limits of validity from their one table
    (:data:`~photocost.core.limits.LIMITS`), the sentences as the sheet's formulas word them."""
    x, out = est.input_values(), est.outputs
    quantity = {limit.code: limit.quantity(x, out) for limit in LIMITS}
    broken = {limit.code: bool(limit.broken(x, out)) for limit in LIMITS}
    checked = (*INPUTS, *(input_spec(s) for s in METHODS[est.scenario.control.method]))
    entries = est.scenario.entries()
    outside = sum(
        not (spec.admits(e.value) and e.sigma >= 0)
        for spec, e in ((spec, entries[spec.symbol]) for spec in checked)
    )
    tied, count = tied_to(x)
    lines = float(quantity["flight_lines"])
    implausible = [t for symbol in PLAUSIBLE if (t := broken_text(symbol, x[symbol]))]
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
            f"only {fixed(lines, 0 if lines.is_integer() else 2)} primary flight lines: PMRAC "
            "is reliable only with at least 3",
        ),
        (
            quantity["monument_day"],
            broken["monument_day"],
            "monumentation does not fit the 8-hour day (less than one monument a day): "
            "equation [23] has no meaning",
        ),
        (
            quantity["ground_control"],
            broken["ground_control"],
            f"too little ground control: the report's control plan needs "
            f"{fixed(quantity['ground_control'])} points for the flight, but {tied} = "
            f"{fixed(count)}",
        ),
        (
            outside,
            outside > 0,
            f"{outside} input(s) outside their valid range: the results are not meaningful",
        ),
        (len(implausible), bool(implausible), PREFIX + "; ".join(implausible) + HINT),
        _block_value(est),
    ]


_LEN, _WID = L.BLOCK_NAMES["length"], L.BLOCK_NAMES["width"]
#: the Inputs sheet's check beside each input: OK, a likely unit mistake (a warning), or what
#: makes the input invalid (missing, outside its range, a distribution's rule)
_VERDICTS = qualified(
    L.INPUTS_SHEET, L.CHECK_COL.span(L.INPUT_FIRST_ROW, L.INPUT_FIRST_ROW + len(INPUTS) - 1)
)


def _implausible() -> list[tuple[str, str]]:
    """Each plausibility rule's bound as a formula test, and the words it adds when broken
    (after "; ", as :func:`~photocost.core.plausibility.broken_text` writes them)."""
    return [(test, quoted("; ") + "&" + words) for _, test, words in implausible()]


def _outside(verdicts: str) -> str:
    """How many of the Inputs sheet's checks in ``verdicts`` find an input invalid (a likely
    unit mistake is a warning of its own)."""
    # counted, not compared cell by cell: Gnumeric reads LEFT(range) in a plain formula at
    # the formula's own row (implicit intersection), #VALUE! when the range is not beside it
    return f'COUNTIF({verdicts},"<>OK")-COUNTIF({verdicts},{quoted(PREFIX + "*")})'


#: the flight's whole strips and photos per strip, and the ground control the report's rules
#: (HR-342 §4.6) need for them: a block's 4 corners; a strip's horizontal and vertical control
_STRIPS, _PHOTOS = "ROUNDUP(ROUND(NST,9),0)", "ROUNDUP(ROUND(NPS,9),0)"
GROUND_CONTROL = f"IF({_STRIPS}>=2,4,4+2*INT({_PHOTOS}/5)+ROUNDUP({_PHOTOS}/2,0))"

#: The limits of validity (spec §6), written as formulas: label, quantity, limit in words,
#: warning test (1 = warning), the warning sentence (a formula expression); ``{value}`` in the
#: last two is the row's value cell. The reference's
#: side of each is :func:`_check_values`, in the same order.
CHECK_ROWS: tuple[tuple[str, str, str, str, str], ...] = (
    (
        "existing control: points needed (one per 5 primary airbases around the perimeter)",
        "2*(LF+WF)/((1-0.67)*G)/5",
        "NSI ≥ this",
        "IF(NSI<{value},1,0)",
        '"too little existing control: NSI = "&FIXED(NSI,0)&", but the model needs "'
        '&FIXED({value},1)&" (one per 5 primary airbases around the perimeter)"',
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
        "primary flight lines (strips NST)",
        "NST",
        "≥ 3",
        "IF({value}<3,1,0)",
        '"only "&FIXED({value},IF({value}=INT({value}),0,2))&" primary flight lines: PMRAC is '
        'reliable only with at least 3"',
    ),
    (
        "hours of the 8-hour day left after driving there and back (8 − 2·DGT/R)",
        "8-2*DGT/RV",
        "≥ TSM (one monument) when TSM > 0",
        "IF(AND(TSM>0,{value}<TSM),1,0)",
        '"monumentation does not fit the 8-hour day (less than one monument a day): '
        'equation [23] has no meaning"',
    ),
    (
        "ground control the report's control plan needs for the flight (HR-342 §4.6)",
        GROUND_CONTROL,
        "NSI ≥ this",
        "IF(NSI<{value},1,0)",
        '"too little ground control: the report\'s control plan needs "&FIXED({value},0)&'
        '" points for the flight, but NSI = "&FIXED(NSI,0)',
    ),
    (
        "inputs outside their valid range (see the Inputs sheet)",
        _outside(_VERDICTS),
        "0",
        "IF({value}>0,1,0)",
        '{value}&" input(s) outside their valid range: the results are not meaningful"',
    ),
    (
        "inputs that look like a unit mistake (A under 1 km², DAC under 100 m, ...)",
        "+".join(f"({test})*1" for test, _ in _implausible()),
        "0",
        "IF({value}>0,1,0)",
        f"{quoted(PREFIX)}&MID("
        + "&".join(f'IF({test},{words},"")' for test, words in _implausible())
        + f",3,2000)&{quoted(HINT).replace('{', '{{').replace('}', '}}')}",  # .format(value=)
    ),
    (
        "block length × width ÷ A (1 without a block: the paper's square)",
        f"IF(ISNUMBER({_LEN}),{_LEN}*{_WID}/A,1)",
        f"within {AREA_TOLERANCE * 100:g} % of 1",
        f"IF(ABS({{value}}-1)>{AREA_TOLERANCE:g},1,0)",
        f'"the block ("&FIXED({_LEN},0)&" m × "&FIXED({_WID},0)&" m) makes "&FIXED({{value}},2)&'
        "\" times A: the model lays A out with the block's shape; give A = length × width, or "
        'correct the block"',
    ),
)


def _block_value(est: Estimate) -> tuple[float, bool, str]:
    """The reference's side of the block's row: length × width over A (a valid scenario's is
    within the tolerance; an edited workbook's may not be)."""
    block, area = est.scenario.block, est.scenario.values()["A"]
    if not block.given:
        return 1.0, False, ""
    ratio = block.length * block.width / area  # type: ignore[operator]
    words = (
        f"the block ({fixed(block.length)} m × {fixed(block.width)} m) makes {fixed(ratio, 2)} "
        "times A: the model lays A out with the block's shape; give A = length × width, or "
        "correct the block"
    )
    return ratio, abs(ratio - 1) > AREA_TOLERANCE, words


def check_rows(method: str) -> tuple[tuple[str, str, str, str, str], ...]:
    """:data:`CHECK_ROWS` for a workbook whose control is ``method``: with a method by GPS the
    block is tied to NGPS points, so the paper's rule of existing control gives way to the
    report's count for the method (HR-342 §7: six GPS points; none with GPS camera positions
    over a block, a strip's one height control), and the range check counts the method's
    inputs too."""
    if method == CONVENTIONAL:
        return CHECK_ROWS
    rows = list(CHECK_ROWS)
    control, ground, inputs = (
        CHECK_ROWS.index(next(r for r in CHECK_ROWS if r[0].startswith(start)))
        for start in ("existing control", "ground control", "inputs outside")
    )
    rows[control] = (
        CHECK_ROWS[control][0],
        CHECK_ROWS[control][1],
        f"not a limit with {method}: the block is tied to NGPS GPS points (below)",
        "0",
        '""',
    )
    needed = str(SIX_GPS_POINTS) if method == GPS_CONTROL else f"IF({_STRIPS}>=2,0,1)"
    rows[ground] = (
        f"ground control the report's control plan needs for the flight with {method} "
        "(HR-342 §4.6, §7)",
        needed,
        "NGPS ≥ this",
        "IF(NGPS<{value},1,0)",
        '"too little ground control: the report\'s control plan needs "&FIXED({value},0)&'
        '" points for the flight, but NGPS = "&FIXED(NGPS,0)',
    )
    first, last = (L.CONTROL_ROWS[s] for s in (METHODS[method][0], METHODS[method][-1]))
    theirs = qualified(L.INPUTS_SHEET, L.CHECK_COL.span(first, last))
    label, count, *rest = CHECK_ROWS[inputs]
    rows[inputs] = (label, f"{count}+{_outside(theirs)}", *rest)
    return tuple(rows)


def checks_sheet(wb: Workbook, ws: Worksheet, est: Estimate) -> None:
    """The model's limits of validity as live formulas: OK, or a warning in words."""
    title(
        ws,
        "Checks: the model's limits of validity (Crossfield 1985)",
        "Outside these limits the model still computes, but the paper does not vouch for "
        "the result.",
    )
    header(ws, L.CHECKS_FIRST_ROW - 1, _C.labels)
    first = L.CHECKS_FIRST_ROW
    values = _check_values(est)
    for i, (label, quantity, limit, test, sentence) in enumerate(
        check_rows(est.scenario.control.method)
    ):
        row = first + i
        value, broken, words = values[i]
        ws[_C.check(row)] = label
        live(ws, _C.value(row), f"={quantity}", value).number_format = magnitude_format(value)
        ws[_C.limit(row)] = limit
        cell, flag_cell = _C.value(row), _C.broken(row)
        flag = live(ws, flag_cell, "=" + test.format(value=cell), int(broken))
        flag.number_format = YES_NO
        live(
            ws,
            _C.status(row),
            f'=IF({flag_cell}=1,"Warning: "&{sentence.format(value=cell)},"OK")',
            f"Warning: {words}" if broken else "OK",
        )
    last = first + len(CHECK_ROWS) - 1  # as many rows with any method
    summary = last + 2
    ws[_C.check(summary)] = "warnings"
    live(
        ws,
        CHECK_FLAG_COL(summary),
        f"=SUM({CHECK_FLAG_COL.span(first, last)})",
        sum(broken for _, broken, _ in values),
    )
    define(wb, L.WARNINGS_NAME, L.CHECKS, CHECK_FLAG_COL(summary))
    ws[_C.check(summary + 1)] = "note"
    ws[_C.status(summary + 1)] = NO_EFFECT_NOTE
    ws[_C.check(summary + 2)] = "note"
    ws[_C.status(summary + 2)] = "The project area should be nearly rectangular (not checked)."
    widths(ws, _C)
    texts = (_C.check, _C.limit, _C.status)
    fit_rows(ws, texts, first, summary + 2)
    for row in range(first, last + 1):  # the limit clear of the value beside it ("2≥ 3")
        ws[_C.limit(row)].alignment = Alignment("left", "top", wrap_text=True, indent=1)
    ws.row_dimensions[L.CHECKS_FIRST_ROW - 1].height = 18
    printed(ws, _C.broken(summary + 2), landscape=True)
    protect(ws)
