"""Workbooks from elsewhere are untrusted: look before parsing.

A workbook is a zip of XML parts. Before openpyxl or ``formulas`` parse one, it is read once
into memory (the file itself is never opened for writing) and checked: its size, that it is a
zip at all, how many entries it has and how large they claim and turn out to be, that no entry
expands suspiciously (a zip bomb), that no XML part declares a DTD (entity bombs need one, and
OOXML never has one), and that it carries no macros. Parsing then goes through defusedxml.
"""

from __future__ import annotations

import io
import re
import stat
import zipfile
import zlib
from pathlib import Path
from typing import Any
from xml.etree.ElementTree import ParseError

from defusedxml import DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden
from defusedxml.ElementTree import iterparse

from ..core.errors import LocatedError

__all__ = [
    "MAX_ENTRIES",
    "MAX_FILE_BYTES",
    "MAX_UNPACKED_BYTES",
    "WorkbookRefused",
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
_BINARY = (".png", ".jpeg", ".jpg", ".gif", ".emf", ".wmf", ".bin", ".tif", ".tiff", ".bmp")
_CELL = re.compile(r"\$?([A-Za-z]{1,3})\$?([0-9]{1,7})")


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
    elif tag == "f" and len(element.text or "") > MAX_FORMULA:
        return f"{part} has a formula longer than {MAX_FORMULA:,} characters"
    elif tag in ("si", "sheet"):
        counts[tag] = counts.get(tag, 0) + 1
        limit = MAX_STRINGS if tag == "si" else MAX_SHEETS
        if counts[tag] > limit:
            what = "shared strings" if tag == "si" else "sheets"
            return f"{part} has more than {limit:,} {what}"
    return None


class _Position:
    """Where a reader puts the row or cell that follows: a ``<row>`` or ``<c>`` without an
    ``r`` attribute goes one after the one before it (openpyxl and Excel both read them so),
    so the limits hold for the positions a reader materialises, not only the written ones."""

    def __init__(self) -> None:
        self.row = self.column = 0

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
            if found:
                self.column, self.row = _column(found.group(1)), int(found.group(2))
            else:
                self.column += 1
            if self.row > MAX_ROWS or self.column > MAX_COLUMNS:
                return f"row {self.row:,}, column {self.column:,}"
        return None


def _check_xml(zf: zipfile.ZipFile, info: zipfile.ZipInfo, path: str) -> None:
    """Parse one XML part as a stream through defusedxml (DTDs forbidden), within bounds."""
    counts: dict[str, int] = {}
    position = _Position()
    try:
        with zf.open(info) as stream:
            for event, element in iterparse(
                stream, events=("start", "end"), forbid_dtd=True, forbid_entities=True
            ):
                tag = element.tag.rpartition("}")[2]
                if event == "start":
                    beyond = position.start(tag, element)
                    if beyond is not None:
                        raise WorkbookRefused(
                            path,
                            f"{info.filename} has a cell at {beyond} (where its position puts "
                            f"it), beyond {MAX_ROWS:,} rows or {MAX_COLUMNS} columns",
                        )
                    continue
                reason = _check_element(tag, element, info.filename, counts)
                if reason is not None:
                    raise WorkbookRefused(path, reason)
                if tag in ("row", "si", "c"):
                    element.clear()  # a large sheet is streamed, not held
    except (DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden) as exc:
        raise WorkbookRefused(
            path, f"{info.filename} declares XML entities or a DTD (an entity bomb?)"
        ) from exc
    except ParseError as exc:
        raise WorkbookRefused(path, f"{info.filename} is not well-formed XML ({exc})") from exc
    except _DAMAGED as exc:
        raise WorkbookRefused(path, f"{info.filename} is damaged ({exc})") from exc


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
    required, described, main_part = _KINDS[kind]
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
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as zf:
            infos = zf.infolist()
            if len(infos) > MAX_ENTRIES:
                raise WorkbookRefused(shown, f"{len(infos):,} entries is more than {MAX_ENTRIES:,}")
            total = sum(info.file_size for info in infos)
            if total > MAX_UNPACKED_BYTES:
                raise WorkbookRefused(
                    shown,
                    f"it unpacks to {total:,} bytes, more than {MAX_UNPACKED_BYTES:,} "
                    "(a zip bomb?)",
                )
            names = {info.filename.lower() for info in infos}
            if not all(part in names for part in required):
                raise WorkbookRefused(shown, f"not {described} (no {main_part})")
            if kind == "xlsx":
                types = zf.read("[Content_Types].xml").decode("utf-8", "replace").lower()
                macros = bool(names & set(_MACRO_PARTS)) or _MACRO_TYPE in types
            else:
                macros = any(name.startswith(_ODS_MACROS) for name in names)
            if macros:
                raise WorkbookRefused(
                    shown, "macro-enabled workbooks are not read (save it as .xlsx, without macros)"
                )
            for info in infos:
                ratio = info.file_size / max(info.compress_size, 1)
                if info.file_size > RATIO_FLOOR and ratio > MAX_RATIO:
                    raise WorkbookRefused(
                        shown, f"{info.filename} expands {ratio:,.0f} times (a zip bomb?)"
                    )
                if info.filename.endswith("/"):
                    continue  # a folder entry
                name = info.filename.lower()
                # in .xlsx every part but media is XML, whatever its name; an .ods file's XML
                # parts are named so, its chart replacements and thumbnails are not
                binary = name.endswith(_BINARY) or (
                    kind == "ods" and not name.endswith((".xml", ".rdf"))
                )
                if binary:
                    _check_binary(zf, info, shown)
                else:
                    _check_xml(zf, info, shown)
    except _DAMAGED as exc:
        raise WorkbookRefused(shown, f"a damaged zip archive ({exc})") from exc
    return data
