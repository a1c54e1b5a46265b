"""Open a workbook from elsewhere: checked first (:mod:`.untrusted`), parsed from memory.

The one door through which ``verify``, ``extract`` and ``build --from`` take a workbook they
did not write; the file itself is never opened for writing.
"""

from __future__ import annotations

import io
import warnings
from pathlib import Path

import openpyxl
from openpyxl.workbook.workbook import Workbook

from .untrusted import WorkbookRefused, read_untrusted

__all__ = ["load_untrusted", "workbook_from_bytes"]


#: what openpyxl raises on a part that passed the checks but does not make a workbook (a bad
#: style or string index, an attribute of the wrong type, a part it cannot place, XML that
#: lxml refuses though it is well formed: a namespace that is not a URI)
_PARSE_ERRORS = (
    ValueError, KeyError, IndexError, TypeError, AttributeError, EOFError, SyntaxError,
)  # fmt: skip


def workbook_from_bytes(data: bytes, data_only: bool = False, shown: str = "workbook") -> Workbook:
    """Parse workbook bytes that :func:`~.untrusted.read_untrusted` has checked;
    :class:`WorkbookRefused` when they do not make a workbook."""
    with warnings.catch_warnings():  # a file saved by Gnumeric has no default style: harmless
        warnings.filterwarnings("ignore", "Workbook contains no default style")
        try:
            return openpyxl.load_workbook(io.BytesIO(data), data_only=data_only)
        except _PARSE_ERRORS as error:
            kind = type(error).__name__
            raise WorkbookRefused(
                shown, f"cannot be read as a workbook ({kind}: {error})"
            ) from error


def load_untrusted(path: Path, data_only: bool = False) -> Workbook:
    """Open a workbook from elsewhere: checked first, parsed from memory, never written."""
    return workbook_from_bytes(read_untrusted(Path(path)), data_only, str(path))
