"""One form for every XML part the generator writes, whichever serialiser openpyxl used.

openpyxl serialises with lxml when it is importable and with the standard library otherwise,
and the two write the same content differently: lxml declares a namespace on each element
that uses it (``<c:chart xmlns:c="…" r:id="…"/>``), writes non-ASCII text as character
references and an empty text as ``<c …></c>``; the standard library declares namespaces on the
root, writes UTF-8 and ``<c …/>``. So the same scenario made different files on two machines,
and Gnumeric's reader dropped every chart of the lxml form ("Dropping missing object", issue
40). :func:`canonical` rewrites a part in one form, the one Excel writes: every namespace
declared on the root (sorted, the default first), UTF-8 text, an element without content
closed as ``<x/>``, attributes in their order with the same escapes. Only the form changes:
every element, attribute and text means what it meant.
"""

from __future__ import annotations

import os
import re
import time
import zipfile
from xml.parsers import expat

__all__ = ["EPOCH_VARIABLE", "canonical", "entry", "part"]

#: the reproducible-builds convention: when set (seconds since 1970), the package's stated
#: creation and modification time; otherwise they are the time of the build
EPOCH_VARIABLE = "SOURCE_DATE_EPOCH"
#: every zip entry's date (a zip's dates are not the document's: those are in docProps)
_ENTRY_DATE = (1980, 1, 1, 0, 0, 0)
_STAMP = re.compile(rb"(<dcterms:(?:created|modified)\b[^>]*>)[^<]*(<)")

_TEXT = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", "\r": "&#13;"})
_ATTRIBUTE = str.maketrans(
    {
        "&": "&amp;",
        "<": "&lt;",
        ">": "&gt;",
        '"': "&quot;",
        "\t": "&#9;",
        "\n": "&#10;",
        "\r": "&#13;",
    }
)


def _declarations(data: bytes) -> dict[str, str] | None:
    """Every namespace declaration of the part, prefix → URI ("" the default); None when one
    prefix is bound to two URIs in different places (then none can move to the root)."""
    bound: dict[str, str] = {}
    clash = False

    def start(prefix: str | None, uri: str | None) -> None:
        nonlocal clash
        if bound.setdefault(prefix or "", uri or "") != (uri or ""):
            clash = True

    parser = expat.ParserCreate(namespace_separator=" ")
    parser.StartNamespaceDeclHandler = start
    parser.Parse(data, True)
    return None if clash else bound


def canonical(data: bytes) -> bytes:
    """The XML part ``data`` in the one form (module docstring); its XML declaration, when it
    has one, written as ``<?xml version="1.0" encoding="UTF-8"?>``."""
    hoist = _declarations(data)
    out: list[str] = []
    open_tag = False  # the last start tag is not yet closed: it may yet end as "/>"
    depth = 0

    def xml_declaration(version: str, encoding: str | None, standalone: int) -> None:
        alone = {1: ' standalone="yes"', 0: ' standalone="no"'}.get(standalone, "")
        out.append(f'<?xml version="{version}" encoding="UTF-8"{alone}?>\n')

    def start(name: str, attributes: list[str]) -> None:
        nonlocal open_tag, depth
        if open_tag:
            out.append(">")
        pairs = list(zip(attributes[::2], attributes[1::2], strict=True))
        declared = [(k, v) for k, v in pairs if k == "xmlns" or k.startswith("xmlns:")]
        others = [(k, v) for k, v in pairs if not (k == "xmlns" or k.startswith("xmlns:"))]
        if hoist is not None:
            declared = [] if depth else [(_attribute(p), u) for p, u in sorted(hoist.items())]
        else:
            declared.sort()
        text = "".join(f' {k}="{v.translate(_ATTRIBUTE)}"' for k, v in declared + others)
        out.append(f"<{name}{text}")
        open_tag, depth = True, depth + 1

    def end(name: str) -> None:
        nonlocal open_tag, depth
        out.append("/>" if open_tag else f"</{name}>")
        open_tag, depth = False, depth - 1

    def characters(text: str) -> None:
        nonlocal open_tag
        if open_tag:
            out.append(">")
            open_tag = False
        out.append(text.translate(_TEXT))

    parser = expat.ParserCreate()  # names as written: prefixes kept, declarations attributes
    parser.ordered_attributes = True
    parser.buffer_text = True
    parser.XmlDeclHandler = xml_declaration
    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = characters
    parser.Parse(data, True)
    return "".join(out).encode("utf-8")


def _attribute(prefix: str) -> str:
    return f"xmlns:{prefix}" if prefix else "xmlns"


def entry(name: str) -> zipfile.ZipInfo:
    """The zip entry of part ``name``: dated :data:`_ENTRY_DATE`, deflated."""
    info = zipfile.ZipInfo(name, _ENTRY_DATE)
    info.compress_type = zipfile.ZIP_DEFLATED
    return info


def part(name: str, content: bytes) -> bytes:
    """Part ``name`` as the generator saves it: an XML part in the one form, its stated times
    (``docProps/core.xml``) those of :data:`EPOCH_VARIABLE` when it is set."""
    if not name.endswith((".xml", ".rels")):
        return content
    content = canonical(content)
    epoch = os.environ.get(EPOCH_VARIABLE)
    if name == "docProps/core.xml" and epoch and epoch.isdigit():
        stamp = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(int(epoch))).encode()
        content = _STAMP.sub(lambda m: m.group(1) + stamp + m.group(2), content)
    return content
