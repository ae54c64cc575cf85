"""Geometric queries (issue 3) through the public API, against independent references.

Every expected value comes from outside knotwork's kernels: closed forms (arc lengths
with ``asinh``, the curvature ``2a`` of a parabola's vertex, polynomial roots factored by
hand or by ``numpy.roots``), derivatives of the power form written out here,
``scipy.integrate.quad`` on a speed taken from ``scipy.interpolate.BSpline``,
``scipy.optimize.minimize_scalar`` after dense sampling, and ``scipy.spatial.ConvexHull``.
"""

from __future__ import annotations

import doctest
import math
import warnings
from typing import Any, Callable

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate, interpolate, optimize, spatial

import knotwork as kw
import knotwork.curves._geometry
from knotwork import Bezier, BSpline
from knotwork.errors import CurveError, DomainError, ParameterError, ShapeError

EPS = np.finfo(float).eps
FEW = settings(max_examples=40, deadline=None)

# A clamped cubic with a double knot (C^1 at u = 1).
KNOTS = [0, 0, 0, 0, 0.5, 1, 1, 2, 3, 3, 3, 3]
POINTS = np.array([[0, 0], [1, 2], [2, 3], [3, 1], [4, 0], [5, 2], [6, 3], [7, 1]], float)
# y = x^2 on [-1, 1] and on [0, 1].
PARABOLA = Bezier([[-1, 1], [0, -1], [1, 1]])
PARABOLA01 = Bezier([[0.0, 0.0], [0.5, 0.0], [1.0, 1.0]])
# The loop cubic (x controls 0, 2, -1, 1; y = 3u(1-u)) and the cusp cubic of the issue.
LOOP = Bezier([[0, 0], [2, 1], [-1, 1], [1, 0]])
CUSP = Bezier([[0, 0], [1, 1], [0, 1], [1, 0]])


def cubic() -> BSpline:
    return BSpline(KNOTS, POINTS, 3)


def parabola_length(x: float) -> float:
    """``integral_0^x sqrt(1 + 4 t^2) dt``."""
    return x / 2 * math.sqrt(1 + 4 * x * x) + math.asinh(2 * x) / 4


def bernstein(power: list[float], n: int) -> np.ndarray:
    """Bernstein coefficients of degree ``n`` of ``sum_k c_k u^k``."""
    c = list(power) + [0.0] * (n + 1 - len(power))
    return np.array(
        [sum(math.comb(i, k) / math.comb(n, k) * c[k] for k in range(i + 1)) for i in range(n + 1)]
    )


def graph(coeffs: list[float], x0: float, x1: float, n: int) -> Bezier:
    """The graph ``y = f(x)`` (power coefficients, lowest first) on ``[x0, x1]``."""
    f = np.polynomial.Polynomial(coeffs)
    g = f(np.polynomial.Polynomial([x0, x1 - x0]))  # f(x0 + (x1 - x0) u)
    xs = bernstein([x0, x1 - x0], n)
    ys = bernstein(list(g.coef), n)
    return Bezier(np.column_stack([xs, ys]))


# ---------------------------------------------------------------------------------------
# Docs
# ---------------------------------------------------------------------------------------


