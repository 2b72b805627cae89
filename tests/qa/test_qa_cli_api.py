"""The command line over the public API: flags for parameters, --version, flags in --help, and
a registered file format reaching the commands (issue 11). In-process runs (`cli` fixture)."""

from __future__ import annotations

import json
from pathlib import Path

import hyperarc
from hyperarc.inputs import LOADERS

SATELLITE = Path(__file__).resolve().parents[2] / "examples" / "satellite.yaml"


def test_library_parameters_print_as_flags(cli, clean_error) -> None:
    clean_error(cli("graph", SATELLITE, "--max-nodes", "3"), "raise --max-nodes")
    clean_error(cli("repair", SATELLITE, "--replace", "Q"), "--replace: 'Q' is not a part")


def test_version(cli) -> None:
    run = cli("--version")
    assert run.code == 0
    assert run.out.strip() == f"hyperarc {hyperarc.__version__}"
    assert hyperarc.__version__[0].isdigit()


def test_boolean_options_show_as_flags_in_help(cli) -> None:
    for command in ("graph", "plans", "repair", "feeder", "peg"):
        run = cli(command, "--help")
        assert run.code == 0, run.err
        assert "<bool>" not in run.out, command
        assert "--json " in run.out  # the flag, then its help: no value to give
        assert "--limit <int>" in run.out or command != "plans"  # options with values say so


def test_a_registered_loader_reaches_the_commands(cli, tmp_path) -> None:
    # What a new reader does: register its suffix; `load` and every command then read it.
    twin = tmp_path / "product.twin"
    twin.write_text("")
    hyperarc.register_loader([".twin"], lambda path: hyperarc.load(SATELLITE))
    try:
        run = cli("graph", twin, "--json")
    finally:
        del LOADERS[".twin"]
    assert run.code == 0, run.err
    assert json.loads(run.out)["parts"] == 5
