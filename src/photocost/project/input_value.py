"""One input as a scenario gives it: its value, its 1-sigma, where it comes from, the unit it
was typed in and how it is distributed."""

from __future__ import annotations

from dataclasses import dataclass

from ..core.distributions import NORMAL, Spread

__all__ = ["InputValue"]


@dataclass(frozen=True)
class InputValue:
    """One input: its value, its 1-sigma uncertainty, and where the number comes from."""

    value: float
    sigma: float
    source: str | None = None
    note: str | None = None
    #: the unit the value was typed in (``km2``), the model's numbers above converted from it;
    #: None: the model's own unit
    unit: str | None = None
    #: how the uncertainty is distributed: the paper's normal unless the scenario names one
    #: (then ``sigma`` is that distribution's own standard deviation)
    spread: Spread = NORMAL
