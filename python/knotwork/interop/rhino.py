"""rhino3dm (OpenNURBS) curves: ``NurbsCurve`` and ``BezierCurve`` to and from knotwork.

OpenNURBS keeps ``n + degree - 1`` knots: the two end knots of the whole vector, which
no point of the curve depends on, are left out. Coming in, knotwork puts them back:
for a periodic curve by the period (``t[0] = t[N] - T``, knotwork's closed form needs
it), else by mirroring the first and the last knot interval (a clamped end repeats its
knot once more; uniform knots stay uniform), so the knots of a knotwork curve come back
as they went out. Control points are homogeneous, ``(w x, w y, w z, w)``, in
``NurbsCurve.Points``; knotwork's are Cartesian. ``Point4d`` carries three coordinates:
curves of dimension 1 to 3 convert (a dimension-1 curve comes in as a scalar curve).

Examples
--------
>>> import rhino3dm
>>> from knotwork import NURBS
>>> circle = NURBS.circle([0, 0, 0], 2)
>>> r = circle.to_rhino()
>>> r.Order, len(r.Knots), r.IsRational
(3, 10, True)
>>> p = r.PointAt(0.125)
>>> bool(abs(p.X - circle(0.125)[0]) < 1e-15)
True
>>> back = NURBS.from_rhino(r)
>>> back.knots.tolist() == circle.knots.tolist()
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .._arrays import Floats
from ..errors import DegreeError
from . import (
    SplineParts,
    check_no_jump,
    check_weights,
    curve_parts,
    knot_error,
    peer_module,
    points_in,
    refused,
)

if TYPE_CHECKING:
    from ..curves.base import Curve

__all__ = ["from_rhino", "to_rhino", "to_rhino_bezier"]

_DIMS = (1, 2, 3)


def _rhino() -> Any:
    return peer_module("rhino3dm", "rhino")


def from_rhino(curve: Any) -> SplineParts:
    """The parts of a ``rhino3dm.NurbsCurve`` or ``rhino3dm.BezierCurve``.

    Weights are read off the homogeneous points (``Point4d.W``) and the points divided
    by them.

    Parameters
    ----------
    curve : rhino3dm.NurbsCurve or rhino3dm.BezierCurve
        Of dimension 1 to 3.

    Returns
    -------
    SplineParts
        The whole knot vector (the two end knots put back), Cartesian points, the weights
        of a rational curve (None otherwise), ``IsPeriodic``.

    Raises
    ------
    WeightError
        A weight that is not finite and positive (rule ``positive``).
    ShapeError
        A dimension above 3 (rule ``peer_dimension``).
    TypeError
        Another object (a rhino3dm ``Curve`` converts with ``ToNurbsCurve()``).
    """
    rh = _rhino()
    if isinstance(curve, rh.BezierCurve):
        curve = curve.ToNurbsCurve()  # OpenNURBS's own: the 2p Bezier knots, same CVs
    if not isinstance(curve, rh.NurbsCurve):
        raise TypeError(
            f"curve must be a rhino3dm NurbsCurve or BezierCurve, got {type(curve).__name__} "
            "(a rhino3dm Curve converts with its ToNurbsCurve())"
        )
    dim, p, n = int(curve.Dimension), int(curve.Order) - 1, len(curve.Points)
    points_in(np.zeros((1, dim)), _DIMS, "rhino3dm's Point4d", None)  # refuses dim > 3
    cv = np.array([[q.X, q.Y, q.Z, q.W] for q in (curve.Points[i] for i in range(n))])
    w = cv[:, 3]
    check_weights(w, "the rhino3dm curve's Points[{}].W")
    points = cv[:, :dim] / w[:, None]
    inner = np.array([curve.Knots[i] for i in range(len(curve.Knots))], dtype=float)
    periodic = bool(curve.IsPeriodic)
    knots = _whole_knots(inner, p, n, periodic)
    rational = bool(curve.IsRational)
    return SplineParts(
        knots, points[:, 0] if dim == 1 else points, p, w if rational else None, periodic
    )


def _whole_knots(inner: Floats, p: int, n: int, periodic: bool) -> Floats:
    """OpenNURBS's ``n + p - 1`` knots with the two end knots put back."""
    if periodic:  # knots[i + N] - knots[i] = T for every i (N = n - p unique points)
        period = inner[n - 1] - inner[p - 1]
        first, last = inner[n - p - 1] - period, inner[2 * p - 1] + period
    elif p == 1:  # one stored end knot: clamped, as every degree-1 curve may be read
        first, last = inner[0], inner[-1]
    else:  # the end intervals mirrored (a clamped end's knot repeats once more)
        first, last = 2 * inner[0] - inner[1], 2 * inner[-1] - inner[-2]
    return np.concatenate([[first], inner, [last]])


