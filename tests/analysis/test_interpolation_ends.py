"""Interpolation end conditions against scipy and against the conditions themselves.

scipy's ``make_interp_spline`` takes one list of ``(order, value)`` pairs per end and
puts the knots at the data when the conditions number ``degree - 1``; knotwork must
give the same curve, and the curve must meet each condition (the derivative at the end
equals what was asked), checked with scipy's own evaluator of knotwork's knots and
coefficients. Hermite interpolation against ``CubicHermiteSpline``; periodic
interpolation with ``degree >= n_points`` against ``bc_type="periodic"``; degree 0
against the nearest-neighbour rule.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline as ScipyBSpline
from scipy.interpolate import CubicHermiteSpline, make_interp_spline

import knotwork as kw
import knotwork.fit
from knotwork.errors import ParameterError, ShapeError


def _data(m: int = 9, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng([16, 4, seed])
    x = np.sort(rng.uniform(0, 1, m))
    x[0], x[-1] = 0.0, 1.0
    return x, np.sin(5 * x) + 0.3 * rng.normal(size=m)


def _scipy_of(curve: kw.BSpline) -> ScipyBSpline:
    return ScipyBSpline(curve.knots, curve.control_points, curve.degree)


CASES = [
    (3, ("natural", "clamped"), ([(2, 0.0)], [(1, 0.0)])),
    (3, ([(1, 2.0)], "natural"), ([(1, 2.0)], [(2, 0.0)])),
    (2, ([(2, 1.5)], None), ([(2, 1.5)], None)),
    (2, (None, [(1, -1.0)]), (None, [(1, -1.0)])),
    (4, ([(2, 0.5)], [(1, 1.0), (2, -3.0)]), ([(2, 0.5)], [(1, 1.0), (2, -3.0)])),
    (5, ([(1, 1.0), (2, 0.0)], [(2, 2.0), (3, 1.0)]), ([(1, 1.0), (2, 0.0)], [(2, 2.0), (3, 1.0)])),
    (5, ([(2, 0.0), (4, 0.0)], [(1, 0.0), (3, 0.0)]), ([(2, 0.0), (4, 0.0)], [(1, 0.0), (3, 0.0)])),
    (
        6,
        ([(2, 1.0), (3, 0.0)], [(1, 0.0), (2, 0.0), (3, 0.0)]),
        ([(2, 1.0), (3, 0.0)], [(1, 0.0), (2, 0.0), (3, 0.0)]),
    ),
]


@pytest.mark.parametrize(("k", "ours", "theirs"), CASES)
def test_end_conditions_match_scipy(k, ours, theirs):  # type: ignore[no-untyped-def]
    x, y = _data(12, k)
    curve = kw.fit.interpolate(y, k, parametrization=x, bc_type=ours)
    ref = make_interp_spline(x, y, k=k, bc_type=theirs)
    np.testing.assert_allclose(curve.knots, ref.t, rtol=0, atol=1e-15)
    z = np.linspace(0, 1, 401)
    np.testing.assert_allclose(curve(z), ref(z), rtol=0, atol=1e-10)
    # The conditions themselves, by scipy's evaluator of knotwork's spline.
    mine = _scipy_of(curve)
    np.testing.assert_allclose(mine(x), y, rtol=0, atol=1e-11)
    for end, conds in zip((0.0, 1.0), theirs):
        for order, value in conds or []:
            assert abs(mine(end, nu=order) - value) <= 1e-8 * max(1.0, abs(value))


def test_vector_end_conditions_per_end():
    x, y = _data(10, 1)
    pts = np.c_[y, np.cos(3 * x)]
    curve = kw.fit.interpolate(pts, 3, parametrization=x, bc_type=([(1, [1.0, 0.0])], "natural"))
    ref = make_interp_spline(x, pts, k=3, bc_type=([(1, [1.0, 0.0])], [(2, [0.0, 0.0])]))
    z = np.linspace(0, 1, 101)
    np.testing.assert_allclose(curve(z), ref(z), rtol=0, atol=1e-10)


@pytest.mark.parametrize("dim", [0, 2])
def test_hermite_matches_cubic_hermite_spline(dim):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 6, dim])
    x = np.sort(rng.uniform(0, 3, 15))
    shape = (15,) if dim == 0 else (15, dim)
    y, dy = rng.normal(size=shape), rng.normal(size=shape)
    curve = kw.fit.hermite(y, dy, parametrization=x)
    ref = CubicHermiteSpline(x, y, dy)
    z = np.linspace(x[0], x[-1], 777)
    np.testing.assert_allclose(curve(z), ref(z), rtol=0, atol=1e-12)
    # C(u_k) = Q_k, C'(u_k) = D_k: by scipy's evaluator of knotwork's spline.
    mine = _scipy_of(curve)
    np.testing.assert_allclose(mine(x), y, rtol=0, atol=1e-12)
    np.testing.assert_allclose(mine(x[:-1], nu=1), dy[:-1], rtol=0, atol=1e-11)
    assert curve.degree == 3 and len(curve.control_points) == 2 * len(x)


@pytest.mark.parametrize(("k", "n"), [(3, 2), (3, 3), (5, 3), (5, 4), (7, 5), (4, 3)])
def test_periodic_with_degree_at_least_n_points(k, n):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([16, 7, k, n])
    u = np.concatenate([[0.0], np.sort(rng.uniform(0.1, 0.9, n - 1)), [1.0]])
    pts = rng.normal(size=(n, 2))
    curve = kw.fit.interpolate(pts, k, parametrization=u, closed=True)
    assert curve.periodic
    # Through every point and back to the first, C^(k-1) across the seam.
    np.testing.assert_allclose(curve(u[:-1]), pts, rtol=0, atol=1e-10)
    a, b = curve.domain
    da = curve.derivatives(a, k - 1)
    db = _scipy_of(curve)
    for order in range(k):
        np.testing.assert_allclose(
            da[order], db(b, nu=order), rtol=0, atol=1e-8 * (1 + np.abs(da[order]).max())
        )
    if k % 2 == 1:  # odd degree: knots at the parameters, as scipy's periodic knots
        ref = make_interp_spline(u, np.r_[pts, pts[:1]], k=k, bc_type="periodic")
        z = np.linspace(0, 1, 301)
        np.testing.assert_allclose(curve(z), ref(z), rtol=0, atol=1e-9)


def test_degree_zero_is_nearest_neighbour():
    x, y = _data(8, 3)
    curve = kw.fit.interpolate(y, 0, parametrization=x)
    np.testing.assert_array_equal(curve(x), y)
    mids = (x[1:] + x[:-1]) / 2
    np.testing.assert_array_equal(curve.knots, np.r_[x[0], mids, x[-1]])
    rng = np.random.default_rng(5)
    z = rng.uniform(0, 1, 500)
    z = z[np.min(np.abs(z[:, None] - mids[None, :]), axis=1) > 1e-9]  # not on a tie
    nearest = y[np.argmin(np.abs(z[:, None] - x[None, :]), axis=1)]
    np.testing.assert_array_equal(curve(z), nearest)


@pytest.mark.parametrize(
    ("kwargs", "error", "argument"),
    [
        ({"degree": 3, "bc_type": ("natural", "free")}, ParameterError, "bc_type"),
        ({"degree": 3, "bc_type": ([(1, [1.0, 2.0])], None)}, ShapeError, "bc_type"),
        ({"degree": 3, "bc_type": ("natural",)}, ParameterError, "bc_type"),
        ({"degree": 0, "end_derivatives": (1.0, None)}, kw.errors.DegreeError, "degree"),
    ],
)
def test_bad_input(kwargs, error, argument):  # type: ignore[no-untyped-def]
    x, y = _data(8, 2)
    with pytest.raises(error) as err:
        kw.fit.interpolate(y, parametrization=x, **kwargs)
    assert err.value.argument == argument


def test_hermite_bad_input():
    with pytest.raises(ShapeError) as err:
        kw.fit.hermite([0.0, 1.0, 2.0], [1.0, 1.0], parametrization=[0, 1, 2])
    assert err.value.argument == "derivatives"
    with pytest.raises(ParameterError):
        kw.fit.hermite([0.0, 1.0], [1.0, float("nan")], parametrization=[0, 1])
