"""Pieces shared by the CLI modules: reading a product, building its graph with progress."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from hyperarc.andor import AndOrGraph, generate
from hyperarc.errors import InputError
from hyperarc.model.assembly import Assembly
from hyperarc.readwrite import read_blocking_graphs, read_product
from hyperarc.readwrite.assembly_file import load_document
from hyperarc.readwrite.blocking_graphs import part_id


def flag_of(parameter: str) -> str:
    """The command-line flag of a library parameter: ``max_nodes`` -> ``--max-nodes``.

    Library errors name parameters (`hyperarc.errors`); the CLI prints them as its flags,
    which are named after the parameters.
    """
    return "--" + parameter.replace("_", "-")


def load_contacts(path: Path) -> list[tuple[str, str]]:
    """A contact graph for blocking-graph folders: a YAML/JSON list of part-name pairs."""
    document = load_document(path)
    if isinstance(document, dict) and "contacts" in document:
        document = document["contacts"]
    if not isinstance(document, list):
        raise InputError(str(path), "contacts", "expected a list of [part, part] pairs")
    pairs = []
    for k, item in enumerate(document):
        if not (isinstance(item, list | tuple) and len(item) == 2):
            raise InputError(str(path), f"contacts[{k}]", "expected a pair [part, part]")
        first = part_id(item[0], str(path), f"contacts[{k}][0]")
        pairs.append((first, part_id(item[1], str(path), f"contacts[{k}][1]")))
    return pairs


def open_product(file: Path, contacts: Path | None = None) -> Assembly:
    """Read FILE (native assembly file or blocking-graph folder), with optional contacts."""
    if contacts is not None:
        if not file.is_dir():
            raise InputError("--contacts", None, "only applies to a folder of blocking graphs")
        return read_blocking_graphs(
            file, contacts=load_contacts(contacts), contacts_source=str(contacts)
        )
    from hyperarc.cad.bodies import is_cad_path

    if is_cad_path(file):
        from hyperarc.cli.cad import open_cad

        return open_cad(file).assembly()
    return read_product(file)


def build_graph(assembly: Assembly, max_nodes: int | None = None) -> AndOrGraph:
    """Generate the AND/OR graph, with a progress line on an interactive terminal."""
    if max_nodes is not None and max_nodes < 1:
        raise InputError("--max-nodes", None, f"expected a positive number, got {max_nodes}")
    if not sys.stderr.isatty():
        return generate(assembly, max_nodes=max_nodes)
    from rich.console import Console
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    console = Console(stderr=True)
    with Progress(
        SpinnerColumn(),
        TextColumn("{task.description}"),
        TimeElapsedColumn(),
        console=console,
        transient=True,
    ) as bar:
        task = bar.add_task("generating", total=None)

        def report(expanded: int, found: int, arcs: int) -> None:
            bar.update(
                task,
                description=f"generating: {expanded}/{found} nodes expanded, {arcs} hyperarcs",
            )

        return generate(assembly, max_nodes=max_nodes, progress=report)


def print_json(data: Any) -> None:
    """Print exactly one JSON object on stdout."""
    sys.stdout.write(json.dumps(data, indent=2) + "\n")
