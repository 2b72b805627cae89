"""The library names its parameters; only the CLI spells them as flags."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from hyperarc.andor import generate
from hyperarc.errors import InputError, LimitExceeded
from hyperarc.repair import repair_problem
from hyperarc.synthetic import chain

SATELLITE = Path(__file__).resolve().parents[1] / "examples" / "satellite.yaml"


def test_generate_names_max_nodes_not_a_flag() -> None:
    with pytest.raises(LimitExceeded) as caught:
        generate(chain(8), max_nodes=5)
    assert str(caught.value).endswith("raise max_nodes")
    assert "--" not in str(caught.value)


def test_repair_problem_names_the_parameter() -> None:
    graph = generate(chain(4))
    with pytest.raises(InputError) as caught:
        repair_problem(graph, "Q")
    assert caught.value.parameter == "replace"
    assert str(caught.value).startswith("replace: 'Q' is not a part")


# --------------------------------------------------------------------------------------------
# Every parameter a library error names is a flag the user can type (cli.options.flag_of).

#: Parameters named by library errors that no command passes: they come only from Python
#: (value types, synthetic products, the mechanics below `hyperarc.sensorless`, which takes
#: the commands' options in degrees and checks them itself, and search knobs without a flag).
PYTHON_ONLY = {
    "attachments": "Assembly's own fields (a file's errors name the file and field)",
    "axis": "Assembly",
    "clearance": "Assembly",
    "first": "Contact",
    "second": "Contact",
    "gravity": "Assembly",
    "parts": "Assembly",
    "stability": "Assembly",
    "n": "synthetic products",
    "rows": "synthetic products",
    "cols": "synthetic products",
    "candidates": "peg mechanics",
    "max_moves": "peg mechanics",
    "distance": "push mechanics",
    "entry": "push mechanics",
    "fence_friction": "push mechanics (the commands take --friction-angle / --mu)",
    "length": "conveyor mechanics",
    "side": "conveyor mechanics",
    "chunk_runs": "Monte Carlo chunking",
    "client": "simulate_feeder: a Dask client of the caller's (the commands open their own)",
    "max_expanded": "AO*'s own guard (plan_best passes none)",
    "memory_budget": "generate's own guard",
    "reach": "generate's estimate guard (dp's DP_REACH; the commands' message names --search)",
    "checkers": "generate's feasibility checkers (Python objects)",
    "expander": "generate(expander=): an Expander object",
    "presentation": "schedule.optimal.Arrivals",
    "size": "schedule.optimal.Arrivals",
    "strategy": "schedule.online.run_once",
    "graph": "select_plans / replan: the graph given twice (first and graph=)",
    "resolution": "an import_options field of a native file (its errors name the file)",
    # Named by the type checks of session 8 (a TypeError naming the argument, issue 20.4).
    "arc": "a hyperarc index of the Python API (trees, kept-tip tables)",
    "base": "model.threads: the part a thread is cut in",
    "moving": "model.threads: the part that turns",
    "disassemblies": "repair.best: disassembly trees given by the caller",
    "exclusion": "design_feeder's exclusion of fence angles (no flag)",
    "keep_misses": "check_feeder's option to keep the samples that missed",
    "mask": "feasibility.gravity: a node's part mask",
    "max_candidates": "explain's own guard (the command takes --limit)",
    "max_length": "orienting_plan's bound on a plan's length (no flag)",
    "max_trees": "schedule.optimal's guard",
    "sample": "plan_repair's best-first sample size (no flag)",
    "path": "load()'s argument (the commands check their FILE before it)",
    "assembly": "the assembling calls' product argument (the commands check FILE first)",
    "part": "the sensorless calls' part argument, empty only from Python (PART.yaml reads as .)",
    "digits": "configmap.set_key's rounding of a set's ends (Python only)",
    "max_depth": "configmap.breadth_first_plan's bound on a plan's length (callers pass theirs)",
}
_NAMED = re.compile(
    r'parameter="([a-z_]+)"|parameters=\(([^)]*)\)'
    r'|check_(?:integer|number|count)\([^,()]+, "([a-z_]+)"|ParameterError\(\s*"([a-z_]+)"'
)


def _cli_flags(command: str | None = None) -> set[str]:
    import typer.main

    from hyperarc.cli import app

    commands = typer.main.get_command(app).commands  # type: ignore[attr-defined]
    chosen = commands.values() if command is None else [commands[command]]
    return {o for c in chosen for p in c.params for o in p.opts if o.startswith("--")}


def _parameters_named_by_library_errors() -> dict[str, set[str]]:
    named: dict[str, set[str]] = {}
    root = Path(__file__).resolve().parents[1] / "src" / "hyperarc"
    for path in root.rglob("*.py"):
        if "cli" in path.relative_to(root).parts or path.name == "errors.py":
            continue
        for match in _NAMED.finditer(path.read_text()):
            for group in filter(None, match.groups()):
                for name in re.findall(r'"([a-z_]+)"', group) if '"' in group else [group]:
                    named.setdefault(name, set()).add(str(path.relative_to(root)))
    return named


def test_every_parameter_a_library_error_names_is_a_flag_or_python_only() -> None:
    from hyperarc.cli.options import flag_of

    flags = _cli_flags()
    named = _parameters_named_by_library_errors()
    assert {"max_nodes", "groups", "slots", "fixture_slots", "accuracy"} <= set(named)
    strays = {
        name: sorted(where)
        for name, where in named.items()
        if flag_of(name) not in flags and name not in PYTHON_ONLY
    }
    assert strays == {}, "declare its option in cli.options.OPTIONS (Opt.sets) or say why here"
    assert not {name for name in PYTHON_ONLY if flag_of(name) in flags}  # the list stays true


def test_the_renamed_parameters_name_real_flags() -> None:
    from hyperarc.cli.options import OPTIONS, flag_of

    assert flag_of("slots") == "--fixture-slots" and flag_of("model_file") == "--model"
    assert flag_of("groups") == "--group" and flag_of("as_json") == "--json"
    renamed = {opt.flag or flag_of(name) for name, opt in OPTIONS.items() if opt.sets or opt.flag}
    assert {"--group", "--fixture-slots", "--model", "--json"} <= renamed <= _cli_flags()
    assert "--fixture-slots" in _cli_flags("schedule") and "--model" in _cli_flags("verify")


def test_the_workstation_s_slots_are_said_as_the_schedule_flag() -> None:
    from hyperarc.cli.options import flag_of
    from hyperarc.schedule.optimal import MateRule, Workstation

    rule = MateRule(lambda x, y, items: True, lambda items: ())
    with pytest.raises(InputError) as caught:
        Workstation(3, 0, rule)
    assert str(caught.value).startswith("slots: expected at least 1 fixture slot")
    assert caught.value.describe(flag_of).startswith("--fixture-slots: expected at least 1")


_SATELLITE_RUNS = {
    "graph": [],
    "plans": [],
    "explain": [],
    "best": [],
    "replan": ["--state", "FP,M,A,B"],
    "repair": ["--replace", "M"],
    "schedule": ["--runs", "20", "--max-states", "0"],
}
#: Options whose bad values are files, addresses or a Dask cluster (other tests cover them).
_NOT_VALUES = {"--contacts", "--draw", "--out", "--plot", "--scheduler", "--workers", "--help"}


@pytest.mark.parametrize("command", sorted(_SATELLITE_RUNS))
def test_a_bad_value_of_any_option_is_refused_naming_that_option(
    command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    """Every option of the assembly-side commands, given values out of any range: the one
    error line names the flag that was typed (the library checked it under its parameter)."""
    import typer.main

    from hyperarc.cli import app, main

    params = typer.main.get_command(app).commands[command].params  # type: ignore[attr-defined]
    tried = 0
    for param in params:
        flag = next((o for o in param.opts if o.startswith("--")), None)
        if flag is None or flag in _NOT_VALUES or getattr(param, "is_flag", False):
            continue
        for value in ("-1", "x", "1e300"):
            with pytest.raises(SystemExit) as stop:
                main([command, str(SATELLITE), *_SATELLITE_RUNS[command], flag, value])
            err = capsys.readouterr().err
            if stop.value.code == 0:
                continue  # a value the option takes (a cost named x is refused, -1 seeds ...)
            tried += 1
            assert stop.value.code == 2 and err.count("\n") == 1, (flag, value, err)
            assert f"error: {flag}" in err or f"'{flag}'" in err, (flag, value, err)
    assert tried >= 3


_RECTANGLE = str(SATELLITE.parent / "parts" / "rectangle.yaml")
_PART_RUNS = {
    "feeder": [_RECTANGLE],
    "configmap": [_RECTANGLE, "--push-angle", "150"],
    "simulate": [_RECTANGLE, "--samples", "20"],
    "orient": [_RECTANGLE],
    "peg": [],
}
#: Values refused because they contradict another option: the line names that one.
_RELATED = {"--width": "--hole", "--hole": "--span"}


@pytest.mark.parametrize("command", sorted(_PART_RUNS))
def test_a_bad_value_of_a_part_command_option_names_that_option(
    command: str, capsys: pytest.CaptureFixture[str]
) -> None:
    """The same for the manipulation commands (feeder, configmap, simulate, orient, peg):
    each declared through cli.options, each value checked by its one library call."""
    import typer.main

    from hyperarc.cli import app, main

    params = typer.main.get_command(app).commands[command].params  # type: ignore[attr-defined]
    tried = 0
    for param in params:
        flag = next((o for o in param.opts if o.startswith("--")), None)
        if flag is None or flag in _NOT_VALUES or getattr(param, "is_flag", False):
            continue
        for value in ("-1", "x", "1e300"):
            with pytest.raises(SystemExit) as stop:
                main([command, *_PART_RUNS[command], flag, value])
            err = capsys.readouterr().err
            if stop.value.code in (0, 1):
                continue  # a value the option takes (-1 degrees, a seed of 1e300 is refused)
            tried += 1
            assert stop.value.code == 2 and err.count("\n") == 1, (flag, value, err)
            named = (flag, _RELATED.get(flag, flag))
            assert any(f"error: {f}" in err or f"'{f}'" in err for f in named), (flag, err)
    assert tried >= 3
