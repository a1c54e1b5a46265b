"""The estimate as text for a person: cost breakdown, total ± sigma, contributions, warnings."""

from __future__ import annotations

import math
from collections.abc import Callable

from ..core.catalogue import COMPONENTS, input_spec
from ..core.control import AIRBORNE
from ..core.distributions import DISTRIBUTIONS, NUMBERS
from ..core.limits import NO_EFFECT_NOTE
from ..core.montecarlo import DEFAULT_TRIALS, MonteCarloResult
from ..core.sensitivity import by_size
from .block import in_unit
from .contingency import UnpricedError, risk_answers
from .estimate import Estimate
from .numbers import money as in_currency
from .numbers import number, percent
from .scenario import InputValue, shown_origin
from .units import conversion, from_model_unit

__all__ = ["block_words", "estimate_text"]

_TASK_WIDTH = 38
_COLUMN = 15
#: a truncation is reported when it cuts off at least this share of an input's normal
TRUNCATION_SHOWN = 1e-4


def _row(label: str, cells: list[str]) -> str:
    return f"  {label:<{_TASK_WIDTH}}" + "".join(f"{c:>{_COLUMN}}" for c in cells)


def block_words(est: Estimate) -> str:
    """The block the model prices and how it is flown: one count of strips and photos, the
    model's own (NST, NPS, NPPC), as the workbook and the bid's scope state it."""
    y, block = est.outputs, est.scenario.block
    flown = f"{number(y['LF'])} m × {number(y['WF'])} m"
    if block.given:
        rule = "whole strips" if block.strips == "whole" else "the paper's continuous count"
        (length, along), (width, across) = block.typed("length"), block.typed("width")
        given = f"{number(length)} {along} × {number(width)} {across} ({rule})"
        flown = (  # each side in the unit it was typed in
            f"{number(in_unit(y['LF'], along))} {along} × {number(in_unit(y['WF'], across))} "
            f"{across}"
        )
    else:
        given = f"the paper's square of side {number(y['LF'])} m"
    return (
        f"  block {given}: flown {flown}, "
        f"{number(y['NST'], 4)} strips of {number(y['NPS'], 4)} photos = "
        f"{number(y['NPPC'], 4)} photos of primary coverage (NPPC)"
    )


def _counted_money(money: Callable[[float], str], value: float) -> str:
    """A percentile in money, or where it falls among the trials the model cannot price."""
    return "beyond every priced trial" if math.isinf(value) else money(value)


def price_lines(est: Estimate, money: Callable[[float], str]) -> list[str]:
    """The estimator's answers at the bid's price, from the trials (the Risk sheet's)."""
    terms = est.scenario.bid
    try:
        a = risk_answers(est, terms)
    except UnpricedError as error:
        return [f"  {error.message}"]
    p = f"P{terms.contingency_percentile:g}"
    n = est.monte_carlo.n if est.monte_carlo else 0
    lines = [
        f"  at the bid's price over these {n:,} trials, {money(a.price)} before tax "
        f"({terms.contingency_words}, overhead {percent(100 * terms.overhead)}, profit "
        f"{percent(100 * terms.profit)}):",
        f"    the direct cost exceeds the priced {money(a.priced)} in {percent(100 * a.exceeds)} "
        "of the trials;",
        f"    the job loses money (direct cost + overhead above the price) in "
        f"{percent(100 * a.loses)}; expected margin {money(a.margin)}",
        f"  the trials' {p} is {money(a.low)} to {money(a.high)} (95 %, from their order "
        f"statistics); about {a.trials_needed:,} trials would pin it to ± 1 point",
    ]
    if n != DEFAULT_TRIALS:  # the bid and the workbook price on their own trials
        lines.append(
            f"  (photocost bid prices on {DEFAULT_TRIALS:,} trials: --mc {DEFAULT_TRIALS} "
            "gives its price)"
        )
    return lines


