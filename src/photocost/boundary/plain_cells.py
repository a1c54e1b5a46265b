"""A large sheet's plain number cells, read once: by the untrusted check, not again by openpyxl.

A LibreOffice or Gnumeric save writes every cell of the Trials sheet's arrays, 114,000 cells at
1,000 trials, each ``<c r="B20" s="0" t="n"><v>0.68…</v></c>``. The check streams every one of
them (it must: bounds, order, numbers), and openpyxl then parsed each again, which was half of
``verify``'s time on such a file. Here the check keeps each such cell's address, style and saved
text as it goes by, and the part is handed to openpyxl without them; they are put back into
openpyxl's worksheet as openpyxl itself would have made them (:func:`bind`).

Only cells whose reading leaves nothing to openpyxl's judgement are taken: a direct child of a
sheet row, in the main namespace, with an ``r`` in canonical form, at most ``r``, ``s`` and
``t="n"`` as attributes, one ``<v>`` child in Excel's number syntax and nothing else, in a part
whose cells are all addressed and strictly ordered, with no merged cells or hyperlinks (which
make or replace cells after the cells are read). Anything else, and any part with fewer than
:data:`BULK_CELLS` of them, is left to openpyxl as it is.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["BULK_CELLS", "MAIN_VALUE", "PlainCell", "PlainCells", "Trimmed"]

#: the plain cells a part must hold for them to be read once (below it openpyxl's second read
#: costs less than a millisecond a hundred cells: not worth a second path)
BULK_CELLS = 5_000

MAIN = "http://schemas.openxmlformats.org/spreadsheetml/2006/main"
_ROW, _CELL, MAIN_VALUE = f"{MAIN}}}row", f"{MAIN}}}c", f"{MAIN}}}v"
#: the elements whose ``ref`` openpyxl makes or replaces cells over after it has read a
#: sheet's cells (a merged range's, a hyperlink's): the plain cells there are left to it
_AFTERWARDS = frozenset({f"{MAIN}}}mergeCell", f"{MAIN}}}hyperlink"})
_ATTRIBUTES = frozenset({"r", "s", "t"})
_OPENED = (b"<c ", b"<c>")  # a cell's start tag as cut: unprefixed


#: one plain number cell: its row, column, style's index and the text of its saved value
PlainCell = tuple[int, int, int, str]

#: the area of merged ranges and hyperlinks a part may cover for its plain cells to be cut out
#: around them (more is no sheet the generator or an honest save writes: left to openpyxl)
MAX_RANGED = 10_000


@dataclass(frozen=True)
class Trimmed:
    """A sheet part without its plain cells, and the cells, in the part's order."""

    xml: bytes
    cells: list[PlainCell]
    #: the cells the part writes, cut or not: openpyxl reads the rest first, in the file's order
    written: int


class PlainCells:
    """The plain cells of one sheet part as the check's stream goes by, and the part without
    them at the end. The check calls it for the elements that matter, with what it has read
    already (a cell's position, its saved text, expat's byte index of the event)."""

    def __init__(self) -> None:
        # each candidate: (row, column, style, saved text, its ``<c``, its ``</c``)
        self.found: list[tuple[int, int, int, str, int, int]] = []
        self.usable = True  # every cell addressed, in order; every range below understood
        self.ranged: set[tuple[int, int]] = set()  # the cells openpyxl redoes afterwards
        self.last = (0, 0)
        self.written = 0  # the part's cells so far
        self.row_depth = -1  # the depth of the sheet row being read
        self.cell: tuple[int, int, int, int] | None = None  # (row, column, style, at)

    def row(self, qualified: str, depth: int) -> None:
        """A ``row`` element starts at ``depth`` (the root is 1)."""
        if qualified == _ROW:
            self.row_depth = depth

    def row_ends(self) -> None:
        self.row_depth = -1

    def starts(
        self, qualified: str, attrib: dict[str, str], at_cell: tuple[int, int] | None,
        depth: int, at: int,
    ) -> None:  # fmt: skip
        """A ``c`` element starts at byte ``at``: where the check placed it from a well-formed
        ``r`` (None for a cell placed by its count, which openpyxl counts its own way)."""
        self.cell = None
        self.written += 1
        if at_cell is None or at_cell <= self.last or at_cell[0] < 1:
            self.usable = False  # unaddressed, out of order, twice: left whole to openpyxl
            return
        if qualified != _CELL or depth != self.row_depth + 1:
            self.usable = False  # a cell openpyxl does not read as one (not a row's)
            return
        self.last = at_cell
        style = attrib.get("s", "0")
        if (
            attrib.keys() <= _ATTRIBUTES
            and attrib.get("t", "n") == "n"
            and style.isascii()
            and style.isdigit()
        ):
            self.cell = (*at_cell, int(style), at)

    def ends(self, number: str | None, only_value: bool, at: int) -> None:
        """A ``c`` element ends at byte ``at``: its saved text when that is a number in Excel's
        syntax with nothing around it (else None), and whether its one child was a main
        ``<v>`` (no formula, no inline string, nothing else)."""
        cell = self.cell
        if cell is not None and number is not None and only_value:
            self.found.append((*cell[:3], number, cell[3], at))
        self.cell = None

    def range(
        self, qualified: str, rows: tuple[int, int] | None, columns: tuple[int, int] | None
    ) -> None:
        """A merged range or a hyperlink (openpyxl makes cells over its range afterwards),
        its first and last row and column as the check read its ``ref`` (None for a ``ref``
        that is not one or two cells): the plain cells in it are left to openpyxl."""
        if qualified not in _AFTERWARDS:
            return
        if rows is None or columns is None:
            self.usable = False
            return
        area = (rows[1] - rows[0] + 1) * (columns[1] - columns[0] + 1)
        if len(self.ranged) + area > MAX_RANGED:
            self.usable = False
            return
        for row in range(rows[0], rows[1] + 1):
            self.ranged.update((row, column) for column in range(columns[0], columns[1] + 1))

    def trimmed(self, raw: bytes) -> Trimmed | None:
        """The part without its plain cells, when it has enough of them and they can be cut
        out as written (``<c`` … ``</c>``, no namespace prefix); else None."""
        if not self.usable or len(self.found) < BULK_CELLS:
            return None
        pieces, kept_from, cut, ranged = [], 0, [], self.ranged
        for row, column, style, saved, start, end_tag in self.found:
            if (row, column) in ranged:
                continue
            end = raw.find(b">", end_tag) + 1
            if raw[start : start + 3] not in _OPENED or raw[end_tag : end_tag + 3] != b"</c":
                return None
            pieces.append(raw[kept_from:start])
            kept_from = end
            cut.append((row, column, style, saved))
        pieces.append(raw[kept_from:])
        return Trimmed(b"".join(pieces), cut, self.written)
