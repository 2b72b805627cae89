"""The report object of a product: summary, graph view, plans and an optional repair.

`assembly_report` gathers everything the HTML page shows into plain values (strings,
numbers, tuples), so that rendering (`hyperarc.report.html`) is only templating and the
page's contents can be tested without a browser.
"""

from __future__ import annotations

import base64
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from hyperarc.andor.graph import AndOrGraph
from hyperarc.errors import InputError, check_callable, check_type, printable_line
from hyperarc.limits import MAX_REPORT_PLANS, check_count
from hyperarc.model.assembly import Assembly
from hyperarc.model.groups import members_note
from hyperarc.model.threads import unscrew_of
from hyperarc.plans.costs import PlanCost, describe
from hyperarc.plans.counting import count_sequences, count_solution_trees
from hyperarc.plans.labels import PartLabels, SubassemblyNames, part_labels, subassembly_names
from hyperarc.plans.trees import SolutionTree, check_tree, format_tree
from hyperarc.progress import StageProgress, stage
from hyperarc.repair.replace import REASSEMBLY
from hyperarc.repair.steps import attachment_label, operation_order
from hyperarc.report.html import assembly_page
from hyperarc.report.layout import GraphLayout, graphviz_layout, layout_graph

if TYPE_CHECKING:
    from hyperarc.cad.model import ImportOptions
    from hyperarc.report.viewer import Operation, ViewerScene

DEFAULT_PLANS = 10
# Past this size the page would carry tens of thousands of SVG paths: a browser still opens
# it, but nobody can read it; the report then lists the plans without the graph view.
MAX_VIEW_NODES = 1500
MAX_VIEW_ARCS = 5000


@dataclass(frozen=True)
class Picture:
    """An image to inline: a caption and a ``data:`` URI.

    Parameters
    ----------
    caption : str
        Shown under the picture.
    uri : str
        A ``data:`` URI.

    Examples
    --------
    >>> from hyperarc.report import picture_from_bytes
    >>> picture_from_bytes("dot", b"<svg/>", "image/svg+xml")
    Picture(caption='dot', uri='data:image/svg+xml;base64,PHN2Zy8+')
    """

    caption: str
    uri: str


def picture_from_bytes(caption: str, data: bytes, mime: str = "image/png") -> Picture:
    """An inlined picture from the bytes of a PNG (or SVG with ``mime='image/svg+xml'``).

    Parameters
    ----------
    caption : str
        Shown under the picture.
    data : bytes
        The image file's bytes.
    mime : str, optional
        Its type.

    Returns
    -------
    Picture
        With a ``data:`` URI.

    Examples
    --------
    >>> picture_from_bytes("dot", b"<svg/>", "image/svg+xml").uri
    'data:image/svg+xml;base64,PHN2Zy8+'
    """
    check_type(caption, str, "caption")
    check_type(data, (bytes, bytearray, memoryview), "data")
    check_type(mime, str, "mime")
    return Picture(caption, f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}")


def page_text(written: str | None, summary: str) -> str:
    """What ``hyperarc report`` prints of a page: ``wrote FILE: SUMMARY``, ``wrote FILE``
    when the page has no summary line, the summary alone before the page is written. Every
    report type (a product's, a part's) prints its page this way.

    Parameters
    ----------
    written : str or None
        The page's file, once written (None before).
    summary : str
        The report's one line of what the page holds (may be empty).

    Returns
    -------
    str
        The line.

    Examples
    --------
    >>> page_text("sat.html", "11 nodes, 8 hyperarcs, 4 plans")
    'wrote sat.html: 11 nodes, 8 hyperarcs, 4 plans'
    >>> page_text("rect.html", ""), page_text(None, "11 nodes")
    ('wrote rect.html', '11 nodes')
    """
    if written is None:
        return summary
    return f"wrote {written}" + (f": {summary}" if summary else "")


