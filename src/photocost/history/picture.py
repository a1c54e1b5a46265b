"""The backtest's picture: each job's actual against its estimate with the estimate's P10-P90,
and the histogram of where the actuals fell among their trials (flat for a calibrated
estimate)."""

from __future__ import annotations

from pathlib import Path

from .backtest import Backtest

__all__ = ["backtest_png"]


def backtest_png(result: Backtest, path: Path) -> None:
    """Draw the two panels into a PNG at ``path`` (written by the caller's atomic write)."""
    import matplotlib

    matplotlib.use("Agg")  # no display: a file
    import matplotlib.pyplot as plt

    scores = result.scores
    currency = scores[0].job.scenario.bid.currency
    figure, (jobs, fell) = plt.subplots(1, 2, figsize=(11, 4.5), dpi=110)
    p50 = [s.p50 for s in scores]
    actual = [s.job.actual for s in scores]
    below = [s.p50 - s.p10 for s in scores]
    above = [s.p90 - s.p50 for s in scores]
    jobs.errorbar(
        p50,
        actual,
        xerr=[below, above],
        fmt="o",
        color="#1F4E79",
        ecolor="#9DB3CC",
        elinewidth=2,
        markersize=4,
        label="actual; bar: the estimate's P10 to P90",
    )
    low, high = (
        min(min(actual), min(s.p10 for s in scores)),
        max(max(actual), max(s.p90 for s in scores)),
    )
    jobs.plot([low, high], [low, high], color="#ED7D31", linewidth=1, label="actual = P50")
    jobs.set_xlabel(f"estimate's P50 ({currency})")
    jobs.set_ylabel(f"actual direct cost ({currency})")
    jobs.set_title(f"{len(scores)} completed jobs against their estimates")
    jobs.legend(loc="lower right", fontsize=8)
    for axis in (jobs.xaxis, jobs.yaxis):
        axis.set_major_formatter(matplotlib.ticker.StrMethodFormatter("{x:,.0f}"))
    fell.hist([s.where for s in scores], bins=10, range=(0, 1), color="#1F4E79", rwidth=0.9)
    fell.axhline(len(scores) / 10, color="#ED7D31", linewidth=1, label="a calibrated estimate")
    fell.set_xlabel("where the actual fell among its estimate's trials (0 to 1)")
    fell.set_ylabel("jobs")
    fell.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    fell.set_title("Where the actuals fell (flat if calibrated)")
    fell.legend(loc="upper left", fontsize=8)
    figure.tight_layout()
    figure.savefig(path, format="png")
    plt.close(figure)
