"""SYNTHETIC VBA projects for the tests: an .xlsm's ``xl/vbaProject.bin`` written from scratch.

Excel is not available here, so the accepted .xlsm fixtures are built by this helper and say
so: they are not files Excel saved (the Excel-saved one is xlwings' own quickstart.xlsm,
vendored in tests/fixtures). What is written follows the specifications closely enough for
olefile and oletools, which is all verify reads them with:

- an OLE compound file ([MS-CFB], version 3: 512-byte sectors, every stream under 4,096 bytes
  in the mini stream), one FAT sector;
- a VBA project ([MS-OVBA]): the ``PROJECT`` stream, ``VBA/_VBA_PROJECT`` without compiled code
  (version 0xFFFF: Excel would compile the source), ``VBA/dir`` and one stream a module, the
  module's source at offset 0. Compressed containers hold literal tokens only (a chunk of at
  most 3,640 bytes: valid for a decompressor, though Excel's own chunks hold 4,096).
"""

from __future__ import annotations

import io
import re
import struct
import zipfile
from pathlib import Path

SECTOR, MINI, CUTOFF = 512, 64, 4096
END, FREE, FATSECT, NOSTREAM = 0xFFFFFFFE, 0xFFFFFFFF, 0xFFFFFFFD, 0xFFFFFFFF
MAGIC = bytes.fromhex("D0CF11E0A1B11AE1")

#: the libraries an Excel project references (LibIds as Excel writes them)
STDOLE = (
    "stdole",
    "*\\G{00020430-0000-0000-C000-000000000046}#2.0#0#C:\\Windows\\System32\\stdole2.tlb"
    "#OLE Automation",
)
XLWINGS_REFERENCE = (
    "*\\CC:\\Users\\surveyor\\AppData\\Roaming\\Microsoft\\Excel\\XLSTART\\xlwings.xlam"
)
DOCUMENT = (
    'Attribute VB_Name = "{name}"\n'
    'Attribute VB_Base = "0{{00020819-0000-0000-C000-000000000046}}"\n'
    "Attribute VB_GlobalNameSpace = False\nAttribute VB_Creatable = False\n"
    "Attribute VB_PredeclaredId = True\nAttribute VB_Exposed = True\n"
    "Attribute VB_TemplateDerived = False\nAttribute VB_Customizable = True\n"
)


def compress(data: bytes) -> bytes:
    """An MS-OVBA compressed container of ``data``: literal tokens only."""
    out = bytearray(b"\x01")
    for at in range(0, len(data), 3640):
        chunk = data[at : at + 3640]
        body = bytearray()
        for group in range(0, len(chunk), 8):
            body += b"\x00" + chunk[group : group + 8]  # a flag byte: eight literals
        out += struct.pack("<H", (len(body) + 2 - 3) | 0x3000 | 0x8000) + body
    return bytes(out)


def _record(ident: int, data: bytes) -> bytes:
    return struct.pack("<HI", ident, len(data)) + data


def _utf16(text: str) -> bytes:
    return text.encode("utf-16-le")