@dataclass(frozen=True)
class PlanView:
    """One plan: its tree (seed list syntax), hyperarcs, nodes and assembly steps.

    Parameters
    ----------
    index : int
        Its rank, from 0.
    tree : str
        The plan in the seed's list syntax (short names).
    arcs, nodes : tuple of int
        Its hyperarcs and nodes (highlighted in the graph view).
    steps : tuple of str
        Assembly instructions.
    cost : float, optional
        Its cost.
    full_tree : str, optional
        The tree with full part names.
    groups : str, optional
        Each part group the tree names, with its members (empty when none).

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.report import assembly_report
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> report = assembly_report(graph, plans=2, replace="M")
    >>> report.plans[0].steps[:2]
    ('insert P into F along -z', 'fasten panel bolts (P–F)')
    """

    index: int
    tree: str
    arcs: tuple[int, ...]
    nodes: tuple[int, ...]
    steps: tuple[str, ...]
    cost: float | None = None
    full_tree: str = ""  # `tree` with full names (`format_tree`: it parses back)
    groups: str = ""  # each part group the tree names, with its members ("" when none)

    @property
    def operations(self) -> int:
        return len(self.arcs)


@dataclass(frozen=True)
class RepairView:
    """The repair of `replace`: both trees (hyperarcs) and the technician's steps.

    Parameters
    ----------
    replace : tuple of str
        The parts replaced.
    disassembly, reassembly : str
        Both trees in the seed's list syntax.
    disassembly_arcs, reassembly_arcs : tuple of int
        Their hyperarcs.
    steps : tuple of (str, str)
        ``(phase, instruction)`` rows.
    cost : float
        The repair's cost.
    note : str
        How it was found.
    motions : tuple
        The 3D view's operations.
    groups : str, optional
        Each part group the trees name, with its members (empty when none).

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.report import assembly_report
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> report = assembly_report(graph, plans=2, replace="M")
    >>> report.repair.replace, report.repair.steps[0]
    (('M',), ('disassembly', 'release lock A (A–M)'))
    """

    replace: tuple[str, ...]
    disassembly: str
    reassembly: str
    disassembly_arcs: tuple[int, ...]
    reassembly_arcs: tuple[int, ...]
    steps: tuple[tuple[str, str], ...]  # (phase, sentence)
    cost: float
    note: str = ""
    # The motions among the steps: (phase, hyperarc, direction the moving side leaves along,
    # sentence), in the order they are done.
    motions: tuple[tuple[str, int, str, str], ...] = ()
    groups: str = ""  # each part group the trees name, with its members ("" when none)


