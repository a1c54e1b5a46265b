"""A firm's cost factors on the model's tasks: what its completed jobs say the model misses.

A :class:`Calibration` is a few lognormal factors (``photocost calibrate`` learns them from a
ledger of completed jobs; docs/history.md), each on one task of :data:`~.catalogue.TASKS` or on
all the work at once. With it, the direct cost a bid prices is

    CTPCOST = Σ_k f_k · (task k's cost) = TPCOST + Σ_k (f_k − 1) · (task k's cost)

(a task without a factor counts once; written as the second sum, a factor of exactly 1 leaves
TPCOST to the last bit)

an input of the error routine like the model's own (value: the factor's median; sigma: its
lognormal's standard deviation), and a draw of every Monte Carlo trial from the same HDR stream
as the inputs (variable :data:`FIRM_VARIABLE` + the task's number), so the Risk sheet's P80
carries the firm's record. Without a calibration nothing here is used: TPCOST is the direct
cost, as in the paper.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from .catalogue import TASKS
from .hdr import TrialBlock
from .model import Shape, continuous, evaluate
from .normal import inv_cdf
from .uncertainty import DEFAULT_DELTA, ErrorBudget, error_budget

__all__ = [
    "ALL_WORK",
    "FIRM_VARIABLE",
    "PRICED",
    "Calibration",
    "CostFactor",
    "PastJob",
    "factor_symbol",
    "priced_error_budget",
]

#: what a factor learnt from the jobs' totals alone covers: every task, drawn once
ALL_WORK = "all the work"
#: the HDR variable of the factor on task k is FIRM_VARIABLE + k (inputs 1-37, groups 101-108)
FIRM_VARIABLE = 200
#: the direct cost with the firm's factors (the output a calibrated estimate prices)
PRICED = "CTPCOST"

#: each factor's symbol (a defined name in the workbook), by what it covers
_SYMBOLS = {
    "photography and flight": "FIRM_PHOTO",
    "targeting": "FIRM_TARGET",
    "planning": "FIRM_PLAN",
    "monumentation": "FIRM_MONUMENT",
    "measurement, reduction and adjustment": "FIRM_MEASURE",
    ALL_WORK: "FIRM_ALL",
}
assert set(_SYMBOLS) == {*TASKS, ALL_WORK}


def factor_symbol(covers: str) -> str:
    """The symbol of the factor on a task (or on all the work)."""
    return _SYMBOLS[covers]


@dataclass(frozen=True)
class CostFactor:
    """One factor: lognormal with this median and log-sd, and what it rests on."""

    covers: str  # a task of TASKS, or ALL_WORK
    median: float
    log_sd: float
    jobs: int = 0  # the completed jobs it was learnt from (0: typed by hand)
    years: tuple[int, int] | None = None  # the first and last of their years

    @property
    def symbol(self) -> str:
        return factor_symbol(self.covers)

    @property
    def tasks(self) -> tuple[str, ...]:
        return tuple(TASKS) if self.covers == ALL_WORK else (self.covers,)

    @property
    def variable(self) -> int:
        """Its HDR variable: FIRM_VARIABLE + the number of its (first) task."""
        return FIRM_VARIABLE + list(TASKS).index(self.tasks[0]) + 1

    @property
    def sd(self) -> float:
        """The lognormal's standard deviation (the error routine's sigma)."""
        s2 = self.log_sd**2
        return self.median * math.exp(s2 / 2) * math.sqrt(math.expm1(s2))

    def draws(self, uniforms: np.ndarray) -> np.ndarray:
        """The factor at these uniforms: median · e^(log-sd · Φ⁻¹(u))."""
        return self.median * np.exp(self.log_sd * inv_cdf(uniforms))


@dataclass(frozen=True)
class PastJob:
    """One completed job of the record a profile was learnt from: its estimate's percentiles
    (the Monte Carlo's, at its own inputs), what it cost, and where that fell in the trials."""

    id: str
    year: int
    p10: float
    p50: float
    p80: float
    p90: float
    actual: float
    where: float  # the share of the estimate's trials at or below the actual


@dataclass(frozen=True)
class Calibration:
    """The firm's factors (none on a task twice), where they were learnt, and the record of
    completed jobs they rest on (provenance: it does not enter the estimate)."""

    factors: tuple[CostFactor, ...]
    source: str = ""  # the profile or ledger they come from, as the scenario names it
    record: tuple[PastJob, ...] = ()

    def factor_on(self) -> dict[str, CostFactor]:
        """The factor on each task that has one (one on all the work: on every task)."""
        return {task: f for f in self.factors for task in f.tasks}

    def values(self) -> dict[str, float]:
        """Each factor's median by symbol: its value in the error routine."""
        return {f.symbol: f.median for f in self.factors}

    def sigmas(self) -> dict[str, float]:
        return {f.symbol: f.sd for f in self.factors}

    def total(self, outputs: Mapping[str, Any], factors: Mapping[str, Any]) -> Any:
        """CTPCOST: TPCOST (from the model's ``outputs``) plus, for each factor's task, the
        task's cost times the factor's value in ``factors`` (by symbol) less one; scalars or
        arrays alike. A factor of exactly 1 leaves TPCOST as it is, to the last bit."""
        total = outputs["TPCOST"]
        for f in self.factors:
            for task in f.tasks:
                cost = sum(outputs[symbol] for symbol in TASKS[task].values())
                total = total + (factors[f.symbol] - 1) * cost
        return total

    def trial_draws(self, block: TrialBlock, seed: int) -> dict[str, np.ndarray]:
        """Each factor drawn in the block's trials, from its HDR variable."""
        return {
            f.symbol: f.draws(block.uniforms(f.variable, seed, np.empty(block.size)))
            for f in self.factors
        }


def priced_error_budget(
    values: Mapping[str, float],
    sigmas: Mapping[str, float],
    calibration: Calibration,
    delta: float = DEFAULT_DELTA,
    shape: Shape | None = None,
) -> ErrorBudget:
    """The paper's error routine on CTPCOST: over the 37 inputs and then the factors (each
    stepped like an input, at its median with its lognormal's sd)."""

    def priced(x: Mapping[str, float], on: Shape | None = shape) -> float:
        outputs = evaluate({s: x[s] for s in values}, on)
        return float(calibration.total(outputs, x))

    smooth = continuous(shape, values)
    slope = None if smooth == shape else (lambda x: priced(x, smooth))
    every = {**values, **calibration.values()}
    return error_budget(priced, every, {**sigmas, **calibration.sigmas()}, delta, slope)
