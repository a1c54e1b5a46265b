"""The ``photocost`` command line."""

from __future__ import annotations

import dataclasses
import json
import math
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import click

from ._version import __version__
from .addin.lite import lite_module
from .bid.export import write_bid
from .core.errors import PhotocostError
from .core.hdr import MAX_SEED, MAX_TRIAL
from .core.montecarlo import DEFAULT_SEED, DEFAULT_TRIALS
from .core.uncertainty import DEFAULT_DELTA
from .gps.camera import METHODS, camera_positions, read_exposures, read_trajectory
from .gps.flightplan import (
    FLIGHT_INPUTS,
    antenna_separation,
    control_plan,
    crossfield_geometry,
    flight_plan,
    inputs_for,
)
from .gps.report import flightplan_text, positions_csv, savings_text
from .gps.savings import SavingsRates, baseline_from_model, gps_savings
from .io.atomic_write import atomic_write, check_target, write_text
from .project.estimate import run_estimate
from .project.estimate_text import estimate_text
from .project.new_scenario import (
    QUESTIONS,
    Answer,
    Question,
    answer,
    default_for,
    filled_template,
    still_to_fill,
)
from .project.scenario import Scenario, default_scenario, load_scenario
from .verify.audit import audit
from .verify.discovery import workbook_files
from .verify.extract import load_untrusted, scenario_from_workbook, scenario_toml
from .verify.report import junit_xml, report_text, summary_table
from .verify.verifier import ENGINES, Verifier
from .workbook.build import DEFAULT_WORKBOOK, build_camera_workbook, write_workbook
from .workbook.fingerprint import same_workbook
from .workbook.layout import MAX_TRIALS, MIN_TRIALS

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


def _written(path: Path, existed: bool, force: bool, name: str) -> str:
    """What a writing command did: wrote a new file, replaced one (--force), or left alone a
    file that already held exactly this (an existing file that differs is refused before)."""
    if existed and not force:
        return f"unchanged: {path} already holds this ({name})"
    return f"{'replaced' if existed else 'wrote'} {path} ({name})"


def _output_option(**kwargs: object):  # type: ignore[no-untyped-def]
    """The ``-o/--output FILE`` option the writing commands share."""
    return click.option("-o", "--output", type=click.Path(path_type=Path, dir_okay=False), **kwargs)


class _Finite(click.FloatRange):
    """A finite number within a range (click's FloatRange lets NaN through)."""

    def convert(self, value: object, param: object, ctx: object) -> float:
        number = super().convert(value, param, ctx)
        if not math.isfinite(number):
            self.fail(f"{value!r} is not a finite number", param, ctx)
        return number


#: a length, height or accuracy of a real survey (m, rad): positive, and not astronomical
_SIZE = _Finite(min=0, min_open=True, max=1e7)
_OVERLAP = _Finite(min=0, max=1, max_open=True)


class _PercentileList(click.ParamType):
    """A comma-separated list of percentiles, each from 1 to 99 (decimals allowed)."""

    name = "P,P,..."

    def convert(self, value: object, param: object, ctx: object) -> tuple[float, ...]:
        if isinstance(value, tuple):
            return value
        try:
            numbers = tuple(
                float(part.strip().upper().removeprefix("P")) for part in str(value).split(",")
            )
        except ValueError:
            self.fail(f"{value!r}: give percentiles as numbers, e.g. 10,50,80,90", param, ctx)
        for p in numbers:
            if not 1 <= p <= 99:
                self.fail(f"{p:g}: a percentile must be between 1 and 99", param, ctx)
        return numbers


#: the commands in the order a project uses them (``--help`` lists them so)
COMMAND_ORDER = (
    "new",
    "estimate",
    "build",
    "bid",
    "verify",
    "extract",
    "flightplan",
    "antenna",
    "camera",
    "camera-workbook",
    "gps-savings",
    "addin-lite",
)


class _Commands(click.Group):
    """The command list in working order, each with its whole first sentence (not cut off)."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        rank = {name: i for i, name in enumerate(COMMAND_ORDER)}
        return sorted(super().list_commands(ctx), key=lambda n: rank.get(n, len(rank)))

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        rows = []
        for name in self.list_commands(ctx):
            command = self.get_command(ctx, name)
            if command is not None and not command.hidden:
                rows.append((name, command.get_short_help_str(limit=1000)))
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)


@click.group(cls=_Commands, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="photocost")
def cli() -> None:
    """Crossfield's (1985) high-precision photogrammetry cost model, with its uncertainty."""