def test_doctests() -> None:
    result = doctest.testmod(knotwork.curves._geometry, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0 and result.attempted > 20


def test_every_public_method_is_documented() -> None:
    for name in dir(knotwork.curves._geometry.GeometryMixin):
        if name.startswith("_"):
            continue
        doc = getattr(knotwork.curves._geometry.GeometryMixin, name).__doc__ or ""
        assert "Examples" in doc, name


# ---------------------------------------------------------------------------------------
# Differential geometry
# ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("a", [0.25, 1.0, 4.0])
def test_parabola_vertex_curvature_is_2a(a: float) -> None:
    b = Bezier([[-1, a], [0, -a], [1, a]])  # y = a x^2, x = 2u - 1
    assert abs(float(b.curvature(0.5)) - 2 * a) <= 4 * EPS * 2 * a
    # Signed: reversed it turns right.
    assert abs(float(b.reversed().curvature(0.5)) + 2 * a) <= 4 * EPS * 2 * a
    u = np.linspace(0, 1, 11)
    x = 2 * u - 1
    np.testing.assert_allclose(b.curvature(u), 2 * a / (1 + 4 * a * a * x * x) ** 1.5, rtol=1e-14)


def test_frame_shapes_and_left_normal() -> None:
    c = cubic()
    u = np.linspace(0, 3, 12).reshape(3, 4)
    t, n = c.tangent(u), c.normal(u)
    assert t.shape == n.shape == (3, 4, 2)
    assert c.curvature(u).shape == (3, 4)
    np.testing.assert_allclose(np.linalg.norm(t, axis=-1), 1, atol=1e-15)
    np.testing.assert_allclose(n[..., 0], -t[..., 1], atol=0)
    np.testing.assert_allclose(n[..., 1], t[..., 0], atol=0)
    # C'' . N = kappa |C'|^2 (the signed curvature and the left normal agree).
    d = c.derivatives(u, 2)
    speed2 = np.sum(d[1] ** 2, axis=-1)
    np.testing.assert_allclose(
        np.sum(d[2] * n, axis=-1), c.curvature(u) * speed2, rtol=1e-12, atol=1e-12
    )


def test_torsion_of_a_cubic_helix_by_hand() -> None:
    # Hermite cubic through the helix (cos t, sin t, c t), t in [0, theta].
    c, theta = 0.4, 1.2

    def h(t: float) -> np.ndarray:
        return np.array([math.cos(t), math.sin(t), c * t])

    def dh(t: float) -> np.ndarray:
        return np.array([-math.sin(t), math.cos(t), c])

    p = np.array([h(0), h(0) + theta / 3 * dh(0), h(theta) - theta / 3 * dh(theta), h(theta)])
    bez = Bezier(p)
    a1, a2, a3 = 3 * (p[1] - p[0]), 3 * (p[2] - 2 * p[1] + p[0]), p[3] - 3 * p[2] + 3 * p[1] - p[0]
    u = np.linspace(0, 1, 9)
    d1 = a1 + 2 * a2 * u[:, None] + 3 * a3 * u[:, None] ** 2
    d2 = 2 * a2 + 6 * a3 * u[:, None]
    d3 = np.broadcast_to(6 * a3, d1.shape)
    x = np.cross(d1, d2)
    tau = np.sum(x * d3, axis=1) / np.sum(x * x, axis=1)
    np.testing.assert_allclose(bez.torsion(u), tau, rtol=1e-13)
    kappa = np.linalg.norm(x, axis=1) / np.linalg.norm(d1, axis=1) ** 3
    np.testing.assert_allclose(bez.curvature(u), kappa, rtol=1e-14)
    np.testing.assert_allclose(bez.binormal(u), x / np.linalg.norm(x, axis=1)[:, None], atol=1e-15)
    # Orthonormal, right-handed frame.
    t, n, b = bez.tangent(u), bez.normal(u), bez.binormal(u)
    np.testing.assert_allclose(np.cross(t, n), b, atol=1e-14)
    # Close to the helix's own torsion c / (1 + c^2).
    assert abs(bez.torsion(0.5) - c / (1 + c * c)) < 0.05 * c / (1 + c * c)


def test_undefined_frames_raise() -> None:
    with pytest.raises(ParameterError, match=r"speed.*u = 0\.5"):
        CUSP.tangent([0.1, 0.5])
    line3 = Bezier([[0, 0, 0], [1, 2, 3], [3, 6, 9]])
    for method in (line3.normal, line3.binormal, line3.torsion):
        with pytest.raises(ParameterError, match="curvature"):
            method(0.3)
    with pytest.raises(ShapeError):
        PARABOLA.torsion(0.5)
    with pytest.raises(ShapeError):
        PARABOLA.binormal(0.5)
    with pytest.raises(DomainError):
        PARABOLA.tangent(1.5)


# ---------------------------------------------------------------------------------------
# Arc length
# ---------------------------------------------------------------------------------------


def test_length_of_a_straight_segment() -> None:
    seg = Bezier([[0.0, 0.0], [0.3, 0.4], [2.7, 3.6], [3.0, 4.0]])  # uneven speed
    length, err = seg.length(full_output=True)
    assert abs(length - 5) <= 1e-14 and err <= 1e-12
    assert abs(seg.length(0, 0.5) - np.linalg.norm(seg(0.5))) <= 1e-14
    assert seg.length(0.5, 0) == -seg.length(0, 0.5)


def test_length_of_a_parabola_closed_form() -> None:
    assert abs(PARABOLA01.length() - parabola_length(1)) <= 1e-12
    big = graph([0, 0, 1], -2, 3, 2).to_bspline()
    assert abs(big.length() - (parabola_length(2) + parabola_length(3))) <= 1e-12
    length, err = PARABOLA01.length(tol=1e-6, full_output=True)
    assert abs(length - parabola_length(1)) <= 1e-6 and err <= 1e-6


def test_length_of_a_cubic_vs_scipy_quad() -> None:
    c = cubic()
    ref = interpolate.BSpline(np.array(KNOTS, float), POINTS, 3).derivative()

    def speed(u: float) -> float:
        return float(np.linalg.norm(ref(u)))

    def quad(a: float, b: float) -> float:
        # Per knot span (the speed is smooth inside); QUADPACK reports reaching the
        # rounding level at this tolerance, which is what is asked for.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", integrate.IntegrationWarning)
            value, abserr = integrate.quad(speed, a, b, epsabs=1e-14, epsrel=1e-14, limit=200)
        assert abserr <= 1e-13
        return float(value)

    total = sum(quad(a, b) for a, b in zip(KNOTS[3:8], KNOTS[4:9]) if b > a)
    length, err = c.length(tol=1e-12, full_output=True)
    assert abs(length - total) <= 1e-12, length - total
    assert err <= 1e-12
    part = quad(0.2, 0.5) + quad(0.5, 1.0) + quad(1.0, 1.7)
    assert abs(c.length(0.2, 1.7) - part) <= 1e-12


def test_param_at_length_and_equal_samples() -> None:
    c = cubic()
    total = c.length()
    s = np.linspace(0, total, 12).reshape(3, 4)
    u = c.param_at_length(s)
    assert u.shape == (3, 4)
    back = np.array([c.length(0, x) for x in u.ravel()]).reshape(3, 4)
    np.testing.assert_allclose(back, s, atol=1e-12, rtol=0)
    # On y = x^2 (x = u) the inverse of the closed form.
    assert abs(float(PARABOLA01.param_at_length(parabola_length(0.3))) - 0.3) <= 1e-12
    us = c.sample_equal_length(9)
    steps = [c.length(a, b) for a, b in zip(us[:-1], us[1:])]
    np.testing.assert_allclose(steps, total / 8, atol=2e-12, rtol=0)
    with pytest.raises(DomainError, match="s"):
        c.param_at_length(total + 1)
    with pytest.raises(ParameterError):
        c.sample_equal_length(1)


def test_circle_closed_forms_on_nurbs() -> None:
    """Arc length and closest point of NURBS circles: exact closed forms.

    The methods are called through ``GeometryMixin`` so that this runs whether or not
    ``NURBS`` lists the mixin among its bases (its core has the binding either way).
    """
    nurbs: Any = kw.NURBS
    mixin: Any = knotwork.curves._geometry.GeometryMixin
    w = math.sqrt(2) / 2
    quarter = nurbs([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, w, 1], 2)
    length, err = mixin.length(quarter, full_output=True)
    assert abs(length - math.pi / 2) <= 1e-12 and err <= 1e-12
    # Closest point on a circle: along the radius, at distance ||q| - 1|.
    q = np.array([[2.0, 2.0], [0.3, 0.1], [0.0, 0.5]])
    r = mixin.closest_point(quarter, q)
    norms = np.linalg.norm(q, axis=1)
    np.testing.assert_allclose(r.distance, np.abs(norms - 1), atol=4 * EPS)
    np.testing.assert_allclose(r.point, q / norms[:, None], atol=4 * EPS)
    np.testing.assert_allclose(mixin.curvature(quarter, np.linspace(0, 1, 7)), 1, rtol=1e-14)
    # Two unit circles about (0, 0) and (1, 0) meet at (1/2, +-sqrt3/2).
    circle = nurbs(
        [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4],
        [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
        [1, w, 1, w, 1, w, 1, w, 1],
        2,
    )
    shifted = nurbs(
        list(circle.knots),
        np.asarray(circle.control_points) + np.array([1.0, 0.0]),
        list(circle.weights),
        2,
    )
    hits = mixin.intersect(circle, shifted)
    pts = hits.points[np.argsort(hits.points[:, 1])]
    np.testing.assert_allclose(pts, [[0.5, -math.sqrt(3) / 2], [0.5, math.sqrt(3) / 2]], atol=1e-15)
    assert abs(mixin.length(circle) - 2 * math.pi) <= 1e-12
    lo, hi = mixin.bounding_box(circle)
    np.testing.assert_allclose([lo, hi], [[-1, -1], [1, 1]], atol=1e-15)


# ---------------------------------------------------------------------------------------
# Closest point
# ---------------------------------------------------------------------------------------


def test_closest_point_on_a_segment_is_the_projection() -> None:
    seg = Bezier([[1, 1], [4, 5]])
    q = np.array([[3, 0], [0, 10], [-5, -5], [2.5, 3.0]], float)
    r = seg.closest_point(q)
    t = np.clip(((q - [1, 1]) @ [3, 4]) / 25, 0, 1)
    np.testing.assert_allclose(r.u, t, atol=4 * EPS)
    np.testing.assert_allclose(r.point, [1, 1] + t[:, None] * [3, 4], atol=1e-15)
    np.testing.assert_allclose(r.distance, np.linalg.norm(q - r.point, axis=1), atol=1e-15)


def test_closest_point_on_parabolas_vs_brute_force() -> None:
    xs, ys = np.meshgrid(np.linspace(-1.5, 1.5, 13), np.linspace(-0.5, 1.5, 9))
    q = np.stack([xs, ys], axis=-1)
    for curve in (PARABOLA, PARABOLA.to_bspline()):
        r = curve.closest_point(q)
        assert r.u.shape == (9, 13) and r.point.shape == (9, 13, 2)
        for (i, j), _ in np.ndenumerate(q[..., 0]):
            p = q[i, j]

            def d2(u: float, p: np.ndarray = p) -> float:
                x = 2 * u - 1
                return float((x - p[0]) ** 2 + (x * x - p[1]) ** 2)

            # Brute force: dense samples polished by scipy (accurate to ~1e-8 in u,
            # so an upper bound only).
            grid = np.linspace(0, 1, 2001)
            k = int(np.argmin([d2(u) for u in grid]))
            lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, 2000)]
            best = optimize.minimize_scalar(
                d2, bounds=(lo, hi), method="bounded", options={"xatol": 1e-12}
            )
            brute = math.sqrt(min(best.fun, d2(lo), d2(hi)))
            assert r.distance[i, j] <= brute + 1e-13
            # Closed form: d/dx of (x - px)^2 + (x^2 - py)^2 is 2 (2x^3 + (1 - 2py) x - px);
            # its real roots in [-1, 1] and the ends.
            roots = np.roots([2, 0, 1 - 2 * p[1], -p[0]])
            feet = [float(x.real) for x in roots if abs(x.imag) < 1e-12 and -1 <= x.real <= 1]
            exact = min(math.hypot(x - p[0], x * x - p[1]) for x in [*feet, -1.0, 1.0])
            assert abs(r.distance[i, j] - exact) <= 1e-14, (p, r.distance[i, j], exact)


