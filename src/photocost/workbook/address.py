"""Cell addresses, spelled in one place: a column, a cell, a range, and a sheet's columns.

A writer and a reader name a cell by its column and row (``VALUE(12)``), never by a string
they assemble themselves; the spelling, relative (``E12``), absolute (``$E$12``) and
qualified (``'Flight plan'!$B$5``), is openpyxl's own helpers' (``absolute_coordinate``,
``quote_sheetname``, ``get_column_letter``). :class:`Column` and :class:`Cell` are strings,
so a column is its letter and a cell its address wherever openpyxl or a formula takes one.
Each sheet's columns are one table (:class:`Columns`: label, letter, width) in the layout, which
the writer reads for its headers and widths and every reader for its cells (issue 44).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from openpyxl.utils.cell import (
    absolute_coordinate,
    column_index_from_string,
    coordinate_from_string,
    get_column_letter,
    quote_sheetname,
)

__all__ = ["Cell", "Column", "Columns", "cell", "qualified", "span"]


class Cell(str):
    """One cell's address (``"E12"``): a string, with its column and row, its absolute form
    and its reference from another sheet."""

    __slots__ = ()

    @property
    def column(self) -> Column:
        return Column(coordinate_from_string(self)[0])

    @property
    def row(self) -> int:
        return int(coordinate_from_string(self)[1])

    @property
    def absolute(self) -> str:
        """``$E$12``."""
        return absolute_coordinate(self)

    def on(self, sheet: str) -> str:
        """The cell as another sheet's formula reads it, absolute: ``Pricing!$C$12``."""
        return qualified(sheet, self.absolute)

    def to(self, last: str) -> str:
        """The range from this cell to ``last``: ``E5:E41``."""
        return f"{self}:{last}"


class Column(str):
    """A sheet's column by its letter (``"E"``, a string), with the label it heads and its
    width (``None``: the sheet's default) where it has them; called with a row it is that
    row's :class:`Cell`."""

    label: str
    width: float | None

    def __new__(cls, letter: str | int, label: str = "", width: float | None = None) -> Column:
        text = get_column_letter(letter) if isinstance(letter, int) else letter
        column = super().__new__(cls, text)
        column.label, column.width = label, width
        return column

    def __call__(self, row: int) -> Cell:
        return Cell(f"{self}{row}")

    @property
    def index(self) -> int:
        """The column's number (A = 1)."""
        return column_index_from_string(self)

    def absolute(self, row: int) -> str:
        """``$E$12``."""
        return self(row).absolute

    def fixed_column(self, row: int) -> str:
        """The column absolute, the row relative: ``$E12`` (a row's copy of its own cells)."""
        return f"${self}{row}"

    def fixed_row(self, row: int) -> str:
        """The column relative, the row absolute: ``E$12`` (a parameter over its column)."""
        return f"{self}${row}"

    def span(self, first: int, last: int) -> str:
        """Rows ``first`` to ``last`` of the column: ``E5:E41``."""
        return self(first).to(self(last))

    def absolute_span(self, first: int, last: int) -> str:
        """``$E$5:$E$41``."""
        return f"{self.absolute(first)}:{self.absolute(last)}"

    def shifted(self, by: int) -> Column:
        """The column ``by`` to the right (left when negative)."""
        return Column(self.index + by)


class Columns(Mapping[str, Column]):
    """One sheet's columns (or one table's on it), left to right: each a :class:`Column` with
    its label and width, under a name of its own (``INPUT_COLUMNS.value``) and by its label
    (``SPREAD_COLUMNS["moves with"]``). Its labels are the table's header, its widths what the
    writer sets (``style.widths``)."""

    def __init__(self, **columns: Column) -> None:
        self._by_label = {column.label: column for column in columns.values()}
        if len(self._by_label) != len(columns):
            raise ValueError("two columns of one table share a label")
        for name, column in columns.items():
            setattr(self, name, column)

    def __getitem__(self, label: str) -> Column:
        return self._by_label[label]

    def __iter__(self) -> Iterator[str]:
        return iter(self._by_label)

    def __len__(self) -> int:
        return len(self._by_label)

    @property
    def labels(self) -> tuple[str, ...]:
        """The header's labels, left to right."""
        return tuple(self._by_label)

    @property
    def letters(self) -> tuple[Column, ...]:
        """The columns, left to right."""
        return tuple(self._by_label.values())


def cell(column: str | int, row: int) -> Cell:
    """The cell at ``column`` (a letter or a number, A = 1) and ``row``."""
    return Column(column)(row)


def span(first: str, last: str) -> str:
    """The range from cell ``first`` to cell ``last``: ``A5:F41``."""
    return Cell(first).to(last)


def qualified(sheet: str, where: str) -> str:
    """A cell or range of ``sheet`` as another sheet's formula reads it (``Inputs!$E$5``,
    ``'Flight plan'!$B$5``): the sheet's name quoted where Excel needs it (openpyxl's
    ``quote_sheetname`` quotes every name)."""
    name = sheet if sheet.replace("_", "").isalnum() else quote_sheetname(sheet)
    return f"{name}!{where}"
