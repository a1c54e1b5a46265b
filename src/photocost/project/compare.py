"""Alternatives on common random numbers (issue 46, item 1): which plan, and how sure.

Two plans priced apart overlap in their uncertainty, and the overlap says nothing about how
often one is cheaper. Priced on the same trials, every input the plans share is drawn from the
same HDR uniform in both (the generator is keyed by the input's number, the trial and the
seed), so the paired difference's spread is the difference's own: what the inputs they share
cannot move cancels, trial by trial. This is the practice @RISK and Crystal Ball call common
random numbers.

A trial the model cannot price (issue 42) costs more than every priced one: an alternative
priced where the base is not is cheaper there, and the difference's percentiles are over the
trials both price (their count is stated).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from ..core.catalogue import TASKS
from ..core.control import CONVENTIONAL, METHODS
from ..core.errors import InputError
from ..core.montecarlo import TrialTable
from ..core.savings import SavingsRates, baseline_from_model, gps_savings
from ..core.sensitivity import by_size, rank_correlation, ranks
from .control_table import missing_problems
from .estimate import Estimate, run_estimate
from .scenario import Scenario

__all__ = [
    "DRIVERS",
    "Comparison",
    "Difference",
    "Plan",
    "by_method",
    "compare",
    "hr342_difference",
    "paired",
]

#: the inputs a difference names as what drives it, largest rank correlation first
DRIVERS = 5


@dataclass(frozen=True)
class Plan:
    """One plan's price: TPCOST ± sigma (the paper's routine) and its trials' P50 and P80."""

    name: str
    tpcost: float
    sigma: float
    p50: float | None  # None: among the trials the model cannot price
    p80: float | None


@dataclass(frozen=True)
class Difference:
    """An alternative less the base over the same trials."""

    name: str
    against: str
    p10: float
    p50: float
    p90: float
    mean: float
    sd: float
    chance_cheaper: float  # a fraction of all the trials
    by_task: dict[str, float]  # the mean difference of each task's cost
    drivers: dict[str, float]  # each input's rank correlation with the difference
    paired: int  # the trials both plans price
    trials: int
    #: HR-342's planning estimate of the same difference, its percentages on the base's own
    #: costs, where the alternative changes a conventional base's control to a method by GPS
    hr342: float | None = None


@dataclass(frozen=True)
class Comparison:
    plans: tuple[Plan, ...]
    differences: tuple[Difference, ...]
    trials: int
    seed: int

    def to_json(self) -> dict[str, object]:
        """What ``compare --json`` prints."""
        return {
            "trials": self.trials,
            "seed": self.seed,
            "plans": [vars(p) for p in self.plans],
            "differences": [vars(d) for d in self.differences],
        }


def _task_costs(est: Estimate, table: TrialTable) -> dict[str, np.ndarray]:
    """Each task's cost in each trial, with the firm's factor on the task it covers."""
    costs = {task: sum(table.outputs[s] for s in parts.values()) for task, parts in TASKS.items()}
    firm = est.scenario.calibration
    for factor in firm.factors if firm is not None else ():
        for task in factor.tasks:
            costs[task] = costs[task] * table.firm[factor.symbol]
    return costs  # type: ignore[return-value]


def paired(base: Estimate, alternative: Estimate) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The two plans' totals over the same trials, and which trials both price."""
    a, b = base.trials(), alternative.trials()
    x, y = a.outputs[base.priced], b.outputs[alternative.priced]
    priced_a = ~a.excluded & np.isfinite(x)
    priced_b = ~b.excluded & np.isfinite(y)
    return np.where(priced_a, x, np.inf), np.where(priced_b, y, np.inf), priced_a & priced_b


def hr342_difference(base: Estimate, alternative: Estimate) -> float | None:
    """The report's estimate of what the alternative's control method saves (a negative
    difference): its percentages (HR-342's summary) on the base's costs as the GPS savings
    sheet parts them; None unless the base's control is conventional and the alternative's
    by GPS, the comparison the report's percentages are about."""
    before, after = base.scenario.control.method, alternative.scenario.control.method
    if before != CONVENTIONAL or after == CONVENTIONAL:
        return None
    costs = gps_savings(baseline_from_model(base.outputs), SavingsRates())
    return sum(costs[after].values()) - sum(costs[CONVENTIONAL].values())


def _difference(name: str, against: str, base: Estimate, alternative: Estimate) -> Difference:
    x, y, both = paired(base, alternative)
    d = (y - x)[both]
    cheaper = float(np.mean(y < x))  # an unpriced base loses to a priced alternative
    a_costs = _task_costs(base, base.trials())
    b_costs = _task_costs(alternative, alternative.trials())
    by_task = {t: float(np.mean((b_costs[t] - a_costs[t])[both])) for t in TASKS}
    # the shared uniform: one percentile for both plans (an input beyond the 37 that only the
    # alternative states, a block's side, drawn from the same variable in it)
    target, drawn = ranks(d), {**alternative.trials().percentiles, **base.trials().percentiles}
    moving = {s for est in (base, alternative) for s, sd in est.scenario.job.sigmas.items() if sd}
    found = {  # an input that moves in neither plan drives nothing (its uniform is noise)
        s: rank_correlation(drawn[s][both], target) for s in drawn if s in moving
    }
    varied = {s: r for s, r in found.items() if r == r}  # an input that does not vary: none
    drivers = {s: varied[s] for s in by_size(varied)[:DRIVERS]}
    p10, p50, p90 = (float(v) for v in np.percentile(d, (10, 50, 90))) if d.size else (np.nan,) * 3
    return Difference(
        name, against, p10, p50, p90, float(d.mean()), float(d.std(ddof=1)) if d.size > 1 else 0.0,
        cheaper, by_task, drivers, int(both.sum()), int(x.size),
        hr342_difference(base, alternative),
    )  # fmt: skip


def by_method(scenario: Scenario) -> list[tuple[str, Scenario]]:
    """The plan under each control method (``compare --methods``), in the order conventional
    (the base, what HR-342's percentages are about), GPS ground control, airborne GPS, each
    named by its method and priced with the inputs the plan's ``[control]`` gives (and the
    method's defaults); refused, naming each input a method needs and the table lacks."""
    controls = [scenario.control.as_method(method) for method in METHODS]
    problems = missing_problems(controls)
    if problems:
        raise InputError(problems, scenario.origin)
    return [(c.method, replace(scenario, control=c)) for c in controls]


def _finite(value: float) -> float | None:
    """A percentile, or None where it falls among the trials the model cannot price."""
    return value if np.isfinite(value) else None


def _plan(name: str, est: Estimate) -> Plan:
    mc = est.monte_carlo
    assert mc is not None
    p50, p80 = (_finite(mc.percentile(p)) for p in (50, 80))
    return Plan(name, est.total, est.sigma, p50, p80)  # type: ignore[arg-type]


def compare(
    scenarios: Sequence[Scenario], names: Sequence[str], trials: int, seed: int | None = None
) -> Comparison:
    """Each plan priced on trials 1 to ``trials`` with ``seed``, and each alternative (the
    second plan on) less the first over the same trials."""
    ests = [run_estimate(s, mc_samples=trials, seed=seed, keep_trials=True) for s in scenarios]
    plans = tuple(_plan(n, e) for n, e in zip(names, ests, strict=True))
    differences = tuple(
        _difference(names[k], names[0], ests[0], ests[k]) for k in range(1, len(ests))
    )
    used = ests[0].monte_carlo.seed  # type: ignore[union-attr]
    return Comparison(plans, differences, trials, used)
