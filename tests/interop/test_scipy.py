"""scipy curves to and from knotwork, judged by scipy's own evaluators (``BSpline``,
``splev``, ``PPoly``, ``BPoly``) and made by scipy's own fitting (``make_interp_spline``,
``splrep``, ``splprep``)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import knotwork as kw

si = pytest.importorskip("scipy.interpolate")

REL = 1e-12


def _polynomial(curves: dict[str, list[kw.Curve]]) -> list[kw.Curve]:
    return [*curves["bspline"], *curves["bezier"]]


def test_scipy_evaluates_the_curves_knotwork_writes(
    curves: dict[str, list[kw.Curve]], parameters: Any, scale: Any
) -> None:
    for c in _polynomial(curves):
        spl = c.to_scipy()
        u = parameters(c)
        assert np.abs(spl(u) - c(u)).max() <= REL * scale(c), c
        assert spl.extrapolate == ("periodic" if getattr(c, "periodic", False) else True)
        if getattr(c, "periodic", False):  # scipy wraps as knotwork does
            a, b = c.domain
            far = u + 3 * (b - a)
            assert np.abs(spl(far) - c(far)).max() <= REL * scale(c) * 10, c


def test_round_trips_give_equal_curves(curves: dict[str, list[kw.Curve]]) -> None:
    for c in curves["bspline"]:
        assert kw.BSpline.from_scipy(c.to_scipy()) == c
        assert kw.BSpline.from_tck(c.to_tck(), periodic=c.periodic) == c
    for b in curves["bezier"]:
        assert kw.Bezier.from_bpoly(b.to_bpoly()) == b


def test_scipy_interpolants_come_in() -> None:
    x = np.linspace(0, 3, 11)
    y = np.c_[np.sin(x), np.cos(2 * x), x**2]
    for k in (1, 2, 3, 5):
        spl = si.make_interp_spline(x, y, k=k)
        c = kw.BSpline.from_scipy(spl)
        u = np.linspace(0, 3, 301)
        np.testing.assert_allclose(c(u), spl(u), rtol=0, atol=1e-13)
        np.testing.assert_array_equal(c.knots, spl.t)
        np.testing.assert_array_equal(c.control_points, spl.c)
    lsq = si.make_lsq_spline(x, y[:, 0], [0, 0, 0, 0, 1.5, 3, 3, 3, 3], k=3)
    scalar = kw.BSpline.from_scipy(lsq)
    assert scalar.control_points.ndim == 1 and scalar(0.7).shape == ()
    assert float(scalar(0.7)) == pytest.approx(float(lsq(0.7)), abs=1e-15)


def test_a_periodic_scipy_spline_is_a_closed_curve() -> None:
    t = np.linspace(0, 2 * np.pi, 9)
    y = np.c_[np.cos(t), np.sin(2 * t)]
    y[-1] = y[0]
    spl = si.make_interp_spline(t, y, k=3, bc_type="periodic")
    assert spl.extrapolate == "periodic"
    c = kw.BSpline.from_scipy(spl)
    assert c.periodic
    u = np.linspace(-7, 20, 200)
    np.testing.assert_allclose(c(u, extrapolate=True), spl(u), rtol=0, atol=1e-13)
    back = c.to_scipy()
    assert back.extrapolate == "periodic"
    np.testing.assert_array_equal(back.t, spl.t)
    np.testing.assert_array_equal(back.c, spl.c)


def test_tck_of_splrep_and_splprep() -> None:
    x = np.linspace(0, 1, 12)
    tck = si.splrep(x, np.exp(x) * np.sin(5 * x))
    c = kw.BSpline.from_tck(tck)
    u = np.linspace(0, 1, 97)
    np.testing.assert_allclose(c(u), si.splev(u, tck), rtol=0, atol=1e-14)
    t, coef, k = c.to_tck()
    np.testing.assert_array_equal(t, tck[0])
    np.testing.assert_array_equal(coef, tck[1])  # splrep's layout: padded to len(t)
    assert k == tck[2]
    ptck, params = si.splprep([np.cos(3 * x), np.sin(3 * x), x], s=0)
    d = kw.BSpline.from_tck(ptck)
    assert d.dim == 3
    np.testing.assert_allclose(d(params), np.array(si.splev(params, ptck)).T, rtol=0, atol=1e-14)
    out = d.to_tck()
    assert isinstance(out[1], list) and len(out[1]) == 3
    for mine, theirs in zip(out[1], ptck[1]):
        np.testing.assert_array_equal(mine, theirs)


def test_a_periodic_splrep_is_a_closed_curve_when_asked() -> None:
    x = np.linspace(0, 2 * np.pi, 13)
    tck = si.splrep(x, np.sin(x) + 0.3 * np.cos(2 * x), per=True)
    c = kw.BSpline.from_tck(tck, periodic=True)
    assert c.periodic and c.domain == (0.0, 2 * np.pi)
    u = np.linspace(0, 2 * np.pi, 101)
    np.testing.assert_allclose(c(u), si.splev(u, tck), rtol=0, atol=1e-14)
    assert not kw.BSpline.from_tck(tck).periodic


def test_bpoly_holds_the_bezier_pieces(
    curves: dict[str, list[kw.Curve]], parameters: Any, scale: Any
) -> None:
    for c in _polynomial(curves):
        bp = c.to_bpoly()
        pieces = c.to_beziers() if isinstance(c, kw.BSpline) else [c]
        for i, piece in enumerate(pieces):
            np.testing.assert_array_equal(bp.c[:, i], piece.control_points)
        u = parameters(c)
        assert np.abs(bp(u) - c(u)).max() <= REL * scale(c), c
        pp = c.to_ppoly()
        assert np.abs(pp(u) - c(u)).max() <= REL * scale(c) * 10, c
        back = kw.BSpline.from_bpoly(si.BPoly(bp.c, bp.x))
        assert np.abs(back(u) - c(u)).max() <= REL * scale(c), c


def test_a_bpoly_with_jumps_is_a_bspline_with_jumps() -> None:
    rng = np.random.default_rng(5)
    bp = si.BPoly(rng.normal(size=(4, 3, 2)), [0.0, 0.5, 2.0, 2.25])
    c = kw.BSpline.from_bpoly(bp)
    assert c.degree == 3 and c.n_control == 12
    assert c.knots.tolist() == [0.0] * 4 + [0.5] * 4 + [2.0] * 4 + [2.25] * 4
    u = np.linspace(0, 2.25, 91)
    np.testing.assert_allclose(c(u), bp(u), rtol=0, atol=1e-14)


def test_ppoly_comes_in_through_scipys_change_of_basis() -> None:
    rng = np.random.default_rng(6)
    pp = si.PPoly(rng.normal(size=(5, 4)), np.array([0.0, 1.0, 1.5, 3.0, 4.0]))
    c = kw.BSpline.from_ppoly(pp)
    u = np.linspace(0, 4, 121)
    np.testing.assert_allclose(c(u), pp(u), rtol=0, atol=1e-12)
    one = kw.Bezier.from_ppoly(si.PPoly(rng.normal(size=(3, 1)), [0.0, 1.0]))
    assert one.degree == 2


def test_refusals_name_what_scipy_cannot_hold() -> None:
    circle = kw.NURBS.circle([0, 0], 1)
    for call in (circle.to_scipy, circle.to_tck, circle.to_bpoly, circle.to_ppoly):
        with pytest.raises(kw.WeightError) as info:
            call()
        assert (info.value.argument, info.value.rule) == ("weights", "polynomial")
    flat = kw.NURBS.from_bspline(kw.BSpline.clamped([[0, 0], [1, 1], [2, 0]], 2), [2, 2, 2])
    assert flat.to_scipy()(0.5).tolist() == [1.0, 0.5]
    with pytest.raises(kw.ParameterError) as periodic:
        kw.BSpline.clamped([0.0, 1.0, 0.0], 2).to_scipy(extrapolate="periodic")
    assert (periodic.value.argument, periodic.value.rule) == ("extrapolate", "periodic_curve")


def test_refusals_of_what_knotwork_cannot_hold() -> None:
    t = [0, 0, 0, 1, 1, 1]
    with pytest.raises(kw.ShapeError) as shape:
        kw.BSpline.from_scipy(si.BSpline(t, np.zeros((3, 2, 2)), 2))
    assert (shape.value.argument, shape.value.rule) == ("c", "peer_shape")
    with pytest.raises(kw.CurveError) as closed:  # coefficients that do not wrap
        kw.BSpline.from_scipy(si.BSpline(np.arange(8.0), np.arange(4.0), 3, extrapolate="periodic"))
    assert closed.value.argument in ("control_points", "knots")
    with pytest.raises(kw.ShapeError) as triple:
        kw.BSpline.from_tck((np.zeros(4), np.zeros(4)))
    assert triple.value.rule == "triple"
    with pytest.raises(kw.KnotError) as descending:
        kw.BSpline.from_bpoly(si.BPoly(np.ones((2, 2)), [2.0, 1.0, 0.0]))
    assert (descending.value.argument, descending.value.rule) == ("x", "increasing")
    with pytest.raises(kw.ParameterError) as wrapping:
        kw.BSpline.from_bpoly(si.BPoly(np.ones((2, 2)), [0.0, 1.0, 2.0], extrapolate="periodic"))
    assert wrapping.value.rule == "peer_periodic"
    with pytest.raises(kw.KnotError) as pieces:
        kw.Bezier.from_bpoly(si.BPoly(np.ones((2, 2)), [0.0, 0.5, 1.0]))
    assert pieces.value.rule == "bezier_knots"
    with pytest.raises(kw.DomainError) as domain:
        kw.Bezier.from_bpoly(si.BPoly(np.ones((3, 1)), [2.0, 5.0]))
    assert (domain.value.rule, domain.value.value) == ("unit_interval", (2.0, 5.0))
    with pytest.raises(TypeError):
        kw.BSpline.from_scipy(si.PPoly(np.ones((2, 1)), [0.0, 1.0]))


def test_coefficients_scipy_ignores_are_dropped_and_axis_is_read() -> None:
    t = [0, 0, 0, 0.5, 1, 1, 1]
    c = np.array([[0.0, 1.0], [1.0, 3.0], [2.0, -1.0], [3.0, 0.0]])
    spl = si.BSpline(t, c, 2)
    longer = si.BSpline(t, np.vstack([c, [[9.0, 9.0]]]), 2)  # scipy: c of shape (>= n, ...)
    assert kw.BSpline.from_scipy(longer) == kw.BSpline.from_scipy(spl)
    across = si.BSpline(t, c.T, 2, axis=1)  # scipy keeps c with the spline axis first
    np.testing.assert_array_equal(across(0.3), spl(0.3))
    assert kw.BSpline.from_scipy(across) == kw.BSpline.from_scipy(spl)
