"""The ``photocost`` command line: one group, its commands in a module per kind of work.

The commands are listed in the order a project uses them, the order their modules register
them below. Each command imports its own work when it runs, so ``photocost estimate`` loads
neither the workbook's spreadsheet library nor the verifier. Every refusal the package raises
(:class:`~photocost.core.errors.PhotocostError`) is caught once, here: one line on stderr that
names the input and the rule, exit status 2, never a traceback.
"""

from __future__ import annotations

import click

from .._version import __version__
from ..boundary.collector import left_for_the_exit
from ..core.errors import PhotocostError
from . import addin, compare, gps, history, project, verify, workbook
from .common import EXIT_REFUSED

__all__ = ["cli", "main"]


class _Commands(click.Group):
    """The command list in working order (the order of registration), each with its whole
    first sentence, and every refusal of the package as one line and exit status 2."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(self.commands)

    def format_commands(self, ctx: click.Context, formatter: click.HelpFormatter) -> None:
        rows = []
        for name in self.list_commands(ctx):
            command = self.get_command(ctx, name)
            if command is not None and not command.hidden:
                rows.append((name, command.get_short_help_str(limit=1000)))
        if rows:
            with formatter.section("Commands"):
                formatter.write_dl(rows)

    def invoke(self, ctx: click.Context) -> object:
        try:
            return super().invoke(ctx)
        except PhotocostError as error:
            click.echo(f"photocost: {error}", err=True)
            ctx.exit(EXIT_REFUSED)


@click.group(cls=_Commands, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="photocost")
def cli() -> None:
    """Crossfield's (1985) high-precision photogrammetry cost model, with its uncertainty."""


#: the command modules in the order a project uses their commands
for _module in (project, workbook, verify, compare, gps, addin, history):
    for _command in _module.COMMANDS:
        cli.add_command(_command)


def main() -> None:
    """Console-script entry point."""
    try:
        cli()
    finally:
        left_for_the_exit()
