"""CLI commands for assemblies: `graph`, `plans`, `draw`, `schema` (seed section II)."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    EXIT_NOTHING_FOUND,
    FullNamesOpt,
    JsonOpt,
    ReversibleOpt,
    build_graph,
    open_product,
    print_json,
)
from hyperarc.errors import InputError, excerpt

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
    """Print `lines` (built with full names, or already in `names` when not `rewrite`) in
    `names`, the legend once after them, and no line past `MAX_LINE` characters (issue 22:
    long names become the drawings' symbols)."""
    from hyperarc.plans.labels import wrap_line

    text = [names.text(line) for line in lines] if rewrite else list(lines)
    if not rewrite or text != lines:  # a legend only when a symbol was printed
        text += names.legend()
    typer.echo("\n".join(piece for line in text for piece in wrap_line(line)))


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
    from hyperarc.plans.counting import count_sequences, count_solution_trees

    if out is not None:  # the writers load only when a file is asked for (start-up time)
        from hyperarc.export import GRAPH_SUFFIXES

        if out.suffix.lower() not in GRAPH_SUFFIXES:
            raise InputError(str(out), None, "expected a .json, .graphml or .dot file name")
    assembly = open_product(file, contacts)
    start = time.perf_counter()
    graph = build_graph(assembly, max_nodes, reversible_only)
    trees = count_solution_trees(graph)
    sequences = count_sequences(graph)
    seconds = time.perf_counter() - start
    summary = {
        "name": assembly.name,
        "parts": assembly.n_parts,
        "nodes": graph.n_nodes,
        "hyperarcs": graph.n_hyperarcs,
        "permanent_hyperarcs": int(graph.arc_permanent.sum()),
        "dead_ends": len(graph.dead_ends),
        "solution_trees": trees,
        "sequences": sequences,
        "seconds": round(seconds, 3),
    }
    # Why nodes have no feasible split (the product first): actionable lines, a few at most.
    why = _dead_end_reasons(graph, reversible_only) if len(graph.dead_ends) else []
    if why:
        summary["dead_end_reasons"] = why
    if assembly.groups:  # each group planned as one part: what it stands for (issue 19)
        summary["groups"] = {g.name: list(g.members) for g in assembly.groups}
    if out is not None:
        from hyperarc.export import write_graph

        write_graph(graph, out, counts={"solution_trees": trees, "sequences": sequences})
    if as_json:
        print_json(summary)
        return
    from hyperarc.plans.labels import subassembly_names

    title = assembly.name or str(file)
    lines = [f"{title}: {assembly.n_parts} parts"]
    if assembly.groups:
        lines.append(f"  groups         {assembly.group_note(assembly.product)}")
    lines.append(f"  nodes          {graph.n_nodes}  (dead ends: {len(graph.dead_ends)})")
    permanent = summary["permanent_hyperarcs"]
    joints = f"  ({permanent} make a permanent joint: assembly only)" if permanent else ""
    lines += [
        f"  hyperarcs      {graph.n_hyperarcs}{joints}",
        f"  solution trees {trees}",
        f"  sequences      {sequences}",
        f"  time           {seconds:.3f} s",
        *_dead_end_lines(why, len(graph.dead_ends), file),
    ]
    if out is not None:
        lines.append(f"  written        {out}")
    echo_named(lines, subassembly_names(assembly, full_names=full_names))


DEAD_ENDS_EXPLAINED = 3


def _dead_end_reasons(graph: Any, reversible_only: bool = False) -> list[str]:
    """Why nodes have no feasible split (the product first): a few actionable lines, under
    the checkers the graph was built with."""
    from hyperarc.andor.explain import explain_dead_ends
    from hyperarc.plans.graphs import plan_checkers

    checkers = plan_checkers(reversible_only=reversible_only)
    found = explain_dead_ends(graph, checkers, limit=DEAD_ENDS_EXPLAINED)
    return [e.summary() for e in found]


def _no_plan_line() -> str:
    from hyperarc.plans.select import NO_ASSEMBLY_PLAN  # only when there is no plan

    return NO_ASSEMBLY_PLAN


def _dead_end_lines(why: list[str], n_dead: int, file: Path) -> list[str]:
    lines = [f"  dead end       {line}" for line in why]
    if n_dead > len(why):
        more = n_dead - len(why)
        lines.append(f"  ... {more} more dead ends: hyperarc explain {file} --node NAME")
    return lines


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
    from hyperarc.plans.counting import count_solution_trees
    from hyperarc.plans.trees import format_tree, linear_sequences, solution_trees, task_name

    if limit < 0:
        raise InputError("--limit", None, f"expected a number >= 0, got {limit}")
    if sequences < 0:
        raise InputError("--sequences", None, f"expected a number >= 0, got {sequences}")
    # Python's islice takes at most sys.maxsize; anything larger already means "all".
    limit, sequences = min(limit, sys.maxsize), min(sequences, sys.maxsize)
    assembly = open_product(file, contacts)
    graph = build_graph(assembly, max_nodes, reversible_only)
    total = count_solution_trees(graph)
    plans = []
    for tree in solution_trees(graph, limit=limit):
        entry: dict[str, Any] = {"tree": format_tree(graph, tree)}
        # Operations that make a permanent joint (weld, glue): assembly only, never undone.
        joints = [p for arc in tree.arcs() for p in graph.joint_phrases(arc)]
        if joints:
            entry["permanent_joints"] = joints
        if sequences:
            entry["sequences"] = [
                [task_name(graph, arc) for arc in seq]
                for seq in linear_sequences(tree, limit=sequences)
            ]
        plans.append(entry)
    why = _dead_end_reasons(graph, reversible_only) if total == 0 else []
    if as_json:
        document: dict[str, Any] = {"solution_trees": total, "shown": len(plans), "plans": plans}
        if assembly.groups:
            document["groups"] = {g.name: list(g.members) for g in assembly.groups}
        if total == 0:
            document["no_plan_reason"] = _no_plan_line()
        if why:
            document["no_plan_reasons"] = why
        print_json(document)
        if total == 0:
            raise typer.Exit(EXIT_NOTHING_FOUND)
        return
    from hyperarc.plans.labels import subassembly_names

    names = subassembly_names(assembly, full_names=full_names)
    lines = [f"{total} solution trees; showing {len(plans)}"]
    if assembly.groups:
        lines.append(f"groups (each plans as one part): {assembly.group_note(assembly.product)}")
    if total == 0:
        lines += [_no_plan_line(), *_dead_end_lines(why, len(graph.dead_ends), file)]
        echo_named(lines, names)
        raise typer.Exit(EXIT_NOTHING_FOUND)
    for k, entry in enumerate(plans, 1):
        lines.append(f"{k}. {entry['tree']}")
        if "permanent_joints" in entry:
            lines.append("     permanent joints made: " + "; ".join(entry["permanent_joints"]))
        for seq in entry.get("sequences", []):
            lines.append("     assembly order: " + " ; ".join(seq))
    echo_named(lines, names)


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
    from hyperarc.andor.explain import DEFAULT_MAX_CANDIDATES, bounded_name, explain_node

    if limit < 0:
        raise InputError("--limit", None, f"expected a number >= 0, got {limit}")
    assembly = open_product(file, contacts)
    mask = assembly.product
    if node is not None:
        try:
            mask = assembly.parse_node(node)
        except KeyError:
            raise InputError(
                "--node",
                None,
                f"{excerpt(node)} names no subassembly (expected part names of "
                f"{assembly.name or file} joined as in FPM, or with + when names are longer)",
            ) from None
    explanation = explain_node(assembly, mask, max_candidates=DEFAULT_MAX_CANDIDATES)
    shown = explanation.verdicts[: min(limit, sys.maxsize)]
    if as_json:
        print_json(
            {
                "node": explanation.name,
                "parts": sorted(assembly.names(mask), key=assembly.parts.index),
                "candidates": explanation.candidates,
                "examined": explanation.examined,
                "counts": dict(explanation.counts),
                "summary": explanation.summary(),
                "shown": len(shown),
                "splits": [
                    {
                        "task": v.task(assembly),
                        "base": assembly.node_name(v.base),
                        "moving": assembly.node_name(v.moving),
                        "verdict": v.rejected_by or "feasible",
                        "reason": v.reason,
                        "directions": list(v.directions),
                    }
                    for v in shown
                ],
            }
        )
        return
    from hyperarc.plans.labels import subassembly_names

    names = subassembly_names(assembly, full_names=full_names)

    def named(text: str, *masks: int) -> str:
        # The library cuts long names ('a+b+...+l+... (29 parts)'); with symbols the whole
        # subassembly fits, so each cut name of this line's subassemblies (the node, the
        # split's base and moving: distinct cut names) becomes its symbol name.
        if names.short:
            for mask in (explanation.node, *masks):
                cut = bounded_name(assembly, mask)
                if cut != assembly.node_name(mask):  # whole names: names.text's words
                    text = text.replace(cut, names.name(mask))
        return names.text(text)

    lines = [named(explanation.summary())]
    if assembly.group_note(explanation.node):
        lines.append(names.text(f"  groups: {assembly.group_note(explanation.node)}"))
    if explanation.only_single_parts:
        lines.append(
            f"  (too many candidates to test them all: the {explanation.examined} "
            "one-part removals are shown)"
        )
    # Widths measured on the names printed, so the columns line up in either form.
    tasks = [names.text(v.task(assembly)) for v in shown]
    width = max((len(v.rejected_by or "feasible") for v in shown), default=8)
    task_width = max((len(t) for t in tasks), default=4)
    for v, task in zip(shown, tasks, strict=True):
        label = v.rejected_by or "feasible"
        reason = named(v.reason, v.base, v.moving)
        lines.append(f"  {label:<{width}}  {task:<{task_width}}  {reason}")
    if len(shown) < len(explanation.verdicts):
        lines.append(f"  ... {len(explanation.verdicts) - len(shown)} more (--limit N)")
    echo_named(lines, names, rewrite=False)  # rewritten field by field: columns line up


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
            "document (best, replan).",
        ),
    ] = "assembly-file",
) -> None:
    """Print the JSON Schema of the native assembly file, or of a command's --json output."""
    from hyperarc.schemas import schema

    print_json(schema(output))


__all__ = [
    "DEAD_ENDS_EXPLAINED",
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