def dir_stream(modules: list[tuple[str, bool]], references: list[tuple[str, str]]) -> bytes:
    """The ``dir`` stream (decompressed) of a project of ``modules`` (name, is a document
    module) and registered ``references`` (name, LibId); the xlwings add-in is referenced
    as a project when ``XLWINGS_REFERENCE`` is among them (name "xlwings")."""
    out = bytearray()
    out += _record(0x0001, struct.pack("<I", 3))  # SYSKIND: 64-bit Windows
    out += _record(0x0002, struct.pack("<I", 0x0409))  # LCID
    out += _record(0x0014, struct.pack("<I", 0x0409))  # LCIDINVOKE
    out += _record(0x0003, struct.pack("<H", 1252))  # CODEPAGE
    out += _record(0x0004, b"VBAProject")
    out += _record(0x0005, b"") + _record(0x0040, b"")  # DOCSTRING
    out += _record(0x0006, b"") + _record(0x003D, b"")  # HELPFILEPATH
    out += _record(0x0007, struct.pack("<I", 0))  # HELPCONTEXT
    out += _record(0x0008, struct.pack("<I", 0))  # LIBFLAGS
    out += struct.pack("<HIIH", 0x0009, 4, 1, 0)  # VERSION (its size field says 4)
    out += _record(0x000C, b"") + _record(0x003C, b"")  # CONSTANTS
    for name, libid in references:
        out += _record(0x0016, name.encode()) + _record(0x003E, _utf16(name))
        raw = libid.encode("latin-1")
        if libid.startswith("*\\C"):  # REFERENCEPROJECT: absolute and relative LibId
            body = struct.pack("<I", len(raw)) + raw + struct.pack("<I", len(raw)) + raw
            out += _record(0x000E, body + struct.pack("<IH", 1, 0))
        else:  # REFERENCEREGISTERED
            out += _record(0x000D, struct.pack("<I", len(raw)) + raw + struct.pack("<IH", 0, 0))
    out += _record(0x000F, struct.pack("<H", len(modules)))
    out += _record(0x0013, struct.pack("<H", 0xFFFF))  # PROJECTCOOKIE
    for name, document in modules:
        out += _record(0x0019, name.encode()) + _record(0x0047, _utf16(name))
        out += _record(0x001A, name.encode()) + _record(0x0032, _utf16(name))
        out += _record(0x001C, b"") + _record(0x0048, b"")  # DOCSTRING
        out += _record(0x0031, struct.pack("<I", 0))  # the source at offset 0
        out += _record(0x001E, struct.pack("<I", 0))  # HELPCONTEXT
        out += _record(0x002C, struct.pack("<H", 0xFFFF))  # COOKIE
        out += _record(0x0022 if document else 0x0021, b"")
        out += _record(0x002B, b"")  # the module's terminator
    out += struct.pack("<HI", 0x0010, 0)  # the stream's terminator
    return bytes(out)


def project_stream(modules: list[tuple[str, bool]]) -> bytes:
    lines = ['ID="{00000000-0000-0000-0000-000000000000}"']
    for name, document in modules:
        lines.append(f"Document={name}/&H00000000" if document else f"Module={name}")
    lines += ['Name="VBAProject"', 'HelpContextID="0"', 'VersionCompatible32="393222000"', ""]
    lines += [
        "[Host Extender Info]",
        "&H00000001={3832D640-CF90-11CF-8E43-00A0C911005A};VBE;&H00000000",
        "",
    ]
    return "\r\n".join(lines).encode("latin-1") + b"\r\n"


