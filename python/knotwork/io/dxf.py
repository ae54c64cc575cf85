"""DXF drawings through `ezdxf <https://ezdxf.mozman.at>`_ (``pip install knotwork[dxf]``).

Reading takes the model space's curves, each as an exact knotwork curve:

- ``SPLINE``: degree, knots, control points and weights as stored (a periodic spline
  becomes a periodic curve when its data wrap; AutoCAD's periodic form, one knot more
  than control points, is unrolled). A spline with fit points only becomes the cubic
  through them that CAD programs draw: chord-length parameters, end derivatives the
  stored end tangents scaled to the total chord length, or zero second derivatives
  at the ends when a tangent is missing (:func:`knotwork.fit.interpolate`).
- ``LINE``, ``LWPOLYLINE`` and 2-D / 3-D ``POLYLINE``: degree-1 B-splines, or, where a
  vertex has a bulge, rational quadratics whose arcs are exact.
- ``ARC``, ``CIRCLE``, ``ELLIPSE``: exact rational quadratics (NURBS), in world
  coordinates (the object coordinate system of an extrusion is applied).

Curves whose points all have ``z = 0`` come back 2-D, others 3-D. Entities of other
types (text, hatches, block references, meshes...) are listed in a
:class:`~knotwork.io.SkippedContentWarning`. Writing stores every curve as a
``SPLINE`` (weights when rational, the closed and periodic flags when periodic) in a
DXF R2000 file (or a later version).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..curves import NURBS, BSpline
from ..errors import FormatError
from . import _pieces
from ._common import (
    Curve,
    build,
    check_readable,
    clamped_form,
    fault,
    finite_numbers,
    finite_points,
    need_dims,
    peer_fault,
    planar,
    replace_atomically,
    warn_skipped,
)

if TYPE_CHECKING:
    from ezdxf.entities.dxfgfx import DXFGraphic

__all__ = ["DXF_VERSIONS", "read", "write"]

#: The DXF versions :func:`write` produces (R2000 and later: SPLINE with weights).
DXF_VERSIONS = ("R2000", "R2004", "R2007", "R2010", "R2013", "R2018")

_CLOSED, _PERIODIC, _RATIONAL, _PLANAR = 1, 2, 4, 8
#: What a reader returns for an entity of zero extent (listed as skipped, not a curve).
_DEGENERATE = "zero-length entity"
_SPLINE_FRAME = 16  # a POLYLINE vertex that is a spline-fit frame point, not on the curve


def _ezdxf() -> Any:
    try:
        import ezdxf
    except ImportError:
        raise ImportError(
            "reading and writing .dxf files needs ezdxf: pip install 'knotwork[dxf]'"
        ) from None
    return ezdxf


def _where(e: DXFGraphic, index: int) -> str:
    return f"{e.dxftype()} entity #{index} (handle {e.dxf.handle})"


def read(path: Any) -> list[Curve]:
    """Every curve in the model space of the DXF file at ``path``, in file order.

    Raises
    ------
    FormatError
        For a file ezdxf cannot parse (truncated, not DXF) or an entity whose data
        break a rule (non-finite coordinates, wrong knot count...); the message names
        the path, the entity (type, index, handle) and the rule.
    OSError
        For a file that cannot be read; its message names the path.

    Examples
    --------
    >>> import os, tempfile, knotwork as kw
    >>> path = os.path.join(tempfile.mkdtemp(), "circle.dxf")
    >>> kw.io.save(kw.NURBS.circle([1, 2], 3), path)
    0.0
    >>> (c,) = kw.io.load_all(path)
    >>> c(0.25).round(12).tolist()
    [1.0, 5.0]
    """
    ezdxf = _ezdxf()
    name = check_readable(path)
    try:
        doc = ezdxf.readfile(name)
    except OSError as exc:
        if exc.errno is not None:  # the system's error (the file went away...)
            raise
        raise peer_fault(name, "ezdxf", exc, "dxf_structure") from None  # "not a DXF file"
    except Exception as exc:  # ezdxf's DXFStructureError, UnicodeDecodeError, ValueError...
        raise peer_fault(name, "ezdxf", exc, "dxf_structure") from None
    curves: list[Curve] = []
    skipped: list[str] = []
    for index, e in enumerate(doc.modelspace()):
        reader = _READERS.get(e.dxftype())
        if reader is None:
            skipped.append(e.dxftype())
            continue
        got = reader(name, _where(e, index), e)
        if isinstance(got, str):
            skipped.append(got)
        else:
            curves.append(got)
    warn_skipped(name, skipped)
    return curves


# --- SPLINE ------------------------------------------------------------------------------


def _spline(name: str, where: str, e: Any) -> Curve | str:
    flags = int(e.dxf.flags)
    if len(e.control_points):
        return _control_spline(name, where, e, flags)
    if len(e.fit_points):
        return _fit_spline(name, where, e, flags)
    raise fault(name, where, "a SPLINE needs control points or fit points, got none", "empty")


def _control_spline(name: str, where: str, e: Any, flags: int) -> Curve:
    p = int(e.dxf.degree)
    points = finite_points(name, where, "control_points", list(e.control_points))
    knots = finite_numbers(name, where, "knots", list(e.knots))
    weights = finite_numbers(name, where, "weights", list(e.weights)) if len(e.weights) else None
    if weights is not None and len(weights) != len(points):
        raise fault(
            name,
            where,
            f"weights must number one per control point ({len(points)}), got {len(weights)}",
            "weight_count",
            len(weights),
        )
    periodic = bool(flags & _PERIODIC)
    if periodic and len(knots) == len(points) + 1 and p >= 1:
        points, knots, weights = _unroll_periodic(points, knots, weights, p)
    pts = planar(points)

    def make(wrap: bool) -> Curve:
        if weights is None:
            return BSpline(knots, pts, p, periodic=wrap)
        return NURBS(knots, pts, p, weights=weights, periodic=wrap)

    if periodic:
        try:
            return make(True)
        except FormatError:
            raise
        except ValueError:
            pass  # the data do not wrap: the flag says closed, the curve is as stored
    return build(name, where, lambda: make(False))


def _unroll_periodic(
    points: np.ndarray, knots: np.ndarray, weights: np.ndarray | None, p: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """AutoCAD's periodic form (n points, n + 1 knots over one period) as the full
    B-spline: the last ``p`` points in front, ``p`` knots shifted by the period at
    each end."""
    n = len(points)
    period = knots[-1] - knots[0]
    take = min(p, n)
    front = knots[n - take : n] - period
    back = knots[1 : take + 1] + period
    full = np.concatenate([front, knots, back])
    pts = np.concatenate([points[n - take :], points])
    w = None if weights is None else np.concatenate([weights[n - take :], weights])
    return pts, full, w


def _fit_spline(name: str, where: str, e: Any, flags: int) -> Curve:
    from ..fit import interpolate

    q = planar(finite_points(name, where, "fit_points", list(e.fit_points)))
    closed = bool(flags & _CLOSED)
    if closed and len(q) > 2 and np.array_equal(q[0], q[-1]):
        q = q[:-1]
    if closed:
        return build(name, where, lambda: interpolate(q, 3, closed=True))
    has = e.dxf.hasattr("start_tangent") and e.dxf.hasattr("end_tangent")
    if not has:
        return build(name, where, lambda: interpolate(q, 3, bc_type="natural"))
    tangents = finite_points(name, where, "end tangents", [e.dxf.start_tangent, e.dxf.end_tangent])[
        :, : q.shape[1]
    ]
    chord = float(np.linalg.norm(np.diff(q, axis=0), axis=1).sum())
    lengths = np.linalg.norm(tangents, axis=1)
    if not np.all(lengths > 0):
        raise fault(name, where, "end tangents must be non-zero vectors", "tangent", None)
    d = tangents / lengths[:, None] * chord
    return build(name, where, lambda: interpolate(q, 3, end_derivatives=(d[0], d[1])))


# --- lines and polylines ------------------------------------------------------------------


def _line(name: str, where: str, e: Any) -> Curve | str:
    pts = planar(finite_points(name, where, "points", [e.dxf.start, e.dxf.end]))
    if np.array_equal(pts[0], pts[1]):
        return _DEGENERATE
    return build(name, where, lambda: _pieces.polyline(pts))


def _lwpolyline(name: str, where: str, e: Any) -> Curve | str:
    rows = finite_points(name, where, "vertices", list(e.get_points("xyb")))
    ocs = e.ocs()
    elevation = float(e.dxf.elevation)
    return _bulged(name, where, rows[:, :2], rows[:, 2], bool(e.closed), ocs, elevation)


def _polyline(name: str, where: str, e: Any) -> Curve | str:
    if not (e.is_2d_polyline or e.is_3d_polyline):
        return "POLYLINE (mesh)"
    vertices = [v for v in e.vertices if not int(v.dxf.flags) & _SPLINE_FRAME]
    xyz = finite_points(name, where, "vertices", [v.dxf.location for v in vertices])
    bulges = finite_numbers(name, where, "bulges", [v.dxf.get("bulge", 0.0) for v in vertices])
    if e.is_3d_polyline:
        return _chain(name, where, xyz, bool(e.is_closed))
    elevation = float(e.dxf.elevation[2]) if e.dxf.hasattr("elevation") else 0.0
    return _bulged(name, where, xyz[:, :2], bulges, bool(e.is_closed), e.ocs(), elevation)


def _chain(name: str, where: str, pts: np.ndarray, closed: bool) -> Curve | str:
    if closed:
        pts = np.vstack([pts, pts[:1]])
    keep = np.concatenate([[True], np.any(np.diff(pts, axis=0) != 0, axis=1)])
    pts = planar(pts[keep])
    if len(pts) < 2:
        return _DEGENERATE
    return build(name, where, lambda: _pieces.polyline(pts))


def _bulged(
    name: str,
    where: str,
    xy: np.ndarray,
    bulges: np.ndarray,
    closed: bool,
    ocs: Any,
    elevation: float,
) -> Curve | str:
    """A 2-D polyline in its object coordinate system, arcs exact, in world coordinates."""
    if closed:
        xy = np.vstack([xy, xy[:1]])
    moves = np.any(np.diff(xy, axis=0) != 0, axis=1)
    if not moves.any():
        return _DEGENERATE
    world = _to_world(ocs, elevation)
    if not np.any(bulges[:-1][moves] if not closed else bulges[moves]):
        keep = np.concatenate([[True], moves])
        return _chain(name, where, world(xy[keep]), False)
    pieces: list[NURBS] = []
    counts: list[int] = []
    for i in np.flatnonzero(moves):
        b = float(bulges[i])
        got = _pieces.bulge_arc(xy[i], xy[i + 1], b) if b else [_pieces.segment(xy[i], xy[i + 1])]
        pieces.extend(got)
        counts.append(len(got))
    mapped = [_map_piece(piece, world) for piece in pieces]
    return build(name, where, lambda: _pieces.join(mapped, _pieces.spread(counts)))


def _to_world(ocs: Any, elevation: float) -> Callable[[np.ndarray], np.ndarray]:
    """Maps 2-D object-coordinate points at ``elevation`` to world points (2-D when
    the object system is the world's and the elevation 0)."""
    ux, uy, uz = (np.array(list(v), dtype=float) for v in (ocs.ux, ocs.uy, ocs.uz))

    def world(xy: np.ndarray) -> np.ndarray:
        pts = xy[:, :1] * ux + xy[:, 1:2] * uy + elevation * uz
        return planar(pts)

    return world


def _map_piece(piece: NURBS, world: Callable[[np.ndarray], np.ndarray]) -> NURBS:
    return NURBS(piece.knots, world(piece.control_points), 2, weights=piece.weights)


# --- arcs, circles, ellipses ---------------------------------------------------------------


def _arc(name: str, where: str, e: Any) -> Curve | str:
    from ezdxf.math import arc_angle_span_deg

    start = float(e.dxf.start_angle) if e.dxftype() == "ARC" else 0.0
    end = float(e.dxf.end_angle) if e.dxftype() == "ARC" else 360.0
    span = arc_angle_span_deg(start, end) if e.dxftype() == "ARC" else 360.0
    r = float(e.dxf.radius)
    values = finite_numbers(name, where, "center, radius, angles", [*e.dxf.center, r, start, span])
    if not r > 0:
        raise fault(name, where, f"radius must be positive, got {r}", "radius", r)
    if span == 0:
        return _DEGENERATE
    ocs = e.ocs()
    ux, uy = (np.array(list(v), dtype=float) for v in (ocs.ux, ocs.uy))
    center = np.array(list(ocs.to_wcs(e.dxf.center)), dtype=float)
    a0 = math.radians(values[4])
    a1 = a0 + math.radians(values[5])
    return _conic(name, where, center, r * ux, r * uy, a0, a1)


def _ellipse(name: str, where: str, e: Any) -> Curve | str:
    from ezdxf.math import ellipse_param_span

    major = finite_points(name, where, "major_axis", list(e.dxf.major_axis))[0]
    z = finite_points(name, where, "extrusion", list(e.dxf.extrusion))[0]
    center = finite_points(name, where, "center", list(e.dxf.center))[0]
    ratio, t0, t1 = finite_numbers(
        name, where, "ratio, params", [e.dxf.ratio, e.dxf.start_param, e.dxf.end_param]
    )
    if not (np.linalg.norm(major) > 0 and ratio > 0 and np.linalg.norm(z) > 0):
        raise fault(name, where, "major_axis, ratio and extrusion must be non-zero", "axes")
    span = ellipse_param_span(t0, t1)
    if span == 0:
        return _DEGENERATE
    minor = np.cross(z, major)
    minor *= np.linalg.norm(major) * ratio / np.linalg.norm(minor)
    return _conic(name, where, center, major, minor, t0, t0 + span)


def _conic(
    name: str, where: str, c: np.ndarray, x: np.ndarray, y: np.ndarray, t0: float, t1: float
) -> Curve:
    if not (np.any(c[2:]) or np.any(x[2:]) or np.any(y[2:])):
        c, x, y = c[:2], x[:2], y[:2]
    return build(name, where, lambda: NURBS.elliptic_arc(c, x, y, t0, t1))


_READERS: dict[str, Callable[[str, str, Any], Curve | str]] = {
    "SPLINE": _spline,
    "LINE": _line,
    "LWPOLYLINE": _lwpolyline,
    "POLYLINE": _polyline,
    "ARC": _arc,
    "CIRCLE": _arc,
    "ELLIPSE": _ellipse,
}


# --- writing -------------------------------------------------------------------------------


def write(
    curves: Sequence[Curve], path: Any, *, tol: float | None = None, version: str = "R2000"
) -> float:
    """Writes each curve as a DXF ``SPLINE`` entity; returns the error bound, 0.0 (exact).

    ``tol`` is accepted for the common signature and not needed: DXF holds every
    knotwork curve of dimension 2 or 3 exactly. ``version`` is one of
    :data:`DXF_VERSIONS`.

    Raises
    ------
    FormatError
        For a curve that is not 2-D or 3-D, or of degree 0, or an unknown ``version``.
    """
    ezdxf = _ezdxf()
    if version not in DXF_VERSIONS:
        raise FormatError(
            f"version must be one of {DXF_VERSIONS}, got {version!r}",
            argument="version",
            rule="one_of",
            value=version,
        )
    need_dims(curves, (2, 3), "DXF")
    for i, c in enumerate(curves):
        if c.degree < 1:
            raise FormatError(
                f"curve_or_curves[{i}] must be of degree >= 1 for a DXF SPLINE, got 0",
                argument="curve_or_curves",
                rule="dxf_degree",
                value=i,
            )
    doc = ezdxf.new(version)
    msp = doc.modelspace()
    for c in curves:
        _add_spline(msp, c)
    replace_atomically(path, lambda tmp: doc.saveas(tmp))
    return 0.0


def _add_spline(msp: Any, curve: Curve) -> None:
    p, knots, points, weights = clamped_form(curve)
    xyz = np.zeros((len(points), 3))
    xyz[:, : points.shape[1]] = points
    s = msp.add_spline()
    s.dxf.degree = p
    s.control_points = [tuple(map(float, row)) for row in xyz]
    s.knots = [float(k) for k in knots]
    flags = _PLANAR if curve.dim == 2 else 0
    if weights is not None:
        s.weights = [float(w) for w in weights]
        flags |= _RATIONAL
    if getattr(curve, "periodic", False):
        flags |= _CLOSED | _PERIODIC
    s.dxf.flags = flags
