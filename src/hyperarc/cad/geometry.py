"""Contacts and directional blocking computed from meshes (seed section II).

The seed separates two analyses. *Local* analysis looks at incremental motion at the contacts:
a part may start to move along d only if d does not push into a neighbour, which the contact
normals decide (`contact_geometry`). *Global* analysis follows the whole trajectory: part i is
blocked by part j along d when i, translated along d to infinity, sweeps through j
(`blocking`).

The global test is exact for translations to infinity and needs first hits only. On a line
parallel to d, i's sweep meets j exactly when some point of j lies ahead of some point of i,
that is when j's farthest point along d is ahead of i's nearest point. So for each pair of
opposite directions we cast one grid of rays each way (Embree through trimesh) and keep, per
body and per line, its nearest and farthest hit (its depth envelopes). Comparing envelopes
answers every ordered pair at once, and both opposite directions from the same two grids.

Tolerance rules (``length`` = relative tolerance x the diagonal of the model's bounding box):

* penetration: on a line, j counts as ahead of i only if by more than ``length``, so faces that
  touch across d (j resting behind i) are not a collision;
* width: the lines where j is ahead must contain a disc of radius ``length`` across d, so a
  sliding contact along d and the thin slivers where two tessellations of one curved surface
  cross are not a collision. Regions that are thin on the coarse grid are re-cast on a grid
  finer than the tolerance before they are decided.

Both grids are cast in tiles, only where needed: a body's coarse lines where a partner's
shadow overlaps its own, a fine grid's lines at the coarse candidates first (a disc found
there is one on the whole grid; otherwise the rest is cast). A line's rays are the same
whichever tiles are cast, so the verdicts are those of casting every line.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from hyperarc.cad.bodies import Body
from hyperarc.model.directions import DirectionSet

DEFAULT_TOLERANCE = 5e-4
DEFAULT_RESOLUTION = 400
# A refined region is never cast with more rays than this; past it the pitch grows.
MAX_REFINED_RAYS = 400_000
# A family's shared grid casts at most about this many lines over all bodies' shadows.
MAX_COARSE_LINES = 1_000_000
# A body whose shadow spans fewer shared-grid lines than this is decided on a grid of its own.
MIN_LINES_ACROSS = 8
# Ray scenes kept alive at once (each is a native Embree object).
MAX_SCENES = 256


def model_size(bodies: Sequence[Body]) -> float:
    """The diagonal of the bounding box of all bodies: the unit of the relative tolerance.

    Parameters
    ----------
    bodies : sequence of Body
        The model's bodies.

    Returns
    -------
    float
        In file units.

    Examples
    --------
    >>> import trimesh
    >>> bodies = [Body("base", trimesh.creation.box(extents=(4, 4, 1))),
    ...           Body("lid", trimesh.creation.box(extents=(2, 2, 1)).apply_translation((0, 0, 1)))]
    >>> model_size(bodies)  # the box from (-2, -2, -0.5) to (2, 2, 1.5)
    6.0
    """
    lo = np.min([b.mesh.bounds[0] for b in bodies], axis=0)
    hi = np.max([b.mesh.bounds[1] for b in bodies], axis=0)
    return float(np.linalg.norm(hi - lo))


def _basis(d: np.ndarray) -> np.ndarray:
    """Rows e1, e2, d: an orthonormal frame whose third axis is the motion direction."""
    helper = np.eye(3)[int(np.argmin(np.abs(d)))]
    e1 = np.cross(d, helper)
    e1 /= np.linalg.norm(e1)
    return np.array([e1, np.cross(d, e1), d])


_DEVICE: list[object] = []


def _embree_device() -> object:
    """The one Embree device every scene shares.

    Without one, embreex makes a device per scene, each with its own thread pool and
    memory maps; at about 500 bodies the process runs out of them and dies (issue 24, T1).
    """
    if not _DEVICE:
        from embreex import rtcore

        _DEVICE.append(rtcore.EmbreeDevice())
    return _DEVICE[0]


class _FirstHits:
    """Distance to the first hit of each ray on one mesh: Embree when present, else trimesh.

    Embree works in float32, so vertices are shifted to the mesh's corner and scaled to a unit
    box first (as trimesh does); distances are scaled back.
    """

    def __init__(self, mesh: object) -> None:
        vertices = np.asarray(mesh.vertices, dtype=np.float64)  # type: ignore[attr-defined]
        self.origin = vertices.min(axis=0)
        self.scale = 1.0 / max(float(np.ptp(vertices, axis=0).max()), 1e-300)
        try:
            from embreex import rtcore_scene
            from embreex.mesh_construction import TriangleMesh
        except ImportError:
            from trimesh.ray.ray_triangle import RayMeshIntersector

            self.scene = None
            self.slow = RayMeshIntersector(mesh)
            return
        self.scene = rtcore_scene.EmbreeScene(_embree_device())
        TriangleMesh(
            scene=self.scene,
            vertices=((vertices - self.origin) * self.scale).astype(np.float32),
            indices=np.asarray(mesh.faces, dtype=np.int32),  # type: ignore[attr-defined]
        )

    def distances(self, origins: np.ndarray, direction: np.ndarray) -> np.ndarray:
        """Ray parameter of the first hit along `direction` (unit) from each origin; inf: none."""
        return self.first_hits(origins, np.broadcast_to(direction, origins.shape))[0]

    def first_hits(
        self, origins: np.ndarray, rays: np.ndarray, reach: float | np.ndarray | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Distance to the first hit of each ray (unit directions) and the face hit (-1: none).

        With `reach` (one length, or one per ray), a hit farther than it counts as none: the
        nearer hits are the same, with the same distances, and Embree stops searching there
        (its ``tfar``), which skips most of the scene for short rays."""
        if not len(origins):
            return np.zeros(0), np.zeros(0, dtype=int)
        if self.scene is None:
            locations, index, faces = self.slow.intersects_location(
                origins, rays, multiple_hits=False
            )
            out = np.full(len(origins), np.inf)
            face = np.full(len(origins), -1)
            out[index] = np.einsum("ij,ij->i", locations - origins[index], rays[index])
            face[index] = faces
            return _within(out, face, reach)
        scaled = ((origins - self.origin) * self.scale).astype(np.float32)
        directions = np.ascontiguousarray(rays, dtype=np.float32)
        if reach is None:
            result = self.scene.run(scaled, directions, output=1)
        else:
            # A little beyond `reach` in float32: every hit within it in float64 is found;
            # `_within` then drops the ones past it, so the answer does not depend on this.
            limit = np.broadcast_to(np.maximum(reach, 0.0) * self.scale * (1 + 1e-5), len(scaled))
            dists = np.ascontiguousarray(limit, dtype=np.float32)
            result = self.scene.run(scaled, directions, dists=dists, output=1)
        out = np.asarray(result["tfar"], dtype=np.float64) / self.scale
        missed = np.asarray(result["geomID"]) < 0
        out[missed] = np.inf
        face = np.asarray(result["primID"], dtype=int)
        face[missed] = -1
        return _within(out, face, reach)


