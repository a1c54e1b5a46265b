"""The firm's completed jobs and its rates: ``history check`` (is the ledger valid?),
``calibrate`` (how did the estimates score?) and ``escalate`` (present-day prices)."""

from __future__ import annotations

from pathlib import Path

import click

from .common import output_option, written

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
@output_option(help="Write the firm profile (TOML) there.")
@click.option(
    "--plot",
    type=click.Path(path_type=Path, dir_okay=False),
    help="Draw the jobs against their estimates, and where the actuals fell, as a PNG.",
)
@click.option("--force", is_flag=True, help="Overwrite an existing profile or plot that differs.")
def calibrate(ledger: Path, output: Path | None, plot: Path | None, force: bool) -> None:
    """Backtest the ledger's jobs: each estimate against its actual, the shares under P50 and
    P80, the bias per task, the firm profile they give and its leave-one-out score."""
    from ..boundary.atomic_write import check_target, write_text
    from ..history.backtest import backtest
    from ..history.ledger import read_ledger
    from ..history.profile import profile_toml
    from ..history.report import backtest_text

    for target in (output, plot):
        if target is not None:
            check_target(target, force, [ledger])
    found = read_ledger(ledger)
    result = backtest(found)
    click.echo(backtest_text(result))
    if output is not None:
        existed = output.exists()
        years = [job.year for job in found.jobs]
        record = [score.past_job() for score in result.scores]
        text = profile_toml(result.profile, str(ledger), len(found.jobs), years, record)
        write_text(output, text, force, inputs=[ledger])
        click.echo(written(output, existed, force, "the firm profile"))
    if plot is not None:
        from ..boundary.atomic_write import atomic_write
        from ..history.picture import backtest_png

        atomic_write(plot, lambda tmp: backtest_png(result, tmp), force, inputs=[ledger])
        click.echo(f"wrote {plot} (the backtest's picture)")


@click.command()
@click.argument("scenario", type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--to", "to_year", type=click.IntRange(min=1913, max=2100), required=True,
    help="The year whose prices the money inputs are escalated to.",
)  # fmt: skip
@output_option(required=True, help="The escalated scenario's file.")
@click.option("--force", is_flag=True, help="Overwrite an existing file that differs.")
def escalate(scenario: Path, to_year: int, output: Path, force: bool) -> None:
    """Escalate a scenario's money inputs from its cost year to another year's prices by the
    CPI-U (a fallback: a firm's own rates always win)."""
    from ..boundary.atomic_write import check_target, write_text
    from ..project.escalation import INDEX_NAME, WIDENING
    from ..project.escalation import escalate as escalated
    from ..project.scenario import load_scenario
    from ..project.scenario_toml import scenario_document

    check_target(output, True, [scenario])
    result, done = escalated(load_scenario(scenario), to_year)
    existed = output.exists()
    # the user's own file, its comments, notes, order and typed units kept, the money moved
    head = (
        f"# escalated from {done.from_year} to {done.to_year} prices by photocost escalate "
        f"({INDEX_NAME}, × {done.factor:.4f})\n"
    )
    text = head + scenario_document(result, scenario.read_text(encoding="utf-8"))
    write_text(output, text, force, inputs=[scenario])
    click.echo(
        f"{INDEX_NAME}: {done.from_year} {done.from_index:g}, {done.to_year} {done.to_index:g};"
        f" money inputs × {done.factor:.4f}, each marked E, a normal's or lognormal's sigma "
        f"widened by {WIDENING:.0%} of its value"
    )
    click.echo(written(output, existed, force, "the escalated scenario"))


COMMANDS = (history, calibrate, escalate)
