"""The inputs' distributions as formulas: the workbook's own encoding of
:mod:`photocost.core.distributions` and :mod:`photocost.core.draws`.

An input's distribution is named by the scenario (the Inputs sheet's "distribution" column);
its numbers (min, max, P10, P90, the value, sigma) are the Inputs sheet's editable cells, and
every formula here reads them, so editing one re-draws every trial, the tornado's band and a
stated distribution's sigma at once. The parameters the draws need (lognormal μ and s, PERT α
and β, the metalog's a1-a3 and bounds) are computed once per input in the Inputs sheet's
parameter columns. The harness compares these formulas with the Python reference on the same
trials, in four engines.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

from ..core.catalogue import InputSpec
from ..core.distributions import Spread, lognormal_parameters, metalog_bounds, pert_shape
from ..core.metalog import (
    METALOG_FEASIBLE,
    METALOG_STEPS,
    MIN_TAIL_DECAY,
    metalog_coefficients,
    metalog_moments,
)
from . import layout as L
from .address import Column, qualified
from .array_reads import volatile
from .sheet_formulas import normal_cdf

__all__ = [
    "TWINS",
    "FormulaTwin",
    "InputCells",
    "check_condition",
    "copula_formula",
    "parameter_cells",
    "quantile_formula",
    "range_probability",
    "sigma_formula",
]

#: ln 9 written out as the formulas' constant
_LN9 = "LN(9)"


@dataclass(frozen=True)
class InputCells:
    """One input's cells on the Inputs sheet, absolute and sheet-qualified (for use from any
    sheet): its value and sigma, its distribution's numbers and parameters."""

    row: int

    def _ref(self, column: Column) -> str:
        return column(self.row).on(L.INPUTS_SHEET)

    @property
    def value(self) -> str:
        return self._ref(L.VALUE_COL)

    @property
    def sigma(self) -> str:
        return self._ref(L.SIGMA_COL)

    def number(self, label: str) -> str:
        """``min``, ``max``, ``P10`` or ``P90``."""
        return self._ref(L.SPREAD_COLUMNS[label])

    def parameter(self, label: str) -> str:
        return self._ref(L.PARAMETER_COLUMNS[label])


def _nodes(first: int) -> tuple[str, str, str]:
    """The ranges of the metalog's nodes s, p and weights."""
    last = first + len(METALOG_STEPS) - 1
    return tuple(  # type: ignore[return-value]
        qualified(L.INPUTS_SHEET, c.absolute_span(first, last)) for c in L.NODE_COLUMNS.letters[1:]
    )


def _metalog_x(cells: InputCells, m: str) -> str:
    """x from the metalog's M: low + e^M, or high − (high − low)/(1 + e^M) when bounded."""
    low, high = cells.parameter("lower bound"), cells.parameter("upper bound")
    return f"IF(ISNUMBER({high}),{high}-({high}-{low})/(1+EXP({m})),{low}+EXP({m}))"


def _metalog_m(cells: InputCells, p: str, logit: str) -> str:
    a1, a2, a3 = (cells.parameter(f"parameter {k}") for k in (1, 2, 3))
    return f"{a1}+{a2}*{logit}+{a3}*({p}-0.5)*{logit}"


class FormulaTwin:
    """A distribution's formulas (one :class:`~photocost.core.distributions.Distribution`'s
    twin, written independently of it): the parameter columns, a stated sigma, the condition
    its numbers must meet, its CDF at the input's bounds and its draw."""

    kind: ClassVar[str]
    #: its formulas sum over the metalog's quadrature nodes (the Inputs sheet writes them)
    uses_nodes: ClassVar[bool] = False

    def parameter_cells(
        self, spec: InputSpec, cells: InputCells, value: float, sigma: float, spread: Spread
    ) -> dict[str, tuple[str, float | str]]:
        """The parameter columns' formulas and values for this input (none for a normal)."""
        return {}

    def sigma_formula(self, cells: InputCells) -> str | None:
        """The sigma of a stated distribution (its own standard deviation)."""
        return None

    def check_condition(self, spec: InputSpec, cells: InputCells) -> tuple[str, str] | None:
        """A condition that holds when its numbers are consistent, and the rule in words."""
        return None

    def range_probability(
        self, spec: InputSpec, value: str, sigma: str, cells: InputCells, upper: bool
    ) -> str | None:
        """Its CDF at the input's lower (or upper) bound; ``None``: the constant 0 (1)."""
        return None

    def quantile_formula(
        self, cells: InputCells, u: str, value: str, sigma: str, lo: str, hi: str
    ) -> str:
        """The draw at uniform ``u`` (a cell, a range or an expression)."""
        raise NotImplementedError


