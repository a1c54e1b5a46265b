"""The paper's calibration projects and what the paper and the spec say they cost.

These figures are the paper's and the spec's, typed from ``docs/spec/crossfield-1985.md`` §7,
never computed here: they are what the model is checked against.
"""

from __future__ import annotations

from dataclasses import dataclass

from .estimate import Estimate, run_estimate
from .numbers import money, percent
from .scenario import load_scenario, template_path

__all__ = ["CALIBRATIONS", "Calibration", "calibration_table", "run_calibration"]


@dataclass(frozen=True)
class Calibration:
    """One calibration project: its scenario template and the published figures."""

    template: str
    paper_cost: float
    paper_sigma: float
    reproduced: bool  # whether the model reproduces the paper (Brown does not: spec §7)
    remark: str


CALIBRATIONS: tuple[Calibration, ...] = (
    Calibration(
        "ada_county_1978.toml",
        126_500,
        15_800,
        True,
        "published actual costs $125,000 and $132,000; the paper's text says ± $14,800",
    ),
    Calibration(
        "brown_1976.toml",
        513_000,
        67_000,
        False,
        "known deviation: Table 4's Brown column is the most damaged in the OCR "
        "(docs/spec/crossfield-1985.md §7); "
        "Brown's own estimate $488,000",
    ),
)


def run_calibration(cal: Calibration) -> Estimate:
    """The estimate of one calibration project's shipped scenario."""
    return run_estimate(load_scenario(template_path(cal.template)))


def calibration_table() -> str:
    """A Markdown table of our results beside the paper's, for the README."""
    rows = [
        "| project | paper: cost ± sigma | photocost: cost ± sigma | difference (cost, sigma) "
        "| reproduced | note |",
        "|---|---|---|---|---|---|",
    ]
    for cal in CALIBRATIONS:
        est = run_calibration(cal)
        d_cost = 100 * (est.total / cal.paper_cost - 1)
        d_sigma = 100 * (est.sigma / cal.paper_sigma - 1)
        rows.append(
            f"| {est.scenario.project.name} | {money(cal.paper_cost)} ± {money(cal.paper_sigma)} "
            f"| {money(est.total)} ± {money(est.sigma)} "
            f"| {'+' if d_cost >= 0 else ''}{percent(d_cost)}, "
            f"{'+' if d_sigma >= 0 else ''}{percent(d_sigma)} "
            f"| {'yes' if cal.reproduced else '**no**'} | {cal.remark} |"
        )
    return "\n".join(rows)
