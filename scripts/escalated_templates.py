"""Write the calibration projects escalated to present-day prices (templates/*_2024.toml).

    python scripts/escalated_templates.py

Each is `photocost escalate TEMPLATE --to 2024`: the latest full year of the CPI-U the `cpi`
package bundles when this was written. tests/test_escalation.py fails when a committed file
differs from what escalate gives now.
"""

from __future__ import annotations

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


def main() -> None:
    for source, target in ESCALATED.items():
        (TEMPLATES / target).write_text(text(source), encoding="utf-8")
        print(f"wrote templates/{target}")


if __name__ == "__main__":
    main()
