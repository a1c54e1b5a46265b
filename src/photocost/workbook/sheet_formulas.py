"""Formula helpers more than one sheet writes with: a table formula retargeted from names to
cells, a rank that breaks ties the same way in every engine, the HDR uniform and the standard
normal distribution (issue 44: formula helpers live in the formula modules, so that no sheet
module imports another)."""

from __future__ import annotations

import functools

from openpyxl.formula.tokenizer import Token, Tokenizer

__all__ = ["HDR", "NORMAL_CDF", "hdr_formula", "normal_cdf", "rank_formula", "retarget"]

#: the HDR generator (SIPmath 3.0) as a formula: {t} trial, {v} variable, {e} entity (the seed)
HDR = (
    "(MOD((MOD(MOD(999999999999989,MOD({t}*2499997+{v}*1800451+{e}*2000371,7450589)*4658"
    "+7450581)*383,99991)*7440893+MOD(MOD(999999999999989,MOD({t}*2246527+{v}*2399993"
    "+{e}*2100869,7450987)*7580+7560584)*17669,7440893))*1343,4294967296)+0.5)/4294967296"
)


#: the standard normal distribution function: NORMDIST with its mean, sd and cumulative flag,
#: not NORMSDIST(x), which HyperFormula takes only with a flag Excel 2010's does not have
#: (issue 45); every engine computes the two alike (tests/engine_probes.py)
NORMAL_CDF = "NORMDIST({x},0,1,TRUE())"


def normal_cdf(x: str) -> str:
    """Φ(``x``), the standard normal distribution function of the expression ``x``."""
    return NORMAL_CDF.format(x=x)


def hdr_formula(trial: str, variable: int, seed: str) -> str:
    """The HDR uniform of ``trial`` (a cell or range), input ``variable``, entity ``seed``."""
    return HDR.format(t=trial, v=variable, e=seed)


def retarget(formula: str, cells: dict[str, str]) -> str:
    """``formula`` with every defined name in ``cells`` replaced by its cell reference."""
    return "=" + "".join(cells.get(text, text) if name else text for text, name in _tokens(formula))


@functools.cache
def _tokens(formula: str) -> tuple[tuple[str, bool], ...]:
    """The formula's tokens, each with whether it is a reference (a name or a cell): a table
    formula is read once, not once for each of its 111 copies."""
    return tuple(
        (token.value, token.type == Token.OPERAND and token.subtype == Token.RANGE)
        for token in Tokenizer("=" + formula).items
    )


def rank_formula(values: str, first: str, mine: str, tolerance: float) -> str:
    """The rank formula of the cell ``mine`` among ``values`` (from ``first``), largest first:
    the values more than ``tolerance`` larger, plus those within it from ``first`` down to
    ``mine`` (a tie goes in input order, whatever the last bit of each engine's arithmetic).
    Differences, not ROUND or ABS of a range: every engine evaluates them element by element
    inside SUMPRODUCT (Gnumeric does not for a function of a range)."""
    near, tol = f"{first}:{mine}", f"{tolerance:.15f}".rstrip("0")  # written out, as Excel does
    return (
        f"=SUMPRODUCT(({values}-{mine}>{tol})*1)"
        f"+SUMPRODUCT(({near}-{mine}<={tol})*({mine}-{near}<={tol}))"
    )
