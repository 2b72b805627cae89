"""CAD benchmark: `import`, `verify` and `verify --draw` in CPU seconds, against a reference build.

Each job runs in a fresh subprocess, once with this checkout's `src` and once with the
reference's (another checkout of the repository, e.g. the main this work started from:
``git worktree add /tmp/cad-before a2d85d9``), so both columns come from the same command on
the same machine and the ratio means something on a shared machine. Times are the child's
CPU seconds (user + system, all threads: the ray casting is multi-threaded; with the STEP
conversion's own child process, which reads and tessellates the file) and its wall
seconds; memory its peak resident set. Both sides run with their own defaults and no cache
(`import_cad(path, use_cache=False)`; verify is `replay_cad`, the first plan swept on the
meshes; draw is verify and its pictures, `write_replay_pictures`: the exploded view, one
PNG per step and the GIF, into a temporary folder; both timed after the import). The
18-part as1 of the corpus (CAx-IF, 6 bolts and 8 nuts) is issue 21.3's 18-part model
(targets: verify under 5 s, with pictures under 15 s). The APLAN pump's STEP file is not
in the public copy of the benchmark (only its ground truth is), so the 17-part shear mold
the toy truck and a public 16-solid ball bearing (tests/cad/corpus/bearing_20x37x9: two
rings and 14 balls, the pump's bearing) stand in for its class.

    .venv/bin/python benchmarks/cad_bench.py [--reference /tmp/cad-before] [--quick]
        [--only LABEL-PREFIX]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DATA = REPO.parent / "shared" / "data" / "aplan-benchmark"
CORPUS = REPO / "tests" / "cad" / "corpus"
# (label, path, jobs)
CASES = [
    ("pen simple", DATA / "001_bourjault_pen_simple/asm_bourjault_ballpoint.stp", "import"),
    ("pen complex", DATA / "002_bourjault_pen_complex/asm_bourjault_ballpoint.stp", "import"),
    ("shear mold", DATA / "004_shear_mold/asm_shear_mold.step", "import verify draw"),
    ("as1 (18 parts)", CORPUS / "as1_oc_214/as1-oc-214.stp", "import verify draw"),
    # The truck STEP is one fused solid: it plans only split into its shells, the scraps of
    # its fused screws left out (`OPTIONS`; tests/cad/test_toy_truck.py, docs/cad.md).
    ("toy truck (STEP)", DATA / "008_toy_truck/asm_cement_mixer_truck.stp", "import"),
    ("ball bearing (16)", CORPUS / "bearing_20x37x9/bearing_20x37x9.stp", "import"),
    ("press fit", CORPUS / "press_fit", "import verify"),
    ("inclined slots", CORPUS / "inclined_slots", "import verify"),
]
QUICK = {"pen simple", "shear mold", "as1 (18 parts)", "press fit", "ball bearing (16)"}

_CHILD = r"""
import json, resource, sys, time, warnings
warnings.simplefilter("ignore")
from hyperarc.cad.model import import_cad
path, job = sys.argv[1], sys.argv[2]
from hyperarc.cad.model import ImportOptions
options = ImportOptions(**json.loads(sys.argv[3]))
def cpu_seconds():
    # This process and the children it waited for (a STEP file is tessellated in one).
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime
wall = time.perf_counter()
if job == "import":
    model = import_cad(path, options, use_cache=False)
    parts, result = len(model.parts), len(model.contacts)
else:
    from hyperarc.cad.replay import replay_cad
    model = import_cad(path, options, use_cache=False)
    cpu0 = cpu_seconds()
    wall = time.perf_counter()
    done = replay_cad(path, options, model=model)
    parts, result = len(model.parts), int(done.replay.clear)
    if job == "draw":
        import tempfile
        from hyperarc.drawing.cad import write_replay_pictures
        with tempfile.TemporaryDirectory() as folder:
            result = len(write_replay_pictures(done, folder))
usage = resource.getrusage(resource.RUSAGE_SELF)
cpu = cpu_seconds()
if job != "import":
    cpu -= cpu0
print(json.dumps({"parts": parts, "result": result, "cpu": cpu,
                  "wall": time.perf_counter() - wall, "rss_mb": usage.ru_maxrss / 1024}))
"""


#: Import options of a case (keyword arguments of ImportOptions); others use the defaults.
OPTIONS = {
    "toy truck (STEP)": {"split": "components", "drop_small": 0.08, "all_in_contact": True},
}


def run(src: Path, path: Path, job: str, options: str = "{}") -> dict[str, float] | str:
    env = dict(os.environ, PYTHONPATH=str(src))
    done = subprocess.run(
        [sys.executable, "-c", _CHILD, str(path), job, options],
        capture_output=True,
        text=True,
        env=env,
        timeout=1800,
        check=False,
    )
    if done.returncode != 0:
        lines = done.stderr.strip().splitlines()
        return (lines[-1] if lines else f"exit {done.returncode}")[:60]
    result: dict[str, float] = json.loads(done.stdout.strip().splitlines()[-1])
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--reference", type=Path, default=Path("/tmp/cad-before"))
    parser.add_argument("--quick", action="store_true", help="four cases only")
    parser.add_argument("--only", help="the cases whose label starts with this")
    args = parser.parse_args()
    reference = args.reference / "src"
    if not (reference / "hyperarc").is_dir():
        sys.exit(f"{args.reference}: expected a checkout of the repository (git worktree add)")
    header = (
        f"{'case':<18} {'job':<7} {'parts':>5} {'ref cpu s':>9} {'cpu s':>7} {'ratio':>6} "
        f"{'wall s':>7} {'peak MB':>8}  result"
    )
    print(f"reference: {args.reference}; one fresh process per run, no cache, CPU seconds")
    print(header)
    print("-" * len(header))
    for label, path, jobs in CASES:
        if args.quick and label not in QUICK:
            continue
        if args.only and not label.startswith(args.only):
            continue
        for job in jobs.split():
            options = json.dumps(OPTIONS.get(label, {}))
            before = run(reference, path, job, options)
            now = run(REPO / "src", path, job, options)
            if isinstance(now, str):
                print(f"{label:<18} {job:<7} failed: {now}")
                continue
            ref = f"{before['cpu']:>9.2f}" if not isinstance(before, str) else f"{'failed':>9}"
            ratio = (
                f"{now['cpu'] / before['cpu']:>6.2f}" if not isinstance(before, str) else "     -"
            )
            what = {"import": "contacts", "verify": "clear", "draw": "files"}[job]
            print(
                f"{label:<18} {job:<7} {now['parts']:>5.0f} {ref} {now['cpu']:>7.2f} {ratio} "
                f"{now['wall']:>7.2f} {now['rss_mb']:>8.0f}  {what} {now['result']:.0f}"
                + ("" if not isinstance(before, str) else f"  (reference: {before})")
            )


if __name__ == "__main__":
    main()
