"""Workbooks from elsewhere are untrusted: look before parsing.

A workbook is a zip of XML parts. Before openpyxl or ``formulas`` parse one, it is read once
into memory (the file itself is never opened for writing) and checked: its size, that it is a
zip at all, how many entries it has and how large they claim and turn out to be, that no entry
expands suspiciously (a zip bomb), that no XML part declares a DTD (entity bombs need one, and
OOXML never has one), and that it carries no macros. The check's own pass over each part goes
straight to expat with what defusedxml forbids forbidden (a DTD, an entity's declaration, an
external entity); openpyxl's parse then goes through defusedxml.
"""

from __future__ import annotations

import io
import re
import stat
import zipfile
import zlib
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple
from xml.parsers import expat

from defusedxml import DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden

from ..core.errors import LocatedError
from .plain_cells import MAIN_VALUE, PlainCells, Trimmed

__all__ = [
    "EXCEL_NUMBER",
    "MAX_CELLS",
    "MAX_ENTRIES",
    "MAX_FILE_BYTES",
    "MAX_FORMULAS",
    "MAX_UNPACKED_BYTES",
    "Census",
    "FormulaText",
    "WorkbookRefused",
    "inspect_untrusted",
    "read_limited",
    "read_untrusted",
]


class WorkbookRefused(LocatedError, ValueError):
    """A file that is not read: not a workbook, too large, hostile, or macro-enabled."""

    template = "{where}: refused: {reason}"


MAX_FILE_BYTES = 50_000_000  # a photocost workbook is about 60 kB
MAX_ENTRIES = 2_000
MAX_UNPACKED_BYTES = 200_000_000
MAX_RATIO = 200  # uncompressed / compressed, for entries over RATIO_FLOOR bytes
RATIO_FLOOR = 1_000_000
_MACRO_PARTS = ("xl/vbaproject.bin", "xl/vbaprojectsignature.bin")
_MACRO_TYPE = "macroenabled"


#: bounds no photocost workbook comes near (the Trials sheet at 100,000 trials: 100,011 rows,
#: 109 columns), checked in the XML before anything builds cells from it
MAX_ROWS = 110_000
MAX_COLUMNS = 256
MAX_SHEETS = 100
MAX_STRINGS = 200_000
MAX_FORMULA = 8_192  # Excel's own limit on a formula's length
#: the cells a reader materialises, in every sheet together, and the formulas among them: what
#: bounds verify's time (openpyxl reads each cell twice, the audit reads it and parses each
#: formula). The generator writes 8,603 cells at 1,000 trials and about 107,600 at 100,000 (an array
#: formula keeps one cell a column, the trials' numbers one each), 5,720 of them formulas;
#: LibreOffice writes every trial cell, 121,684 at 1,000 trials for the default job and
#: 147,298 for a calibrated one by airborne GPS (two columns for each of its 7 inputs and the
#: firm's factors): its saves verify up to about 1,300 trials, or 1,050 for the largest jobs
MAX_CELLS = 160_000
MAX_FORMULAS = 12_000
_BINARY = (".png", ".jpeg", ".jpg", ".gif", ".emf", ".wmf", ".bin", ".tif", ".tiff", ".bmp")
_CELL = re.compile(r"\$?([A-Za-z]{1,3})\$?([0-9]{1,7})")
#: a range of one cell or two, nothing else
_RANGE = re.compile(f"{_CELL.pattern}(?::{_CELL.pattern})?")


def _column(letters: str) -> int:
    number = 0
    for ch in letters.upper():
        number = number * 26 + ord(ch) - 64
    return number


def _beyond(ref: str) -> bool:
    """Whether a cell reference or range lies outside MAX_ROWS × MAX_COLUMNS."""
    return any(int(row) > MAX_ROWS or _column(col) > MAX_COLUMNS for col, row in _CELL.findall(ref))


