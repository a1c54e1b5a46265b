"""Worksheet functions (UDFs) for the add-in: the model, its error routine and more, in a cell.

Each function takes the workbook's own ranges directly, as xlwings passes them: the symbols
column and the value (and sigma) columns of the Inputs sheet, as lists of lists or flat lists,
empty cells as ``None``. A bad argument gives a short error text in the cell ("#PHOTOCOST: RA
= 0: must be > 0"), never a traceback.

The same source serves both xlwings routes: classic UDFs for Windows Excel (``@xw.func``) and
xlwings Lite (``from xlwings import func``), which runs a self-contained copy of this module
made by ``photocost addin-lite``. Outside xlwings (xlwings not yet imported, not in Pyodide)
the functions are plain Python.
"""

from __future__ import annotations

import functools
import math
import sys
from collections.abc import Callable
from typing import Any

from ..core.catalogue import INPUTS, OUTPUTS, SIDES, input_spec
from ..core.distributions import KINDS, STATED, Spread, check_spread, standard_deviation
from ..core.draws import Draws, Group
from ..core.errors import InputError, LocatedError, PhotocostError, Problem
from ..core.hdr import MAX_SEED, MAX_TRIAL
from ..core.job import Job
from ..core.limits import limit_warnings
from ..core.model import Shape, evaluate
from ..core.montecarlo import DEFAULT_SEED, monte_carlo
from ..core.uncertainty import DEFAULT_DELTA, model_error_budget
from ..core.validation import SIZE_ONCE, checked_inputs

if "xlwings" in sys.modules or "pyodide" in sys.modules:
    # run by xlwings: its UDF server (Windows) has imported it, and Lite runs in Pyodide
    from xlwings import func
else:  # plain Python: importing xlwings here would cost every command half a second

    def func(f: Any = None, **_: Any) -> Any:  # type: ignore[no-redef]
        return f if f is not None else (lambda g: g)


__all__ = [
    "ERROR_PREFIX",
    "ArgumentError",
    "photocost_contributions",
    "photocost_montecarlo",
    "photocost_sigma",
    "photocost_value",
    "photocost_warnings",
]


class ArgumentError(LocatedError, ValueError):
    """A worksheet function's argument that cannot be used, and why."""


ERROR_PREFIX = "#PHOTOCOST: "
MAX_SAMPLES = MAX_TRIAL
_ALIASES = {spec.excel_name.upper(): spec.symbol for spec in INPUTS}
_ALIASES.update({spec.symbol.upper(): spec.symbol for spec in INPUTS})
_OUTPUT_ALIASES = {spec.excel_name.upper(): spec.symbol for spec in OUTPUTS}
_OUTPUT_ALIASES.update({spec.symbol.upper(): spec.symbol for spec in OUTPUTS})


def _cell_error(error: PhotocostError) -> str:
    """A short error text for a cell: the first problem, and how many more there are."""
    if isinstance(error, InputError):
        first, rest = error.problems[0].message, len(error.problems) - 1
        return ERROR_PREFIX + first + (f" (and {rest} more)" if rest else "")
    return ERROR_PREFIX + error.message


def _in_cell(f: Callable[..., Any]) -> Callable[..., Any]:
    """Turn photocost's own errors into an error text in the cell (other errors stay errors)."""

    @functools.wraps(f)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return f(*args, **kwargs)
        except PhotocostError as error:
            return _cell_error(error)

    return wrapper


def _column(arg: Any, label: str) -> list[Any]:
    """A range as a flat list: one column or one row, flat or as a list of lists."""
    if not isinstance(arg, (list, tuple)):
        return [arg]
    if arg and all(isinstance(row, (list, tuple)) for row in arg):
        rows, cols = len(arg), max(len(row) for row in arg)
        if rows > 1 and cols > 1:
            raise ArgumentError(label, f"must be one column or one row, not {rows} × {cols}")
        return [cell for row in arg for cell in row]
    return list(arg)


#: the block's rows (the Inputs sheet's length, width and strips below the 37 inputs)
BLOCK_KEYS = ("length", "width", "strips")


def _shape(block: dict[str, Any]) -> Shape | None:
    """The rectangle the block's rows give (both a length and a width), else the square."""
    given = {k: block.get(k) for k in ("length", "width") if block.get(k) not in (None, "")}
    if not given:
        return None
    for key in ("length", "width"):
        v = given.get(key)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not 0 < v < math.inf:
            raise ArgumentError(key, f"{v!r}: the block's {key} must be a length > 0 in m")
    rule = block.get("strips") or "whole"
    if rule not in ("whole", "paper"):
        raise ArgumentError("strips", f'{rule!r}: must be "whole" or "paper"')
    return Shape(float(given["length"]) / float(given["width"]), rule == "whole")


