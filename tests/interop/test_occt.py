"""OCCT curves (OCP, ``cadquery-ocp``) to and from knotwork, judged by OCCT's own
evaluator (``Value``) and by OCCT's own constructions (arcs, interpolation)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import knotwork as kw

pytest.importorskip("OCP")
from OCP.GC import GC_MakeArcOfCircle
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve
from OCP.Geom2d import Geom2d_BSplineCurve
from OCP.GeomAPI import GeomAPI_Interpolate
from OCP.GeomConvert import GeomConvert
from OCP.gp import gp_Pnt

REL = 1e-12


def _values(g: Any, u: np.ndarray, dim: int) -> np.ndarray:
    pts = [g.Value(float(x)) for x in u]
    return np.array([[q.X(), q.Y(), q.Z()][:dim] if dim == 3 else [q.X(), q.Y()] for q in pts])


def _turned(c: kw.Curve) -> bool:
    """A closed curve whose domain starts at the first copy of a multiple seam knot:
    OCCT's alignment starts it at the last one (same curve, same domain, turned window)."""
    t, p = getattr(c, "knots", None), c.degree
    return bool(getattr(c, "periodic", False)) and t is not None and t[p] == t[p + 1]


def test_occt_evaluates_the_curves_knotwork_writes(
    curves: dict[str, list[kw.Curve]], parameters: Any, scale: Any
) -> None:
    every = [*curves["bspline"], *curves["nurbs"], *curves["bezier"]]
    for c in every:
        g = c.to_occt()
        u = parameters(c)
        err = np.abs(_values(g, u, c.dim) - c(u)).max()
        assert err <= REL * scale(c), (c, err)
        assert (g.FirstParameter(), g.LastParameter()) == c.domain
        if hasattr(c, "knots"):
            assert g.IsPeriodic() == c.periodic
    assert len(every) >= 100


def test_round_trips_give_equal_curves(curves: dict[str, list[kw.Curve]]) -> None:
    """Poles are Cartesian and weights separate in OCCT: every curve comes back equal,
    but for a turned seam window, which comes back as OCCT aligns it, and then stays."""
    turned = 0
    for c in [*curves["bspline"], *curves["nurbs"], *curves["bezier"]]:
        back = type(c).from_occt(c.to_occt())
        if _turned(c):
            turned += 1
            assert back.domain == c.domain and not _turned(back)
            u = np.linspace(*c.domain, 50)
            np.testing.assert_allclose(back(u), c(u), rtol=0, atol=1e-13 * c.n_control)
            assert type(c).from_occt(back.to_occt()) == back
        else:
            assert back == c, c
    assert turned >= 12


def test_occt_periodic_layout_poles_once_knots_over_a_period() -> None:
    c = kw.BSpline.closed([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1]], 3)
    g = c.to_occt()
    assert g.IsPeriodic() and g.NbPoles() == 4 and g.NbKnots() == 5
    assert [g.Knot(i) for i in range(1, 6)] == [0.0, 1.0, 2.0, 3.0, 4.0]
    assert [g.Multiplicity(i) for i in range(1, 6)] == [1] * 5


def test_an_occt_arc_comes_in_exactly() -> None:
    arc = GC_MakeArcOfCircle(gp_Pnt(2, 0, 0), gp_Pnt(0, 2, 0), gp_Pnt(-2, 0, 0)).Value()
    g = GeomConvert.CurveToBSplineCurve_s(arc)
    c = kw.NURBS.from_occt(g)
    assert c.is_rational
    u = np.linspace(*c.domain, 200)
    np.testing.assert_allclose(c(u), _values(g, u, 3), rtol=0, atol=1e-14)
    np.testing.assert_allclose(np.linalg.norm(c(u), axis=1), 2, rtol=0, atol=4e-15)
    with pytest.raises(kw.WeightError):
        kw.BSpline.from_occt(g)


def test_an_occt_periodic_interpolation_comes_in_closed() -> None:
    from OCP.collections import HArray1_gp_Pnt

    angles = np.linspace(0, 2 * np.pi, 7)[:-1]
    points = HArray1_gp_Pnt(1, 6)
    for i, a in enumerate(angles):
        points.SetValue(i + 1, gp_Pnt(np.cos(a), np.sin(a), 0.1 * i))
    fit = GeomAPI_Interpolate(points, True, 1e-9)
    fit.Perform()
    g = fit.Curve()
    c = kw.BSpline.from_occt(g)
    assert c.periodic and g.IsPeriodic()
    u = np.linspace(*c.domain, 120)
    np.testing.assert_allclose(c(u), _values(g, u, 3), rtol=0, atol=1e-13)


def test_plane_curves_are_geom2d_unless_asked() -> None:
    c = kw.NURBS.circle([0, 0], 1)
    assert isinstance(c.to_occt(), Geom2d_BSplineCurve)
    g = c.to_occt(dimension=3)
    assert isinstance(g, Geom_BSplineCurve) and g.Value(0.3).Z() == 0
    b = kw.Bezier([[0, 0], [1, 2], [2, 0]])
    assert kw.Bezier.from_occt(b.to_occt()) == b
    assert isinstance(b.to_occt(dimension=3), Geom_BezierCurve)


def test_a_rational_bezier_curve() -> None:
    w = np.sqrt(2) / 2
    q = kw.NURBS([0, 0, 0, 1, 1, 1], [[1, 0, 0], [1, 1, 0], [0, 1, 0]], 2, weights=[1, w, 1])
    g = q.to_occt()
    assert isinstance(g, Geom_BSplineCurve) and g.IsRational()
    assert kw.NURBS.from_occt(g) == q


def test_refusals_name_what_occt_cannot_hold() -> None:
    rng = np.random.default_rng(3)
    cases = [
        (
            lambda: kw.BSpline([0, 1, 2], [[0, 0], [1, 1]], 0).to_occt(),
            kw.DegreeError,
            "peer_degree",
        ),
        (lambda: kw.Bezier(rng.normal(size=(27, 3))).to_occt(), kw.DegreeError, "peer_degree"),
        (lambda: kw.BSpline.clamped([0.0, 1.0, 2.0], 2).to_occt(), kw.ShapeError, "peer_dimension"),
        (lambda: kw.Bezier(np.eye(4)).to_occt(), kw.ShapeError, "peer_dimension"),
        (
            lambda: kw.BSpline([0, 0, 0, 1, 1, 1, 2, 2, 2], np.eye(6)[:, :3], 2).to_occt(),
            kw.KnotError,
            "peer_multiplicity",
        ),
        (
            lambda: kw.BSpline(
                [0, 0, 0, 0.5, np.nextafter(0.5, 1), 1, 1, 1], rng.normal(size=(5, 3)), 2
            ).to_occt(),
            kw.KnotError,
            "peer_construction",
        ),
    ]
    for call, error, rule in cases:
        with pytest.raises(error) as info:
            call()
        assert info.value.rule == rule
    with pytest.raises(TypeError, match="GeomConvert"):
        kw.BSpline.from_occt(
            GC_MakeArcOfCircle(gp_Pnt(1, 0, 0), gp_Pnt(0, 1, 0), gp_Pnt(-1, 0, 0)).Value()
        )
