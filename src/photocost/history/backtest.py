"""The backtest: each completed job's estimate, at its own inputs, against what it cost.

Per job: TPCOST and its sigma, the Monte Carlo P50 and P80 on the Risk sheet's trials (1,000,
seed 1), where the actual fell in the trials (the share at or below it: the probability
integral transform, uniform on 0-1 for a well-calibrated estimate), and the ratio of actual to
TPCOST. Over the ledger: the shares of jobs under their P50 and their P80, each with its exact
(Clopper-Pearson) 90 % interval, and the bias, for all the work and per task where the ledger
gives the tasks: the geometric mean of actual / the estimate's median (the P50; a task's, the
median of its cost over the same trials) with its 90 % interval (Student's t on the log
ratios). The median, not TPCOST: the model is convex, so its cost at the inputs' values lies
below the middle of its own trials, and a well-calibrated estimate's actuals would look biased
against it. So a firm sees whether its P80 really covered 80 % of its jobs, and which task's
estimates run high or low.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..core.beta import beta_quantile
from ..core.calibration import PastJob
from ..core.catalogue import TASKS
from ..core.montecarlo import DEFAULT_SEED, DEFAULT_TRIALS
from ..project.estimate import Estimate, run_estimate
from .ledger import Job, Ledger
from .profile import Factor, calibrated_costs, fit_factor, task_costs

__all__ = [
    "CONFIDENCE",
    "Backtest",
    "Bias",
    "JobScore",
    "Share",
    "backtest",
    "learn",
    "share_interval",
]

#: the intervals' confidence
CONFIDENCE = 0.90
#: the bias of all the work together, beside the tasks'
TOTAL = "total"


@dataclass(frozen=True)
class JobScore:
    """One job's estimate against its actual."""

    job: Job
    tpcost: float
    sigma: float
    p50: float
    p80: float
    p10: float
    p90: float
    where: float  # the share of the estimate's trials at or below the actual
    task_medians: Mapping[str, float]  # each task's median cost over the trials
    #: the model's own variance of each task's log cost over the trials (and of TPCOST's)
    log_variances: Mapping[str, float]

    @property
    def ratio(self) -> float:
        return self.job.actual / self.tpcost

    def past_job(self) -> PastJob:
        """The job as the profile's record keeps it (the Calibration sheet shows it): the
        estimate's percentiles to the cent, as a spreadsheet keeps them whole."""
        p10, p50, p80, p90 = (round(p, 2) for p in (self.p10, self.p50, self.p80, self.p90))
        return PastJob(self.job.id, self.job.year, p10, p50, p80, p90, self.job.actual, self.where)


@dataclass(frozen=True)
class Share:
    """How many of ``n`` jobs something held for, with its exact interval."""

    count: int
    n: int
    low: float
    high: float

    @property
    def share(self) -> float:
        return self.count / self.n


@dataclass(frozen=True)
class Bias:
    """The geometric mean of actual/estimate over ``n`` jobs, with its interval (NaN for one)."""

    factor: float
    low: float
    high: float
    n: int


@dataclass(frozen=True)
class Backtest:
    scores: tuple[JobScore, ...]
    under_p50: Share
    under_p80: Share
    bias: Mapping[str, Bias]
    #: the firm profile the whole ledger gives (history.profile)
    profile: Mapping[str, Factor]
    #: the honest score: each job under its P80 calibrated without it, and uncalibrated
    loo_after: Share
    loo_before: Share


def share_interval(count: int, n: int, confidence: float = CONFIDENCE) -> Share:
    """``count`` of ``n`` with the Clopper-Pearson interval: the beta quantiles at the tails."""
    tail = (1 - confidence) / 2
    low = 0.0 if count == 0 else float(beta_quantile(np.array([tail]), count, n - count + 1)[0])
    high = (
        1.0 if count == n else float(beta_quantile(np.array([1 - tail]), count + 1, n - count)[0])
    )
    return Share(count, n, low, high)


def _t_quantile(p: float, dof: int) -> float:
    """Student's t quantile for p > 0.5, d degrees of freedom: P(T > t) = I_x(d/2, 1/2)/2
    with x = d/(d + t²)."""
    x = float(beta_quantile(np.array([2 * (1 - p)]), dof / 2, 0.5)[0])
    return math.sqrt(dof * (1 - x) / x)