def compound_file(streams: dict[str, bytes]) -> bytes:
    """An OLE compound file holding ``streams`` ("VBA/dir": a stream in the VBA storage)."""
    ministream, minifat, starts = bytearray(), [], {}
    for path, data in streams.items():
        assert len(data) < CUTOFF, (path, len(data))
        count = max(1, -(-len(data) // MINI))
        starts[path] = len(minifat)
        minifat += [len(minifat) + i + 1 for i in range(count - 1)] + [END]
        ministream += data.ljust(count * MINI, b"\x00")
    # the directory: root, then each storage and stream; siblings as a balanced tree
    entries = [{"name": "Root Entry", "type": 5, "children": []}]
    storages = {"": 0}
    for path in streams:
        parent = ""
        for part in path.split("/")[:-1]:
            key = f"{parent}/{part}".strip("/")
            if key not in storages:
                storages[key] = len(entries)
                entries.append({"name": part, "type": 1, "children": []})
                entries[storages[parent]]["children"].append(storages[key])
            parent = key
        index = len(entries)
        entries.append({"name": path.split("/")[-1], "type": 2, "children": [], "path": path})
        entries[storages[parent]]["children"].append(index)
    for entry in entries:
        entry.update(left=NOSTREAM, right=NOSTREAM, child=NOSTREAM)

    def order(i: int) -> tuple[int, str]:
        return (len(entries[i]["name"]), entries[i]["name"].upper())

    def tree(items: list[int]) -> int:
        if not items:
            return NOSTREAM
        items = sorted(items, key=order)
        mid = len(items) // 2
        entries[items[mid]]["left"] = tree(items[:mid])
        entries[items[mid]]["right"] = tree(items[mid + 1 :])
        return items[mid]

    for entry in entries:
        entry["child"] = tree(entry["children"])
    n_dir = -(-len(entries) // 4)
    n_minifat = -(-len(minifat) * 4 // SECTOR)
    n_mini = -(-len(ministream) // SECTOR)
    first_dir, first_minifat, first_mini = 1, 1 + n_dir, 1 + n_dir + n_minifat
    total = first_mini + n_mini
    assert total <= SECTOR // 4  # one FAT sector
    fat = [FATSECT]
    for first, count in ((first_dir, n_dir), (first_minifat, n_minifat), (first_mini, n_mini)):
        fat += [first + i + 1 for i in range(count - 1)] + [END]
    fat += [FREE] * (SECTOR // 4 - len(fat))
    directory = bytearray()
    for entry in entries:
        name = _utf16(entry["name"])
        if entry["type"] == 5:
            start, size = first_mini, len(ministream)
        elif entry["type"] == 2:
            start, size = starts[entry["path"]], len(streams[entry["path"]])
        else:
            start, size = 0, 0
        directory += name.ljust(64, b"\x00") + struct.pack(
            "<HBBIII16sIQQIQ",
            len(name) + 2,
            entry["type"],
            1,  # black
            entry["left"],
            entry["right"],
            entry["child"],
            b"\x00" * 16,
            0,
            0,
            0,
            start,
            size,
        )
    while len(directory) % SECTOR:
        directory += (b"\x00" * 64) + struct.pack(
            "<HBBIII16sIQQIQ", 0, 0, 0, NOSTREAM, NOSTREAM, NOSTREAM, b"\x00" * 16, 0, 0, 0, 0, 0
        )
    minifat_bytes = struct.pack(f"<{len(minifat)}I", *minifat)
    minifat_bytes += struct.pack("<I", FREE) * ((n_minifat * SECTOR - len(minifat_bytes)) // 4)
    header = MAGIC + b"\x00" * 16 + struct.pack(
        "<HHHHH6sIIIIIIIII",
        0x003E, 3, 0xFFFE, 9, 6, b"\x00" * 6,
        0, 1, first_dir, 0, CUTOFF, first_minifat, n_minifat, END, 0,
    )  # fmt: skip
    header += struct.pack("<I", 0) + struct.pack("<I", FREE) * 108
    body = struct.pack(f"<{len(fat)}I", *fat) + bytes(directory) + minifat_bytes
    body += bytes(ministream).ljust(n_mini * SECTOR, b"\x00")
    return header + body


def vba_project(
    modules: dict[str, str],
    documents: tuple[str, ...] = ("ThisWorkbook", "Sheet1"),
    references: list[tuple[str, str]] | None = None,
) -> bytes:
    """A ``vbaProject.bin``: standard ``modules`` (name → source), empty document modules,
    and the references (stdole and the xlwings add-in unless given)."""
    references = [STDOLE, ("xlwings", XLWINGS_REFERENCE)] if references is None else references
    listed = [(name, True) for name in documents] + [(name, False) for name in modules]
    sources = {name: DOCUMENT.format(name=name) for name in documents}
    for name, text in modules.items():
        head = f'Attribute VB_Name = "{name}"\n'
        sources[name] = text if text.startswith("Attribute VB_Name") else head + text
    streams = {
        "PROJECT": project_stream(listed),
        "VBA/_VBA_PROJECT": struct.pack("<HHBH", 0x61CC, 0xFFFF, 0, 0),
        "VBA/dir": compress(dir_stream(listed, references)),
    }
    for name, source in sources.items():
        text = source.replace("\r\n", "\n").replace("\n", "\r\n").encode("cp1252")
        streams[f"VBA/{name}"] = compress(text)
    return compound_file(streams)


def as_xlsm(xlsx: Path, project: bytes, target: Path) -> Path:
    """The workbook ``xlsx`` with ``project`` as its VBA project, saved as the .xlsm
    ``target``: the content types and the workbook's relationship an .xlsm has."""
    with zipfile.ZipFile(xlsx) as src:
        parts = {name: src.read(name) for name in src.namelist()}
    types = parts["[Content_Types].xml"].decode()
    types = types.replace(
        "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml",
        "application/vnd.ms-excel.sheet.macroEnabled.main+xml",
    )
    types = re.sub(
        "(<Types[^>]*>)",
        r'\1<Default Extension="bin" ContentType="application/vnd.ms-office.vbaProject"/>',
        types,
        count=1,
    )
    parts["[Content_Types].xml"] = types.encode()
    rels = parts["xl/_rels/workbook.xml.rels"].decode()
    rels = rels.replace(
        "</Relationships>",
        '<Relationship Id="rIdVBA" Type="http://schemas.microsoft.com/office/2006/relationships/'
        'vbaProject" Target="vbaProject.bin"/></Relationships>',
    )
    parts["xl/_rels/workbook.xml.rels"] = rels.encode()
    parts["xl/vbaProject.bin"] = project
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as dst:
        for name, data in parts.items():
            dst.writestr(name, data)
    target.write_bytes(buffer.getvalue())
    return target
