"""Triangle meshes of surfaces: :func:`tessellate` and :class:`SurfaceMesh` (with its
export through trimesh, an optional dependency imported when called)."""

from __future__ import annotations

from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from .._arrays import Floats, as_scalar
from ..errors import ParameterError, ShapeError

__all__ = ["SurfaceMesh", "tessellate"]

# Subdivisions of one knot span, at most (2**10 = 1024 per span and direction).
_MAX_LEVEL = 10


class SurfaceMesh(NamedTuple):
    """A triangle mesh of a surface: ``vertices (n, 3)``, ``faces (k, 3)`` (indices,
    counter-clockwise about the normal), unit ``normals (n, 3)`` and the parameters
    ``uv (n, 2)`` of each vertex."""

    vertices: Floats
    faces: NDArray[np.int64]
    normals: Floats
    uv: Floats

    def to_trimesh(self) -> Any:
        """The mesh as a ``trimesh.Trimesh`` (pip install trimesh; knotwork[mesh]),
        with the surface's normals and its ``uv`` as texture coordinates."""
        import trimesh

        peer: Any = trimesh  # untyped
        visual = peer.visual.TextureVisuals(uv=self.uv)
        return peer.Trimesh(
            vertices=self.vertices,
            faces=self.faces,
            vertex_normals=self.normals,
            visual=visual,
            process=False,
        )

    def export(self, path: str | Path) -> None:
        """Writes the mesh to ``path`` through trimesh, in the format its suffix names:
        ``.obj``, ``.stl``, ``.ply``, ``.glb`` or ``.gltf``."""
        suffix = Path(path).suffix.lower()
        if suffix not in (".obj", ".stl", ".ply", ".glb", ".gltf"):
            raise ParameterError(
                f"path must end in .obj, .stl, .ply, .glb or .gltf, got {str(path)!r}",
                argument="path",
                rule="mesh_format",
                value=suffix,
            )
        self.to_trimesh().export(str(path))


def _spans(knots: Floats, degree: int, n: int) -> Floats:
    """The breaks of the domain: the distinct knots from ``knots[degree]`` to
    ``knots[n]``."""
    return np.unique(knots[degree : n + 1])


