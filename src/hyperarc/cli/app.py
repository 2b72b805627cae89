"""The `hyperarc` Typer application that every sub-command module registers on."""

from __future__ import annotations

from typing import Annotated, Any

import typer
from typer.core import TyperArgument, TyperOption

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
    # `-h` is `--help` too, for every command.
    context_settings={"help_option_names": ["-h", "--help"]},
)


class _PlainArgument(TyperArgument):
    """An argument shown as its name in capitals (``FILE``, ``PATHS...``), in the usage line
    and in the help rows, where this Typer version writes ``{file}`` and ``file <path>``."""

    @property
    def display_name_raw(self) -> str:
        return self.metavar or (self.name or "").upper()

    def _usage_display_name(self) -> str:
        name = self.display_name_raw if self.required else f"[{self.display_name_raw}]"
        return name + ("..." if self.nargs != 1 else "")

    def display_type_rich(self, ctx: Any) -> str | None:
        return None


class _PlainOption(TyperOption):
    """A repeatable option shown as ``--group <str>...``, where this Typer version writes
    ``<list[str]>``."""

    def display_type_rich(self, ctx: Any) -> str | None:
        shown = super().display_type_rich(ctx)
        if shown and shown.startswith("<list[") and shown.endswith("]>"):
            return f"<{shown[6:-2]}>..."
        return shown


def plain_arguments(command: Any) -> Any:
    """`command` (a click command or group, as `typer.main.get_command` builds it) with
    every argument shown as `_PlainArgument` does and every option as `_PlainOption`;
    returned for chaining."""
    for param in getattr(command, "params", ()):
        if type(param) is TyperArgument:
            param.__class__ = _PlainArgument
        elif type(param) is TyperOption:
            param.__class__ = _PlainOption
    for sub in getattr(command, "commands", {}).values():
        plain_arguments(sub)
    return command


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


__all__ = ["app", "plain_arguments"]
