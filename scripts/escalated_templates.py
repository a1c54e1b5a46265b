"""Write the calibration projects escalated to present-day prices (templates/*_2024.toml),
and their money inputs at those prices under each in templates/blank.toml.

    python scripts/escalated_templates.py

Each is `photocost escalate TEMPLATE --to 2024`: the latest full year of the CPI-U the `cpi`
package bundles when this was written. tests/project/test_escalation.py fails when a committed file
differs from what escalate gives now.
"""

from __future__ import annotations

import re
from pathlib import Path

from photocost.project.escalation import INDEX_NAME, escalate
from photocost.project.scenario import load_scenario, template_path
from photocost.project.scenario_toml import scenario_toml

TEMPLATES = Path(__file__).resolve().parents[1] / "templates"
#: the year the templates are escalated to, and the templates escalated
YEAR = 2024
ESCALATED = {"ada_county_1978.toml": "ada_county_2024.toml", "brown_1976.toml": "brown_2024.toml"}


def text(source: str) -> str:
    scenario, done = escalate(load_scenario(template_path(source)), YEAR)
    head = (
        f"# {source} at {YEAR} prices: its money inputs escalated by {INDEX_NAME},\n"
        f"# {done.from_year} {done.from_index:g} to {YEAR} {done.to_index:g} (× {done.factor:.4f});"
        " a fallback: put in your own rates where you know them\n"
    )
    return head + scenario_toml(scenario).replace(
        "# photocost scenario, extracted from a workbook\n", ""
    )


#: the blank template's line under a money input that gives the projects' present-day values
PRESENT = "#   at {year} prices (CPI-U): Ada County {ada}; Brown {brown}\n"


def blank_text() -> str:
    """templates/blank.toml with each money input's calibration values at :data:`YEAR`'s
    prices below the paper's (the line replaced where it is already there)."""
    from photocost.core.catalogue import INPUTS
    from photocost.project.numbers import number

    ada, brown = (escalate(load_scenario(template_path(name)), YEAR)[0] for name in ESCALATED)
    lines = (TEMPLATES / "blank.toml").read_text(encoding="utf-8").splitlines(keepends=True)
    lines = [line for line in lines if not line.startswith(PRESENT.split("{year}")[0])]
    out, symbol = [], None
    for line in lines:
        out.append(line)
        if (found := re.match(r"# ([A-Z]+): ", line)) is not None:
            symbol = found.group(1)
        spec = next((s for s in INPUTS if s.symbol == symbol), None)
        if spec is not None and spec.kind == "cost" and line.startswith("#   the paper's projects"):
            out.append(
                PRESENT.format(
                    year=YEAR,
                    ada=number(ada.inputs[symbol].value),
                    brown=number(brown.inputs[symbol].value),
                )
            )
    return "".join(out)


def main() -> None:
    for source, target in ESCALATED.items():
        (TEMPLATES / target).write_text(text(source), encoding="utf-8")
        print(f"wrote templates/{target}")
    (TEMPLATES / "blank.toml").write_text(blank_text(), encoding="utf-8")
    print("wrote templates/blank.toml")


if __name__ == "__main__":
    main()
