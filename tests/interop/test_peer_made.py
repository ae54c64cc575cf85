"""The other way round: random curves that each peer makes with its own constructors
(degrees 1 to 7, clamped, periodic, rational), brought into knotwork and evaluated by
knotwork, against the peer's own evaluator; and back out, the peer's data unchanged."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import knotwork as kw

REL = 1e-12


def _agree(c: kw.Curve, values: np.ndarray, u: np.ndarray) -> None:
    size = max(1.0, float(np.abs(values).max()))
    assert np.abs(c(u) - values).max() <= REL * size, c


@pytest.mark.parametrize("k", range(1, 8))
def test_scipy_made(k: int) -> None:
    si = pytest.importorskip("scipy.interpolate")
    rng = np.random.default_rng(k)
    x = np.sort(rng.uniform(-2, 5, 14))
    spl = si.make_interp_spline(x, rng.normal(size=(14, 3)), k=k)
    c = kw.BSpline.from_scipy(spl)
    u = np.unique(np.concatenate([np.linspace(x[0], x[-1], 80), spl.t[k:-k]]))
    _agree(c, spl(u), u)
    back = c.to_scipy()
    assert np.array_equal(back.t, spl.t) and np.array_equal(back.c, spl.c) and back.k == k
    if k % 2 and k > 1:  # scipy's periodic interpolation (k = 1 comes back open)
        y = rng.normal(size=(14, 2))
        y[-1] = y[0]
        closed = si.make_interp_spline(x, y, k=k, bc_type="periodic")
        d = kw.BSpline.from_scipy(closed)
        assert d.periodic and closed.extrapolate == "periodic"
        far = np.linspace(x[0] - 20, x[-1] + 20, 300)
        size = max(1.0, float(np.abs(y).max()))
        assert np.abs(d(far, extrapolate=True) - closed(far)).max() <= 10 * REL * size


def _rhino_curve(rng: np.random.Generator, degree: int, periodic: bool, rational: bool) -> Any:
    r3 = pytest.importorskip("rhino3dm")
    pts = r3.Point3dList(9)
    for x, y, z in rng.normal(size=(9, 3)):
        pts.Add(x, y, z)
    rc = r3.NurbsCurve.Create(periodic, degree, pts)
    for i in range(len(rc.Knots)):  # non-uniform knots, same order
        rc.Knots[i] = rc.Knots[i] * 1.7 + 0.1 * rc.Knots[i] ** 2
    if rational:
        n, p = len(rc.Points), degree
        rc.Points.MakeRational()
        w = rng.uniform(0.3, 3, n)
        if periodic:
            w[n - p :] = w[:p]
        for i in range(n):
            q = rc.Points[i]
            rc.Points[i] = r3.Point4d(q.X * w[i], q.Y * w[i], q.Z * w[i], w[i])
    return rc


@pytest.mark.parametrize("degree", range(1, 8))
@pytest.mark.parametrize("periodic", [False, True])
@pytest.mark.parametrize("rational", [False, True])
def test_rhino_made(degree: int, periodic: bool, rational: bool) -> None:
    rng = np.random.default_rng(degree + 10 * periodic + 100 * rational)
    rc = _rhino_curve(rng, degree, periodic, rational)
    assert rc.IsValid and rc.IsRational == rational
    c = kw.NURBS.from_rhino(rc)
    assert c.periodic == rc.IsPeriodic
    a, b = rc.Domain.T0, rc.Domain.T1
    inner = np.array([rc.Knots[i] for i in range(len(rc.Knots))])
    u = np.unique(np.concatenate([np.linspace(a, b, 80), inner[(inner >= a) & (inner <= b)]]))
    values = np.array([[q.X, q.Y, q.Z] for q in (rc.PointAt(float(x)) for x in u)])
    _agree(c, values, u)
    back = c.to_rhino()
    assert [back.Knots[i] for i in range(len(back.Knots))] == inner.tolist()
    for i in range(len(rc.Points)):  # homogeneous points, bit for bit
        assert back.Points[i] == rc.Points[i]


def _occt_curve(rng: np.random.Generator, degree: int, periodic: bool, rational: bool) -> Any:
    pytest.importorskip("OCP")
    from OCP.collections import Array1_gp_Pnt, HArray1_gp_Pnt
    from OCP.GeomAPI import GeomAPI_Interpolate, GeomAPI_PointsToBSpline
    from OCP.gp import gp_Pnt

    pts = rng.normal(size=(9, 3))
    if periodic:
        harray = HArray1_gp_Pnt(1, 9)
        for i, q in enumerate(pts):
            harray.SetValue(i + 1, gp_Pnt(*map(float, q)))
        fit = GeomAPI_Interpolate(harray, True, 1e-9)
        fit.Perform()
        g = fit.Curve()  # cubic; raising the degree makes interior multiplicities
        if degree > 3:
            g.IncreaseDegree(degree)
    else:
        array = Array1_gp_Pnt(1, 9)
        for i, q in enumerate(pts):
            array.SetValue(i + 1, gp_Pnt(*map(float, q)))
        g = GeomAPI_PointsToBSpline(array, degree, degree).Curve()
        if g.Degree() < degree:  # the approximation may settle lower: raise it
            g.IncreaseDegree(degree)
    if rational:
        for i in range(1, g.NbPoles() + 1):
            g.SetWeight(i, float(rng.uniform(0.3, 3)))
    return g


@pytest.mark.parametrize("degree", range(1, 8))
@pytest.mark.parametrize("periodic", [False, True])
@pytest.mark.parametrize("rational", [False, True])
def test_occt_made(degree: int, periodic: bool, rational: bool) -> None:
    if periodic and degree < 3:
        pytest.skip("OCCT's periodic interpolation is cubic; its degree only goes up")
    rng = np.random.default_rng(degree + 10 * periodic + 100 * rational)
    g = _occt_curve(rng, degree, periodic, rational)
    assert g.Degree() == degree and g.IsPeriodic() == periodic and g.IsRational() == rational
    c = kw.NURBS.from_occt(g)
    knots = [g.Knot(i) for i in range(1, g.NbKnots() + 1)]
    u = np.unique(np.concatenate([np.linspace(g.FirstParameter(), g.LastParameter(), 80), knots]))
    values = np.array([[p.X(), p.Y(), p.Z()] for p in (g.Value(float(x)) for x in u)])
    _agree(c, values, u)
    back = c.to_occt()
    assert [back.Knot(i) for i in range(1, back.NbKnots() + 1)] == knots
    assert [back.Multiplicity(i) for i in range(1, back.NbKnots() + 1)] == [
        g.Multiplicity(i) for i in range(1, g.NbKnots() + 1)
    ]
    for i in range(1, g.NbPoles() + 1):
        assert back.Pole(i).IsEqual(g.Pole(i), 0.0) and back.Weight(i) == g.Weight(i)


@pytest.mark.parametrize("degree", range(1, 8))
@pytest.mark.parametrize("rational", [False, True])
def test_geomdl_made(degree: int, rational: bool) -> None:
    pytest.importorskip("geomdl")
    from geomdl import NURBS as GNURBS
    from geomdl import fitting, knotvector

    rng = np.random.default_rng(degree + 100 * rational)
    pts = rng.normal(size=(10, 3)).tolist()
    if rational:
        g = GNURBS.Curve()
        g.degree = degree
        g.ctrlpts = pts
        g.weights = rng.uniform(0.3, 3, 10).tolist()
        g.knotvector = knotvector.generate(degree, 10)
    else:
        g = fitting.interpolate_curve(pts, degree)
    c = kw.NURBS.from_geomdl(g)
    kv = np.array(g.knotvector)
    u = np.unique(np.concatenate([np.linspace(0, 1, 80), kv[degree:-degree]]))
    _agree(c, np.array([g.evaluate_single(float(x)) for x in u]), u)
    back = c.to_geomdl()
    assert back.knotvector == g.knotvector
    np.testing.assert_array_equal(
        np.array(back.ctrlptsw if rational else back.ctrlpts),
        np.array(g.ctrlptsw if rational else g.ctrlpts),
    )
