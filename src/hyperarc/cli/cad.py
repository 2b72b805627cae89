"""CLI commands for CAD models: `import` (CAD file -> native file) and `verify` (replay a plan).

The library decides (`hyperarc.cad.commands`: `import_to_native`, `verify_cad`); this module
parses and prints. Planning commands read CAD files too (`cli.common.open_product`); around
every import `cli.common.cad_console` draws the stages and prints the importer's warnings.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import (
    EXIT_NOTHING_FOUND,
    FullNamesOpt,
    JsonOpt,
    cad_console,
    print_report,
    terminal_progress,
)

CadFileArg = Annotated[
    Path,
    typer.Argument(help="STEP (.step/.stp), mesh (.stl .obj .glb .ply) or a folder of meshes."),
]
ToleranceOpt = Annotated[
    float,
    typer.Option(
        "--tolerance", help="Contact and collision tolerance, relative to the model's diagonal."
    ),
]
DirectionsOpt = Annotated[
    str,
    typer.Option(
        "--directions",
        help="auto (the six axes and the directions the contacts suggest), 6, 14 or 26 "
        "(cube faces, corners, edges) or vectors '1,1,0;0,1,1'.",
    ),
]
SplitOpt = Annotated[
    str,
    typer.Option(
        "--split",
        help="auto (split a single body into connected components), components, or none.",
    ),
]
DropSmallOpt = Annotated[
    float,
    typer.Option(
        "--drop-small",
        help="Leave out bodies smaller than this fraction of the model (screws, scraps).",
    ),
]
AllInContactOpt = Annotated[
    bool,
    typer.Option("--all-in-contact", help="Count every pair of parts as touching (APLAN's way)."),
]
DeflectionOpt = Annotated[
    float | None,
    typer.Option(
        "--deflection",
        help="STEP tessellation deflection, relative to each solid's size [default: 0.0001].",
        show_default=False,
    ),
]
TimeoutOpt = Annotated[
    float | None,
    typer.Option(
        "--timeout",
        help="Stop a STEP file's conversion after SECONDS [default: 300].",
        metavar="SECONDS",
        show_default=False,
    ),
]
MemoryLimitOpt = Annotated[
    int | None,
    typer.Option(
        "--memory-limit-mb",
        help="Stop a STEP file's conversion above this many MiB [default: 4096].",
        metavar="MIB",
        show_default=False,
    ),
]
NoCacheOpt = Annotated[
    bool, typer.Option("--no-cache", help="Recompute instead of reusing the cached model.")
]


@app.command("import")
def import_command(
    file: CadFileArg,
    out: Annotated[Path, typer.Option("--out", help="The native assembly file to write (.yaml).")],
    tolerance: ToleranceOpt = 5e-4,
    directions: DirectionsOpt = "auto",
    split: SplitOpt = "auto",
    drop_small: DropSmallOpt = 0.0,
    all_in_contact: AllInContactOpt = False,
    no_cache: NoCacheOpt = False,
    fasteners: Annotated[
        str,
        typer.Option(
            "--fasteners",
            help="keep (fasteners stay parts; threads and rivets become attachments), attach "
            "(fasteners become attachments, left out of the parts) or off.",
        ),
    ] = "keep",
    group: Annotated[
        list[str] | None,
        typer.Option(
            "--group",
            help="NAME=PART,PART,... (globs allowed): parts that plan as one; repeatable.",
        ),
    ] = None,
    deflection: DeflectionOpt = None,
    timeout: TimeoutOpt = None,
    memory_limit_mb: MemoryLimitOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Derive contacts, free lists and blocking from a CAD model; write a native file."""
    from hyperarc.cad.commands import import_options, import_to_native

    options = import_options(
        tolerance=tolerance,
        directions=directions,
        split=split,
        drop_small=drop_small,
        all_in_contact=all_in_contact,
        deflection=deflection,
    )
    with cad_console(file.name, enabled=not as_json) as stages:
        report = import_to_native(
            file,
            out,
            options,
            fasteners=fasteners,
            groups=group or (),
            use_cache=not no_cache,
            timeout=timeout,
            memory_limit_mb=memory_limit_mb,
            stages=stages,
        )
    print_report(report, as_json)


@app.command("verify")
def verify_command(
    file: CadFileArg,
    plan: Annotated[
        str | None,
        typer.Option(
            "--plan", help="A solution tree in the seed's list syntax (default: the first plan)."
        ),
    ] = None,
    model_file: Annotated[
        Path | None,
        typer.Option(
            "--model",
            help="Plan from this native file (e.g. an edited import) instead of the CAD model.",
        ),
    ] = None,
    draw: Annotated[
        Path | None,
        typer.Option("--draw", help="Folder for pictures: exploded view, one PNG per step, a GIF."),
    ] = None,
    as_json: JsonOpt = False,
    tolerance: ToleranceOpt = 5e-4,
    directions: DirectionsOpt = "auto",
    split: SplitOpt = "auto",
    drop_small: DropSmallOpt = 0.0,
    all_in_contact: AllInContactOpt = False,
    deflection: DeflectionOpt = None,
    full_names: FullNamesOpt = False,
) -> None:
    """Replay a plan on the geometry: sweep each moving side against its base; exit 1 on a hit
    or when the model has no plan (with the reason)."""
    from hyperarc.cad.commands import import_options, verify_cad

    options = import_options(
        tolerance=tolerance,
        directions=directions,
        split=split,
        drop_small=drop_small,
        all_in_contact=all_in_contact,
        deflection=deflection,
    )
    with cad_console(file.name, enabled=not as_json) as stages:
        report = verify_cad(file, options, plan=plan, model_file=model_file, stages=stages)
    pictures = None
    if draw is not None and report.done is not None:
        from hyperarc.drawing.cad import write_replay_pictures

        # One picture per step (and the exploded view): seconds on a large model.
        with terminal_progress("verify: drawing the pictures", enabled=not as_json) as progress:
            pictures = write_replay_pictures(report.done, draw, progress)
    print_report(report, as_json, full_names=full_names, pictures=pictures, folder=draw)
    if not report.clear:
        raise typer.Exit(EXIT_NOTHING_FOUND)


__all__ = ["import_command", "verify_command"]