def _inputs(symbols: Any, values: Any, sigmas: Any = None) -> tuple[dict, dict, Shape | None]:
    """The inputs named in ``symbols``, validated (every problem at once), and the block's
    rows among them (named length, width and strips): the rectangle they give, or None for the
    paper's square."""
    names = _column(symbols, "symbols")
    columns = {"values": _column(values, "values")}
    if sigmas is not None:
        columns["sigmas"] = _column(sigmas, "sigmas")
    for label, column in columns.items():
        if len(column) != len(names):
            raise ArgumentError(
                label,
                f"{len(column)} cells, but symbols has {len(names)}: give ranges of one length",
            )
    found: dict[str, dict[str, Any]] = {label: {} for label in columns}
    block: dict[str, dict[str, Any]] = {label: {} for label in columns}
    for i, name in enumerate(names):
        if name is None or (isinstance(name, str) and not name.strip()):
            continue  # a blank row
        key = str(name).strip()
        if key.lower() in BLOCK_KEYS:
            for label, column in columns.items():
                block[label][key.lower()] = column[i]
            continue
        symbol = _symbol(key)
        if symbol in found["values"]:
            raise ArgumentError("symbols", f"{symbol} appears twice")
        for label, column in columns.items():
            found[label][symbol] = column[i]
    x, s = checked_inputs(found["values"], found.get("sigmas"))
    shape = _shape(block["values"])
    _sides(block, shape, x, s)
    return x, s, shape


def _sides(block: dict[str, dict[str, Any]], shape: Shape | None, x: dict, s: dict) -> None:
    """The block's sides into ``x`` and ``s`` as inputs of their own where a side's row has a
    sigma (the Inputs sheet gives one to each side of a job that states them), as the
    scenario reads them: both, the other's sigma 0 when blank; A's sigma must then be 0."""
    sigmas = block.get("sigmas", {})
    if shape is None or all(sigmas.get(k) in (None, "") for k in SIDES):
        return
    for key, symbol in SIDES.items():
        sigma = sigmas.get(key)
        sigma = 0.0 if sigma in (None, "") else sigma
        if isinstance(sigma, bool) or not isinstance(sigma, (int, float)) or not sigma >= 0:
            raise ArgumentError("sigmas", f"{sigma!r}: the block's {key} sigma must be ≥ 0 in m")
        x[symbol], s[symbol] = float(block["values"][key]), float(sigma)
    if s["A"]:
        raise ArgumentError("sigmas", f"A's sigma {s['A']:g}: {SIZE_ONCE}")


def _rows(arg: Any) -> list[list[Any]]:
    """A range as its rows (a single row or cell as one row)."""
    if not isinstance(arg, (list, tuple)):
        return [[arg]]
    if arg and all(isinstance(row, (list, tuple)) for row in arg):
        return [list(row) for row in arg]
    return [list(arg)]


def _draws(symbols: Any, values: dict, sigmas: dict, distributions: Any, groups: Any) -> Draws:
    """The inputs' distributions and groups from the Inputs sheet's cells (``sigmas`` takes a
    stated distribution's own sd), validated as a scenario's are; the paper's independent
    normals without them."""
    if distributions is None:
        return Draws()
    names, rows = _column(symbols, "symbols"), _rows(distributions)
    if len(rows) != len(names) or any(len(row) != 6 for row in rows):
        raise ArgumentError(
            "distributions", "give the 6 distribution columns on the rows of symbols"
        )
    problems: list[Problem] = []
    spreads, members = {}, {}
    for name, (kind, *numbers, group) in zip(names, rows, strict=True):
        key = str(name).strip() if name else ""
        symbol = SIDES.get(key.lower()) or _symbol(key)  # a side of its own: its distribution
        if symbol not in values:
            continue  # a blank row, or the block's
        if group not in (None, ""):
            members.setdefault(str(group), []).append(symbol)
        if kind in (None, "", "normal"):
            continue
        if kind not in KINDS:
            raise ArgumentError("distributions", f"{symbol}: {kind!r} is not one of {KINDS}")
        given = [None if v in (None, "") else v for v in numbers]
        if not all(v is None or isinstance(v, (int, float)) for v in given):
            raise ArgumentError("distributions", f"{symbol}: min, max, P10, P90 are numbers")
        spread = Spread(str(kind), *(None if v is None else float(v) for v in given))
        spec = input_spec(symbol)
        typed = None if kind in STATED else sigmas[symbol]
        check_spread(spec, values[symbol], typed, spread, problems)
        spreads[symbol] = spread
        if kind in STATED:
            sigmas[symbol] = standard_deviation(spec, values[symbol], 0.0, spread)
    if problems:
        raise InputError(problems)
    chosen = []
    for row in _rows(groups) if groups is not None else []:
        name, rank = row[0], row[-1]
        if name in (None, ""):
            continue
        if isinstance(rank, bool) or not isinstance(rank, (int, float)) or not 0 <= rank <= 1:
            raise ArgumentError("groups", f"{name}: the rank correlation is from 0 to 1")
        chosen.append(Group(str(name), tuple(members.get(str(name), ())), float(rank)))
    return Draws(spreads, tuple(chosen))


