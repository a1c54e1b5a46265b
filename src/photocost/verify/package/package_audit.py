"""The file as a package, by allow-list: its parts, its relationships, and what no workbook of
ours holds.

Every part must be one the generator writes, or one an honest save by Excel, LibreOffice or
Gnumeric adds (:data:`HARMLESS`: shared strings, custom properties, a calculation chain,
chart styles, printer settings, a thumbnail); anything else is ``unknown-content``, naming the
part. A relationship to anything outside the package (a hyperlink, a linked picture, an
attached template) and the parts that fetch data from elsewhere are ``external-link``; macro,
ActiveX and OLE content is ``macro-content`` wherever it is stored: found by its content type
and by its bytes (an OLE compound file), not by its part's name. The one exception is an
.xlsm's VBA project (``xl/vbaProject.bin``, with the macro-enabled content types), which
:mod:`.vba_audit` reads as data: xlwings' wrapper for photocost's UDFs alone is no finding.
Each defined name is defined once per scope (openpyxl reads the last of two, LibreOffice the
first).
"""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

from ..findings import Finding

__all__ = [
    "GENERATED",
    "HARMLESS",
    "OUTSIDE_PARTS",
    "VBA_PART",
    "audit_parts",
    "is_xlsm",
]

#: the parts the generator writes (N: a number)
GENERATED = (
    r"\[Content_Types\]\.xml", r"_rels/\.rels", r"docProps/(app|core)\.xml",
    r"xl/workbook\.xml", r"xl/_rels/workbook\.xml\.rels", r"xl/styles\.xml",
    r"xl/theme/theme\d+\.xml", r"xl/worksheets/sheet\d+\.xml",
    r"xl/worksheets/_rels/sheet\d+\.xml\.rels", r"xl/drawings/drawing\d+\.xml",
    r"xl/drawings/_rels/drawing\d+\.xml\.rels", r"xl/charts/chart\d+\.xml",
)  # fmt: skip
#: the parts an honest save adds, which change nothing the workbook computes or shows
HARMLESS = (
    r"xl/sharedStrings\.xml",  # every program but openpyxl keeps text there
    r"docProps/custom\.xml",  # LibreOffice's and Gnumeric's document properties
    r"xl/calcChain\.xml",  # Excel's order of calculation (audited by element)
    r"xl/charts/(style|colors)\d+\.xml",  # Excel's chart styles (audited by element)
    r"xl/charts/_rels/chart\d+\.xml\.rels",
    r"xl/printerSettings/printerSettings\d+\.bin",  # a printer's settings (checked for OLE)
    r"docProps/thumbnail\.(jpeg|jpg|png|emf|wmf)",  # the picture a file browser shows
    r"xl/media/image\d+\.(png|jpeg|jpg|gif|emf)",  # a chart's picture fill
)
_KNOWN = re.compile("|".join(f"(?:{p})" for p in (*GENERATED, *HARMLESS)))
#: parts of a workbook file that fetch data from elsewhere
OUTSIDE_PARTS = ("xl/externalLinks/", "xl/connections.xml", "xl/queryTables/")
#: content types of code: macros, ActiveX controls, embedded OLE objects
_CODE_TYPES = re.compile(r"vbaProject|macroEnabled|activeX|oleObject|vbaData|ms-excel\.intl", re.I)
#: the first bytes of an OLE compound file (where VBA, ActiveX and embedded objects live)
OLE_MAGIC = bytes.fromhex("D0CF11E0A1B11AE1")
_EXTERNAL = re.compile(rb"<Relationship\b[^>]*\bTargetMode=\"External\"[^>]*>")
_TARGET = re.compile(rb'Target="([^"]*)"')


#: an .xlsm's VBA project, and the content types that go with it
VBA_PART = "xl/vbaProject.bin"
_VBA_TYPES = {"vbaproject", "macroenabled"}


def is_xlsm(path: Path) -> bool:
    """Whether the file is an .xlsm, whose VBA project is audited as data, not refused."""
    return Path(path).suffix.lower() == ".xlsm"


