"""OCCT curves through OCP (``cadquery-ocp``): ``Geom_BSplineCurve`` and
``Geom_BezierCurve`` (and their plane kin in ``Geom2d``) to and from knotwork.

OCCT keeps the distinct knots and their multiplicities, Cartesian poles and, for a
rational curve only, weights beside them (a curve given equal weights is stored as a
polynomial one). A periodic OCCT curve keeps its ``N`` poles once and its knots over one
period, first and last multiplicity equal; knotwork's closed form repeats the first
``degree`` poles at the end and keeps the whole knot vector: coming in, the knots are
continued by the period on both sides; going out, the window is moved, if need be, so
that the domain starts at the last copy of its first knot (OCCT's alignment of poles and
knots) and the poles turned with it. OCCT holds degrees 1 to 25
(``Geom_BSplineCurve.MaxDegree``), dimensions 2 (``Geom2d``) and 3, interior
multiplicities up to the degree (no jump) and knots more than one ulp apart.

Examples
--------
>>> from knotwork import BSpline
>>> c = BSpline.clamped([[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 1]], 2)
>>> g = c.to_occt()
>>> g.Degree(), g.NbPoles(), [g.Multiplicity(i) for i in range(1, g.NbKnots() + 1)]
(2, 4, [3, 1, 3])
>>> p = g.Value(0.7)
>>> bool(max(abs(p.X() - c(0.7)[0]), abs(p.Z() - c(0.7)[2])) < 1e-15)
True
>>> BSpline.from_occt(g) == c
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from .._arrays import Floats
from ..errors import DegreeError
from . import SplineParts, check_no_jump, curve_parts, peer_module, points_in, refused

if TYPE_CHECKING:
    from ..curves.base import Curve

__all__ = ["MAX_DEGREE", "from_occt", "to_occt"]

#: The highest degree of OCCT's curves (``Geom_BSplineCurve::MaxDegree()``).
MAX_DEGREE = 25
_DIMS = (2, 3)
_FAILURES = (
    "Standard_ConstructionError",
    "Standard_DimensionError",
    "Standard_DomainError",
    "Standard_RangeError",
    "Standard_Failure",
)


def _ocp(module: str) -> Any:
    return peer_module(f"OCP.{module}", "cad")


def from_occt(curve: Any) -> SplineParts:
    """The parts of a ``Geom_BSplineCurve``, ``Geom_BezierCurve``, ``Geom2d_BSplineCurve``
    or ``Geom2d_BezierCurve`` (read pole by pole, knot by knot).

    Parameters
    ----------
    curve : Geom_BSplineCurve, Geom_BezierCurve, Geom2d_BSplineCurve or Geom2d_BezierCurve

    Returns
    -------
    SplineParts
        The flat knot vector (a periodic curve's continued by the period on both sides,
        its first ``degree`` poles repeated at the end), Cartesian points (2-D from
        ``Geom2d``), the weights of a rational curve (None otherwise).

    Raises
    ------
    TypeError
        Another object (``GeomConvert.CurveToBSplineCurve_s`` makes B-splines of others).
    """
    geom, geom2d = _ocp("Geom"), _ocp("Geom2d")
    bezier = isinstance(curve, (geom.Geom_BezierCurve, geom2d.Geom2d_BezierCurve))
    if not bezier and not isinstance(curve, (geom.Geom_BSplineCurve, geom2d.Geom2d_BSplineCurve)):
        raise TypeError(
            "curve must be an OCCT Geom_BSplineCurve, Geom_BezierCurve or their Geom2d kin, "
            f"got {type(curve).__name__} (GeomConvert makes B-splines of other curves)"
        )
    p, n = int(curve.Degree()), int(curve.NbPoles())
    plane = isinstance(curve, (geom2d.Geom2d_BezierCurve, geom2d.Geom2d_BSplineCurve))
    poles = np.array([_coordinates(curve.Pole(i), plane) for i in range(1, n + 1)])
    weights = (
        np.array([curve.Weight(i) for i in range(1, n + 1)], dtype=float)
        if curve.IsRational()
        else None
    )
    if bezier:
        return SplineParts(np.repeat([0.0, 1.0], p + 1), poles, p, weights, False)
    values = np.array([curve.Knot(i) for i in range(1, curve.NbKnots() + 1)], dtype=float)
    mults = np.array([curve.Multiplicity(i) for i in range(1, curve.NbKnots() + 1)])
    if not curve.IsPeriodic():
        return SplineParts(np.repeat(values, mults), poles, p, weights, False)
    knots, index = _closed_window(values, mults, p)
    wrap = None if weights is None else weights[index]
    return SplineParts(knots, poles[index], p, wrap, True)


def _coordinates(point: Any, plane: bool) -> tuple[float, ...]:
    return (point.X(), point.Y()) if plane else (point.X(), point.Y(), point.Z())


def _closed_window(values: Floats, mults: Any, p: int) -> tuple[Floats, Any]:
    """A periodic OCCT curve's knots as knotwork's whole vector, and the index of each of
    its ``N + p`` control points among the ``N`` poles.

    The knots of one period, continued by the period ``T`` both ways, are read from ``p``
    places before the last copy of the first knot: there the domain starts.
    """
    period = np.repeat(values[:-1], mults[:-1])
    n_unique, T = len(period), values[-1] - values[0]
    start = int(mults[0]) - 1 - p
    i = np.arange(start, start + n_unique + 2 * p + 1)
    knots = period[i % n_unique] + (i // n_unique) * T
    return knots, np.arange(n_unique + p) % n_unique


def to_occt(curve: Curve, *, dimension: int | None = None) -> Any:
    """The OCCT curve holding ``curve``: a ``Geom_BezierCurve`` for a Bezier curve, a
    ``Geom_BSplineCurve`` for a B-spline or NURBS curve (``Geom2d_`` ones in the plane).

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
        Of degree 1 to :data:`MAX_DEGREE`, dimension 2 or 3, no interior knot of
        multiplicity ``degree + 1``.
    dimension : {2, 3}, optional
        The OCCT curve's dimension, the curve's own by default; 3 makes a plane curve a
        ``Geom_`` one with zero ``z`` (what STEP and IGES writers take).

    Returns
    -------
    Geom_BezierCurve, Geom_BSplineCurve, Geom2d_BezierCurve or Geom2d_BSplineCurve
        Rational where the curve has weights that differ (OCCT drops equal ones).

    Raises
    ------
    DegreeError
        Degree 0 or above :data:`MAX_DEGREE` (rule ``peer_degree``).
    ShapeError
        A dimension other than 2 and 3 (rule ``peer_dimension``).
    KnotError
        An interior knot of multiplicity ``degree + 1`` (``peer_multiplicity``), or knots
        OCCT finds too close (``peer_construction``, OCCT's own message).
    """
    parts = curve_parts(curve)
    p = parts.degree
    if not 1 <= p <= MAX_DEGREE:
        raise DegreeError(
            f"OCCT curves have degree 1 to {MAX_DEGREE}: degree {p} cannot be held",
            argument="degree",
            rule="peer_degree",
            value=p,
        )
    points = points_in(parts.control_points, _DIMS, "OCCT", dimension)
    plane = points.shape[1] == 2
    if not hasattr(curve, "knots"):
        return _bezier(points, parts.weights, plane)
    check_no_jump(parts.knots, p, "OCCT")
    if parts.periodic:
        values, mults, turn = _occt_period(parts.knots, p, len(points) - p)
        index = (np.arange(len(points) - p) + turn) % (len(points) - p)
    else:
        values, mults = np.unique(parts.knots, return_counts=True)
        index = np.arange(len(points))
    weights = None if parts.weights is None else parts.weights[index]
    return _bspline(points[index], weights, values, mults, p, parts.periodic, plane)


def _occt_period(t: Floats, p: int, n_unique: int) -> tuple[Floats, Any, int]:
    """Knots and multiplicities of one period, OCCT's way, of knotwork's closed knots
    ``t``, and by how many places the poles turn (the copies of ``t[p]`` after ``p``)."""
    turn = int(np.count_nonzero(t[p + 1 : p + n_unique] == t[p]))
    period = t[p + n_unique] - t[p]
    i = np.arange(len(t)) + turn
    shifted = np.where(i < len(t), t[np.minimum(i, len(t) - 1)], t[i - n_unique] + period)
    n = p + n_unique
    values, mults = np.unique(shifted[p : n + 1], return_counts=True)
    first = int(np.count_nonzero(shifted[: p + 1] == shifted[p]))
    mults[0] = mults[-1] = first
    return values, mults, turn


def _array(kind: str, values: Any) -> Any:
    out = getattr(_ocp("collections"), kind)(1, len(values))
    for i, v in enumerate(values):
        out.SetValue(i + 1, v)
    return out


def _poles(points: Floats, plane: bool) -> Any:
    gp = _ocp("gp")
    if plane:
        return _array("Array1_gp_Pnt2d", [gp.gp_Pnt2d(*map(float, q)) for q in points])
    return _array("Array1_gp_Pnt", [gp.gp_Pnt(*map(float, q)) for q in points])


def _bezier(points: Floats, weights: Floats | None, plane: bool) -> Any:
    module = _ocp("Geom2d") if plane else _ocp("Geom")
    make = module.Geom2d_BezierCurve if plane else module.Geom_BezierCurve
    poles = _poles(points, plane)
    if weights is None:
        return make(poles)
    return _construct(make, poles, _array("Array1_double", [float(w) for w in weights]))


def _bspline(
    points: Floats,
    weights: Floats | None,
    values: Floats,
    mults: Any,
    p: int,
    periodic: bool,
    plane: bool,
) -> Any:
    module = _ocp("Geom2d") if plane else _ocp("Geom")
    make = module.Geom2d_BSplineCurve if plane else module.Geom_BSplineCurve
    knots = _array("Array1_double", [float(k) for k in values])
    counts = _array("Array1_int", [int(m) for m in mults])
    poles = _poles(points, plane)
    if weights is None:
        return _construct(make, poles, knots, counts, p, periodic)
    w = _array("Array1_double", [float(x) for x in weights])
    return _construct(make, poles, w, knots, counts, p, periodic)


def _construct(make: Any, *args: Any) -> Any:
    """``make(*args)``, OCCT's construction errors as :class:`~knotwork.KnotError`."""
    std = _ocp("Standard")
    # OCP raises each OCCT exception as its own class, all straight below Exception.
    failures = tuple(getattr(std, name) for name in _FAILURES if hasattr(std, name))
    try:
        return make(*args)
    except failures as exc:  # the knots it finds too close, mainly: its own words
        raise refused("OCCT", str(exc)) from None
