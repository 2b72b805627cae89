"""The `hyperarc` Typer application that every sub-command module registers on."""

from __future__ import annotations

from typing import Annotated

import typer

import hyperarc

app = typer.Typer(
    name="hyperarc",
    help=(
        "Robotic task planning: AND/OR graphs of assembly plans, repair (Replace-Part), "
        "configuration maps, fence feeders, peg insertion and orienting plans."
    ),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    # Plain help text: it shows a boolean option as a flag (``--json``), where the rich
    # panels of this Typer version print it as ``--json <bool>`` as if it took a value.
    rich_markup_mode=None,
)


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"hyperarc {hyperarc.__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[
        bool,
        typer.Option(
            "--version", help="Print the version and exit.", callback=_print_version, is_eager=True
        ),
    ] = False,
) -> None:
    """Options of `hyperarc` itself, before any command."""
