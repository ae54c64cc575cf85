"""The toolbox operations through the Python API (issue 3).

References: scipy.interpolate.insert (knot insertion, independent code), the curve
itself at dense parameters (insertion, refinement, decomposition, elevation and split
must not move it), and the notes (a cubic on 8 points is five Bezier segments).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import interpolate

import knotwork as kw

RNG = np.random.default_rng(20261213)


def dense(curve: kw.BSpline, n: int = 501) -> np.ndarray:
    a, b = curve.domain
    return curve(np.linspace(a, b, n))


def curves() -> list[kw.BSpline]:
    pts = RNG.normal(size=(9, 2))
    knots = [0, 0, 0, 0, 0.5, 1, 1, 2, 2.5, 3, 3, 3, 3]
    return [
        kw.BSpline(knots, pts, 3),
        kw.BSpline.unclamped(pts, 3),
        kw.BSpline.closed(pts[:6], 3),
        kw.BSpline.clamped(pts, 2, domain=(-1, 1)),
    ]


IDS = ["nonuniform", "unclamped", "closed", "quadratic"]


@pytest.mark.parametrize("curve", curves(), ids=IDS)
def test_insertion_leaves_the_curve(curve: kw.BSpline) -> None:
    a, b = curve.domain
    u = a + 0.31 * (b - a)
    for times in range(1, curve.degree + 1):
        d = curve.insert_knot(u, times)
        assert d.knot_vector.multiplicity(u) == times
        assert d.periodic == curve.periodic
        np.testing.assert_allclose(dense(d), dense(curve), rtol=0, atol=1e-13)


def test_insertion_matches_scipy() -> None:
    # scipy.interpolate.insert (FITPACK's insert) is an independent implementation.
    c = curves()[0]
    for u, m in [(0.7, 1), (1.0, 1), (2.2, 3)]:
        d = c.insert_knot(u, m)
        t, coeffs, k = interpolate.insert(u, (c.knots, c.control_points.T.copy(), 3), m=m)
        n = len(t) - k - 1
        np.testing.assert_allclose(d.knots, t, atol=1e-15)
        np.testing.assert_allclose(d.control_points, np.asarray(coeffs)[:, :n].T, atol=1e-13)


def test_insertion_errors() -> None:
    c = curves()[0]
    with pytest.raises(kw.KnotError, match=r"multiplicity of u = 1 at most degree = 3: it is 2"):
        c.insert_knot(1.0, 2)
    with pytest.raises(kw.DomainError, match=r"u must lie in the domain \[0, 3\], got u = 3.5"):
        c.insert_knot(3.5)
    with pytest.raises(kw.ParameterError, match="times must be a non-negative integer"):
        c.insert_knot(1.5, -1)


@pytest.mark.parametrize("curve", curves(), ids=IDS)
def test_refinement_equals_insertions(curve: kw.BSpline) -> None:
    a, b = curve.domain
    x = np.sort(RNG.uniform(a, b, 25))
    r = curve.refine(x)
    s = curve
    for u in x:
        s = s.insert_knot(u)
    np.testing.assert_allclose(r.control_points, s.control_points, atol=1e-12)
    np.testing.assert_allclose(dense(r), dense(curve), atol=1e-13)


def test_refinement_rejects_unsorted() -> None:
    with pytest.raises(kw.KnotError, match=r"new_knots must be non-decreasing: new_knots\[1\]"):
        curves()[0].refine([1.5, 0.5])


@pytest.mark.parametrize("curve", curves(), ids=IDS)
def test_removal_after_insertion_restores(curve: kw.BSpline) -> None:
    a, b = curve.domain
    u = a + 0.43 * (b - a)
    back = curve.insert_knot(u, 2).remove_knot(u, 2)
    np.testing.assert_allclose(back.knots, curve.knots, atol=1e-12)
    np.testing.assert_allclose(back.control_points, curve.control_points, atol=1e-12)


def test_removal_reports_and_refuses() -> None:
    c = curves()[0]
    with pytest.raises(kw.KnotError, match=r"u = 2.0 can be removed only 0 of 1"):
        c.remove_knot(2.0)
    same, removed, bound = c.remove_knot(2.0, full_output=True)
    assert (removed, bound) == (0, 0.0) and same == c
    # With a generous tolerance the knot goes, and the curve moves by at most the bound.
    d, removed, bound = c.remove_knot(2.0, tol=10.0, full_output=True)
    assert removed == 1 and bound > 0
    assert np.max(np.linalg.norm(dense(d) - dense(c), axis=1)) <= bound + 1e-15
    with pytest.raises(kw.KnotError, match=r"must be a knot to be removed: 1\.7"):
        c.remove_knot(1.7)
    with pytest.raises(kw.KnotError, match="removing a domain end would change the domain"):
        c.remove_knot(0.0)


def test_simplify_undoes_refinement() -> None:
    c = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3)
    fine = c.refine(np.linspace(0.1, 1.9, 12))
    s, removed, bound = fine.simplify(1e-10, full_output=True)
    assert removed == 12 and bound < 1e-10
    np.testing.assert_allclose(s.knots, c.knots, atol=1e-12)


def test_notes_cubic_on_eight_points_is_five_segments() -> None:
    # The notes: "a B-spline of degree 3 on 8 points is five cubic Bezier segments".
    pts = RNG.normal(size=(8, 2))
    c = kw.BSpline.clamped(pts, 3)
    segs = c.to_beziers()
    assert len(segs) == 5 and all(s.degree == 3 for s in segs)
    br = c.breakpoints
    for s, lo, hi in zip(segs, br[:-1], br[1:]):
        t = np.linspace(0, 1, 33)
        np.testing.assert_allclose(s(t), c(lo + (hi - lo) * t), atol=1e-13)
    back = kw.BSpline.from_beziers(segs, br)
    np.testing.assert_allclose(dense(back), dense(c), atol=1e-13)


@pytest.mark.parametrize("curve", curves(), ids=IDS)
def test_elevation_leaves_the_curve(curve: kw.BSpline) -> None:
    e = curve.elevate(2)
    assert e.degree == curve.degree + 2 and e.periodic == curve.periodic
    np.testing.assert_allclose(dense(e), dense(curve), atol=1e-12)


def test_elevation_keeps_continuity() -> None:
    # A knot of multiplicity r keeps multiplicity r + t: the continuity C^(p-r) stays.
    c = curves()[0]
    e = c.elevate(1)
    for u, r in [(0.5, 1), (1.0, 2), (2.0, 1), (2.5, 1)]:
        assert e.knot_vector.multiplicity(u) == r + 1, u


def test_reduction() -> None:
    c = curves()[0]
    r, _, bound = c.elevate(1).reduce(tol=1e-9, full_output=True)
    assert r.degree == 3 and bound < 1e-9
    np.testing.assert_allclose(dense(r), dense(c), atol=1e-9)
    with pytest.raises(kw.DegreeError, match="moves the curve by up to"):
        c.reduce(tol=1e-6)


def test_bezier_elevation_reduction_transform() -> None:
    b = kw.Bezier(RNG.normal(size=(5, 3)))
    t = np.linspace(0, 1, 101)
    np.testing.assert_allclose(b.elevate(4)(t), b(t), atol=1e-14)
    r, bound = b.elevate(1).reduce(tol=1e-12, full_output=True)
    np.testing.assert_allclose(r.control_points, b.control_points, atol=1e-13)
    assert bound < 1e-13
    with pytest.raises(kw.DegreeError, match=r"reducing degree 4 to 3 moves the curve"):
        b.reduce(tol=1e-12)
    m = RNG.normal(size=(2, 3))
    np.testing.assert_allclose(b.transform(m, [1, 2])(t), b(t) @ m.T + [1, 2], atol=1e-13)


@pytest.mark.parametrize("curve", curves()[:2] + curves()[3:], ids=[IDS[0], IDS[1], IDS[3]])
def test_split_subcurve_join(curve: kw.BSpline) -> None:
    a, b = curve.domain
    u = a + 0.6 * (b - a)
    left, right = curve.split(u)
    assert left.domain == (a, u) and right.domain == (u, b)
    np.testing.assert_allclose(
        left(np.linspace(a, u, 50)), curve(np.linspace(a, u, 50)), atol=1e-13
    )
    np.testing.assert_allclose(
        right(np.linspace(u, b, 50)), curve(np.linspace(u, b, 50)), atol=1e-13
    )
    np.testing.assert_allclose(dense(left.join(right)), dense(curve), atol=1e-13)
    s = curve.subcurve(a + 0.1 * (b - a), a + 0.9 * (b - a))
    v = np.linspace(*s.domain, 40)
    np.testing.assert_allclose(s(v), curve(v), atol=1e-13)
    with pytest.raises(kw.DomainError, match="strictly inside the domain"):
        curve.split(a)


def test_join_requires_meeting_ends() -> None:
    c = curves()[0]
    with pytest.raises(kw.ControlPointError, match="must start where this curve ends"):
        c.join(c)
    with pytest.raises(kw.DegreeError, match="elevate the lower degree first"):
        c.join(curves()[3])


def test_reparametrize_and_transform() -> None:
    c = curves()[0]
    d = c.reparametrize(10, 16)
    s = np.linspace(0, 1, 30)
    np.testing.assert_allclose(d(10 + 6 * s), c(3 * s), atol=1e-13)
    rot = np.array([[0.0, -1.0], [1.0, 0.0]])
    np.testing.assert_allclose(c.transform(rot, [5, 5])(3 * s), c(3 * s) @ rot.T + 5, atol=1e-13)
    proj = c.transform([[1.0, 0.0]])
    assert proj.dim == 1
    with pytest.raises(kw.ShapeError, match=r"matrix must have shape \(out_dim, 2\)"):
        c.transform(np.eye(3))


def test_closed_curve_stays_closed() -> None:
    c = curves()[2]
    a, b = c.domain
    d = c.insert_knot(a + 0.2).refine([a + 0.5, b - 0.5]).elevate(1)
    assert d.periodic
    u = np.linspace(a - 3, b + 3, 200)
    np.testing.assert_allclose(d(u), c(u), atol=1e-12)