def _within(
    out: np.ndarray, face: np.ndarray, reach: float | np.ndarray | None
) -> tuple[np.ndarray, np.ndarray]:
    """The hits no farther than `reach` (the others as none: inf, face -1)."""
    if reach is not None:
        far = out > reach
        out[far] = np.inf
        face[far] = -1
    return out, face


class ScenePool:
    """Ray scenes of a list of meshes, built on first use, at most `MAX_SCENES` alive.

    One native Embree object per body past a few hundred is what crashed imports of large
    models (issue 24, T1); the least recently used scene is released first.

    Parameters
    ----------
    meshes : sequence of trimesh.Trimesh
        The meshes, by index; ``pool(k)`` is the scene of mesh k.

    Examples
    --------
    >>> import trimesh
    >>> pool = ScenePool([trimesh.creation.box(), trimesh.creation.icosphere()])
    >>> pool(0) is pool(0), pool(0) is pool(1)  # built once, kept
    (True, False)
    """

    def __init__(self, meshes: Sequence[object]) -> None:
        self.meshes = meshes
        # By the mesh's identity (the entry holds the mesh, so the id stays its own): pools
        # `over` other lists of the same meshes share the scenes.
        self._scenes: dict[int, tuple[object, _FirstHits]] = {}

    def __call__(self, k: int) -> _FirstHits:
        mesh = self.meshes[k]
        found = self._scenes.pop(id(mesh), None)
        if found is None:
            if len(self._scenes) >= MAX_SCENES:
                self._scenes.pop(next(iter(self._scenes)))
            found = (mesh, _FirstHits(mesh))
        self._scenes[id(mesh)] = found  # most recently used last
        return found[1]

    def over(self, meshes: Sequence[object]) -> ScenePool:
        """A pool of `meshes` sharing this one's scenes: a mesh in both is built once (every
        direction of the blocking, every step of a replay)."""
        pool = ScenePool(meshes)
        pool._scenes = self._scenes
        return pool


