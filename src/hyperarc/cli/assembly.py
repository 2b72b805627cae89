"""CLI commands for assemblies: `graph`, `plans`, `draw`, `schema` (seed section II)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    EXIT_NOTHING_FOUND,
    ContactsOpt,
    FileArg,
    FullNamesOpt,
    JsonOpt,
    MaxNodesOpt,
    ReversibleOpt,
    generation_progress,
    open_product,
    print_chunks,
    print_json,
    print_report,
)
from hyperarc.schemas import SCHEMAS


@app.command("graph")
def graph_command(
    file: FileArg,
    as_json: JsonOpt = False,
    out: Annotated[
        Path | None, typer.Option("--out", help="Export the graph: .json, .graphml or .dot.")
    ] = None,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    reversible_only: ReversibleOpt = False,
    full_names: FullNamesOpt = False,
) -> None:
    """Generate the complete AND/OR graph and print its size and plan counts."""
    from hyperarc.plans.graph_reports import graph_report

    if out is not None:  # the writers load only when a file is asked for (start-up time)
        from hyperarc.export import check_graph_path

        check_graph_path(out)
    assembly = open_product(file, contacts, as_json=as_json)
    with generation_progress(enabled=not as_json) as progress:
        report = graph_report(
            assembly,
            source=str(file),
            max_nodes=max_nodes,
            reversible_only=reversible_only,
            progress=progress,
        )
    if out is not None:
        from hyperarc.export import write_graph

        write_graph(report.graph, out, counts=report.counts)
    written = None if out is None else str(out)
    print_report(report, as_json, full_names=full_names, written=written)


@app.command("plans")
def plans_command(
    file: FileArg,
    limit: Annotated[int, typer.Option("--limit", help="How many solution trees to print.")] = 10,
    sequences: Annotated[
        int, typer.Option("--sequences", help="Also print up to this many linear sequences each.")
    ] = 0,
    as_json: JsonOpt = False,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    reversible_only: ReversibleOpt = False,
    full_names: FullNamesOpt = False,
) -> None:
    """Print solution trees (assembly plans) in the seed's list syntax (exit 1 if none)."""
    from hyperarc.plans.graph_reports import plans_report

    assembly = open_product(file, contacts, as_json=as_json)
    with generation_progress(enabled=not as_json) as progress:
        report = plans_report(
            assembly,
            limit=limit,
            sequences=sequences,
            source=str(file),
            max_nodes=max_nodes,
            reversible_only=reversible_only,
            progress=progress,
        )
    # Written as listed: the first plan at once, memory bounded however large --limit is.
    chunks = report.json_chunks() if as_json else report.text_lines(full_names=full_names)
    print_chunks(chunks, end="\n" if as_json else None)
    if not report.found:
        raise typer.Exit(EXIT_NOTHING_FOUND)


@app.command("explain")
def explain_command(
    file: FileArg,
    node: Annotated[
        str | None,
        typer.Option("--node", help="Subassembly, named like FPM or a+b (default: the product)."),
    ] = None,
    limit: Annotated[int, typer.Option("--limit", help="Candidate splits to list.")] = 50,
    as_json: JsonOpt = False,
    contacts: ContactsOpt = None,
    full_names: FullNamesOpt = False,
) -> None:
    """List every candidate split of a node and the first precondition that rejects it."""
    from hyperarc.plans.graph_reports import explain_report

    assembly = open_product(file, contacts, as_json=as_json)
    report = explain_report(assembly, node, limit=limit, source=str(file))
    print_report(report, as_json, full_names=full_names)


@app.command("draw")
def draw_command(
    file: FileArg,
    out: Annotated[Path, typer.Option("--out", help="Picture file: .svg, .png or .pdf.")],
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
) -> None:
    """Draw the AND/OR graph like the seed's figures 1 and 4 (needs Graphviz `dot`)."""
    from hyperarc.drawing.andor import check_drawing_path, draw_product

    check_drawing_path(out)  # before the work
    assembly = open_product(file, contacts)
    with generation_progress() as progress:
        drawing = draw_product(
            assembly, out, source=str(file), max_nodes=max_nodes, progress=progress
        )
    typer.echo(f"wrote {out}")
    if drawing.note is not None:
        typer.echo(drawing.note, err=True)


@app.command("schema")
def schema_command(
    output: Annotated[
        str,
        typer.Option(
            "--output",
            metavar="NAME",
            help="Whose schema: assembly-file (the native file) or a command's --json "
            f"document ({', '.join(n for n in SCHEMAS if n != 'assembly-file')}).",
        ),
    ] = "assembly-file",
) -> None:
    """Print the JSON Schema of the native assembly file, or of a command's --json output."""
    from hyperarc.schemas import schema

    print_json(schema(output))


__all__ = [
    "draw_command",
    "explain_command",
    "graph_command",
    "plans_command",
    "schema_command",
]