#: the inputs the report lists by their rank correlation with TPCOST
RANKED_SHOWN = 6


def _moving_lines(est: Estimate) -> list[str]:
    """What moves the cost in the trials: the largest rank correlations with TPCOST, each
    beside its linear share of the paper's routine."""
    found, over = est.rank_correlations()
    n = est.monte_carlo.n if est.monte_carlo else over
    first = "" if over == n else f"the first {over:,} "
    share = est.budget.shares
    shown = [s for s in by_size(found) if found[s] == found[s]][:RANKED_SHOWN]
    lines = [
        f"  what moves the cost in {first}the trials: rank correlation with TPCOST",
        "  (beside it, the input's share of the variance in the paper's linear routine)",
    ]
    lines += [
        f"    {input_spec(s).label:<48}{found[s]:>+7.2f}   {percent(share[s], 2):>8} linear"
        for s in shown
    ]
    return lines


def _as_typed(
    symbol: str, entry: InputValue, sigma: float, partial: float
) -> tuple[float, float, str, float]:
    """An input's value, sigma, unit and ∂TPCOST/∂x in the unit it was typed in (the model's
    own without one): ∂/∂typed = ∂/∂model · d(model)/d(typed)."""
    spec = input_spec(symbol)
    if entry.unit is None:
        return entry.value, sigma, spec.unit, partial
    value, typed_sigma = from_model_unit(symbol, entry.value, sigma, entry.unit)
    there = conversion(entry.unit, spec.unit, spec.meaning)
    slope = -entry.value / value if there.inverse else there.factor  # k/x: d/dx = −(k/x)/x
    return value, typed_sigma, entry.unit, partial * slope


def _typed_number(symbol: str, entry: InputValue, x: float | None) -> str:
    """One of an input's numbers (a bound, a quantile) in the unit it was typed in."""
    if x is None or entry.unit is None:
        return number(x)
    return number(from_model_unit(symbol, x, 0.0, entry.unit)[0])


def _spread_numbers(symbol: str, entry: InputValue) -> str:
    """A named distribution's own numbers, as the scenario states them (in the unit typed),
    with a stated distribution's computed sd."""
    spread = entry.spread

    def typed(x: float | None) -> str:
        return _typed_number(symbol, entry, x)

    given = {key: getattr(spread, key) for key in NUMBERS}
    numbers = {key: typed(x) for key, x in given.items() if x is not None}
    numbers.update(value=typed(entry.value), sd=_sd(symbol, entry))
    return DISTRIBUTIONS[spread.kind].describe(numbers)


def _sd(symbol: str, entry: InputValue) -> str:
    """An input's standard deviation in the unit it was typed in."""
    if entry.unit is None:
        return number(entry.sigma)
    return number(from_model_unit(symbol, entry.value, entry.sigma, entry.unit)[1])


def spread_lines(est: Estimate) -> list[str]:
    """The inputs whose distribution is not the paper's normal, and the groups that move
    together (none for the paper's scenario)."""
    lines = [
        f"    {symbol}: {entry.spread.kind}, {_spread_numbers(symbol, entry)}"
        + ("" if entry.unit is None else f" {entry.unit}")
        for symbol, entry in est.scenario.inputs.items()
        if not entry.spread.is_normal
    ]
    lines += [
        f'    moving together, "{g.name}": {", ".join(g.inputs)}, rank correlation {g.rank:g}'
        for g in est.scenario.correlation
    ]
    return ["  not the paper's independent normals:", *lines] if lines else []


