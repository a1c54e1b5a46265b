"""The editable cells a workbook holds beyond its scenario, and what the generator starts them at.

A user may type a new relative step on the Uncertainty sheet, a new flight plan, antenna
figures, a GPS-savings baseline or rates, the Risk sheet's seed or its percentile of choice:
the workbook's formulas use them, and the reference
computes the same cells from them (``build_workbook(..., sheet=...)``), which is how ``verify``
checks the values saved beside them without recomputing the file.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

from ..core.montecarlo import DEFAULT_SEED
from ..core.savings import BASELINE_PARTS, SavingsRates
from ..core.uncertainty import DEFAULT_DELTA
from ..gps.flightplan import FLIGHT_INPUTS, inputs_for
from ..project.alternates import PricedAt
from . import layout as L

if TYPE_CHECKING:
    from ..project.estimate import Estimate

__all__ = ["ANTENNA_INPUTS", "ENTERED_BASELINE", "SheetInputs"]

#: the antenna calculator's four user figures: relative accuracy s_rel (m), angular accuracy
#: wanted s_ang (rad), an installation's separation L (m) and its angular accuracy (arc-minutes)
ANTENNA_INPUTS = (0.005, 0.0001, 2.0, 3.0)
#: the entered baseline the GPS-savings sheet starts with: Iowa DOT's yearly spend (the report)
ENTERED_BASELINE = dict(zip(BASELINE_PARTS, (100_000, 70_000, 20_000), strict=True))


@dataclass(frozen=True)
class SheetInputs:
    """The workbook's editable cells outside the scenario. ``flight`` None: the flight plan
    starts from the scenario's block and H (``gps.flightplan.inputs_for``)."""

    delta: float = DEFAULT_DELTA
    flight: Mapping[str, float] | None = None
    antenna: tuple[float, float, float, float] = ANTENNA_INPUTS
    baseline: str = "model"
    entered: Mapping[str, float] = field(default_factory=lambda: dict(ENTERED_BASELINE))
    rates: SavingsRates = field(default_factory=SavingsRates)
    #: the Risk sheet's seed of the trials and its percentile of choice (1 to 99)
    seed: int = DEFAULT_SEED
    chosen: float = float(L.RISK_CHOSEN_DEFAULT)
    #: what the bid's alternates were priced at (the Alternates sheet's record); None: at
    #: these settings, as a build prices them
    alternates_at: PricedAt | None = None

    def priced_at(self, est: Estimate) -> PricedAt:
        """What ``est``'s alternates are priced at in this workbook."""
        return self.alternates_at or PricedAt.of(est)

    @classmethod
    def from_cells(
        cls,
        delta: float,
        flight: list[float],
        antenna: list[float],
        baseline: str,
        entered: list[float],
        rates: list[float],
    ) -> SheetInputs:
        """From the cells' values in the sheets' order: the flight plan's inputs (L, W, H, f,
        D, FO, LO), the antenna figures, the baseline's kind, the entered baseline and the
        report's four rates."""
        return cls(
            delta=delta,
            flight=dict(zip(FLIGHT_INPUTS, flight, strict=True)),
            antenna=(antenna[0], antenna[1], antenna[2], antenna[3]),
            baseline=baseline,
            entered=dict(zip(BASELINE_PARTS, entered, strict=True)),
            rates=SavingsRates(*rates),
        )

    def plain(self, est: Estimate) -> SheetInputs:
        """The same cells, the flight plan as None when it is the one the generator starts
        from for ``est`` (so a file left as built compares equal to ``SheetInputs()``)."""
        plain = self
        if self.flight is not None and dict(self.flight) == inputs_for(est):
            plain = replace(plain, flight=None)
        if plain.alternates_at is not None and plain.alternates_at == PricedAt.of(est):
            plain = replace(plain, alternates_at=None)
        return plain
