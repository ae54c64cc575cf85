"""The rational constructions of :class:`~knotwork.NURBS`: ``de_boor`` (the rational de
Boor net) and ``rational_basis`` (``R_{i,p}``), against ``tests/naive.py``'s exact
rationals (The NURBS Book, eq. (4.2) and A4.1 written literally, every ``N_{i,p}`` by
the Cox-de Boor recursion)."""

from __future__ import annotations

import math
import runpy
from fractions import Fraction
from pathlib import Path
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

import knotwork as kw
from knotwork import NURBS, KnotError, ParameterError, RationalDeBoorNet

# tests/ is not a package (pytest runs with --import-mode=importlib): run it by path.
naive = SimpleNamespace(**runpy.run_path(str(Path(__file__).parent.parent / "naive.py")))

EPS = np.finfo(float).eps
W = math.sqrt(2) / 2

#: (knots, control points, weights, degree): clamped, repeated interior knots, unclamped.
CURVES = {
    "quarter circle": ([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], [1, W, 1], 2),
    "cubic, double knot": (
        [0, 0, 0, 0, 0.3, 0.3, 1, 2, 2, 2, 2],
        [[0, 0], [1, 2], [2, -1], [3, 3], [4, 0], [5, 2], [6, 1]],
        [1, 0.5, 3, 2, 0.25, 1.5, 1],
        3,
    ),
    "unclamped quadratic in 3-D": (
        [0, 1, 2, 3, 4, 5, 6, 7],
        [[0, 0, 0], [1, 2, 1], [3, 1, -1], [4, 3, 2], [6, 0, 1]],
        [2, 1, 0.5, 4, 1],
        2,
    ),
}


def _curve(name: str) -> NURBS:
    knots, points, weights, p = CURVES[name]
    return NURBS(knots, points, p, weights=weights)


def _parameters(curve: NURBS, inside_only: bool) -> list[float]:
    """The judged parameters: each knot of the range (or of the domain) and between."""
    t = curve.knots
    lo, hi = curve.domain if inside_only else (float(t[0]), float(t[-1]))
    grid = sorted({float(x) for x in t} | set(np.linspace(lo, hi, 13).tolist()))
    return [u for u in grid if lo <= u <= hi]


def _close(got: Any, exact: Any, scale: float) -> bool:
    return bool(np.all(np.abs(np.asarray(got) - np.asarray(exact, dtype=float)) <= scale))


@pytest.mark.parametrize("name", sorted(CURVES))
def test_rational_basis_is_eq_4_2_exactly_computed(name: str) -> None:
    knots, _, weights, p = CURVES[name]
    curve = _curve(name)
    us = _parameters(curve, inside_only=False)
    got = curve.rational_basis(us)
    assert got.shape == (len(us), curve.n_control)
    for row, u in zip(got, us):
        exact = naive.exact_rational_basis(knots, p, weights, u)
        # A few roundings per recursion level and the quotient: 8 (p + 2) ulps of 1.
        assert _close(row, exact, 8 * (p + 2) * EPS), (u, row, exact)


@pytest.mark.parametrize("name", sorted(CURVES))
def test_rational_basis_gives_the_curve_and_sums_to_one(name: str) -> None:
    curve = _curve(name)
    us = _parameters(curve, inside_only=True)
    r = curve.rational_basis(us)
    assert np.all(r >= 0)
    np.testing.assert_allclose(r.sum(axis=1), 1.0, rtol=0, atol=16 * EPS)
    scale = np.abs(curve.control_points).max()
    np.testing.assert_allclose(r @ curve.control_points, curve(us), rtol=0, atol=64 * EPS * scale)


def test_rational_basis_shapes_follow_u() -> None:
    curve = _curve("quarter circle")
    assert curve.rational_basis(0.25).shape == (3,)
    assert curve.rational_basis([[0.0, 0.5], [0.75, 1.0]]).shape == (2, 2, 3)
    assert curve.rational_basis([]).shape == (0, 3)
    assert np.array_equal(curve.rational_basis(0.25), curve.rational_basis([0.25])[0])


def test_rational_basis_with_equal_weights_is_the_b_spline_basis() -> None:
    knots, points, _, p = CURVES["cubic, double knot"]
    curve = NURBS(knots, points, p, weights=[3.0] * len(points))
    us = _parameters(curve, inside_only=True)
    np.testing.assert_allclose(
        curve.rational_basis(us), kw.basis(knots, p, us), rtol=0, atol=8 * EPS
    )


def test_rational_basis_is_zero_where_every_function_vanishes() -> None:
    # Unclamped knots 0..7, degree 2: at t_0 and t_m every N_{i,2} is zero (0/0 = 0).
    knots, _, weights, p = CURVES["unclamped quadratic in 3-D"]
    for u in (0.0, 7.0):
        assert all(r == 0 for r in naive.exact_rational_basis(knots, p, weights, u))
    curve = _curve("unclamped quadratic in 3-D")
    assert curve.rational_basis([0.0, 7.0]).tolist() == [[0.0] * 5, [0.0] * 5]


