"""Command-line entry point: one command, `hyperarc`, with a sub-command per job.

Each job's commands live in their own module and register on the shared Typer app; this
module only wires them together and turns every `HyperarcError` into one line on stderr
with exit status 2 (the architecture notes: errors are part of the interface).
"""

from __future__ import annotations

import sys

from typer import Abort
from typer._click.exceptions import ClickException, NoArgsIsHelpError, UsageError

from hyperarc.cli import (  # noqa: F401  (register commands)
    assembly,
    batch,
    cad,
    feeder,
    peg,
    repair,
    report,
    simulate,
)
from hyperarc.cli.app import app
from hyperarc.cli.common import flag_of
from hyperarc.errors import HyperarcError, printable_line

EXIT_BAD_INPUT = 2


def main(argv: list[str] | None = None) -> None:
    """Run the CLI and exit with its status: 0 on success, 2 on bad input.

    Usage errors (an unknown option, a value of the wrong type) are printed as one line too,
    naming the option, instead of Typer's framed panel.
    """
    try:
        result = app(args=argv, prog_name="hyperarc", standalone_mode=False)
    except HyperarcError as error:
        _fail(error.describe(flag_of), EXIT_BAD_INPUT)
    except NoArgsIsHelpError as error:
        # `hyperarc` or a group without a command: show the help, as Typer would.
        print(error.ctx.get_help() if error.ctx else str(error), file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)
    except UsageError as error:
        command = error.ctx.command_path if error.ctx else "hyperarc"
        _fail(f"{error.format_message()} (see '{command} --help')", EXIT_BAD_INPUT)
    except ClickException as error:
        _fail(error.format_message(), error.exit_code)
    except (Abort, KeyboardInterrupt):
        _fail("interrupted", 130)
    sys.exit(result if isinstance(result, int) else 0)


def _fail(message: str, status: int) -> None:
    # A name from a file may hold escapes or surrogates; the terminal gets them escaped.
    print(f"hyperarc: error: {printable_line(message)}", file=sys.stderr)
    sys.exit(status)


__all__ = ["app", "main"]