@FEW
@given(st.integers(0, 2**31 - 1))
def test_closest_point_beats_every_sample(seed: int) -> None:
    rng = np.random.default_rng(seed)
    curve = BSpline.clamped(rng.normal(size=(7, 2)), 3)
    q = rng.normal(size=(5, 2)) * 2
    r = curve.closest_point(q)
    samples = curve(np.linspace(0, 4, 4001))
    brute = np.min(np.linalg.norm(samples[None, :, :] - q[:, None, :], axis=2), axis=1)
    assert np.all(r.distance <= brute + 1e-12)


def test_closest_point_shapes_and_errors() -> None:
    r = PARABOLA.closest_point([0.0, 2.0])
    assert r.u.shape == () and r.point.shape == (2,)
    with pytest.raises(ShapeError):
        PARABOLA.closest_point([[1.0, 2.0, 3.0]])
    scalar = Bezier([0.0, 3.0, 1.0])
    r = scalar.closest_point([2.0, -1.0])
    assert r.point.shape == (2,)
    # f(u) = 6u - 5u^2 peaks at f(0.6) = 1.8; f(0) = 0.
    np.testing.assert_allclose(r.distance, [0.2, 1.0], atol=1e-15)


# ---------------------------------------------------------------------------------------
# Bounding box and hulls
# ---------------------------------------------------------------------------------------


