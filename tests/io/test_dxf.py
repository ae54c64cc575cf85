"""DXF through ezdxf, judged by ezdxf's own evaluators (ezdxf.math.BSpline, its
construction arcs and ellipses), both ways."""

from __future__ import annotations

import math
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import knotwork as kw
from knotwork.io import SkippedContentWarning

ezdxf = pytest.importorskip("ezdxf")
from ezdxf.math import BSpline as EzSpline  # noqa: E402
from ezdxf.math import bulge_to_arc  # noqa: E402


def ez_values(tool: EzSpline, knots: np.ndarray, u: np.ndarray, dim: int) -> np.ndarray:
    """ezdxf's values at knotwork's parameters (ezdxf rescales knots not starting at 0)."""
    t = u if knots[0] == 0 else (u - knots[0]) / (knots[-1] - knots[0])
    return np.array([list(tool.point(float(x))) for x in t])[:, :dim]


def evaluator(e: Any) -> EzSpline:
    """ezdxf's B-spline evaluator on the data ezdxf read (its ``construction_tool()``
    first rounds the knots to the entity's knot tolerance, 1e-10 by default)."""
    weights = list(e.weights) if len(e.weights) else None
    return EzSpline(e.control_points, e.dxf.degree + 1, list(e.knots), weights)


def params(curve: Any, n: int = 101) -> np.ndarray:
    a, b = curve.domain
    return np.linspace(a, b, n)


# --- knotwork writes, ezdxf reads and evaluates ---------------------------------------------


@pytest.mark.parametrize("dim", [2, 3])
def test_written_splines_evaluate_the_same_in_ezdxf(
    tmp_path: Path, dim: int, random_curves: Any, close: Any
) -> None:
    curves = list(random_curves(dim, dim))
    path = tmp_path / "random.dxf"
    assert kw.io.save(curves, path) == 0.0
    doc = ezdxf.readfile(path)
    assert doc.dxfversion == "AC1015"  # R2000
    splines = list(doc.modelspace())
    assert [e.dxftype() for e in splines] == ["SPLINE"] * len(curves)
    for curve, e in zip(curves, splines):
        u = params(curve)
        got = ez_values(evaluator(e), curve.knots, u, dim)
        assert close(got, curve(u)), (curve, np.abs(got - curve(u)).max())
        assert bool(e.dxf.flags & 4) == bool(isinstance(curve, kw.NURBS))
        assert bool(e.dxf.flags & 2) == curve.periodic


def test_round_trip_keeps_every_curve_exactly(tmp_path: Path, random_curves: Any) -> None:
    curves = list(random_curves(7, 3)) + list(random_curves(8, 2))
    path = tmp_path / "all.dxf"
    kw.io.save(curves, path)
    back = kw.io.load_all(path)
    assert len(back) == len(curves)
    for a, b in zip(curves, back):
        assert type(a) is type(b) and b.periodic == a.periodic and b.dim == a.dim
        np.testing.assert_array_equal(b.knots, a.knots)
        np.testing.assert_array_equal(b.control_points, a.control_points)


def test_bezier_is_written_on_bezier_knots(tmp_path: Path, close: Any) -> None:
    b = kw.Bezier([[0, 0], [1, 3], [2, -1], [4, 0], [5, 2]])
    kw.io.save(b, tmp_path / "b.dxf")
    (e,) = ezdxf.readfile(tmp_path / "b.dxf").modelspace()
    u = np.linspace(0, 1, 50)
    assert close(ez_values(evaluator(e), np.array([0.0]), u, 2), b(u))


@pytest.mark.parametrize("version", ["R2000", "R2010", "R2018"])
def test_versions(tmp_path: Path, version: str) -> None:
    path = tmp_path / "v.dxf"
    kw.io.dxf.write([kw.NURBS.circle([0, 0], 1)], path, version=version)
    assert ezdxf.readfile(path).acad_release == version


# --- ezdxf writes (its own recipes), knotwork reads -------------------------------------------


def _doc_with(add: Any, version: str = "R2000") -> Any:
    doc = ezdxf.new(version)
    add(doc.modelspace())
    return doc


def _read(tmp_path: Path, doc: Any) -> list[Any]:
    path = tmp_path / "in.dxf"
    doc.saveas(path)
    return kw.io.load_all(path)


