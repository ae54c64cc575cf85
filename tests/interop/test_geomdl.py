"""geomdl curves to and from knotwork, judged by geomdl's own evaluator
(``evaluate_single``) and made by geomdl's own fitting (``interpolate_curve``)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import knotwork as kw

pytest.importorskip("geomdl")
from geomdl import NURBS as GNURBS
from geomdl import BSpline as GBSpline
from geomdl import fitting

REL = 1e-12


def _values(g: Any, u: np.ndarray) -> np.ndarray:
    return np.array([g.evaluate_single(float(x)) for x in u])


def test_geomdl_evaluates_the_curves_knotwork_writes(
    curves: dict[str, list[kw.Curve]], parameters: Any, scale: Any
) -> None:
    every = [*curves["bspline"], *curves["nurbs"], *curves["bezier"]]
    for c in every:
        g = c.to_geomdl()
        assert isinstance(g, GNURBS.Curve) == isinstance(c, kw.NURBS)
        u = parameters(c)
        t, p, n = getattr(c, "knots", None), c.degree, getattr(c, "n_control", 0)
        # geomdl's basis functions divide by an empty first or last span of the domain
        # at that end (a ZeroDivisionError): those ends are left out for geomdl
        if t is not None and t[p] == t[p + 1]:
            u = u[1:]
        if t is not None and t[n - 1] == t[n]:
            u = u[:-1]
        assert np.abs(_values(g, u) - c(u)).max() <= REL * scale(c), c
    assert len(every) >= 100


def test_round_trips(curves: dict[str, list[kw.Curve]]) -> None:
    """Knots and polynomial points come back bit for bit; geomdl keeps a NURBS curve's
    points weighted, which come back bit for bit too (the Cartesian ones within an ulp)."""
    for c in curves["bspline"]:
        assert kw.BSpline.from_geomdl(c.to_geomdl(), periodic=c.periodic) == c
    for n in curves["nurbs"]:
        back = kw.NURBS.from_geomdl(n.to_geomdl(), periodic=n.periodic)
        np.testing.assert_array_equal(back.knots, n.knots)
        np.testing.assert_array_equal(back.weights, n.weights)
        np.testing.assert_array_equal(back.homogeneous.control_points, n.homogeneous.control_points)
        np.testing.assert_allclose(back.control_points, n.control_points, rtol=4e-16, atol=0)
    for b in curves["bezier"]:
        assert kw.BSpline.from_geomdl(b.to_geomdl()) == b.to_bspline()


def test_geomdl_interpolation_comes_in() -> None:
    pts = [[0, 0], [1, 2], [2, 2.5], [4, 1], [5, -1], [7, 0]]
    g = fitting.interpolate_curve(pts, 3)
    c = kw.BSpline.from_geomdl(g)
    u = np.linspace(0, 1, 101)
    np.testing.assert_allclose(c(u), _values(g, u), rtol=0, atol=1e-13)
    np.testing.assert_allclose(c(g.knotvector[3:-3]), _values(g, np.array(g.knotvector[3:-3])))


def test_a_geomdl_nurbs_circle_quadrant() -> None:
    g = GNURBS.Curve()
    g.degree = 2
    w = np.sqrt(2) / 2
    g.ctrlpts = [[1, 0], [1, 1], [0, 1]]
    g.weights = [1, w, 1]
    g.knotvector = [0, 0, 0, 1, 1, 1]
    c = kw.NURBS.from_geomdl(g)
    u = np.linspace(0, 1, 50)
    np.testing.assert_allclose(np.hypot(*c(u).T), 1, rtol=0, atol=4.5e-16)
    np.testing.assert_allclose(c(u), _values(g, u), rtol=0, atol=1e-15)
    with pytest.raises(kw.WeightError) as info:
        kw.BSpline.from_geomdl(g)
    assert info.value.rule == "polynomial"


def test_refusals() -> None:
    with pytest.raises(kw.DegreeError) as degree:
        kw.BSpline([0, 1, 2], [[0, 0], [1, 1]], 0).to_geomdl()
    assert (degree.value.argument, degree.value.rule) == ("degree", "peer_degree")
    with pytest.raises(TypeError):
        kw.BSpline.from_geomdl([[0, 0], [1, 1]])
    g = GBSpline.Curve(normalize_kv=False)
    g.degree = 1
    g.ctrlpts = [[0, 0], [1, 1], [2, 0]]
    g.knotvector = [0, 0, 1, 2, 2]
    with pytest.raises(kw.CurveError):  # an open curve marked closed: knotwork checks
        kw.BSpline.from_geomdl(g, periodic=True)
