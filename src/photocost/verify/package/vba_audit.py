"""An .xlsm's VBA project, read as data and never run: xlwings' wrapper for photocost's UDFs and
nothing else.

Add-in users keep their workbook as .xlsm: xlwings' "Import Functions" writes one standard
module, ``xlwings_udfs``, whose text is known (:mod:`.xlwings_wrapper`, what the pinned xlwings
writes). The project (an OLE compound file) is read with olefile and oletools' olevba, which
decompress the modules' source without running anything, and allowed by list:

- its streams: ``PROJECT``, ``PROJECTwm``, ``VBA/dir``, ``VBA/_VBA_PROJECT``, Excel's
  ``VBA/__SRP_n`` caches, and one stream a module the project lists;
- its modules: ``xlwings_udfs``, holding the wrapper's text (up to indentation and blank
  lines, which the VBA editor changes), and document modules (the workbook's and each sheet's)
  holding no code: ``Attribute`` lines and ``Option Explicit`` only;
- its references: the libraries every Excel project has (VBA, Excel, OLE Automation, Office)
  and the xlwings add-in (``xlwings.xlam``), which the wrapper calls;
- its compiled code agrees with its source (olevba finds no VBA stomping).

Anything else is a ``macro-content`` finding naming it.
"""

from __future__ import annotations

import io
import logging
import re
import struct
import warnings
from typing import Any

from ..findings import Finding
from .xlwings_wrapper import MODULE_NAME, WRAPPER

__all__ = ["LIBRARIES", "audit_vba"]

#: the type libraries an Excel VBA project references by default (their GUIDs)
LIBRARIES = {
    "{000204EF-0000-0000-C000-000000000046}": "Visual Basic For Applications",
    "{00020813-0000-0000-C000-000000000046}": "Microsoft Excel Object Library",
    "{00020430-0000-0000-C000-000000000046}": "OLE Automation (stdole)",
    "{2DF8D04C-5BFA-101B-BDE5-00AA0044DE52}": "Microsoft Office Object Library",
}
#: the one project a workbook of ours may reference: the xlwings add-in
XLWINGS_PROJECT = "xlwings.xlam"
_STREAMS = re.compile(r"PROJECT|PROJECTwm|VBA/dir|VBA/_VBA_PROJECT|VBA/__SRP_\d+")
_GUID = re.compile(r"\{[0-9A-F]{8}(?:-[0-9A-F]{4}){3}-[0-9A-F]{12}\}", re.I)
_DOCUMENT_LINE = re.compile(r"Attribute\s+VB_\w+\s*=.*|Option\s+Explicit", re.I)


def _finding(what: str, found: Any) -> Finding:
    return Finding("macro-content", "", "", f"xl/vbaProject.bin: {what}", "none", found)


def _lines(code: str) -> list[str]:
    """A module's code as the lines that mean something (indentation and blank lines are the
    editor's)."""
    return [line.strip() for line in code.splitlines() if line.strip()]


def _module_findings(name: str, code: str) -> list[Finding]:
    """A module's code: the wrapper's text, or (any other module) no code at all."""
    lines = _lines(code)
    if name.lower() == MODULE_NAME.lower():
        if lines == _lines(WRAPPER):
            return []
        wanted = set(_lines(WRAPPER))
        extra = next((line for line in lines if line not in wanted), "lines missing")
        return [_finding(f"module {name} is not xlwings' wrapper", extra)]
    code_lines = [line for line in lines if not _DOCUMENT_LINE.fullmatch(line)]
    if code_lines:
        return [_finding(f"code in module {name}", code_lines[0])]
    return []


