"""The files a project sends out: ``build`` (the live-formula workbook) and ``bid``."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import click

from ..core.montecarlo import DEFAULT_TRIALS
from ..workbook.defaults import DEFAULT_WORKBOOK, MAX_TRIALS, MIN_TRIALS
from .common import output_option, scenario_at, written

if TYPE_CHECKING:
    from ..project.estimate import Estimate

__all__ = ["COMMANDS"]


@click.command()
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
@output_option(
    help="The workbook to write (.xlsx). Default: beside SCENARIO, with its name "
    f"(my_project.toml → my_project.xlsx); without a SCENARIO, {DEFAULT_WORKBOOK}.",
)
@click.option(
    "--from",
    "from_workbook",
    type=click.Path(path_type=Path, dir_okay=False, exists=True),
    help="Take the inputs and metadata from an existing workbook (rebuild it).",
)
@click.option(
    "--trials",
    type=click.IntRange(min=0, max=MAX_TRIALS),
    default=DEFAULT_TRIALS,
    show_default=True,
    help=f"Monte Carlo trials of the Risk sheet, {MIN_TRIALS} to {MAX_TRIALS:,}; 0 leaves the "
    "Risk and Trials sheets out (a lighter workbook whose bid uses the normal approximation).",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file that holds something else.")
def build(
    scenario: Path | None,
    output: Path | None,
    from_workbook: Path | None,
    trials: int,
    force: bool,
) -> None:
    """Write the live-formula workbook for a scenario.

    Every equation is a cell formula over named input cells, so editing an input in Excel or
    LibreOffice updates every cost and the uncertainty. SCENARIO defaults to the embedded one;
    --from OLD.xlsx keeps an older workbook's inputs and metadata under the current generator.
    An existing OUTPUT that holds something else is kept unless --force is given.
    """
    if output is None:  # beside the scenario, never over the shipped default workbook
        output = scenario.with_suffix(".xlsx") if scenario is not None else DEFAULT_WORKBOOK
    if output.suffix.lower() != ".xlsx":
        raise click.BadParameter(f"{output}: the workbook must be an .xlsx file", param_hint="-o")
    if 0 < trials < MIN_TRIALS:
        raise click.BadParameter(
            f"{trials}: give 0 (no Risk sheet) or {MIN_TRIALS} to {MAX_TRIALS:,} trials",
            param_hint="--trials",
        )
    if scenario is not None and from_workbook is not None:
        raise click.UsageError("give a SCENARIO or --from OLD.xlsx, not both")
    from ..workbook.build import workbook_estimate, write_workbook

    if from_workbook is not None:
        from ..boundary.open_workbook import load_untrusted
        from ..workbook.read import scenario_from_workbook

        chosen = scenario_from_workbook(load_untrusted(from_workbook), str(from_workbook))
    else:
        chosen = scenario_at(scenario)
    sources = [p for p in (scenario, from_workbook) if p is not None]
    existed = output.exists()
    # the workbook's own estimate, its trials kept for the Trials sheet: run once
    est = workbook_estimate(chosen, trials)
    written_to = write_workbook(chosen, output, force, trials, inputs=sources, estimate=est)
    click.echo(written(written_to, existed, force, chosen.project.name))
    for warning in est.warnings:  # the limits of validity (the trials' own note is on Risk)
        click.echo(f"  ! {warning.message}")
    echo_alternates(est)


@click.command()
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
@output_option(
    required=True,
    help="The bid to write: .xlsx or .pdf (the client's Bid) or .csv (the client's line "
    "items and tax).",
)
@click.option(
    "--internal",
    is_flag=True,
    help="With .xlsx: the firm's workbook instead, the client's Bid with the Pricing, Risk and "
    "every other sheet behind it (markups, contingency, trials): never for the client. "
    "Refused with .pdf and .csv, which are the client's.",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file.")
def bid(scenario: Path | None, output: Path, internal: bool, force: bool) -> None:
    """Write a bid: the client's prices by task, tax, scope, terms; the firm's pricing apart.

    SCENARIO defaults to the embedded one; its optional [firm] and [bid] tables (documented in
    templates/blank.toml) give the letterhead, number, dates, markups, tax and terms. The
    format follows the extension of OUTPUT.
    """
    from ..bid.export import bid_estimate, write_bid

    if internal and output.suffix.lower() != ".xlsx":  # else the client's bid, silently
        raise click.BadParameter(
            f"{output}: --internal writes the firm's workbook, an .xlsx; a "
            f"{output.suffix or 'file'} bid is the client's (drop --internal, or write the "
            "firm's workbook as .xlsx)",
            param_hint="-o",
        )
    chosen = scenario_at(scenario)
    existed = output.exists()
    sources = [scenario] if scenario else []
    est = bid_estimate(chosen)  # run once: the bid's numbers and the warnings it prints
    written_to = write_bid(chosen, output, force, inputs=sources, internal=internal, estimate=est)
    click.echo(written(written_to, existed, force, chosen.project.name))
    for warning in est.warnings:  # what estimate and build warn of, the bid warns of too
        click.echo(f"  ! {warning.message}")
    echo_alternates(est)
    if internal and output.suffix.lower() == ".xlsx":
        click.echo("  the firm's workbook (Pricing, markups, trials): not for the client")
    if not chosen.bid.date:
        as_values = output.suffix.lower() == ".xlsx" and not internal
        when = "today, the day it was written" if as_values else "the day it is printed"
        click.echo(f"  the bid is dated {when}: give [bid] date to fix its date")


def echo_alternates(est: Estimate) -> None:
    """Each alternate the bid offers, and the limits of validity its plan breaks."""
    from ..project.alternates import alternate_line, alternate_prices

    for alternate in alternate_prices(est):
        click.echo(f"  {alternate_line(alternate, est.scenario.bid.currency)}")
        for warning in alternate.warnings:
            click.echo(f"  ! alternate {alternate.number}: {warning}")


COMMANDS = (build, bid)
