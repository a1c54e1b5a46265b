"""``photocost compare``: plans priced on the same trials (project/compare.py)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

import click

from ..core.control import CONVENTIONAL
from ..core.hdr import MAX_SEED, MAX_TRIAL
from ..core.montecarlo import DEFAULT_SEED
from .common import scenario_at

if TYPE_CHECKING:
    from ..project.scenario import Scenario

__all__ = ["COMMANDS"]

#: the trials a comparison is over unless --mc says otherwise (the difference's P10 and P90
#: to about a tenth of a percentile point)
COMPARE_TRIALS = 10_000


@click.command()
@click.argument("base", type=click.Path(path_type=Path, dir_okay=False))
@click.argument("alternatives", nargs=-1, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--methods",
    is_flag=True,
    help="Price BASE under each control method, conventional first (the base), then GPS "
    "ground control and airborne GPS, with the inputs of its [control] table.",
)
@click.option(
    "--control",
    "control_file",
    type=click.Path(path_type=Path, dir_okay=False),
    help="A file holding a [control] table (templates/gps_control_2024.toml): BASE priced "
    "with it in place of its own; with --methods, the inputs the methods take.",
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
    base: Path,
    alternatives: tuple[Path, ...],
    methods: bool,
    control_file: Path | None,
    trials: int,
    seed: int | None,
    as_json: bool,
) -> None:
    """Compare plans on the same trials: each alternative less the BASE plan.

    Every input the plans share is drawn from the same uniform in both (common random
    numbers), so the difference's spread is its own, not the two plans' added.
    """
    from ..project.compare import by_method
    from ..project.compare import compare as run_compare
    from ..project.compare_text import comparison_text

    if not alternatives and not methods:
        raise click.UsageError("give an ALTERNATIVE plan to compare with BASE, or --methods")
    paths = (base, *alternatives)
    names = [p.name if [q.name for q in paths].count(p.name) == 1 else str(p) for p in paths]
    plans = [(n, scenario_at(p)) for n, p in zip(names, paths, strict=True)]
    notes = []
    if control_file is not None:
        from ..project.scenario import load_control

        plans[0] = (names[0], replace(plans[0][1], control=load_control(control_file)))
        notes.append(f"{names[0]} priced with the [control] of {control_file.name}, not its own")
    if methods:
        plans[:1] = [(f"{names[0]}, {m}", s) for m, s in by_method(plans[0][1])]
    else:  # a plan by GPS says so in its name
        plans = [(_with_method(n, s), s) for n, s in plans]
    result = run_compare([s for _, s in plans], [n for n, _ in plans], trials, seed)
    if as_json:
        click.echo(json.dumps(result.to_json(), indent=2, allow_nan=False))
    else:
        click.echo(comparison_text(result, scenario_at(base).bid.currency, notes))


def _with_method(name: str, scenario: Scenario) -> str:
    """A plan's name, with its control method when that is not the paper's."""
    method = scenario.control.method
    return name if method == CONVENTIONAL else f"{name}, {method}"


COMMANDS = (compare,)
