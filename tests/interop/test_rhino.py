"""rhino3dm (OpenNURBS) curves to and from knotwork, judged by rhino3dm's own evaluator
(``PointAt``) and by OpenNURBS's own constructions (circles, periodic curves)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

import knotwork as kw
from knotwork.interop import rhino as interop_rhino

r3 = pytest.importorskip("rhino3dm")

REL = 1e-12


def _rhino_points(rc: object, u: np.ndarray, dim: int) -> np.ndarray:
    return np.array([[q.X, q.Y, q.Z][:dim] for q in (rc.PointAt(float(x)) for x in u)])  # type: ignore[attr-defined]


def _seam_multiple(c: kw.Curve) -> bool:
    """A closed curve whose seam knot is multiple: OpenNURBS cannot hold it."""
    t, p, n = getattr(c, "knots", None), c.degree, getattr(c, "n_control", 0)
    return t is not None and (t[p] == t[p + 1] or t[n - 1] == t[n])


def _wild(c: kw.Curve) -> bool:
    """Unclamped knots whose end intervals differ from their neighbours: the two end
    knots, which OpenNURBS does not store, come back mirrored (the curve is the same)."""
    t = getattr(c, "knots", None)
    if t is None or getattr(c, "periodic", False):
        return False
    ends = [t[1] - t[0], t[-1] - t[-2]]
    if c.degree == 1:
        return not (ends[0] == 0 and ends[1] == 0)
    return not (
        np.isclose(ends[0], t[2] - t[1], rtol=0) and np.isclose(ends[1], t[-2] - t[-3], rtol=0)
    )


def test_rhino_evaluates_the_curves_knotwork_writes(
    curves: dict[str, list[kw.Curve]], parameters: Any, scale: Any
) -> None:
    checked = 0
    for c in [*curves["bspline"], *curves["nurbs"], *curves["bezier"]]:
        if _seam_multiple(c):
            with pytest.raises(kw.KnotError) as info:
                c.to_rhino()
            assert info.value.rule == "peer_end_span"
            continue
        rc = c.to_rhino()
        u = parameters(c)
        err = np.abs(_rhino_points(rc, u, c.dim) - c(u)).max()
        assert err <= REL * scale(c), (c, err)
        checked += 1
    assert checked >= 80


def test_round_trips_give_equal_curves(curves: dict[str, list[kw.Curve]]) -> None:
    """All but three kinds, whose curve (not object) comes back: a seam OpenNURBS cannot
    hold, unclamped end knots it does not store, and a closed degree-1 curve (OpenNURBS
    calls no degree-1 curve periodic)."""
    done = 0
    for c in curves["bspline"] + curves["bezier"]:
        if _seam_multiple(c) or _wild(c) or (c.degree == 1 and getattr(c, "periodic", False)):
            continue
        assert type(c).from_rhino(c.to_rhino()) == c, c
        done += 1
    assert done >= 35


def test_rational_round_trips_keep_knots_weights_and_the_homogeneous_curve(
    curves: dict[str, list[kw.Curve]],
) -> None:
    """OpenNURBS stores ``(w x, w y, w z, w)``: the Cartesian points come back divided by
    the weights (within an ulp), the weighted ones (what is evaluated) bit for bit."""
    done = 0
    for c in curves["nurbs"]:
        if _seam_multiple(c) or _wild(c) or (c.degree == 1 and c.periodic):
            continue
        done += 1
        back = kw.NURBS.from_rhino(c.to_rhino())
        assert back.periodic == c.periodic
        np.testing.assert_array_equal(back.knots, c.knots)
        np.testing.assert_array_equal(back.weights, c.weights)
        np.testing.assert_array_equal(back.homogeneous.control_points, c.homogeneous.control_points)
        np.testing.assert_allclose(back.control_points, c.control_points, rtol=4e-16, atol=0)
    assert done >= 28


def test_opennurbs_knots_drop_the_two_end_knots() -> None:
    c = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3)
    rc = c.to_rhino()
    assert [rc.Knots[i] for i in range(len(rc.Knots))] == c.knots[1:-1].tolist()
    assert (rc.Order, len(rc.Points), rc.Dimension) == (4, 5, 2)


def test_rhino_circle_comes_in_exactly() -> None:
    rc = r3.NurbsCurve.CreateFromCircle(r3.Circle(r3.Point3d(1, 2, 3), 2.5))
    c = kw.NURBS.from_rhino(rc)
    assert c.is_rational and c.degree == 2 and c.dim == 3
    u = np.linspace(*c.domain, 200)
    np.testing.assert_allclose(c(u), _rhino_points(rc, u, 3), rtol=0, atol=1e-14)
    radius = np.linalg.norm(c(u) - [1, 2, 3], axis=1)
    np.testing.assert_allclose(radius, 2.5, rtol=0, atol=4e-15)
    back = c.to_rhino()
    for i in range(len(rc.Points)):
        assert back.Points[i] == rc.Points[i]
    assert [back.Knots[i] for i in range(len(back.Knots))] == [
        rc.Knots[i] for i in range(len(rc.Knots))
    ]


@pytest.mark.parametrize("degree", [2, 3, 5])
def test_rhino_periodic_curves_are_closed_knotwork_curves(degree: int) -> None:
    pts = r3.Point3dList(6)
    rng = np.random.default_rng(degree)
    for x, y, z in rng.normal(size=(6, 3)):
        pts.Add(x, y, z)
    rc = r3.NurbsCurve.Create(True, degree, pts)
    assert rc.IsPeriodic
    c = kw.BSpline.from_rhino(rc)
    assert c.periodic and c.n_control == 6 + degree
    u = np.linspace(*c.domain, 101)
    np.testing.assert_allclose(c(u), _rhino_points(rc, u, 3), rtol=0, atol=1e-13)
    a, b = c.domain
    np.testing.assert_allclose(c(u + (b - a), extrapolate=True), c(u), rtol=0, atol=1e-13)
    assert c.to_rhino().IsPeriodic


def test_bezier_curves_go_out_as_bezier_curves() -> None:
    b = kw.Bezier([[0, 0, 0], [1, 2, 0], [3, 0, 1], [4, 1, 2]])
    rb = b.to_rhino()
    assert isinstance(rb, r3.BezierCurve) and rb.ControlVertexCount == 4 and not rb.IsRational
    u = np.linspace(0, 1, 33)
    np.testing.assert_allclose(_rhino_points(rb, u, 3), b(u), rtol=0, atol=1e-14)
    assert kw.Bezier.from_rhino(rb) == b
    assert kw.BSpline.from_rhino(rb) == b.to_bspline()


def test_a_rational_bezier_curve_goes_out_through_the_interop_module() -> None:
    w = math.sqrt(2) / 2
    q = kw.NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, w, 1])
    rb = interop_rhino.to_rhino_bezier(q)
    assert isinstance(rb, r3.BezierCurve) and rb.IsRational
    p = rb.PointAt(0.5)
    assert math.hypot(p.X, p.Y) == pytest.approx(1, abs=1e-15)
    with pytest.raises(kw.WeightError) as info:
        kw.Bezier.from_rhino(rb)
    assert (info.value.argument, info.value.rule) == ("weights", "polynomial")


def test_dimension_pads_plane_curves_with_zeros() -> None:
    c = kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2)
    rc = c.to_rhino(dimension=3)
    assert rc.Dimension == 3
    back = kw.BSpline.from_rhino(rc)
    np.testing.assert_array_equal(back.control_points[:, :2], c.control_points)
    np.testing.assert_array_equal(back.control_points[:, 2], 0)


def test_a_scalar_curve_is_a_dimension_one_rhino_curve() -> None:
    c = kw.BSpline.clamped([0.0, 1.0, -2.0, 0.5], 3)
    rc = c.to_rhino()
    assert rc.Dimension == 1
    assert kw.BSpline.from_rhino(rc) == c


def test_refusals_name_what_opennurbs_cannot_hold() -> None:
    cases = [
        (
            lambda: kw.BSpline([0, 1, 2], [[0, 0], [1, 1]], 0).to_rhino(),
            kw.DegreeError,
            "degree",
            "peer_degree",
        ),
        (lambda: kw.Bezier(np.eye(4)).to_rhino(), kw.ShapeError, "dimension", "peer_dimension"),
        (
            lambda: kw.BSpline.clamped(np.eye(3), 2).to_rhino(dimension=2),
            kw.ShapeError,
            "dimension",
            "peer_dimension",
        ),
        (
            lambda: kw.BSpline([0, 0, 0, 1, 1, 1, 2, 2, 2], np.eye(6)[:, :2], 2).to_rhino(),
            kw.KnotError,
            "knots",
            "peer_multiplicity",
        ),
    ]
    for call, error, argument, rule in cases:
        with pytest.raises(error) as info:
            call()
        assert (info.value.argument, info.value.rule) == (argument, rule)


def test_from_rhino_refusals() -> None:
    circle = r3.NurbsCurve.CreateFromCircle(r3.Circle(2.0))
    with pytest.raises(kw.WeightError) as info:
        kw.BSpline.from_rhino(circle)
    assert (info.value.argument, info.value.rule) == ("weights", "polynomial")
    with pytest.raises(kw.KnotError) as knots:
        kw.Bezier.from_rhino(kw.BSpline.clamped(np.eye(4)[:, :3], 2).to_rhino())
    assert knots.value.rule == "bezier_knots"
    with pytest.raises(TypeError, match="ToNurbsCurve"):
        kw.NURBS.from_rhino(r3.LineCurve(r3.Point3d(0, 0, 0), r3.Point3d(1, 1, 1)))
    bad = r3.NurbsCurve(3, True, 2, 2)
    bad.Points[0] = r3.Point4d(0, 0, 0, 1)
    bad.Points[1] = r3.Point4d(1, 1, 1, -1)
    bad.Knots[0], bad.Knots[1] = 0.0, 1.0
    with pytest.raises(kw.WeightError) as weight:
        kw.NURBS.from_rhino(bad)
    assert (weight.value.rule, weight.value.value) == ("positive", -1.0)
