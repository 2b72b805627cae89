"""`hyperarc repair`: Replace-Part on a product file (seed section III, Fig. 2; section IV).

Top-level ``reassembly_terminals`` is the union of the reassembly terminal sets over all
disassembly trees (different disassembly trees keep different tips); each sequence carries
its own ``reassembly_terminals``, and ``reassembly_cases`` lists every distinct set with the
number of disassembly and reassembly trees it accounts for (their products sum to ``count``).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from hyperarc.cli.app import app
from hyperarc.cli.assembly import ContactsOpt, MaxNodesOpt
from hyperarc.cli.common import (
    FullNamesOpt,
    JsonOpt,
    build_graph,
    flag_of,
    open_product,
    print_json,
    terminal_progress,
)
from hyperarc.errors import InputError, check_number, excerpt
from hyperarc.plans.cost_names import cost_help
from hyperarc.repair.limits import DEFAULT_MAX_STATES

if TYPE_CHECKING:
    from hyperarc.plans.trees import SolutionTree
    from hyperarc.repair import CostModel, RepairProblem, RepairSequence
    from hyperarc.repair.plan import RepairReport

DEFAULT_LIMIT = 10
MAX_CASES_SHOWN = 4
MAX_NAMES_SHOWN = 40


def _few(names: list[str]) -> str:
    """Node names for a human, cut short on big products."""
    if not names:
        return "(none)"
    shown: list[str] = []
    for name in names:
        if len(shown) == MAX_NAMES_SHOWN or sum(len(n) + 1 for n in shown) + len(name) > 400:
            return " ".join(shown) + f" ... ({len(names)} in all)"
        shown.append(name)
    return " ".join(shown)


def _names(problem: RepairProblem, masks: Any) -> list[str]:
    return [problem.assembly.node_name(m) for m in problem.in_graph_order(masks)]


def _parts(problem: RepairProblem, mask: int) -> list[str]:
    assembly = problem.assembly
    return [p for k, p in enumerate(assembly.parts) if mask >> k & 1]


def sequence_record(
    problem: RepairProblem, sequence: RepairSequence, cost: float, index: int
) -> dict[str, Any]:
    """The JSON object of one complete sequence."""
    from hyperarc.plans.trees import format_tree
    from hyperarc.repair import repair_steps

    graph = problem.graph
    return {
        "index": index,
        "disassembly": format_tree(graph, sequence.disassembly),
        "reassembly": format_tree(graph, sequence.reassembly),
        "kept": _names(problem, sequence.kept),
        "discarded": [
            problem.assembly.node_name(m) for m in problem.discarded_tips(sequence.disassembly)
        ],
        "new_parts": _names(problem, sequence.new_parts()),
        "reassembly_terminals": _names(problem, sequence.reassembly_terminals),
        "operations": sequence.n_operations,
        "cost": cost,
        "steps": [step.as_dict() for step in repair_steps(problem, sequence)],
    }


def _check_options(limit: int | None, direction_change: float, fmt: str, name: str) -> None:
    from hyperarc.drawing.repair import FORMATS
    from hyperarc.model.names import name_problem
    from hyperarc.repair.costs import MAX_DIRECTION_CHANGE

    if limit is not None and limit < 0:
        raise InputError("--limit", None, f"expected a number of sequences >= 0, got {limit}")
    # The library's range (`CostModel` checks the total too), checked before any work.
    check_number(direction_change, "direction_change", low=0.0, high=MAX_DIRECTION_CHANGE)
    if fmt not in FORMATS:
        raise InputError(
            "--format", None, f"unknown format '{fmt}' (expected one of {', '.join(FORMATS)})"
        )
    if not name or "/" in name or "\\" in name or name.startswith("."):
        raise InputError("--name", None, "expected a plain file-name prefix such as 'repair'")
    problem = name_problem(name)  # the one name rule: printable, at most MAX_NAME_LENGTH
    if problem is not None:
        raise InputError("--name", None, f"{excerpt(name)}: {problem}")


@app.command("repair")
def repair(
    file: Annotated[
        Path,
        typer.Argument(help="Product: native YAML/JSON file, blocking-graph folder or CAD model."),
    ],
    replace: Annotated[
        str, typer.Option("--replace", help="Defective part(s) to replace: PART[,PART...].")
    ],
    spares: Annotated[
        str | None,
        typer.Option("--spares", help="Parts with new spares at hand besides the targets."),
    ] = None,
    limit: Annotated[
        int | None,
        typer.Option(
            "--limit", help=f"Sequences to list (default {DEFAULT_LIMIT}; 0: counts only)."
        ),
    ] = None,
    best: Annotated[
        bool, typer.Option("--best", help="List only the best sequence under the cost.")
    ] = False,
    as_json: JsonOpt = False,
    draw: Annotated[
        Path | None,
        typer.Option("--draw", help="Folder for pictures of the first listed sequence's trees."),
    ] = None,
    cost: Annotated[
        str,
        typer.Option(
            "--cost",
            help=cost_help("Cost: "),
        ),
    ] = "operations",
    direction_change: Annotated[
        float,
        typer.Option("--direction-change", help="Extra cost per change of direction."),
    ] = 0.0,
    name: Annotated[str, typer.Option("--name", help="File-name prefix of the pictures.")] = (
        "repair"
    ),
    fmt: Annotated[str, typer.Option("--format", help="Picture format: png | svg | pdf.")] = "png",
    disassembly: Annotated[
        str | None,
        typer.Option(
            "--disassembly",
            help="Fix the disassembly tree (seed list syntax) and plan the reassembly after it.",
        ),
    ] = None,
    max_states: Annotated[
        int,
        typer.Option("--max-states", help="Memory guard of the exact count and of --best."),
    ] = DEFAULT_MAX_STATES,
    contacts: ContactsOpt = None,
    max_nodes: MaxNodesOpt = None,
    full_names: FullNamesOpt = False,
) -> None:
    """Plan the replacement of defective parts: disassembly, swap, reassembly (seed Fig. 2)."""
    from hyperarc.plans.costs import TaskWeights, resolve_cost
    from hyperarc.plans.trees import parse_tree
    from hyperarc.repair import CostModel, check_disassembly, repair_problem
    from hyperarc.repair.plan import plan_repair

    _check_options(limit, direction_change, fmt, name)
    if max_states < 1:
        raise InputError("--max-states", None, f"expected a positive number, got {max_states}")
    assembly = open_product(file, contacts)
    graph = build_graph(assembly, max_nodes)
    problem = repair_problem(graph, replace, spares)
    model = CostModel.from_cost(resolve_cost(cost, assembly), direction_change)
    if isinstance(model.operation, TaskWeights):
        model.operation.check_against(graph)

    fixed = None
    if disassembly is not None:
        fixed = check_disassembly(
            problem, parse_tree(graph, disassembly, "--disassembly"), "--disassembly"
        )
    shown = DEFAULT_LIMIT if limit is None else limit
    with terminal_progress("repair: searching (disassembly trees tried best-first)") as progress:
        report = plan_repair(
            problem,
            model,
            best=best,
            limit=shown,
            fixed=fixed,
            max_states=max_states,
            progress=progress,
        )
    listed = list(report.sequences)
    drawings: list[str] = []
    if draw is not None and listed:
        from hyperarc.drawing.repair import draw_sequence

        paths = draw_sequence(problem, listed[0][0], draw, prefix=name, fmt=fmt)
        drawings = [str(p) for p in paths]

    document = _repair_document(problem, report, model, fixed, best)
    if problem.assembly.groups:
        document["groups"] = {g.name: list(g.members) for g in problem.assembly.groups}
    if draw is not None:
        document["drawings"] = drawings
    if as_json:
        print_json(document)
    else:
        from hyperarc.plans.labels import subassembly_names, wrap_line

        names = subassembly_names(problem.assembly, full_names=full_names)
        text = [names.text(line) for line in _human(problem, document, best, limit).splitlines()]
        lines = [*text, *names.legend()]
        groups = problem.assembly.group_note(problem.assembly.product)
        if groups:  # a group is replaced whole: say which parts it stands for (issue 19)
            lines.append(f"groups (each handled as one part): {groups}")
        typer.echo("\n".join(piece for line in lines for piece in wrap_line(line)))
    if report.no_sequence is not None:  # a failed search: said why, now exit 1
        raise typer.Exit(1)


def _repair_document(
    problem: RepairProblem,
    report: RepairReport,
    model: CostModel,
    fixed: SolutionTree | None,
    best: bool,
) -> dict[str, Any]:
    """The JSON document of a repair report (the text output is rendered from it)."""
    from hyperarc.plans.costs import PlanCost, describe
    from hyperarc.repair import all_reassembly_terminals
    from hyperarc.repair.plan import BEST_SAMPLE

    assembly = problem.assembly
    cases = report.cases
    listed = list(report.sequences)
    count_note = None if report.count_limit is None else report.count_limit.describe(flag_of)
    records = [sequence_record(problem, s, c, k + 1) for k, (s, c) in enumerate(listed)]
    document: dict[str, Any] = {
        "product": assembly.name,
        "replace": _parts(problem, problem.targets),
        "spares": _parts(problem, problem.spares),
        "spared": _parts(problem, problem.spared),
        "disassembly_terminals": _names(problem, problem.disassembly_terminals()),
        "reassembly_terminals": (
            _names(problem, all_reassembly_terminals(problem))
            if fixed is None
            else _names(problem, cases[0].reassembly_terminals if cases else ())
        ),
        "reassembly_cases": [
            {
                "kept": _names(problem, case.kept),
                "reassembly_terminals": _names(problem, case.reassembly_terminals),
                "disassembly_trees": case.disassembly_trees,
                "reassembly_trees": case.reassembly_trees,
                "sequences": case.sequences,
            }
            for case in cases or ()
        ],
        "replaced_together": [
            {
                "targets": _parts(problem, group.targets),
                "parts": _parts(problem, group.parts),
                "joints": [assembly.attachment_label(a) for a in group.joints],
                "text": group.describe(assembly),
            }
            for group in problem.replaced_together()
        ],
        "count": report.count,
        "fixed_disassembly": fixed is not None,
        "cost_model": {
            "operation": model.name,
            "direction_change": model.direction_change,
            "cost": describe(model.operation) if isinstance(model.operation, PlanCost) else None,
        },
        "sequences": records,
    }
    if count_note is not None:
        document["count_note"] = count_note
    # No sequence at all is a failed search: say why (the command exits 1 after printing).
    if report.no_sequence is not None:
        document["no_sequence_reason"] = report.no_sequence
    if best:
        document["best"] = records[0] if records else None
        document["best_exact"] = report.best_exact
        if not report.best_exact:
            document["best_note"] = (
                f"cheapest over the {BEST_SAMPLE} cheapest disassembly trees, each with its best "
                "reassembly; the exact search exceeded --max-states"
            )
    return document


def _human(problem: RepairProblem, doc: dict[str, Any], best: bool, limit: int | None) -> str:
    product = doc["product"] or "the product"
    replace, spared = ", ".join(doc["replace"]), ", ".join(doc["spared"])
    union = "" if doc["fixed_disassembly"] else " (union over disassembly trees)"
    lines = [
        f"Replace {replace} in {product}; new parts for: {spared}",
        f"disassembly terminals: {_few(doc['disassembly_terminals'])}",
        f"reassembly terminals{union}: {_few(doc['reassembly_terminals'])}",
    ]
    if "no_sequence_reason" not in doc:  # otherwise the reason says it
        lines += [f"replaced together: {g['text']}" for g in doc["replaced_together"]]
    cases = doc["reassembly_cases"]
    if doc["count"] is None:
        lines.append(f"complete repair sequences: not counted ({doc['count_note']})")
    elif 0 < len(cases) <= MAX_CASES_SHOWN:
        parts = [
            f"{c['disassembly_trees']} x {c['reassembly_trees']} "
            f"(kept {' '.join(c['kept']) or 'nothing'})"
            for c in cases
        ]
        lines.append(f"complete repair sequences: {doc['count']} = {' + '.join(parts)}")
    else:
        groups = f" (disassembly trees in {len(cases)} groups by kept tips)" if cases else ""
        lines.append(f"complete repair sequences: {doc['count']}{groups}")
    records = doc["sequences"]
    if "no_sequence_reason" in doc:
        lines.append(f"no complete repair sequence: {doc['no_sequence_reason']}")
    elif best:
        if not doc["best_exact"]:
            lines.append(f"not proven optimal: {doc['best_note']}")
        lines.append(
            f"best sequence under cost '{doc['cost_model']['operation']}'"
            + (
                f" + {doc['cost_model']['direction_change']} per change of direction"
                if doc["cost_model"]["direction_change"]
                else ""
            )
        )
    else:
        shown = len(records)
        total = "?" if doc["count"] is None else doc["count"]
        hint = "" if shown == total else " (--limit N to list more, --best for the cheapest)"
        lines.append(f"listing {shown} of {total}{hint}")
    for record in records:
        lines += [
            "",
            f"sequence {record['index']}: {record['operations']} operations "
            f"(an operation is a split or a join; releases and fastenings are extra steps), "
            f"cost {record['cost']:g}",
            f"  disassembly: {record['disassembly']}",
            f"  reassembly terminals: {' '.join(record['reassembly_terminals'])}",
            f"  reassembly:  {record['reassembly']}",
            "  steps:",
        ]
        width = len(str(len(record["steps"])))
        lines += [f"  {s['number']:>{width}}. {s['text']}" for s in record["steps"]]
    for path in doc.get("drawings", []):
        lines.append(f"wrote {path}")
    if "drawings" in doc and not doc["drawings"]:
        lines.append("nothing drawn: no sequence to picture")
    return "\n".join(lines)


__all__ = ["DEFAULT_LIMIT", "MAX_CASES_SHOWN", "MAX_NAMES_SHOWN", "repair", "sequence_record"]
