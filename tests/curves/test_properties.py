"""Properties from the theory, checked with hypothesis through the public API.

Expected values come from independent sources only: the naive reference of
``tests/naive.py`` (the literal Cox-de Boor recursion, the literal de Casteljau
triangle, Bernstein sums with ``math.comb``), closed forms, and scipy.

Tolerances are ``1e-13`` relative to the size of what is summed (``max |P_i|`` for
points, the bound ``M_k`` below for ``k``-th derivatives) unless a test says why it needs
more: where a test moves the parameter (``a + b - u``, ``u + period``, an affine map)
the rounding of the new parameter, one ulp of its magnitude, moves the point by up to
``|P'|`` times that.
"""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path
from typing import Any

import numpy as np
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

import knotwork as kw


def _load_naive() -> Any:
    """tests/ is not a package (pytest runs with --import-mode=importlib): load by path."""
    path = Path(__file__).resolve().parent.parent / "naive.py"
    spec = importlib.util.spec_from_file_location("knotwork_tests_naive", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


naive = _load_naive()

REL = 1e-13
EPS = float(np.finfo(float).eps)
FEW = settings(max_examples=40, deadline=None)
SOME = settings(max_examples=80, deadline=None)


# ---------------------------------------------------------------- strategies


@st.composite
def knot_vectors(
    draw: st.DrawFn, max_degree: int = 6, max_mult: int | None = None, clamped: bool = False
) -> tuple[np.ndarray, int]:
    """``(knots, degree)``: multiplicities up to ``degree + 1`` (or ``max_mult + ...``)
    at the ends and inside, integer or non-uniform values, a non-empty domain."""
    p = draw(st.integers(0, max_degree))
    n = draw(st.integers(p + 1, p + 6))
    total = n + p + 1
    top = p + 1 if max_mult is None else max(1, min(p + 1, p + max_mult))
    mults = [p + 1 if clamped else draw(st.integers(1, p + 1))]
    end = p + 1 if clamped else draw(st.integers(1, p + 1))
    while sum(mults) + end < total:
        mults.append(min(draw(st.integers(1, top)), total - end - sum(mults)))
    mults.append(end)
    if draw(st.booleans()):
        values = np.arange(len(mults), dtype=float)
    else:
        gaps = draw(st.lists(st.floats(0.1, 2.0), min_size=len(mults) - 1, max_size=len(mults) - 1))
        values = np.concatenate([[0.0], np.cumsum(gaps)])
    values = values + draw(st.sampled_from([0.0, -3.0, 2.5, 10.0]))
    knots = np.repeat(values, mults)
    assume(knots[p] < knots[n])
    return knots, p


def _points(seed: int, n: int, dim: int) -> np.ndarray:
    """Random points in general position (a hypothesis-drawn seed keeps it reproducible)."""
    return np.random.default_rng(seed).normal(size=(n, dim)) * 3.0


@st.composite
def curves(
    draw: st.DrawFn, max_degree: int = 6, max_mult: int | None = None, clamped: bool = False
) -> tuple[np.ndarray, np.ndarray, int]:
    knots, p = draw(knot_vectors(max_degree, max_mult, clamped))
    n = len(knots) - p - 1
    dim = draw(st.integers(1, 3))
    return knots, _points(draw(st.integers(0, 2**32 - 1)), n, dim), p


def _in(draw: st.DrawFn, lo: float, hi: float, knots: np.ndarray) -> float:
    """A parameter in ``[lo, hi]``: often exactly a knot or an end, else anywhere."""
    special = [float(k) for k in np.unique(knots) if lo <= k <= hi] + [lo, hi]
    return draw(st.one_of(st.sampled_from(special), st.floats(lo, hi)))


def _domain(knots: np.ndarray, p: int) -> tuple[float, float]:
    return float(knots[p]), float(knots[len(knots) - p - 1])


def _min_span(knots: np.ndarray) -> float:
    return float(np.min(np.diff(np.unique(knots))))


def _derivative_bound(knots: np.ndarray, p: int, scale: float, k: int) -> float:
    """``M_k``: ``|P^(k)| <= M_k`` from ``Q_i = p (P_(i+1) - P_i) / (t_(i+p+1) - t_(i+1))``:
    each step at most doubles the largest point and divides by the shortest span."""
    h = _min_span(knots)
    bound = scale
    for j in range(k):
        bound *= 2.0 * (p - j) / h if p - j > 0 else 0.0
    return bound


def _row(knots: np.ndarray, p: int, u: float) -> np.ndarray:
    return np.array(naive.basis_row(knots.tolist(), p, u))


# ---------------------------------------------------------------- basis functions


@SOME
@given(st.data())
def test_partition_of_unity_and_non_negativity(data: st.DataObject) -> None:
    knots, p = data.draw(knot_vectors())
    a, b = _domain(knots, p)
    u = np.array([a, b] + [_in(data.draw, a, b, knots) for _ in range(4)])
    dense = kw.basis(knots, p, u)
    np.testing.assert_allclose(dense.sum(axis=1), 1.0, rtol=0, atol=REL)
    assert np.all(dense >= 0)
    sparse = kw.basis_sparse(knots, p, u)
    np.testing.assert_allclose(sparse.values.sum(axis=1), 1.0, rtol=0, atol=REL)
    assert np.all(sparse.values >= 0)
    # Exactly the last knot of the domain, on its own.
    assert abs(kw.basis(knots, p, b).sum() - 1.0) <= REL
    # Non-negative anywhere in the knot range too.
    anywhere = [_in(data.draw, float(knots[0]), float(knots[-1]), knots) for _ in range(4)]
    assert np.all(kw.basis(knots, p, anywhere) >= 0)


@SOME
@given(st.data())
def test_basis_function_local_support(data: st.DataObject) -> None:
    knots, p = data.draw(knot_vectors())
    n = len(knots) - p - 1
    i = data.draw(st.integers(0, n - 1))
    u = np.array([_in(data.draw, float(knots[0]), float(knots[-1]), knots) for _ in range(8)])
    values = kw.basis_function(knots, p, i, u)
    outside = (u < knots[i]) | (u > knots[i + p + 1])
    assert np.all(values[outside] == 0.0)
    assert np.all(values >= 0)


@FEW
@given(st.data())
def test_basis_matches_naive_recursion_in_the_knot_range(data: st.DataObject) -> None:
    knots, p = data.draw(knot_vectors(max_degree=5))
    n = len(knots) - p - 1
    t = knots.tolist()
    lo, hi = float(knots[0]), float(knots[-1])
    for _ in range(3):
        u = _in(data.draw, lo, hi, knots)
        want = _row(knots, p, u)
        np.testing.assert_allclose(kw.basis(knots, p, u), want, rtol=0, atol=REL)
        i = data.draw(st.integers(0, n - 1))
        assert abs(float(kw.basis_function(knots, p, i, u)) - want[i]) <= REL
        order = data.draw(st.integers(0, p + 1))
        got = kw.basis_derivatives(knots, p, u, order)
        for k in range(order + 1):
            want_k = np.array([naive.basis_derivative(t, j, p, u, k) for j in range(n)])
            tol = REL * max(1.0, _derivative_bound(knots, p, 1.0, k))
            np.testing.assert_allclose(got[k], want_k, rtol=0, atol=tol, err_msg=f"k={k}")


@FEW
@given(st.data())
def test_triangle_matches_naive_recursion(data: st.DataObject) -> None:
    knots, p = data.draw(knot_vectors(max_degree=5))
    u = _in(data.draw, float(knots[0]), float(knots[-1]), knots)
    tri = kw.basis_triangle(knots, p, u)
    assert len(tri.rows) == p + 1
    end = naive.domain_end(knots.tolist(), p)  # one set of degree-0 spans for all rows
    for d, (first, values) in enumerate(tri.rows):
        full = np.array(naive.basis_row(knots.tolist(), d, u, end))
        # d + 1 functions, fewer near the ends of the knot range where some do not exist.
        q = len(values)
        assert 1 <= q <= d + 1 and first + q <= len(full)
        np.testing.assert_allclose(values, full[first : first + q], rtol=0, atol=REL)
        rest = np.delete(full, np.arange(first, first + q))
        assert np.all(rest == 0.0), (d, first)
    a, b = _domain(knots, p)
    if a <= u <= b:
        assert tri.span == kw.KnotVector(knots).span(u, p)


def test_dense_basis_at_the_domain_end_of_a_discontinuous_end() -> None:
    # Degree 1, knots 0 1 2 2 3: domain [1, 2], the knot 2 has multiplicity p + 1. On the
    # closed last span [1, 2]: N_0 = 2 - u, N_1 = u - 1, so at u = 2 the row is [0, 1, 0]
    # (the curve's value there is P_1, and knotwork's curve agrees).
    knots = [0.0, 1.0, 2.0, 2.0, 3.0]
    assert naive.basis_row(knots, 1, 2.0) == [0.0, 1.0, 0.0]
    assert kw.BSpline(knots, [1.0, 2.0, 3.0], 1)(2.0) == 2.0
    assert kw.basis_sparse(knots, 1, [2.0]).to_dense().tolist() == [[0.0, 1.0, 0.0]]
    assert kw.basis(knots, 1, 2.0).tolist() == [0.0, 1.0, 0.0]


def test_triangle_at_the_domain_end_of_the_periodic_cubic() -> None:
    # The notes' periodic uniform cubic on 4 points: knots 0..7, domain [3, 4]. At u = 4
    # the span is [3, 4] (KnotVector.span says 3), not [4, 5], which would list N_{4,3},
    # a function that does not exist for 4 control points.
    knots = [float(x) for x in range(8)]
    assert kw.KnotVector(knots).span(4.0, 3) == 3
    tri = kw.basis_triangle(knots, 3, 4.0)
    assert tri.span == 3
    assert tri.rows[0][0] == 3


def test_basis_derivatives_at_the_domain_end_are_left_limits() -> None:
    # Degree 2, knots 0 0 0 1 2 2 3 3 with 5 points: domain [0, 2], where 2 is a double
    # knot (C^0 there, the first derivative jumps). The docstring promises the left limit
    # at the domain's end, as the curve's derivatives give, not the right one.
    knots = [0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 3.0, 3.0]
    t = knots
    want = [naive.basis_derivative(t, j, 2, 2.0, 1) for j in range(5)]
    curve = kw.BSpline(knots, np.eye(5), 2)
    np.testing.assert_allclose(curve.derivatives(2.0, 1)[1], want, atol=REL)
    np.testing.assert_allclose(kw.basis_derivatives(knots, 2, 2.0, 1)[1], want, atol=REL)


# ---------------------------------------------------------------- B-spline curves


@SOME
@given(curves())
def test_curve_is_the_literal_sum(curve_data: tuple[np.ndarray, np.ndarray, int]) -> None:
    knots, points, p = curve_data
    a, b = _domain(knots, p)
    curve = kw.BSpline(knots, points, p)
    scale = float(np.abs(points).max())
    for u in [a, b, *np.unique(knots[(knots > a) & (knots < b)]), (a + b) / 2]:
        want = naive.bspline_point(knots.tolist(), points.tolist(), p, float(u))
        np.testing.assert_allclose(curve(u), want, rtol=0, atol=REL * scale)


@SOME
@given(st.data())
def test_moving_one_point_changes_only_its_support(data: st.DataObject) -> None:
    knots, points, p = data.draw(curves())
    n = len(points)
    i = data.draw(st.integers(0, n - 1))
    a, b = _domain(knots, p)
    u = np.array([_in(data.draw, a, b, knots) for _ in range(10)])
    delta = np.ones(points.shape[1]) * data.draw(st.sampled_from([1.0, -2.5, 1e3]))
    moved = points.copy()
    moved[i] += delta
    before = kw.BSpline(knots, points, p)(u)
    after = kw.BSpline(knots, moved, p)(u)
    # Only on [u_i, u_(i+p+1)) (closed at the domain's end, which the last span owns).
    lo, hi = knots[i], knots[i + p + 1]
    inside = (u >= lo) & ((u < hi) | ((u == b) & (hi == b)))
    np.testing.assert_array_equal(after[~inside], before[~inside])
    # And there by exactly N_i(u) * delta (linearity), N_i from the naive recursion.
    n_i = np.array([naive.cox_de_boor(knots.tolist(), i, p, float(x)) for x in u])
    scale = float(np.abs(points).max()) + float(np.abs(delta).max())
    np.testing.assert_allclose(after - before, n_i[:, None] * delta, rtol=0, atol=REL * scale)


@SOME
@given(curves(clamped=True))
def test_clamped_curves_interpolate_their_ends(curve_data: Any) -> None:
    knots, points, p = curve_data
    curve = kw.BSpline(knots, points, p)
    a, b = curve.domain
    scale = float(np.abs(points).max())
    np.testing.assert_allclose(curve(a), points[0], rtol=0, atol=REL * scale)
    np.testing.assert_allclose(curve(b), points[-1], rtol=0, atol=REL * scale)
    if p > 0:  # end tangents along P_1 - P_0 and P_n - P_(n-1), of length p / span
        d = curve.derivatives(np.array([a, b]), 1)[1]
        t0 = p / (knots[p + 1] - knots[1]) * (points[1] - points[0])
        t1 = p / (knots[-2] - knots[-p - 2]) * (points[-1] - points[-2])
        tol = REL * _derivative_bound(knots, p, scale, 1)
        np.testing.assert_allclose(d, [t0, t1], rtol=0, atol=tol)


@SOME
@given(st.data())
def test_notes_constructors_interpolate_and_map_affinely(data: st.DataObject) -> None:
    p = data.draw(st.integers(0, 6))
    n = data.draw(st.integers(p + 1, p + 6))
    points = _points(data.draw(st.integers(0, 2**32 - 1)), n, 2)
    a = data.draw(st.floats(-10, 10))
    b = a + data.draw(st.floats(0.5, 20))
    scale = float(np.abs(points).max())
    s = np.array([0.0, 1.0, *[data.draw(st.floats(0, 1)) for _ in range(4)]])
    for make in (kw.BSpline.clamped, kw.BSpline.unclamped):
        default = make(points, p)
        mapped = make(points, p, domain=(a, b))
        assert mapped.domain == (a, b)
        a0, b0 = default.domain
        if p == 0:
            # Piecewise constant: the rounding of the map may step across an interior
            # knot, where the value jumps; compare away from them (the ends map exactly).
            inner = default.knots[(default.knots > a0) & (default.knots < b0)]
            gap = np.abs((a0 + (b0 - a0) * s)[:, None] - inner[None, :])
            s = s[np.all(gap > 1e-9 * (b0 - a0), axis=1)]
        # Rounding of a + (b - a) s: one ulp of max(|a|, |b|), times |P'| <= M_1 / (b - a).
        m1 = _derivative_bound(mapped.knots, p, scale, 1)
        m1_default = _derivative_bound(default.knots, p, scale, 1)
        tol = REL * scale + 4 * EPS * (max(abs(a), abs(b)) * m1 + abs(b0) * m1_default)
        np.testing.assert_allclose(
            mapped(np.clip(a + (b - a) * s, a, b)), default(a0 + (b0 - a0) * s), rtol=0, atol=tol
        )
    clamped = kw.BSpline.clamped(points, p, domain=(a, b))
    np.testing.assert_allclose(clamped(a), points[0], rtol=0, atol=REL * scale)
    np.testing.assert_allclose(clamped(b), points[-1], rtol=0, atol=REL * scale)


@SOME
@given(curves(), st.data())
def test_affine_invariance(curve_data: Any, data: st.DataObject) -> None:
    knots, points, p = curve_data
    dim = points.shape[1]
    rng = np.random.default_rng(data.draw(st.integers(0, 2**32 - 1)))
    matrix = rng.normal(size=(dim, dim)) * 2
    shift = rng.normal(size=dim) * 10
    a, b = _domain(knots, p)
    u = np.array([_in(data.draw, a, b, knots) for _ in range(6)])
    moved = kw.BSpline(knots, points @ matrix.T + shift, p)(u)
    want = kw.BSpline(knots, points, p)(u) @ matrix.T + shift
    scale = float(np.abs(points).max()) * float(np.abs(matrix).sum(axis=1).max())
    scale += float(np.abs(shift).max())
    np.testing.assert_allclose(moved, want, rtol=0, atol=REL * scale)


@SOME
@given(curves(max_mult=0), st.data())
def test_reversal(curve_data: Any, data: st.DataObject) -> None:
    # max_mult=0: interior multiplicity at most p, so the curve is continuous and a
    # rounded parameter cannot jump across a discontinuity.
    knots, points, p = curve_data
    curve = kw.BSpline(knots, points, p)
    rev = curve.reversed()
    a, b = curve.domain
    assert rev.domain == (a, b)
    u = np.array([_in(data.draw, a, b, knots) for _ in range(6)])
    if p == 0:  # degree 0 jumps at every interior knot: Q(u) = P(a + b - u) holds between
        gap = np.min(np.abs(u[:, None] - knots[None, 1:-1]), axis=1, initial=np.inf)
        u = u[gap > 1e-9 * (abs(a) + abs(b) + 1)]
    scale = float(np.abs(points).max())
    # a + b - u rounds to one ulp of |a| + |b|, knots a + b - t too: |P'| times that.
    tol = REL * scale + 8 * EPS * (abs(a) + abs(b)) * _derivative_bound(knots, p, scale, 1)
    np.testing.assert_allclose(rev(np.clip(a + b - u, a, b)), curve(u), rtol=0, atol=tol)
    np.testing.assert_array_equal(rev.control_points, points[::-1])
    twice = rev.reversed()
    np.testing.assert_array_equal(twice.control_points, points)
    np.testing.assert_allclose(twice.knots, knots, rtol=0, atol=4 * EPS * (abs(a) + abs(b)))
    np.testing.assert_allclose(twice(u), curve(u), rtol=0, atol=tol)


@SOME
@given(curves(), st.data())
def test_derivatives_match_central_differences(curve_data: Any, data: st.DataObject) -> None:
    knots, points, p = curve_data
    curve = kw.BSpline(knots, points, p)
    scale = float(np.abs(points).max())
    # Inside one non-empty span, away from its knots, the curve is one polynomial.
    spans = [
        (lo, hi) for lo, hi in zip(knots[p : -p - 1], knots[p + 1 : len(knots) - p]) if lo < hi
    ]
    lo, hi = data.draw(st.sampled_from(spans))
    u = lo + (hi - lo) * data.draw(st.floats(0.2, 0.8))
    order = min(p, 3)
    ders = curve.derivatives(u, order)
    for k in range(1, order + 1):
        # D^(k-1)(u +- h): the central difference is off by h^2/6 |D^(k+2)| (truncation)
        # plus the rounding of the two values, 1e-13 M_(k-1), divided by h. The h that
        # balances the two is (3e-13 M_(k-1) / M_(k+2))^(1/3), capped to stay in the span.
        m_lo = _derivative_bound(knots, p, scale, k - 1)
        m_hi = _derivative_bound(knots, p, scale, k + 2)
        h = (hi - lo) * 0.1
        if m_hi > 0:
            h = min(h, (3 * REL * m_lo / m_hi) ** (1 / 3))
        pair = curve.derivatives(np.array([u - h, u + h]), k - 1)[k - 1]
        fd = (pair[1] - pair[0]) / (2 * h)
        tol = h**2 / 6 * m_hi + 2 * REL * m_lo / h
        np.testing.assert_allclose(ders[k], fd, rtol=0, atol=tol, err_msg=f"k={k}")


@SOME
@given(curves(), st.data())
def test_strong_convex_hull(curve_data: Any, data: st.DataObject) -> None:
    knots, points, p = curve_data
    a, b = _domain(knots, p)
    u = _in(data.draw, a, b, knots)
    j = kw.KnotVector(knots).span(u, p)
    assert knots[j] <= u <= knots[j + 1] and knots[j] < knots[j + 1]
    # The point is a convex combination of P_(j-p) .. P_j: the basis values of those
    # (from the naive recursion) are >= 0, sum to 1, and all others vanish.
    row = _row(knots, p, u)
    assert np.all(row >= 0)
    assert np.all(np.delete(row, np.arange(j - p, j + 1)) == 0.0)
    assert abs(row[j - p : j + 1].sum() - 1.0) <= REL
    point = kw.BSpline(knots, points, p)(u)
    scale = float(np.abs(points).max())
    local = points[j - p : j + 1]
    np.testing.assert_allclose(point, row[j - p : j + 1] @ local, rtol=0, atol=REL * scale)
    # Geometrically, for plane curves with a full-dimensional hull.
    if points.shape[1] == 2 and len(local) >= 3:
        hull = ConvexHull(local)
        assert np.all(hull.equations @ np.append(point, 1.0) <= 1e-12 * scale)


# ---------------------------------------------------------------- closed curves


@SOME
@given(st.data())
def test_closed_curve_wraps_and_is_smooth_across_the_seam(data: st.DataObject) -> None:
    p = data.draw(st.integers(1, 6))
    n_points = data.draw(st.integers(p + 1, p + 6))
    points = _points(data.draw(st.integers(0, 2**32 - 1)), n_points, 2)
    curve = kw.BSpline.closed(points, p)
    period = float(n_points)
    assert curve.domain == (0.0, period)
    scale = float(np.abs(points).max())
    u = np.array([data.draw(st.floats(0, period)) for _ in range(4)] + [0.0, 1.0])
    m1 = _derivative_bound(curve.knots, p, scale, 1)
    tol = REL * scale + 8 * EPS * 3 * period * m1  # u + period rounds to an ulp of 3 periods
    for shift in (period, -period, 2 * period):
        np.testing.assert_allclose(curve(u + shift), curve(u), rtol=0, atol=tol)
    # The notes' formula: P(u) = sum_i N_{0,k}((u - i) mod (n + 1)) p_i, N_{0,k} on 0..k.
    unit = [float(x) for x in range(p + 2)]
    for x in u:
        weights = [
            naive.cox_de_boor(unit, 0, p, float((x - i) % period), end=math.inf)
            for i in range(n_points)
        ]
        np.testing.assert_allclose(curve(x), np.array(weights) @ points, atol=REL * scale)
    # C^(p-1) at the seam: the same knots and points, not wrapped, from both sides
    # (the right derivatives at 0, the left limits at the domain's end).
    open_curve = kw.BSpline(curve.knots, curve.control_points, p)
    right = open_curve.derivatives(0.0, p - 1)
    left = open_curve.derivatives(period, p - 1)
    wrapped = curve.derivatives(np.array([0.0, period]), p - 1)
    for k in range(p):
        tol_k = REL * _derivative_bound(curve.knots, p, scale, k)
        np.testing.assert_allclose(left[k], right[k], rtol=0, atol=tol_k, err_msg=f"k={k}")
        np.testing.assert_allclose(wrapped[k][0], right[k], rtol=0, atol=tol_k)
        np.testing.assert_allclose(wrapped[k][1], right[k], rtol=0, atol=tol_k)


# ---------------------------------------------------------------- Bezier curves


@st.composite
def beziers(draw: st.DrawFn, max_degree: int = 25) -> np.ndarray:
    n = draw(st.integers(0, max_degree))
    dim = draw(st.integers(1, 3))
    return _points(draw(st.integers(0, 2**32 - 1)), n + 1, dim)


@SOME
@given(beziers(), st.lists(st.floats(0, 1), min_size=1, max_size=5))
def test_bezier_matches_bernstein_and_de_casteljau(points: np.ndarray, us: list[float]) -> None:
    curve = kw.Bezier(points)
    assert curve.degree == len(points) - 1
    scale = float(np.abs(points).max())
    # Bernstein terms are all >= 0 and sum to 1: rounding is n ulps of max |P_i|.
    tol = REL * scale * max(1, curve.degree / 10)
    u = np.array([*us, 0.0, 1.0])
    want = np.array([naive.bernstein_point(points.tolist(), float(x)) for x in u])
    np.testing.assert_allclose(curve(u), want, rtol=0, atol=tol)
    # Through the end points (to rounding: P(1) may come out as P_(n-1) + (P_n - P_(n-1))).
    np.testing.assert_allclose(curve(0.0), points[0], rtol=0, atol=REL * scale)
    np.testing.assert_allclose(curve(1.0), points[-1], rtol=0, atol=REL * scale)
    for x in us:
        levels = curve.de_casteljau(x)
        ref = naive.de_casteljau(points.tolist(), x)
        assert len(levels) == len(ref)
        for got, lev in zip(levels, ref):
            np.testing.assert_allclose(got, lev, rtol=0, atol=tol)


def test_bezier_of_degree_1000_is_finite_and_right() -> None:
    # n! overflows far below 1000; the Bernstein sum with exact integer binomials does not
    # at u = 1/2 (C(1000, 500) ~ 2.7e299 < 1.8e308) and serves as the reference there.
    points = _points(1000, 1001, 2)
    curve = kw.Bezier(points)
    for x in (0.5, 0.25):
        want = naive.bernstein_point(points.tolist(), x)
        got = curve(x)
        assert np.all(np.isfinite(got))
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * float(np.abs(points).max()))


