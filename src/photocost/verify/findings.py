"""What verification reports: findings (one thing wrong, at its cell) and a file's report."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

__all__ = ["COSMETIC", "KINDS", "Finding", "FindingKind", "Report", "kinds_table", "stopping"]


class FindingKind(str):
    """A kind of finding: its name (the string itself, as JSON and reports spell it), the words
    a finding's message uses, the longer words of the docs' table, whether it is cosmetic (the
    numbers hold, but something can hide them), and, when it stops the numbers check, why."""

    words: str
    doc: str
    cosmetic: bool
    stops: str | None

    def __new__(
        cls,
        name: str,
        words: str,
        doc: str | None = None,
        cosmetic: bool = False,
        stops: str | None = None,
    ) -> FindingKind:
        kind = super().__new__(cls, name)
        kind.words, kind.doc, kind.cosmetic, kind.stops = words, doc or words, cosmetic, stops
        return kind


_LAYOUT = "the workbook's layout has changed"
_OUTSIDE = "a formula or a link reaches outside the workbook, and recomputing it would follow it"

#: every kind, in the order of the docs' table; a kind that stops the numbers check says why
#: (the first such kind a file has is the reason given)
_ALL = (
    FindingKind(
        "sheet-missing",
        "a sheet is renamed or missing",
        "a sheet was renamed or deleted",
        stops=_LAYOUT,
    ),
    FindingKind("cells-moved", "rows were inserted or deleted, so cells moved", stops=_LAYOUT),
    FindingKind(
        "other-generator",
        "the file was built by another version of photocost, whose layout or formulas differ: "
        "the findings after this one may be that difference, not edits (photocost build --from "
        "FILE rebuilds it under this version from its inputs)",
        "the About sheet's generator cell names another layout and formula table than this "
        "photocost's (a file built by another version, or the cell edited): named first, as "
        "what the findings after it may be; every cell is still audited",
    ),
    FindingKind("sheet-added", "a sheet was added"),
    FindingKind("formula-constant", "a formula was replaced by a constant"),
    FindingKind(
        "formula-changed",
        "a formula's coefficient or operator changed",
        "a coefficient or operator changed (`=7500*SD*AE`)",
    ),
    FindingKind(
        "formula-retargeted",
        "a formula points at other cells",
        "a formula points at other cells or names",
    ),
    FindingKind("formula-as-text", "a formula was replaced by text that reads like it"),
    FindingKind(
        "formula-forbidden",
        "a formula reaches outside the workbook or builds references",
        "a formula calls WEBSERVICE, INDIRECT, HYPERLINK, ... or reaches another file (`[1]`, DDE)",
        stops=_OUTSIDE,
    ),
    FindingKind(
        "external-link",
        "the file links to or fetches from outside the workbook",
        "the file holds links to other workbooks or data connections",
        stops=_OUTSIDE,
    ),
    FindingKind(
        "unknown-content",
        "the file holds a part, an element or an attribute no workbook of ours holds",
        "a part of the file, or an element or attribute of any of its XML parts (sheets, "
        "workbook, styles, shared strings, theme, drawings, charts, document properties, "
        "content types, relationships), neither the generator nor an honest save writes "
        "(named)",
        stops="the file holds content verify does not know, and what recomputing it would do "
        "is not known either",
    ),
    FindingKind(
        "macro-content",
        "the file holds macro, ActiveX or OLE content",
        "macro, ActiveX or embedded OLE content, found by content type or by its bytes",
        stops="the file holds code, and recomputing it is not safe",
    ),
    FindingKind("cell-added", "a cell the generator leaves empty holds something"),
    FindingKind(
        "cell-twice",
        "a cell is written twice in its sheet",
        "a cell is written twice in its sheet's XML (by address, or where its position puts "
        "it): LibreOffice and openpyxl read the last copy, Excel may read the other or repair "
        "the file; whichever comes first, the file is not what any one program shows",
    ),
    FindingKind("name-missing", "a defined name is deleted"),
    FindingKind(
        "name-twice",
        "a defined name is defined twice",
        "a defined name is defined twice in one scope (programs read different ones)",
    ),
    FindingKind("name-retargeted", "a defined name points at another cell"),
    FindingKind(
        "name-added",
        "a defined name was added (at workbook or sheet scope)",
        "a defined name was added (a sheet-scope name shadows the workbook's)",
    ),
    FindingKind("label-changed", "a label or fixed value changed"),
    FindingKind("input-text", "an input cell holds text or is empty"),
    FindingKind("input-formula", "an input cell holds a formula"),
    FindingKind("input-range", "an input is outside its valid range"),
    FindingKind(
        "input-rule",
        "the inputs break a rule between them",
        "the inputs break a rule that holds between them (the block's length × width is not "
        "the area A): the rule the command line refuses the same inputs by, at the block's "
        "first cell",
    ),
    FindingKind(
        "workbook-settings",
        "a workbook setting changes what its formulas compute or its dates show",
        "the 1904 date system (a dated bid shows four years on) or precision as displayed",
    ),
    FindingKind(
        "array-changed",
        "a formula's array range differs from the generator's",
        "a plain formula made an array over its neighbours, or an array's range changed",
    ),
    FindingKind(
        "protection-changed",
        "a cell's protection or the sheet's differs from the generator's",
        "a formula cell unlocked or a cell hidden, or a sheet protection flag changed (formatting "
        "or deleting rows allowed)",
    ),
    FindingKind(
        "validation-changed",
        "a data validation admits other values than the generator's",
        "a cell's data validation was changed: another type, operator, bound or list, or an "
        "error that warns or stays silent instead of refusing",
    ),
    FindingKind("calc-manual", "calculation is set to manual"),
    FindingKind(
        "trials-changed",
        "the trial count disagrees with the Trials sheet's rows",
        "the Risk sheet's trial count is not the Trials sheet's",
    ),
    FindingKind(
        "presentation",
        "a presentation change that can hide a result",
        "a presentation change that can hide a result (hidden, narrower or lower rows and "
        "columns; a number format not the generator's in any of its sections, its spelling "
        'aside (LibreOffice\'s `\\$` for `"$"`), or one that hides a value (an editable '
        "fraction shown as `0%` or `0.00%`, as typing "
        '"15%" into it may make it in Excel, shows its own value and is not one; a cell the '
        "generator leaves General may take one of its formats showing the same number, as "
        "LibreOffice formats a formula's cell); text the "
        "background's colour or near it, its colours "
        "resolved through the file's own palette and theme with their tints, too small to "
        "read or in a typeface of symbols; a text made rich, its runs of their own format; the "
        "print area, header or footer changed; a "
        "chart drawn otherwise: a series' cells, line, fill, marker or data labels, an "
        "axis's orientation, bounds, format, labels or units, the legend, the chart's title, "
        "its place or its size): a warning, which fails verification unless "
        "`--allow-cosmetic` is given",
        cosmetic=True,
    ),
    FindingKind(
        "stale-values",
        "values saved in the file disagree with a recomputation",
        "values saved by Excel or LibreOffice (what a preview shows) disagree with a "
        "recomputation, on any sheet, the Trials sheet's every trial included, at the file's "
        "own seed and percentile: numbers (each within 1e-6 of itself, 1e-5 near zero; a "
        "partial and what is made of it within 1e-4), texts "
        "(the bid in words, a check's verdict) and their type, and the points a chart cached; "
        "stale, or forged",
    ),
    FindingKind(
        "unpriced",
        "the bid cannot be priced at its percentile",
        "the file's inputs are valid but the bid's percentile falls among the trials the model "
        "cannot price (fewer than one monument fits the day): the workbook shows #N/A for the "
        "bid, and its numbers are not compared",
    ),
    FindingKind(
        "refused-consequences",
        "values that follow from a refused input differ from the generator's",
        "an input, the block or a group holds a value its rule refuses (a finding at its "
        "cell, first): the numbers are compared at the file's valid inputs with the "
        "generator's value in its place, and the saved and recomputed values that follow "
        "from it, which differ, are counted in one finding",
    ),
    FindingKind(
        "number-syntax",
        "a saved number is not written as Excel writes numbers",
        "a cell's saved number is not in the syntax Excel, LibreOffice and Gnumeric write "
        "(digits grouped with `_`, full-width or other digits, `inf`, empty): each program "
        "reads it its own way (`1_8_8_5_7_2.0` is 188,572 to Python and $1.00 in LibreOffice)",
    ),
    FindingKind(
        "numbers",
        "a recomputed output disagrees with the reference model",
        "a recomputed output differs from the reference model by more than 1e-9",
    ),
)

#: each kind by its name
KINDS: dict[str, FindingKind] = {kind: kind for kind in _ALL}

#: the kinds that are warnings: the numbers hold, but something can hide them
COSMETIC = frozenset(kind for kind in _ALL if kind.cosmetic)


def stopping(findings: Iterable[Finding]) -> str | None:
    """Why the numbers are not checked, when a finding's kind stops them: the first such kind
    of the table's order that the findings hold."""
    found = {f.kind for f in findings}
    return next((kind.stops for kind in _ALL if kind.stops and kind in found), None)


