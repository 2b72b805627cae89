"""CLI command `report`: one self-contained HTML page for a product or a part file."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    AccuracyOpt,
    ContactsOpt,
    CostOpt,
    JsonOpt,
    MaxNodesOpt,
    ReversibleOpt,
    print_json,
    print_warning,
    terminal_stages,
)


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
    as_json: JsonOpt = False,
) -> None:
    """Write one self-contained HTML report: summary, explorable AND/OR graph, plans, repair;
    for a part file, its feeder design."""
    from hyperarc.fileio.output import write_text_atomically
    from hyperarc.report.build import build_report, check_report_path

    check_report_path(out)
    with terminal_stages(file.name, enabled=not as_json) as stages:
        report = build_report(
            file,
            plans=plans,
            cost=cost,
            accuracy=accuracy,
            replace=replace,
            samples=samples,
            seed=seed,
            contacts=contacts,
            max_nodes=max_nodes,
            reversible_only=reversible_only,
            full_names=full_names,
            progress=stages,
        )
        page = report.html()
    for warning in report.warnings:
        print_warning(warning)
    write_text_atomically(out, page)
    if as_json:
        print_json(report.as_dict())
    else:
        summary = report.summary()
        typer.echo(f"wrote {out}" + (f": {summary}" if summary else ""))


__all__ = ["report_command"]
