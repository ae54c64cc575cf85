"""Closest points: exact on a sphere and a torus (closed forms), and never farther than
a dense brute-force sampling of a random surface."""

from __future__ import annotations

import numpy as np
import pytest

import knotwork as kw
from knotwork import surfaces as ks

RNG = np.random.default_rng(61)


def test_closest_points_on_a_sphere_are_exact() -> None:
    c = np.array([1.0, 2.0, 3.0])
    s = ks.sphere(c, 2.0, [0.3, -1.0, 0.2])
    q = RNG.uniform(-5, 5, (300, 3))
    q[:3] = c + np.array([[0, 0, 3.0], [0.0, 0.0, -0.5], [4.0, 0.0, 0.0]])  # axis, inside
    r = s.closest_point(q)
    radial = np.linalg.norm(q - c, axis=1)
    want = c + 2.0 * (q - c) / radial[:, None]
    assert np.max(np.linalg.norm(r.point - want, axis=1)) <= 1e-12
    assert np.max(np.abs(r.distance - np.abs(radial - 2.0))) <= 1e-12
    assert np.allclose(s(r.u, r.v, grid=False), r.point, atol=0)


def test_closest_points_on_a_torus_are_exact() -> None:
    s = ks.torus([0, 0, 0], 3.0, 1.0)
    q = RNG.uniform(-5, 5, (200, 3))
    rho = np.hypot(q[:, 0], q[:, 1])
    ring = np.column_stack([3 * q[:, 0] / rho, 3 * q[:, 1] / rho, np.zeros(len(q))])
    want = ring + (q - ring) / np.linalg.norm(q - ring, axis=1)[:, None]
    r = s.closest_point(q)
    assert np.max(np.linalg.norm(r.point - want, axis=1)) <= 1e-12


def test_closest_points_are_no_farther_than_brute_force() -> None:
    net = RNG.uniform(-1, 1, (6, 5, 3))
    s = kw.NURBSSurface.clamped(net, 3, 2, weights=RNG.uniform(0.5, 2, (6, 5)))
    q = RNG.uniform(-1.5, 1.5, (40, 3))
    r = s.closest_point(q)
    u, v = np.linspace(*s.domain_u, 301), np.linspace(*s.domain_v, 301)
    dense = s(u, v).reshape(-1, 3)
    brute = np.min(np.linalg.norm(dense[None] - q[:, None], axis=2), axis=1)
    assert np.all(r.distance <= brute + 1e-12)
    assert r.u.shape == (40,) and r.point.shape == (40, 3)
    one = s.closest_point(q[0])
    assert one.point.shape == (3,) and float(one.distance) == float(r.distance[0])


@pytest.mark.parametrize(
    ("points", "tol", "error", "rule"),
    [
        ([0.0, 1.0], 1e-12, kw.ShapeError, "shape"),
        ([0.0, np.nan, 1.0], 1e-12, kw.ParameterError, "finite"),
        ([0.0, 0.0, 1.0], -1.0, kw.ParameterError, "non_negative"),
    ],
)
def test_hostile_queries(points: list[float], tol: float, error: type, rule: str) -> None:
    with pytest.raises(error) as info:
        ks.sphere([0, 0, 0], 1).closest_point(points, tol=tol)
    assert info.value.rule == rule  # type: ignore[attr-defined]