def test_ezdxf_splines_read_as_ezdxf_evaluates_them(tmp_path: Path, close: Any) -> None:
    rng = np.random.default_rng(3)
    pts = rng.uniform(-5, 5, (8, 3))
    w = rng.uniform(0.5, 2, 8)

    def add(msp: Any) -> None:
        msp.add_open_spline(pts, degree=3)
        msp.add_rational_spline(pts, w, degree=4)
        msp.add_spline().set_closed(pts, degree=3)
        msp.add_spline().set_closed_rational(pts, w, degree=2)

    doc = _doc_with(add)
    curves = _read(tmp_path, doc)
    for e, c in zip(doc.modelspace(), curves):
        u = params(c)
        assert close(ez_values(evaluator(e), np.asarray(e.knots), u, 3), c(u))
    assert [c.periodic for c in curves] == [False, False, True, True]
    assert isinstance(curves[1], kw.NURBS) and isinstance(curves[0], kw.BSpline)


def test_autocad_periodic_form_is_unrolled(tmp_path: Path, close: Any) -> None:
    """n control points and n + 1 knots over one period (AutoCAD's periodic form): the
    same curve as ezdxf's closed uniform spline on those points."""
    pts = np.array([[0, 0, 0], [4, 0, 0], [5, 3, 0], [1, 4, 0], [-1, 2, 0]], dtype=float)

    def add(msp: Any) -> None:
        s = msp.add_spline()
        s.dxf.degree = 3
        s.control_points = pts
        s.knots = list(range(len(pts) + 1))
        s.dxf.flags = 1 | 2

    (c,) = _read(tmp_path, _doc_with(add))
    assert c.periodic and c.domain == (0.0, 5.0)
    # The same periodic curve, unrolled by ezdxf's rule (set_closed): the first degree
    # points repeated at the end, knots 0..11; P_i's basis starts at knot i in both.
    ref = EzSpline(np.vstack([pts, pts[:3]]), 4, list(range(12)))
    t = np.linspace(3, 8, 60)  # ezdxf's domain [t_3, t_8]
    got = np.array([list(ref.point(float(x))) for x in t])[:, :2]
    assert close(got, c(t - 5))  # u and t agree modulo the period 5


@pytest.mark.parametrize("tangents", [True, False])
def test_fit_point_splines_match_ezdxf_cad_interpolation(
    tmp_path: Path, tangents: bool, close: Any
) -> None:
    fit = [(0, 0), (2, 3), (5, 2), (7, 6), (10, 1)]

    def add(msp: Any) -> None:
        s = msp.add_spline(fit)
        if tangents:
            s.dxf.start_tangent = (1, 1, 0)
            s.dxf.end_tangent = (0, -2, 0)

    doc = _doc_with(add)
    (c,) = _read(tmp_path, doc)
    (e,) = doc.modelspace()
    tool = e.construction_tool()  # ezdxf.math.fit_points_to_cad_cv: what CAD draws
    u = np.linspace(0, 1, 80)
    assert close(ez_values(tool, np.array([0.0]), u, 2), c(u))
    q = np.array(fit, dtype=float)
    assert close(c(kw.fit.parameters(q)), q)
    if tangents:
        d0, d1 = c.derivatives(0.0, 1)[1], c.derivatives(1.0, 1)[1]
        assert close(d0 / np.linalg.norm(d0), np.array([1, 1]) / math.sqrt(2))
        assert close(d1 / np.linalg.norm(d1), np.array([0.0, -1.0]))


def test_closed_fit_point_spline_is_the_closed_interpolant(tmp_path: Path, close: Any) -> None:
    """ezdxf draws no closed fit-point spline; knotwork reads the closed cubic through
    the points (the repeated last point dropped): periodic, through every point."""
    fit = [(0, 0), (4, 0), (5, 3), (1, 4), (0, 0)]

    def add(msp: Any) -> None:
        s = msp.add_spline(fit)
        s.closed = True

    (c,) = _read(tmp_path, _doc_with(add))
    q = np.array(fit[:-1], dtype=float)
    assert c.periodic and c.degree == 3
    u = kw.fit.parameters(q, closed=True)
    assert close(c(u[:-1] * (c.domain[1] - c.domain[0]) + c.domain[0]), q)


def _on_bulge_arcs(curve: Any, xy: np.ndarray, bulges: list[float], close: Any) -> None:
    """Each segment's points on ezdxf's arc (bulge_to_arc) or on the chord."""
    for i, b in enumerate(bulges[: len(xy) - 1]):
        u = np.linspace(i, i + 1, 41)
        pts = curve(u)
        assert close(pts[[0, -1]], xy[[i, i + 1]])
        if b == 0:
            d = xy[i + 1] - xy[i]
            cross = d[0] * (pts[:, 1] - xy[i][1]) - d[1] * (pts[:, 0] - xy[i][0])
            assert np.abs(cross).max() <= 1e-12 * 100
            continue
        center, a0, a1, r = bulge_to_arc(xy[i], xy[i + 1], b)
        dist = np.hypot(*(pts - np.array(list(center))[:2]).T)
        assert close(dist, np.full_like(dist, r))
        ang = np.arctan2(*(pts - np.array(list(center))[:2]).T[::-1])
        span = (a1 - a0) % (2 * math.pi)
        off = (ang - a0) % (2 * math.pi)
        off[off > span + 1e-9] -= 2 * math.pi  # the start point at -0
        assert np.all(off >= -1e-9) and np.all(off <= span + 1e-9)  # on the arc, not off it


