"""BSpline.from_power_basis and Bezier.from_power_basis (issue 16, item 5): the power
basis without scipy, held to scipy's PPoly evaluation, to exact rational evaluation of
the pieces, and to scipy's own change of basis."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import knotwork as kw

si = pytest.importorskip("scipy.interpolate")


def _random(k: int, m: int, dim: int | None, seed: int):
    rng = np.random.default_rng(seed)
    x = np.cumsum(rng.uniform(0.2, 2.0, m + 1)) - 1.0
    shape = (k + 1, m) if dim is None else (k + 1, m, dim)
    return rng.uniform(-2, 2, shape), x


@pytest.mark.parametrize("k", range(8))
@pytest.mark.parametrize("dim", [None, 2, 3])
def test_equals_scipys_ppoly(k, dim):
    for seed in range(4):
        c, x = _random(k, 1 + seed, dim, 10 * k + seed)
        ours = kw.BSpline.from_power_basis(c, x)
        theirs = si.PPoly(c, x)
        u = np.r_[np.linspace(x[0], x[-1], 301), x]  # the breakpoints: right-hand pieces
        want = theirs(u)
        scale = max(1.0, float(np.abs(want).max()))
        np.testing.assert_allclose(ours(u), want, rtol=0, atol=1e-13 * scale)
        # scipy's own change of basis gives the same control points.
        np.testing.assert_allclose(
            ours.control_points, kw.BSpline.from_ppoly(theirs).control_points, atol=1e-14 * scale
        )


def test_meets_the_exact_pieces():
    c = np.array([[0.5, -3.0, 1.25], [2.0, 0.0, -1.0], [-1.0, 4.0, 0.5], [3.0, 1.0, 2.0]])
    x = np.array([0.0, 0.75, 2.0, 3.5])
    curve = kw.BSpline.from_power_basis(c, x)
    for u in (0.0, 0.3, 0.75, 1.9, 2.0, 3.1, 3.5):
        i = min(int(np.searchsorted(x, u, side="right")) - 1, 2)
        d = Fraction(u) - Fraction(x[i])
        exact = sum(Fraction(c[3 - j, i]) * d**j for j in range(4))
        assert abs(Fraction(float(curve(u))) - exact) <= abs(exact) * Fraction(1, 2**48)


def test_a_jump_between_pieces_is_kept():
    # Two constant pieces 1 and 3 on [0, 1) and [1, 2]: the value jumps at u = 1.
    curve = kw.BSpline.from_power_basis([[1.0, 3.0]], [0.0, 1.0, 2.0])
    assert curve.degree == 0
    assert curve(np.array([0.5, 1.0, 1.5])).tolist() == [1.0, 3.0, 3.0]


def test_bezier_from_power_basis_is_the_one_piece_spline():
    rng = np.random.default_rng(5)
    c = rng.uniform(-1, 1, (6, 2))
    bezier = kw.Bezier.from_power_basis(c)
    spline = kw.BSpline.from_power_basis(c[:, np.newaxis], [0.0, 1.0])
    np.testing.assert_array_equal(bezier.control_points, spline.control_points)
    u = np.linspace(0, 1, 101)
    want = sum(np.outer(u**j, c[5 - j]) for j in range(6))
    np.testing.assert_allclose(bezier(u), want, atol=1e-14)


def test_bad_input_is_refused_with_typed_errors():
    cases = [
        (lambda: kw.BSpline.from_power_basis([1.0, 2.0], [0, 1]), kw.ShapeError, "c", "shape"),
        (lambda: kw.BSpline.from_power_basis([[1.0, 2.0]], [0, 1]), kw.ShapeError, "x", "shape"),
        (
            lambda: kw.BSpline.from_power_basis([[1.0, 2.0]], [0, 1, 1]),
            kw.KnotError,
            "x",
            "increasing",
        ),
        (
            lambda: kw.BSpline.from_power_basis([[1.0]], [0, np.nan]),
            kw.KnotError,
            "x",
            "increasing",
        ),
        (lambda: kw.BSpline.from_power_basis([[1j]], [0, 1]), kw.ShapeError, "c", "real_numbers"),
        (lambda: kw.Bezier.from_power_basis(2.0), kw.ShapeError, "c", "shape"),
    ]
    for call, error, argument, rule in cases:
        with pytest.raises(error) as info:
            call()
        assert (info.value.argument, info.value.rule) == (argument, rule)