def _check_element(tag: str, element: Any, part: str, counts: dict[str, int]) -> str | None:
    """Why one element makes the file unreadable within bounds, if it does."""
    if tag in ("c", "dimension"):
        ref = element.get("r") or element.get("ref") or ""
        if _beyond(ref):
            return f"{part} has a cell at {ref}, beyond {MAX_ROWS:,} rows or {MAX_COLUMNS} columns"
    elif tag in ("si", "sheet"):
        counts[tag] = counts.get(tag, 0) + 1
        limit = MAX_STRINGS if tag == "si" else MAX_SHEETS
        if counts[tag] > limit:
            what = "shared strings" if tag == "si" else "sheets"
            return f"{part} has more than {limit:,} {what}"
    return None


#: the elements whose text is a formula, in any namespace: a cell's (and a chart's series',
#: an x14 rule's ``xm:f``), a defined name's, a conditional format's and a validation's
FORMULA_TEXTS = frozenset({"f", "definedName", "formula", "formula1", "formula2"})


class FormulaText(NamedTuple):
    """A formula's text as the file holds it, and where: its part, its element's local tag,
    the cell of a sheet's cell formula, or the name a defined name defines."""

    part: str
    tag: str
    cell: tuple[int, int] | None
    name: str | None
    text: str


#: a number as Excel, LibreOffice and Gnumeric write one in a cell's ``<v>``: ASCII digits, a
#: point, an exponent (Python's ``float`` also takes "1_000", full-width digits and "inf")
EXCEL_NUMBER = re.compile(r"-?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?\Z", re.ASCII)


@dataclass
class Census:
    """What a checked file holds that decides what reading and recomputing it costs."""

    #: the cells the sheets write, each where a reader puts it (implicit positions included)
    cells: int = 0
    #: the formulas they write (one an array formula's range, one each of a shared formula's)
    formulas: int = 0
    #: the cells an engine recomputing it fills beyond the written ones: the array formulas'
    #: ranges (LibreOffice and ``formulas`` fill each cell of them)
    arrays: int = 0
    #: the cells the merged ranges and hyperlinks cover, which a reader makes cells for
    ranged: int = 0
    #: the cells each part writes (of ``cells``), by part name
    part_cells: dict[str, int] = field(default_factory=dict)

    #: each XML part's elements, by qualified tag (``{namespace}local``)
    elements: dict[str, set[str]] = field(default_factory=dict)
    #: each XML part's elements outside any extension (``<ext uri>``: what is inside one is a
    #: program's own, allowed or refused by the extension's URI)
    outside: dict[str, set[str]] = field(default_factory=dict)
    #: each XML part's attributes, by element: (qualified tag, qualified attribute)
    attributes: dict[str, set[tuple[str, str]]] = field(default_factory=dict)
    #: each sheet part's formula cells and what they save: (row, column) → (their type, the
    #: saved text, None for none), as read; what a preview shows of a formula
    formula_values: dict[str, dict[tuple[int, int], tuple[str | None, str | None]]] = field(
        default_factory=dict
    )
    #: each sheet cell saving a number that is not in Excel's syntax (:data:`EXCEL_NUMBER`):
    #: (part, row, column, the saved text); Python, LibreOffice and Excel read such a text
    #: each their own way ("1_8_8" is 188 to Python, 1 to LibreOffice)
    malformed_numbers: list[tuple[str, int, int, str]] = field(default_factory=list)
    #: each sheet cell written twice (by address, or where its position puts it): (part, row,
    #: column); LibreOffice reads the last copy, Excel may read another or repair the file
    cells_twice: list[tuple[str, int, int]] = field(default_factory=list)
    #: the values of the watched attributes (see :func:`inspect_untrusted`): (part, element's
    #: local tag, attribute, value)
    values: set[tuple[str, str, str, str]] = field(default_factory=set)
    #: every formula text, anywhere in the package, that the ``suspect`` pattern finds
    #: something in (see :func:`inspect_untrusted`)
    suspects: list[FormulaText] = field(default_factory=list)
    #: each large sheet part without its plain number cells, and those cells (read here, not
    #: parsed again: :mod:`.plain_cells`), by part name
    trimmed: dict[str, Trimmed] = field(default_factory=dict)

    @property
    def computed(self) -> int:
        """The cells an engine recomputing the file makes."""
        return self.cells + self.arrays