@dataclass(frozen=True)
class AssemblyReport:
    """Everything the product page shows (see the module docstring).

    Parameters
    ----------
    title, source : str
        The product's name and input.
    labels : PartLabels
        Short part labels.
    contacts, attachments : tuple
        Rows of the model's tables.
    counts : dict
        Parts, nodes, hyperarcs, plans, sequences.
    nodes, arcs : tuple of dict
        The graph view's records.
    layout : GraphLayout or None
        Where the graph view draws them (None: too large to read).
    view_note : str
        Why there is no graph view.
    plans : tuple of PlanView
        The cheapest plans.
    plans_note : str
        A note on them.
    repair : RepairView or None
        The repair view.
    repair_request : tuple of str
        The parts asked to replace.
    pictures : tuple of Picture
        Inlined pictures.
    viewer : ViewerScene or None
        The 3D view.
    viewer_warning : str
        Why there is no 3D view.
    groups : dict of str to str
        The part groups (declared, given on the command line or trapped): name to members.
    warnings : tuple of str
        What building the report warned of, one line each.
    written : str, optional
        The page's file, once `build_report` wrote it (``out``).

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.report import assembly_report
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> report = assembly_report(graph, plans=2, replace="M")
    >>> report.counts["solution_trees"], report.plans[0].cost, report.repair.cost
    (4, 4.0, 6.0)
    """

    title: str
    source: str
    labels: PartLabels
    contacts: tuple[tuple[str, str, str], ...]  # (part, part, free directions or "")
    attachments: tuple[tuple[str, str, str], ...]  # (name, kind, parts)
    counts: dict[str, int]
    nodes: tuple[dict[str, object], ...]
    arcs: tuple[dict[str, object], ...]
    layout: GraphLayout | None
    view_note: str
    plans: tuple[PlanView, ...]
    plans_note: str
    repair: RepairView | None = None
    repair_request: tuple[str, ...] = ()  # the parts asked for, even when no repair exists
    pictures: tuple[Picture, ...] = field(default=())
    viewer: ViewerScene | None = None
    # Why a product with a `source` shows no 3D view (one line), empty when it does.
    viewer_warning: str = ""
    # The part groups (`groups:`, `--group`, trapped parts): name -> its members, joined.
    groups: dict[str, str] = field(default_factory=dict)
    # What building the report warned of, one line each (`build_report`: the CAD import's
    # open bodies, say), the missing 3D view last.
    warnings: tuple[str, ...] = ()

    # The page's file, once written (`build_report`'s ``out``).
    written: str | None = None

    def text(self) -> str:
        """What ``hyperarc report`` prints (`page_text`)."""
        return page_text(self.written, self.summary())

    def html(self) -> str:
        """The self-contained HTML page (`render_assembly_report`)."""
        return render_assembly_report(self)

    def summary(self) -> str:
        """One line of what the page holds: ``12 nodes, 15 hyperarcs, 2 plans, repair plan``."""
        return (
            f"{self.counts['nodes']} nodes, {self.counts['hyperarcs']} hyperarcs, "
            f"{len(self.plans)} plans" + (", repair plan" if self.repair else "")
        )

    def as_dict(self) -> dict[str, Any]:
        """The page's summary as a JSON document (`REPORT_SCHEMA`, kind ``product``): the
        counts, the plans listed (full names), the repair, what was drawn and the warnings."""
        repair = self.repair
        return {
            "kind": "product",
            "title": self.title,
            "source": self.source,
            "counts": dict(self.counts),
            "graph_view": self.layout is not None,
            "plans": [
                {
                    "rank": p.index,
                    "cost": p.cost,
                    "plan": p.full_tree,
                    "operations": p.operations,
                    "steps": list(p.steps),
                }
                for p in self.plans
            ],
            "replace": list(self.repair_request),
            "repair": None
            if repair is None
            else {
                "replace": list(repair.replace),
                "cost": repair.cost,
                "disassembly": repair.disassembly,
                "reassembly": repair.reassembly,
                "steps": [{"phase": phase, "text": text} for phase, text in repair.steps],
                "note": repair.note,
            },
            "pictures": [p.caption for p in self.pictures],
            "viewer": self.viewer is not None,
            "groups": dict(self.groups),
            "warnings": list(self.warnings),
        }


def _node_records(graph: AndOrGraph, labels: PartLabels) -> tuple[dict[str, object], ...]:
    dead = set(graph.dead_ends.tolist())
    a = graph.assembly
    records = []
    for node in range(graph.n_nodes):
        mask = graph.node_mask(node)
        records.append(
            {
                "id": node,
                "label": labels.node_label(mask),
                "name": graph.node_name(node),
                "parts": [a.parts[i] for i in range(a.n_parts) if mask >> i & 1],
                "size": int(graph.node_sizes[node]),
                "dead": node in dead,
                "arcs": list(graph.arcs_of(node)),
            }
        )
    return tuple(records)


def _arc_records(graph: AndOrGraph) -> tuple[dict[str, object], ...]:
    records = []
    for h in graph.hyperarcs():
        records.append(
            {
                "id": h.index,
                "parent": graph.node_index(h.parent),
                "base": graph.node_index(h.base),
                "moving": graph.node_index(h.moving),
                "directions": list(h.directions),
                "releases": [attachment_label(graph, r) for r in h.releases],
                "joins": [attachment_label(graph, j) for j in getattr(h, "joints", ())],
            }
        )
    return tuple(records)


