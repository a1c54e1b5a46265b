"""The ``photocost`` command line."""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import click

from . import __version__
from .errors import PhotocostError
from .estimate import run_estimate
from .lite import lite_module
from .report import estimate_text
from .scenario import Scenario, default_scenario, load_scenario
from .uncertainty import DEFAULT_DELTA
from .workbook.build import DEFAULT_WORKBOOK, atomic_write, write_workbook

__all__ = ["main"]

#: Exit status for a refused scenario or file (click uses the same for usage errors).
EXIT_REFUSED = 2


def _fail(error: PhotocostError) -> None:
    click.echo(f"photocost: {error}", err=True)
    sys.exit(EXIT_REFUSED)


def _scenario(path: Path | None) -> Scenario:
    return default_scenario() if path is None else load_scenario(path)


@contextmanager
def _progress(total: int, label: str) -> Iterator[Callable[[int], None] | None]:
    """A progress bar on stderr when it is a terminal; nothing otherwise."""
    if not sys.stderr.isatty():
        yield None
        return
    with click.progressbar(length=total, label=label, file=sys.stderr) as bar:
        yield bar.update


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="photocost")
def cli() -> None:
    """Crossfield's (1985) high-precision photogrammetry cost model, with its uncertainty."""


@cli.command()
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object instead of a report.")
@click.option("--mc", "mc_samples", type=click.IntRange(min=2), help="Add N Monte Carlo samples.")
@click.option("--seed", type=int, help="Seed for Monte Carlo (reproducible samples).")
@click.option(
    "--delta",
    type=click.FloatRange(min=0, min_open=True, max=0.5),
    default=DEFAULT_DELTA,
    show_default=True,
    help="Relative step of the error routine.",
)
def estimate(
    scenario: Path | None, as_json: bool, mc_samples: int | None, seed: int | None, delta: float
) -> None:
    """Estimate a project's cost and its uncertainty.

    SCENARIO is a TOML scenario file; without it the embedded default (Ada County, 1978).
    """
    try:
        chosen = _scenario(scenario)
        with _progress(mc_samples or 0, "Monte Carlo") as progress:
            result = run_estimate(chosen, delta, mc_samples, seed, progress)
    except PhotocostError as error:
        _fail(error)
    if as_json:
        click.echo(json.dumps(result.to_json(), indent=2, allow_nan=False))
    else:
        click.echo(estimate_text(result))


@cli.command()
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "-o",
    "--output",
    type=click.Path(path_type=Path, dir_okay=False),
    default=DEFAULT_WORKBOOK,
    show_default=True,
    help="The workbook to write (.xlsx).",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file that holds something else.")
def build(scenario: Path | None, output: Path, force: bool) -> None:
    """Write the live-formula workbook for a scenario.

    Every equation is a cell formula over named input cells, so editing an input in Excel or
    LibreOffice updates every cost and the uncertainty. SCENARIO defaults to the embedded one.
    An existing OUTPUT that holds something else is kept unless --force is given.
    """
    if output.suffix.lower() != ".xlsx":
        raise click.BadParameter(f"{output}: the workbook must be an .xlsx file", param_hint="-o")
    try:
        chosen = _scenario(scenario)
        written = write_workbook(chosen, output, force)
        warnings = run_estimate(chosen).warning_texts()
    except PhotocostError as error:
        _fail(error)
    click.echo(f"wrote {written} ({chosen.project.name})")
    for warning in warnings:
        click.echo(f"  ! {warning}")


@cli.command("addin-lite")
@click.option(
    "-o",
    "--output",
    type=click.Path(path_type=Path, dir_okay=False),
    default=Path("addin") / "lite" / "main.py",
    show_default=True,
    help="Where to write the module.",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file that holds something else.")
def addin_lite(output: Path, force: bool) -> None:
    """Write the self-contained module for xlwings Lite (paste it into the Lite editor)."""
    text = lite_module()
    try:
        written = atomic_write(
            output,
            lambda tmp: tmp.write_text(text, encoding="utf-8"),
            force,
            lambda old, _new: old.read_text(encoding="utf-8", errors="replace") == text,
        )
    except PhotocostError as error:
        _fail(error)
    click.echo(f"wrote {written} ({len(text.splitlines()):,} lines)")


def main() -> None:
    """Console-script entry point."""
    cli()


if __name__ == "__main__":  # pragma: no cover
    main()