@dataclass(frozen=True)
class Checked:
    """A workbook's bytes that passed every check, with its census."""

    data: bytes
    census: Census


class _Arrays:
    """The array formulas of one sheet part, as its stream goes by: how many cells their ranges
    fill beyond what the part writes (LibreOffice writes each; the generator only the first)."""

    def __init__(self) -> None:
        self.spans: dict[int, list[tuple[int, int]]] = {}  # column → (first, last) row
        self.extra = 0

    def formula(self, element: Any) -> None:
        """An ``<f>`` element: an array formula's range fills all but its first cell."""
        if element.get("t") != "array":
            return
        found = [_CELL.fullmatch(end) for end in (element.get("ref") or "").split(":")]
        if len(found) != 2 or not all(found):
            return
        (c1, r1), (c2, r2) = ((_column(m.group(1)), int(m.group(2))) for m in found if m)
        if c1 > c2 or r1 > r2 or c2 > MAX_COLUMNS or r2 > MAX_ROWS:
            return  # no reader fills it (and one beyond the bounds is refused as a cell)
        self.extra += (c2 - c1 + 1) * (r2 - r1 + 1) - 1
        for column in range(c1, c2 + 1):
            self.spans.setdefault(column, []).append((r1, r2))

    def written(self, row: int, column: int) -> None:
        """A cell the part writes: one the arrays no longer add, when they cover it."""
        for first, last in self.spans.get(column, ()):
            if first <= row <= last:
                self.extra -= 1
                return


class _Position:
    """Where a reader puts the row or cell that follows: a ``<row>`` or ``<c>`` without an
    ``r`` attribute goes one after the one before it (openpyxl and Excel both read them so),
    so the limits hold for the positions a reader materialises, not only the written ones."""

    def __init__(self) -> None:
        self.row = self.column = 0
        self.addressed = False  # the last cell's ``r`` a well-formed address, checked here
        self.columns: dict[str, int] = {}  # letters → column number, as met

    def start(self, tag: str, element: Any) -> str | None:
        """The position the element takes, as a reference, when it is beyond the limits."""
        if tag == "row":
            given = element.get("r")
            self.row = int(given) if given and given.isdigit() else self.row + 1
            self.column = 0
            return f"row {self.row:,}" if self.row > MAX_ROWS else None
        if tag == "c":
            ref = element.get("r") or ""
            found = _CELL.fullmatch(ref)
            self.addressed = found is not None
            if found:
                letters, digits = found.groups()
                column = self.columns.get(letters)
                if column is None:
                    column = self.columns[letters] = _column(letters)
                self.column, self.row = column, int(digits)
            else:
                self.column += 1
            if self.row > MAX_ROWS or self.column > MAX_COLUMNS:
                return f"row {self.row:,}, column {self.column:,}"
        return None


def _repeated(names: Iterable[str]) -> str | None:
    """The first name met a second time (a zip's names compare without case, as Excel's)."""
    seen: set[str] = set()
    for name in names:
        if name.lower() in seen:
            return name
        seen.add(name.lower())
    return None


#: the elements the checker places, bounds or counts (the rest are only recorded)
_COUNTED = frozenset({"c", "row", "f", "dimension", "si", "sheet"})
#: the elements over whose range a reader makes cells after it has read the cells
_RANGED = frozenset({"mergeCell", "hyperlink"})
#: the parts whose root's children each occur once (ECMA-376 CT_Worksheet, CT_Workbook,
#: CT_Stylesheet), but for the few the schema repeats: a second <mergeCells> or <definedNames>
#: is read by one program and ignored by another (openpyxl keeps one, LibreOffice both)
_ONCE = (
    ("xl/worksheets/sheet", frozenset({"cols", "conditionalFormatting"})),
    ("xl/workbook.xml", frozenset({"fileRecoveryPr"})),
    ("xl/styles.xml", frozenset()),
)


