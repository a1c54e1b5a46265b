"""What makes a formula one photocost never writes: a function that reaches outside the
workbook, runs code or builds references at run time, or a reference to another file or a DDE
source. Read first, before the workbook is loaded: :data:`SUSPECT` looks at every formula text
as the file streams by (its census), and :func:`forbidden` reads those it finds something in;
the reach audit and the cell audit both ask it.
"""

from __future__ import annotations

import re

from openpyxl.formula import Tokenizer
from openpyxl.formula.tokenizer import Token, TokenizerError

from ..formula_tree import FormulaSyntaxError, functions, parse, references

__all__ = ["FORBIDDEN_FUNCTIONS", "SUSPECT", "forbidden", "formula_refs"]

#: functions a cost model never needs and a tamperer might: they reach outside the workbook,
#: run code or build references at run time
FORBIDDEN_FUNCTIONS = frozenset(
    {"WEBSERVICE", "FILTERXML", "INDIRECT", "HYPERLINK", "CALL", "REGISTER.ID", "RTD", "INFO"}
)
_OUTSIDE = re.compile(r"\[[^\]]*\]|\|")  # [1]Sheet!A1 or [book.xlsx]..., and DDE's app|topic
#: what any formula :func:`forbidden` finds something in holds somewhere (it may be in a text,
#: or a name's part): a quick first look, read as the file streams by (its census) and before
#: a formula is parsed; one it finds nothing in needs no parse
SUSPECT = re.compile(
    r"[\[|]|(?<![A-Za-z0-9_])(?:"
    + "|".join(re.escape(name) for name in sorted(FORBIDDEN_FUNCTIONS))
    + r")(?![A-Za-z0-9_])",
    re.IGNORECASE,
)


def formula_refs(formula: str) -> list[str] | None:
    """The references a formula names, or None when it cannot be read at all."""
    try:
        items = Tokenizer(formula).items
    except (TokenizerError, IndexError):  # openpyxl's tokenizer on unbalanced input
        return None
    return [t.value.upper() for t in items if t.type == Token.OPERAND and t.subtype == Token.RANGE]


def forbidden(formula: str) -> str | None:
    """What makes a formula one photocost never writes: a function or an outside reference.

    Read once, as a tree; a formula that is no expression is read token by token for its
    references (a function call needs an expression)."""
    try:
        tree = parse(formula)
    except FormulaSyntaxError:
        tree = None
    named = references(tree) if tree is not None else formula_refs(formula) or ()
    outside = [ref for ref in named if _OUTSIDE.search(ref)]
    if outside:
        return f"a reference outside the workbook ({outside[0]})"
    called = functions(tree) if tree is not None else _called(formula)
    called &= FORBIDDEN_FUNCTIONS
    return f"{sorted(called)[0]}()" if called else None


def _called(formula: str) -> set[str]:
    """The functions a formula that is no expression names, token by token (without any
    prefix): a program may still run what our parser refuses (an unprefixed NORM.S.INV)."""
    try:
        items = Tokenizer(formula if formula.startswith("=") else "=" + formula).items
    except (TokenizerError, IndexError):
        return set()
    names = (t.value.rstrip("(").upper() for t in items if t.type == Token.FUNC)
    return {n.removeprefix("_XLFN.").removeprefix("_XLWS.") for n in names if n}