def calibration_lines(est: Estimate, money: Callable[[float], str]) -> list[str]:
    """The firm's factors and the direct cost with them (none without a calibration)."""
    calibration, budget = est.scenario.calibration, est.priced_budget
    if calibration is None or budget is None:
        return []
    shares = budget.shares
    lines = [
        "",
        f"With the firm's record: {calibration.source or 'factors typed in the scenario'}",
        f"  direct cost with the firm's factors (CTPCOST): {money(est.total)} ± "
        f"{money(est.sigma)} (1 sigma), TPCOST {money(est.tpcost)}",
    ]
    for f in calibration.factors:
        rests = f"{f.jobs} job{'s' * (f.jobs != 1)}" if f.jobs else "typed by hand"
        if f.years:
            rests += f", {f.years[0]}" + (f"–{f.years[1]}" if f.years[1] != f.years[0] else "")
        lines.append(
            f"  {f.covers:<40} × {f.median:.3f} (log-sd {f.log_sd:.3f}; {rests}), "
            f"{percent(shares[f.symbol], 1)} of the variance"
        )
    return lines


def estimate_text(est: Estimate) -> str:
    """The full human-readable report of ``photocost estimate``."""
    currency = est.scenario.bid.currency

    def money(value: float) -> str:
        return in_currency(value, currency)

    lines = _head_lines(est, money) + _task_lines(est, money) + _contribution_lines(est)
    lines += spread_lines(est)
    lines += calibration_lines(est, money)
    if est.monte_carlo is not None:
        lines += _monte_carlo_lines(est, est.monte_carlo, money)
        lines += _moving_lines(est)
        lines += price_lines(est, money)
    warnings = est.warning_texts()
    lines += ["", "Warnings" if warnings else "Warnings: none"]
    lines += [f"  ! {w}" for w in warnings]
    lines += ["", f"Note: {NO_EFFECT_NOTE}"]
    return "\n".join(lines)


def _head_lines(est: Estimate, money: Callable[[float], str]) -> list[str]:
    """The project, then TPCOST with its 1-sigma and likely range, and the block."""
    project = est.scenario.project
    total, sigma = est.tpcost, est.budget.sigma
    lines: list[str] = [f"photocost estimate: {project.name}"]
    meta = [f"client {project.client}" if project.client else ""]
    if project.cost_year:
        meta.append(f"costs at {project.cost_year} rates, in {est.scenario.bid.currency}")
    if est.scenario.origin:
        meta.append(f"scenario {shown_origin(est.scenario.origin)}")
    if any(meta):
        lines.append("  " + " · ".join(m for m in meta if m))
    lines += [
        "",
        f"Total project cost (TPCOST): {money(total)} ± {money(sigma)} (1 sigma)",
        f"  likely range {money(total - sigma)} to {money(total + sigma)}"
        f" ({percent(100 * sigma / total) if total else '–'} relative)",
        block_words(est),
        *control_words(est),
    ]
    files = [a.file for a in est.scenario.alternates]
    if files:  # priced by the bid, on its trials (README, "Alternates on the bid")
        lines.append(f"  the bid offers alternates ({', '.join(files)}): photocost bid prices them")
    return lines


def control_words(est: Estimate) -> list[str]:
    """How the block's control is got, when by GPS (docs/model.md, "Control by GPS"): the
    points it is tied to, the GPS survey and flight days; nothing for the paper's control."""
    y, method, x = est.outputs, est.scenario.control.method, est.input_values()
    unpriced = [s for s in est.scenario.control.given if s not in x]
    kept = (
        [
            f"  ([control] gives {', '.join(unpriced)}, which {method} does not price: kept "
            "for compare --methods; build refuses it, a workbook having no cell for it)"
        ]
        if unpriced
        else []
    )
    if "NC" not in y:
        return kept
    days = f"{number(y['GSD'], 2)} GPS survey days"
    if method == AIRBORNE:
        days += (
            f", {number(y['FD'], 2)} flight days with GPS receivers, aerial triangulation "
            f"less {percent(100 * x['ATC'])}"
        )
    return [
        f"  control {method}: {number(y['NC'])} GPS ground control points (NGPS, not the "
        f"{number(x['NSI'])} existing NSI);",
        f"    {days} (fractional days, as the paper's)",
        *kept,
    ]