def _closed() -> NURBS:
    return NURBS.closed([[0, 0], [2, 0], [3, 2], [1, 3], [-1, 1]], 3, weights=[1, 2, 0.5, 3, 1])


def test_rational_basis_of_a_closed_curve_is_not_wrapped() -> None:
    # A closed curve's functions are those of its stored control points (repeats too),
    # anywhere in the knot range, which extends past the domain on both sides.
    curve = _closed()
    t = curve.knots
    us = np.linspace(t[0], t[-1], 23)
    assert us[0] < curve.domain[0] and us[-1] > curve.domain[1]
    got = curve.rational_basis(us)
    assert got.shape == (len(us), curve.n_control)
    for row, u in zip(got, us):
        exact = naive.exact_rational_basis(t.tolist(), curve.degree, curve.weights.tolist(), u)
        assert _close(row, exact, 32 * EPS)


@pytest.mark.parametrize("bad", [-0.5, 7.5, math.nan, math.inf])
def test_rational_basis_refuses_parameters_outside_the_knot_range(bad: float) -> None:
    curve = _curve("unclamped quadratic in 3-D")
    with pytest.raises(ParameterError) as info:
        curve.rational_basis([1.0, bad])
    assert info.value.argument == "u"


@pytest.mark.parametrize("name", sorted(CURVES))
def test_de_boor_net_is_a4_1_level_by_level(name: str) -> None:
    knots, points, weights, p = CURVES[name]
    curve = _curve(name)
    dim = curve.dim
    for u in _parameters(curve, inside_only=True):
        net = curve.de_boor(u)
        span, homogeneous, projected = naive.exact_rational_net(knots, points, weights, p, u)
        assert isinstance(net, RationalDeBoorNet)
        assert (net.span, net.u) == (span, u)
        assert len(net.levels) == len(net.homogeneous) == p + 1
        scale = max(abs(Fraction(x)) for row in homogeneous[0] for x in row)
        for r in range(p + 1):
            assert net.homogeneous[r].shape == (p + 1 - r, dim + 1)
            assert net.levels[r].shape == (p + 1 - r, dim)
            assert _close(net.homogeneous[r], homogeneous[r], 4 * (r + 1) * EPS * float(scale))
            assert _close(net.levels[r], projected[r], 16 * (r + 1) * EPS * float(scale))
        # The projection is of the very homogeneous points returned.
        for h, x in zip(net.homogeneous, net.levels):
            assert np.array_equal(x, h[:, :dim] / h[:, dim:])


@pytest.mark.parametrize("name", sorted(CURVES))
def test_de_boor_net_ends_at_the_point(name: str) -> None:
    curve = _curve(name)
    scale = float(np.abs(curve.control_points).max())
    for u in _parameters(curve, inside_only=True):
        np.testing.assert_allclose(
            curve.de_boor(u).levels[-1][0], curve(u), rtol=0, atol=64 * EPS * scale
        )


def test_de_boor_net_is_the_homogeneous_curves_de_boor_net() -> None:
    curve = _curve("cubic, double knot")
    net, h = curve.de_boor(0.7), curve.homogeneous.de_boor(0.7)
    assert (net.span, net.u) == (h.span, h.u)
    assert all(np.array_equal(a, b) for a, b in zip(net.homogeneous, h.levels))


def test_de_boor_net_of_a_closed_curve_wraps_u() -> None:
    curve = _closed()
    inside, outside = curve.de_boor(1.25), curve.de_boor(1.25 + 5)
    assert (inside.span, inside.u) == (outside.span, outside.u) == (inside.span, 1.25)
    assert all(np.array_equal(a, b) for a, b in zip(inside.homogeneous, outside.homogeneous))
    np.testing.assert_allclose(outside.levels[-1][0], curve(1.25), rtol=0, atol=64 * EPS)


@pytest.mark.parametrize("bad", [-0.5, 1.5, math.nan, math.inf])
def test_de_boor_net_refuses_parameters_outside_the_domain(bad: float) -> None:
    curve = _curve("quarter circle")
    with pytest.raises(ParameterError) as info:
        curve.de_boor(bad)
    assert info.value.argument == "u"


def test_bad_input_is_a_typed_error_and_changes_nothing() -> None:
    curve = _curve("quarter circle")
    before = (curve.knots.copy(), curve.control_points.copy(), curve.weights.copy())
    with pytest.raises(ParameterError):
        curve.rational_basis([[0.5, "x"]])
    with pytest.raises((ParameterError, TypeError)):
        curve.de_boor("half")  # type: ignore[arg-type]
    with pytest.raises(KnotError):
        NURBS([0, 0, 1], [[0, 0], [1, 1]], 1, weights=[1, 1])
    after = (curve.knots, curve.control_points, curve.weights)
    assert all(np.array_equal(x, y) for x, y in zip(before, after))
