"""STEP tessellation: triangles per solid and chord error relative to each solid's size,
this checkout against a reference checkout, in the same command (issue 18 item 1).

For each model, every solid (part) is read with the defaults (`read_bodies`, a fresh process
per side, CPU seconds of the whole read: the conversion process included). Its chord error is
the largest distance from its triangles' centroids (where a flat triangle is farthest from a
curved surface) to a reference mesh of the same solid made by this checkout at a deflection of
1e-5 of each solid's size, divided by the solid's diagonal. Columns: solids, triangles in all,
the fewest / most triangles of a solid, the worst relative chord error of any solid and of
the smallest solid, CPU seconds. (CAx-IF DM1 is left out: its reference mesh at 1e-5 does not
finish within the conversion's 300 s.)

    git worktree add /tmp/cad-ref main
    .venv/bin/python benchmarks/cad_deflection.py --reference /tmp/cad-ref [MODEL ...]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
CORPUS = REPO / "tests" / "cad" / "corpus"
DATA = REPO.parent / "shared" / "data" / "aplan-benchmark"
MODELS = {
    "scale spread": CORPUS / "synthetic_scale_spread" / "scale_spread.step",
    "multi solid": CORPUS / "synthetic_multi_solid" / "multi_solid.step",
    "as1": CORPUS / "as1_oc_214" / "as1-oc-214.stp",
    "box sides": CORPUS / "box_sides" / "box_sides.STEP",
    "pen simple": CORPUS / "bourjault_pen_simple" / "asm_bourjault_ballpoint.stp",
    "shear mold": DATA / "004_shear_mold" / "asm_shear_mold.step",
}

_CHILD = r"""
import json, resource, sys, warnings
import numpy as np
warnings.simplefilter("ignore")
from hyperarc.cad.bodies import read_bodies
path, out, deflection = sys.argv[1], sys.argv[2], sys.argv[3]
extra = {} if deflection == "default" else {"deflection": float(deflection)}
bodies = read_bodies(path, **extra)
usage = resource.getrusage(resource.RUSAGE_SELF)
children = resource.getrusage(resource.RUSAGE_CHILDREN)
cpu = usage.ru_utime + usage.ru_stime + children.ru_utime + children.ru_stime
np.savez(out, **{f"v{k}": b.mesh.vertices for k, b in enumerate(bodies)},
         **{f"f{k}": b.mesh.faces for k, b in enumerate(bodies)})
print(json.dumps({"names": [b.name for b in bodies], "cpu": cpu}))
"""


def read(src: Path, path: Path, out: Path, deflection: str) -> dict:
    env = dict(os.environ, PYTHONPATH=str(src))
    done = subprocess.run(
        [sys.executable, "-c", _CHILD, str(path), str(out), deflection],
        capture_output=True,
        text=True,
        env=env,
        timeout=1800,
        check=False,
    )
    if done.returncode != 0:
        raise RuntimeError(done.stderr.strip().splitlines()[-1] if done.stderr else "failed")
    result: dict = json.loads(done.stdout.strip().splitlines()[-1])
    return result


def surface_distance(mesh, points):
    """Distance from each point to `mesh`'s surface, exactly: the distance to the nearest
    vertex bounds it, and only triangles whose centroid lies within that bound plus the
    triangle's own radius can come closer (point-triangle distances on those)."""
    import numpy as np
    from scipy.spatial import cKDTree
    from trimesh.triangles import closest_point

    triangles = mesh.triangles
    centres = triangles.mean(axis=1)
    radius = np.linalg.norm(triangles - centres[:, None, :], axis=2).max(axis=1)
    bound, _ = cKDTree(mesh.vertices).query(points)
    tree = cKDTree(centres)
    best = bound.copy()
    for k, point in enumerate(points):
        near = np.asarray(tree.query_ball_point(point, bound[k] + radius.max()), dtype=int)
        near = near[np.linalg.norm(centres[near] - point, axis=1) <= bound[k] + radius[near]]
        if len(near):
            found = closest_point(triangles[near], np.repeat(point[None], len(near), axis=0))
            best[k] = min(best[k], float(np.linalg.norm(found - point, axis=1).min()))
    return best


def errors(names: list[str], meshes: Path, fine_names: list[str], fine: Path) -> list[tuple]:
    """(name, triangles, diagonal, relative chord error) per solid."""
    import numpy as np
    import trimesh

    have, ref = np.load(meshes), np.load(fine)
    index = {n: k for k, n in enumerate(fine_names)}
    rows = []
    for k, name in enumerate(names):
        mesh = trimesh.Trimesh(have[f"v{k}"], have[f"f{k}"], process=False)
        diagonal = float(np.linalg.norm(mesh.extents))
        j = index.get(name)
        error = float("nan")
        if j is not None:
            exact = trimesh.Trimesh(ref[f"v{j}"], ref[f"f{j}"], process=False)
            points = mesh.triangles_center
            if len(points) > 2000:
                points = points[:: len(points) // 2000 + 1]
            error = float(surface_distance(exact, points).max()) / diagonal
        rows.append((name, len(mesh.faces), diagonal, error))
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--reference", type=Path, default=Path("/tmp/cad-ref"))
    parser.add_argument("models", nargs="*", help=f"some of: {', '.join(MODELS)}")
    args = parser.parse_args()
    if not (args.reference / "src" / "hyperarc").is_dir():
        sys.exit(f"{args.reference}: expected a checkout of the repository (git worktree add)")
    chosen = {k: v for k, v in MODELS.items() if not args.models or k in args.models}
    header = (
        f"{'model':<12} {'side':<9} {'solids':>6} {'triangles':>9} {'min':>6} {'max':>6} "
        f"{'worst err':>9} {'smallest err':>12} {'cpu s':>6}"
    )
    print("chord error: largest centroid distance to a 1e-5 mesh, over the solid's diagonal")
    print(header)
    print("-" * len(header))
    with tempfile.TemporaryDirectory() as scratch:
        for label, path in chosen.items():
            fine_file = Path(scratch) / "fine.npz"
            fine = read(REPO / "src", path, fine_file, "1e-5")
            for side, src in (("reference", args.reference / "src"), ("this", REPO / "src")):
                out = Path(scratch) / f"{side}.npz"
                got = read(src, path, out, "default")
                rows = errors(got["names"], out, fine["names"], fine_file)
                counts = [r[1] for r in rows]
                smallest = min(rows, key=lambda r: r[2])
                print(
                    f"{label:<12} {side:<9} {len(rows):>6} {sum(counts):>9} {min(counts):>6} "
                    f"{max(counts):>6} {max(r[3] for r in rows):>9.2e} {smallest[3]:>12.2e} "
                    f"{got['cpu']:>6.2f}"
                )


if __name__ == "__main__":
    main()
