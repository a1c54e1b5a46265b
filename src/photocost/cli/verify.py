"""What comes back: ``verify`` (is it still the model?) and ``extract`` (its inputs)."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import click

from ..boundary.collector import let_go, paused
from ..verify.engines import ENGINES
from .common import EXIT_REFUSED, output_option, progress

if TYPE_CHECKING:
    from ..project.scenario import Scenario

__all__ = ["COMMANDS"]


@click.command()
@click.argument("paths", nargs=-1, required=True, type=click.Path(path_type=Path, exists=True))
@click.option(
    "--engine",
    type=click.Choice(ENGINES),
    default="auto",
    show_default=True,
    help="What recomputes the workbook: auto (a file the audit finds clean is checked "
    "against the reference, any other recomputed by LibreOffice when it is installed), "
    "formulas (in Python: about half a minute a file), libreoffice, both.",
)
@click.option("--json", "as_json", is_flag=True, help="Print a machine-readable report.")
@click.option(
    "--junit",
    type=click.Path(path_type=Path, dir_okay=False),
    help="Also write a JUnit XML report (for CI systems).",
)
@click.option("--force", is_flag=True, help="Replace an existing --junit report.")
@click.option(
    "--against",
    "sent",
    type=click.Path(path_type=Path, exists=True),
    help="What was sent (a scenario .toml or the workbook sent; a folder of them, matched by "
    "name): list every input, bid term, block, distribution, group and calibration value the "
    "returned workbook changed, each with its effect on TPCOST, the P80 and the bid total "
    "(alone, and all together); exit 1 when anything changed.",
)
@click.option(
    "--allow-cosmetic",
    is_flag=True,
    help="Report presentation changes (hidden rows, formats, ...) without failing on them.",
)
@paused()  # its workbooks' objects live until the reports are out (boundary.collector)
def verify(
    paths: tuple[Path, ...],
    engine: str,
    as_json: bool,
    junit: Path | None,
    force: bool,
    sent: Path | None,
    allow_cosmetic: bool,
) -> None:
    """Check that workbooks are still the model and their numbers right; never changes them.

    PATHS are workbooks or folders of them. Exit status: 0 all hold, 1 findings (presentation
    changes included, unless --allow-cosmetic), 2 a file was refused or could not be read.
    """
    from ..boundary.atomic_write import atomic_write, check_target
    from ..verify.discovery import workbook_files
    from ..verify.report import junit_xml, report_text, summary_table
    from ..verify.verifier import Verifier

    files = workbook_files(paths)
    if not files:
        click.echo("photocost: no .xlsx workbooks found", err=True)
        sys.exit(EXIT_REFUSED)
    if junit is not None:
        check_target(junit, force, files)
    verifier = Verifier(engine, allow_cosmetic)
    with progress(len(files), "Verifying") as step:
        reports = verifier.verify_all(files, step)
    compared = [_compared(path, sent) for path in files] if sent is not None else []
    if as_json:
        data = [r.to_json() for r in reports]
        for entry, (comparison, _, why) in zip(data, compared, strict=False):
            entry.update(comparison.to_json() if comparison else {"changes": None, "why": why})
        click.echo(json.dumps(data[0] if len(paths) == 1 and len(files) == 1 else data, indent=2))
    else:
        if compared:
            from ..verify.against import comparison_text  # only when asked
        for k, report in enumerate(reports):
            click.echo(report_text(report))
            if compared:
                comparison, currency, why = compared[k]
                click.echo(comparison_text(comparison, currency) if comparison else f"  {why}")
        if len(reports) > 1:
            click.echo("")
            click.echo(summary_table(reports))
    if junit is not None:
        xml = junit_xml(reports)
        atomic_write(junit, lambda tmp: tmp.write_bytes(xml), force=force)
    status = max(r.status for r in reports)
    for comparison, _, _why in compared:
        status = max(status, EXIT_REFUSED if comparison is None else int(bool(comparison.changes)))
    sys.exit(status)


def _compared(returned: Path, sent: Path):  # type: ignore[no-untyped-def]
    """The returned workbook against what was sent: (the comparison, the currency, None), or
    (None, "", why it cannot be made)."""
    from ..boundary.open_workbook import load_untrusted
    from ..core.errors import PhotocostError
    from ..verify.against import compare_scenarios, sent_for, sent_scenario
    from ..workbook.read import scenario_from_workbook

    let_go()  # the workbooks read before this one (the collector is paused)
    match = sent_for(returned, sent)
    if match is None:
        return None, "", f"not compared: no sent file named {returned.stem} in {sent}"
    try:
        before = sent_scenario(match)
        after = scenario_from_workbook(load_untrusted(returned), str(returned))
    except PhotocostError as error:
        return None, "", f"not compared with {match.name}: {error.message}"
    return compare_scenarios(before, after, match.name), after.bid.currency, None


@click.command()
@click.argument("workbook", type=click.Path(path_type=Path, dir_okay=False, exists=True))
@output_option(
    required=True,
    help="The scenario file to write (.toml).",
)
@click.option("--force", is_flag=True, help="Extract despite audit findings; overwrite OUTPUT.")
def extract(workbook: Path, output: Path, force: bool) -> None:
    """Write the inputs and metadata of an edited workbook back to a scenario file.

    A workbook whose structure audit fails is refused unless --force is given.
    """
    from ..boundary.atomic_write import write_text
    from ..boundary.open_workbook import load_untrusted
    from ..project.numbers import count as counted
    from ..project.scenario_toml import scenario_document
    from ..verify.structure.audit import audit, trials_of
    from ..workbook.build import build_workbook
    from ..workbook.read import scenario_from_workbook

    found = load_untrusted(workbook)
    scenario = scenario_from_workbook(found, str(workbook))
    # what the generator writes for this scenario (its block, the units its inputs were typed in)
    expected = build_workbook(scenario, trials_of(found))
    findings = [f for f in audit(found, expected) if f.kind != "input-range"]
    if findings and not force:
        for finding in findings:
            click.echo(f"  - {finding.message}", err=True)
        click.echo(
            f"photocost: {workbook} is no longer the model ({counted(len(findings), 'finding')}); "
            "use --force to extract its inputs anyway",
            err=True,
        )
        sys.exit(EXIT_REFUSED)
    text = scenario_document(scenario, _template(scenario.text, workbook.name), str(output))
    write_text(output, text, force, inputs=[workbook])
    click.echo(f"wrote {output} ({scenario.project.name})")
    _alternates_beside(scenario, output, workbook)


def _alternates_beside(scenario: Scenario, output: Path, workbook: Path) -> None:
    """Each alternate's plan the workbook priced, written beside ``output`` where no file of
    its name is (so the scenario builds again); a file there already is the user's, kept."""
    from ..boundary.atomic_write import write_text
    from ..workbook.alternates_sheet import plan_text

    for alternate in scenario.alternates:
        target = output.parent / alternate.file
        if target.exists():
            click.echo(f"  kept {target}: the alternate's file there is the one a build prices")
            continue
        head = f"# the alternate's plan as {workbook.name} priced it (photocost extract)\n"
        write_text(target, head + plan_text(alternate.plan), inputs=[workbook])
        click.echo(f"  wrote {target} (alternate: {alternate.plan.project.name})")


def _template(kept: str, name: str) -> str:
    """What extract writes the values into: the scenario file's text the workbook keeps (its
    Scenario sheet), else the blank template, each input's explanation kept above its value."""
    import tomlkit
    from tomlkit.exceptions import TOMLKitError

    from ..project.scenario import template_path

    try:
        tomlkit.parse(kept)
        if kept:
            return kept
    except TOMLKitError:
        click.echo(f"photocost: {name}'s Scenario sheet is not TOML: the blank template is used")
    blank = template_path("blank.toml").read_text(encoding="utf-8")
    return f"# extracted from {name} by photocost extract\n" + blank


COMMANDS = (verify, extract)