def _check_box(curve: Any, lo: np.ndarray, hi: np.ndarray) -> None:
    a, b = curve.domain
    u = np.linspace(a, b, 20001)
    pts = curve(u)
    assert np.all(pts >= lo - 1e-14) and np.all(pts <= hi + 1e-14)
    for k in range(pts.shape[1]):
        for sign, extreme, bound in ((1, np.argmin, lo), (-1, np.argmax, hi)):
            i = int(extreme(pts[:, k]))
            lo_u, hi_u = u[max(i - 1, 0)], u[min(i + 1, len(u) - 1)]

            def f(x: float, k: int = k, sign: int = sign) -> float:
                return sign * float(curve(x)[k])

            res = optimize.minimize_scalar(
                f, bounds=(lo_u, hi_u), method="bounded", options={"xatol": 1e-12}
            )
            polished = sign * min(res.fun, f(lo_u), f(hi_u))
            assert abs(polished - bound[k]) <= 1e-12


def test_bounding_box_is_tight() -> None:
    _check_box(cubic(), *cubic().bounding_box())
    rng = np.random.default_rng(7)
    high = Bezier(rng.normal(size=(11, 3)))  # degree 10, 3-D
    _check_box(high, *high.bounding_box())
    lo, hi = PARABOLA.bounding_box()
    assert lo.tolist() == [-1.0, 0.0] and hi.tolist() == [1.0, 1.0]
    # Scalar: f = 6u(1 - u) - u^2 = 6u - 7u^2 peaks at u = 3/7 with 9/7; f(1) = -1.
    lo, hi = Bezier([0.0, 3.0, -1.0]).bounding_box()
    assert lo.shape == () and float(lo) == -1.0 and abs(float(hi) - 9 / 7) <= 2 * EPS


