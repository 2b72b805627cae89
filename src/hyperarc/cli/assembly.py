"""CLI commands for assemblies: `graph`, `plans`, `draw`, `schema` (seed section II)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    EXIT_NOTHING_FOUND,
    FullNamesOpt,
    JsonOpt,
    ReversibleOpt,
    build_graph,
    generation_progress,
    json_text,
    open_product,
    print_json,
)
from hyperarc.errors import InputError
from hyperarc.schemas import SCHEMAS

if TYPE_CHECKING:  # the library loads when a command runs, not for --help
    from hyperarc.plans.labels import SubassemblyNames

FileArg = Annotated[
    Path,
    typer.Argument(
        help="Native assembly file (.yaml/.json), a folder of blocking graphs, or a CAD model."
    ),
]
ContactsOpt = Annotated[
    Path | None,
    typer.Option(
        "--contacts", help="Contact graph (list of part pairs) for a blocking-graph folder."
    ),
]
MaxNodesOpt = Annotated[
    int | None, typer.Option("--max-nodes", help="Stop with a message past this many nodes.")
]


def echo_named(lines: list[str], names: SubassemblyNames, *, rewrite: bool = True) -> None:
    """Print `lines` in `names` (`plans.graph_reports.named_text`)."""
    from hyperarc.plans.graph_reports import named_text

    typer.echo(named_text(lines, names, rewrite=rewrite))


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
    assembly = open_product(file, contacts)
    with generation_progress() as progress:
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
    if as_json:
        print_json(report.as_dict())
    else:
        written = None if out is None else str(out)
        typer.echo(report.text(full_names=full_names, written=written))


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

    assembly = open_product(file, contacts)
    with generation_progress() as progress:
        report = plans_report(
            assembly,
            limit=limit,
            sequences=sequences,
            source=str(file),
            max_nodes=max_nodes,
            reversible_only=reversible_only,
            progress=progress,
        )
    typer.echo(json_text(report.as_dict()) if as_json else report.text(full_names=full_names))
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

    assembly = open_product(file, contacts)
    report = explain_report(assembly, node, limit=limit, source=str(file))
    typer.echo(json_text(report.as_dict()) if as_json else report.text(full_names=full_names))


@app.command("draw")
def draw_command(
    file: FileArg,
    out: Annotated[Path, typer.Option("--out", help="Picture file: .svg, .png or .pdf.")],
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
) -> None:
    """Draw the AND/OR graph like the seed's figures 1 and 4 (needs Graphviz `dot`)."""
    from hyperarc.drawing.andor import READABLE_NODES, draw_graph, too_large_to_draw

    if out.suffix.lower() not in {".svg", ".png", ".pdf"}:
        raise InputError(str(out), None, "expected a .svg, .png or .pdf file name")
    assembly = open_product(file, contacts)
    graph = build_graph(assembly, max_nodes)
    too_large = too_large_to_draw(graph)
    if too_large is not None:
        # Said here rather than by the library so that the line can name the commands.
        raise InputError(
            str(out),
            None,
            f"{too_large}; explore it with `hyperarc report {file} --out report.html`, or "
            f"export it with `hyperarc graph {file} --out graph.dot`",
        )
    draw_graph(graph, out)
    typer.echo(f"wrote {out}")
    if graph.n_nodes > READABLE_NODES:
        typer.echo(
            f"note: {graph.n_nodes} nodes are more than a static drawing shows readably "
            f"(about {READABLE_NODES}); explore the graph with `hyperarc report {file} --out "
            f"report.html`, or export it with `hyperarc graph {file} --out graph.dot`",
            err=True,
        )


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
    "ContactsOpt",
    "FileArg",
    "MaxNodesOpt",
    "draw_command",
    "echo_named",
    "explain_command",
    "graph_command",
    "plans_command",
    "schema_command",
]
