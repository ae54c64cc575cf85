"""Tessellation within a chordal tolerance, checked on closed forms (every point of
every triangle of a sphere or torus mesh within tol of the surface), and the export
through trimesh read back by trimesh itself."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import knotwork as kw
from knotwork import surfaces as ks

RNG = np.random.default_rng(77)


def inside_points(mesh: ks.SurfaceMesh, count: int = 6) -> np.ndarray:
    """Random points of every triangle (barycentric), ``(faces * count, 3)``."""
    w = RNG.dirichlet([1.0, 1.0, 1.0], size=(len(mesh.faces), count))
    corners = mesh.vertices[mesh.faces]  # (k, 3, 3)
    return np.einsum("kcj,kcd->kjd", w.transpose(0, 2, 1), corners).reshape(-1, 3)


@pytest.mark.parametrize("tol", [1e-2, 1e-3])
def test_sphere_and_torus_meshes_are_within_tol(tol: float) -> None:
    mesh = ks.sphere([0, 0, 0], 2.0).tessellate(tol)
    gap = 2.0 - np.linalg.norm(inside_points(mesh), axis=1)
    assert np.max(np.abs(gap)) <= tol
    assert np.allclose(np.linalg.norm(mesh.vertices, axis=1), 2.0, atol=1e-14)
    assert np.allclose(np.einsum("ij,ij->i", mesh.normals, mesh.vertices / 2.0) ** 2, 1, atol=1e-12)
    torus = ks.torus([0, 0, 0], 3.0, 1.0).tessellate(tol)
    p = inside_points(torus)
    deviation = np.hypot(np.hypot(p[:, 0], p[:, 1]) - 3.0, p[:, 2]) - 1.0
    assert np.max(np.abs(deviation)) <= tol


def test_mesh_vertices_uv_and_faces_agree_with_the_surface() -> None:
    s = kw.NURBSSurface.clamped(
        RNG.uniform(-1, 1, (5, 4, 3)), 3, 2, weights=RNG.uniform(0.5, 2, (5, 4))
    )
    mesh = s.tessellate(1e-3)
    assert np.array_equal(mesh.vertices, s(mesh.uv[:, 0], mesh.uv[:, 1], grid=False))
    assert mesh.faces.min() == 0 and mesh.faces.max() == len(mesh.vertices) - 1
    # Counter-clockwise about the surface's normal.
    e1 = mesh.vertices[mesh.faces[:, 1]] - mesh.vertices[mesh.faces[:, 0]]
    e2 = mesh.vertices[mesh.faces[:, 2]] - mesh.vertices[mesh.faces[:, 0]]
    facing = np.einsum("ij,ij->i", np.cross(e1, e2), mesh.normals[mesh.faces[:, 0]])
    assert np.mean(facing > 0) > 0.99


@pytest.mark.parametrize("suffix", [".obj", ".stl", ".ply", ".glb"])
def test_export_is_read_back_by_trimesh(tmp_path: Path, suffix: str) -> None:
    trimesh = pytest.importorskip("trimesh")
    mesh = ks.torus([0, 0, 0], 3.0, 1.0).tessellate(1e-2)
    path = tmp_path / f"torus{suffix}"
    mesh.export(path)
    back = trimesh.load(path, force="mesh")
    assert len(back.faces) == len(mesh.faces)
    assert np.allclose(back.bounds, [mesh.vertices.min(0), mesh.vertices.max(0)], atol=1e-6)


@pytest.mark.parametrize(
    ("call", "error", "argument", "rule"),
    [
        (lambda: ks.sphere([0, 0, 0], 1).tessellate(0.0), kw.ParameterError, "tol", "positive"),
        (lambda: ks.sphere([0, 0, 0], 1).tessellate(np.nan), kw.ParameterError, "tol", "positive"),
        (
            lambda: kw.BSplineSurface.clamped(np.ones((3, 3)), 1, 1).tessellate(),
            kw.ShapeError,
            "surface",
            "dimension",
        ),
        (
            lambda: ks.sphere([0, 0, 0], 1).tessellate().export("mesh.txt"),
            kw.ParameterError,
            "path",
            "mesh_format",
        ),
    ],
)
def test_hostile_meshes(call, error, argument, rule) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(error) as info:
        call()
    assert (info.value.argument, info.value.rule) == (argument, rule)
