"""What GPS does to cost (HR-342 executive summary, §1, §6.3; spec §5): scenario multipliers.

These are the report's planning percentages, not a cost model: each is an editable rate applied
to the user's own baseline of three components. The baseline may be entered, or taken from the
cost model: photography = CFT + TPHC; ground control = targeting, planning and monumentation;
aerial triangulation = measurement, reduction and adjustment (PMRAC).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from .control import METHODS

__all__ = [
    "BASELINE_OUTPUTS",
    "BASELINE_PARTS",
    "SCENARIOS",
    "SavingsRates",
    "baseline_from_model",
    "gps_savings",
]

#: the three parts of the baseline that GPS changes (not the cost model's components)
BASELINE_PARTS = ("photography", "ground control", "aerial triangulation")
SCENARIOS = (*METHODS, "multi-antenna airborne GPS")


@dataclass(frozen=True)
class SavingsRates:
    """The report's estimates, each a fraction of the cost it cuts."""

    gps_control: float = 0.25  # GPS for ground control: -25 % of establishing control
    airborne_control: float = 0.25  # airborne GPS: a further -25 % of ground control
    airborne_triangulation: float = 0.25  # ... and -25 % of aerial triangulation
    multi_antenna: float = 0.25  # multi-antenna: a further 25-50 % off both (low end)


#: each part of the baseline as the model's outputs it sums
BASELINE_OUTPUTS: dict[str, tuple[str, ...]] = {
    "photography": ("CFT", "TPHC"),
    "ground control": ("TPTTC", "TPTLC", "TPTEC", "PPLC", "PMLC", "PMEC", "PMTC"),
    "aerial triangulation": ("PMRAC",),
}
assert tuple(BASELINE_OUTPUTS) == BASELINE_PARTS


def baseline_from_model(outputs: Mapping[str, float]) -> dict[str, float]:
    """The three components of a cost-model estimate."""
    return {part: sum(outputs[s] for s in symbols) for part, symbols in BASELINE_OUTPUTS.items()}


def gps_savings(baseline: Mapping[str, float], rates: SavingsRates) -> dict[str, dict[str, float]]:
    """Each scenario's cost by component: the baseline with the report's cuts applied in turn."""
    photo, control, triangulation = (baseline[c] for c in BASELINE_PARTS)
    gps_control = control * (1 - rates.gps_control)
    airborne_control = gps_control * (1 - rates.airborne_control)
    airborne_tri = triangulation * (1 - rates.airborne_triangulation)
    rows = {
        "conventional": (photo, control, triangulation),
        "GPS ground control": (photo, gps_control, triangulation),
        "airborne GPS": (photo, airborne_control, airborne_tri),
        "multi-antenna airborne GPS": (
            photo,
            airborne_control * (1 - rates.multi_antenna),
            airborne_tri * (1 - rates.multi_antenna),
        ),
    }
    return {name: dict(zip(BASELINE_PARTS, values, strict=True)) for name, values in rows.items()}
