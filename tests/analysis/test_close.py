"""Closing an open curve (``BSpline.close``), the inverse of ``open_at``.

A closed curve opened anywhere and closed again is the same curve: its values at dense
parameters (any real ``u``, the closed curve wraps) agree to rounding with the
original's, for every continuity the original has. The result is continuous across
the seam to the order asked (the derivatives up to that order from both sides agree,
and the seam knot's multiplicity is ``degree - continuity``). An open curve whose ends
meet only to some order closes to that order and no further, and the refusal names the
order, the gap ``|C^(j)(b) - C^(j)(a)|`` (checked against the curve's own end
derivatives in closed form) and leaves the curve untouched.
"""

from __future__ import annotations

import numpy as np
import pytest

import knotwork as kw
from knotwork import fit
from knotwork.errors import ControlPointError, DegreeError, ParameterError


def _closed(rng: np.random.Generator, p: int) -> kw.BSpline:
    """A random closed curve: uniform (``closed``) or non-uniform (periodic
    interpolation through random points)."""
    n = p + 1 + int(rng.integers(1, 6))
    dim = int(rng.integers(1, 4))
    points = rng.normal(size=(n, dim))
    if rng.random() < 0.5:
        return kw.BSpline.closed(points, p)
    return fit.interpolate(points, p, closed=True)


@pytest.mark.parametrize("p", range(1, 8))
def test_open_then_close_is_the_same_curve(p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([20261222, 161, p])
    for _ in range(6):
        ring = _closed(rng, p)
        a, b = ring.domain
        at = float(rng.uniform(a - 3, b + 3))
        opened = ring.open_at(at)
        size = float(np.abs(ring.control_points).max())
        u = np.linspace(a - 2 * (b - a), b + 2 * (b - a), 997)
        for r in range(p):
            again = opened.close(r)
            assert again.periodic and again.domain == opened.domain
            np.testing.assert_allclose(again(u), ring(u), rtol=0, atol=1e-13 * size)
        assert opened.close() == opened.close(p - 1)


@pytest.mark.parametrize("p", range(1, 8))
def test_continuous_across_the_seam_to_the_order_asked(p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([20261222, 1612, p])
    ring = _closed(rng, p)
    opened = ring.open_at(float(rng.uniform(*ring.domain)))
    a, _ = opened.domain
    before = np.nextafter(a, -np.inf)  # wraps to just below the end
    for r in range(p):
        again = opened.close(r)
        assert int(np.sum(again.knots == a)) == p - r  # the seam knot
        right = again.derivatives(a, r)
        left = again.derivatives(before, r)
        # The j-th derivative moves by about the next one times an ulp of u; the
        # derivatives of a closed curve are differences of control points over spans.
        h = float(np.min(np.diff(np.unique(again.knots))))
        size = float(np.abs(again.control_points).max())
        for j in range(r + 1):
            bound = 1e-12 * size * (p / h) ** j
            np.testing.assert_allclose(left[j], right[j], rtol=0, atol=bound)


def _c1_only(h: float) -> kw.BSpline:
    """A clamped cubic on uniform knots whose ends meet with equal first derivatives
    but different second: P_{n-1} = P_0 and P_{n-2} = 2 P_0 - P_1."""
    p0, p1, p2 = np.array([0.0, 0.0]), np.array([1.0, 0.5]), np.array([2.0, 3.0])
    q = np.array([p0, p1, p2, [3.0, 1.0], 2 * p0 - p1, p0])
    knots = np.array([0, 0, 0, 0, 1, 2, 3, 3, 3, 3], dtype=float) * h
    return kw.BSpline(knots, q, 3)


def test_ends_meeting_to_first_order_close_to_first_order_only():
    curve = _c1_only(0.5)
    a, b = curve.domain
    np.testing.assert_allclose(curve(b, 1), curve(a, 1), rtol=0, atol=1e-14)
    closed = curve.close(1)
    u = np.linspace(a, b, 301)
    np.testing.assert_allclose(closed(u), curve(u), rtol=0, atol=1e-14)
    with pytest.raises(ControlPointError) as info:
        curve.close(2)
    e = info.value
    assert (e.argument, e.rule) == ("curve", "derivatives_meet")
    # Closed form at a clamped end of the uniform knots 0, 0, 0, 0, h, 2h, ...:
    # C''(a) = 6 / h ((P2 - P1) / (2h) - (P1 - P0) / h), and mirrored at b.
    q, h = curve.control_points, 0.5
    second_a = 6 / h * ((q[2] - q[1]) / (2 * h) - (q[1] - q[0]) / h)
    second_b = 6 / h * ((q[-3] - q[-2]) / (2 * h) - (q[-2] - q[-1]) / h)
    np.testing.assert_allclose(curve(a, 2), second_a, rtol=1e-14)
    np.testing.assert_allclose(curve(b, 2), second_b, rtol=1e-14)
    assert e.value == pytest.approx(float(np.linalg.norm(second_b - second_a)), rel=1e-14)
    assert "continuity 1" in str(e)


def test_ends_apart_are_refused_with_the_gap():
    curve = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0.5]], 2)
    keep = curve.control_points.copy()
    with pytest.raises(ControlPointError) as info:
        curve.close(0)
    assert (info.value.argument, info.value.rule) == ("curve", "ends_meet")
    assert info.value.value == pytest.approx(float(np.hypot(4, 0.5)), rel=1e-15)
    assert np.array_equal(curve.control_points, keep) and not curve.periodic
    # Within tol the seam point is the midpoint of the ends: the curve moves by half
    # the gap at most.
    near = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [1e-10, 0]], 2)
    closed = near.close(0, tol=1e-9)
    u = np.linspace(*near.domain, 201)
    assert float(np.max(np.abs(closed(u) - near(u)))) <= 0.5e-10 + 1e-16