def assembly_steps(
    graph: AndOrGraph,
    tree: SolutionTree,
    directions: dict[int, str] | None = None,
    names: SubassemblyNames | None = None,
) -> tuple[str, ...]:
    """The plan as assembly instructions: each subassembly built before it is joined, the
    moving side inserted against the direction it leaves along (``directions[arc]`` when the
    plan chose one, else the hyperarc's first), fasteners made after. Subassemblies are
    named by `names` (default `subassembly_names`: symbols for a product with long names).

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph.
    tree : SolutionTree
        A plan of `graph`.
    directions : dict of int to str, optional
        The direction each hyperarc's moving side leaves along, where the plan chose one.
    names : SubassemblyNames, optional
        How subassemblies are named in the sentences.

    Returns
    -------
    tuple of str
        One instruction per insertion or fastening, in assembly order.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> tree = next(hyperarc.solution_trees(graph))
    >>> assembly_steps(graph, tree)[:4]
    ('insert P into F along -z', 'fasten panel bolts (P–F)',
     'insert M into FP along -z', 'fasten box bolts (M–P)')
    """
    check_tree(graph, tree)
    a = graph.assembly
    names = names or subassembly_names(a)
    towards, opposite = a.directions.names, a.directions.opposite
    chosen = directions or {}
    steps = []
    for arc in operation_order(tree, REASSEMBLY):
        h = graph.hyperarc(arc)
        out = chosen.get(arc, h.directions[0])
        back = towards[opposite[towards.index(out)]]
        screw = unscrew_of(a, h.base, h.moving, out)
        if screw is None:
            steps.append(
                f"insert {names.name(h.moving)} into {names.name(h.base)} along {back}"
                + members_note(a, h.parent)
            )
        else:  # a thread is made by turning its part on, along the axis (issue 19)
            back_on = towards[opposite[towards.index(screw.direction)]]
            steps.append(screw.screw_on(back_on) + members_note(a, h.parent))
        steps.extend(
            f"fasten {attachment_label(graph, r)}"
            for r in h.releases
            if screw is None or r is not screw.attachment
        )
    return tuple(steps)


def plan_view(
    graph: AndOrGraph,
    tree: SolutionTree,
    index: int,
    cost: float | None = None,
    directions: dict[int, str] | None = None,
    names: SubassemblyNames | None = None,
) -> PlanView:
    """The report's view of one plan: its trees, hyperarcs, nodes and `assembly_steps`.

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph.
    tree : SolutionTree
        A plan of `graph`.
    index : int
        Its rank in the report.
    cost : float, optional
        Its cost, when a cost ranked it.
    directions : dict of int to str, optional
        The direction each hyperarc's moving side leaves along, where the plan chose one.
    names : SubassemblyNames, optional
        How subassemblies are named (default `subassembly_names`).

    Returns
    -------
    PlanView
        The plan as the page shows it.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> view = plan_view(graph, next(hyperarc.solution_trees(graph)), 1, cost=4.0)
    >>> view.tree
    '(FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP F|P (F) (P)) (M)) (B)) (A))'
    >>> view.arcs, view.operations, view.steps[-1]
    ((0, 3, 4, 6), 4, 'fasten lock A (A–M)')
    """
    arcs = tuple(tree.arcs())
    nodes = sorted(
        {int(graph.arc_parent[a]) for a in arcs}
        | {int(graph.arc_base[a]) for a in arcs}
        | {int(graph.arc_moving[a]) for a in arcs}
    )
    names = names or subassembly_names(graph.assembly)
    steps = assembly_steps(graph, tree, directions, names)
    full = format_tree(graph, tree)
    short = full if not names.short else names.tree(graph, tree)
    groups = graph.assembly.group_note(graph.assembly.product)
    return PlanView(index, short, arcs, tuple(nodes), steps, cost, full, groups)


def cheapest_plan_views(
    graph: AndOrGraph, cost: str | PlanCost, k: int, names: SubassemblyNames | None = None
) -> list[PlanView]:
    """The `k` cheapest plans under `cost` (`hyperarc.plans.best.best_plans`), with the
    directions the cost chose, subassemblies named by `names`."""
    from hyperarc.plans.best import best_plans
    from hyperarc.plans.costs import resolve_cost

    towards = graph.assembly.directions.names
    views = []
    for rank, plan in enumerate(best_plans(graph, resolve_cost(cost, graph.assembly), k), 1):
        directions = {
            op.arc: towards[op.direction]
            for op in plan.root.operations()
            if op.arc is not None and op.direction is not None
        }
        views.append(
            plan_view(
                graph,
                plan.root.solution_tree(plan.parts),
                rank,
                float(plan.cost),
                directions,
                names,
            )
        )
    return views