class _Checker:
    """The target of one XML part's parser: each element checked as it starts (no tree is
    built, so a large sheet costs no memory), its cells counted into the census."""

    def __init__(
        self,
        part: str,
        path: str,
        census: Census,
        watch: frozenset[tuple[str, str]],
        suspect: re.Pattern[str] | None,
        in_attributes: bool = False,
    ) -> None:
        self.part, self.path, self.census, self.watch = part, path, census, watch
        self.suspect = suspect
        self.in_attributes = in_attributes and suspect is not None
        self.text: list[str] | None = None  # a formula's text so far (FORMULA_TEXTS)
        self.named: str | None = None  # the name a defined name being read defines
        self.watched = {tag for tag, _ in watch}  # a cell's attributes are not read one by one
        self.shapes: set[tuple[str, ...]] = set()  # (tag, its attributes' names), as met
        self.counts: dict[str, int] = {}
        self.position = _Position()
        self.arrays = _Arrays()
        self.placed: set[tuple[int, int]] = set()  # the sheet's cells, where a reader puts them
        self.cells_before = census.cells
        self.formula: int | None = None  # the length so far of an <f> being read
        self.depth = 0  # of the element being read
        self.extension: int | None = None  # the depth of the extension being read, if any
        self.outside: set[str] = set()  # the elements met outside any extension
        # the cell being read in a sheet part: (row, column, type), whether it has a formula,
        # and its saved value's text so far (None outside a <v>)
        self.sheet = part.startswith("xl/worksheets/")
        self.cell: tuple[int, int, str | None] | None = None
        self.has_formula = False
        self.value: list[str] | None = None
        self.saved: str | None = None
        self.inside, self.odd = 0, False  # the cell's child elements; any but a main <v>
        self.plain = PlainCells() if self.sheet else None
        self.quiet: dict[str, str] = {}  # qualified name → local name, of quiet elements
        self.children: set[str] = set()  # the root's children met, in a part of _ONCE
        self.repeatable = next(
            (tags for prefix, tags in _ONCE if part.startswith(prefix) and part.endswith(".xml")),
            None,
        )
        self.where: Any = None  # the parser, whose byte index the plain cells are cut at

    def refuse(self, reason: str) -> None:
        raise WorkbookRefused(self.path, reason)

    def start(self, qualified: str, attrib: dict[str, str]) -> None:
        """An element starts: its name as expat gives it (``namespace}local``: made
        ``{namespace}local`` for the census once per distinct name, at :meth:`close`)."""
        self.depth += 1
        if self.depth == 2 and self.repeatable is not None:
            self._child_of_root(qualified)
        self.shapes.add((qualified, *attrib))  # few distinct ones: a cell has r, s and t
        if self.extension is None:
            self.outside.add(qualified)
        if self.cell is not None:  # in a sheet's cell: is it one main <v> and nothing else?
            self.inside += 1
            if qualified != MAIN_VALUE:
                self.odd = True
        tag = self.quiet.get(qualified)
        if tag is not None:  # most elements (a cell's <v>): nothing to check but the above
            if tag == "v" and self.cell is not None:
                self.value = []
            return
        tag = qualified.rpartition("}")[2]
        if self.extension is None and tag == "ext" and "uri" in attrib:
            self.extension = self.depth
        if tag in self.watched:
            for name, value in attrib.items():
                if (tag, name) in self.watch:
                    self.census.values.add((self.part, tag, name, value))
        if self.suspect is not None and tag in FORMULA_TEXTS:
            self.text, self.named = [], attrib.get("name")
        if self.in_attributes:
            self._suspect_attributes(tag, attrib)
        if tag not in _COUNTED:
            if tag in _RANGED:
                self._ranged(qualified, attrib.get("ref", ""))
            elif self._is_quiet(tag):
                self.quiet[qualified] = tag
            if tag == "v" and self.cell is not None:
                self.value = []
            return
        self._counted(tag, qualified, attrib)

    def _counted(self, tag: str, qualified: str, attrib: dict[str, str]) -> None:
        """An element the checker places, bounds or counts (:data:`_COUNTED`) starts."""
        plain = self.plain
        beyond = self.position.start(tag, attrib)
        if beyond is not None:
            self.refuse(
                f"{self.part} has a cell at {beyond} (where its position puts it), beyond "
                f"{MAX_ROWS:,} rows or {MAX_COLUMNS} columns"
            )
        # a cell at a well-formed address is placed and bounded above; any other ``r`` is read
        # for what a reader might make of it
        if tag != "c" or not self.position.addressed:
            reason = _check_element(tag, attrib, self.part, self.counts)
            if reason is not None:
                self.refuse(reason)
        census = self.census
        if tag == "c":
            census.cells += 1
            self.arrays.written(self.position.row, self.position.column)
            at = (self.position.row, self.position.column)
            if self.sheet and at in self.placed:
                census.cells_twice.append((self.part, *at))
            self.placed.add(at)
            if self.sheet:
                self.cell = (self.position.row, self.position.column, attrib.get("t"))
                self.has_formula, self.saved = False, None
                self.inside, self.odd = 0, False
            if plain is not None:
                placed = at if self.position.addressed else None
                plain.starts(qualified, attrib, placed, self.depth, self.where.CurrentByteIndex)
            if census.cells > MAX_CELLS:
                self.refuse(
                    f"too large: its sheets hold more than {MAX_CELLS:,} cells, the limit of "
                    "what is verified (a LibreOffice save writes every trial cell: rebuild it "
                    "with fewer trials, or verify the generator's own file)"
                )
        elif tag == "f":
            census.formulas += 1
            self.has_formula = True
            self.arrays.formula(attrib)
            self.formula = 0
            if census.formulas > MAX_FORMULAS:
                self.refuse(
                    f"too large: its sheets hold more than {MAX_FORMULAS:,} formulas, the limit "
                    "of what is verified (the generator writes about 6,000)"
                )
        elif tag == "row" and plain is not None:
            plain.row(qualified, self.depth)

    def _child_of_root(self, qualified: str) -> None:
        """A child of the part's root: each once, but for those the schema repeats."""
        tag = qualified.rpartition("}")[2]
        if qualified in self.children and tag not in self.repeatable:
            self.refuse(
                f"{self.part} has two <{tag}> elements (programs read different ones: "
                "openpyxl one, LibreOffice both)"
            )
        self.children.add(qualified)

    def _ranged(self, qualified: str, ref: str) -> None:
        """A merged range or a hyperlink: a reader makes a cell for each cell of its range,
        so their ranges together are bounded as the cells are (a merge over a whole sheet
        would make 17 billion)."""
        ends = _CELL.findall(ref)
        if len(ends) == 2:
            (c1, r1), (c2, r2) = ends
            area = (abs(int(r2) - int(r1)) + 1) * (abs(_column(c2) - _column(c1)) + 1)
            self.census.ranged += area
            if self.census.ranged > MAX_CELLS:
                self.refuse(
                    f"{self.part} has merged ranges or hyperlinks over more than {MAX_CELLS:,} "
                    f"cells ({ref} among them), the limit of what is verified"
                )
        if self.plain is not None:
            # the range's ends, for the plain cells, when the ref is one or two cells only
            rows = columns = None
            if _RANGE.fullmatch(ref):
                (c1, r1), (c2, r2) = ends if len(ends) == 2 else ends * 2
                rows = tuple(sorted((int(r1), int(r2))))
                columns = tuple(sorted((_column(c1), _column(c2))))
            self.plain.range(qualified, rows, columns)

    def _is_quiet(self, tag: str) -> bool:
        """Whether an element of this local name has nothing but its name and attributes'
        names recorded when it starts (and its text when it is a cell's value)."""
        return not (
            tag in self.watched
            or tag == "ext"
            or self.in_attributes
            or (self.suspect is not None and tag in FORMULA_TEXTS)
        )

    def data(self, text: str) -> None:
        if self.text is not None:
            self.text.append(text)
        if self.value is not None:
            self.value.append(text)
        if self.formula is not None:
            self.formula += len(text)
            if self.formula > MAX_FORMULA:
                self.refuse(f"{self.part} has a formula longer than {MAX_FORMULA:,} characters")

    def end(self, qualified: str) -> None:
        tag = qualified.rpartition("}")[2]
        if self.text is not None and tag in FORMULA_TEXTS:
            self._suspect(tag, "".join(self.text))
            self.text = None
        if tag == "f":
            self.formula = None
        elif tag == "v" and self.value is not None:
            self.saved, self.value = "".join(self.value), None
        elif tag == "c" and self.cell is not None:
            row, column, kind = self.cell
            if self.has_formula:
                values = self.census.formula_values.setdefault(self.part, {})
                values[(row, column)] = (kind, self.saved)
            saved = (self.saved or "").strip()  # empty: no value saved, not a number misspelt
            number = kind in (None, "n") and bool(saved)
            if number and not EXCEL_NUMBER.match(saved):
                self.census.malformed_numbers.append((self.part, row, column, saved))
                number = False
            self.cell = None
            if self.plain is not None:
                # a number as Excel writes it, nothing around it: what openpyxl reads alike
                plain_number = saved if number and saved == self.saved else None
                only_value = self.inside == 1 and not self.odd
                self.plain.ends(plain_number, only_value, self.where.CurrentByteIndex)
        elif tag == "row" and self.plain is not None:
            self.plain.row_ends()
        if self.depth == self.extension:
            self.extension = None
        self.depth -= 1

    def _suspect(self, tag: str, text: str) -> None:
        """Record a formula's text when the suspect pattern finds something in it."""
        assert self.suspect is not None
        if self.suspect.search(text):
            cell = self.cell[:2] if tag == "f" and self.cell is not None else None
            self.census.suspects.append(FormulaText(self.part, tag, cell, self.named, text))

    def _suspect_attributes(self, tag: str, attrib: dict[str, str]) -> None:
        """Record the element (as ``<tag``) and each attribute (as ``local=value``) the suspect
        pattern finds something in: where OpenDocument keeps its formulas and links."""
        assert self.suspect is not None
        shown = [f"<{tag}"] + [f"{k.rpartition('}')[2]}={v}" for k, v in attrib.items()]
        for text in shown:
            if self.suspect.search(text):
                self.census.suspects.append(FormulaText(self.part, tag, None, None, text))

    def close(self) -> None:
        self.census.part_cells[self.part] = self.census.cells - self.cells_before
        self.census.arrays += self.arrays.extra
        elements = self.census.elements.setdefault(self.part, set())
        attributes = self.census.attributes.setdefault(self.part, set())
        self.census.outside.setdefault(self.part, set()).update(map(_braced, self.outside))
        for tag, *names in self.shapes:
            elements.add(_braced(tag))
            attributes.update((_braced(tag), _braced(name)) for name in names)


