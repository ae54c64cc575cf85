"""Knot insertion on curves that are not closed but have periodic knots
(``insert_knot(u, times, periodic=True)``), against FITPACK.

scipy's ``insert(x, tck, m, per=True)`` runs FITPACK's ``insert`` with ``iopt = 1``:
Boehm's insertion, then the periodic boundary conditions imposed on the side the new
knot reached (the first ``k`` coefficients and knots copied from the other end, or the
last ``k``). knotwork computes the same thing in its core: the knots and coefficients
must be FITPACK's (to ``1e-14`` of their size; they agree bit for bit in practice) and
the values of the two splines too, on random periodic knots, with coefficients that
wrap (a periodic spline: the curve is unchanged) and that do not (the curve changes
near the ends exactly as FITPACK changes it), at random points, at knots and at the
domain's ends, inserted up to ``degree`` times. FITPACK's refusal (too few interior
knots on either side of ``x``) is a typed error here.

scipy's ``insert`` of a parametric tck ignores ``per`` (it recurses without it), so
curves are checked coordinate by coordinate against scalar calls. scipy's own
``BSpline.insert_knot`` on a periodic BSpline, a Python port of the same routine,
differs from FITPACK by one index in the test for the end side: where the coefficients
do not wrap its answer can differ; the FITPACK routine is the reference.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import insert, splev

import knotwork as kw
from knotwork.errors import KnotError, ParameterError

DEGREES = range(1, 6)  # FITPACK's k <= 5


def _periodic_knots(rng: np.random.Generator, p: int) -> np.ndarray:
    """``N + 2p + 1`` knots with ``t[i + N] = t[i] + P`` (``N`` distinct points)."""
    nn = 2 * p + int(rng.integers(1, 6))  # enough interior knots for most x
    gaps = rng.uniform(0.2, 1.0, nn)
    if rng.random() < 0.3:
        gaps[int(rng.integers(nn))] = 0.0  # a double knot inside
    start = rng.uniform(-5, 5)
    one = start + np.concatenate([[0.0], np.cumsum(gaps)])  # t[p] .. t[p + N]
    period = one[-1] - one[0]
    before = one[nn - p : nn] - period
    after = one[1 : p + 1] + period
    return np.concatenate([before, one, after])


def _coefficients(rng: np.random.Generator, nn: int, p: int, wrap: bool) -> np.ndarray:
    c = rng.normal(size=nn + p)
    if wrap:
        c[nn:] = c[:p]
    return c


def _fitpack(x: float, t: np.ndarray, c: np.ndarray, p: int, m: int):  # type: ignore[no-untyped-def]
    padded = np.concatenate([c, np.zeros(p + 1)])  # FITPACK's len(c) == len(t)
    tt, cc, _ = insert(x, (t, padded, p), m, per=True)
    return tt, cc[: len(tt) - p - 1]


def _targets(rng: np.random.Generator, t: np.ndarray, p: int) -> list[float]:
    n = len(t) - p - 1
    inner = [float(v) for v in np.unique(t[p + 1 : n])]
    return [float(t[p]), float(t[n]), *inner, *rng.uniform(t[p], t[n], 6).tolist()]


@pytest.mark.parametrize("p", DEGREES)
@pytest.mark.parametrize("wrap", [True, False])
def test_matches_fitpack(p, wrap):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng([20261222, 163, p, wrap])
    checked = 0
    for _ in range(6):
        t = _periodic_knots(rng, p)
        nn = len(t) - 2 * p - 1
        c = _coefficients(rng, nn, p, wrap)
        curve = kw.BSpline(t, c, p)
        for x in _targets(rng, t, p):
            room = p - int(np.sum(t == x))
            for m in range(1, max(room, 0) + 1):
                try:
                    tt, cc = _fitpack(x, t, c, p, m)
                except ValueError:
                    with pytest.raises(KnotError) as info:
                        curve.insert_knot(x, m, periodic=True)
                    assert (info.value.argument, info.value.rule) == ("knots", "at_least")
                    continue
                got = curve.insert_knot(x, m, periodic=True)
                scale = max(float(np.abs(c).max()), 1.0)
                np.testing.assert_allclose(got.knots, tt, rtol=0, atol=1e-14 * np.abs(t).max())
                np.testing.assert_allclose(got.control_points, cc, rtol=0, atol=1e-14 * scale)
                # Not the domain's end: FITPACK's splev evaluates there in an empty
                # interval where the end knot was inserted (docs/analysis.md).
                u = np.linspace(tt[p], tt[len(tt) - p - 1], 57)[:-1]
                np.testing.assert_allclose(
                    got(u),
                    splev(u, (tt, np.r_[cc, np.zeros(p + 1)], p)),
                    rtol=0,
                    atol=1e-13 * scale,
                )
                if wrap:  # a periodic spline: the same curve, still periodic
                    np.testing.assert_allclose(got(u), curve(u), rtol=0, atol=1e-13 * scale)
                    n2 = len(tt) - 2 * p - 1
                    np.testing.assert_allclose(
                        got.control_points[n2:], got.control_points[:p], rtol=0, atol=1e-14 * scale
                    )
                checked += 1
    assert checked > 20


def test_curves_coordinate_by_coordinate():
    rng = np.random.default_rng(31)
    p = 3
    t = _periodic_knots(rng, p)
    nn = len(t) - 2 * p - 1
    c = rng.normal(size=(nn + p, 3))
    curve = kw.BSpline(t, c, p)
    for x in (float(t[p]) + 0.1, float(t[len(t) - p - 1]) - 0.05):
        got = curve.insert_knot(x, 2, periodic=True)
        for j in range(3):
            tt, cc = _fitpack(x, t, c[:, j], p, 2)
            np.testing.assert_allclose(got.knots, tt, rtol=0, atol=1e-14)
            np.testing.assert_allclose(got.control_points[:, j], cc, rtol=0, atol=1e-14)


def test_too_few_interior_knots_is_refused_as_fitpack_refuses():
    # Period 4 on the integer knots -3 .. 7, degree 3: FITPACK refuses x in [1, 3).
    t = np.arange(-3.0, 8.0)
    c = np.arange(7.0)
    curve = kw.BSpline(t, c, 3)
    before = (curve.knots.copy(), curve.control_points.copy())
    for x in (1.0, 2.5):
        with pytest.raises(ValueError):
            _fitpack(x, t, c, 3, 1)
        with pytest.raises(KnotError) as info:
            curve.insert_knot(x, periodic=True)
        assert (info.value.argument, info.value.rule, info.value.value) == ("knots", "at_least", 2)
    assert np.array_equal(curve.knots, before[0])
    assert np.array_equal(curve.control_points, before[1])
    tt, _ = _fitpack(0.5, t, c, 3, 1)
    np.testing.assert_array_equal(curve.insert_knot(0.5, periodic=True).knots, tt)


def test_refusals_and_other_curves():
    clamped = kw.BSpline.clamped([0.0, 1.0, 3.0, 2.0, 1.0], 2)
    with pytest.raises(KnotError) as wrapless:
        clamped.insert_knot(0.5, periodic=True)
    assert wrapless.value.argument == "knots"
    t = np.arange(-2.0, 7.0)
    curve = kw.BSpline(t, np.arange(6.0), 2)
    with pytest.raises(ParameterError) as flag:
        curve.insert_knot(1.0, periodic="no")  # type: ignore[arg-type]
    assert (flag.value.argument, flag.value.rule) == ("periodic", "bool")
    with pytest.raises(kw.errors.DomainError):
        curve.insert_knot(4.5, periodic=True)
    # A closed curve is periodic already: the same as its ordinary insertion.
    ring = kw.BSpline.closed([[1, 0], [0, 1], [-1, 0], [0, -1]], 3)
    assert ring.insert_knot(0.3, periodic=True) == ring.insert_knot(0.3)
    rational = kw.NURBS(t, np.arange(6.0), np.ones(6), 2)
    with pytest.raises(ParameterError) as nurbs:
        rational.insert_knot(1.0, periodic=True)
    assert (nurbs.value.argument, nurbs.value.rule) == ("periodic", "bspline")