def repair_view(
    graph: AndOrGraph, replace: str | Iterable[str], names: SubassemblyNames | None = None
) -> RepairView | None:
    """The fewest-operations repair of `replace`, chosen as `hyperarc repair --best` chooses
    it (`hyperarc.repair.plan.best_repair`: exact within the memory guard, else best-first
    over the cheapest disassembly trees); None if there is none.

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph.
    replace : str or iterable of str
        The parts to replace (names, or one name).
    names : SubassemblyNames, optional
        How subassemblies are named (default `subassembly_names`).

    Returns
    -------
    RepairView or None
        The repair as the page shows it, None when no repair exists.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> view = repair_view(graph, "M")
    >>> view.disassembly, view.cost, view.note
    ('(FPMAB FPMB|A (FPMB FPM|B (FPM FP|M (FP) (M)) (B)) (A))', 6.0, 'fewest operations (exact)')
    >>> [text for phase, text in view.steps if phase == "replacement"]
    ['discard M (defective)', 'take new M']
    """
    from hyperarc.repair import repair_problem, repair_steps
    from hyperarc.repair.plan import best_repair

    problem = repair_problem(graph, replace)
    chosen = best_repair(problem)
    if chosen.found is None:
        return None
    note = "fewest operations (exact)" if chosen.exact else f"fewest operations: {chosen.note}"
    sequence, cost = chosen.found
    a = graph.assembly
    names = names or subassembly_names(a)
    targets = tuple(a.parts[i] for i in range(a.n_parts) if problem.targets >> i & 1)
    steps = repair_steps(problem, sequence)
    towards, opposite = a.directions.names, a.directions.opposite
    motions = tuple(
        (
            s.phase,
            s.arc,
            # A reassembly step names the direction of insertion; its move left the other way.
            s.direction
            if s.phase == "disassembly"
            else towards[opposite[towards.index(s.direction)]],
            s.text,
        )
        for s in steps
        if s.arc is not None and s.direction is not None
    )
    return RepairView(
        replace=targets,
        disassembly=names.tree(graph, sequence.disassembly),
        reassembly=names.tree(graph, sequence.reassembly),
        disassembly_arcs=tuple(sequence.disassembly.arcs()),
        reassembly_arcs=tuple(sequence.reassembly.arcs()),
        steps=tuple((s.phase, names.text(s.text)) for s in steps),
        cost=float(cost),
        note=note,
        motions=motions,
        groups=a.group_note(a.product),
    )


def cad_views(
    path: str | Path,
    graph: AndOrGraph,
    plan: str,
    repair: RepairView | None = None,
    names: SubassemblyNames | None = None,
    options: ImportOptions | None = None,
) -> tuple[tuple[Picture, ...], ViewerScene]:
    """The CAD model's pictures for the report (the exploded view and one per step of `plan`,
    seed list syntax, replayed on the meshes by `hyperarc.cad.replay.replay_cad`) and the 3D
    viewer's scene of the same meshes, playing `plan` and the `repair`."""
    from hyperarc.cad.replay import replay_cad
    from hyperarc.drawing.cad import replay_pictures
    from hyperarc.report.viewer import viewer_scene

    done = replay_cad(path, options, plan=plan, assembly=graph.assembly)
    pictures = tuple(picture_from_bytes(caption, png) for caption, png in replay_pictures(done))
    a = graph.assembly
    names_of, opposite = a.directions.names, a.directions.opposite
    labels = part_labels(a.parts)
    names = names or subassembly_names(a)
    operations = []
    for arc, step in zip(done.tree.arcs(), done.replay.steps, strict=True):
        h = graph.hyperarc(arc)
        leave = step.direction or step.checks[0].direction
        back = names_of[opposite[names_of.index(leave)]]
        moving, base = names.name(h.moving), names.name(h.base)
        operations.append(
            (
                "disassembly",
                arc,
                leave,
                f"remove {moving} from {base} along {leave}",
                f"insert {moving} into {base} along {back}",
            )
        )
    motions = () if repair is None else repair.motions
    repair_ops = []
    for phase, arc, leave, _ in motions:
        h = graph.hyperarc(arc)
        moving, base = names.name(h.moving), names.name(h.base)
        back = names_of[opposite[names_of.index(leave)]]
        text = (
            f"remove {moving} from {base} along {leave}"
            if phase == "disassembly"
            else f"insert {moving} into {base} along {back}"
        )
        repair_ops.append((phase, arc, leave, text, text))
    scene = viewer_scene(graph, done.bodies, labels, operations, repair_ops)
    return pictures, scene


