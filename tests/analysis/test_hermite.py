"""Hermite interpolation with any number of derivatives at every point.

The reference is scipy's ``BPoly.from_derivatives`` (each piece the polynomial of
degree ``2m + 1`` with its ends' value and first ``m`` derivatives, in Bernstein form
by scipy's own construction): values and every derivative up to the degree at dense
parameters agree to ``1e-12`` of that derivative's size. The conditions themselves are
checked too: ``C^(r)(u_k) = D_{r,k}`` at every point, from both sides (the curve is
``C^m``), and the knots have the multiplicity that says so.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BPoly

import knotwork as kw
from knotwork import fit
from knotwork.errors import DegreeError, ParameterError, ShapeError

REL = 1e-12


def _data(rng: np.random.Generator, m: int, dim: int):  # type: ignore[no-untyped-def]
    n = int(rng.integers(2, 8))
    x = np.cumsum(rng.uniform(0.2, 1.5, n)) + rng.uniform(-3, 3)
    shape = (n,) if dim == 0 else (n, dim)
    q = rng.normal(size=shape)
    d = rng.normal(size=(m, *shape))
    return x, q, d


def _scipy(x, q, d):  # type: ignore[no-untyped-def]
    yi = [np.stack([q[k], *[d[r][k] for r in range(len(d))]]) for k in range(len(x))]
    return BPoly.from_derivatives(x, yi)


@pytest.mark.parametrize("m", [1, 2, 3, 4, 5])
def test_matches_scipy_from_derivatives(m):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([20261222, 164, m])
    for _ in range(8):
        dim = int(rng.integers(0, 4))
        x, q, d = _data(rng, m, dim)
        curve = fit.hermite(q, d if m > 1 or rng.random() < 0.5 else d[0], parametrization=x)
        assert curve.degree == 2 * m + 1
        ref = _scipy(x, q, d)
        u = np.linspace(x[0], x[-1], 401)
        for r in range(2 * m + 2):
            want = ref(u, r) if r else ref(u)
            scale = max(float(np.max(np.abs(want))), 1e-300)
            err = float(np.max(np.abs(curve(u, r) - want)))
            assert err <= REL * scale, (m, r, err, scale)


@pytest.mark.parametrize("m", [1, 2, 4, 6])
def test_the_conditions_hold_from_both_sides(m):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([20261222, 1641, m])
    x, q, d = _data(rng, m, 2)
    curve = fit.hermite(q, d, parametrization=x)
    # Interior knots of multiplicity m + 1: C^m and no more is asked of it.
    inner = curve.knots[2 * m + 2 : -(2 * m + 2)]
    assert np.array_equal(inner, np.repeat(x[1:-1], m + 1))
    left = np.nextafter(x, -np.inf)
    dense = np.linspace(x[0], x[-1], 401)
    ref = _scipy(x, q, d)
    for r in range(m + 1):
        want = q if r == 0 else d[r - 1]
        # The size of the r-th derivative over the curve (scipy's): what evaluating it
        # from differences of control points rounds against.
        scale = float(np.max(np.abs(ref(dense, r))))
        np.testing.assert_allclose(curve(x, r), want, rtol=0, atol=REL * scale)
        # The left limits: the previous piece meets the same conditions (one ulp
        # to the left moves the value by about the next derivative times that ulp).
        np.testing.assert_allclose(curve(left[1:], r), want[1:], rtol=0, atol=REL * scale)


def test_exact_for_polynomials_of_its_degree():
    x = np.array([-1.0, 0.25, 0.5, 2.0])
    coefficients = [0.5, -1, 2, 0.25, -3, 1, 0.75, -0.5]  # degree 7
    poly = np.polynomial.Polynomial(coefficients)
    d = [poly.deriv(r)(x) for r in (1, 2, 3)]
    curve = fit.hermite(poly(x), d, parametrization=x)
    u = np.linspace(-1, 2, 101)
    size, h = float(np.abs(curve.control_points).max()), float(np.diff(x).min())
    for r in range(8):
        # The rounding of the r-th derivative taken from control-point differences:
        # a few ulps of the control points times d (d - 1) ... (d - r + 1) / h^r.
        bound = 16 * np.finfo(float).eps * size * np.prod([(7 - i) / h for i in range(r)])
        np.testing.assert_allclose(curve(u, r), poly.deriv(r)(u), rtol=0, atol=bound)


def test_a_higher_degree_is_the_same_curve_elevated():
    rng = np.random.default_rng(5)
    x, q, d = _data(rng, 2, 2)
    base = fit.hermite(q, d, parametrization=x)
    high = fit.hermite(q, d, parametrization=x, degree=8)
    assert high.degree == 8
    assert np.array_equal(high.knots[9:-9], np.repeat(x[1:-1], 8 - 2))
    u = np.linspace(x[0], x[-1], 301)
    for r in range(4):
        want = base(u, r)
        np.testing.assert_allclose(high(u, r), want, rtol=0, atol=1e-10 * np.abs(want).max())


def test_first_derivatives_keep_the_cubic():
    # The m = 1 form is scipy's CubicHermiteSpline, as before.
    from scipy.interpolate import CubicHermiteSpline

    x = np.array([0.0, 0.4, 1.0, 1.7])
    y, dy = np.sin(3 * x), 3 * np.cos(3 * x)
    curve = fit.hermite(y, dy, parametrization=x)
    u = np.linspace(0, 1.7, 201)
    np.testing.assert_allclose(curve(u), CubicHermiteSpline(x, y, dy)(u), rtol=0, atol=1e-15)


def test_refusals_name_the_argument():
    x = np.array([0.0, 1.0, 2.0])
    q = x**2
    with pytest.raises(DegreeError) as info:
        fit.hermite(q, [2 * x, 2 + 0 * x], parametrization=x, degree=4)
    assert (info.value.argument, info.value.rule, info.value.value) == (
        "degree",
        "degree_at_least",
        4,
    )
    with pytest.raises(ShapeError) as shape:
        fit.hermite(q, np.zeros((2, 4)), parametrization=x)
    assert (shape.value.argument, shape.value.rule) == ("derivatives", "shape")
    with pytest.raises(ShapeError):
        fit.hermite(q, np.zeros((0, 3)), parametrization=x)
    with pytest.raises(ParameterError) as nan:
        fit.hermite(q, [2 * x, [0, np.nan, 0]], parametrization=x)
    assert nan.value.argument == "derivatives"
    with pytest.raises(ParameterError):
        fit.hermite(q, [2 * x], parametrization=[0.0, 1.0, 1.0])
    with pytest.raises(DegreeError):
        fit.hermite(q, 2 * x, parametrization=x, degree=10**6)


def test_results_are_immutable_and_inputs_untouched():
    x = np.array([0.0, 1.0, 3.0])
    q, d = x**3, np.stack([3 * x**2, 6 * x])
    keep = d.copy()
    curve = fit.hermite(q, d, parametrization=x)
    assert isinstance(curve, kw.BSpline)
    assert np.array_equal(d, keep)
    with pytest.raises(ValueError):
        curve.control_points[0] = 1.0