class NormalFormulas(FormulaTwin):
    kind = "normal"

    def range_probability(
        self, spec: InputSpec, value: str, sigma: str, cells: InputCells, upper: bool
    ) -> str | None:
        bound, default = _bound(spec, upper)
        if bound is None:
            return None
        return f"IF({sigma}=0,{default},{normal_cdf(f'({bound:g}-{value})/{sigma}')})"

    def quantile_formula(
        self, cells: InputCells, u: str, value: str, sigma: str, lo: str, hi: str
    ) -> str:
        return f"{value}+{sigma}*NORMSINV({lo}+{u}*({hi}-{lo}))"


class LognormalFormulas(FormulaTwin):
    kind = "lognormal"

    def parameter_cells(
        self, spec: InputSpec, cells: InputCells, value: float, sigma: float, spread: Spread
    ) -> dict[str, tuple[str, float | str]]:
        v, s = cells.value, cells.sigma
        mu, log_sd = lognormal_parameters(value, sigma)
        shape = cells.parameter("parameter 2")
        return {
            "parameter 1": (f"=LN({v})-{shape}^2/2", mu),
            "parameter 2": (f"=SQRT(LN(1+({s}/{v})^2))", log_sd),
        }

    def check_condition(self, spec: InputSpec, cells: InputCells) -> tuple[str, str] | None:
        return f"{cells.value}>0", "a lognormal input's value (its mean) must be above 0"

    def range_probability(
        self, spec: InputSpec, value: str, sigma: str, cells: InputCells, upper: bool
    ) -> str | None:
        bound, default = _bound(spec, upper)
        if bound is None or bound <= 0:
            return None
        mu, log_sd = cells.parameter("parameter 1"), cells.parameter("parameter 2")
        return f"IF({log_sd}=0,{default},{normal_cdf(f'(LN({bound:g})-{mu})/{log_sd}')})"

    def quantile_formula(
        self, cells: InputCells, u: str, value: str, sigma: str, lo: str, hi: str
    ) -> str:
        mu, log_sd = cells.parameter("parameter 1"), cells.parameter("parameter 2")
        return f"EXP({mu}+{log_sd}*NORMSINV({lo}+{u}*({hi}-{lo})))"


class _BoundedFormulas(FormulaTwin):
    """On [min, max] with the most likely value between."""

    def check_condition(self, spec: InputSpec, cells: InputCells) -> tuple[str, str] | None:
        v, lo_n, hi_n = cells.value, cells.number("min"), cells.number("max")
        return (
            f"AND(ISNUMBER({lo_n}),ISNUMBER({hi_n}),{lo_n}<={v},{v}<={hi_n},{lo_n}<{hi_n})",
            f"a {self.kind} input needs min ≤ value ≤ max with min < max",
        )


class TriangularFormulas(_BoundedFormulas):
    kind = "triangular"

    def parameter_cells(
        self, spec: InputSpec, cells: InputCells, value: float, sigma: float, spread: Spread
    ) -> dict[str, tuple[str, float | str]]:
        v, lo_n, hi_n = cells.value, cells.number("min"), cells.number("max")
        assert spread.min is not None and spread.max is not None
        return {
            "parameter 3": (
                f"=({v}-{lo_n})/({hi_n}-{lo_n})",
                (value - spread.min) / (spread.max - spread.min),
            )
        }

    def sigma_formula(self, cells: InputCells) -> str | None:
        a, b, c = cells.number("min"), cells.number("max"), cells.value
        return f"=SQRT(({a}^2+{b}^2+{c}^2-{a}*{b}-{a}*{c}-{b}*{c})/18)"

    def quantile_formula(
        self, cells: InputCells, u: str, value: str, sigma: str, lo: str, hi: str
    ) -> str:
        a, b = cells.number("min"), cells.number("max")
        c, corner = value, cells.parameter("parameter 3")
        return (
            f"IF({u}<{corner},{a}+SQRT({u}*({b}-{a})*({c}-{a})),"
            f"{b}-SQRT((1-{u})*({b}-{a})*({b}-{c})))"
        )