def _braced(name: str) -> str:
    """A name as expat gives it with namespaces (``namespace}local``) as ElementTree and the
    census spell it (``{namespace}local``); a name without a namespace as it is."""
    return "{" + name if "}" in name else name


def _no_dtd(name: str, sysid: str | None, pubid: str | None, internal: bool) -> None:
    raise DTDForbidden(name, sysid, pubid)


def _no_entity(name: str, *rest: Any) -> None:
    raise EntitiesForbidden(name, None, None, None, None, None)


def _no_external(context: str, base: str | None, sysid: str | None, pubid: str | None) -> None:
    raise ExternalReferenceForbidden(context, base, sysid, pubid)


def _parser(checker: _Checker) -> Any:
    """An expat parser feeding ``checker``, with what defusedxml forbids forbidden: a DTD,
    an entity's declaration, an external entity (expat itself refuses an entity used but
    not declared). Straight to expat, not through ElementTree's parser: it would make each
    element's name and attributes anew in Python, the most of the read's time."""
    parser = expat.ParserCreate(namespace_separator="}")
    parser.buffer_text = True
    parser.StartDoctypeDeclHandler = _no_dtd
    parser.EntityDeclHandler = _no_entity
    parser.UnparsedEntityDeclHandler = _no_entity
    parser.ExternalEntityRefHandler = _no_external
    parser.StartElementHandler = checker.start
    parser.EndElementHandler = checker.end
    parser.CharacterDataHandler = checker.data
    checker.where = parser
    return parser


