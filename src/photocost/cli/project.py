"""A project's first commands: ``new`` (the template, or an interview) and ``estimate``."""

from __future__ import annotations

import json
from datetime import date
from pathlib import Path

import click

from ..core.hdr import MAX_SEED, MAX_TRIAL
from ..core.montecarlo import DEFAULT_SEED
from ..core.uncertainty import DEFAULT_DELTA
from .common import PercentileList, progress, scenario_at, written

__all__ = ["COMMANDS"]


@click.command()
@click.argument("path", type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--interview",
    is_flag=True,
    help="Ask for the figures that differ most between projects (area, accuracy, points, "
    "distances, day rates) and fill them in.",
)
@click.option("--force", is_flag=True, help="Replace an existing file.")
def new(path: Path, interview: bool, force: bool) -> None:
    """Start a project: write the template that explains every input, optionally filled in.

    Each input comes with its meaning, unit, the paper's two calibration projects' values and
    a suggested value where a generic one exists. Fill in what is still `nan`, then run
    `photocost estimate PATH`.
    """
    from ..boundary.atomic_write import check_target, write_text
    from ..project.new_scenario import (
        QUESTIONS,
        answer,
        default_for,
        filled_template,
        money_default,
        project_answer,
        still_to_fill,
    )

    answers: dict = {}
    project: dict[str, str | int] = {}
    check_target(path, force)
    if interview:
        project["name"] = click.prompt("Project name", default="New project")
        project["client"] = click.prompt("Client", default="", show_default=False)
        for key, words, default in (
            # a text: click hands the default itself to the check when Enter is pressed
            ("cost_year", "Year of the rates you will give (the cost year)", f"{date.today():%Y}"),
            ("currency", "Currency, as printed before every amount", "$"),
        ):
            project[key] = click.prompt(
                words, default=default, value_proc=lambda t, k=key: _checked(project_answer, k, t)
            )
        year = int(project["cost_year"])
        for question in QUESTIONS:
            money = money_default(question, year)  # its default marked as escalated
            answers[question.symbol] = click.prompt(
                question.prompt + (f" ({money[1]})" if money else ""),
                default=default_for(question, answers, year) or None,
                value_proc=lambda text, q=question: _checked(answer, q, text),
            )
    text = filled_template(answers, project)
    existed = path.exists()
    write_text(path, text, force)
    click.echo(written(path, existed, force, project.get("name", "the template")))
    missing = still_to_fill(text)
    if missing:
        click.echo(
            f"  {len(missing)} inputs still to fill (marked nan): {', '.join(missing)}; "
            f"then: photocost estimate {path}"
        )
    else:
        click.echo(f"  every input has a value; next: photocost estimate {path}")


def _checked(read, what, text: str):  # type: ignore[no-untyped-def]
    """``read(what, text)``, or click's prompt asks again, saying why."""
    try:
        return read(what, text)
    except ValueError as exc:
        raise click.BadParameter(str(exc)) from exc


@click.command()
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of a report.")
@click.option(
    "--mc",
    "mc_samples",
    type=click.IntRange(min=2, max=MAX_TRIAL),
    help="Add N Monte Carlo trials (the Risk sheet's first N trials, for the same seed).",
)
@click.option(
    "--seed",
    type=click.IntRange(min=0, max=MAX_SEED),
    help=f"Seed of the Monte Carlo trials (default {DEFAULT_SEED}, as on the Risk sheet).",
)
@click.option(
    "--percentiles",
    type=PercentileList(),
    default="10,50,80,90",
    show_default=True,
    help="The Monte Carlo percentiles to report, each between 1 and 99 (e.g. 5,50,95).",
)
@click.option(
    "--delta",
    type=click.FloatRange(min=0, min_open=True, max=0.5),
    default=DEFAULT_DELTA,
    show_default=True,
    help="Relative step of the error routine.",
)
def estimate(
    scenario: Path | None,
    as_json: bool,
    mc_samples: int | None,
    seed: int | None,
    percentiles: tuple[float, ...],
    delta: float,
) -> None:
    """Estimate a project's cost and its uncertainty.

    SCENARIO is a TOML scenario file; without it the embedded default (Ada County, 1978).
    """
    from ..project.contingency import answers_json
    from ..project.estimate import run_estimate
    from ..project.estimate_text import estimate_text

    chosen = scenario_at(scenario)
    with progress(mc_samples or 0, "Monte Carlo") as step:
        result = run_estimate(chosen, delta, mc_samples, seed, step, percentiles)
    if as_json:
        data = result.to_json()
        if result.monte_carlo is not None:
            data.update(answers_json(result))
        click.echo(json.dumps(data, indent=2, allow_nan=False))
    else:
        click.echo(estimate_text(result))


COMMANDS = (new, estimate)
