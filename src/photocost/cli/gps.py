"""The GPS-era planning of HR-342: ``flightplan``, ``antenna``, ``camera``,
``camera-workbook`` and ``gps-savings``."""

from __future__ import annotations

import dataclasses
import json
from dataclasses import replace
from pathlib import Path

import click
from click.core import ParameterSource

from ..gps.camera import METHODS
from .common import OVERLAP, SIZE, output_option, scenario_at, written

__all__ = ["COMMANDS"]


@click.command()
@click.option(
    "--length",
    "L",
    type=SIZE,
    help="Project length along the flight lines, m [the scenario's block, or 5000].",
)
@click.option("--width", "W", type=SIZE, help="Project width, m [the scenario's, or 3000].")
@click.option(
    "--height",
    "H",
    type=SIZE,
    help="Flying height above ground, m [the scenario's model H, or 914.4].",
)
@click.option(
    "--focal",
    "f",
    type=SIZE,
    help="Focal length, m [the scenario's camera, the model's 0.150; or the report's 0.152].",
)
@click.option(
    "--format",
    "D",
    type=SIZE,
    help="Photo format side, m [the scenario's 0.225; or a 9 in film's 0.2286].",
)
@click.option(
    "--forward",
    "FO",
    type=OVERLAP,
    default=0.6,
    show_default=True,
    help="Forward overlap (fraction).",
)
@click.option(
    "--lateral",
    "LO",
    type=OVERLAP,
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
    help="The flight this scenario's estimate prices (its block as the model flies it, 67 % "
    "endlap and sidelap); with a plan option (--length, --forward...), a plan the report's way "
    "from its block and flying height; also what --crossfield compares.",
)
def flightplan(
    as_json: bool, crossfield: bool, scenario: Path | None, **given: float | None
) -> None:
    """Plan the flight and the control for a rectangular project (Iowa DOT HR-342 §4.5)."""
    from ..gps.flightplan import (
        FLIGHT_INPUTS,
        FLOWN,
        control_plan,
        crossfield_geometry,
        flight_plan,
        inputs_for,
        model_flight,
    )
    from ..gps.report import flightplan_text
    from ..project.estimate import run_estimate
    from ..project.estimate_text import block_words
    from ..project.numbers import number

    est = run_estimate(scenario_at(scenario)) if scenario is not None or crossfield else None
    context = click.get_current_context()
    typed = [k for k in given if context.get_parameter_source(k) is ParameterSource.COMMANDLINE]
    title = "Flight plan (Iowa DOT HR-342 §4.5)"
    meanings = None
    if scenario is not None and not typed:  # the flight the estimate prices: one count
        plan, values = model_flight(est)
        title = (
            "The cost model's flight of the scenario's block, the one its estimate prices\n"
            "(Crossfield: 67 % endlap and sidelap, G = 1.5·H; with --length, --forward... the "
            f"report's way)\n{block_words(est)}"
        )
        meanings = FLOWN
    else:
        if scenario is not None:
            values = inputs_for(est)
        else:
            values = {key: default for key, (_, _, default, _) in FLIGHT_INPUTS.items()}
        values.update({key: v for key, v in given.items() if v is not None})
        plan = flight_plan(values)
    comparison = None
    if crossfield:
        comparison = crossfield_geometry(est.outputs)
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
    us = est is not None and est.scenario.bid.units == "US"  # a US job reads in US units
    click.echo(flightplan_text(plan, control, values, title, us, meanings))
    if comparison is not None:
        c = comparison
        click.echo(
            f"\nThe cost model's own flight (67 %/67 %, {c['length']:,.0f} m × "
            f"{c['width']:,.0f} m flown, G = {c['F']:,.1f} m):\n  {number(c['strips'], 4)} "
            f"strips × {number(c['photos_per_strip'], 4)} photos = NPPC "
            f"{number(c['NPPC'], 4)} photos; {c['line_length']:,.0f} m of flight lines"
        )


@click.command()
@click.argument("trajectory", type=click.Path(path_type=Path, dir_okay=False, exists=True))
@click.argument("exposures", type=click.Path(path_type=Path, dir_okay=False, exists=True))
@output_option(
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
    from ..boundary.atomic_write import write_text
    from ..gps.camera import camera_positions, read_exposures, read_trajectory
    from ..gps.report import positions_csv

    positions = camera_positions(
        read_trajectory(trajectory), read_exposures(exposures), offset, method, str(trajectory)
    )
    text = positions_csv(positions, method)
    if output is None:
        click.echo(text, nl=False)
        return
    write_text(output, text, force, inputs=[trajectory, exposures])
    click.echo(f"wrote {output} ({len(positions):,} exposures, {method} interpolation)")


@click.command("camera-workbook")
@output_option(
    default=Path("workbook") / "camera.xlsx",
    show_default=True,
)
@click.option("--force", is_flag=True, help="Overwrite an existing file that holds something else.")
def camera_workbook(output: Path, force: bool) -> None:
    """Write the workbook where a trajectory and exposure times give camera positions."""
    from ..workbook.build import build_camera_workbook, save_workbook

    existed = output.exists()
    save_workbook(build_camera_workbook(), output, force)
    click.echo(written(output, existed, force, "camera positions"))


@click.command()
@click.option(
    "--relative",
    type=SIZE,
    default=0.005,
    show_default=True,
    help="Relative accuracy of the antenna positions, m.",
)
@click.option(
    "--angular",
    type=SIZE,
    default=0.0001,
    show_default=True,
    help="Angular accuracy wanted, radians.",
)
def antenna(relative: float, angular: float) -> None:
    """The antenna separation that resolves camera attitude: L = s_rel / s_ang (HR-342 §6.6)."""
    from ..gps.flightplan import antenna_separation

    separation = antenna_separation(relative, angular)
    click.echo(
        f"antennas {separation:,.3g} m apart resolve {angular:g} rad from positions "
        f"good to {relative:g} m"
    )


@click.command("gps-savings")
@click.argument("scenario", required=False, type=click.Path(path_type=Path, dir_okay=False))
def gps_savings(scenario: Path | None) -> None:
    """The report's GPS savings applied to a scenario's photography, control and triangulation."""
    from ..core.control import CONVENTIONAL
    from ..core.savings import SavingsRates, baseline_from_model
    from ..core.savings import gps_savings as savings_table
    from ..gps.report import savings_text
    from ..project.estimate import run_estimate

    plan = scenario_at(scenario)
    method = plan.control.method
    # the report's cuts are of a conventional job: a plan by GPS is its baseline without them
    est = run_estimate(replace(plan, control=plan.control.as_method(CONVENTIONAL)))
    table = savings_table(baseline_from_model(est.outputs), SavingsRates())
    click.echo(savings_text(table, est.scenario.bid.currency))
    if method != CONVENTIONAL:
        click.echo(
            f"  (the baseline: this plan with conventional control; its own {method}, priced "
            "through the model, is `photocost compare --methods`)"
        )


COMMANDS = (flightplan, antenna, camera, camera_workbook, gps_savings)