def _task_lines(est: Estimate, money: Callable[[float], str]) -> list[str]:
    """The cost by task and component, with each one's share."""
    total = est.tpcost
    lines = ["", "Cost by task", _row("", [c for c in COMPONENTS] + ["total", "share"])]
    for task, parts in est.task_costs().items():
        task_total = sum(parts.values())
        cells = [money(v) if v else "–" for v in parts.values()]
        lines.append(_row(task, [*cells, money(task_total), percent(100 * task_total / total)]))
    components = [est.outputs[o] for o in COMPONENTS.values()]
    lines.append(_row("total", [*map(money, components), money(total), percent(100.0)]))
    lines.append(_row("share", [*(percent(100 * v / total) for v in components), "", ""]))
    return lines


def _contribution_lines(est: Estimate) -> list[str]:
    """Each input's share of the variance of TPCOST, largest first, in the units typed."""
    currency = est.scenario.bid.currency
    lines = ["", "Contributions to the uncertainty of TPCOST, largest first"]
    header = f"  {'input':<48}{'value ± sigma':>30}  {'unit':<15}{'∂TPCOST/∂x':>14}{'share':>10}"
    lines.append(header)
    at_zero, entries = False, est.scenario.entries()
    for c in est.budget.ranked():
        spec = input_spec(c.symbol)
        entry = entries[c.symbol]
        value, sigma, unit, partial = _as_typed(c.symbol, entry, c.sigma, c.partial)
        shown = f"{number(value)} ± {number(sigma)}"
        # at a zero input the routine steps by delta itself: a jump, not a derivative
        partial_shown = "—" if entry.value == 0 else number(partial, 4)
        at_zero = at_zero or entry.value == 0
        unit = unit.replace("$", currency) if entry.unit is None else unit
        lines.append(
            f"  {spec.label:<48}{shown:>30}  {unit:<15}{partial_shown:>14}{percent(c.share, 2):>10}"
        )
    if at_zero:
        lines += [
            "  — an input at 0 has no relative step: its partial would be the jump over a step",
            "    of delta in its own unit (TSM = 0 switches monumentation off), so none is shown",
        ]
    typed = [s for s, e in entries.items() if e.unit is not None]
    if typed:
        lines += [
            f"  {', '.join(typed)} in the units typed (the partial per that unit);",
            "  the model's own units are in --json and on the Inputs sheet",
        ]
    return lines


def _monte_carlo_lines(
    est: Estimate, mc: MonteCarloResult, money: Callable[[float], str]
) -> list[str]:
    """The trials: their mean, sd and percentiles, what truncation cut off, the unpriced."""
    summary = mc.summary()
    of = "" if est.priced == "TPCOST" else " of CTPCOST (with the firm's factors)"
    lines = [
        "",
        f"Monte Carlo{of}, {mc.n:,} samples, seed {mc.seed}",
        f"  mean {money(summary['mean'])}, sd {money(summary['sd'])}; "
        + ", ".join(f"P{p:g} {_counted_money(money, v)}" for p, v in mc.percentiles.items()),
    ]
    visible = {k: v for k, v in sorted(mc.truncated.items()) if v >= TRUNCATION_SHOWN}
    drawn = "normals" if est.scenario.draws.is_paper else "their distributions"
    if visible:
        which = ", ".join(f"{k} {percent(100 * v, 2)}" for k, v in visible.items())
        lines.append(
            f"  drawn from {drawn} truncated to their valid range; the share cut off: {which}"
        )
    else:
        lines.append("  every draw lies inside its input's valid range (to 0.01 %)")
    if mc.excluded:
        share = percent(100 * mc.excluded / mc.n, 2)
        lines.append(
            f"  {mc.excluded:,} of the {mc.n:,} trials ({share}) the model cannot price "
            f"({mc.exclusion_rule}): each counts as costing more than every priced one in "
            f"the percentiles, the contingency and the chances; the mean and sd are the "
            f"{mc.kept:,} priced trials'"
        )
    return lines
