"""Rhino ``.3dm`` files through `rhino3dm <https://github.com/mcneel/rhino3dm>`_'s
``File3dm`` (``pip install knotwork[rhino]``), each curve converted by
:mod:`knotwork.interop.rhino` (OpenNURBS's knot convention, rational and periodic
curves).

Reading takes every object whose geometry is a curve (``NurbsCurve``, ``LineCurve``,
``ArcCurve``, ``PolylineCurve``, ``PolyCurve``...) as OpenNURBS's own exact NURBS form
(``ToNurbsCurve``); other objects (points, meshes, surfaces, breps, annotations) are
listed in a :class:`~knotwork.io.SkippedContentWarning`. Writing adds each curve as a
``NurbsCurve`` object (2-D curves at ``z = 0``; a Bezier curve on its Bezier knots).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ._common import Curve, check_readable, fault, from_peer, to_peers, warn_skipped, write_checked

__all__ = ["VERSION", "read", "write"]

#: The 3dm archive version :func:`write` produces (Rhino 7; rhino3dm writes 2 to 8).
VERSION = 7


def _rhino3dm() -> Any:
    try:
        import rhino3dm
    except ImportError:
        raise ImportError(
            "reading and writing .3dm files needs rhino3dm: pip install 'knotwork[rhino]'"
        ) from None
    return rhino3dm


def read(path: Any) -> list[Curve]:
    """Every curve object of the 3dm file at ``path``, in the file's object order.

    Raises
    ------
    FormatError
        For a file rhino3dm cannot read, or a curve knotwork cannot hold (the message
        names the path, the object's index and id, and the rule).
    OSError
        For a file that cannot be read (rhino3dm is handed readable files only), naming
        the path.

    Examples
    --------
    >>> import os, tempfile, knotwork as kw
    >>> path = os.path.join(tempfile.mkdtemp(), "c.3dm")
    >>> kw.io.save([kw.NURBS.circle([0, 0], 2), kw.Bezier([[0, 0, 1], [1, 2, 3]])], path)
    0.0
    >>> circle, line = kw.io.load_all(path)
    >>> circle(0.25).round(12).tolist(), line.dim
    ([0.0, 2.0], 3)
    """
    rh = _rhino3dm()
    name = check_readable(path)
    try:
        model = rh.File3dm.Read(name)
    except Exception as exc:
        raise fault(name, "file", f"rhino3dm: {type(exc).__name__}: {exc}", "3dm_read") from None
    if model is None:
        raise fault(
            name, "file", "rhino3dm cannot read it (not a 3dm file, or damaged)", "3dm_read"
        )
    curves: list[Curve] = []
    skipped: list[str] = []
    for index, obj in enumerate(model.Objects):
        geometry = obj.Geometry
        if not isinstance(geometry, rh.Curve):
            skipped.append(type(geometry).__name__)
            continue
        where = f"object #{index} ({type(geometry).__name__}, id {obj.Attributes.Id})"
        curves.append(from_peer(name, where, _parts_of, geometry))
    warn_skipped(name, skipped)
    return curves


def _parts_of(geometry: Any) -> Any:
    """The parts of any rhino3dm curve, through OpenNURBS's exact NURBS form."""
    from ..interop.rhino import from_rhino

    return from_rhino(geometry.ToNurbsCurve())


def write(curves: Sequence[Curve], path: Any, *, tol: float | None = None) -> float:
    """Writes each curve as a ``NurbsCurve`` object of a Rhino 7 file; returns 0.0 (exact).

    ``tol`` is accepted for the common signature and not needed.

    Raises
    ------
    FormatError
        For a curve that rhino3dm cannot hold (not 1-D to 3-D, degree 0, a jump in
        the knots), naming the curve's index and the rule.
    """
    rh = _rhino3dm()
    from ..interop.rhino import to_rhino

    model = rh.File3dm()
    for peer in to_peers(curves, "3dm", to_rhino):
        model.Objects.AddCurve(peer)
    write_checked(path, "rhino3dm could not write the file", lambda tmp: model.Write(tmp, VERSION))
    return 0.0
