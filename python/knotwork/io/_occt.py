"""STEP and IGES through OCCT's readers and writers (OCP, ``pip install knotwork[cad]``):
what the two formats share. Curves go to and from OCCT by :mod:`knotwork.interop.occt`.

Reading transfers the file's roots to one shape and takes each distinct edge once
(free curves, the edges of wires, faces and solids alike), in the edge's own parameter
direction: its curve, placed by the edge's location and trimmed to the edge's range,
as a B-spline (``GeomConvert``; exact for lines and conics, which become rational
quadratics). Faces and solids are listed as skipped content (their edges are read).
Writing makes one edge per curve in a compound.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from ..errors import FormatError
from ._common import Curve, check_readable, fault, from_peer, to_peers, warn_skipped, write_checked


def ocp(module: str, fmt: str) -> Any:
    import importlib

    try:
        return importlib.import_module(f"OCP.{module}")
    except ImportError:
        raise ImportError(
            f"reading and writing {fmt} files needs OCP: pip install 'knotwork[cad]'"
        ) from None


@contextlib.contextmanager
def static_int(fmt: str, key: str, value: int) -> Iterator[None]:
    """OCCT's global translator parameter ``key`` set to ``value`` for the call."""
    static = ocp("Interface", fmt).Interface_Static
    old = static.IVal_s(key)
    static.SetIVal_s(key, value)
    try:
        yield
    finally:
        static.SetIVal_s(key, old)


@contextlib.contextmanager
def quiet(fmt: str) -> Iterator[None]:
    """OCCT's default messenger prints transfer statistics and parse errors on stdout:
    its printers are taken off for the call and put back after (the errors come back
    to us through the reader's check list instead)."""
    messenger = ocp("Message", fmt).Message.DefaultMessenger_s()
    printers = messenger.Printers()
    saved = [printers.Value(i) for i in range(1, printers.Size() + 1)]
    for p in saved:
        messenger.RemovePrinter(p)
    try:
        yield
    finally:
        for p in saved:
            messenger.AddPrinter(p)


def read_shape(path: Any, fmt: str, make_reader: Callable[[], Any]) -> tuple[str, Any]:
    """The file's roots transferred to one shape, with the path's name."""
    name = check_readable(path)
    done = ocp("IFSelect", fmt).IFSelect_ReturnStatus.IFSelect_RetDone
    with quiet(fmt):
        try:
            reader = make_reader()
            status = reader.ReadFile(name)
            if status != done:
                raise fault(name, "file", f"OCCT cannot read it ({status.name})", f"{fmt}_read")
            _refuse_failed_checks(name, reader, fmt)
            if reader.TransferRoots() == 0:
                raise fault(name, "file", "no entity could be transferred", f"{fmt}_transfer")
            return name, reader.OneShape()
        except FormatError:
            raise
        except Exception as exc:  # Standard_Failure and kin
            raise fault(name, "file", f"OCCT: {type(exc).__name__}: {exc}", f"{fmt}_read") from None


def _refuse_failed_checks(name: str, reader: Any, fmt: str) -> None:
    """A FormatError for the first entity OCCT's load check failed (an unresolved
    reference, a parameter of the wrong type): OCCT would skip it without a word."""
    checks = reader.WS().ModelCheckList(True)
    failed: list[tuple[int, str]] = []
    checks.Start()
    while checks.More():
        check = checks.Value()
        if check.HasFailed():
            fails = "; ".join(check.CFail(i, True) for i in range(1, check.NbFails() + 1))
            failed.append((int(checks.Number()), fails))
        checks.Next()
    if failed:  # name an entity where one is at fault, else the file
        number, fails = max(failed, key=lambda f: f[0] > 0)
        where = f"entity {number} (in file order)" if number > 0 else "file"
        others = "; ".join(f for n, f in failed if n != number)
        text = f"{fails} (also: {others})" if others else fails
        raise fault(name, where, text, f"{fmt}_check", number)