def _check_xml(
    zf: zipfile.ZipFile,
    info: zipfile.ZipInfo,
    path: str,
    census: Census,
    watch: frozenset[tuple[str, str]] = frozenset(),
    suspect: re.Pattern[str] | None = None,
    in_attributes: bool = False,
) -> None:
    """Parse one XML part as a stream (DTDs and entities forbidden, as defusedxml forbids
    them), within bounds, counting its cells into ``census``."""
    checker = _Checker(info.filename, path, census, watch, suspect, in_attributes)
    parser = _parser(checker)
    chunks = []  # a sheet part's bytes, kept to cut its plain cells out of
    try:
        with zf.open(info) as stream:
            while chunk := stream.read(1 << 16):
                parser.Parse(chunk, False)
                if checker.plain is not None:
                    chunks.append(chunk)
        parser.Parse(b"", True)
    except (DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden) as exc:
        raise WorkbookRefused(
            path, f"{info.filename} declares XML entities or a DTD (an entity bomb?)"
        ) from exc
    except expat.ExpatError as exc:
        raise WorkbookRefused(path, f"{info.filename} is not well-formed XML ({exc})") from exc
    except _DAMAGED as exc:
        raise WorkbookRefused(path, f"{info.filename} is damaged ({exc})") from exc
    checker.close()
    trimmed = checker.plain and checker.plain.trimmed(b"".join(chunks))
    if trimmed:
        census.trimmed[info.filename] = trimmed