def _bias(ratios: list[float], confidence: float = CONFIDENCE) -> Bias:
    logs = np.log(np.asarray(ratios, dtype=float))
    n = logs.size
    centre = float(logs.mean())
    if n < 2:
        return Bias(math.exp(centre), math.nan, math.nan, n)
    half = _t_quantile(1 - (1 - confidence) / 2, n - 1) * float(logs.std(ddof=1)) / math.sqrt(n)
    return Bias(math.exp(centre), math.exp(centre - half), math.exp(centre + half), n)


def _log_variance(costs: np.ndarray) -> float:
    positive = costs[costs > 0]
    return float(np.log(positive).var()) if positive.size > 1 else 0.0


def _score(job: Job, est: Estimate) -> JobScore:
    mc = est.monte_carlo
    assert mc is not None
    table = est.trials()
    kept = ~table.excluded
    costs = {task: cost[kept] for task, cost in task_costs(table).items()}
    tasks = {task: float(np.median(cost)) for task, cost in costs.items()}
    variances = {task: _log_variance(cost) for task, cost in costs.items()}
    variances[TOTAL] = _log_variance(np.asarray(table.outputs["TPCOST"])[kept])
    return JobScore(
        job,
        est.total,
        est.sigma,
        mc.percentile(50),
        mc.percentile(80),
        mc.percentile(10),
        mc.percentile(90),
        mc.share_at_most(job.actual),
        tasks,
        variances,
    )


def _ratios(score: JobScore) -> dict[str, float]:
    """The job's log ratio of actual to the estimate's median, per task the ledger gives."""
    return {
        task: math.log(score.job.tasks[task] / score.task_medians[task])
        for task in TASKS
        if score.job.tasks.get(task, 0) > 0 and score.task_medians[task] > 0
    }


def learn(scores: Sequence[JobScore]) -> dict[str, Factor]:
    """The firm profile from these jobs: a factor per task with actuals; from the totals, one
    factor for every task when no job gives its tasks."""
    ratios = [_ratios(s) for s in scores]
    if not any(ratios):
        logs = [math.log(s.job.actual / s.p50) for s in scores]
        whole = fit_factor(logs, [s.log_variances[TOTAL] for s in scores])
        return dict.fromkeys(TASKS, whole)
    factors = {}
    for task in TASKS:
        found = [
            (r[task], s.log_variances[task])
            for r, s in zip(ratios, scores, strict=True)
            if task in r
        ]
        if found:
            factors[task] = fit_factor([y for y, _ in found], [v for _, v in found])
    return factors


def backtest(ledger: Ledger, trials: int = DEFAULT_TRIALS, seed: int = DEFAULT_SEED) -> Backtest:
    """Every job of the ledger scored (see the module's description), the profile the ledger
    gives, and each job's P80 calibrated without it; a scenario several jobs share is
    estimated once."""
    estimates: dict[object, Estimate] = {}
    scores = []
    for job in ledger.jobs:
        key = job.scenario_path.resolve()
        if key not in estimates:
            estimates[key] = run_estimate(
                job.scenario, mc_samples=trials, seed=seed, keep_trials=True
            )
        scores.append(_score(job, estimates[key]))
    n = len(scores)
    under50 = sum(s.job.actual <= s.p50 for s in scores)
    under80 = sum(s.job.actual <= s.p80 for s in scores)
    bias = {TOTAL: _bias([s.job.actual / s.p50 for s in scores])}
    for task in TASKS:
        ratios = [
            s.job.tasks[task] / s.task_medians[task]
            for s in scores
            if task in s.job.tasks and s.task_medians[task] > 0 and s.job.tasks[task] > 0
        ]
        if ratios:
            bias[task] = _bias(ratios)
    covered = 0
    for j, score in enumerate(scores):
        others = scores[:j] + scores[j + 1 :]
        if not others:
            break
        table = estimates[score.job.scenario_path.resolve()].trials()
        costs = calibrated_costs(table, learn(others), seed)[~table.excluded]
        covered += score.job.actual <= float(np.percentile(costs, 80))
    loo_n = n if n > 1 else 0
    return Backtest(
        tuple(scores),
        share_interval(under50, n),
        share_interval(under80, n),
        bias,
        learn(scores),
        share_interval(covered, loo_n) if loo_n else Share(0, 0, math.nan, math.nan),
        share_interval(under80, n),
    )