@SOME
@given(beziers(), st.floats(0.01, 0.99), st.lists(st.floats(0, 1), min_size=1, max_size=4))
def test_bezier_split_halves_agree(points: np.ndarray, at: float, ss: list[float]) -> None:
    curve = kw.Bezier(points)
    left, right = curve.split(at)
    assert left.degree == right.degree == curve.degree
    s = np.array(ss)
    scale = float(np.abs(points).max())
    tol = REL * scale * max(1, curve.degree / 10)
    np.testing.assert_allclose(left(s), curve(at * s), rtol=0, atol=tol)
    np.testing.assert_allclose(right(s), curve(at + (1 - at) * s), rtol=0, atol=tol)
    np.testing.assert_allclose(left.control_points[-1], right.control_points[0], atol=tol)


@SOME
@given(beziers(), st.lists(st.floats(0, 1), min_size=1, max_size=4))
def test_bezier_to_bspline_reversal_and_hodograph(points: np.ndarray, us: list[float]) -> None:
    curve = kw.Bezier(points)
    n = curve.degree
    u = np.array([*us, 0.0, 1.0])
    scale = float(np.abs(points).max())
    tol = REL * scale * max(1, n / 10)
    bs = curve.to_bspline()
    assert bs.degree == n
    np.testing.assert_array_equal(bs.knots, [0.0] * (n + 1) + [1.0] * (n + 1))
    np.testing.assert_allclose(bs(u), curve(u), rtol=0, atol=tol)
    # Reversing the points gives the same curve backwards.
    np.testing.assert_allclose(curve.reversed()(1 - u), curve(u), rtol=0, atol=tol)
    if n > 0:  # hodograph: n (P_(i+1) - P_i), so the end tangent is n (P_1 - P_0)
        d = curve.derivative()
        np.testing.assert_allclose(d.control_points, n * np.diff(points, axis=0), atol=tol * n)
        np.testing.assert_allclose(d(0.0), n * (points[1] - points[0]), atol=tol * 2 * n)