@FEW
@given(st.integers(0, 2**31 - 1), st.integers(1, 6))
def test_bounding_box_holds_every_sample(seed: int, degree: int) -> None:
    rng = np.random.default_rng(seed)
    curve = BSpline.clamped(rng.normal(size=(degree + 3, 2)), degree)
    lo, hi = curve.bounding_box()
    pts = curve(np.linspace(*curve.domain, 2001))
    assert np.all(pts >= lo - 1e-14) and np.all(pts <= hi + 1e-14)
    assert np.all(lo >= curve.control_points.min(axis=0) - 1e-15)


def test_control_hull_matches_scipy() -> None:
    rng = np.random.default_rng(3)
    pts = rng.normal(size=(30, 2))
    curve = Bezier(pts)
    hull = curve.control_hull()
    ref = list(spatial.ConvexHull(pts).vertices)  # counter-clockwise in 2-D
    start = ref.index(hull[0])
    assert hull.tolist() == ref[start:] + ref[:start]
    # Starts at the smallest (x, y).
    assert hull[0] == int(np.lexsort((pts[:, 1], pts[:, 0]))[0])


def test_span_hull_is_the_strong_convex_hull() -> None:
    c = cubic()
    assert c.span_hull(1.5).tolist() == [3, 4, 6]
    assert c.span_hull(0.25).tolist() == [0, 3, 2, 1]
    hull = c.span_hull(1.5)
    poly = POINTS[hull]
    u = np.linspace(1, 1.999, 60)
    pts = c(u)
    for e in range(len(poly)):
        a, b = poly[e], poly[(e + 1) % len(poly)]
        cross = (b[0] - a[0]) * (pts[:, 1] - a[1]) - (b[1] - a[1]) * (pts[:, 0] - a[0])
        assert np.all(cross >= -1e-14)
    with pytest.raises(ShapeError):
        Bezier([[0, 0, 0], [1, 1, 1]]).control_hull()


# ---------------------------------------------------------------------------------------
# Flatten
# ---------------------------------------------------------------------------------------