@cli.command()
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
    answers: dict[str, Answer] = {}
    project: dict[str, str] = {}
    try:
        check_target(path, force)
        if interview:
            project["name"] = click.prompt("Project name", default="New project")
            project["client"] = click.prompt("Client", default="", show_default=False)
            for question in QUESTIONS:
                answers[question.symbol] = click.prompt(
                    question.text,
                    default=default_for(question, answers) or None,
                    value_proc=lambda text, q=question: _answered(q, text),
                )
        text = filled_template(answers, project)
        existed = path.exists()
        write_text(path, text, force)
    except PhotocostError as error:
        _fail(error)
    click.echo(_written(path, existed, force, project.get("name", "the template")))
    missing = still_to_fill(text)
    if missing:
        click.echo(
            f"  {len(missing)} inputs still to fill (marked nan): {', '.join(missing)}; "
            f"then: photocost estimate {path}"
        )
    else:
        click.echo(f"  every input has a value; next: photocost estimate {path}")


def _answered(question: Question, text: str) -> Answer:
    """An interview answer, or click's prompt asks again, saying why."""
    try:
        return answer(question, text)
    except ValueError as exc:
        raise click.BadParameter(str(exc)) from exc


@cli.command()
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
    type=_PercentileList(),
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
    try:
        chosen = _scenario(scenario)
        with _progress(mc_samples or 0, "Monte Carlo") as progress:
            result = run_estimate(chosen, delta, mc_samples, seed, progress, percentiles)
    except PhotocostError as error:
        _fail(error)
    if as_json:
        click.echo(json.dumps(result.to_json(), indent=2, allow_nan=False))
    else:
        click.echo(estimate_text(result))


