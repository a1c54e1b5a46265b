"""``photocost compare``: plans priced on the same trials (project/compare.py)."""

from __future__ import annotations

import json
from pathlib import Path

import click

from ..core.hdr import MAX_SEED, MAX_TRIAL
from ..core.montecarlo import DEFAULT_SEED
from .common import scenario_at

__all__ = ["COMMANDS"]

#: the trials a comparison is over unless --mc says otherwise (the difference's P10 and P90
#: to about a tenth of a percentile point)
COMPARE_TRIALS = 10_000


@click.command()
@click.argument("base", type=click.Path(path_type=Path, dir_okay=False))
@click.argument(
    "alternatives", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False)
)
@click.option(
    "--mc",
    "trials",
    type=click.IntRange(min=2, max=MAX_TRIAL),
    default=COMPARE_TRIALS,
    show_default=True,
    help="The trials every plan is priced on (the same ones).",
)
@click.option(
    "--seed",
    type=click.IntRange(min=0, max=MAX_SEED),
    help=f"Seed of the trials (default {DEFAULT_SEED}, as on the Risk sheet).",
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of a report.")
def compare(
    base: Path, alternatives: tuple[Path, ...], trials: int, seed: int | None, as_json: bool
) -> None:
    """Compare plans on the same trials: each alternative less the BASE plan.

    Every input the plans share is drawn from the same uniform in both (common random
    numbers), so the difference's spread is its own, not the two plans' added.
    """
    from ..project.compare import compare as run_compare
    from ..project.compare_text import comparison_text

    paths = (base, *alternatives)
    names = [p.name if [q.name for q in paths].count(p.name) == 1 else str(p) for p in paths]
    result = run_compare([scenario_at(p) for p in paths], names, trials, seed)
    if as_json:
        click.echo(json.dumps(result.to_json(), indent=2, allow_nan=False))
    else:
        click.echo(comparison_text(result, scenario_at(base).bid.currency))


COMMANDS = (compare,)