def _deviation(curve: Any, points: np.ndarray, u: np.ndarray) -> float:
    worst = 0.0
    for k in range(len(u) - 1):
        a, b = points[k], points[k + 1]
        q = curve(np.linspace(u[k], u[k + 1], 41))
        ab = b - a
        s = np.clip((q - a) @ ab / max(ab @ ab, 1e-300), 0, 1)
        worst = max(worst, float(np.max(np.linalg.norm(a + s[:, None] * ab - q, axis=1))))
    return worst


@pytest.mark.parametrize("tol", [1e-1, 1e-3, 1e-6])
def test_flatten_deviation_within_tol(tol: float) -> None:
    c = cubic()
    poly = c.flatten(tol)
    assert _deviation(c, poly.points, poly.u) <= tol
    np.testing.assert_allclose(poly.points, c(poly.u), atol=1e-14)
    assert poly.u[0] == 0 and poly.u[-1] == 3 and np.all(np.diff(poly.u) > 0)


def test_flatten_3d_and_straight() -> None:
    helix = Bezier([[1.0, 0.0, 0.0], [1.0, 0.4, 0.16], [0.6, 0.9, 0.32], [0.36, 0.93, 0.48]])
    poly = helix.flatten(1e-5)
    assert _deviation(helix, poly.points, poly.u) <= 1e-5
    assert Bezier([[0, 0], [1, 1], [2, 2]]).flatten(1e-9).u.tolist() == [0.0, 1.0]


# ---------------------------------------------------------------------------------------
# Intersections
# ---------------------------------------------------------------------------------------


def test_cubic_pair_against_closed_form_roots() -> None:
    # y = x^3 - 3x and y = x: x^3 - 4x = 0.
    a = graph([0, -3, 0, 1], -2.5, 2.5, 3)
    b = graph([0, 1], -3, 3, 3)
    hits = a.intersect(b)
    roots = np.sort(np.roots([1, 0, -4, 0]).real)
    np.testing.assert_allclose(hits.points[:, 0], roots, atol=1e-14)
    np.testing.assert_allclose(hits.u, (roots + 2.5) / 5, atol=1e-15)
    np.testing.assert_allclose(hits.v, (roots + 3) / 6, atol=1e-15)
    # y = x^3 - 2x + 1/2 and y = x^2 - 1 (three real roots of x^3 - x^2 - 2x + 3/2).
    a = graph([0.5, -2, 0, 1], -2, 2.2, 3)
    hits = a.intersect(graph([-1, 0, 1], -2, 2.2, 2).to_bspline())
    roots = np.sort(np.roots([1, -1, -2, 1.5]).real)
    np.testing.assert_allclose(hits.points[:, 0], roots, atol=1e-13)


def test_tangential_touches_are_found_once() -> None:
    # y = x^3 - x and y = x^2 - 1 differ by (x - 1)^2 (x + 1).
    a = graph([0, -1, 0, 1], -2, 2, 3)
    b = graph([-1, 0, 1], -2, 2, 2)
    hits = a.intersect(b)
    np.testing.assert_allclose(hits.points[:, 0], [-1, 1], atol=1e-12)
    # The parabola and its tangent line, as a curve and as a line.
    line = Bezier([[-2, 0], [2, 0]])
    hits = PARABOLA.intersect(line)
    assert len(hits.u) == 1 and abs(hits.u[0] - 0.5) <= 1e-12
    touch = PARABOLA.intersect_line([0, -0.09], [1, 0.6])  # tangent at x = 0.3
    assert len(touch.u) == 1 and abs(touch.points[0, 0] - 0.3) <= 1e-12


def test_line_intersections_closed_form() -> None:
    c = graph([0, -3, 0, 1], -2, 2.5, 3).to_bspline()
    hits = c.intersect_line([0, 0], [1, 0])
    np.testing.assert_allclose(hits.points[:, 0], [-math.sqrt(3), 0, math.sqrt(3)], atol=1e-14)
    np.testing.assert_allclose(hits.t, hits.points[:, 0], atol=1e-14)
    # y = 2: (x - 2)(x + 1)^2, a touch at -1 and a crossing at 2.
    hits = c.intersect_line([0, 2], [3, 0])
    np.testing.assert_allclose(hits.points[:, 0], [-1, 2], atol=1e-12)
    np.testing.assert_allclose(hits.t, [-1 / 3, 2 / 3], atol=1e-12)


