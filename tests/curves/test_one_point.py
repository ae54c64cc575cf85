"""The one-point route of ``curve(u)`` (a Python or numpy float, no ``out=``, no
extrapolation): the same bits and the same errors as the array call, held to exact
values (tests/naive.py) as every path is."""

from __future__ import annotations

import importlib.util
import math
import sys
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import knotwork as kw


def _load_naive():
    """tests/ is not a package (pytest runs with --import-mode=importlib): load by path."""
    path = Path(__file__).resolve().parent.parent / "naive.py"
    spec = importlib.util.spec_from_file_location("knotwork_tests_naive", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


naive = _load_naive()


def _curves() -> list[kw.Bezier | kw.BSpline | kw.NURBS]:
    rng = np.random.default_rng(13)
    corner = kw.BSpline(
        [0, 0, 0, 0, 1 / 3, 1 / 3, 1 / 3, 5 / 6, 5 / 6, 5 / 6, 1, 1, 1, 1], rng.random((10, 2)), 3
    )
    long = kw.BSpline.clamped(rng.random((300, 3)), 5)  # past the GIL threshold
    return [
        kw.Bezier(rng.random((7, 3))),
        kw.Bezier(rng.random((90, 2))),  # a long Bezier: the GIL released
        corner,
        long,
        kw.NURBS(corner.knots, corner.control_points, rng.random(10) + 0.5, 3),
        kw.BSpline.clamped(rng.random(9), 2),  # scalar
        kw.BSpline.closed(rng.random((6, 2)), 3),
    ]


@pytest.mark.parametrize("curve", _curves(), ids=lambda c: repr(c))
def test_one_point_equals_the_batch_bit_for_bit(curve):
    knots = np.asarray(curve.knots) if hasattr(curve, "knots") else np.repeat([0.0, 1.0], 2)
    degree = curve.degree if hasattr(curve, "knots") else 1
    lo, hi = curve.domain
    us = [u for u in naive.knot_parameters(knots, degree) if lo <= u <= hi]
    batch = curve(np.array(us))
    for i, u in enumerate(us):
        one = curve(u)
        assert one.shape == batch[i].shape
        assert np.array_equal(one, batch[i]), u
        assert np.array_equal(curve(np.float64(u)), batch[i])
    for nu in (1, 2):
        batch = curve(np.array(us), nu)
        for i, u in enumerate(us):  # the first call builds the derivative curve, the next reuse it
            assert np.array_equal(curve(u, nu), batch[i]), (u, nu)
            assert np.array_equal(curve(u, nu), batch[i]), (u, nu)


def test_one_point_meets_the_exact_value():
    # The notes' kind of curve at a C0 corner and one ulp either side: exact rationals.
    t = [0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 3]
    pts = [[0, 0], [1, 2], [2, -1], [3, 3], [4, 0], [5, 2], [6, 1], [7, 4], [8, 0], [9, 1]]
    c = kw.BSpline(t, pts, 3)
    for u in (1.0, math.nextafter(1.0, 0.0), math.nextafter(1.0, 2.0), 2.5, 3.0):
        exact = naive.exact_bspline(
            [Fraction(x) for x in t], [[Fraction(v) for v in p] for p in pts], 3, Fraction(u)
        )
        got = c(u)
        for g, e in zip(got.tolist(), exact):
            assert abs(Fraction(g) - e) <= abs(e) * Fraction(1, 2**50) + Fraction(1, 2**60)


def test_one_point_raises_what_the_array_call_raises():
    c = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
    for bad in (float("nan"), float("inf"), 1.5, -1e-300):
        with pytest.raises(kw.CurveError) as one:
            c(bad)
        with pytest.raises(kw.CurveError) as batch:
            c(np.array([bad]))
        assert type(one.value) is type(batch.value)
        assert (one.value.argument, one.value.rule) == (batch.value.argument, batch.value.rule)
    # Extrapolation, integers, 0-d arrays and out= take the array route, with the same answers.
    assert np.array_equal(c(1.5, extrapolate=True), c(np.array([1.5]), extrapolate=True)[0])
    assert np.array_equal(c(1), c(1.0))
    assert np.array_equal(c(np.array(0.25)), c(0.25))
    buffer = np.empty(2)
    assert c(0.25, out=buffer) is buffer and np.array_equal(buffer, c(0.25))
    with pytest.raises(kw.ParameterError):
        c(0.5, -1)
    with pytest.raises(kw.ParameterError):
        c(0.5, 1.0)  # a float order is refused on every route


def test_one_point_of_a_scalar_curve_is_zero_dimensional():
    c = kw.BSpline.clamped([0.0, 1.0, 3.0], 2)
    assert c(0.5).shape == () and c(np.array(0.5)).shape == ()
    assert float(c(0.5)) == float(c(np.array([0.5]))[0])