class _Envelopes:
    """Nearest and farthest hits of each body along the lines of one direction family."""

    def __init__(
        self,
        bodies: Sequence[Body],
        direction: np.ndarray,
        length: float,
        scenes: ScenePool | None = None,
    ) -> None:
        self.frame = _basis(direction)
        self.bodies = bodies
        meshes = [b.mesh for b in bodies]
        self.caster = ScenePool(meshes) if scenes is None else scenes.over(meshes)
        projected = [np.asarray(b.mesh.vertices) @ self.frame.T for b in bodies]
        self.lo = np.array([p.min(axis=0) for p in projected])  # per body: u, v, depth
        self.hi = np.array([p.max(axis=0) for p in projected])
        self.depth_lo = float(self.lo[:, 2].min())
        self.depth_hi = float(self.hi[:, 2].max())
        self.lengths = body_lengths(bodies, length)
        self.rays = 0

    def pair_length(self, i: int, j: int) -> float:
        """The tolerance between bodies i and j: the smaller of the two bodies' own."""
        return float(min(self.lengths[i], self.lengths[j]))

    def cast_lines(self, k: int, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Body k's nearest and farthest depth on the lines (u[n], v[n]); a line's rays do
        not depend on the others cast with it."""
        return self.cast_near(k, u, v), self.cast_far(k, u, v)

    def _ends(self, k: int) -> tuple[float, float]:
        # Rays start just outside the body along the lines.
        margin = 0.01 * (self.hi[k, 2] - self.lo[k, 2]) + 1e-9 * (self.depth_hi - self.depth_lo)
        return self.lo[k, 2] - margin, self.hi[k, 2] + margin

    def cast_near(self, k: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Body k's nearest depth on the lines (u[n], v[n]) (inf: no hit): one ray each."""
        flat = u[:, None] * self.frame[0] + v[:, None] * self.frame[1]
        start = self._ends(k)[0]
        d = self.frame[2]
        self.rays += len(flat)
        return start + self.caster(k).distances(flat + start * d, d)

    def cast_far(self, k: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Body k's farthest depth on the lines (u[n], v[n]) (-inf: no hit): one ray each."""
        flat = u[:, None] * self.frame[0] + v[:, None] * self.frame[1]
        stop = self._ends(k)[1]
        d = self.frame[2]
        self.rays += len(flat)
        return stop - self.caster(k).distances(flat + stop * d, -d)

    def ahead_lines(
        self, i: int, j: int, u: np.ndarray, v: np.ndarray, tol: float, slide: bool
    ) -> np.ndarray:
        """`_ahead` on the lines (u[n], v[n]) for the pair (i, j), casting only the rays it
        reads: without `slide` that is i's nearest hit, and j's farthest only on the lines
        where i was hit (elsewhere j cannot be ahead of i)."""
        if slide:
            near_i, far_i = self.cast_lines(i, u, v)
            near_j, far_j = self.cast_lines(j, u, v)
            return _ahead(near_i, far_i, near_j, far_j, tol, slide)
        near_i = self.cast_near(i, u, v)
        hit = np.isfinite(near_i)
        far_j = np.full(len(near_i), -np.inf)
        far_j[hit] = self.cast_far(j, u[hit], v[hit])
        return _ahead(near_i, near_i, far_j, far_j, tol, slide)


def body_lengths(bodies: Sequence[Body], length: float) -> np.ndarray:
    """Each body's tolerance: `length`, but never more than the same fraction of its own size.

    `length` is a fraction of the whole model's diagonal; a pin a thousandth of the model's
    size would vanish under it (issue 24, S1), so a small body gets that fraction of its own
    diagonal. An absolute floor keeps it above the rounding of the coordinates' magnitude.

    Parameters
    ----------
    bodies : sequence of Body
        The model's bodies.
    length : float
        The model's tolerance (file units).

    Returns
    -------
    numpy.ndarray
        One tolerance per body.

    Examples
    --------
    A pin a hundredth of the model's size gets a hundredth of the tolerance:

    >>> import trimesh
    >>> bodies = [Body("block", trimesh.creation.box(extents=(10, 10, 10))),
    ...           Body("pin", trimesh.creation.box(extents=(0.1, 0.1, 0.1)))]
    >>> (body_lengths(bodies, 0.01) / 0.01).round(4).tolist()
    [1.0, 0.01]
    """
    size = model_size(bodies)
    diagonals = np.array([float(np.linalg.norm(b.mesh.extents)) for b in bodies])
    magnitude = max(float(np.abs(b.mesh.bounds).max()) for b in bodies)
    floor = 64 * np.finfo(np.float64).eps * magnitude
    relative = length / size if size > 0 else 0.0
    return np.maximum(np.minimum(length, relative * diagonals), floor)


def _axis_grid(lo: float, hi: float, pitch: float, phase: float) -> np.ndarray:
    """Line positions of pitch `pitch` covering [lo, hi], shifted off round coordinates."""
    count = int(np.floor((hi - lo) / pitch)) + 2
    return lo + (np.arange(count) + phase) * pitch


# An irrational shift keeps grid lines off the round coordinates CAD faces sit on.
_PHASE = 0.5 - (np.sqrt(5) - 2) / 4


def blocking(
    bodies: Sequence[Body],
    directions: DirectionSet,
    length: float,
    *,
    resolution: int = DEFAULT_RESOLUTION,
    progress: Callable[[int], None] | None = None,
    sliding: Mapping[int, frozenset[tuple[int, int]]] | None = None,
    scenes: ScenePool | None = None,
) -> tuple[frozenset[tuple[int, int, int]], int]:
    """Global blocking: ``(d, i, j)`` for "body i hits body j translating along d".

    Returns the triples and the number of rays cast. `length` is the absolute tolerance
    (module docstring; small bodies get a smaller one, `body_lengths`); `resolution` the
    number of coarse lines across the model; `progress(k)` is called after the k-th pair of
    opposite directions is swept. `sliding[d]` lists the pairs (i, j) that overlap at the
    start (interference) and along d are locally free: lines where they already overlap do
    not block i along d (nor j along the opposite direction). `scenes`: the bodies' ray
    scenes, if the caller has them (built once for every direction either way).

    Parameters
    ----------
    bodies : sequence of Body
        The model's bodies.
    directions : DirectionSet
        The directions swept.
    length : float
        The tolerance (file units).
    resolution : int, optional
        Coarse ray lines across the model.
    progress : callable, optional
        ``progress(k)`` after the k-th pair of opposite directions.
    sliding : dict, optional
        Direction index -> the overlapping pairs (i, j) locally free along it.
    scenes : ScenePool, optional
        The bodies' ray scenes.

    Returns
    -------
    triples : frozenset of (int, int, int)
        ``(d, i, j)``: body i hits body j moving along direction d.
    rays : int
        Rays cast.

    Examples
    --------
    A peg standing in a cup (a floor and four walls):

    >>> import trimesh
    >>> from hyperarc.model.directions import AXES
    >>> def box(extents, centre):
    ...     return trimesh.creation.box(extents=extents).apply_translation(centre)
    >>> walls = [box((3, 1, 2), (0, 1, 1.5)), box((3, 1, 2), (0, -1, 1.5)),
    ...          box((1, 1, 2), (1, 0, 1.5)), box((1, 1, 2), (-1, 0, 1.5))]
    >>> cup = Body("cup", trimesh.util.concatenate([box((3, 3, 1), (0, 0, 0)), *walls]))
    >>> peg = Body("peg", box((1, 1, 2), (0, 0, 1.5)))
    >>> triples, rays = blocking([cup, peg], AXES, 1e-3)
    >>> [AXES.names[d] for d, i, j in sorted(triples) if i == 1]  # the peg leaves only up
    ['+x', '-x', '+y', '-y', '-z']
    """
    found: set[tuple[int, int, int]] = set()
    rays = 0
    families = directions.representatives()
    sliding = sliding or {}
    scenes = scenes or ScenePool([b.mesh for b in bodies])
    for done, d in enumerate(families, 1):
        vector = np.asarray(directions.directions[d].vector, dtype=float)
        back = directions.opposite[d]
        env = _Envelopes(bodies, vector, length, scenes)
        slides = set(sliding.get(d, frozenset())) | {
            (j, i) for i, j in sliding.get(back, frozenset())
        }
        for i, j in _blocked_pairs(env, resolution, slides=frozenset(slides)):
            found.add((d, i, j))
            found.add((back, j, i))
        rays += env.rays
        if progress:
            progress(done)
    return frozenset(found), rays


def _coarse_grid(env: _Envelopes, resolution: int) -> tuple[np.ndarray, np.ndarray, float]:
    """The shared coarse grid of one family: `resolution` lines across the projected model,
    coarser when the bodies' shadows together would need more than `MAX_COARSE_LINES`."""
    lo, hi = env.lo, env.hi
    extent = max(float(hi[:, 0].max() - lo[:, 0].min()), float(hi[:, 1].max() - lo[:, 1].min()))
    shadows = float(np.sum((hi[:, 0] - lo[:, 0]) * (hi[:, 1] - lo[:, 1])))
    pitch = max(extent / resolution, float(np.sqrt(shadows / MAX_COARSE_LINES)), 1e-300)
    gu = _axis_grid(float(lo[:, 0].min()), float(hi[:, 0].max()), pitch, _PHASE)
    gv = _axis_grid(float(lo[:, 1].min()), float(hi[:, 1].max()), pitch, _PHASE)
    return gu, gv, pitch


def _candidate_pairs(
    env: _Envelopes, movers: Sequence[int], obstacles: Sequence[int]
) -> Iterable[tuple[int, int]]:
    """Ordered pairs whose shadows across the direction overlap by more than their tolerance
    and where the obstacle reaches ahead of the mover (one numpy row per mover)."""
    lo, hi, lengths = env.lo, env.hi, env.lengths
    others = np.asarray(obstacles, dtype=int)
    for i in movers:
        tol = np.minimum(lengths[i], lengths[others])
        wide_u = np.minimum(hi[i, 0], hi[others, 0]) - np.maximum(lo[i, 0], lo[others, 0])
        wide_v = np.minimum(hi[i, 1], hi[others, 1]) - np.maximum(lo[i, 1], lo[others, 1])
        ahead = hi[others, 2] - lo[i, 2]
        keep = (others != i) & (wide_u > tol) & (wide_v > tol) & (ahead > tol)
        for j in others[keep]:
            yield int(i), int(j)


def _blocked_pairs(
    env: _Envelopes,
    resolution: int,
    movers: Iterable[int] | None = None,
    obstacles: Iterable[int] | None = None,
    *,
    slides: frozenset[tuple[int, int]] = frozenset(),
) -> Iterable[tuple[int, int]]:
    """Ordered pairs (i, j) with i blocked by j along the family's direction.

    `movers` and `obstacles` restrict the pairs tried (default: all bodies); `slides` are
    the overlapping pairs whose initial overlap is ignored (`blocking`).
    """
    gu, gv, pitch = _coarse_grid(env, resolution)
    count = len(env.bodies)
    movers = list(range(count)) if movers is None else list(movers)
    obstacles = list(range(count)) if obstacles is None else list(obstacles)
    coarse = _CoarseDepths(env, gu, gv)
    for i, j in _candidate_pairs(env, movers, obstacles):
        tol = env.pair_length(i, j)
        slide = (i, j) in slides
        span = min(_shadow_span(env, i), _shadow_span(env, j))
        if span < MIN_LINES_ACROSS * pitch:
            # A body the shared grid sees with a few lines only: its own, finer grid.
            if _small_pair_blocked(env, i, j, tol, slide):
                yield i, j
            continue
        wi, wj = coarse.window(i), coarse.window(j)
        u0, u1 = max(wi[0], wj[0]), min(wi[1], wj[1])
        v0, v1 = max(wi[2], wj[2]), min(wi[3], wj[3])
        if u0 >= u1 or v0 >= v1:
            continue
        near_i, far_i = coarse.depths(i, u0, u1, v0, v1)
        near_j, far_j = coarse.depths(j, u0, u1, v0, v1)
        candidate = _ahead(near_i, far_i, near_j, far_j, tol, slide)
        if not candidate.any():
            continue
        if _holds_disc(candidate, pitch, tol) or _refined(
            env, i, j, candidate, gu[u0:u1], gv[v0:v1], pitch, tol, slide
        ):
            yield i, j


# The coarse grid is cast in square tiles of this many lines a side, only where asked.
TILE_LINES = 16


class _CoarseDepths:
    """Each body's nearest and farthest depths on a family's shared coarse grid, cast tile
    by tile on first need: a pair only needs the lines where both shadows lie, and a large
    body next to small ones would otherwise cast its whole shadow. A line's rays (origin,
    direction) are the same whichever tiles are cast, so the depths are too."""

    def __init__(self, env: _Envelopes, gu: np.ndarray, gv: np.ndarray) -> None:
        self.env, self.gu, self.gv = env, gu, gv
        self._windows: dict[int, tuple[int, int, int, int]] = {}
        self._near: dict[int, np.ndarray] = {}
        self._far: dict[int, np.ndarray] = {}
        self._cast: dict[int, np.ndarray] = {}  # per body: which tiles are cast

    def window(self, k: int) -> tuple[int, int, int, int]:
        """Body k's shadow on the grid: line indices u0, u1, v0, v1 (ends excluded)."""
        if k not in self._windows:
            lo, hi = self.env.lo, self.env.hi
            iu = np.searchsorted(self.gu, [lo[k, 0], hi[k, 0]])
            iv = np.searchsorted(self.gv, [lo[k, 1], hi[k, 1]])
            self._windows[k] = (int(iu[0]), int(iu[1]), int(iv[0]), int(iv[1]))
            shape = (int(iu[1] - iu[0]), int(iv[1] - iv[0]))
            self._near[k] = np.full(shape, np.inf)
            self._far[k] = np.full(shape, -np.inf)
            tiles = (-(-shape[0] // TILE_LINES), -(-shape[1] // TILE_LINES))
            self._cast[k] = np.zeros(tiles, dtype=bool)
        return self._windows[k]

    def depths(self, k: int, u0: int, u1: int, v0: int, v1: int) -> tuple[np.ndarray, np.ndarray]:
        """Body k's depths on the grid lines [u0, u1) x [v0, v1), inside its window."""
        w = self.window(k)
        a0, a1, b0, b1 = u0 - w[0], u1 - w[0], v0 - w[2], v1 - w[2]
        done = self._cast[k]
        tu = slice(a0 // TILE_LINES, -(-a1 // TILE_LINES))
        tv = slice(b0 // TILE_LINES, -(-b1 // TILE_LINES))
        missing = np.argwhere(~done[tu, tv]) + np.array([tu.start, tv.start])
        if len(missing):
            self._cast_tiles(k, missing)
            done[tu, tv] = True
        return self._near[k][a0:a1, b0:b1], self._far[k][a0:a1, b0:b1]

    def _cast_tiles(self, k: int, tiles: np.ndarray) -> None:
        """Cast the lines of `tiles` (rows: tile indices) of body k in one call."""
        w = self.window(k)
        near, far = self._near[k], self._far[k]
        ru, rv = _tile_lines(tiles, TILE_LINES, near.shape)
        near[ru, rv], far[ru, rv] = self.env.cast_lines(k, self.gu[w[0] + ru], self.gv[w[2] + rv])


def _tile_lines(
    tiles: np.ndarray, side: int, shape: tuple[int, ...]
) -> tuple[np.ndarray, np.ndarray]:
    """Row and column indices of the grid lines in `tiles` (rows: tile indices) of `side`
    lines a side, on a grid of `shape` (the last tiles cut short)."""
    su, sv = min(side, shape[0]), min(side, shape[1])
    rows = (tiles[:, :1] * side + np.repeat(np.arange(su), sv)).ravel()
    cols = (tiles[:, 1:] * side + np.tile(np.arange(sv), su)).ravel()
    inside = (rows < shape[0]) & (cols < shape[1])
    return rows[inside], cols[inside]


def _holds_disc(candidate: np.ndarray, pitch: float, tol: float) -> bool:
    """Whether the lines of `candidate` (pitch apart) surely hold a disc of radius `tol`.

    The inscribed radius on the grid is at least (edt - 1) pitches. A region that is all
    lines and wide enough needs no distance transform (the common case of a wall ahead).
    """
    lines = int(np.ceil(tol / pitch)) + 1
    if min(candidate.shape) > 2 * lines + 1 and candidate.all():
        return True
    return _reaches(candidate, lambda radius: (radius - 1.0) * pitch >= tol)


# Past this many lines of reach, `_reaches` takes the distance transform instead.
MAX_REACH_LINES = 8


def _reaches(region: np.ndarray, far: Callable[[np.ndarray], np.ndarray]) -> bool:
    """Whether ``far(r)`` holds for the largest r such that a line of `region` is r lines
    or more from every line outside it (the grid's border counts as outside): ``far`` of
    the maximum of the Euclidean distance transform of `region` padded by one line.

    `far` must be non-decreasing in r. Then it holds of that maximum exactly when some line
    has no outside line at an offset o with ``far(|o|)`` false: an erosion of `region` by
    those few offsets, cheaper than the transform when they lie within a few lines. Each
    |o| is the square root of an integer in float64, as the transform computes it, so the
    comparison is the same one.
    """
    reach = next((w for w in range(MAX_REACH_LINES + 1) if far(np.sqrt(float(w * w)))), None)
    if reach is None:
        radius = ndimage.distance_transform_edt(np.pad(region, 1)).max()
        return bool(far(radius))
    if reach == 0:
        return True  # every line, the border's too, is far enough
    # Offsets shorter than `reach` lines across: the ones an outside line may not sit at.
    w = reach - 1
    squares = np.arange(-w, w + 1) ** 2
    near = ~np.asarray(far(np.sqrt(np.add.outer(squares, squares).astype(np.float64))), dtype=bool)
    n, m = region.shape
    # Lines beyond the grid count as outside: one is never nearer than the border line
    # between it and the region, which the transform's padding makes outside.
    padded = np.zeros((n + 2 * w, m + 2 * w), dtype=bool)
    padded[w : w + n, w : w + m] = region
    kept = region.copy()
    for a, b in np.argwhere(near).tolist():
        if a != w or b != w:
            kept &= padded[a : a + n, b : b + m]
    return bool(kept.any())


def _ahead(
    near_i: np.ndarray,
    far_i: np.ndarray,
    near_j: np.ndarray,
    far_j: np.ndarray,
    tol: float,
    slide: bool,
) -> np.ndarray:
    """Lines on which j reaches more than `tol` ahead of i's nearest point; with `slide`,
    not the lines on which the two already overlap by more than `tol`."""
    ahead = far_j - near_i
    candidate = np.isfinite(ahead) & (ahead > tol)
    if slide:
        overlap = np.minimum(far_i, far_j) - np.maximum(near_i, near_j)
        candidate &= ~(np.isfinite(overlap) & (overlap > tol))
    return candidate


def _shadow_span(env: _Envelopes, k: int) -> float:
    """The longer side of body k's shadow across the direction."""
    return float(max(env.hi[k, 0] - env.lo[k, 0], env.hi[k, 1] - env.lo[k, 1]))


def _small_pair_blocked(env: _Envelopes, i: int, j: int, tol: float, slide: bool) -> bool:
    """Decide a pair on a grid of its own over the overlap of the two shadows."""
    lo, hi = env.lo, env.hi
    u_lo, u_hi = max(lo[i, 0], lo[j, 0]), min(hi[i, 0], hi[j, 0])
    v_lo, v_hi = max(lo[i, 1], lo[j, 1]), min(hi[i, 1], hi[j, 1])
    pitch = min(_shadow_span(env, i), _shadow_span(env, j)) / (2 * MIN_LINES_ACROSS)
    pitch = max(pitch, float(np.sqrt((u_hi - u_lo) * (v_hi - v_lo) / MAX_REFINED_RAYS)))
    fu = _axis_grid(u_lo - pitch, u_hi, pitch, _PHASE)
    fv = _axis_grid(v_lo - pitch, v_hi, pitch, _PHASE)
    lines_u, lines_v = np.repeat(fu, len(fv)), np.tile(fv, len(fu))  # the grid, row by row
    candidate = env.ahead_lines(i, j, lines_u, lines_v, tol, slide).reshape(len(fu), len(fv))
    if not candidate.any():
        return False
    return _holds_disc(candidate, pitch, tol) or _refined(
        env, i, j, candidate, fu, fv, pitch, tol, slide
    )


@dataclass(frozen=True)
class SweepCheck:
    """One side swept along one direction against the parts of the other side.

    Parameters
    ----------
    direction : str
        The direction's name.
    hits : tuple of str
        The parts of the other side the sweep passes through (none: `clear`).

    Examples
    --------
    >>> SweepCheck("+z", ()).clear, SweepCheck("-z", ("cup",)).clear
    (True, False)
    """

    direction: str
    hits: tuple[str, ...]

    @property
    def clear(self) -> bool:
        return not self.hits


def sweep_check(
    moving: Sequence[Body],
    base: Sequence[Body],
    directions: DirectionSet,
    direction: int,
    length: float,
    *,
    resolution: int = DEFAULT_RESOLUTION,
    sliding: Iterable[int] = (),
    scenes: ScenePool | None = None,
) -> SweepCheck:
    """Sweep the moving side (as one rigid body) along `direction` to infinity; which base
    parts does it pass through? Same tolerance rules as `blocking`; `sliding` are the base
    parts (indices) the moving side overlaps and may slide along `direction` from, whose
    initial overlap does not count. `scenes`: a pool whose scenes the base parts' are
    taken from (a replay sweeps the same parts for many steps).

    Parameters
    ----------
    moving : sequence of Body
        The moving side's bodies (swept as one).
    base : sequence of Body
        The other side's bodies.
    directions : DirectionSet
        The product's directions.
    direction : int
        The index of the one swept along.
    length : float
        The tolerance (file units).
    resolution : int, optional
        Coarse ray lines across the model.
    sliding : iterable of int, optional
        Base parts (indices) the moving side may slide from.
    scenes : ScenePool, optional
        The base parts' ray scenes.

    Returns
    -------
    SweepCheck
        The base parts hit.

    Examples
    --------
    A peg standing in a cup (a floor and four walls):

    >>> import trimesh
    >>> from hyperarc.model.directions import AXES
    >>> def box(extents, centre):
    ...     return trimesh.creation.box(extents=extents).apply_translation(centre)
    >>> walls = [box((3, 1, 2), (0, 1, 1.5)), box((3, 1, 2), (0, -1, 1.5)),
    ...          box((1, 1, 2), (1, 0, 1.5)), box((1, 1, 2), (-1, 0, 1.5))]
    >>> cup = Body("cup", trimesh.util.concatenate([box((3, 3, 1), (0, 0, 0)), *walls]))
    >>> peg = Body("peg", box((1, 1, 2), (0, 0, 1.5)))
    >>> sweep_check([peg], [cup], AXES, AXES.index("+z"), 1e-3)
    SweepCheck(direction='+z', hits=())
    >>> sweep_check([peg], [cup], AXES, AXES.index("+x"), 1e-3).hits
    ('cup',)
    """
    import trimesh

    union = Body(
        "moving",
        moving[0].mesh if len(moving) == 1 else trimesh.util.concatenate([b.mesh for b in moving]),
    )
    vector = np.asarray(directions.directions[direction].vector, dtype=float)
    env = _Envelopes([union, *base], vector, length, scenes)
    slides = frozenset((0, 1 + k) for k in sliding)
    pairs = _blocked_pairs(env, resolution, [0], range(1, len(base) + 1), slides=slides)
    hit = sorted(j for _, j in pairs)
    return SweepCheck(directions.directions[direction].name, tuple(base[j - 1].name for j in hit))


def _refined(
    env: _Envelopes,
    i: int,
    j: int,
    candidate: np.ndarray,
    gu: np.ndarray,
    gv: np.ndarray,
    pitch: float,
    length: float,
    slide: bool = False,
) -> bool:
    """Decide a thin coarse region on a grid finer than the tolerance, piece by piece."""
    labels, count = ndimage.label(candidate, structure=np.ones((3, 3)))
    seeds_u, seeds_v = np.nonzero(candidate)
    for piece in ndimage.find_objects(labels)[:count]:
        su, sv = piece
        u_lo, u_hi = gu[su.start] - pitch, gu[su.stop - 1] + pitch
        v_lo, v_hi = gv[sv.start] - pitch, gv[sv.stop - 1] + pitch
        fine = length / 2.5
        area = (u_hi - u_lo) * (v_hi - v_lo)
        fine = max(fine, float(np.sqrt(area / MAX_REFINED_RAYS)))
        fu = _axis_grid(u_lo, u_hi, fine, _PHASE)
        fv = _axis_grid(v_lo, v_hi, fine, _PHASE)
        inside = (seeds_u >= su.start) & (seeds_u < su.stop)
        inside &= (seeds_v >= sv.start) & (seeds_v < sv.stop)
        seeds = (gu[seeds_u[inside]], gv[seeds_v[inside]])
        if _FineRegion(env, i, j, fu, fv, length, slide).holds_disc(seeds, fine):
            return True
    return False


# A refined region is cast in square tiles of this many fine lines a side.
FINE_TILE_LINES = 16


class _FineRegion:
    """The lines of a fine grid fu x fv where j is ahead of i (`_ahead`), cast by tiles.

    Whether the region holds a disc only grows as lines are added (a line not cast counts
    as not ahead), so the tiles at the coarse candidate lines are cast and tried first, and
    the rest only when those do not hold one: the answer is the whole grid's either way.
    """

    def __init__(
        self,
        env: _Envelopes,
        i: int,
        j: int,
        fu: np.ndarray,
        fv: np.ndarray,
        length: float,
        slide: bool,
    ) -> None:
        self.env, self.i, self.j, self.fu, self.fv = env, i, j, fu, fv
        self.length, self.slide = length, slide
        self.region = np.zeros((len(fu), len(fv)), dtype=bool)
        tiles = (-(-len(fu) // FINE_TILE_LINES), -(-len(fv) // FINE_TILE_LINES))
        self.cast = np.zeros(tiles, dtype=bool)

    def holds_disc(self, seeds: tuple[np.ndarray, np.ndarray], fine: float) -> bool:
        """Whether the region holds a disc of radius `length` (lines `fine` apart)."""
        tu = np.clip(np.searchsorted(self.fu, seeds[0]), 0, len(self.fu) - 1) // FINE_TILE_LINES
        tv = np.clip(np.searchsorted(self.fv, seeds[1]), 0, len(self.fv) - 1) // FINE_TILE_LINES
        first = np.unique(np.stack([tu, tv], axis=1), axis=0)
        if len(first) < self.cast.size:
            self._cast_tiles(first)
            if self._disc_in(self._cast_box(first), fine):
                return True
        self._cast_tiles(np.argwhere(~self.cast))
        return self._disc_in((slice(None), slice(None)), fine)

    def _cast_box(self, tiles: np.ndarray) -> tuple[slice, slice]:
        """The fine lines of the bounding box of `tiles`."""
        lo = tiles.min(axis=0) * FINE_TILE_LINES
        hi = (tiles.max(axis=0) + 1) * FINE_TILE_LINES
        return slice(int(lo[0]), int(hi[0])), slice(int(lo[1]), int(hi[1]))

    def _disc_in(self, box: tuple[slice, slice], fine: float) -> bool:
        """The disc test on the lines of `box`, which holds every line cast and ahead:
        outside it all lines count as not ahead, so the padding ring stands for them."""
        region = self.region[box]
        if not region.any():
            return False
        return _reaches(region, lambda radius: radius * fine > self.length)

    def _cast_tiles(self, tiles: np.ndarray) -> None:
        if not len(tiles):
            return
        self.cast[tiles[:, 0], tiles[:, 1]] = True
        ru, rv = _tile_lines(tiles, FINE_TILE_LINES, self.region.shape)
        u, v = self.fu[ru], self.fv[rv]
        self.region[ru, rv] = self.env.ahead_lines(self.i, self.j, u, v, self.length, self.slide)


__all__ = [
    "DEFAULT_RESOLUTION",
    "DEFAULT_TOLERANCE",
    "MAX_COARSE_LINES",
    "MAX_REFINED_RAYS",
    "MAX_SCENES",
    "MIN_LINES_ACROSS",
    "ScenePool",
    "SweepCheck",
    "blocking",
    "body_lengths",
    "model_size",
    "sweep_check",
]