def kinds_table() -> str:
    """The docs' table of the finding kinds (docs/verify.md), made from the registry."""
    rows = ["| kind | what it means |", "|---|---|"]
    rows += [f"| `{kind}` | {kind.doc} |" for kind in _ALL]
    return "\n".join(rows)


@dataclass(frozen=True)
class Finding:
    """One thing wrong: its kind, where, which equation or input, what was expected and found."""

    kind: FindingKind
    sheet: str
    cell: str
    what: str
    expected: Any
    found: Any

    def __post_init__(self) -> None:
        if self.kind not in KINDS:  # a name no kind has: a bug at the emit site, said at once
            raise ValueError(f"{self.kind!r} is not a finding kind")
        object.__setattr__(self, "kind", KINDS[self.kind])  # its object, given by name

    @property
    def message(self) -> str:
        where = f"{self.sheet}!{self.cell}" if self.cell else self.sheet
        return (
            f"{where}: {self.kind.words} ({self.what}): expected {_show(self.expected)}, "
            f"found {_show(self.found)}"
        )

    def to_json(self) -> dict[str, Any]:
        return {
            "kind": str(self.kind),
            "sheet": self.sheet,
            "cell": self.cell,
            "what": self.what,
            "expected": _jsonable(self.expected),
            "found": _jsonable(self.found),
            "message": self.message,
        }


