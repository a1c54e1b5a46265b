"""Whether two PDFs of a bid are the same document, whatever day they were printed.

LibreOffice stamps each PDF it writes with its creation time and a fresh document ID. A
rerun with nothing changed gives a file that differs only there, and it must not be refused
as if the user had edited the old one.
"""

from __future__ import annotations

import re
from pathlib import Path

__all__ = ["same_pdf"]

#: what differs between two printings of one document: the time stamps and the document ID
#: (each of a fixed length, so no offset in the cross-reference table moves)
_STAMPS = re.compile(
    rb"/(?:CreationDate|ModDate)\s*\(D:[0-9+\-Z' ]*\)"
    rb"|/ID\s*\[\s*<[0-9A-Fa-f]*>\s*<[0-9A-Fa-f]*>\s*\]"
    rb"|/DocChecksum\s*/[0-9A-Fa-f]+"
    rb"|<xmp:(?:CreateDate|ModifyDate|MetadataDate)>[^<]*<"
    rb"|<xmpMM:(?:DocumentID|InstanceID)>[^<]*<"
)
#: a bid's PDF is some tens of kilobytes: anything far larger is not one of ours
_MOST = 50_000_000


def _unstamped(path: Path) -> bytes | None:
    if path.stat().st_size > _MOST:
        return None
    data = path.read_bytes()
    return _STAMPS.sub(lambda m: b"#" * len(m.group(0)), data) if data.startswith(b"%PDF") else None


def same_pdf(a: Path, b: Path) -> bool:
    """Whether ``a`` and ``b`` are the same PDF but for when and as which copy they were made."""
    try:
        first, second = _unstamped(Path(a)), _unstamped(Path(b))
    except OSError:
        return False
    return first is not None and first == second
