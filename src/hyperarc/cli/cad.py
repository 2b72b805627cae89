"""CLI commands for CAD models: `import` (CAD file -> native file) and `verify` (replay a plan).

Planning commands read CAD files too: `cli.common.open_product` hands them to
`cli.common.open_cad`, which prints the importer's warnings.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from hyperarc.cli.app import app
from hyperarc.cli.common import FullNamesOpt, JsonOpt, open_cad
from hyperarc.errors import InputError

if TYPE_CHECKING:  # importing hyperarc.cad pulls in numpy/scipy: only when a command runs
    from hyperarc.cad.model import ImportOptions
    from hyperarc.cad.replay import Replay
    from hyperarc.plans.labels import SubassemblyNames


def parse_directions(text: str) -> int | str | tuple[tuple[float, float, float], ...]:
    """``auto``, ``6``, ``14``, ``26``, or vectors ``"1,1,0; 0,1,1"`` (semicolon between)."""
    text = text.strip()
    if text == "auto":
        return text
    if text in {"6", "14", "26"}:
        return int(text)
    vectors = []
    for k, chunk in enumerate(text.split(";"), 1):
        parts = [p for p in chunk.replace(" ", ",").split(",") if p]
        try:
            values = tuple(float(p) for p in parts)
        except ValueError:
            values = ()
        if len(values) != 3:
            raise InputError(
                "--directions",
                None,
                f"expected auto, 6, 14, 26 or vectors like '1,1,0;0,1,1', got '{chunk.strip()}' "
                f"as vector {k}",
            )
        vectors.append(values)
    return tuple(vectors)  # type: ignore[return-value]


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
        help="STEP tessellation deflection, relative to the model's size [default: 0.0001].",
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


def import_options(
    tolerance: float,
    directions: str,
    split: str,
    drop_small: float = 0.0,
    all_in_contact: bool = False,
    deflection: float | None = None,
) -> ImportOptions:
    from hyperarc.cad.model import ImportOptions

    # Values are checked by the library, whose errors name the parameters (printed as flags).
    extra = {} if deflection is None else {"deflection": deflection}
    return ImportOptions(
        tolerance=tolerance,
        directions=parse_directions(directions),
        split=split,  # type: ignore[arg-type]
        drop_small=drop_small,
        all_in_contact=all_in_contact,
        **extra,  # type: ignore[arg-type]
    ).checked()


def _source_from(file: Path, out: Path) -> str:
    """The CAD file as the native file `out` names it: relative to `out`'s folder (the
    pair can move together), absolute when no relative path exists (another drive)."""
    import os

    try:
        return Path(os.path.relpath(file.resolve(), out.resolve().parent)).as_posix()
    except ValueError:
        return str(file.resolve())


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
) -> None:
    """Derive contacts, free lists and blocking from a CAD model; write a native file."""
    from hyperarc.cad.document import native_text
    from hyperarc.cad.fasteners import FASTENER_MODES, fasten_cad, parse_group
    from hyperarc.fileio.output import write_text_atomically
    from hyperarc.readwrite import assembly_from_document

    if out.suffix.lower() not in {".yaml", ".yml"}:
        raise InputError(str(out), None, "expected a .yaml or .yml file name")
    options = import_options(tolerance, directions, split, drop_small, all_in_contact, deflection)
    groups = dict(parse_group(text) for text in group or ())
    if fasteners not in FASTENER_MODES:  # before the (long) import, as every option
        raise InputError(
            "--fasteners", None, f"expected one of {', '.join(FASTENER_MODES)}, got {fasteners}"
        )
    model = open_cad(
        file, options, use_cache=not no_cache, timeout=timeout, memory_limit_mb=memory_limit_mb
    )
    fastened = fasten_cad(str(file), model, fasteners=fasteners, groups=groups)  # type: ignore[arg-type]
    assembly = assembly_from_document(fastened.document, source=str(file))  # reads back
    write_text_atomically(out, native_text(model, fastened, _source_from(file, out)))
    pairs = sum(len(hits) for rows in model.blocking.values() for hits in rows.values())
    how = "from the cache" if model.cached else f"in {model.seconds:.2f} s"
    typer.echo(f"{file}: {assembly.n_parts} parts, derived {how}")
    if model.dropped:
        typer.echo(f"  left out        {len(model.dropped)} small bodies")
    overlaps = f" ({len(model.overlaps)} overlapping)" if model.overlaps else ""
    typer.echo(f"  contacts        {len(model.contacts)}{overlaps}")
    typer.echo(f"  directions      {len(assembly.directions)}")
    typer.echo(f"  blocking pairs  {pairs} (listed directions; opposites implied)")
    typer.echo(f"  tolerance       {model.length:.4g} file units")
    kinds: dict[str, int] = {}
    for f in fastened.recognition.fasteners:
        kinds[f.kind] = kinds.get(f.kind, 0) + 1
    found = ", ".join(f"{n} {k}{'s' if n > 1 else ''}" for k, n in kinds.items()) or "none"
    typer.echo(
        f"  fasteners       {found} ({fasteners}; threads {len(fastened.recognition.threads)})"
    )
    if fastened.groups:
        typer.echo(f"  groups          {', '.join(fastened.groups)}")
    gravity = fastened.gravity or f"none ({fastened.gravity_reason})"
    typer.echo(f"  gravity         {gravity}")
    if model.disagreements:
        typer.echo(
            f"  sweep freed     {len(model.disagreements)} locally blocked verdicts "
            "(normals said blocked, the swept motion is clear):"
        )
        for first, second, direction in model.disagreements:
            typer.echo(f"    {first} leaving {second} along {direction}")
    typer.echo(f"  written         {out}")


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
    """Replay a plan on the geometry: sweep each moving side against its base; exit 1 on a hit."""
    from hyperarc.cad.replay import replay_cad
    from hyperarc.cli.common import print_json
    from hyperarc.fileio.kinds import input_kind
    from hyperarc.plans.trees import format_tree

    if input_kind(file) != "cad":
        raise InputError(str(file), None, "verify needs the CAD model (STEP or mesh files)")
    options = import_options(tolerance, directions, split, drop_small, all_in_contact, deflection)
    model = open_cad(file, options)
    assembly = None
    if model_file is not None:
        from hyperarc.readwrite import read_assembly

        assembly = read_assembly(model_file)
    try:
        done = replay_cad(file, options, plan=plan, assembly=assembly, model=model)
    except InputError as error:
        # The library names its parameter; on the command line it is a flag.
        if error.source == "plan":
            raise InputError("--plan", error.place, error.message) from None
        if error.place == "parts" and model_file is not None:
            raise InputError(str(model_file), error.place, error.message) from None
        raise
    graph, tree, replay = done.graph, done.tree, done.replay
    written: list[Path] = []
    if draw is not None:
        from hyperarc.drawing.cad import write_replay_pictures

        written = write_replay_pictures(done, draw)
    if as_json:
        print_json(_replay_json(format_tree(graph, tree), replay))
    else:
        from hyperarc.cli.assembly import echo_named
        from hyperarc.plans.labels import subassembly_names

        names = subassembly_names(graph.assembly, full_names=full_names)
        lines = _replay_lines(format_tree(graph, tree), replay, names)
        if draw is not None:
            lines.append(f"pictures: {len(written)} files in {draw}")
        echo_named(lines, names, rewrite=False)
    if not replay.clear:
        raise typer.Exit(1)


def _replay_json(plan: str, replay: Replay) -> dict[str, object]:
    return {
        "plan": plan,
        "clear": replay.clear,
        "steps": [
            {
                "step": s.step,
                "task": s.task,
                "moving": list(s.moving),
                "base": list(s.base),
                "clear": s.clear,
                "direction": s.direction,
                "unscrew": s.unscrew or None,
                "checks": [{"direction": c.direction, "hits": list(c.hits)} for c in s.checks],
            }
            for s in replay.steps
        ],
    }


def _replay_lines(plan: str, replay: Replay, names: SubassemblyNames) -> list[str]:
    """One table per step: the verdict, both sides, and each direction's sweep; names
    rewritten field by field (a part name may hold ':', so never the whole line)."""
    named = names.text
    lines = [f"plan: {named(plan)}"]
    for s in replay.steps:
        verdict = f"clear along {s.direction}" if s.clear else "COLLIDES along every direction"
        lines.append(f"step {s.step}  {named(s.task)}: {verdict}")
        if s.unscrew:
            lines.append(f"  {named(s.unscrew)}, after its release (the axial motion swept)")
        lines.append(f"  moving  {named('+'.join(s.moving))}")
        lines.append(f"  base    {named('+'.join(s.base))}")
        for c in s.checks:
            hits = "clear" if c.clear else "hits " + ", ".join(map(named, c.hits))
            lines.append(f"  {c.direction:>8}  {hits}")
    bad = sum(1 for s in replay.steps if not s.clear)
    outcome = "all collision-free" if replay.clear else f"{bad} colliding"
    lines.append(f"{len(replay.steps)} steps, {outcome}")
    return lines


__all__ = [
    "AllInContactOpt",
    "CadFileArg",
    "DeflectionOpt",
    "DirectionsOpt",
    "DropSmallOpt",
    "MemoryLimitOpt",
    "NoCacheOpt",
    "SplitOpt",
    "TimeoutOpt",
    "ToleranceOpt",
    "import_command",
    "import_options",
    "parse_directions",
    "verify_command",
]
