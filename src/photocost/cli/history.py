"""The firm's completed jobs: ``history check`` (is the ledger valid?) and ``calibrate``
(how did the estimates score?)."""

from __future__ import annotations

from pathlib import Path

import click

__all__ = ["COMMANDS"]

LEDGER = click.Path(path_type=Path, dir_okay=False)


@click.group()
def history() -> None:
    """The ledger of the firm's completed jobs (templates/ledger.csv shows its columns)."""


@history.command()
@click.argument("ledger", type=LEDGER)
def check(ledger: Path) -> None:
    """Check a ledger: every row's columns, its scenario and its actuals, each problem named
    with its line."""
    from ..history.ledger import read_ledger

    found = read_ledger(ledger)
    years = sorted({job.year for job in found.jobs})
    span = f"{years[0]}" if len(years) == 1 else f"{years[0]} to {years[-1]}"
    click.echo(f"{ledger}: OK, {len(found.jobs)} job(s) from {span}")


@click.command()
@click.argument("ledger", type=LEDGER)
def calibrate(ledger: Path) -> None:
    """Backtest the ledger's jobs: each estimate against its actual, the shares under P50 and
    P80, and the bias per task."""
    from ..history.backtest import backtest
    from ..history.ledger import read_ledger
    from ..history.report import backtest_text

    click.echo(backtest_text(backtest(read_ledger(ledger))))


COMMANDS = (history, calibrate)
