"""The package stage: what the package, its elements and its formula texts show before the
workbook is loaded, which is all that decides whether LibreOffice may open it."""

from __future__ import annotations

import io
import zipfile

from ...boundary.untrusted import Checked
from ..findings import Finding
from .cell_syntax import cells_twice, number_syntax
from .element_audit import audit_elements
from .package_audit import audit_parts
from .reach_audit import reach_findings

__all__ = ["first_findings"]


def first_findings(
    checked: Checked, package: zipfile.ZipFile | None = None, vba: bool = False
) -> list[Finding]:
    """What the package, its elements and its formula texts show before the workbook is
    loaded: all that decides whether LibreOffice may open it."""
    package = package or zipfile.ZipFile(io.BytesIO(checked.data))
    return (
        audit_parts(package, vba=vba)
        + audit_elements(checked.census)
        + reach_findings(checked.census)
        + number_syntax(checked.census, package)
        + cells_twice(checked.census, package)
    )
