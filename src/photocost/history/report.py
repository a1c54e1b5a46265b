"""The backtest as the text ``photocost calibrate`` prints."""

from __future__ import annotations

import math

from ..project.numbers import money, percent
from .backtest import TOTAL, Backtest, Share

__all__ = ["backtest_text"]


def _share(what: str, share: Share, target: float) -> str:
    return (
        f"  {what}: {share.count} of {share.n} jobs ({percent(100 * share.share)}); 90 % "
        f"interval {percent(100 * share.low)} to {percent(100 * share.high)}, "
        + (
            f"which holds the {percent(100 * target, 0)} a true P{100 * target:.0f} would give"
            if share.low <= target <= share.high
            else f"which does not hold {percent(100 * target, 0)}: the estimates are biased"
        )
    )


def backtest_text(result: Backtest) -> str:
    """The per-job table, the shares under P50 and P80, and the bias per task."""
    currency = result.scores[0].job.scenario.bid.currency
    lines = [
        f"Backtest of {len(result.scores)} completed job{'s' * (len(result.scores) != 1)}: "
        "each estimate at its own inputs (Monte Carlo: the Risk sheet's 1,000 trials, seed 1)",
        "",
        f"  {'job':<20}{'year':>6}{'TPCOST ± sigma':>26}{'P80':>14}{'actual':>14}"
        f"{'actual/TPCOST':>15}{'fell at':>9}",
    ]
    for s in result.scores:
        estimate = f"{money(s.tpcost, currency)} ± {money(s.sigma, currency)}"
        lines.append(
            f"  {s.job.id:<20}{s.job.year:>6}{estimate:>26}{money(s.p80, currency):>14}"
            f"{money(s.job.actual, currency):>14}{s.ratio:>15.3f}{percent(100 * s.where, 0):>9}"
        )
    lines += [
        "  (fell at: the share of the estimate's trials at or below the actual)",
        "",
        _share("under their P50", result.under_p50, 0.5),
        _share("under their P80", result.under_p80, 0.8),
        "",
        "Bias: the geometric mean of actual / the estimate's median (1 = unbiased), 90 % interval",
    ]
    for task, bias in result.bias.items():
        label = "all the work (against the P50)" if task == TOTAL else task
        interval = (
            "one job: no interval" if math.isnan(bias.low) else f"{bias.low:.3f} to {bias.high:.3f}"
        )
        lines.append(f"  {label:<40}{bias.factor:>7.3f}   {interval}  ({bias.n} jobs)")
    lines += [
        "",
        "Firm profile: each task's factor for the next job (shrunk toward 1 when the jobs are "
        "few; docs/history.md)",
        f"  {'task':<40}{'median':>8}{'bias 90 %':>20}{'log-sd':>9}{'jobs':>6}",
    ]
    for task, factor in result.profile.items():
        low, high = factor.interval()
        lines.append(
            f"  {task:<40}{factor.median:>8.3f}{f'{low:.3f} to {high:.3f}':>20}"
            f"{factor.log_sd:>9.3f}{factor.jobs:>6}"
        )
    if result.loo_after.n:
        lines += [
            "",
            "The honest score (leave-one-out: each job's P80 calibrated without that job):",
            _share("under their calibrated P80", result.loo_after, 0.8),
            _share("under their P80 as estimated", result.loo_before, 0.8),
        ]
    return "\n".join(lines)