def test_3d_intersections() -> None:
    def twisted(z: list[float]) -> Bezier:
        x0, x1 = -0.5, 1.5
        xs = bernstein([x0, x1 - x0], 3)
        sub = np.polynomial.Polynomial([x0, x1 - x0])
        ys = bernstein(list(np.polynomial.Polynomial([0, 0, 1])(sub).coef), 3)
        zs = bernstein(list(np.polynomial.Polynomial(z)(sub).coef), 3)
        return Bezier(np.column_stack([xs, ys, zs]))

    c1 = twisted([0, 0, 0, 1])
    c2 = twisted([0, 2, -6, 5])  # z differs by 2x(2x - 1)(x - 1)
    hits = c1.intersect(c2)
    np.testing.assert_allclose(hits.points[:, 0], [0, 0.5, 1], atol=1e-14)
    plane = c1.intersect_plane([0, 0, 0.125], [0, 0, 1])
    np.testing.assert_allclose(plane.points, [[0.5, 0.25, 0.125]], atol=1e-15)


def test_self_intersection_of_the_loop_cubic() -> None:
    # y = 3u(1-u) forces v = 1 - u; x(1/2 + e) - 1/2 = e (c1 + c3 e^2) with
    # c1 = 3(1 - a)/2 = -3/2, c3 = 6a - 2 = 10 (a = 2): e^2 = 3/20.
    e = math.sqrt(3 / 20)
    for curve in (LOOP, LOOP.to_bspline()):
        hits = curve.self_intersections()
        np.testing.assert_allclose(hits.u, [0.5 - e], atol=1e-14)
        np.testing.assert_allclose(hits.v, [0.5 + e], atol=1e-14)
        np.testing.assert_allclose(hits.points, [[0.5, 0.3]], atol=1e-14)
    # The issue's [[0,0],[1,1],[0,1],[1,0]] is a cusp, not a loop: x(1/2 + e) = 1/2 + 4e^3.
    assert len(CUSP.self_intersections().u) == 0