def _references(dir_stream: bytes) -> list[str]:
    """The libraries and projects the project's ``dir`` stream references (their LibIds).

    Each REFERENCE record (MS-OVBA 2.3.4.2.2) names its library by a LibId: registered ones
    ``*\\G{guid}#version#...``, projects ``*\\C<path>`` (or ``*\\H``/``*\\D``). Records are read
    from PROJECTREFERENCES up to PROJECTMODULES (id 0x000F).
    """
    found: list[str] = []
    at = 0

    def take(size: int) -> bytes:
        nonlocal at
        chunk = dir_stream[at : at + size]
        at += size
        return chunk

    def u16() -> int:
        return struct.unpack("<H", take(2))[0]

    def u32() -> int:
        return struct.unpack("<I", take(4))[0]

    while at + 6 <= len(dir_stream):
        record = u16()
        if record == 0x000F:  # PROJECTMODULES: the references are behind
            break
        if record == 0x0009:  # PROJECTVERSION: its size says 4, it holds 6 bytes
            take(4 + 6)
        elif record == 0x000D:  # REFERENCEREGISTERED
            u32()
            found.append(take(u32()).decode("latin-1"))
            take(6)
        elif record == 0x000E:  # REFERENCEPROJECT
            u32()
            found.append(take(u32()).decode("latin-1"))
            take(u32())  # the relative LibId names the same project
            take(6)
        elif record == 0x002F:  # REFERENCECONTROL (an ActiveX control's library)
            u32()
            found.append(take(u32()).decode("latin-1"))
            take(6)
            if dir_stream[at : at + 2] == b"\x16\x00":  # its extended name record
                take(2)
                take(u32())
                take(2)
                take(u32())
            take(2)  # Reserved3
            u32()
            found.append(take(u32()).decode("latin-1"))
            take(6 + 16 + 4)
        elif record == 0x0033:  # REFERENCEORIGINAL (a control's original library)
            found.append(take(u32()).decode("latin-1"))
        else:  # any other record (a name, the project's settings): its size, its data
            take(u32())
    return found


def _reference_findings(libids: list[str]) -> list[Finding]:
    findings = []
    for libid in libids:
        guid = _GUID.search(libid)
        registered = libid.startswith("*\\G") and guid and guid.group(0).upper() in LIBRARIES
        project = libid[:3] in ("*\\C", "*\\H", "*\\D") and libid.lower().endswith(XLWINGS_PROJECT)
        if not (registered or project):
            findings.append(_finding("a reference to a library or project", libid))
    return findings


def audit_vba(data: bytes) -> list[Finding]:
    """Findings of an .xlsm's ``xl/vbaProject.bin`` (see the module's description): none when
    it holds xlwings' wrapper for photocost's UDFs, empty document modules and the usual
    references only."""
    import olefile

    with warnings.catch_warnings():  # oletools' pyparsing calls are deprecated: not the user's
        warnings.simplefilter("ignore", DeprecationWarning)
        from oletools.olevba import VBA_Parser, decompress_stream

    # olefile takes bytes shorter than a compound file's minimum for a file name: always a stream
    if len(data) < olefile.MINIMAL_OLEFILE_SIZE or not olefile.isOleFile(io.BytesIO(data)):
        return [_finding("not an OLE compound file", "unreadable")]
    logging.getLogger("olevba").setLevel(logging.CRITICAL)  # its parse notes are not ours
    findings: list[Finding] = []
    try:
        with olefile.OleFileIO(io.BytesIO(data)) as ole:
            streams = ["/".join(entry) for entry in ole.listdir(streams=True, storages=False)]
            dir_data = bytes(decompress_stream(bytearray(ole.openstream("VBA/dir").read())))
        libids = _references(dir_data)
        parser = VBA_Parser("vbaProject.bin", data=data)
        modules = [(path, name, code) for _, path, name, code in parser.extract_macros()]
        stomped = parser.detect_vba_stomping()
        parser.close()
    except Exception as error:  # untrusted bytes through olefile and olevba: a damaged project
        # raises whatever their parsers meet (struct, index, value, key errors); it is a finding
        return [_finding("cannot be read as a VBA project", f"{type(error).__name__}: {error}")]
    module_streams = {path for path, _, _ in modules}
    for stream in streams:
        if not (_STREAMS.fullmatch(stream) or stream in module_streams):
            findings.append(_finding("a stream no VBA project of ours holds", stream))
    for _, name, code in modules:
        findings += _module_findings(name.rsplit(".", 1)[0], code)
    findings += _reference_findings(libids)
    if stomped:
        findings.append(_finding("compiled code that is not its source (VBA stomping)", "p-code"))
    return findings
