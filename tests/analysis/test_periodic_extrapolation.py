"""``extrapolate="periodic"`` on every call that takes ``extrapolate``, against scipy.

scipy's ``BSpline(t, c, k, extrapolate='periodic')`` wraps ``x`` into the base
interval, ``t[k] + (x - t[k]) % (t[n] - t[k])`` (numpy's floored remainder), and
evaluates there. knotwork's wrap must give the same parameter bit for bit (checked
against that numpy expression, evaluated by knotwork), and the values must be scipy's
to rounding (``1e-12`` of the largest value scipy gives at those parameters) on random splines
of degrees 0-7, clamped and unclamped, with repeated knots, at parameters far outside
the domain, at exact multiples of the period and one ulp either side of them.

Where scipy's remainder rounds up to the period, ``t[k] + r`` may land one ulp past
``t[n]``: scipy answers NaN there (outside its base interval), knotwork the left limit
at ``t[n]``. And at ``t[n]`` scipy evaluates the empty interval next to a repeated end
knot (docs/analysis.md): those parameters are compared with knotwork's own value at
the end instead.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline as ScipyBSpline

import knotwork as kw
from knotwork.errors import ParameterError

DEGREES = range(8)
PER_DEGREE = 12
REL = 1e-12


def _numpy_wrap(u: np.ndarray, a: float, b: float) -> np.ndarray:
    """scipy's wrap, with the one-ulp overshoot held at ``b``."""
    return np.minimum(a + (u - a) % (b - a), b)


def _parameters(rng: np.random.Generator, a: float, b: float) -> np.ndarray:
    period = b - a
    multiples = a + period * np.arange(-7, 8)
    far = rng.uniform(-1e3, 1e3, 40) * period + a
    huge = np.array([a + 1e6 * period + 0.3 * period, a - 3.7e7 * period])
    ulps = np.concatenate([np.nextafter(multiples, np.inf), np.nextafter(multiples, -np.inf)])
    inside = rng.uniform(a, b, 10)
    return np.concatenate([multiples, ulps, far, huge, inside])


def _cases(spline, p):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([20261222, 162, p])
    for i in range(PER_DEGREE):
        knots, c = spline(rng, p, int(rng.integers(0, 3)))
        yield i, rng, knots, c


@pytest.mark.parametrize("p", DEGREES)
def test_periodic_values_match_scipy(spline, p):  # type: ignore[no-untyped-def]
    for i, rng, t, c in _cases(spline, p):
        curve = kw.BSpline(t, c, p)
        n = len(t) - p - 1
        a, b = float(t[p]), float(t[n])
        u = _parameters(rng, a, b)
        w = _numpy_wrap(u, a, b)
        ref_spline = ScipyBSpline(t, c, p, extrapolate="periodic")
        for nu in range(p + 2):
            got = curve(u, nu, extrapolate="periodic")
            # The wrap is scipy's, bit for bit.
            assert np.array_equal(got, curve(w, nu)), (i, nu)
            ref = ref_spline(u, nu)
            # scipy's NaN one ulp past t[n], and its empty end interval at t[n].
            trusted = np.isfinite(ref).reshape(len(u), -1).all(axis=1)
            if t[n - 1] == t[n]:
                trusted &= w != b
            scale = max(float(np.max(np.abs(ref[trusted]), initial=0.0)), 1e-300)
            err = np.max(np.abs(got[trusted] - ref[trusted]), initial=0.0)
            assert err <= REL * scale, (i, nu, err, scale)
            assert np.isfinite(got).all()


@pytest.mark.parametrize("p", [0, 1, 3, 5, 7])
def test_derivatives_all_orders_periodic(spline, p):  # type: ignore[no-untyped-def]
    for _, rng, t, c in _cases(spline, p):
        curve = kw.BSpline(t, c, p)
        a, b = curve.domain
        u = _parameters(rng, a, b)
        every = curve.derivatives(u, p + 1, extrapolate="periodic")
        assert np.array_equal(every, curve.derivatives(_numpy_wrap(u, a, b), p + 1))


def test_one_parameter_one_answer():
    rng = np.random.default_rng(7)
    t = np.sort(rng.uniform(-2, 3, 12))
    curve = kw.BSpline(t, rng.normal(size=(8, 2)), 3)
    # Past FILL_EMPTY_FROM the batch takes the in-place path: still the same answers.
    u = rng.uniform(-40, 40, 5000)
    batch = curve(u, extrapolate="periodic")
    single = np.array([curve(float(x), extrapolate="periodic") for x in u[:300]])
    assert np.array_equal(batch[:300], single)
    assert np.array_equal(batch, curve(u[::-1], extrapolate="periodic")[::-1])
    grid = curve(u[:600].reshape(20, 30), 2, extrapolate="periodic")
    assert np.array_equal(grid.reshape(600, 2), curve(u[:600], 2, extrapolate="periodic"))
    out = np.empty((5000, 2))
    assert curve(u, extrapolate="periodic", out=out) is out
    assert np.array_equal(out, batch)


