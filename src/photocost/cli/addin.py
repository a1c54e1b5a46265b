"""The add-in's maker: ``addin-lite`` writes the self-contained module for xlwings Lite."""

from __future__ import annotations

from pathlib import Path

import click

from .common import output_option

__all__ = ["COMMANDS"]


@click.command("addin-lite")
@output_option(
    default=Path("addin") / "lite" / "main.py",
    show_default=True,
    help="Where to write the module.",
)
@click.option("--force", is_flag=True, help="Overwrite an existing file that holds something else.")
def addin_lite(output: Path, force: bool) -> None:
    """Write the self-contained module for xlwings Lite (paste it into the Lite editor)."""
    from ..addin.lite import lite_module
    from ..boundary.atomic_write import write_text

    text = lite_module()
    written_to = write_text(output, text, force)
    click.echo(f"wrote {written_to} ({len(text.splitlines()):,} lines)")


COMMANDS = (addin_lite,)