def _operations(
    graph: AndOrGraph,
    arcs: Iterable[int],
    leaves: Iterable[str],
    names: SubassemblyNames,
) -> list[Operation]:
    """The viewer's disassembly `Operation`s of a plan's arcs, each leaving along `leaves`."""
    a = graph.assembly
    names_of, opposite = a.directions.names, a.directions.opposite
    operations: list[Operation] = []
    for arc, leave in zip(arcs, leaves, strict=True):
        h = graph.hyperarc(arc)
        back = names_of[opposite[names_of.index(leave)]]
        moving, base = names.name(h.moving), names.name(h.base)
        operations.append(
            (
                "disassembly",
                arc,
                leave,
                f"remove {moving} from {base} along {leave}",
                f"insert {moving} into {base} along {back}",
            )
        )
    return operations


def native_import_options(file: str | Path) -> dict[str, Any]:
    """The `import_options` a native file names (`assembly_import_options`), checked as the
    CAD reader checks them before any work: a value out of range is an `InputError` naming
    the file and ``import_options.<name>``, not a lost 3D view later.

    Parameters
    ----------
    file : str or Path
        A native assembly file.

    Returns
    -------
    dict
        The options it names (empty when it names none).

    Examples
    --------
    >>> import hyperarc
    >>> native_import_options(hyperarc.example("satellite.yaml"))
    {}
    """
    from hyperarc.readwrite.assembly_file import assembly_import_options

    values = assembly_import_options(file)
    if not values:  # a file never imported: no reason to load the CAD stack
        return values
    from hyperarc.cad.model import ImportOptions

    try:
        ImportOptions.from_mapping(values)
    except InputError as error:
        place = f"import_options.{error.parameter}" if error.parameter else "import_options"
        raise InputError(str(file), place, error.message) from None
    return values


def source_views(
    path: str | Path,
    graph: AndOrGraph,
    plan: str,
    repair: RepairView | None = None,
    names: SubassemblyNames | None = None,
    import_options: Mapping[str, Any] | None = None,
) -> tuple[tuple[Picture, ...], ViewerScene | None, str]:
    """`cad_views` of the CAD file a native file names as its `source` (`path`, imported
    with the options the native file names, `import_options` — the defaults for the rest —
    cached): pictures, scene and a warning line ("" when none).

    The native file's parts are matched to the CAD bodies by name. When some have no body,
    the scene draws the others and lists those (`ViewerScene.missing`); the plan is played
    along each operation's first direction and no pictures are drawn (the replay sweeps
    every part's mesh). A source that cannot be read gives no scene and the warning."""
    from hyperarc.cad.model import ImportOptions, import_cad, model_bodies
    from hyperarc.plans.trees import parse_tree
    from hyperarc.report.viewer import part_bodies, viewer_scene

    names = names or subassembly_names(graph.assembly)
    try:
        options = ImportOptions.from_mapping(import_options or {})
        if not Path(path).exists():
            from hyperarc.fileio.kinds import missing_reason

            raise InputError(str(path), None, missing_reason(path))
        model = import_cad(path, options)
        a = graph.assembly
        if set(a.expanded(a.product)) <= set(model.parts):
            pictures, scene = cad_views(path, graph, plan, repair, names, options)
            return pictures, scene, ""
        bodies = model_bodies(path, model)  # the import's meshes (cached beside the model)
    except Exception as error:  # any failure of the source costs only the view, not the page
        reason = error.message if isinstance(error, InputError) else str(error)
        return (), None, f"{path}: no 3D view ({printable_line(reason)})"
    tree = parse_tree(graph, plan, source="plan")
    arcs = list(tree.arcs())
    leaves = [graph.hyperarc(arc).directions[0] for arc in arcs]
    scene = viewer_scene(
        graph,
        part_bodies(bodies, graph.assembly),
        part_labels(graph.assembly.parts),
        _operations(graph, arcs, leaves, names),
    )
    return (), scene, ""


def _view_layout(graph: AndOrGraph, labels: PartLabels) -> GraphLayout:
    """Graphviz's layout when ``dot`` is there (edges routed around boxes), else ours."""
    import shutil

    if shutil.which("dot") is not None:
        return graphviz_layout(graph)
    return layout_graph(graph, lambda n: labels.node_label(graph.node_mask(n)))