def test_lwpolyline_bulges_are_exact_arcs(tmp_path: Path, close: Any) -> None:
    rows = [(0, 0, 0.0), (4, 0, 0.5), (6, 2, -1.0), (8, 2, 2.5), (9, 5, 0.0), (9, 8, 0.0)]

    def add(msp: Any) -> None:
        msp.add_lwpolyline(rows, format="xyb")

    (c,) = _read(tmp_path, _doc_with(add))
    assert isinstance(c, kw.NURBS) and c.degree == 2 and c.domain == (0.0, 5.0)
    xy = np.array([r[:2] for r in rows], dtype=float)
    _on_bulge_arcs(c, xy, [r[2] for r in rows], close)


def test_closed_polylines(tmp_path: Path, close: Any) -> None:
    def add(msp: Any) -> None:
        msp.add_lwpolyline([(0, 0), (1, 0), (1, 1)], close=True)  # no bulge: degree 1
        msp.add_lwpolyline([(0, 0, 0), (2, 0, 1)], format="xyb", close=True)  # a disc

    a, b = _read(tmp_path, _doc_with(add))
    assert isinstance(a, kw.BSpline) and a.degree == 1
    assert a(np.arange(4.0)).tolist() == [[0, 0], [1, 0], [1, 1], [0, 0]]
    # two half circles of bulge 0 and 1: the straight chord back is bulge 1's
    _on_bulge_arcs(b, np.array([[0, 0], [2, 0], [0, 0]], float), [0, 1], close)


def test_r12_polylines(tmp_path: Path, close: Any) -> None:
    def add(msp: Any) -> None:
        msp.add_polyline2d([(0, 0, 0.0), (3, 0, 0.4142135623730951), (3, 3, 0.0)], format="xyb")
        msp.add_polyline3d([(0, 0, 0), (1, 2, 3), (4, 4, 4)])
        msp.add_line((0, 0), (1, 1))

    p2, p3, line = _read(tmp_path, _doc_with(add, "R12"))
    _on_bulge_arcs(p2, np.array([[0, 0], [3, 0], [3, 3]], float), [0, 0.4142135623730951], close)
    assert p3.dim == 3 and p3(np.arange(3.0)).tolist() == [[0, 0, 0], [1, 2, 3], [4, 4, 4]]
    assert line(0.5).tolist() == [0.5, 0.5]


def _on_curve(curve: Any, pts: np.ndarray, close: Any) -> None:
    """Points of the peer lie on the curve (closest points at distance ~0)."""
    got = curve.closest_point(pts)
    assert close(got.point, pts)


def test_arcs_circles_ellipses_match_ezdxf_construction_tools(tmp_path: Path, close: Any) -> None:
    def add(msp: Any) -> None:
        msp.add_arc((1, 2), 3, 30, 250)
        msp.add_arc((1, 2), 3, 300, 45)  # through 0 degrees
        msp.add_circle((-1, 4), 2.5)
        msp.add_ellipse((2, 1), major_axis=(3, 1), ratio=0.4, start_param=0.5, end_param=4)
        msp.add_ellipse((0, 0), major_axis=(0, 2), ratio=0.5)  # whole
        msp.add_arc((1, 1, 2), 2, 10, 100, dxfattribs={"extrusion": (1, 1, 1)})

    doc = _doc_with(add)
    curves = _read(tmp_path, doc)
    entities = list(doc.modelspace())
    for e, c in zip(entities, curves):
        if e.dxftype() == "ELLIPSE":
            ref = e.construction_tool()
            span = ezdxf.math.ellipse_param_span(ref.start_param, ref.end_param)
            t = ref.start_param + np.linspace(0, span, 33)
            pts = np.array([list(v) for v in ref.vertices(t)])
        else:
            arc = e.dxftype() == "ARC"
            start = e.dxf.start_angle if arc else 0.0
            end = e.dxf.end_angle if arc else 360.0
            span = ezdxf.math.arc_angle_span_deg(start, end)
            pts = np.array([list(v) for v in e.vertices(start + np.linspace(0, span, 33))])
        if c.dim == 2:
            assert not np.any(pts[:, 2])
            pts = pts[:, :2]
        assert close(c(c.domain[0]), pts[0]) and close(c(c.domain[1]), pts[-1])
        _on_curve(c, pts, close)
    assert curves[-1].dim == 3  # the extruded arc lies in its own plane, in world space