def audit_parts(package: zipfile.ZipFile, vba: bool = False) -> list[Finding]:
    """Every part of the package, its content types and relationships (see the module's
    description); with ``vba`` (an .xlsm) its VBA project is audited, not refused."""
    from .vba_audit import audit_vba

    findings = []
    for name in package.namelist():
        if name.endswith("/"):
            continue
        if vba and name == VBA_PART:
            findings += audit_vba(package.read(name))
            continue
        if name.startswith(OUTSIDE_PARTS):
            findings.append(Finding("external-link", "", "", "part of the file", "none", name))
        elif not _KNOWN.fullmatch(name):
            findings.append(
                Finding("unknown-content", "", "", "part of the file", "none of its kind", name)
            )
        with package.open(name) as part:
            head = part.read(len(OLE_MAGIC))
        if head == OLE_MAGIC:
            findings.append(Finding("macro-content", "", "", f"{name} (an OLE file)", "none", name))
        if name.endswith(".rels"):
            for link in _EXTERNAL.findall(package.read(name)):
                target = _TARGET.search(link)
                shown = target.group(1).decode(errors="replace") if target else "?"
                findings.append(
                    Finding("external-link", "", "", f"a relationship of {name}", "none", shown)
                )
    if "[Content_Types].xml" in package.namelist():
        types = package.read("[Content_Types].xml").decode(errors="replace")
        for found in sorted(set(_CODE_TYPES.findall(types))):
            if vba and VBA_PART in package.namelist() and found.lower() in _VBA_TYPES:
                continue  # the project itself is audited
            findings.append(
                Finding("macro-content", "", "", "a content type of the file", "none", found)
            )
    return findings + _names_twice(package) + _extensions(package)


#: what a sheet's extension list (``<extLst>``, which openpyxl does not read) may hold that
#: changes what shows or what a cell accepts: a conditional format (it can hide a value) and a
#: data validation (it can loosen one), each Excel 2010's (x14)
_EXTENDED = {
    rb"<(?:\w+:)?conditionalFormatting\b": ("presentation", "a conditional format"),
    rb"<(?:\w+:)?dataValidation\b": ("validation-changed", "a data validation"),
}


def _extensions(package: zipfile.ZipFile) -> list[Finding]:
    """Each sheet's extension list holds no conditional format or validation (the generator
    writes none, nor does an honest LibreOffice or Gnumeric save)."""
    findings = []
    for name in package.namelist():
        if not (name.startswith("xl/worksheets/sheet") and name.endswith(".xml")):
            continue
        data = package.read(name)
        start = data.find(b"<extLst")
        if start < 0:
            continue
        for pattern, (kind, what) in _EXTENDED.items():
            if re.search(pattern, data[start:]):
                findings.append(
                    Finding(kind, "", "", f"{what} in {name}'s extension list", "none", name)
                )
    return findings


def _names_twice(package: zipfile.ZipFile) -> list[Finding]:
    """Each defined name (with its scope) that the workbook part defines more than once."""
    from defusedxml.ElementTree import fromstring

    if "xl/workbook.xml" not in package.namelist():
        return []  # the reader refuses a file without it
    root = fromstring(package.read("xl/workbook.xml"))
    seen: dict[tuple[str, str | None], list[frozenset[str]]] = {}
    for element in root.iter():
        if element.tag.rpartition("}")[2] == "definedName":
            key = (str(element.get("name", "")).upper(), element.get("localSheetId"))
            ranges = frozenset(part.strip() for part in (element.text or "").split(","))
            seen.setdefault(key, []).append(ranges)
    # LibreOffice saves a sheet's print titles twice, its rows and columns in either order:
    # copies that hold the same ranges are one name whichever a program reads
    return [
        Finding("name-twice", "", "", f"the defined name {name}", "once", f"{len(texts)} times")
        for (name, _), texts in seen.items()
        if len(set(texts)) > 1
    ]