def _model_rows(
    a: Assembly,
) -> tuple[tuple[tuple[str, str, str], ...], tuple[tuple[str, str, str], ...]]:
    """The product's tables: contacts (first, second, free directions) and attachments
    (name, kind, parts)."""
    names = a.directions.names
    contacts = tuple(
        (
            a.parts[c.first],
            a.parts[c.second],
            "" if c.free is None else " ".join(names[d] for d in sorted(c.free)),
        )
        for c in a.contacts
    )
    attachments = tuple(
        (
            t.name or t.kind,
            t.kind + ("" if t.releasable else " (permanent)"),
            "\u2013".join(a.parts[p] for p in t.parts),
        )
        for t in a.attachments
    )
    return contacts, attachments


def _counts(graph: AndOrGraph) -> dict[str, int]:
    """The summary's numbers."""
    a = graph.assembly
    return {
        "parts": a.n_parts,
        "contacts": len(a.contacts),
        "attachments": len(a.attachments),
        "nodes": graph.n_nodes,
        "hyperarcs": graph.n_hyperarcs,
        "dead_ends": len(graph.dead_ends),
        "solution_trees": count_solution_trees(graph),
        "sequences": count_sequences(graph),
    }


def _too_large_note(graph: AndOrGraph) -> str:
    """The note shown instead of the graph view of a graph too large to read."""
    return (
        f"The graph has {graph.n_nodes} nodes and {graph.n_hyperarcs} hyperarcs, more than "
        f"the view shows readably ({MAX_VIEW_NODES} nodes, {MAX_VIEW_ARCS} hyperarcs); "
        "export it with `hyperarc graph FILE --out graph.dot` to explore it elsewhere."
    )