class PertFormulas(_BoundedFormulas):
    kind = "pert"

    def parameter_cells(
        self, spec: InputSpec, cells: InputCells, value: float, sigma: float, spread: Spread
    ) -> dict[str, tuple[str, float | str]]:
        v, lo_n, hi_n = cells.value, cells.number("min"), cells.number("max")
        assert spread.min is not None and spread.max is not None
        alpha, beta = pert_shape(spread.min, value, spread.max)
        return {
            "parameter 1": (f"=1+4*({v}-{lo_n})/({hi_n}-{lo_n})", alpha),
            "parameter 2": (f"=1+4*({hi_n}-{v})/({hi_n}-{lo_n})", beta),
        }

    def sigma_formula(self, cells: InputCells) -> str | None:
        a, b = cells.number("min"), cells.number("max")
        al, be = cells.parameter("parameter 1"), cells.parameter("parameter 2")
        return f"=({b}-{a})*SQRT({al}*{be}/(({al}+{be})^2*({al}+{be}+1)))"

    def quantile_formula(
        self, cells: InputCells, u: str, value: str, sigma: str, lo: str, hi: str
    ) -> str:
        a, b = cells.number("min"), cells.number("max")
        alpha, beta = cells.parameter("parameter 1"), cells.parameter("parameter 2")
        return f"{a}+({b}-{a})*BETAINV({u},{alpha},{beta})"


class QuantilesFormulas(FormulaTwin):
    kind = "quantiles"
    uses_nodes = True

    def parameter_cells(
        self, spec: InputSpec, cells: InputCells, value: float, sigma: float, spread: Spread
    ) -> dict[str, tuple[str, float | str]]:
        assert spread.p10 is not None and spread.p90 is not None
        low, high = metalog_bounds(spec, spread)
        a = metalog_coefficients(spread.p10, value, spread.p90, low, high)
        moments = metalog_moments(a, low, high)
        lower, upper = cells.parameter("lower bound"), cells.parameter("upper bound")
        lo_n, hi_n = cells.number("min"), cells.number("max")
        default_top = '""' if spec.upper is None else f"{spec.upper:g}"

        def z(x: str) -> str:
            return f"IF(ISNUMBER({upper}),LN(({x}-{lower})/({upper}-{x})),LN({x}-{lower}))"

        z10, z50, z90 = z(cells.number("P10")), z(cells.value), z(cells.number("P90"))
        return {
            "lower bound": (f"=IF(ISNUMBER({lo_n}),{lo_n},{spec.lower:g})", low),
            "upper bound": (
                f"=IF(ISNUMBER({hi_n}),{hi_n},{default_top})",
                "" if high is None else high,
            ),
            "parameter 1": (f"={z50}", a[0]),
            "parameter 2": (f"=({z90}-{z10})/(2*{_LN9})", a[1]),
            "parameter 3": (f"=({z90}+{z10}-2*{z50})/(0.8*{_LN9})", a[2]),
            "mean": (
                "=" + _node_sum(cells, "{x}"),
                math.nan if moments is None else moments[0],
            ),
        }

    def sigma_formula(self, cells: InputCells) -> str | None:
        mean = cells.parameter("mean")
        return "=SQRT(" + _node_sum(cells, f"({{x}}-{mean})^2") + ")"

    def check_condition(self, spec: InputSpec, cells: InputCells) -> tuple[str, str] | None:
        v, s = cells.value, cells.sigma
        p10, p90 = cells.number("P10"), cells.number("P90")
        lower, upper = cells.parameter("lower bound"), cells.parameter("upper bound")
        a2, a3 = cells.parameter("parameter 2"), cells.parameter("parameter 3")
        order = (
            f"AND(ISNUMBER({p10}),ISNUMBER({p90}),{lower}<{p10},{p10}<{v},{v}<{p90},"
            f"OR(NOT(ISNUMBER({upper})),{p90}<{upper}))"
        )
        # the metalog's own rules only where its parameters exist (AND evaluates every argument)
        shape = (
            f"IF({order},AND(ABS({a3})/{a2}<{METALOG_FEASIBLE},"
            f"OR(ISNUMBER({upper}),1-2*({a2}+{a3}/2)>={MIN_TAIL_DECAY}),ISNUMBER({s})),FALSE)"
        )
        return (
            shape,
            "needs min < P10 < value (the P50) < P90 < max, not too lopsided for the metalog, "
            "and a finite sd",
        )

    def quantile_formula(
        self, cells: InputCells, u: str, value: str, sigma: str, lo: str, hi: str
    ) -> str:
        logit = f"LN({u}/(1-{u}))"
        return _metalog_x(cells, _metalog_m(cells, u, logit))


