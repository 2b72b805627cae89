"""Record what `hyperarc report` writes and prints, to compare a change against a checkout.

    python scripts/report_snapshot.py OUT_DIR            # this tree (PYTHONPATH decides)
    python scripts/report_snapshot.py OUT_DIR --src SRC  # another checkout's src/ folder
    diff -r BEFORE AFTER

Each run of `RUNS` is ``python -m hyperarc report ...`` from the repository root; its page goes
to ``NN-name.html`` and its stdout, stderr and exit status to ``NN-name.txt``. The page's
data (the JSON islands, the pictures, the tables) is the page itself, so two pages compare
byte for byte; a run's wall-clock figure (the feeder page's design time) is masked.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
APLAN = "../shared/data/aplan-benchmark"
PEN_STEP = f"{APLAN}/001_bourjault_pen_simple/asm_bourjault_ballpoint.stp"

#: (name, arguments after ``report FILE``-style): each writes OUT/NAME.html.
RUNS: list[tuple[str, list[str]]] = [
    ("satellite", ["examples/satellite.yaml", "--replace", "M"]),
    ("satellite-complexity", ["examples/satellite.yaml", "--cost", "complexity", "--plans", "2"]),
    ("four-part", ["examples/four_part.yaml", "--replace", "S", "--plans", "2"]),
    ("glued", ["examples/glued_tile.yaml"]),
    ("glued-rev", ["examples/glued_tile.yaml", "--reversible-only"]),
    ("boxed", ["examples/boxed_part.yaml", "--full-names"]),
    ("as1", ["examples/as1_bolted/as1.yaml", "--plans", "3", "--replace", "nut_3#1"]),
    ("as1-attach", ["examples/as1_bolted/as1_attach.yaml"]),
    ("pen-folder", ["examples/bourjault_pen", "--replace", "cap_001"]),
    ("rectangle", ["examples/parts/rectangle.yaml", "--samples", "200"]),
    ("l-bracket", ["examples/parts/l_bracket.yaml", "--samples", "300", "--seed", "3"]),
    ("aplan-pen-simple", [f"{APLAN}/001_bourjault_pen_simple"]),
    ("aplan-pen-complex", [f"{APLAN}/002_bourjault_pen_complex", "--plans", "4"]),
    ("aplan-pen-step", [PEN_STEP, "--plans", "2"]),
    ("aplan-mold", [f"{APLAN}/004_shear_mold", "--plans", "3"]),
    ("aplan-pump", [f"{APLAN}/005_centrifugal_pump", "--replace", "1_001"]),
    ("bad-plans", ["examples/satellite.yaml", "--plans", "-1"]),
    ("bad-out", ["examples/satellite.yaml", "--out-txt"]),
    ("bad-samples", ["examples/parts/rectangle.yaml", "--samples", "0"]),
    ("bad-seed", ["examples/parts/rectangle.yaml", "--seed", "-1"]),
    ("part-replace", ["examples/parts/rectangle.yaml", "--replace", "A"]),
    ("part-accuracy", ["examples/parts/rectangle.yaml", "--accuracy", "0.1"]),
    ("bad-accuracy", ["examples/satellite.yaml", "--accuracy", "0.1"]),
    ("bad-replace", ["examples/satellite.yaml", "--replace", "Q"]),
    ("bad-max-nodes", ["examples/satellite.yaml", "--max-nodes", "0"]),
    ("missing", ["examples/none.yaml"]),
]

#: The feeder page's design time, in its table and its JSON.
_SECONDS = re.compile(r"(\d+\.\d+)(\s*s\b)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--src", type=Path, help="The src/ folder to run (default: PYTHONPATH).")
    parser.add_argument("--only", help="Run only the runs whose name contains this text.")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    if args.src is not None:
        env["PYTHONPATH"] = str(args.src.resolve())
    with tempfile.TemporaryDirectory(prefix="hyperarc-report-snapshot-") as scratch:
        for k, (name, argv) in enumerate(RUNS):
            if args.only and args.only not in name:
                continue
            page = args.out / f"{k:02d}-{name}.html"
            target = f"{scratch}/page.txt" if "--out-txt" in argv else str(page)
            argv = [a for a in argv if a != "--out-txt"]
            command = [sys.executable, "-m", "hyperarc", "report", *argv, "--out", target]
            done = subprocess.run(
                command, cwd=ROOT, env=env, capture_output=True, text=True, check=False
            )
            shown = [
                "$ hyperarc report " + " ".join([*argv, "--out", f"NN-{name}.html"]),
                f"exit {done.returncode}",
                "--- stdout",
                done.stdout.replace(str(page), f"NN-{name}.html").rstrip(),
                "--- stderr",
                done.stderr.replace(scratch, "SCRATCH").rstrip(),
            ]
            (args.out / f"{k:02d}-{name}.txt").write_text("\n".join(shown) + "\n")
            if page.exists():
                page.write_text(_SECONDS.sub(r"#.###\2", page.read_text()))
            print(f"{name}: exit {done.returncode}", file=sys.stderr)


if __name__ == "__main__":
    main()