def test_unread_entities_are_listed(tmp_path: Path) -> None:
    def add(msp: Any) -> None:
        msp.add_text("hello")
        msp.add_text("again")
        msp.add_point((1, 1))
        msp.add_line((0, 0), (0, 0))  # zero length
        msp.add_circle((0, 0), 1)

    with pytest.warns(SkippedContentWarning, match=r"2 x TEXT") as record:
        curves = _read(tmp_path, _doc_with(add))
    assert len(curves) == 1
    w = record[0].message
    assert isinstance(w, SkippedContentWarning)
    assert w.skipped == {"TEXT": 2, "POINT": 1, "zero-length entity": 1}


# --- errors and hostile files ----------------------------------------------------------------


def _spline_file(tmp_path: Path, edit: Any) -> Path:
    def add(msp: Any) -> None:
        edit(msp.add_open_spline([(0, 0), (1, 1), (2, 0), (3, 1)], degree=3))

    path = tmp_path / "bad.dxf"
    _doc_with(add).saveas(path)
    return path


def _set_knots(s: Any) -> None:
    s.knots = [0, 0, 0, 1, 1, 1]


def _set_nan(s: Any) -> None:
    s.control_points = [(0, 0, 0), (float("nan"), 1, 0), (2, 0, 0), (3, 1, 0)]


def _set_weights(s: Any) -> None:
    s.weights = [1, 2]


def _set_degree(s: Any) -> None:
    s.dxf.degree = 9


@pytest.mark.parametrize(
    ("edit", "rule"),
    [
        (_set_knots, "knot_count"),
        (_set_nan, "finite"),
        (_set_weights, "weight_count"),
        (_set_degree, None),
    ],
)
def test_bad_spline_data_name_path_entity_and_rule(
    tmp_path: Path, edit: Any, rule: str | None
) -> None:
    path = _spline_file(tmp_path, edit)
    with pytest.raises(kw.FormatError) as info:
        kw.io.load_all(path)
    assert str(path) in str(info.value)
    assert "SPLINE entity #0 (handle" in str(info.value)
    assert info.value.argument == "path"
    if rule is not None:
        assert info.value.rule == rule


def test_hostile_files(tmp_path: Path) -> None:
    good = tmp_path / "good.dxf"
    kw.io.save(kw.NURBS.circle([0, 0], 1), good)
    text = good.read_text()
    cases = {
        "empty.dxf": "",
        "truncated.dxf": text[: len(text) // 2],
        "garbage.dxf": "\x00\xff" * 1000,
        "not-dxf.dxf": "hello world\n",
        "huge-count.dxf": text.replace("\n 72\n12\n", "\n 72\n999999999\n"),
    }
    for file, content in cases.items():
        path = tmp_path / file
        path.write_text(content, encoding="latin-1")
        try:
            curves = kw.io.load_all(path)
        except kw.FormatError as exc:
            assert str(path) in str(exc) and exc.argument == "path", file
        else:  # a wrong count the data contradict: ezdxf reads the data themselves
            assert file == "huge-count.dxf" and len(curves) == 1


def test_missing_file_and_directory_raise_oserror(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match=r"nope\.dxf"):
        kw.io.load_all(tmp_path / "nope.dxf")
    (tmp_path / "dir.dxf").mkdir()
    with pytest.raises(IsADirectoryError, match=r"dir\.dxf"):
        kw.io.load_all(tmp_path / "dir.dxf")


def test_unwritable_curves_are_refused_and_nothing_is_written(tmp_path: Path) -> None:
    path = tmp_path / "out.dxf"
    path.write_text("old")
    for bad in ([kw.BSpline.clamped([0.0, 1, 2], 2)], [kw.Bezier([[0, 0, 0, 0], [1, 1, 1, 1]])]):
        with pytest.raises(kw.FormatError, match="dimension") as info:
            kw.io.save([kw.NURBS.circle([0, 0], 1), *bad], path)
        assert info.value.rule == "dimension"
    with pytest.raises(kw.FormatError, match="degree >= 1"):
        kw.io.save(kw.Bezier([[1, 2]]), path)
    with pytest.raises(kw.FormatError, match="version"):
        kw.io.dxf.write([kw.Bezier([[0, 0], [1, 1]])], path, version="R12")
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.dxf"]


def test_no_warning_for_a_clean_file(tmp_path: Path) -> None:
    kw.io.save(kw.NURBS.circle([0, 0], 1), tmp_path / "c.dxf")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert len(kw.io.load_all(tmp_path / "c.dxf")) == 1