@cli.command()
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
@_output_option(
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
    try:
        if from_workbook is not None:
            chosen = scenario_from_workbook(load_untrusted(from_workbook), str(from_workbook))
        else:
            chosen = _scenario(scenario)
        sources = [p for p in (scenario, from_workbook) if p is not None]
        existed = output.exists()
        written = write_workbook(chosen, output, force, trials, inputs=sources)
        warnings = run_estimate(chosen).warning_texts()
    except PhotocostError as error:
        _fail(error)
    click.echo(_written(written, existed, force, chosen.project.name))
    for warning in warnings:
        click.echo(f"  ! {warning}")


@cli.command()
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
@_output_option(
    required=True,
    help="The bid to write: .xlsx (the client's Bid and the firm's Pricing), .pdf (the "
    "client's Bid alone) or .csv (the client's line items and tax).",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file.")
def bid(scenario: Path | None, output: Path, force: bool) -> None:
    """Write a bid: the client's prices by task, tax, scope, terms; the firm's pricing apart.

    SCENARIO defaults to the embedded one; its optional [firm] and [bid] tables (documented in
    templates/blank.toml) give the letterhead, number, dates, markups, tax and terms. The
    format follows the extension of OUTPUT.
    """
    try:
        chosen = _scenario(scenario)
        existed = output.exists()
        written = write_bid(chosen, output, force, inputs=[scenario] if scenario else [])
    except PhotocostError as error:
        _fail(error)
    click.echo(_written(written, existed, force, chosen.project.name))
    if not chosen.bid.date:
        click.echo("  the bid is dated the day it is printed: give [bid] date to fix its date")


@cli.command()
@click.argument("paths", nargs=-1, required=True, type=click.Path(path_type=Path, exists=True))
@click.option(
    "--engine",
    type=click.Choice(ENGINES),
    default="auto",
    show_default=True,
    help="What recomputes the workbook: auto (a file the audit finds clean is checked "
    "against the reference, any other recomputed by formulas), formulas, libreoffice, both.",
)
@click.option("--json", "as_json", is_flag=True, help="Print a machine-readable report.")
@click.option(
    "--junit",
    type=click.Path(path_type=Path, dir_okay=False),
    help="Also write a JUnit XML report (for CI systems).",
)
@click.option("--force", is_flag=True, help="Replace an existing --junit report.")
@click.option(
    "--allow-cosmetic",
    is_flag=True,
    help="Report presentation changes (hidden rows, formats, ...) without failing on them.",
)
def verify(
    paths: tuple[Path, ...],
    engine: str,
    as_json: bool,
    junit: Path | None,
    force: bool,
    allow_cosmetic: bool,
) -> None:
    """Check that workbooks are still the model and their numbers right; never changes them.

    PATHS are workbooks or folders of them. Exit status: 0 all hold, 1 findings (presentation
    changes included, unless --allow-cosmetic), 2 a file was refused or could not be read.
    """
    files = workbook_files(paths)
    if not files:
        click.echo("photocost: no .xlsx workbooks found", err=True)
        sys.exit(EXIT_REFUSED)
    if junit is not None:
        try:
            check_target(junit, force, files)
        except PhotocostError as error:
            _fail(error)
    verifier = Verifier(engine, allow_cosmetic)
    with _progress(len(files), "Verifying") as progress:
        reports = verifier.verify_all(files, progress)
    if as_json:
        data = [r.to_json() for r in reports]
        click.echo(json.dumps(data[0] if len(paths) == 1 and len(files) == 1 else data, indent=2))
    else:
        for report in reports:
            click.echo(report_text(report))
        if len(reports) > 1:
            click.echo("")
            click.echo(summary_table(reports))
    if junit is not None:
        xml = junit_xml(reports)
        try:
            atomic_write(junit, lambda tmp: tmp.write_bytes(xml), force=force)
        except PhotocostError as error:
            _fail(error)
    sys.exit(max(r.status for r in reports))


@cli.command()
@click.argument("workbook", type=click.Path(path_type=Path, dir_okay=False, exists=True))
@_output_option(
    required=True,
    help="The scenario file to write (.toml).",
)
@click.option("--force", is_flag=True, help="Extract despite audit findings; overwrite OUTPUT.")
def extract(workbook: Path, output: Path, force: bool) -> None:
    """Write the inputs and metadata of an edited workbook back to a scenario file.

    A workbook whose structure audit fails is refused unless --force is given.
    """
    try:
        found = load_untrusted(workbook)
        findings = [f for f in audit(found) if f.kind != "input-range"]
        if findings and not force:
            for finding in findings:
                click.echo(f"  - {finding.message}", err=True)
            click.echo(
                f"photocost: {workbook} is no longer the model ({len(findings)} "
                "findings); use --force to extract its inputs anyway",
                err=True,
            )
            sys.exit(EXIT_REFUSED)
        scenario = scenario_from_workbook(found, str(workbook))
        text = scenario_toml(scenario)
        write_text(output, text, force, inputs=[workbook])
    except PhotocostError as error:
        _fail(error)
    click.echo(f"wrote {output} ({scenario.project.name})")


@cli.command()
@click.option(
    "--length",
    "L",
    type=_SIZE,
    help="Project length along the flight lines, m [the scenario's block, or 5000].",
)
@click.option("--width", "W", type=_SIZE, help="Project width, m [the scenario's, or 3000].")
@click.option(
    "--height",
    "H",
    type=_SIZE,
    help="Flying height above ground, m [the scenario's model H, or 914.4].",
)
@click.option("--focal", "f", type=_SIZE, default=0.152, show_default=True, help="Focal length, m.")
@click.option(
    "--format",
    "D",
    type=_SIZE,
    default=0.2286,
    show_default=True,
    help="Photo format side, m (9 in = 0.2286 m).",
)
@click.option(
    "--forward",
    "FO",
    type=_OVERLAP,
    default=0.6,
    show_default=True,
    help="Forward overlap (fraction).",
)
@click.option(
    "--lateral",
    "LO",
    type=_OVERLAP,
    default=0.3,
    show_default=True,
    help="Lateral overlap (fraction).",
)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@click.option(
    "--crossfield",
    is_flag=True,
    help="Also lay the cost model's geometry (67 %/67 %) beside its NPPC, for --scenario.",
)
@click.option(
    "--scenario",
    type=click.Path(path_type=Path, dir_okay=False),
    help="Plan this scenario's block: its length and width (or the square of side √A) and "
    "the model's flying height; also what --crossfield compares (default: the embedded one).",
)
def flightplan(
    as_json: bool, crossfield: bool, scenario: Path | None, **given: float | None
) -> None:
    """Plan the flight and the control for a rectangular project (Iowa DOT HR-342 §4.5)."""
    try:
        if scenario is not None:
            values = inputs_for(run_estimate(_scenario(scenario)))
        else:
            values = {key: default for key, (_, _, default, _) in FLIGHT_INPUTS.items()}
        values.update({key: v for key, v in given.items() if v is not None})
        plan = flight_plan(values)
        comparison = None
        if crossfield:
            chosen = _scenario(scenario)
            comparison = crossfield_geometry(
                chosen.values()["A"], run_estimate(chosen).outputs["G"]
            )
    except PhotocostError as error:
        _fail(error)
    control = control_plan(plan.strips, plan.photos_per_strip, values["FO"], values["LO"])
    if as_json:
        data = {
            "flight_plan": dataclasses.asdict(plan),
            "control_plan": {
                k: [dataclasses.asdict(r) for r in rows] for k, rows in control.items()
            },
        }
        if comparison is not None:
            data["crossfield"] = comparison
        click.echo(json.dumps(data, indent=2))
        return
    click.echo(flightplan_text(plan, control, values))
    if comparison is not None:
        c = comparison
        click.echo(
            f"\nThe cost model's geometry (67 %/67 %, square area of side {c['side']:,.0f} m, "
            f"F = G = {c['F']:,.1f} m):\n  {c['strips_exact']:.3f} strips × "
            f"{c['photos_per_strip_exact']:.3f} photos → {c['photos']:,.0f} photos as flown; "
            f"the model's NPPC = {c['NPPC']:,.1f} ({c['photos'] / c['NPPC']:.1%})"
        )


@cli.command()
@click.argument("trajectory", type=click.Path(path_type=Path, dir_okay=False, exists=True))
@click.argument("exposures", type=click.Path(path_type=Path, dir_okay=False, exists=True))
@_output_option(
    help="Write the positions as CSV here (default: print them).",
)
@click.option(
    "--method",
    type=click.Choice(METHODS),
    default="exact",
    show_default=True,
    help="exact: the parabola through three epochs; report: HR-342's variant.",
)
@click.option(
    "--offset",
    type=(float, float, float),
    default=(0.0, 0.0, 0.0),
    show_default=True,
    help="Antenna-to-camera offset dx dy dz, m.",
)
@click.option("--force", is_flag=True, help="Overwrite an existing OUTPUT.")
def camera(
    trajectory: Path,
    exposures: Path,
    output: Path | None,
    method: str,
    offset: tuple[float, float, float],
    force: bool,
) -> None:
    """Camera positions at exposure from an airborne-GPS trajectory (HR-342 §5.3).

    TRAJECTORY is a CSV of time, x, y, z (0.5 s or 1 s epochs); EXPOSURES a CSV of times.
    """
    try:
        positions = camera_positions(
            read_trajectory(trajectory), read_exposures(exposures), offset, method, str(trajectory)
        )
        text = positions_csv(positions, method)
        if output is None:
            click.echo(text, nl=False)
            return
        write_text(output, text, force, inputs=[trajectory, exposures])
    except PhotocostError as error:
        _fail(error)
    click.echo(f"wrote {output} ({len(positions):,} exposures, {method} interpolation)")


@cli.command("camera-workbook")
@_output_option(
    default=Path("workbook") / "camera.xlsx",
    show_default=True,
)
@click.option("--force", is_flag=True, help="Overwrite an existing file that holds something else.")
def camera_workbook(output: Path, force: bool) -> None:
    """Write the workbook where a trajectory and exposure times give camera positions."""
    wb = build_camera_workbook()
    try:
        atomic_write(output, lambda tmp: wb.save(tmp), force, same_workbook)
    except PhotocostError as error:
        _fail(error)
    click.echo(f"wrote {output}")


@cli.command()
@click.option(
    "--relative",
    type=_SIZE,
    default=0.005,
    show_default=True,
    help="Relative accuracy of the antenna positions, m.",
)
@click.option(
    "--angular",
    type=_SIZE,
    default=0.0001,
    show_default=True,
    help="Angular accuracy wanted, radians.",
)
def antenna(relative: float, angular: float) -> None:
    """The antenna separation that resolves camera attitude: L = s_rel / s_ang (HR-342 §6.6)."""
    try:
        separation = antenna_separation(relative, angular)
    except PhotocostError as error:
        _fail(error)
    click.echo(
        f"antennas {separation:,.3g} m apart resolve {angular:g} rad from positions "
        f"good to {relative:g} m"
    )


@cli.command("gps-savings")
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
def gps_savings_command(scenario: Path | None) -> None:
    """The report's GPS savings applied to a scenario's photography, control and triangulation."""
    try:
        est = run_estimate(_scenario(scenario))
    except PhotocostError as error:
        _fail(error)
    table = gps_savings(baseline_from_model(est.outputs), SavingsRates())
    click.echo(savings_text(table, est.scenario.bid.currency))


@cli.command("addin-lite")
@_output_option(
    default=Path("addin") / "lite" / "main.py",
    show_default=True,
    help="Where to write the module.",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file that holds something else.")
def addin_lite(output: Path, force: bool) -> None:
    """Write the self-contained module for xlwings Lite (paste it into the Lite editor)."""
    text = lite_module()
    try:
        written = write_text(output, text, force)
    except PhotocostError as error:
        _fail(error)
    click.echo(f"wrote {written} ({len(text.splitlines()):,} lines)")


def main() -> None:
    """Console-script entry point."""
    cli()


if __name__ == "__main__":  # pragma: no cover
    main()
