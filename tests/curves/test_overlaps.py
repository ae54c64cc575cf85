"""Curve-curve intersection where the curves share a stretch (issue 16, item 8).

The stretch is reported by its two ends in both curves' parameters (``overlaps``, rows
``(u0, u1, v0, v1)``), as dhermes/bezier reports a coincident segment, and no point
is reported on it. Every expected end below is a closed form: the split parameter,
the sub-curve's range, the other line's end.
"""

from __future__ import annotations

import numpy as np
import pytest

from knotwork import Bezier, BSpline

CUBIC = Bezier([[0, 0], [1, 2], [3, 2], [4, 0]])
SPLINE = BSpline.clamped([[0, 0], [1, 2], [2, -1], [3, 1], [4, 0], [5, 2]], 3)


def overlaps_of(a: object, b: object, tol: float = 1e-10) -> np.ndarray:
    hits = a.intersect(b, tol=tol)  # type: ignore[attr-defined]
    assert hits.overlaps.shape[1] == 4
    return hits.overlaps


@pytest.mark.parametrize("tol", [1e-3, 1e-6, 1e-10, 1e-13])
def test_a_curve_and_its_own_halves(tol: float) -> None:
    left, right = CUBIC.split(0.3)
    np.testing.assert_allclose(overlaps_of(CUBIC, left, tol), [[0.0, 0.3, 0.0, 1.0]], atol=1e-9)
    np.testing.assert_allclose(overlaps_of(CUBIC, right, tol), [[0.3, 1.0, 0.0, 1.0]], atol=1e-9)
    hits = CUBIC.intersect(left, tol=tol)
    assert len(hits.u) == 0  # the shared end is on the stretch, not a point of its own


def test_a_sub_curve_and_the_curve_itself() -> None:
    middle = SPLINE.subcurve(0.7, 2.2)
    lo, hi = middle.domain
    np.testing.assert_allclose(overlaps_of(SPLINE, middle), [[0.7, 2.2, lo, hi]], atol=1e-9)
    np.testing.assert_allclose(overlaps_of(middle, SPLINE), [[lo, hi, 0.7, 2.2]], atol=1e-9)
    a, b = SPLINE.domain
    np.testing.assert_allclose(overlaps_of(SPLINE, SPLINE), [[a, b, a, b]], atol=1e-9)


def test_collinear_lines() -> None:
    # x in [0, 2] against x in [1, 3]: the first's u = x / 2, the second's v = x - 1.
    a = Bezier([[0, 0], [2, 0]])
    b = Bezier([[1, 0], [3, 0]])
    np.testing.assert_allclose(overlaps_of(a, b), [[0.5, 1.0, 0.0, 0.5]], atol=1e-12)
    # The second one backwards: v = 1 - (x - 1) / 2.
    np.testing.assert_allclose(overlaps_of(a, b.reversed()), [[0.5, 1.0, 1.0, 0.5]], atol=1e-12)
    # Parallel, apart by more than tol: nothing.
    apart = Bezier([[1, 1e-3], [3, 1e-3]])
    hits = a.intersect(apart, tol=1e-6)
    assert len(hits.u) == 0 and len(hits.overlaps) == 0


def test_a_curve_against_its_reversed_copy() -> None:
    np.testing.assert_allclose(overlaps_of(CUBIC, CUBIC.reversed()), [[0, 1, 1, 0]], atol=1e-9)
    a, b = SPLINE.domain
    back = overlaps_of(SPLINE, SPLINE.reversed())
    np.testing.assert_allclose(back, [[a, b, b, a]], atol=1e-9)


def test_refined_and_degree_elevated_copies() -> None:
    a, b = SPLINE.domain
    refined = SPLINE.refine([0.5, 1.25, 2.75])
    np.testing.assert_allclose(overlaps_of(SPLINE, refined), [[a, b, a, b]], atol=1e-9)
    elevated = SPLINE.elevate(1)
    np.testing.assert_allclose(overlaps_of(SPLINE, elevated), [[a, b, a, b]], atol=1e-9)
    np.testing.assert_allclose(overlaps_of(CUBIC, CUBIC.elevate(2)), [[0, 1, 0, 1]], atol=1e-9)


def test_partial_overlap_of_two_parametrisations() -> None:
    # SPLINE on [0, 2] against SPLINE on [1, 3] moved to [10, 12]: they share [1, 2],
    # which is [10, 11] on the second.
    first = SPLINE.subcurve(0.0, 2.0)
    second = SPLINE.subcurve(1.0, 3.0).reparametrize(10.0, 12.0)
    np.testing.assert_allclose(overlaps_of(first, second), [[1.0, 2.0, 10.0, 11.0]], atol=1e-9)


def test_a_tangent_touch_stays_a_point() -> None:
    # y = x^2 and its tangent y = 0 meet at x = 0 only; within tol = 1e-3 they stay
    # close for |x| < 0.03, which is a touch, not a shared stretch.
    parabola = Bezier([[-1, 1], [0, -1], [1, 1]])
    line = Bezier([[-1, 0], [1, 0]])
    for tol in [1e-3, 1e-10]:
        hits = parabola.intersect(line, tol=tol)
        assert len(hits.overlaps) == 0
        assert len(hits.u) == 1 and abs(hits.points[0, 0]) <= 0.05


def test_a_crossing_beside_a_stretch_is_kept() -> None:
    # The line y = 0 for x in [0, 4] against a polyline that runs along it on [1, 2]
    # and crosses it again at x = 3.
    line = BSpline([0, 0, 1, 1], [[0, 0], [4, 0]], 1)
    path = BSpline([0, 0, 1, 2, 3, 3], [[1, 0], [2, 0], [3, 1], [3, -1]], 1)
    hits = line.intersect(path)
    np.testing.assert_allclose(hits.overlaps, [[0.25, 0.5, 0.0, 1.0]], atol=1e-12)
    np.testing.assert_allclose(hits.points, [[3.0, 0.0]], atol=1e-12)
    np.testing.assert_allclose(hits.v, [2.5], atol=1e-12)


def test_self_intersections_have_no_overlaps_field_content() -> None:
    loop = Bezier([[0, 0], [3, 3], [-1, 3], [2, 0]])
    hits = loop.self_intersections()
    assert hits.overlaps.shape == (0, 4)
