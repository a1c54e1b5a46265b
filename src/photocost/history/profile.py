"""A firm profile: per-task cost factors learnt from the ledger, and what they do to a job's
trials.

For each task with actuals, the log ratios y = ln(actual / the estimate's median) of its jobs
are modelled as y ~ N(μ, s² + v): μ the firm's bias on that task, v the model's own spread of
the task's log cost over the trials (already in every estimate), s the job-to-job scatter
beyond it. The stated rules:

- the scatter: s² = max(0, sample variance of y − mean v) with two jobs or more, else
  :data:`PRIOR_SCATTER`²;
- the bias, shrunk toward none when the jobs are few (a normal–normal model with a stated
  prior, μ ~ N(0, :data:`PRIOR_BIAS`²)): precision n/(s² + v̄) + 1/τ², mean ȳ·(n/(s² + v̄)) /
  precision;
- the factor for a new job: lognormal, median e^mean, log-sd √(1/precision + s²): the bias's
  uncertainty and the job-to-job scatter.

Calibrated, a job's trial costs each task's trial cost times its factor, drawn from the same HDR
stream (variable :data:`~photocost.core.calibration.FIRM_VARIABLE` + the task's number), so its
P80 includes the firm's record: the profile becomes a scenario's ``[calibration]``
(:mod:`photocost.core.calibration`), which is what prices the next bid. A task without actuals
keeps the factor 1.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..core.calibration import ALL_WORK, Calibration, CostFactor, PastJob
from ..core.catalogue import TASKS
from ..core.hdr import TrialBlock
from ..core.montecarlo import TrialTable

__all__ = [
    "PRIOR_BIAS",
    "PRIOR_SCATTER",
    "Factor",
    "calibrated_costs",
    "calibration_of",
    "fit_factor",
    "profile_toml",
    "task_costs",
]

#: the prior sd of a task's log bias: a firm's task costs are a priori within about ±20 % of
#: the model's (one sd)
PRIOR_BIAS = 0.2
#: the job-to-job log scatter assumed from a single job
PRIOR_SCATTER = 0.1


@dataclass(frozen=True)
class Factor:
    """One task's factor: its median and log-sd (the next job's), and what it rests on."""

    median: float
    log_sd: float
    jobs: int
    scatter: float  # the job-to-job log scatter beyond the model's own
    bias_sd: float  # the sd of the log bias itself (its uncertainty, without the scatter)

    def interval(self, confidence: float = 0.90) -> tuple[float, float]:
        """The bias's interval: the median factor's, not a new job's."""
        from statistics import NormalDist

        z = NormalDist().inv_cdf(0.5 + confidence / 2)
        return self.median * math.exp(-z * self.bias_sd), self.median * math.exp(z * self.bias_sd)


def task_costs(table: TrialTable) -> dict[str, np.ndarray]:
    """Each task's cost in every trial (the kept ones and the excluded alike)."""
    return {
        task: sum(np.asarray(table.outputs[symbol], dtype=float) for symbol in parts.values())
        for task, parts in TASKS.items()
    }


def fit_factor(log_ratios: Sequence[float], model_variances: Sequence[float]) -> Factor:
    """A task's factor from its jobs' log ratios and the model's log variance at each job."""
    y = np.asarray(log_ratios, dtype=float)
    n = y.size
    v = float(np.mean(model_variances))
    scatter2 = max(0.0, float(y.var(ddof=1)) - v) if n >= 2 else PRIOR_SCATTER**2
    precision = n / (scatter2 + v) + 1 / PRIOR_BIAS**2
    mean = float(y.mean()) * (n / (scatter2 + v)) / precision
    return Factor(
        math.exp(mean),
        math.sqrt(1 / precision + scatter2),
        n,
        math.sqrt(scatter2),
        math.sqrt(1 / precision),
    )


def calibration_of(
    factors: Mapping[str, Factor], years: tuple[int, int] | None = None, source: str = ""
) -> Calibration:
    """The factors as a scenario's calibration: one factor that every task shares (learnt
    from the jobs' totals) is one factor on all the work."""
    shared = len(factors) == len(TASKS) and len({id(f) for f in factors.values()}) == 1
    pairs = [(ALL_WORK, next(iter(factors.values())))] if shared else list(factors.items())
    return Calibration(
        tuple(CostFactor(covers, f.median, f.log_sd, f.jobs, years) for covers, f in pairs),
        source,
    )


def calibrated_costs(table: TrialTable, factors: Mapping[str, Factor], seed: int) -> np.ndarray:
    """Every trial's direct cost with each task's cost times its factor's draw (what the
    scenario's calibration computes: :meth:`~photocost.core.calibration.Calibration.total`)."""
    calibration = calibration_of(factors)
    block = TrialBlock(np.arange(1, table.excluded.size + 1))
    return np.asarray(calibration.total(table.outputs, calibration.trial_draws(block, seed)))


def profile_toml(
    factors: Mapping[str, Factor],
    ledger: str,
    jobs: int,
    years: Sequence[int],
    record: Sequence[PastJob] = (),
) -> str:
    """The firm profile as a TOML file: each task's factor and what it rests on, the rules
    that made it, and the ``record`` of the backtest (each job's estimate and actual: the
    Calibration sheet of a workbook priced with the profile shows it)."""
    import tomlkit

    doc = tomlkit.document()
    doc.add(tomlkit.comment(f"photocost firm profile: learnt by photocost calibrate from {ledger}"))
    doc.add(tomlkit.comment("each task's cost factor for a new job: lognormal, median and log-sd"))
    head = tomlkit.table()
    head["ledger"], head["jobs"] = ledger, jobs
    head["years"] = [min(years), max(years)]
    head["prior_bias"], head["prior_scatter"] = PRIOR_BIAS, PRIOR_SCATTER
    doc["profile"] = head
    table = tomlkit.table()
    for factor in calibration_of(factors).factors:
        task = factor.covers
        low, high = factors[factor.tasks[0]].interval()
        scatter = factors[factor.tasks[0]].scatter
        entry = tomlkit.inline_table()
        entry.update(
            {
                "median": round(factor.median, 6),
                "log_sd": round(factor.log_sd, 6),
                "jobs": factor.jobs,
                "years": [min(years), max(years)],
                "scatter": round(scatter, 6),
                "bias_low": round(low, 6),
                "bias_high": round(high, 6),
            }
        )
        table[task] = entry
    doc["factors"] = table
    if record:
        jobs_table = tomlkit.aot()
        for job in record:
            entry = tomlkit.table()
            entry.update({k: getattr(job, k) for k in PastJob.__dataclass_fields__})
            jobs_table.append(entry)
        doc["record"] = jobs_table
    return tomlkit.dumps(doc)
