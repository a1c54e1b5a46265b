"""Firm, client and bid texts for layout tests: ordinary words at a length, and the US
corridor job with some of its texts replaced (every text at its limit, or what the README says
one page holds)."""

from __future__ import annotations

import re
from pathlib import Path

from photocost.project.bid_terms import LIST_SLOTS
from photocost.project.scenario import parse_scenario
from photocost.project.text_limits import ITEM_CHARACTERS, TEXT_LIMITS

ROOT = Path(__file__).resolve().parent.parent
US_JOB = ROOT / "tests" / "scenarios" / "us_corridor.toml"


def text_of(characters: int, lines: int = 1) -> str:
    """Ordinary words filling ``characters`` on ``lines`` lines."""
    words = ["control", "survey", "photogrammetry", "corridor", "monument", "targets", "adjustment"]
    per_line = characters // lines
    out = []
    for k in range(lines):
        line, i = "", k
        while len(line) + len(words[i % len(words)]) + 1 <= per_line - (1 if k < lines - 1 else 0):
            line = f"{line} {words[i % len(words)]}".strip()
            i += 1
        out.append(line.ljust(per_line - (1 if k < lines - 1 else 0), "x"))
    return "\n".join(out)


def toml_value(value: object) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(toml_value(v) for v in value) + "]"
    return '"' + str(value).replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def scenario_with(path: Path, fields: dict[str, object]) -> Path:
    """The US corridor job with ``fields`` ("firm.registration", ...) replaced or added."""
    text = US_JOB.read_text(encoding="utf-8")
    for field, value in fields.items():
        table, key = field.split(".")
        line = f"{key} = {toml_value(value)}"
        pattern = re.compile(rf"^{key} = .*$", re.M)
        start = text.index(f"[{table}]")
        end = text.find("\n[", start + 1)
        body = text[start:end]
        if pattern.search(body):
            body = pattern.sub(lambda _, line=line: line, body, count=1)
        else:
            body += f"{line}\n"
        text = text[:start] + body + text[end:]
    parse_scenario(text)  # within every limit
    path.write_text(text, encoding="utf-8")
    return path


def longest() -> dict[str, object]:
    """Every field the bid prints at its limit: its characters on its lines."""
    fields: dict[str, object] = {
        field: text_of(*limit)
        for field, limit in TEXT_LIMITS.items()
        if field.split(".")[0] in ("project", "firm")
        or field in ("bid.scope", "bid.schedule", "bid.payment_terms", "bid.estimator")
    }
    fields["bid.number"] = "SRG-2026-014-R03"  # a real number at its limit
    assert len(fields["bid.number"]) == TEXT_LIMITS["bid.number"][0]
    fields["bid.assumptions"] = [text_of(ITEM_CHARACTERS) for _ in range(LIST_SLOTS)]
    fields["bid.exclusions"] = [text_of(ITEM_CHARACTERS) for _ in range(LIST_SLOTS)]
    return fields


def ordinary() -> dict[str, object]:
    """What the README says one page holds: a four-line address, a 120-character registration,
    four lines of scope, four assumptions and four exclusions of a line each."""
    return {
        "project.client_address": text_of(160, 4),
        "firm.registration": text_of(120),
        "bid.scope": text_of(360, 4),
        "bid.assumptions": [text_of(90) for _ in range(4)],
        "bid.exclusions": [text_of(90) for _ in range(4)],
    }