def assembly_report(
    graph: AndOrGraph,
    *,
    source: str = "",
    plans: int = DEFAULT_PLANS,
    cost: str | PlanCost = "operations",
    replace: str | Iterable[str] | None = None,
    pictures: Iterable[Picture] = (),
    cad_source: str | Path | None = None,
    full_names: bool = False,
    mesh_source: str | Path | None = None,
    mesh_options: Mapping[str, Any] | None = None,
    progress: StageProgress | None = None,
) -> AssemblyReport:
    """Build the report of `graph`'s product: counts, graph view (when small enough to
    read), the `plans` cheapest plans under `cost` (a `hyperarc.plans.costs` name or cost)
    with their steps, and the repair of `replace`. When the model came from the CAD file
    `cad_source`, its pictures (exploded view, one per step) replay the cheapest plan.
    `mesh_source`: the CAD file a native file names as its `source` (`source_views`): the
    3D view draws its meshes; when it cannot, `AssemblyReport.viewer_warning` says why.

    Parameters
    ----------
    graph : AndOrGraph
        The product's graph of assembly plans.
    source : str, optional
        The input's name, shown in the report.
    plans : int, optional
        How many of the cheapest plans to list.
    cost : str or PlanCost, optional
        The cost the plans are ranked by.
    replace : str or iterable of str, optional
        Parts to replace: adds the repair's view.
    pictures : iterable of Picture, optional
        Further pictures to include.
    cad_source : str or Path, optional
        The CAD file the model came from (replayed pictures).
    full_names : bool, optional
        Write subassemblies by their part names, never by symbols.
    mesh_source : str or Path, optional
        The CAD file a native file names as its ``source`` (the 3D view).
    mesh_options : mapping, optional
        The options it was imported with (the native file's ``import_options``:
        `hyperarc.cad.model.ImportOptions` fields; the defaults for the rest).
    progress : callable, optional
        ``progress(stage)`` as each stage starts (counting, layout, plans, repair, CAD
        views): `hyperarc.progress.StageProgress`.

    Returns
    -------
    AssemblyReport
        What the page shows; `hyperarc.report.render_assembly_report` writes the HTML.

    Raises
    ------
    TypeError
        `graph` is not an `AndOrGraph`.
    InputError
        A bad `replace`, `cost` or `plans`.

    Examples
    --------
    >>> import hyperarc
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> report = assembly_report(graph, plans=2)
    >>> report.counts["solution_trees"], len(report.plans)
    (4, 2)
    """
    check_type(graph, AndOrGraph, "graph")
    check_count(plans, "plans", low=0, high=MAX_REPORT_PLANS)
    check_type(source, str, "source")
    check_type(cost, (str, PlanCost), "cost")
    check_type(replace, (str, Iterable, type(None)), "replace")
    check_type(pictures, Iterable, "pictures")
    check_type(cad_source, (str, os.PathLike, type(None)), "cad_source")
    check_type(mesh_source, (str, os.PathLike, type(None)), "mesh_source")
    check_type(mesh_options, (Mapping, type(None)), "mesh_options")
    check_type(full_names, bool, "full_names")
    check_callable(progress, "progress")
    a = graph.assembly
    labels = part_labels(a.parts)
    contacts, attachments = _model_rows(a)
    names = subassembly_names(a, full_names=full_names)
    repair = None
    if replace is not None:  # first: a part name that is none is refused before the work
        stage(progress, "planning the repair")
        repair = repair_view(graph, replace, names)
    stage(progress, "counting plans")
    counts = _counts(graph)
    small = graph.n_nodes <= MAX_VIEW_NODES and graph.n_hyperarcs <= MAX_VIEW_ARCS
    if small:
        stage(progress, "laying out the graph")
    layout = _view_layout(graph, labels) if small else None
    view_note = "" if small else _too_large_note(graph)
    stage(progress, f"choosing the {plans} cheapest plans")
    views = tuple(cheapest_plan_views(graph, cost, plans, names))
    total = counts["solution_trees"]
    from hyperarc.plans.cost_names import cost_phrase

    # The accuracy too, when the cost has one: the entropy cost's weights depend on it.
    named = cost_phrase({"name": cost}) if isinstance(cost, str) else cost_phrase(describe(cost))
    plans_note = (
        f"the {len(views)} cheapest of {total} solution trees under the cost {named}, "
        "cheapest first (ties in graph order)"
    )
    pictures = tuple(pictures)
    viewer = None
    if cad_source is not None and views:
        stage(progress, "replaying the CAD model")
        drawn, viewer = cad_views(cad_source, graph, views[0].full_tree, repair, names)
        pictures += drawn
    warning = ""
    if mesh_source is not None and cad_source is None and views:
        stage(progress, "drawing the 3D view")
        drawn, viewer, warning = source_views(
            mesh_source, graph, views[0].full_tree, repair, names, mesh_options
        )
        pictures += drawn
    request: tuple[str, ...] = ()
    if replace is not None:
        request = tuple(replace.split(",")) if isinstance(replace, str) else tuple(replace)
    return AssemblyReport(
        title=a.name or source,
        source=source,
        labels=labels,
        contacts=contacts,
        attachments=attachments,
        counts=counts,
        nodes=_node_records(graph, labels) if small else (),
        arcs=_arc_records(graph) if small else (),
        layout=layout,
        view_note=view_note,
        plans=views,
        plans_note=plans_note,
        repair=repair,
        repair_request=request,
        pictures=pictures,
        viewer=viewer,
        viewer_warning=warning,
        groups={g.name: ", ".join(g.members) for g in a.groups},
        warnings=(warning,) if warning else (),
    )


def render_assembly_report(report: AssemblyReport) -> str:
    """The HTML page of a product report.

    Parameters
    ----------
    report : AssemblyReport
        What the page shows (`assembly_report`).

    Returns
    -------
    str
        One self-contained HTML page.

    Raises
    ------
    TypeError
        `report` is not an `AssemblyReport`.

    Examples
    --------
    >>> import hyperarc
    >>> from hyperarc.report import assembly_report
    >>> graph = hyperarc.generate(hyperarc.load(hyperarc.example("satellite.yaml")))
    >>> report = assembly_report(graph, plans=2, replace="M")
    >>> from hyperarc.report import render_assembly_report
    >>> render_assembly_report(report).startswith("<!DOCTYPE html>")
    True
    """
    # The check is here, beside the type, not in `hyperarc.report.html`: that module
    # importing this one back would be an import cycle.
    check_type(report, AssemblyReport, "report")
    return assembly_page(report)


__all__ = [
    "DEFAULT_PLANS",
    "AssemblyReport",
    "Picture",
    "PlanView",
    "RepairView",
    "assembly_report",
    "assembly_steps",
    "native_import_options",
    "plan_view",
    "render_assembly_report",
    "repair_view",
]
