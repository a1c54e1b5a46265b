"""Present-day rates as a fallback: a scenario's money inputs escalated by a price index.

The index is the US Consumer Price Index for All Urban Consumers (CPI-U, U.S. city average,
all items, annual average; Bureau of Labor Statistics series CUUR0000SA0), as the ``cpi``
package ships it: no network at run time. Each money input (the catalogue's costs: $, $/h,
$/day, $/km, $/gal) is multiplied by CPI(to) / CPI(from), from the scenario's ``cost_year``;
so are a stated distribution's min, max, P10 and P90. An index follows prices in general, not
one firm's rates, so an escalated normal or lognormal input's sigma gains
:data:`WIDENING` of its escalated value in quadrature, and the input is marked E (an educated
estimate) with a note of the factor. Escalated numbers keep :data:`DIGITS` significant digits
(an index is not more precise than that). A firm's own rates, typed in, always win: escalate a
template, then put in what you know.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, replace

from ..core.catalogue import INPUTS
from ..core.distributions import STATED, Spread, standard_deviation
from ..core.errors import LocatedError
from .scenario import InputValue, Scenario
from .units import from_model_unit, to_model_unit

__all__ = ["INDEX_NAME", "WIDENING", "Escalation", "escalate", "index_value", "latest_year"]

INDEX_NAME = "CPI-U (BLS series CUUR0000SA0, annual average), from the cpi package"
#: the share of an escalated value added to its sigma in quadrature
WIDENING = 0.10
#: the significant digits an escalated number keeps
DIGITS = 5


def _round(x: float) -> float:
    return float(f"{x:.{DIGITS}g}")


@dataclass(frozen=True)
class Escalation:
    """What escalating did: the years, the index values and the factor."""

    from_year: int
    to_year: int
    from_index: float
    to_index: float

    @property
    def factor(self) -> float:
        return self.to_index / self.from_index


def _cpi():  # type: ignore[no-untyped-def]
    with warnings.catch_warnings():  # its "update from the network" advice: we never do
        warnings.simplefilter("ignore")
        import cpi

    return cpi


def latest_year() -> int:
    """The last year the index holds."""
    return int(_cpi().LATEST_YEAR)


def index_value(year: int) -> float:
    """The CPI-U annual average of ``year``, refused outside the years the index holds."""
    cpi = _cpi()
    first, last = 1913, latest_year()
    if not first <= year <= last:
        raise LocatedError(f"year {year}", f"the index holds {first} to {last}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return float(cpi.get(year))


def _scaled(spread: Spread, factor: float) -> Spread:
    def times(x: float | None) -> float | None:
        return None if x is None else _round(x * factor)

    return replace(
        spread,
        min=times(spread.min),
        max=times(spread.max),
        p10=times(spread.p10),
        p90=times(spread.p90),
    )


def escalate(scenario: Scenario, to_year: int) -> tuple[Scenario, Escalation]:
    """The scenario with its money inputs at ``to_year``'s prices (see the module)."""
    from_year = scenario.project.cost_year
    if from_year is None:
        raise LocatedError(
            scenario.origin or "the scenario", "has no [project] cost_year to escalate from"
        )
    done = Escalation(from_year, to_year, index_value(from_year), index_value(to_year))
    factor = done.factor
    inputs = dict(scenario.inputs)
    for spec in INPUTS:
        if spec.kind != "cost":
            continue
        entry = inputs[spec.symbol]
        value = _round(entry.value * factor)
        if entry.unit is not None:  # its digits kept in the unit it was typed in ($/mi)
            typed = from_model_unit(spec.symbol, entry.value, 0.0, entry.unit)[0]
            value = to_model_unit(spec.symbol, _round(typed * factor), 0.0, entry.unit)[0]
        spread = _scaled(entry.spread, factor)
        if spread.kind in STATED:
            sigma = standard_deviation(spec, value, 0.0, spread)
        else:
            sigma = _round(math.hypot(entry.sigma * factor, WIDENING * value))
        note = f"escalated from {from_year} to {to_year} by CPI-U × {factor:.4f}"
        inputs[spec.symbol] = InputValue(value, sigma, "E", note, entry.unit, spread)
    project = replace(scenario.project, cost_year=to_year)
    return replace(scenario, inputs=inputs, project=project), done
