"""Geometric queries shared by every curve class (tangent, curvature, arc length, ...).

:class:`GeometryMixin` is a base of :class:`~knotwork.curves.Curve`, so of every curve
class; every method calls the Rust core (``knotwork::geometry``),
where each kernel cites its source. Conventions:

- parameters ``u`` of any shape give results of that shape (``+ (dim,)`` for vectors;
  the ``dim`` axis is dropped for a scalar curve, as in evaluation);
- every approximate method takes an explicit, absolute tolerance ``tol`` (in the
  curve's units, or in arc length) and says what it guarantees;
- where a quantity is undefined (a tangent at zero speed, a principal normal where
  the curve is straight) a :class:`~knotwork.ParameterError` names ``u`` and the value;
  there is no silent NaN.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Literal, NamedTuple, cast, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _core as _core_module
from .._arrays import (
    Floats,
    as_count,
    as_float_array,
    as_params,
    as_scalar,
    require_point_shape,
    shape_error,
)
from ..errors import ParameterError, ShapeError

__all__ = [
    "ClosestPoint",
    "GeometryMixin",
    "Intersections",
    "LineIntersections",
    "PlaneIntersections",
    "Polyline",
    "convex_hull_2d",
]

Indices = NDArray[np.int64]


class ClosestPoint(NamedTuple):
    """The closest points of a curve to query points.

    ``u`` and ``distance`` have the queries' shape, ``point`` that shape ``+ (dim,)``.
    """

    u: Floats
    point: Floats
    distance: Floats


class Polyline(NamedTuple):
    """A polyline through points of a curve: ``points`` ``(k, dim)`` at parameters ``u``."""

    points: Floats
    u: Floats


def _no_overlaps() -> Floats:
    empty = np.empty((0, 4))
    empty.flags.writeable = False
    return empty


class Intersections(NamedTuple):
    """Intersections of two curves: ``u`` on the first, ``v`` on the second, the points,
    and the stretches the curves share.

    For self-intersections ``u < v``. ``points`` is ``(k, dim)``, the first curve's points.
    ``overlaps`` is ``(m, 4)``: each row ``(u0, u1, v0, v1)`` is a stretch along which
    the curves coincide within ``tol``, from ``u0 < u1`` on the first curve, matched by
    ``v0`` and ``v1`` on the second (``v0 > v1`` where it runs the other way); no point
    of ``u`` lies on one. Empty for self-intersections.
    """

    u: Floats
    v: Floats
    points: Floats
    overlaps: Floats = _no_overlaps()


class LineIntersections(NamedTuple):
    """Intersections with the line ``point + t direction``: curve ``u``, line ``t``, points."""

    u: Floats
    t: Floats
    points: Floats


class PlaneIntersections(NamedTuple):
    """Intersections with a plane: curve parameters ``u`` and the points ``(k, 3)``."""

    u: Floats
    points: Floats


def convex_hull_2d(points: ArrayLike) -> Indices:
    """The convex hull of any 2-D points: indices of its vertices, counter-clockwise.

    The core's hull (Andrew's monotone chain, ``knotwork::geometry::convex_hull_2d``),
    the one :meth:`~GeometryMixin.control_hull` and :meth:`~GeometryMixin.span_hull`
    use: it starts at the smallest ``(x, y)``; points on an edge are not vertices; of
    equal points the first is kept; collinear points give the two extreme ones.

    Parameters
    ----------
    points : array_like, shape (n, 2)
        Finite.

    Examples
    --------
    >>> from knotwork.curves import convex_hull_2d
    >>> convex_hull_2d([[0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 0]]).tolist()
    [0, 1, 3, 4]
    """
    array = as_float_array(points, "points", ShapeError)
    if array.ndim != 2 or array.shape[1] != 2:
        raise shape_error("points", "(n, 2) for a plane hull", array.shape)
    if not np.isfinite(array).all():
        raise ParameterError(
            "points must be finite for a convex hull",
            argument="points",
            rule="finite",
        )
    return _core_module.convex_hull_2d(np.ascontiguousarray(array))


def _tol(value: Any) -> float:
    tol = as_scalar(value, "tol")
    if not (np.isfinite(tol) and tol > 0):
        raise ParameterError(
            f"tol must be positive and finite, got tol = {tol}",
            argument="tol",
            rule="finite_positive",
            value=tol,
        )
    return tol


def _vector(value: ArrayLike, argument: str, dim: int) -> Floats:
    array = as_float_array(value, argument, ParameterError)
    if array.shape != (dim,):
        raise ShapeError(
            f"{argument} must have shape ({dim},), got an array of shape {array.shape}",
            argument=argument,
            rule="shape",
            value=array.shape,
        )
    return np.ascontiguousarray(array)


def _core(curve: object) -> Any:
    """The Rust curve of a curve class (every class keeps it in ``_core``)."""
    return cast(Any, curve)._core


def _scalar(curve: object) -> bool:
    return bool(getattr(curve, "_scalar", False))


def _vectors(curve: object, values: Floats, shape: tuple[int, ...]) -> Floats:
    """``(m, dim)`` results in the parameters' shape (``dim`` dropped for scalar curves)."""
    if _scalar(curve):
        return values.reshape(shape)
    return values.reshape((*shape, values.shape[-1]))