def _show(value: Any) -> str:
    if value is None:
        return "(empty)"
    if isinstance(value, float):
        return f"{value:.10g}"
    return repr(value) if isinstance(value, str) else str(value)


def _jsonable(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value if isinstance(value, (str, int, float, bool, type(None))) else str(value)


@dataclass
class Report:
    """What verifying one file found."""

    path: str
    findings: list[Finding] = field(default_factory=list)
    differences: dict[str, float] = field(default_factory=dict)  # output → largest rel diff
    engines: tuple[str, ...] = ()
    refused: str | None = None  # why the file was not read at all
    notes: list[str] = field(default_factory=list)
    allow_cosmetic: bool = False  # presentation findings are reported but do not fail

    @property
    def status(self) -> int:
        """0 all holds, 1 findings, 2 the file was refused or unreadable."""
        if self.refused:
            return 2
        failing = [f for f in self.findings if not (self.allow_cosmetic and f.kind.cosmetic)]
        return 1 if failing else 0

    @property
    def largest_difference(self) -> float:
        return max(self.differences.values(), default=0.0)

    def to_json(self) -> dict[str, Any]:
        return {
            "file": self.path,
            "status": ("ok", "findings", "refused")[self.status],
            "refused": self.refused,
            "engines": list(self.engines),
            "findings": [f.to_json() for f in self.findings],
            "largest_relative_difference": {k: _jsonable(v) for k, v in self.differences.items()},
            "notes": self.notes,
        }