def curves_of(name: str, shape: Any, fmt: str) -> list[Curve]:
    """Each distinct edge of ``shape`` as a curve; faces and solids listed as skipped."""
    from ..interop.occt import from_occt

    top_abs, top_exp = ocp("TopAbs", fmt), ocp("TopExp", fmt)
    tools, topods = ocp("TopTools", fmt), ocp("TopoDS", fmt)
    brep = ocp("BRep", fmt)
    edges = _shape_map(tools)
    top_exp.TopExp.MapShapes_s(shape, top_abs.TopAbs_ShapeEnum.TopAbs_EDGE, edges)
    curves: list[Curve] = []
    skipped: list[str] = []
    for i in range(1, edges.Extent() + 1):
        edge = topods.TopoDS.Edge(edges.FindKey(i))
        if brep.BRep_Tool.Degenerated_s(edge):
            skipped.append("degenerate edge")
            continue
        where = f"edge #{i - 1}"
        try:
            curves.append(from_peer(name, where, lambda e: from_occt(_bspline_of(e, fmt)), edge))
        except FormatError:
            raise
        except Exception as exc:  # OCCT's own failures
            raise fault(name, where, f"OCCT: {type(exc).__name__}: {exc}", f"{fmt}_curve") from None
    for kind in ("FACE", "SOLID"):
        found = _shape_map(tools)
        top_exp.TopExp.MapShapes_s(
            shape, getattr(top_abs.TopAbs_ShapeEnum, f"TopAbs_{kind}"), found
        )
        skipped.extend([kind.lower()] * found.Extent())
    warn_skipped(name, skipped)
    return curves


def _shape_map(tools: Any) -> Any:
    """An empty indexed map of shapes (TopTools' class up to OCCT 7.8, a template
    instance in OCP's collections module from 7.9 on)."""
    if hasattr(tools, "TopTools_IndexedMapOfShape"):
        return tools.TopTools_IndexedMapOfShape()
    import importlib

    collections = importlib.import_module("OCP.OCP.collections")
    return collections.IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher()


def _bspline_of(edge: Any, fmt: str) -> Any:
    """The edge's 3-D curve as a Geom_BSplineCurve on the edge's range, located."""
    brep, geom = ocp("BRep", fmt), ocp("Geom", fmt)
    convert = ocp("GeomConvert", fmt).GeomConvert
    adaptor = ocp("BRepAdaptor", fmt).BRepAdaptor_Curve(edge)
    first, last = adaptor.FirstParameter(), adaptor.LastParameter()
    curve = brep.BRep_Tool.Curve_s(edge, first, last)
    location = edge.Location()
    if not location.IsIdentity():
        curve = curve.Transformed(location.Transformation())
    if isinstance(curve, geom.Geom_BSplineCurve) and (first, last) == (
        curve.FirstParameter(),
        curve.LastParameter(),
    ):
        return curve  # the whole curve, periodic or not, as it is
    return convert.CurveToBSplineCurve_s(geom.Geom_TrimmedCurve(curve, first, last))


def compound_of(curves: Sequence[Curve], fmt: str) -> Any:
    """One edge per curve, in a compound (2-D curves at z = 0)."""
    from ..interop.occt import to_occt

    make_edge = ocp("BRepBuilderAPI", fmt).BRepBuilderAPI_MakeEdge
    builder = ocp("BRep", fmt).BRep_Builder()
    compound = ocp("TopoDS", fmt).TopoDS_Compound()
    builder.MakeCompound(compound)
    for geom in to_peers(curves, fmt, to_occt):
        builder.Add(compound, make_edge(geom).Edge())
    return compound


def write_with(path: Any, fmt: str, write: Callable[[str], bool]) -> None:
    """``write(tmp)`` (OCCT's writer, which says False on failure), quietly, atomically."""

    def quietly(tmp: str) -> bool:
        with quiet(fmt):
            return write(tmp)

    write_checked(path, f"OCCT could not write the {fmt} file", quietly)
