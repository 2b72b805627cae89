"""CLI command `report`: one self-contained HTML page for a product or a part file."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.assembly import ContactsOpt, MaxNodesOpt
from hyperarc.cli.common import AccuracyOpt, ReversibleOpt, build_graph, open_product
from hyperarc.cli.select import CostOpt
from hyperarc.errors import InputError


def _is_part_file(file: Path) -> bool:
    """A part file (vertices of a polygon) rather than an assembly: it has `vertices`."""
    from hyperarc.fileio.kinds import NATIVE_SUFFIXES, input_kind, native_kind

    if input_kind(file) != "native" or file.suffix.lower() not in NATIVE_SUFFIXES:
        return False
    from hyperarc.readwrite.assembly_file import load_document

    return native_kind(load_document(file)) == "part"


@app.command("report")
def report_command(
    file: Annotated[
        Path,
        typer.Argument(
            help="Product (assembly file, blocking-graph folder or CAD model), or a part file."
        ),
    ],
    out: Annotated[Path, typer.Option("--out", help="The HTML file to write.")],
    replace: Annotated[
        str | None,
        typer.Option("--replace", help="Add the repair plan for these part(s): PART[,PART...]."),
    ] = None,
    plans: Annotated[
        int, typer.Option("--plans", help="How many of the cheapest plans to list.")
    ] = 10,
    cost: CostOpt = "operations",
    accuracy: AccuracyOpt = None,
    samples: Annotated[
        int, typer.Option("--samples", help="Part files: simulated parts in the histogram.")
    ] = 1000,
    seed: Annotated[int, typer.Option("--seed", help="Part files: random seed.")] = 0,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    reversible_only: ReversibleOpt = False,
    full_names: Annotated[
        bool,
        typer.Option(
            "--full-names",
            help="Name subassemblies by all their parts (default: the graph's short symbols "
            "when the names are long; the parts table is the legend).",
        ),
    ] = False,
) -> None:
    """Write one self-contained HTML report: summary, explorable AND/OR graph, plans, repair;
    for a part file, its feeder design."""
    from hyperarc.fileio.output import write_text_atomically

    if out.suffix.lower() not in {".html", ".htm"}:
        raise InputError(str(out), None, "expected an .html file name")
    if plans < 0:
        raise InputError("--plans", None, f"expected a number >= 0, got {plans}")
    if not out.parent.is_dir() and str(out.parent):
        raise InputError(str(out), None, f"output folder '{out.parent}' does not exist")
    if _is_part_file(file):
        if replace is not None:
            raise InputError("--replace", None, "applies to products, not to a part file")
        if accuracy is not None:
            raise InputError("--accuracy", None, "applies to products, not to a part file")
        if samples < 1:
            raise InputError("--samples", None, f"expected a positive number, got {samples}")
        from hyperarc.readwrite.part_file import load_part
        from hyperarc.report.feeder import feeder_report
        from hyperarc.report.html import render_feeder_report
        from hyperarc.sensorless.feeder import feeder_design_report

        design = feeder_design_report(load_part(file))  # as `hyperarc feeder` by default
        feeder = feeder_report(design, source=str(file), samples=samples, seed=seed)
        html = render_feeder_report(feeder)
        write_text_atomically(out, html)
        typer.echo(f"wrote {out}")
        return

    from hyperarc.plans.costs import check_accuracy, resolve_cost
    from hyperarc.report import assembly_report, render_assembly_report

    check_accuracy(cost, accuracy)  # before the graph is built
    assembly = open_product(file, contacts)
    chosen = cost if accuracy is None else resolve_cost(cost, assembly, accuracy=accuracy)
    graph = build_graph(assembly, max_nodes, reversible_only)
    from hyperarc.fileio.kinds import input_kind

    kind = input_kind(file)
    mesh_source = None
    mesh_options: dict[str, object] = {}
    if kind == "native":  # an imported file names its CAD model (`source`): the 3D view
        from hyperarc.readwrite.assembly_file import assembly_source
        from hyperarc.report.assembly import native_import_options

        mesh_source = assembly_source(file)
        mesh_options = native_import_options(file)
    report = assembly_report(
        graph,
        source=str(file),
        plans=plans,
        cost=chosen,
        replace=replace,
        cad_source=file if kind == "cad" else None,
        full_names=full_names,
        mesh_source=mesh_source,
        mesh_options=mesh_options,
    )
    if report.viewer_warning:
        typer.echo(f"warning: {report.viewer_warning}", err=True)
    write_text_atomically(out, render_assembly_report(report))
    typer.echo(
        f"wrote {out}: {graph.n_nodes} nodes, {graph.n_hyperarcs} hyperarcs, "
        f"{len(report.plans)} plans" + (", repair plan" if report.repair else "")
    )


__all__ = ["report_command"]