def _polyline_crossings(p: np.ndarray, q: np.ndarray | None = None) -> int:
    """Proper crossings of the segments of polyline ``p`` with those of ``q`` (or with
    its own non-adjacent segments), by the orientation test."""
    count = 0
    a, b = p[:-1], p[1:]
    for i in range(len(a)):
        if q is None:
            c, d = a[i + 2 :], b[i + 2 :]
        else:
            c, d = q[:-1], q[1:]
        r, s = b[i] - a[i], d - c
        den = r[0] * s[:, 1] - r[1] * s[:, 0]
        w = c - a[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (w[:, 0] * s[:, 1] - w[:, 1] * s[:, 0]) / den
            v = (w[:, 0] * r[1] - w[:, 1] * r[0]) / den
        count += int(np.sum((t >= 0) & (t < 1) & (v >= 0) & (v < 1)))
    return count


@settings(max_examples=20, deadline=None)
@given(st.integers(0, 2**31 - 1))
def test_random_curves_cross_as_their_polylines(seed: int) -> None:
    # Random curves cross transversally: the counts of their fine polylines (flattened to
    # 1e-6, far below the spacing of distinct crossings) agree.
    rng = np.random.default_rng(seed)
    a = BSpline.clamped(rng.normal(size=(int(rng.integers(4, 12)), 2)), 3)
    b = BSpline.clamped(rng.normal(size=(int(rng.integers(2, 8)), 2)), 1)
    pa, pb = a.flatten(1e-6).points, b.flatten(1e-6).points
    hits = a.intersect(b)
    assert len(hits.u) == _polyline_crossings(pa, pb)
    np.testing.assert_allclose(a(hits.u), b(hits.v), atol=1e-10)
    own = a.self_intersections()
    assert len(own.u) == _polyline_crossings(pa)
    assert np.all(own.u < own.v)


def test_intersection_errors() -> None:
    three = Bezier([[0, 0, 0], [1, 1, 1]])
    with pytest.raises(ShapeError, match="dimension"):
        PARABOLA.intersect(three)
    with pytest.raises(ShapeError):
        three.self_intersections()
    with pytest.raises(ShapeError):
        three.intersect_line([0, 0], [1, 0])
    with pytest.raises(ShapeError):
        PARABOLA.intersect_plane([0, 0, 0], [0, 0, 1])
    with pytest.raises(ShapeError):
        PARABOLA.intersect_line([0, 0, 0], [1, 0])
    with pytest.raises(TypeError):
        PARABOLA.intersect("parabola")  # type: ignore[arg-type]
    same = PARABOLA.intersect(PARABOLA)
    np.testing.assert_allclose(same.overlaps, [[0.0, 1.0, 0.0, 1.0]], atol=1e-12)
    assert len(same.u) == 0
    with pytest.raises(ParameterError):
        PARABOLA.intersect_line([0, 0], [0, 0])


@pytest.mark.parametrize("tol", [1.0, 1e-3, 1e-6, 1e-12])
def test_huge_curve_beside_a_small_one_is_refused_at_once(tol: float) -> None:
    """The fuzz finding ``intersect 1243262039177389929``: near its ends the quintic
    (control points ``-1e300`` and ``1e154``) leaves the cubic's region within ``2**-52``
    of its parameter range, so no subdivision brings it within ``tol`` there. The call
    took 1.2 s at ``tol=1e-6`` and said the curves coincide at ``1e-12``; it is now a
    typed error on ``tol`` (the Rust test counts the search's pairs)."""
    small = [5.388693393145003, 1.6692164348680212, -1.685697871562354, -4.917123389008493]
    small += [9.306752273135, 2.4109536654779777, 1e-300, 5.439035885430188, 1e-300]
    small += [9.805782014744409, 3.7973149722974764, 8.377867313083122, -3.670958141569292]
    small += [6.652785344418653, 7.066803645532385, 7.447794990484525, 6.094039770774902]
    small += [3.6585265979342267, 5.736146242953788, 2.6771681726855423, 7.6422464033963]
    small += [-2.921927377529732, 7.988942591284726, 0.5097423696658474]
    a = BSpline.closed(np.reshape(small, (-1, 2)), 3)
    huge = [[7.4923980790949365, 1e-300], [6.30956099118157, -4.922276676546846]]
    huge += [[-1e300, 7.668844415253421], [-9.533714957002182, -4.808817472667011]]
    huge += [[1e-300, 1e154], [0.23740996175624218, 0.5908701628852224]]
    b = BSpline([0.0] * 6 + [1.0] * 6, huge, 5)
    with pytest.raises(ParameterError) as info:
        a.intersect(b, tol=tol)
    assert (info.value.argument, info.value.rule, info.value.value) == ("tol", "achievable", tol)


@pytest.mark.parametrize("tol", [0.0, -1e-3, float("nan"), float("inf")])
def test_bad_tolerances_are_typed(tol: float) -> None:
    c = cubic()
    calls: list[Callable[[], object]] = [
        lambda: c.length(tol=tol),
        lambda: c.param_at_length(1.0, tol=tol),
        lambda: c.closest_point([0, 0], tol=tol),
        lambda: c.flatten(tol),
        lambda: c.intersect(PARABOLA, tol=tol),
        lambda: c.self_intersections(tol=tol),
        lambda: c.intersect_line([0, 0], [1, 0], tol=tol),
    ]
    for call in calls:
        with pytest.raises(ParameterError, match="tol must be positive"):
            call()
    assert issubclass(ParameterError, CurveError)


def test_convex_hull_2d_of_any_points_against_scipy() -> None:
    from scipy.spatial import ConvexHull

    from knotwork.curves import convex_hull_2d

    rng = np.random.default_rng(7)
    pts = rng.normal(size=(50, 2))
    ours = convex_hull_2d(pts)
    assert set(ours.tolist()) == set(ConvexHull(pts).vertices.tolist())
    assert ours[0] == np.lexsort((pts[:, 1], pts[:, 0]))[0]  # from the smallest (x, y)
    with pytest.raises(ShapeError, match=r"points must be \(n, 2\)"):
        convex_hull_2d(np.zeros((4, 3)))
    with pytest.raises(ParameterError, match="points must be finite"):
        convex_hull_2d([[0, 0], [1, np.nan], [1, 1]])