#: what reading a damaged archive raises: bad compressed data, a truncated member, and (from
#: zipfile itself) a compression method it does not know or an encrypted member
_DAMAGED = (zlib.error, zipfile.BadZipFile, EOFError, NotImplementedError, RuntimeError)


def _check_binary(zf: zipfile.ZipFile, info: zipfile.ZipInfo, path: str) -> None:
    """Read a binary part through, so that damaged compressed data is found now."""
    try:
        with zf.open(info) as stream:
            while stream.read(1 << 20):
                pass
    except _DAMAGED as exc:
        raise WorkbookRefused(path, f"{info.filename} is damaged ({exc})") from exc


#: what each kind of workbook must contain, and the parts that hold macros
_KINDS = {
    "xlsx": (("[content_types].xml", "xl/workbook.xml"), "an .xlsx workbook", "xl/workbook.xml"),
    "ods": (("mimetype", "content.xml"), "an .ods workbook", "content.xml"),
}
_ODS_MACROS = ("basic/", "scripts/")


def read_limited(path: Path, limit: int) -> bytes:
    """A regular file's bytes, at most ``limit`` of them; ``ValueError`` (why) otherwise.

    A FIFO or a device (``/dev/zero``, also through a symlink) is refused before it is opened
    for reading, and the size is checked while reading as well as before.
    """
    info = Path(path).stat()
    if not stat.S_ISREG(info.st_mode):  # a FIFO, a device, a socket: reading has no end
        raise ValueError("not a regular file")
    if info.st_size > limit:
        raise ValueError(f"{info.st_size:,} bytes is more than {limit:,}")
    chunks, total = [], 0
    with Path(path).open("rb") as stream:
        while chunk := stream.read(1 << 20):  # in pieces: no buffer of the limit's size
            total += len(chunk)
            if total > limit:
                raise ValueError(f"more than {limit:,} bytes")
            chunks.append(chunk)
    return b"".join(chunks)


def read_untrusted(path: Path, kind: str = "xlsx") -> bytes:
    """The bytes of a workbook file that passed every check; :class:`WorkbookRefused` if not.

    ``kind`` is ``xlsx`` (Office Open XML) or ``ods`` (OpenDocument, which only LibreOffice
    reads: checked here before LibreOffice opens it).
    """
    return inspect_untrusted(path, kind).data


