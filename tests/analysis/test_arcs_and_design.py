"""The circular arc through three points (against the circumcircle in closed form) and
the design matrix outside the domain (against scipy's ``design_matrix(extrapolate=True)``)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline as ScipyBSpline

import knotwork as kw
from knotwork.errors import DomainError, ParameterError


def _circumcircle_2d(a, b, c):  # type: ignore[no-untyped-def]
    """The centre and radius by the closed form of the perpendicular bisectors."""
    (ax, ay), (bx, by), (cx, cy) = a, b, c
    d = 2 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    ux = (
        (ax**2 + ay**2) * (by - cy) + (bx**2 + by**2) * (cy - ay) + (cx**2 + cy**2) * (ay - by)
    ) / d
    uy = (
        (ax**2 + ay**2) * (cx - bx) + (bx**2 + by**2) * (ax - cx) + (cx**2 + cy**2) * (bx - ax)
    ) / d
    return np.array([ux, uy]), float(np.hypot(ax - ux, ay - uy))


@pytest.mark.parametrize("seed", range(12))
def test_arc_through_three_points(seed):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 8, seed])
    a, b, c = rng.normal(size=(3, 2)) * 5
    arc = kw.NURBS.arc_through(a, b, c)
    center, radius = _circumcircle_2d(a, b, c)
    u = np.linspace(0, 1, 201)
    pts = arc(u)
    np.testing.assert_allclose(np.hypot(*(pts - center).T), radius, rtol=1e-12)
    np.testing.assert_allclose(arc(0.0), a, atol=1e-11 * radius)
    np.testing.assert_allclose(arc(1.0), c, atol=1e-11 * radius)
    # The arc passes through b: its closest sample comes within the sampling step.
    gap = np.min(np.hypot(*(pts - b).T))
    assert gap < 2 * np.pi * radius / 200
    # Its angle sweeps one way, monotonically, from a through b to c.
    ang = np.unwrap(np.arctan2(*(pts - center).T[::-1]))
    steps = np.diff(ang)
    assert np.all(steps > 0) or np.all(steps < 0)


def test_arc_through_in_3d_lies_in_the_points_plane():
    a, b, c = np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0])
    arc = kw.NURBS.arc_through(a, b, c)
    pts = arc(np.linspace(0, 1, 101))
    center = np.full(3, 1 / 3)
    np.testing.assert_allclose(np.linalg.norm(pts - center, axis=1), np.sqrt(2 / 3), rtol=1e-12)
    np.testing.assert_allclose(pts.sum(axis=1), 1.0, atol=1e-12)  # the plane x + y + z = 1


def test_collinear_points_are_refused():
    with pytest.raises(ParameterError) as err:
        kw.NURBS.arc_through([0, 0], [1, 1], [3, 3])
    assert (err.value.argument, err.value.rule) == ("p1", "not_collinear")
    assert err.value.value == (1.0, 1.0)
    with pytest.raises(ParameterError):
        kw.NURBS.arc_through([0, 0], [0, 0], [1, 0])


@pytest.mark.parametrize("p", [0, 1, 2, 3, 5])
def test_basis_sparse_extrapolated_matches_scipy(p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 9, p])
    inner = np.sort(rng.uniform(0, 1, 6))
    t = np.r_[[-0.1 * (p - i) for i in range(p + 1)], inner, [1 + 0.1 * i for i in range(p + 1)]]
    n = len(t) - p - 1
    lo, hi = t[p], t[n]
    u = np.r_[lo - 0.5, lo - 1e-3, rng.uniform(lo, hi, 10), hi, hi + 0.3]
    ours = kw.basis_sparse(t, p, u, extrapolate=True).to_scipy().toarray()
    ref = ScipyBSpline.design_matrix(u, t, p, extrapolate=True).toarray()
    np.testing.assert_allclose(ours, ref, rtol=0, atol=1e-12 * np.abs(ref).max())
    with pytest.raises(DomainError):
        kw.basis_sparse(t, p, u)


@pytest.mark.parametrize(("p", "u"), [(1, 0.3), (2, 2.5), (3, 1.0), (3, 3.75), (4, -0.6)])
def test_open_at_traces_the_closed_curve(p, u):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 10, p])
    points = rng.normal(size=(6, 2))
    ring = kw.BSpline.closed(points, p)
    a, b = ring.domain
    line = ring.open_at(u)
    assert not line.periodic
    assert line.domain == pytest.approx((u, u + (b - a)), abs=1e-15)
    s = np.linspace(u, u + (b - a), 301)
    # The closed curve wraps any parameter: the reference needs no unrolling.
    np.testing.assert_allclose(line(s), ring(s), rtol=0, atol=1e-12)
    with pytest.raises(ParameterError):
        line.open_at(u)