def to_rhino(curve: Curve, *, dimension: int | None = None) -> Any:
    """A ``rhino3dm.NurbsCurve`` holding ``curve`` (a Bezier curve too: on its knots
    ``0 (p + 1 times), 1 (p + 1 times)``).

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
        Of degree at least 1 (OpenNURBS's order is at least 2) and dimension 1 to 3.
    dimension : int, optional
        The rhino curve's dimension, the curve's own by default; a larger one (at most 3)
        adds zero coordinates (a plane curve as a 3-D one, which a ``File3dm`` expects).

    Returns
    -------
    rhino3dm.NurbsCurve
        Rational for a NURBS curve (even with equal weights), periodic (``IsPeriodic``)
        for a closed curve of degree 2 or more.

    Raises
    ------
    DegreeError
        Degree 0 (rule ``peer_degree``).
    ShapeError
        A dimension OpenNURBS's ``Point4d`` cannot carry (rule ``peer_dimension``).
    KnotError
        An interior knot of multiplicity ``degree + 1`` (``peer_multiplicity``), an empty
        first or last span: a closed curve's multiple seam knot (``peer_end_span``), or
        anything else OpenNURBS finds invalid (``peer_construction``, its log).
    """
    rh = _rhino()
    parts = curve_parts(curve)
    p = parts.degree
    if p < 1:
        raise DegreeError(
            "rhino3dm curves have order 2 or more (degree >= 1): degree 0 cannot be held",
            argument="degree",
            rule="peer_degree",
            value=p,
        )
    points = points_in(parts.control_points, _DIMS, "rhino3dm", dimension)
    n, dim = points.shape
    _check_knots(parts.knots, p, n)
    rational = parts.weights is not None
    out = rh.NurbsCurve(dim, rational, p + 1, n)
    w = parts.weights if parts.weights is not None else np.ones(n)
    xyz = np.hstack([points * w[:, None], np.zeros((n, 3 - dim))])
    for i in range(n):
        out.Points[i] = rh.Point4d(*xyz[i], w[i])
    for i, k in enumerate(parts.knots[1:-1]):
        out.Knots[i] = float(k)
    valid, log = out.IsValidWithLog  # a property in rhino3dm
    if not valid:  # a rule of OpenNURBS's that the checks above do not know
        raise refused("rhino3dm", log.strip())
    return out


def _check_knots(t: Floats, p: int, n: int) -> None:
    """OpenNURBS's knot rules: no knot repeated more than ``p`` times within its
    ``n + p - 1`` knots (no jump), and a domain whose first and last spans are not empty
    (a closed curve's seam knot is then simple)."""
    check_no_jump(t, p, "rhino3dm (OpenNURBS)")
    for end, (a, b) in (("first", (p, p + 1)), ("last", (n - 1, n))):
        if not t[a] < t[b]:
            message = (
                f"rhino3dm (OpenNURBS) needs the {end} span of the domain non-empty: "
                f"knots[{a}] = knots[{b}] = {t[a]!r} (a closed curve's seam knot must be simple)"
            )
            raise knot_error(message, "peer_end_span", float(t[a]))


def to_rhino_bezier(curve: Curve, *, dimension: int | None = None) -> Any:
    """A ``rhino3dm.BezierCurve`` holding a Bezier curve, or a NURBS curve of one piece on
    the Bezier knots of ``[0, 1]`` (a rational Bezier curve).

    Made by OpenNURBS itself from the ``NurbsCurve`` of :func:`to_rhino`
    (``ConvertSpanToBezier``: one span, the same control points).
    """
    curve_parts(curve).bezier_points("the curve")
    return to_rhino(curve, dimension=dimension).ConvertSpanToBezier(0)