#: each distribution's formula twin, by kind (as core.distributions.DISTRIBUTIONS)
TWINS: dict[str, FormulaTwin] = {
    t.kind: t
    for t in (
        NormalFormulas(),
        LognormalFormulas(),
        TriangularFormulas(),
        PertFormulas(),
        QuantilesFormulas(),
    )
}


def _bound(spec: InputSpec, upper: bool) -> tuple[float | None, int]:
    """The input's lower (upper) bound and the CDF there when sigma is 0."""
    return (spec.upper, 1) if upper else (spec.lower, 0)


def _node_sum(cells: InputCells, term: str) -> str:
    """SUMPRODUCT of the metalog's weights and ``term`` (``{x}``: the quantile at each node)."""
    logit, p, weight = _nodes(L.INPUT_FIRST_ROW)
    x = _metalog_x(cells, _metalog_m(cells, p, logit))
    return f"SUMPRODUCT({volatile(weight)},{term.format(x=x)})"


def parameter_cells(
    spec: InputSpec, cells: InputCells, value: float, sigma: float, spread: Spread
) -> dict[str, tuple[str, float | str]]:
    """The parameter columns' formulas and values for this input (none for a normal)."""
    return TWINS[spread.kind].parameter_cells(spec, cells, value, sigma, spread)


def sigma_formula(cells: InputCells, spread: Spread) -> str | None:
    """The sigma of a stated distribution (its own standard deviation), else ``None``."""
    return TWINS[spread.kind].sigma_formula(cells)


def check_condition(spec: InputSpec, cells: InputCells, spread: Spread) -> tuple[str, str] | None:
    """A formula condition that holds when the distribution's numbers are consistent, and the
    rule in words (as the scenario states it); ``None`` for a normal."""
    return TWINS[spread.kind].check_condition(spec, cells)


def range_probability(
    spec: InputSpec, spread: Spread, value: str, sigma: str, cells: InputCells, upper: bool
) -> str | None:
    """The formula of the distribution's CDF at the input's lower (or upper) bound, as the
    truncation's ``lo`` (``hi``), over ``value`` and ``sigma``; ``None`` where it is the
    constant 0 (1): no bound there, or a distribution that lies inside the range."""
    return TWINS[spread.kind].range_probability(spec, value, sigma, cells, upper)


def quantile_formula(
    spread: Spread, cells: InputCells, u: str, value: str, sigma: str, lo: str, hi: str
) -> str:
    """The input's draw at uniform ``u`` (a cell, a range or an expression): its inverse CDF,
    the normal and the lognormal through the truncation band ``lo``-``hi``."""
    return TWINS[spread.kind].quantile_formula(cells, u, value, sigma, lo, hi)


def copula_formula(u: str, factor: str, rho: str) -> str:
    """The member's uniform moved with its group (core.draws.copula)."""
    return normal_cdf(f"SQRT({rho})*NORMSINV({factor})+SQRT(1-{rho})*NORMSINV({u})")
