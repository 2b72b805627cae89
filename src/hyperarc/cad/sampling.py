"""Area-weighted random points on a mesh's surface, the same ones trimesh draws, faster.

The contacts (`hyperarc.cad.contacts`) and the fastener recognition
(`hyperarc.cad.fasteners`) sample every body's surface: up to 40 000 points per body, about
1.4 million on a 35-part motor, where ``trimesh.sample.sample_surface`` spent about 0.5 s of
CPU building a (count, 2, 3) array of edge vectors and summing it over its short axis. Here
the draw is the same (one ``numpy.random.default_rng(seed)`` stream: `count` face picks
against the cumulative face areas, then two uniform numbers per point, folded back into the
triangle when their sum exceeds 1, the usual triangle point picking), and so is every
floating-point operation on each coordinate (``e1 * u + e2 * v + origin``, in that order),
so the points are equal to trimesh's bit for bit (`tests/cad/test_sampling.py` checks it);
only the work is arranged in flat columns.
"""

from __future__ import annotations

import numpy as np


def sample_surface(mesh: object, count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """`count` area-weighted points on `mesh`'s surface and the face of each: equal to
    ``trimesh.sample.sample_surface(mesh, count, seed=seed)`` (module docstring).

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The surface.
    count : int
        How many points.
    seed : int
        The random stream's seed.

    Returns
    -------
    points : numpy.ndarray
        Shape (count, 3).
    faces : numpy.ndarray
        The face each point lies on, shape (count,).

    Examples
    --------
    >>> import trimesh
    >>> box = trimesh.creation.box(extents=(1, 2, 3))
    >>> points, faces = sample_surface(box, 5, seed=0)
    >>> theirs, their_faces = trimesh.sample.sample_surface(box, 5, seed=0)
    >>> bool((points == theirs).all() and (faces == their_faces).all())
    True
    """
    faces, u, v = _draw(mesh, count, seed)
    return _points(mesh, faces, u, v), faces


def sample_surface_sorted(mesh: object, count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """The points of `sample_surface` sorted by x (a stable sort: equal x keep the order
    drawn) and the face of each, in that order.

    The x coordinates are computed first and sorted, y and z then built in sorted order
    from the sorted draw, so no (count, 3) array is permuted afterwards.

    Parameters
    ----------
    mesh : trimesh.Trimesh
        The surface.
    count : int
        How many points.
    seed : int
        The random stream's seed.

    Returns
    -------
    points : numpy.ndarray
        Shape (count, 3), x ascending.
    faces : numpy.ndarray
        The face of each point, shape (count,).

    Examples
    --------
    >>> import trimesh
    >>> box = trimesh.creation.box(extents=(1, 2, 3))
    >>> points, faces = sample_surface(box, 50, seed=3)
    >>> order = np.argsort(points[:, 0], kind="stable")
    >>> ordered, ordered_faces = sample_surface_sorted(box, 50, seed=3)
    >>> bool((ordered == points[order]).all() and (ordered_faces == faces[order]).all())
    True
    """
    faces, u, v = _draw(mesh, count, seed)
    x = _points(mesh, faces, u, v, axes=(0,))[:, 0]
    order = np.argsort(x, kind="stable")
    faces = faces[order]
    points = _points(mesh, faces, u[order], v[order], axes=(1, 2))
    points[:, 0] = x[order]
    return points, faces


def _draw(mesh: object, count: int, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The faces picked and the two folded uniform numbers of each point (trimesh's draw)."""
    cumulative = np.cumsum(mesh.area_faces)  # type: ignore[attr-defined]
    random = np.random.default_rng(seed).random
    faces = np.searchsorted(cumulative, random(count) * cumulative[-1])
    # trimesh draws a (count, 2, 1) block: the same numbers, row by row.
    lengths = random((count, 2))
    folded = lengths[:, 0] + lengths[:, 1] > 1.0
    lengths[folded] -= 1.0
    lengths = np.abs(lengths)
    return faces, lengths[:, 0].copy(), lengths[:, 1].copy()


def _coordinate(
    edge1: np.ndarray,
    edge2: np.ndarray,
    origin: np.ndarray,
    faces: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
) -> np.ndarray:
    """One coordinate of the points: ``edge1 * u + edge2 * v + origin`` per point, each
    array taken at the point's face; the sum in trimesh's order, so rounded as it is."""
    out = edge1[faces] * u
    out += edge2[faces] * v
    out += origin[faces]
    return out


def _points(
    mesh: object, faces: np.ndarray, u: np.ndarray, v: np.ndarray, axes: tuple[int, ...] = (0, 1, 2)
) -> np.ndarray:
    """The points' coordinates along `axes` (the others left unset)."""
    vertices = np.asarray(mesh.vertices, dtype=np.float64)  # type: ignore[attr-defined]
    corners = np.asarray(mesh.faces)  # type: ignore[attr-defined]
    points = np.empty((len(faces), 3))
    for axis in axes:
        first = vertices[corners[:, 0], axis]
        points[:, axis] = _coordinate(
            vertices[corners[:, 1], axis] - first,
            vertices[corners[:, 2], axis] - first,
            first,
            faces,
            u,
            v,
        )
    return points


# The import's own sampler: `contacts` and `fasteners` call it; not offered to users.
__all__: list[str] = []