def _symbol(key: str) -> str:
    """The input a symbols cell names (an alias such as RV, in any case, as its symbol)."""
    return _ALIASES.get(key.upper(), key)


def _output(name: Any) -> str:
    key = str(name).strip().upper() if name is not None else "TPCOST"
    if key not in _OUTPUT_ALIASES:
        raise ArgumentError(
            "output", f"{name!r} is not an output of the model (e.g. TPCOST, PMRAC)"
        )
    return _OUTPUT_ALIASES[key]


def _delta(delta: Any) -> float:
    if delta is None:
        return DEFAULT_DELTA
    if isinstance(delta, bool) or not isinstance(delta, (int, float)) or not 0 < delta <= 0.5:
        raise ArgumentError("delta", f"{delta!r}: the relative step must be a number > 0 and ≤ 0.5")
    return float(delta)


def _whole(value: Any, label: str, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != int(value):
        raise ArgumentError(label, f"{value!r}: must be a whole number")
    if not low <= value <= high:
        raise ArgumentError(label, f"{int(value):,}: must be between {low:,} and {high:,}")
    return int(value)


def _cell_number(value: float) -> float | str:
    """A number for a cell; an undefined one (N without monumentation) as a blank."""
    return float(value) if math.isfinite(value) else ""


@func
@_in_cell
def photocost_value(symbols: Any, values: Any, output: Any = "TPCOST") -> float | str:
    """The model's value of ``output`` (TPCOST by default, or any intermediate)."""
    x, _, shape = _inputs(symbols, values)
    return _cell_number(evaluate(x, shape)[_output(output)])


@func
@_in_cell
def photocost_sigma(
    symbols: Any, values: Any, sigmas: Any, output: Any = "TPCOST", delta: Any = None
) -> float | str:
    """The 1-sigma of ``output`` by the paper's error routine (relative step ``delta``)."""
    x, s, shape = _inputs(symbols, values, sigmas)
    return _cell_number(model_error_budget(x, s, _output(output), _delta(delta), shape).sigma)


@func
@_in_cell
def photocost_contributions(
    symbols: Any, values: Any, sigmas: Any, output: Any = "TPCOST", delta: Any = None
) -> list[list[Any]] | str:
    """The contribution table, largest share first: input, partial, share (%) under a header."""
    x, s, shape = _inputs(symbols, values, sigmas)
    budget = model_error_budget(x, s, _output(output), _delta(delta), shape)
    rows: list[list[Any]] = [["input", "partial", "share %"]]
    rows += [[c.symbol, c.partial, c.share] for c in budget.ranked()]
    return rows


@func
@_in_cell
def photocost_montecarlo(
    symbols: Any,
    values: Any,
    sigmas: Any,
    statistic: Any = "P80",
    samples: Any = 10_000,
    seed: Any = DEFAULT_SEED,
    output: Any = "TPCOST",
    distributions: Any = None,
    groups: Any = None,
) -> float | str:
    """A Monte Carlo statistic of ``output``: ``mean``, ``sd`` or a percentile ``P1``..``P99``.

    The trials are the Risk sheet's: the same ``samples`` and ``seed`` give the same numbers.
    ``distributions``: the Inputs sheet's distribution columns beside ``symbols``
    (distribution, min, max, P10, P90, moves with); ``groups``: the rows of its groups table
    (the group's name first, its rank correlation last). Without them, independent normals.
    """
    x, s, shape = _inputs(symbols, values, sigmas)
    draws = _draws(symbols, x, s, distributions, groups)
    n = _whole(samples, "samples", 2, MAX_SAMPLES)
    chosen_seed = None if seed is None else _whole(seed, "seed", 0, MAX_SEED)
    wanted = str(statistic).strip().lower()
    percentile = None
    if wanted not in ("mean", "sd"):
        try:
            percentile = float(wanted.removeprefix("p"))
        except ValueError:
            percentile = None
        if percentile is None or not wanted.startswith("p") or not 0 < percentile < 100:
            raise ArgumentError(
                "statistic", f"{statistic!r}: use mean, sd, or P1 to P99 (e.g. P80)"
            )
    job = Job(x, s, shape, draws)
    result = monte_carlo(job, n, chosen_seed, _output(output), percentiles=(percentile or 50.0,))
    if wanted == "mean":
        return _cell_number(result.mean)
    if wanted == "sd":
        return _cell_number(result.sd)
    return _cell_number(result.percentiles[percentile])


@func
@_in_cell
def photocost_warnings(symbols: Any, values: Any) -> str:
    """The model's limits of validity that these inputs break, as text; "OK" when none."""
    x, _, shape = _inputs(symbols, values)
    warnings = limit_warnings(x, evaluate(x, shape))
    return "; ".join(w.message for w in warnings) if warnings else "OK"