def _vectors_at(curve: object, query: Callable[[Floats], Floats], u: ArrayLike) -> Floats:
    """The core's ``query`` (one vector per parameter) at parameters ``u`` of any shape."""
    flat, shape = as_params(u)
    return _vectors(curve, query(flat), shape)


def _numbers_at(query: Callable[[Floats], Floats], u: ArrayLike) -> Floats:
    """The core's ``query`` (one number per parameter) at parameters ``u``, in their shape."""
    flat, shape = as_params(u)
    return query(flat).reshape(shape)


def _cut(
    query: Any, dim: int, point: ArrayLike, axis: ArrayLike, axis_name: str, tol: float
) -> Any:
    """The core's intersections ``query`` with the line (``dim`` 2) or plane (``dim`` 3)
    through ``point`` along (normal to) ``axis``, the vectors and ``tol`` checked first."""
    p, a = _vector(point, "point", dim), _vector(axis, axis_name, dim)
    return query(p, a, _tol(tol))


class GeometryMixin:
    """Methods that every curve class gets: see each method's docstring."""

    __slots__ = ()

    # ------------------------------------------------------------------ differential

    def tangent(self, u: ArrayLike) -> Floats:
        """Unit tangents ``T = C'(u) / |C'(u)|``.

        Parameters
        ----------
        u : array_like
            Parameters in the domain.

        Returns
        -------
        ndarray, shape ``u.shape + (dim,)``

        Raises
        ------
        ParameterError
            Where the speed ``|C'(u)|`` is zero (``<= 1e-12 L / (b - a)``, ``L`` the
            diagonal of the control points' box): a cusp or a stationary point.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> parabola = Bezier([[-1, 1], [0, -1], [1, 1]])
        >>> parabola.tangent(0.5).tolist()
        [1.0, 0.0]
        """
        return _vectors_at(self, _core(self).tangent, u)

    def normal(self, u: ArrayLike) -> Floats:
        """Unit normals.

        In 2-D the left normal (the tangent turned by +90 degrees), so that
        ``C'' . N = kappa |C'|^2`` with the signed :meth:`curvature`; defined wherever
        the speed is not zero. In 3-D and above the principal normal
        ``(C'' - (C'' . T) T) / |...|``, undefined (a :class:`~knotwork.ParameterError`)
        where the curve is straight.

        Parameters
        ----------
        u : array_like

        Returns
        -------
        ndarray, shape ``u.shape + (dim,)``

        Examples
        --------
        >>> from knotwork import Bezier
        >>> Bezier([[-1, 1], [0, -1], [1, 1]]).normal(0.5).tolist()
        [-0.0, 1.0]
        """
        return _vectors_at(self, _core(self).normal, u)

    def binormal(self, u: ArrayLike) -> Floats:
        """Unit binormals ``B = T x N`` of a 3-D curve (``(C' x C'') / |C' x C''|``).

        Parameters
        ----------
        u : array_like
            Where the curve is not straight: a straight stretch is a
            :class:`~knotwork.ParameterError`.

        Returns
        -------
        ndarray, shape ``u.shape + (3,)``
            Normal to the osculating plane, ``(T, N, B)`` right-handed.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> arc = Bezier([[1, 0, 0], [1, 1, 0], [0, 1, 0]])
        >>> arc.binormal(0.3).tolist()
        [0.0, 0.0, 1.0]
        """
        return _vectors_at(self, _core(self).binormal, u)

    def curvature(self, u: ArrayLike) -> Floats:
        """Curvature ``kappa = |C' x C''| / |C'|^3``; signed in 2-D.

        In 2-D ``(x'y'' - y'x'') / |C'|^3``: positive where the curve turns left. The
        curvature of ``y = a x^2`` at its vertex is ``2a``.

        Parameters
        ----------
        u : array_like
            Where the speed is not zero (else a ParameterError).

        Returns
        -------
        ndarray, shape ``u.shape``
            ``kappa``, signed in 2-D (positive turning left), ``>= 0`` in 3-D and above.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> float(Bezier([[-1, 3], [0, -3], [1, 3]]).curvature(0.5))  # y = 3 x^2
        6.0
        """
        return _numbers_at(_core(self).curvature, u)

    def torsion(self, u: ArrayLike) -> Floats:
        """Torsion ``tau = (C' x C'') . C''' / |C' x C''|^2`` of a 3-D curve.

        Parameters
        ----------
        u : array_like
            Where ``C' x C''`` is not zero, like :meth:`binormal`.

        Returns
        -------
        ndarray, shape ``u.shape``
            ``tau``, zero where the curve is planar.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> twisted = Bezier([[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 3, 1]])
        >>> bool(twisted.torsion(0.5) > 0)
        True
        """
        return _numbers_at(_core(self).torsion, u)

    # ------------------------------------------------------------------ arc length

    @overload
    def length(
        self,
        u0: float | None = ...,
        u1: float | None = ...,
        *,
        tol: float = ...,
        full_output: Literal[False] = ...,
    ) -> float: ...

    @overload
    def length(
        self,
        u0: float | None = ...,
        u1: float | None = ...,
        *,
        full_output: Literal[True],
        tol: float = ...,
    ) -> tuple[float, float]: ...

    def length(
        self,
        u0: float | None = None,
        u1: float | None = None,
        *,
        tol: float = 1e-12,
        full_output: bool = False,
    ) -> float | tuple[float, float]:
        """Arc length ``integral_{u0}^{u1} |C'(u)| du`` to an absolute accuracy ``tol``.

        16-point Gauss-Legendre per knot span, compared with the rule on the two halves
        and halved again until the estimated error is below the span's share of
        ``tol``. The estimate is conservative; below ``~1e-15`` times the length the
        rounding of the sum dominates, which the estimate then reports.

        Parameters
        ----------
        u0, u1 : float, optional
            The range (the domain's ends by default); ``u1 < u0`` gives a negative length.
        tol : float, optional
            Absolute accuracy, positive.
        full_output : bool, optional
            Also return the error estimate.

        Returns
        -------
        float, or (float, float) with ``full_output``: ``(length, error_estimate)``.

        Examples
        --------
        >>> import math
        >>> from knotwork import Bezier
        >>> parabola = Bezier([[0, 0], [0.5, 0], [1, 1]])  # y = x^2, x in [0, 1]
        >>> exact = math.sqrt(5) / 2 + math.asinh(2) / 4
        >>> length, err = parabola.length(full_output=True)
        >>> abs(length - exact) < 1e-12, err < 1e-12
        (True, True)
        """
        a = None if u0 is None else as_scalar(u0, "u0")
        b = None if u1 is None else as_scalar(u1, "u1")
        value, error = _core(self).arc_length(a, b, _tol(tol))
        if full_output:
            return float(value), float(error)
        return float(value)

    def param_at_length(self, s: ArrayLike, *, tol: float = 1e-12) -> Floats:
        """The parameters ``u`` at arc lengths ``s`` from the domain's start.

        Solves ``L(a, u) = s`` by bisection-safeguarded Newton (``dL/du = |C'(u)|``) on
        the arc-length table of :meth:`length`; ``|L(a, u) - s| <= tol`` up to the
        quadrature's own (conservative) estimate.

        Parameters
        ----------
        s : array_like
            Arc lengths in ``[0, length()]``.
        tol : float, optional

        Returns
        -------
        ndarray, shape ``s.shape``

        Raises
        ------
        DomainError
            If some ``s`` lies outside ``[0, length()]``.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> line = Bezier([[0, 0], [0.3, 0.4], [2.7, 3.6], [3, 4]])  # length 5
        >>> u = line.param_at_length([0.0, 2.5, 5.0])
        >>> round(line.length(0, float(u[1])), 12), round(float(u[2]), 12)
        (2.5, 1.0)
        """
        flat, shape = as_params(s, "s")
        return _core(self).param_at_length(flat, _tol(tol)).reshape(shape)  # type: ignore[no-any-return]

    def sample_equal_length(self, n: int, *, tol: float = 1e-12) -> Floats:
        """``n >= 2`` parameters at equal arc-length steps, both ends included.

        Parameters
        ----------
        n : int
        tol : float, optional
            Accuracy of each step's length (see :meth:`param_at_length`).

        Returns
        -------
        ndarray, shape ``(n,)``

        Examples
        --------
        >>> from knotwork import Bezier
        >>> c = Bezier([[0, 0], [1, 2], [3, 2], [4, 0]])
        >>> u = c.sample_equal_length(5)
        >>> steps = [c.length(a, b) for a, b in zip(u[:-1], u[1:])]
        >>> max(steps) - min(steps) < 1e-11
        True
        """
        return _core(self).sample_equal_length(as_count(n, "n"), _tol(tol))  # type: ignore[no-any-return]

    # ------------------------------------------------------------------ closest point

    def closest_point(self, points: ArrayLike, *, tol: float = 1e-12) -> ClosestPoint:
        """The closest point of the curve to each query point (point inversion).

        The NURBS Book, 6.1: per Bezier piece (skipping pieces whose control-point box is
        farther than the best distance so far) the curve is sampled at ``4 (p + 1) + 1``
        parameters, and each local minimum is refined by Newton's iteration on
        ``C'(u) . (C(u) - P) = 0`` inside its bracket of samples, clamped to the domain,
        until the point moves by at most ``tol``.

        Parameters
        ----------
        points : array_like, shape ``(..., dim)`` (``(...)`` for a scalar curve)
        tol : float, optional
            Convergence test of Newton's iteration, in the curve's units.

        Returns
        -------
        ClosestPoint
            ``(u, point, distance)``, in the queries' shape.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> segment = Bezier([[1, 1], [4, 5]])
        >>> r = segment.closest_point([3, 0])
        >>> round(float(r.u), 12), r.point.round(12).tolist(), round(float(r.distance), 12)
        (0.08, [1.24, 1.32], 2.2)
        """
        dim = int(_core(self).dim)
        q = as_float_array(points, "points", ShapeError)
        if _scalar(self):
            q = q[..., np.newaxis]
        require_point_shape(q.shape, dim)
        shape = q.shape[:-1]
        flat = np.ascontiguousarray(q.reshape(-1, dim))
        u, p, d = _core(self).closest_point(flat, _tol(tol))
        return ClosestPoint(u.reshape(shape), _vectors(self, p, shape), d.reshape(shape))

    # ------------------------------------------------------------------ bounds, hulls

    def bounding_box(self) -> tuple[Floats, Floats]:
        """The tight axis-aligned box ``(min, max)`` of the curve itself.

        From the roots of the derivative of each coordinate on each Bezier piece (any
        degree; subdivision in Bernstein form), not from the control points.

        Returns
        -------
        (ndarray, ndarray), each of shape ``(dim,)`` (``()`` for a scalar curve)

        Examples
        --------
        >>> from knotwork import Bezier
        >>> lo, hi = Bezier([[-1, 1], [0, -1], [1, 1]]).bounding_box()
        >>> lo.tolist(), hi.tolist()
        ([-1.0, 0.0], [1.0, 1.0])
        """
        lo, hi = _core(self).bounding_box()
        if _scalar(self):
            return lo.reshape(()), hi.reshape(())
        return lo, hi

    def control_hull(self) -> Indices:
        """The convex hull of the control points of a 2-D curve (the convex hull property).

        Returns
        -------
        ndarray of int64
            Indices into the control points, counter-clockwise from the smallest
            ``(x, y)``; points on an edge are not vertices.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> Bezier([[0, 0], [1, 2], [2, 0.5], [3, 0]]).control_hull().tolist()
        [0, 3, 1]
        """
        return _core(self).control_hull()  # type: ignore[no-any-return]

    def span_hull(self, u: float) -> Indices:
        """The convex hull of the control points of the knot span holding ``u`` (2-D).

        The notes' strong convex hull property: on ``[u_i, u_{i+1})`` the curve lies in
        the hull of ``P_{i-p} .. P_i``. For a Bezier curve, the whole control polygon.

        Parameters
        ----------
        u : float

        Returns
        -------
        ndarray of int64
            Indices into the control points, counter-clockwise.

        Examples
        --------
        >>> from knotwork import BSpline
        >>> c = BSpline.clamped([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]], 3)
        >>> c.span_hull(1.5).tolist()
        [1, 3, 4, 2]
        """
        return _core(self).span_hull(as_scalar(u, "u"))  # type: ignore[no-any-return]

    # ------------------------------------------------------------------ flatten

    def flatten(self, tol: float) -> Polyline:
        """A polyline whose every chord stays within ``tol`` of its stretch of the curve.

        Each Bezier piece is halved until its control points lie within ``tol`` of the
        chord; by the convex hull property the piece then does too (a proven bound).

        Parameters
        ----------
        tol : float
            The largest distance of a curve point from its chord, positive.

        Returns
        -------
        Polyline
            ``(points, u)``: vertices on the curve and their increasing parameters.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> poly = Bezier([[0, 0], [1, 2], [3, 2], [4, 0]]).flatten(1e-3)
        >>> len(poly.u), poly.points[0].tolist(), poly.points[-1].tolist()
        (43, [0.0, 0.0], [4.0, 0.0])
        """
        points, u = _core(self).flatten(_tol(tol))
        return Polyline(points, u)

    # ------------------------------------------------------------------ intersections

    def intersect(self, other: GeometryMixin, *, tol: float = 1e-10) -> Intersections:
        """The intersections with another curve of the same dimension (2-D, 3-D, ...).

        Bezier subdivision of every pair of pieces with box culling until both parts
        are flat to ``tol``, then Newton refinement (in 2-D, near a tangency, Newton on
        the tangency system). Points where the curves come within ``tol`` are
        intersections; a tangential touch is found once. Where the curves share a
        stretch (a curve and its own split halves, sub-curves, reversed, refined or
        degree-elevated copies, collinear lines), the stretch is reported by its ends
        in ``overlaps`` (as dhermes/bezier reports a coincident segment): two pieces
        coincide there when each end of the stretch is an end of one piece lying on
        the other, and the pieces agree within ``tol`` between those ends under the
        affine map of parameters that joins them.

        Parameters
        ----------
        other : Bezier, BSpline or NURBS
        tol : float, optional
            Distance below which the curves meet.

        Returns
        -------
        Intersections
            ``(u, v, points, overlaps)``, the points sorted by ``u``, the stretches
            ``(u0, u1, v0, v1)`` by ``u0``.

        Raises
        ------
        ShapeError
            If the dimensions differ.
        ParameterError
            If the curves stay within ``tol`` of each other along a stretch that is not
            recognised as shared (two parametrisations of it not related by an affine
            map, such as a line with unevenly spaced control points against an evenly
            spaced one), or ``tol`` cannot be met (rule ``achievable``).

        Examples
        --------
        >>> from knotwork import Bezier
        >>> a = Bezier([[0, 0], [1, 2], [2, 0]])
        >>> b = Bezier([[0, 0.75], [2, 0.75]])
        >>> hits = a.intersect(b)
        >>> hits.u.round(12).tolist(), hits.points.round(12).tolist()
        ([0.25, 0.75], [[0.5, 0.75], [1.5, 0.75]])

        A curve and its left part up to ``u = 0.3`` share that stretch, which is the
        whole of the part:

        >>> left, right = a.split(0.3)
        >>> a.intersect(left).overlaps.round(12).tolist()
        [[0.0, 0.3, 0.0, 1.0]]
        >>> line = Bezier([[0, 0], [2, 0]])
        >>> line.intersect(Bezier([[3, 0], [1, 0]])).overlaps.round(12).tolist()
        [[0.5, 1.0, 1.0, 0.5]]
        """
        core = getattr(other, "_core", None)
        if core is None:
            raise TypeError(f"other must be a knotwork curve, got {type(other).__name__}")
        u, v, p, shared = _core(self).intersect(core, _tol(tol))
        return Intersections(u, v, p, shared)

    def self_intersections(self, *, tol: float = 1e-10) -> Intersections:
        """The points where a 2-D curve crosses (or touches) itself, ``u < v``.

        Pairs of pieces as in :meth:`intersect`; inside a piece, parts whose hodograph
        directions span less than a half-plane cannot loop, the others are halved.
        Cusps and the joints of pieces are not self-intersections.

        Parameters
        ----------
        tol : float, optional

        Returns
        -------
        Intersections

        Examples
        --------
        >>> from knotwork import Bezier
        >>> loop = Bezier([[0, 0], [2, 1], [-1, 1], [1, 0]])
        >>> hits = loop.self_intersections()
        >>> hits.points.round(12).tolist()
        [[0.5, 0.3]]
        """
        u, v, p = _core(self).self_intersections(_tol(tol))
        return Intersections(u, v, p)

    def intersect_line(
        self, point: ArrayLike, direction: ArrayLike, *, tol: float = 1e-10
    ) -> LineIntersections:
        """The intersections of a 2-D curve with the line ``point + t direction``.

        The roots of the signed distance ``n . (C(u) - point)``, a B-spline whose
        control points are ``n . (P_i - point)``, by Bezier subdivision per piece; its
        extrema within ``tol`` of zero are tangential touches, found once.

        Parameters
        ----------
        point, direction : array_like, shape (2,)
        tol : float, optional
            Distance from the line below which the curve meets it.

        Returns
        -------
        LineIntersections
            ``(u, t, points)``; ``t`` is the line parameter.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> parabola = Bezier([[-1, 1], [0, -1], [1, 1]])  # y = x^2
        >>> hits = parabola.intersect_line([0, 0.25], [1, 0])
        >>> hits.u.round(12).tolist(), hits.t.round(12).tolist()
        ([0.25, 0.75], [-0.5, 0.5])
        """
        cut = _cut(_core(self).intersect_line, 2, point, direction, "direction", tol)
        return LineIntersections(*cut)

    def intersect_plane(
        self, point: ArrayLike, normal: ArrayLike, *, tol: float = 1e-10
    ) -> PlaneIntersections:
        """The intersections of a 3-D curve with the plane through ``point`` normal to ``normal``.

        Parameters
        ----------
        point, normal : array_like, shape (3,)
        tol : float, optional
            How near the plane a point of the curve counts as on it.

        Returns
        -------
        PlaneIntersections
            ``(u, points)``.

        Examples
        --------
        >>> from knotwork import Bezier
        >>> c = Bezier([[0, 0, -1], [1, 0, 0], [2, 1, 1]])
        >>> hits = c.intersect_plane([0, 0, 0], [0, 0, 1])
        >>> hits.u.round(12).tolist(), hits.points.round(12).tolist()
        ([0.5], [[1.0, 0.25, 0.0]])
        """
        cut = _cut(_core(self).intersect_plane, 3, point, normal, "normal", tol)
        return PlaneIntersections(*cut)
