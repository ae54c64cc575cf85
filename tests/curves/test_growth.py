"""The operations made linear for issue 10 (intersect, to_beziers, simplify) keep their
answers, checked against references outside the code that changed: scipy's roots of
the piecewise polynomial, every pair of Bezier pieces intersected one by one, scipy's
evaluation of the B-spline, and the removals one at a time.

Their growth with the size of the curve is measured by ``bench/growth.py`` (and counted,
not timed, in the Rust tests of ``geometry/intersect.rs``), never here.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import interpolate

import knotwork as kw


def wiggle(n: int) -> kw.BSpline:
    """The benchmark's curve: the clamped cubic with control points
    ``(i, sin(i / 7) + 0.3 sin(i / 3))``."""
    i = np.arange(n, dtype=float)
    return kw.BSpline.clamped(np.column_stack([i, np.sin(i / 7) + 0.3 * np.sin(i / 3)]), 3)


def mirror(c: kw.BSpline) -> kw.BSpline:
    return c.transform([[1.0, 0.0], [0.0, -1.0]])


def zeros_of_y(c: kw.BSpline) -> np.ndarray:
    """The zeros of the curve's y coordinate inside its domain, by scipy (its piecewise
    polynomial's roots), each once."""
    spline = interpolate.BSpline(c.knots, c.control_points[:, 1], c.degree)
    roots = interpolate.PPoly.from_spline(spline).roots(extrapolate=False)
    roots = np.sort(roots[np.isfinite(roots)])
    return roots[np.concatenate([[True], np.diff(roots) > 1e-9])]


@pytest.mark.parametrize("tol", [1e-9, 1e-4])
def test_a_long_curve_meets_its_mirror_at_the_zeros_of_y(tol: float) -> None:
    # x is increasing, so C(u) = (x, y) and (x, -y) meet exactly where y(u) = 0, at
    # u = v. At tol 1e-4 the old merge joined crossings two periods of y apart (the
    # quarter points of the path between them are zeros too) and lost 6 of 19 at
    # n = 400; all are kept now.
    c = wiggle(3000)
    hits = c.intersect(mirror(c), tol=tol)
    zeros = zeros_of_y(c)
    assert len(zeros) > 100
    assert len(hits.u) == len(zeros)
    np.testing.assert_allclose(hits.u, zeros, atol=1e-8)
    np.testing.assert_allclose(hits.v, zeros, atol=1e-8)


def test_intersections_are_those_of_the_pieces_taken_pair_by_pair() -> None:
    # A naive reference: every Bezier piece of one curve against every piece of the
    # other (no box tree, no regions), each answer mapped to the curves' parameters,
    # crossings at a joint of pieces kept once.
    a = wiggle(200)
    b = a.transform([[1.0, 0.0], [0.0, -0.7]], [1.3, 0.0])  # crossings with u != v
    hits = a.intersect(b)
    ka, kb = a.breakpoints, b.breakpoints
    pairs = []
    for i, pa in enumerate(a.to_beziers()):
        for j, pb in enumerate(b.to_beziers()):
            h = pa.intersect(pb)
            for u, v in zip(h.u, h.v):
                pairs.append((ka[i] + u * (ka[i + 1] - ka[i]), kb[j] + v * (kb[j + 1] - kb[j])))
    pairs.sort()
    naive = [p for k, p in enumerate(pairs) if k == 0 or abs(p[0] - pairs[k - 1][0]) > 1e-9]
    assert len(naive) >= 8
    assert len(hits.u) == len(naive)
    np.testing.assert_allclose(hits.u, [p[0] for p in naive], atol=1e-9)
    np.testing.assert_allclose(hits.v, [p[1] for p in naive], atol=1e-9)


def test_to_beziers_pieces_are_the_curve_on_its_spans() -> None:
    # Each piece, on [0, 1], is the B-spline on its span as scipy evaluates it; each is
    # an immutable curve of its own, equal to the one its control points construct.
    c = wiggle(500)
    pieces = c.to_beziers()
    ks = c.breakpoints
    assert isinstance(pieces, list) and len(pieces) == len(ks) - 1
    ref = interpolate.BSpline(c.knots, c.control_points, c.degree)
    s = np.linspace(0.0, 1.0, 7)
    for i in (0, 1, 250, len(pieces) - 1):
        piece = pieces[i]
        assert isinstance(piece, kw.Bezier) and piece.degree == 3
        np.testing.assert_allclose(piece(s), ref(ks[i] + s * (ks[i + 1] - ks[i])), atol=1e-12)
        assert piece == kw.Bezier(piece.control_points)
        with pytest.raises(ValueError):
            piece.control_points.setflags(write=True)
        with pytest.raises(ValueError):
            piece.control_points[0, 0] = 1.0
    # Joints are shared: a piece ends where the next starts, bit for bit.
    assert all(
        np.array_equal(a.control_points[-1], b.control_points[0])
        for a, b in zip(pieces, pieces[1:])
    )
    # A scalar curve's pieces are scalar.
    scalar = kw.BSpline.clamped(np.sin(np.arange(20.0)), 3).to_beziers()
    assert scalar[3].control_points.shape == (4,)


def simplify_one_at_a_time(c: kw.NURBS, tol: float) -> tuple[kw.NURBS, int, float]:
    """simplify as its definition reads, through the public ``remove_knot``: the first
    interior knot that can go with the tolerance left goes, as often as it can, and the
    knots are tried again from the first."""
    removed, bound = 0, 0.0
    while True:
        a, b = c.domain
        for u in np.unique(c.knots):
            if a < u < b:
                r = c.remove_knot(
                    float(u), c.degree + 1, tol=max(tol - bound, 0.0), full_output=True
                )
                if r.removed > 0:
                    removed, bound, c = removed + r.removed, bound + r.bound, r.curve
                    break
        else:
            return c, removed, bound


@pytest.mark.parametrize("tol", [1e-7, 1e-4, 1e-2, 1.0])
def test_nurbs_simplify_is_the_removals_one_at_a_time(tol: float) -> None:
    # A NURBS band refined with knots that can go again, its points then moved a little
    # (so that some removals pass and others do not), weights varying.
    i = np.arange(30, dtype=float)
    points = np.column_stack([i, np.sin(i / 3)])
    base = kw.NURBS(kw.KnotVector.clamped(30, 3), points, 3, weights=1 + 0.4 * np.sin(i / 2))
    a, b = base.domain
    fine = base.refine(a + (b - a) * (np.arange(120) + 0.5) / 120)
    moved = fine.control_points + 1e-8 * np.sin(1.7 * np.arange(len(fine.control_points)))[:, None]
    c = kw.NURBS(fine.knots, moved, 3, weights=fine.weights)
    got = c.simplify(tol, full_output=True)
    want, removed, bound = simplify_one_at_a_time(c, tol)
    assert removed >= 6
    assert got.curve == want
    assert (got.removed, got.bound) == (removed, bound)