def test_refusals():
    ring = kw.BSpline.closed([[1, 0], [0, 1], [-1, 0], [0, -1]], 3)
    with pytest.raises(ParameterError) as closed:
        ring.close()
    assert (closed.value.argument, closed.value.rule) == ("curve", "open")
    opened = ring.open_at(0.5)
    with pytest.raises(ParameterError) as high:
        opened.close(3)
    assert high.value.argument == "continuity"
    for bad in (-1, 1.5, "1", True):
        with pytest.raises(ParameterError):
            opened.close(bad)  # type: ignore[arg-type]
    for tol in (-1.0, np.nan, np.inf):
        with pytest.raises(ParameterError) as t:
            opened.close(1, tol=tol)
        assert t.value.argument == "tol"
    with pytest.raises(DegreeError):
        kw.BSpline([0, 1, 2], [[0, 0], [0, 0]], 0).close()


@pytest.mark.parametrize("p", [2, 3, 4])
def test_splipy_make_periodic_agrees_where_its_merge_is_exact(p):  # type: ignore[no-untyped-def]
    # Splipy's make_periodic(c) merges the first and last c + 1 control points by fixed
    # weights; for c = 0 (the ends' midpoint) and c = 1 (the inner neighbours kept)
    # that is the exact removal of the seam knot, and its curve is knotwork's. (For
    # c >= 2 its weights are not the removal's: on the open form of a C^2 closed curve
    # it moves the curve (by 0.026 on the cubic ring of docs/analysis.md), where
    # knotwork's close keeps it to rounding: test_open_then_close_is_the_same_curve.)
    splipy = pytest.importorskip("splipy")
    rng = np.random.default_rng([20261222, 1613, p])
    ring = _closed(rng, p)
    opened = ring.open_at(float(rng.uniform(*ring.domain)))
    u = np.linspace(*opened.domain, 301)
    size = float(np.abs(ring.control_points).max())
    for r in (0, 1):
        basis = splipy.BSplineBasis(p + 1, opened.knots)
        peer = splipy.Curve(basis, np.array(opened.control_points)).make_periodic(r)
        ours = opened.close(r)
        np.testing.assert_allclose(ours(u), peer(u), rtol=0, atol=1e-13 * size)
        assert ours.n_control - p == len(peer.controlpoints)