def _check_package(zf: zipfile.ZipFile, shown: str, kind: str, vba: bool) -> None:
    """The archive as a whole: its entries' count and unpacked size, no name twice, the
    kind's parts present, and no macros (an .xlsm's VBA project only with ``vba``)."""
    required, described, main_part = _KINDS[kind]
    infos = zf.infolist()
    if len(infos) > MAX_ENTRIES:
        raise WorkbookRefused(shown, f"{len(infos):,} entries is more than {MAX_ENTRIES:,}")
    total = sum(info.file_size for info in infos)
    if total > MAX_UNPACKED_BYTES:
        raise WorkbookRefused(
            shown,
            f"it unpacks to {total:,} bytes, more than {MAX_UNPACKED_BYTES:,} (a zip bomb?)",
        )
    names = {info.filename.lower() for info in infos}
    twice = _repeated(info.filename for info in infos)
    if twice is not None:
        raise WorkbookRefused(
            shown, f"it holds two entries named {twice} (programs read different copies)"
        )
    if not all(part in names for part in required):
        raise WorkbookRefused(shown, f"not {described} (no {main_part})")
    if kind == "xlsx":
        types = zf.read("[Content_Types].xml").decode("utf-8", "replace").lower()
        audited = {_MACRO_PARTS[0]} if vba else set()
        macros = bool(names & set(_MACRO_PARTS) - audited) or (_MACRO_TYPE in types and not vba)
    else:
        macros = any(name.startswith(_ODS_MACROS) for name in names)
    if macros:
        raise WorkbookRefused(
            shown, "macro-enabled workbooks are not read (save it as .xlsx, without macros)"
        )


def _check_entry(
    zf: zipfile.ZipFile,
    info: zipfile.ZipInfo,
    shown: str,
    kind: str,
    census: Census,
    watch: frozenset[tuple[str, str]],
    suspect: re.Pattern[str] | None,
) -> None:
    """One entry: its compression ratio, then its content (media as binary, the rest XML)."""
    ratio = info.file_size / max(info.compress_size, 1)
    if info.file_size > RATIO_FLOOR and ratio > MAX_RATIO:
        raise WorkbookRefused(shown, f"{info.filename} expands {ratio:,.0f} times (a zip bomb?)")
    if info.filename.endswith("/"):
        return  # a folder entry
    name = info.filename.lower()
    # in .xlsx every part but media is XML, whatever its name; an .ods file's XML parts are
    # named so, its chart replacements and thumbnails are not
    binary = name.endswith(_BINARY) or (kind == "ods" and not name.endswith((".xml", ".rdf")))
    if binary:
        _check_binary(zf, info, shown)
    else:
        _check_xml(zf, info, shown, census, watch, suspect, kind == "ods")


def inspect_untrusted(
    path: Path,
    kind: str = "xlsx",
    vba: bool = False,
    watch: frozenset[tuple[str, str]] = frozenset(),
    suspect: re.Pattern[str] | None = None,
) -> Checked:
    """A workbook file's bytes that passed every check, with its :class:`Census`;
    :class:`WorkbookRefused` if it did not (see :func:`read_untrusted`).

    With ``vba`` an .xlsm's VBA project (``xl/vbaProject.bin``, a macro-enabled workbook's
    content type) is let through, to be audited as data (verify's package audit) and never
    run; its signature and anything else macro-enabled is still refused. The census records
    each part's elements, and the values of the ``watch`` attributes ((element's local tag,
    attribute) pairs, unqualified attributes only): what verify's element audit allows by list.
    With ``suspect`` it records every formula text (:data:`FORMULA_TEXTS`) the pattern finds
    something in: what verify reads for a reach outside the workbook before anything
    recomputes the file. In an .ods file, whose formulas and links are attributes, it is
    looked for in every element (``<tag``) and attribute (``local=value``).
    """
    described = _KINDS[kind][1]
    path = Path(path)
    shown = str(path)
    try:
        data = read_limited(path, MAX_FILE_BYTES)
    except ValueError as exc:
        raise WorkbookRefused(shown, str(exc)) from exc
    except OSError as exc:
        raise WorkbookRefused(shown, exc.strerror or str(exc)) from exc
    if not zipfile.is_zipfile(io.BytesIO(data)):
        raise WorkbookRefused(shown, f"not {described} (not a zip archive)")
    census = Census()
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            _check_package(zf, shown, kind, vba)
            for info in zf.infolist():
                _check_entry(zf, info, shown, kind, census, watch, suspect)
    except _DAMAGED as exc:
        raise WorkbookRefused(shown, f"a damaged zip archive ({exc})") from exc
    return Checked(data, census)
