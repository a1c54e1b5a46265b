"""Workbooks from elsewhere are untrusted: look before parsing.

A workbook is a zip of XML parts. Before openpyxl or ``formulas`` parse one, it is read once
into memory (the file itself is never opened for writing) and checked: its size, that it is a
zip at all, how many entries it has and how large they claim and turn out to be, that no entry
expands suspiciously (a zip bomb), that no XML part declares a DTD (entity bombs need one, and
OOXML never has one), and that it carries no macros. Parsing then goes through defusedxml.
"""

from __future__ import annotations

import io
import zipfile
from pathlib import Path
from xml.etree.ElementTree import ParseError

from defusedxml import DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden
from defusedxml.ElementTree import iterparse

from ..core.errors import WorkbookRefused

__all__ = [
    "MAX_ENTRIES",
    "MAX_FILE_BYTES",
    "MAX_UNPACKED_BYTES",
    "WorkbookRefused",
    "read_untrusted",
]

MAX_FILE_BYTES = 50_000_000  # a photocost workbook is about 60 kB
MAX_ENTRIES = 2_000
MAX_UNPACKED_BYTES = 200_000_000
MAX_RATIO = 200  # uncompressed / compressed, for entries over RATIO_FLOOR bytes
RATIO_FLOOR = 1_000_000
_MACRO_PARTS = ("xl/vbaproject.bin", "xl/vbaprojectsignature.bin")
_MACRO_TYPE = "macroenabled"


def _check_xml(zf: zipfile.ZipFile, info: zipfile.ZipInfo, path: str) -> None:
    """Parse one XML part as a stream through defusedxml, with DTDs forbidden."""
    try:
        with zf.open(info) as stream:
            for _ in iterparse(stream, forbid_dtd=True, forbid_entities=True):
                pass
    except (DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden) as exc:
        raise WorkbookRefused(
            path, f"{info.filename} declares XML entities or a DTD (an entity bomb?)"
        ) from exc
    except ParseError as exc:
        raise WorkbookRefused(path, f"{info.filename} is not well-formed XML ({exc})") from exc


#: what each kind of workbook must contain, and the parts that hold macros
_KINDS = {
    "xlsx": (("[content_types].xml", "xl/workbook.xml"), "an .xlsx workbook", "xl/workbook.xml"),
    "ods": (("mimetype", "content.xml"), "an .ods workbook", "content.xml"),
}
_ODS_MACROS = ("basic/", "scripts/")


def read_untrusted(path: Path, kind: str = "xlsx") -> bytes:
    """The bytes of a workbook file that passed every check; :class:`WorkbookRefused` if not.

    ``kind`` is ``xlsx`` (Office Open XML) or ``ods`` (OpenDocument, which only LibreOffice
    reads: checked here before LibreOffice opens it).
    """
    required, described, main_part = _KINDS[kind]
    path = Path(path)
    shown = str(path)
    try:
        size = path.stat().st_size
        if size > MAX_FILE_BYTES:
            raise WorkbookRefused(shown, f"{size:,} bytes is more than {MAX_FILE_BYTES:,}")
        data = path.read_bytes()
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
                if info.filename.lower().endswith((".xml", ".rels")):
                    _check_xml(zf, info, shown)
    except zipfile.BadZipFile as exc:
        raise WorkbookRefused(shown, f"a damaged zip archive ({exc})") from exc
    return data
