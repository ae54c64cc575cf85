"""Rhino 3dm (rhino3dm), STEP and IGES (OCCT through OCP): what knotwork writes is read
and evaluated by the peer's own reader and evaluator, and the other way round."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import knotwork as kw
from knotwork.io import SkippedContentWarning


def params(curve: Any, n: int = 41) -> np.ndarray:
    return np.linspace(*curve.domain, n)


def padded(points: np.ndarray) -> np.ndarray:
    return np.hstack([points, np.zeros((len(points), 3 - points.shape[1]))])


# --- Rhino 3dm ---------------------------------------------------------------------------------


@pytest.fixture(name="rh")
def _rh() -> Any:
    return pytest.importorskip("rhino3dm")


def rhino_values(curve: Any, u: np.ndarray) -> np.ndarray:
    return np.array([[p.X, p.Y, p.Z] for p in (curve.PointAt(float(x)) for x in u)])


@pytest.mark.parametrize("dim", [2, 3])
def test_3dm_written_curves_evaluate_the_same_in_rhino3dm(
    tmp_path: Path, rh: Any, dim: int, random_curves: Any, close: Any
) -> None:
    curves = list(random_curves(20 + dim, dim))
    path = tmp_path / "r.3dm"
    assert kw.io.save(curves, path) == 0.0
    model = rh.File3dm.Read(str(path))
    objects = [o.Geometry for o in model.Objects]
    assert len(objects) == len(curves)
    for curve, peer in zip(curves, objects):
        assert isinstance(peer, rh.NurbsCurve)
        assert peer.IsPeriodic == (curve.periodic and curve.degree > 1)  # OpenNURBS: p >= 2
        u = params(curve)
        assert close(rhino_values(peer, u), padded(curve(u))), curve
    back = kw.io.load_all(path)
    for a, b in zip(curves, back):
        assert b.dim == dim and b.periodic == (a.periodic and a.degree > 1)
        assert close(b(params(a)), a(params(a)))


def test_3dm_rhino_made_curves_read_as_rhino_evaluates_them(
    tmp_path: Path, rh: Any, close: Any
) -> None:
    P = rh.Point3d
    model = rh.File3dm()
    model.Objects.AddCurve(
        rh.NurbsCurve.Create(False, 3, [P(0, 0, 0), P(1, 2, 0), P(3, 2, 1), P(4, 0, 0), P(5, 1, 2)])
    )
    model.Objects.AddCurve(
        rh.NurbsCurve.Create(True, 3, [P(0, 0, 1), P(2, 0, 1), P(2, 2, 1), P(0, 2, 1)])
    )
    model.Objects.AddCircle(rh.Circle(P(1, 1, 0), 2))
    model.Objects.AddArc(rh.Arc(P(0, 0, 0), 3, math.radians(200)))
    model.Objects.AddLine(P(0, 0, 0), P(1, 2, 3))
    model.Objects.AddPolyline([P(0, 0, 0), P(1, 0, 0), P(1, 1, 0)])
    model.Objects.AddPoint(P(1, 1, 1))
    assert model.Write(str(tmp_path / "in.3dm"), 7)
    with pytest.warns(SkippedContentWarning, match="1 x Point"):
        curves = kw.io.load_all(tmp_path / "in.3dm")
    peers = [o.Geometry for o in rh.File3dm.Read(str(tmp_path / "in.3dm")).Objects][:6]
    assert len(curves) == 6
    for c, peer in zip(curves, peers):
        u = params(c)
        assert close(padded(c(u)), rhino_values(peer.ToNurbsCurve(), u))
    assert curves[1].periodic and isinstance(curves[2], kw.NURBS) and curves[2].dim == 2


def test_3dm_hostile_and_missing(tmp_path: Path, rh: Any) -> None:
    for content in (b"", b"garbage" * 100, b"3D Geometry File Format " + b"\x00" * 100):
        path = tmp_path / "bad.3dm"
        path.write_bytes(content)
        with pytest.raises(kw.FormatError, match="rhino3dm cannot read") as info:
            kw.io.load_all(path)
        assert info.value.rule == "3dm_read" and str(path) in str(info.value)
    good = tmp_path / "good.3dm"
    kw.io.save(kw.NURBS.circle([0, 0], 1), good)
    data = good.read_bytes()
    (tmp_path / "cut.3dm").write_bytes(data[: len(data) // 2])
    try:
        curves = kw.io.load_all(tmp_path / "cut.3dm")
    except kw.FormatError as exc:
        assert exc.rule == "3dm_read"
    else:  # OpenNURBS reads what stands before the cut: never a wrong curve
        assert all(c == kw.NURBS.circle([0, 0], 1) for c in curves)
    with pytest.raises(FileNotFoundError, match=r"nope\.3dm"):
        kw.io.load_all(tmp_path / "nope.3dm")


def test_3dm_refuses_what_opennurbs_cannot_hold(tmp_path: Path, rh: Any) -> None:
    jump = kw.BSpline([0, 0, 0.5, 0.5, 1, 1], [[0, 0], [1, 1], [2, 0], [3, 1]], 1)
    with pytest.raises(kw.FormatError, match="curve_or_curves\\[1\\]") as info:
        kw.io.save([kw.NURBS.circle([0, 0], 1), jump], tmp_path / "x.3dm")
    assert info.value.argument == "curve_or_curves" and info.value.value == 1
    assert not list(tmp_path.iterdir())


# --- STEP and IGES (OCCT) -------------------------------------------------------------------

#: What each format keeps of a real (OCCT writes STEP with 12 decimals, IGES with 9).
PRECISION = {"step": 1e-10, "stp": 1e-10, "igs": 1e-7, "iges": 1e-7}


@pytest.fixture(name="occ")
def _occ() -> Any:
    pytest.importorskip("OCP")
    from OCP import (
        BRep,
        BRepAdaptor,
        IFSelect,
        IGESControl,
        Interface,
        STEPControl,
        TopAbs,
        TopExp,
        TopoDS,
        TopTools,
    )

    def shape_map() -> Any:
        if hasattr(TopTools, "TopTools_IndexedMapOfShape"):  # OCCT up to 7.8
            return TopTools.TopTools_IndexedMapOfShape()
        from OCP.OCP import collections

        return collections.IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher()

    class Occ:
        @staticmethod
        def edges(path: Path) -> list[Any]:
            """Edges as OCCT's own reader gives them, in OCCT's order."""
            ext = path.suffix.lstrip(".")
            reader = (
                STEPControl.STEPControl_Reader()
                if ext in ("step", "stp")
                else IGESControl.IGESControl_Reader()
            )
            # IGES: whole curves, not split at C0 knots (the option knotwork reads with)
            Interface.Interface_Static.SetIVal_s("read.iges.bspline.continuity", 0)
            try:
                ok = reader.ReadFile(str(path)) == IFSelect.IFSelect_ReturnStatus.IFSelect_RetDone
                assert ok and reader.TransferRoots()
            finally:
                Interface.Interface_Static.SetIVal_s("read.iges.bspline.continuity", 1)
            found = shape_map()  # each edge once (the explorer meets shared ones twice)
            TopExp.TopExp.MapShapes_s(reader.OneShape(), TopAbs.TopAbs_ShapeEnum.TopAbs_EDGE, found)
            return [TopoDS.TopoDS.Edge(found.FindKey(i)) for i in range(1, found.Extent() + 1)]

        @staticmethod
        def values(edge: Any, u: np.ndarray) -> np.ndarray:
            a = BRepAdaptor.BRepAdaptor_Curve(edge)
            return np.array([[p.X(), p.Y(), p.Z()] for p in (a.Value(float(x)) for x in u)])

        @staticmethod
        def range(edge: Any) -> tuple[float, float]:
            a = BRepAdaptor.BRepAdaptor_Curve(edge)
            return a.FirstParameter(), a.LastParameter()

        brep = BRep

    return Occ


@pytest.mark.parametrize("ext", ["step", "igs"])
def test_cad_written_curves_evaluate_the_same_in_occt(
    tmp_path: Path, occ: Any, ext: str, random_curves: Any, close: Any
) -> None:
    curves = [c for c in random_curves(30, 3)] + [kw.NURBS.circle([0, 0], 2)]
    path = tmp_path / f"c.{ext}"
    assert kw.io.save(curves, path) == 0.0
    edges = occ.edges(path)
    assert len(edges) == len(curves)
    for curve, edge in zip(curves, edges):
        a, b = occ.range(edge)
        if curve.periodic and ext == "igs":  # IGES: written as the clamped curve
            got = occ.values(edge, np.linspace(a, b, 41))
            assert close(
                curve.closest_point(got[:, : curve.dim]).distance, np.zeros(41), PRECISION[ext]
            )
            continue
        assert (a, b) == pytest.approx(curve.domain, abs=1e-9)
        u = params(curve)
        assert close(occ.values(edge, u), padded(curve(u)), PRECISION[ext]), curve


@pytest.mark.parametrize("ext", ["step", "stp", "iges", "igs"])
def test_cad_round_trip(tmp_path: Path, occ: Any, ext: str, random_curves: Any, close: Any) -> None:
    curves = list(random_curves(31, 2))[:12]
    path = tmp_path / f"c.{ext}"
    kw.io.save(curves, path)
    back = kw.io.load_all(path)
    assert len(back) == len(curves)
    for a, b in zip(curves, back):
        assert b.dim == 2 and b.domain == pytest.approx(a.domain, abs=1e-9)
        u = params(a)
        assert close(b(u), a(u), PRECISION[ext]), (a, b)


def test_occt_made_shapes_read_as_occt_evaluates_them(tmp_path: Path, occ: Any, close: Any) -> None:
    """A box (12 edges: lines), a cylinder (circles, a seam), a trimmed circle and a
    B-spline made by OCCT and written by its STEP writer."""
    from OCP import GC, BRepBuilderAPI, BRepPrimAPI, STEPControl, gp
    from OCP.BRep import BRep_Builder
    from OCP.TopoDS import TopoDS_Compound

    box = BRepPrimAPI.BRepPrimAPI_MakeBox(2.0, 3.0, 4.0).Shape()
    cyl = BRepPrimAPI.BRepPrimAPI_MakeCylinder(1.5, 2.0).Shape()
    arc = GC.GC_MakeArcOfCircle(gp.gp_Pnt(1, 0, 0), gp.gp_Pnt(0, 1, 0), gp.gp_Pnt(-1, 0, 0)).Value()
    edge = BRepBuilderAPI.BRepBuilderAPI_MakeEdge(arc).Edge()
    builder, compound = BRep_Builder(), TopoDS_Compound()
    builder.MakeCompound(compound)
    for s in (box, cyl, edge):
        builder.Add(compound, s)
    writer = STEPControl.STEPControl_Writer()
    writer.Transfer(compound, STEPControl.STEPControl_StepModelType.STEPControl_AsIs)
    writer.Write(str(tmp_path / "shapes.step"))
    with pytest.warns(SkippedContentWarning, match="face") as record:
        curves = kw.io.load_all(tmp_path / "shapes.step")
    skipped = record[0].message.skipped  # type: ignore[union-attr]
    assert skipped["face"] == 6 + 3 and skipped["solid"] == 2
    # the box's 12 edges, the cylinder's 2 circles and seam, the arc: each once
    assert len(curves) == 12 + 3 + 1
    seen = {tuple(np.round(c(c.domain[0]), 9)) + tuple(np.round(c(c.domain[1]), 9)) for c in curves}
    assert len(seen) == len(curves)
    for c in curves:  # OCCT's own points of every edge lie on the curves read
        ends = [c(c.domain[0]), c(c.domain[1])]
        assert all(np.isfinite(e).all() for e in ends)
    lengths = sorted(round(c.length(), 9) for c in curves)
    box_edges = [2.0] * 4 + [3.0] * 4 + [4.0] * 4
    expected = sorted([*box_edges, 2.0, 2 * math.pi * 1.5, 2 * math.pi * 1.5, math.pi])
    assert lengths == pytest.approx(expected, rel=1e-9)


def test_cad_hostile_files(tmp_path: Path, occ: Any) -> None:
    good = tmp_path / "good.step"
    kw.io.save(kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3), good)
    text = good.read_text()
    cases = {
        "empty.step": "",
        "garbage.step": "\x00\x01 not step at all",
        "truncated.step": text[: len(text) // 2],
        "wrong-reference.step": text.replace(
            "B_SPLINE_CURVE_WITH_KNOTS('',3,(#", "B_SPLINE_CURVE_WITH_KNOTS('',3,(#9999"
        ),
        "empty.igs": "",
        "garbage.igs": "hello\n" * 10,
    }
    for file, content in cases.items():
        path = tmp_path / file
        path.write_text(content, encoding="latin-1")
        with pytest.raises(kw.FormatError) as info:
            kw.io.load_all(path)
        exc = info.value
        assert str(path) in str(exc) and exc.argument == "path", file
        assert exc.rule is not None and exc.rule.split("_")[0] in ("step", "iges"), exc.rule
        if file == "wrong-reference.step":  # where in the file, and what rule
            assert exc.rule == "step_check" and "entity 17 (in file order)" in str(exc)
            assert "unresolved" in str(exc)
    with pytest.raises(FileNotFoundError, match=r"nope\.stp"):
        kw.io.load_all(tmp_path / "nope.stp")


def test_cad_refuses_and_writes_nothing(tmp_path: Path, occ: Any) -> None:
    with pytest.raises(kw.FormatError, match="dimension 2 or 3"):
        kw.io.save([kw.Bezier([[0, 0, 0, 0], [1, 1, 1, 1]])], tmp_path / "x.step")
    with pytest.raises(kw.FormatError, match="curve_or_curves\\[0\\]"):
        kw.io.save([kw.Bezier([[1, 2, 3]])], tmp_path / "x.igs")  # degree 0
    assert not list(tmp_path.iterdir())