def _levels_needed(
    surface: Any, bu: Floats, bv: Floats, tol: float
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Per span of u and of v, the number of halvings after which every quad of the
    grid is within ``tol`` of its bilinear interpolant at its centre and at its edges'
    midpoints; a span row or column takes the largest any of its patches needs."""
    lu = np.zeros(len(bu) - 1, dtype=np.int64)
    lv = np.zeros(len(bv) - 1, dtype=np.int64)
    for _ in range(_MAX_LEVEL):
        u = _grid(bu, lu)
        v = _grid(bv, lv)
        pts = _space(surface(u, v))
        um, vm = (u[1:] + u[:-1]) / 2, (v[1:] + v[:-1]) / 2
        centre = _space(surface(um, vm))
        bilinear = (pts[1:, 1:] + pts[:-1, 1:] + pts[1:, :-1] + pts[:-1, :-1]) / 4
        err_c = np.linalg.norm(centre - bilinear, axis=-1)
        along_u = _space(surface(um, v))
        err_u = np.linalg.norm(along_u - (pts[1:] + pts[:-1]) / 2, axis=-1)
        along_v = _space(surface(u, vm))
        err_v = np.linalg.norm(along_v - (pts[:, 1:] + pts[:, :-1]) / 2, axis=-1)
        bad_u = np.zeros(len(u) - 1, dtype=bool)
        bad_v = np.zeros(len(v) - 1, dtype=bool)
        bad_u |= (err_c > tol).any(axis=1) | (err_u > tol).any(axis=1)
        bad_v |= (err_c > tol).any(axis=0) | (err_v > tol).any(axis=0)
        span_u = np.searchsorted(bu, um, side="right") - 1
        span_v = np.searchsorted(bv, vm, side="right") - 1
        grow_u = np.zeros(len(lu), dtype=bool)
        grow_v = np.zeros(len(lv), dtype=bool)
        grow_u[span_u[bad_u]] = True
        grow_v[span_v[bad_v]] = True
        if not grow_u.any() and not grow_v.any():
            return lu, lv
        lu = lu + grow_u
        lv = lv + grow_v
    raise ParameterError(
        f"tol = {tol} is not reached with {2**_MAX_LEVEL} subdivisions per knot span "
        "(ask for a larger tol)",
        argument="tol",
        rule="reachable",
        value=tol,
    )


def _grid(breaks: Floats, levels: NDArray[np.int64]) -> Floats:
    """Each span of ``breaks`` cut into ``2**level`` equal parts (a minimum of 2)."""
    parts = [
        np.linspace(a, b, 2 ** (int(k) + 1) + 1)[:-1]
        for a, b, k in zip(breaks[:-1], breaks[1:], levels)
    ]
    return np.concatenate([*parts, breaks[-1:]])


def _space(values: Floats) -> Floats:
    """A surface's values as 3-d points (2-d ones at height 0)."""
    v = np.asarray(values, dtype=float)
    if v.shape[-1] == 2:
        return np.concatenate([v, np.zeros((*v.shape[:-1], 1))], axis=-1)
    return v[..., :3]


def tessellate(surface: Any, tol: float) -> SurfaceMesh:
    """See :meth:`knotwork.surfaces.Surface.tessellate`."""
    if surface._scalar or surface.dim < 2:
        raise ShapeError(
            f"surface must be 2-d or 3-d to tessellate, got dimension {surface.dim}",
            argument="surface",
            rule="dimension",
            value=surface.dim,
        )
    eps = as_scalar(tol, "tol")
    if not (eps > 0 and np.isfinite(eps)):
        raise ParameterError(
            f"tol must be positive and finite, got {eps}",
            argument="tol",
            rule="positive",
            value=eps,
        )
    n_u, n_v = surface.shape
    bu = _spans(np.asarray(surface.knots_u), surface.degree_u, n_u)
    bv = _spans(np.asarray(surface.knots_v), surface.degree_v, n_v)
    lu, lv = _levels_needed(surface, bu, bv, eps)
    u, v = _grid(bu, lu), _grid(bv, lv)
    raw = surface.derivatives(u, v, 1)
    pts = _space(raw[0, 0])
    rows, cols = len(u), len(v)
    index = np.arange(rows * cols).reshape(rows, cols)
    a, b = index[:-1, :-1].reshape(-1), index[1:, :-1].reshape(-1)
    c, d = index[1:, 1:].reshape(-1), index[:-1, 1:].reshape(-1)
    faces = np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])
    flat = pts.reshape(-1, 3)
    e1, e2 = flat[faces[:, 1]] - flat[faces[:, 0]], flat[faces[:, 2]] - flat[faces[:, 0]]
    face_normals = np.cross(e1, e2)
    area = np.linalg.norm(face_normals, axis=1)
    keep = area > 0  # a collapsed edge (a pole) makes zero-area triangles
    faces, face_normals = faces[keep], face_normals[keep]
    normals = _vertex_normals(raw, face_normals, faces, rows * cols)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    uv = np.column_stack([uu.reshape(-1), vv.reshape(-1)])
    return SurfaceMesh(flat, faces.astype(np.int64), normals, uv)


def _vertex_normals(raw: Floats, face_normals: Floats, faces: NDArray[Any], n: int) -> Floats:
    """The surface's unit normal ``S_u x S_v`` at each vertex, or where it vanishes (a
    pole) the area-weighted mean of the adjacent faces' normals."""
    su, sv = _space(raw[1, 0]), _space(raw[0, 1])
    cross = np.cross(su, sv).reshape(-1, 3)
    length = np.linalg.norm(cross, axis=1)
    scale = np.linalg.norm(su.reshape(-1, 3), axis=1) * np.linalg.norm(sv.reshape(-1, 3), axis=1)
    regular = length > 1e-12 * scale
    summed = np.zeros((n, 3))
    for k in range(3):
        np.add.at(summed, faces[:, k], face_normals)
    fallback = summed / np.maximum(np.linalg.norm(summed, axis=1), 1e-300)[:, None]
    out = np.where(regular[:, None], cross / np.where(regular, length, 1.0)[:, None], fallback)
    return np.asarray(out)