def test_closed_curves_wrap_the_same_whatever_the_flag():
    ring = kw.BSpline.closed([[1, 0], [0, 1], [-1, 0], [0, -1]], 3)
    u = np.linspace(-9, 13, 301)
    assert np.array_equal(ring(u, extrapolate="periodic"), ring(u))
    assert np.array_equal(ring(u, 2, extrapolate="periodic"), ring(u, 2))


def test_bezier_and_nurbs():
    rng = np.random.default_rng(11)
    bez = kw.Bezier(rng.normal(size=(5, 2)))
    u = np.concatenate([rng.uniform(-30, 30, 50), np.arange(-4.0, 5.0)])
    w = u % 1.0
    assert np.array_equal(bez(u, extrapolate="periodic"), bez(w))
    assert np.array_equal(bez(u, 3, extrapolate="periodic"), bez(w, 3))
    levels = bez.de_casteljau(2.25, extrapolate="periodic")
    assert all(np.array_equal(x, y) for x, y in zip(levels, bez.de_casteljau(0.25)))

    t = np.array([0, 0, 0, 0.3, 0.5, 0.9, 1, 1, 1.0])
    pts, weights = rng.normal(size=(6, 2)), rng.uniform(0.5, 2, 6)
    rational = kw.NURBS(t, pts, weights, 2)
    got = rational(u, extrapolate="periodic")
    assert np.array_equal(got, rational(_numpy_wrap(u, 0.0, 1.0)))
    # scipy as the rational curve's reference: sum w_i p_i N_i / sum w_i N_i.
    num = ScipyBSpline(t, pts * weights[:, None], 2, extrapolate="periodic")(u)
    den = ScipyBSpline(t, weights, 2, extrapolate="periodic")(u)
    np.testing.assert_allclose(got, num / den[:, None], rtol=0, atol=1e-13)
    assert np.array_equal(
        rational.derivatives(u, 2, extrapolate="periodic"),
        rational.derivatives(_numpy_wrap(u, 0.0, 1.0), 2),
    )


@pytest.mark.parametrize("p", [0, 2, 3, 6])
def test_basis_sparse_periodic_matches_scipy_design_matrix(spline, p):  # type: ignore[no-untyped-def]
    for _, rng, t, _c in _cases(spline, p):
        n = len(t) - p - 1
        if t[n - 1] == t[n]:
            continue  # scipy's empty end interval at t[n] (see the module docstring)
        a, b = float(t[p]), float(t[n])
        u = _parameters(rng, a, b)
        ours = kw.basis_sparse(t, p, u, extrapolate="periodic").to_dense()
        ref = ScipyBSpline.design_matrix(u, t, p, extrapolate="periodic").toarray()
        ok = np.isfinite(ref).all(axis=1)
        np.testing.assert_allclose(ours[ok], ref[ok], rtol=0, atol=1e-12)
        assert np.array_equal(ours, kw.basis_sparse(t, p, _numpy_wrap(u, a, b)).to_dense())


@pytest.mark.parametrize("flag", ["no", "yes", "Periodic", "periodic ", 1, 0, None, 2.0])
def test_strict_flag(flag):  # type: ignore[no-untyped-def]
    curve = kw.BSpline.clamped([[0, 0], [1, 2], [3, 0]], 2)
    calls = [
        lambda: curve(0.5, extrapolate=flag),
        lambda: curve(0.5, 1, extrapolate=flag),
        lambda: curve.derivatives(0.5, 1, extrapolate=flag),
        lambda: kw.Bezier([0, 1, 0]).de_casteljau(0.5, extrapolate=flag),
        lambda: kw.basis_sparse([0, 0, 1, 1], 1, [0.5], extrapolate=flag),
        lambda: curve.integrate(0, 1, extrapolate=flag),
    ]
    for call in calls:
        with pytest.raises(ParameterError) as info:
            call()
        assert info.value.argument == "extrapolate"
        assert info.value.rule == "one_of"
        assert info.value.value == flag


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_parameters_refused(bad):  # type: ignore[no-untyped-def]
    curve = kw.BSpline.clamped([0, 1, 3, 2], 2)
    with pytest.raises(ParameterError) as info:
        curve([0.5, bad], extrapolate="periodic")
    assert info.value.argument == "u"
    with pytest.raises(ParameterError):
        kw.basis_sparse([0, 0, 1, 1], 1, [bad], extrapolate="periodic")


def test_one_ulp_below_the_start_is_the_end_where_scipy_answers_nan():
    # a + (b - a) rounds above b here: one ulp below a, the remainder is the whole
    # period, and scipy evaluates past t[n] (NaN). knotwork answers the left limit at
    # b, what the exact remainder (just under the period) approaches.
    a, b = -1.2436755059250773, 1.1772959800209328
    assert a + (b - a) > b
    t = np.array([a, a, a, b, b, b])
    c = np.array([1.0, 2.0, 3.0])
    x = np.nextafter(a, -np.inf)
    assert np.isnan(ScipyBSpline(t, c, 2, extrapolate="periodic")(x))
    curve = kw.BSpline(t, c, 2)
    assert curve(x, extrapolate="periodic") == curve(b) == 3.0
