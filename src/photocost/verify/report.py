"""Verification reports for people (text, a summary table), programs (JSON) and CI (JUnit)."""

from __future__ import annotations

from xml.etree.ElementTree import Element, SubElement, tostring

from ..project.numbers import count as counted
from .findings import Report

__all__ = ["junit_xml", "report_text", "summary_table"]

_STATUS = ("OK", "FINDINGS", "REFUSED")
#: findings of one kind listed by the text report (``--json`` lists every one)
LISTED_PER_KIND = 25


def report_text(report: Report) -> str:
    """One file's verdict and findings."""
    lines = [f"{report.path}: {_STATUS[report.status]}"]
    if report.refused:
        lines.append(f"  {report.refused}")
    listed: dict[str, int] = {}
    for finding in report.findings:
        listed[finding.kind] = listed.get(finding.kind, 0) + 1
        if listed[finding.kind] <= LISTED_PER_KIND:
            lines.append(f"  - {finding.message}")
    for kind, count in listed.items():
        if count > LISTED_PER_KIND:
            lines.append(
                f"  - … and {count - LISTED_PER_KIND:,} more {kind} findings (--json lists all)"
            )
    if report.engines and not report.refused:
        lines.append(
            f"  recomputed with {' and '.join(report.engines)}: largest relative difference "
            f"from the reference {report.largest_difference:.1e}"
        )
    lines += [f"  note: {note}" for note in report.notes]
    return "\n".join(lines)


def summary_table(reports: list[Report]) -> str:
    """One row per file: status, findings, largest difference; and the totals."""
    width = max([len("file"), *(len(r.path) for r in reports)])
    lines = [f"{'file':<{width}}  {'status':<8}  {'findings':>8}  {'largest diff':>12}"]
    for r in reports:
        diff = f"{r.largest_difference:.1e}" if r.engines else "–"
        lines.append(f"{r.path:<{width}}  {_STATUS[r.status]:<8}  {len(r.findings):>8}  {diff:>12}")
    counts = [sum(r.status == s for r in reports) for s in range(3)]
    lines.append(
        f"{len(reports)} files: {counts[0]} OK, {counts[1]} with findings, {counts[2]} refused"
    )
    return "\n".join(lines)


def junit_xml(reports: list[Report]) -> bytes:
    """JUnit XML: one test case per workbook, a failure for findings, an error for a refusal."""
    suite = Element(
        "testsuite",
        name="photocost verify",
        tests=str(len(reports)),
        failures=str(sum(r.status == 1 for r in reports)),
        errors=str(sum(r.status == 2 for r in reports)),
    )
    for r in reports:
        case = SubElement(suite, "testcase", classname="photocost.verify.verifier", name=r.path)
        if r.refused:
            SubElement(case, "error", message=r.refused).text = r.refused
        elif r.findings:
            text = "\n".join(f.message for f in r.findings)
            SubElement(case, "failure", message=counted(len(r.findings), "finding")).text = text
    return tostring(suite, encoding="utf-8", xml_declaration=True)
