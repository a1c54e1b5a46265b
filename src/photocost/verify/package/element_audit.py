"""The elements of a workbook's sheets and workbook part, by allow-list.

openpyxl reads what it models and drops the rest without a word, so a part can carry what the
audit of cells never sees: a scenario that swaps the inputs, a protected range that opens the
formulas to editing, an AutoFilter or a custom view that hides rows, a hyperlink, an ActiveX
control, an XLM macro sheet's function group. Every element of the SpreadsheetML namespace in
a worksheet or the workbook part must therefore be one the generator writes or one an honest
save by Excel, LibreOffice or Gnumeric writes for such a workbook (the lists, as data, are
:mod:`.element_tables`'s, each tested against the generator's files and the programs' saves);
anything else is ``unknown-content``, naming the part and the element. A few attributes change
what a formula or a name is, or what a view shows: their values are allowed by list (a data
table's formula, an XLM macro name, a sheet showing its formulas or hiding its zeros or rows,
a hidden workbook window).

A drawing holds a chart in its frame and nothing else: no shape, text box, picture or
hyperlink, no macro on the frame. Elements of other namespaces are the programs' extensions
(Excel's ``x14ac``, ``xr``, ``mc``, ``a16``): what of them can change what shows or what a cell
accepts, a conditional format or a data validation in an extension list, is audited apart
(:mod:`.package_audit`); an extension list's extensions are allowed by their URI
(:mod:`.extensions`).
"""

from __future__ import annotations

from ...boundary.untrusted import Census
from ..findings import Finding
from . import extensions
from .element_tables import (
    ANY_ELEMENT,
    ATTRIBUTES,
    ATTRIBUTES_ELSE,
    EXTENSION,
    LOOSE,
    MAIN,
    OWN_ATTRIBUTES,
    PARTS,
    PREFIXES,
    RICH,
    VALUES,
    WATCHED,
)

__all__ = ["WATCHED", "audit_elements"]


def _allowed(part: str) -> dict[str, frozenset[str]] | None:
    return next((lists for pattern, lists in PARTS if pattern.fullmatch(part)), None)


def _shown(name: str) -> str:
    """An attribute's name as a finding shows it: ``r:id``, ``x14ac:dyDescent``."""
    namespace, _, local = name.rpartition("}")
    prefix = PREFIXES.get(namespace.lstrip("{"), namespace.lstrip("{"))
    return f"{prefix}:{local}" if namespace else local


def _elements(part: str, census: Census, allowed: dict[str, frozenset[str]]) -> list[Finding]:
    """Each element of the part on its namespace's list: the part's own lists, or what the
    allowed extensions hold (:data:`.extensions.CONTENT`); outside any extension, a
    namespace not on the part's lists only as :data:`LOOSE` allows."""
    findings = []
    outside = census.outside.get(part, set())
    for tag in sorted(census.elements[part]):
        namespace, _, local = tag.rpartition("}")
        namespace = namespace.lstrip("{")
        names = allowed.get(namespace)
        if names is None:
            names = extensions.CONTENT.get(namespace)
        if names is not None and local in names:
            continue
        if names is not None:
            findings.append(
                Finding("unknown-content", "", "", f"an element of {part}", "none", local)
            )
        elif tag not in outside:  # only in extensions, in a namespace none of them holds
            findings.append(Finding(
                "unknown-content", "", "", f"an element of {part}, in an extension", "none", tag
            ))  # fmt: skip
    for tag in sorted(outside):
        namespace, _, local = tag.rpartition("}")
        namespace = namespace.lstrip("{")
        if namespace in allowed or local in LOOSE.get(namespace, ()):
            continue
        what = f"an element of {part}, outside any extension"
        shown = f"{PREFIXES[namespace]}:{local}" if namespace in PREFIXES else tag
        findings.append(Finding("unknown-content", "", "", what, "none", shown))
    if f"{{{MAIN}}}rPr" in census.elements[part] and RICH.fullmatch(part):  # none of ours
        what = f"rich text in {part}"
        findings.append(Finding("presentation", "", "", what, "none", "runs of their own format"))
    return findings


def _attributes(part: str, census: Census, allowed: dict[str, frozenset[str]]) -> list[Finding]:
    """Each attribute of an allowed element on the element's list."""
    findings = []
    attributes = OWN_ATTRIBUTES.get(part, ATTRIBUTES)
    for tag, name in sorted(census.attributes.get(part, ())):
        namespace, _, local = tag.rpartition("}")
        namespace = namespace.lstrip("{")
        if name in ANY_ELEMENT:
            continue
        if namespace in allowed:
            if local not in allowed[namespace]:
                continue  # an element of its own finding
            listed = attributes.get(namespace, {}).get(local, ATTRIBUTES_ELSE.get(namespace, ()))
        elif namespace in extensions.CONTENT:
            listed = extensions.CONTENT[namespace].get(local, frozenset())
            if local not in extensions.CONTENT[namespace] or listed is None:
                continue  # an element of its own finding, or one audited apart
        else:
            continue
        if name not in listed:
            what = f"an attribute of {local} in {part}"
            findings.append(Finding("unknown-content", "", "", what, "none", _shown(name)))
    return findings


def _values(census: Census) -> list[Finding]:
    """Each watched attribute's value on its list, and each extension's URI allowed."""
    findings = []
    for part, element, attribute, value in sorted(census.values):
        if (element, attribute) == EXTENSION:
            if not extensions.allowed(value):
                what = f"an extension in {part}"
                got = extensions.named(value)
                findings.append(Finding("unknown-content", "", "", what, "none of its kind", got))
            continue
        allowed_values, kind = VALUES[(element, attribute)]
        if value.strip().lower() not in allowed_values:
            what = f"{element}'s {attribute} in {part}"
            findings.append(Finding(kind, "", "", what, "as built", value))
    return findings


def audit_elements(census: Census) -> list[Finding]:
    """Findings of the elements, their attributes and the watched attributes' values that the
    untrusted read recorded (:class:`~photocost.boundary.untrusted.Census`)."""
    findings = []
    for part in sorted(census.elements):
        allowed = _allowed(part)
        if allowed is not None:
            findings += _elements(part, census, allowed) + _attributes(part, census, allowed)
    return findings + _values(census)
