"""Rational curves: :class:`NURBS`, with exact circles, arcs and ellipses.

A NURBS curve ``C(u) = sum_i N_{i,p}(u) w_i P_i / sum_i N_{i,p}(u) w_i`` (The NURBS
Book, eq. (4.2)) is kept, in the Rust core, as the polynomial B-spline on the weighted
points ``(w_i P_i, w_i)`` of one more dimension, whose projection ``x / w`` it is. Every
knot and degree operation of :class:`~knotwork.BSpline` works on that curve unchanged,
so a NURBS curve offers them all; a rational curve's derivative is not a NURBS curve of
lower degree, so there is :meth:`NURBS.derivatives` (A4.2) but no ``derivative()``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._arrays import (
    Floats,
    as_degree,
    as_flag,
    as_float_array,
    as_params,
    as_points,
    as_scalar,
    as_vector,
    frozen,
)
from .._core import NURBSCore as _NURBSCore
from ..errors import ParameterError, ShapeError, WeightError
from ..knots import KnotsLike, KnotVector
from ._toolbox import SplineToolbox
from .base import Curve
from .bspline import BSpline

if TYPE_CHECKING:
    from ..interop import SplineParts

__all__ = ["NURBS", "RationalDeBoorNet"]


def _old_form(
    degree: Any, old_form: tuple[Any, ...], weights: ArrayLike | None, call: str
) -> tuple[Any, ArrayLike | None]:
    """``(degree, weights)`` of a call in the new form (``..., degree, weights=w``) or in
    the old one (``..., w, degree``: weights before the degree, both positional)."""
    if not old_form:
        return degree, weights
    if len(old_form) > 1 or weights is not None:
        raise TypeError(f"{call}, degree, *, weights=None, ...) takes weights once, by name")
    return old_form[0], degree


def _as_weights(value: ArrayLike | None, n_control: int) -> Floats:
    """Weights as a 1-d float64 array of length ``n_control`` (the core checks the values);
    all 1 when ``value`` is None."""
    if value is None:
        return np.ones(n_control)
    try:
        w = as_vector(value, "weights", WeightError)
    except ShapeError as exc:  # a weight rule: the weights' own class, not a ShapeError
        raise WeightError(str(exc), argument="weights", rule=exc.rule, value=exc.value) from None
    # One weight per control point is the core's rule (and message): it checks.
    return w


def _as_vector(value: ArrayLike, argument: str) -> Floats:
    """A point or vector as a 1-d float64 array."""
    return as_vector(value, argument, ParameterError)


def _as_plane(plane: Any) -> tuple[Floats, Floats] | None:
    if plane is None:
        return None
    try:
        x, y = plane
    except (TypeError, ValueError) as exc:
        raise ShapeError(
            f"plane must be a pair (x_axis, y_axis) of vectors, got {plane!r}",
            argument="plane",
            rule="pair",
            value=repr(plane),
        ) from exc
    return _as_vector(x, "x_axis"), _as_vector(y, "y_axis")


class RationalDeBoorNet(NamedTuple):
    """Every level of the rational de Boor construction at one parameter.

    :class:`~knotwork.DeBoorNet`'s fields, and one more: ``levels[0]`` holds the
    ``degree + 1`` control points of the span, each next level one point fewer, the
    last one the point ``C(u)``; ``homogeneous[r]`` holds the same points as de Boor's
    algorithm computes them, in homogeneous coordinates ``(w x, w)``, of which
    ``levels[r]`` is the projection ``x / w``.
    """

    span: int
    u: float
    levels: list[Floats]
    homogeneous: list[Floats]


class NURBS(SplineToolbox):
    """A NURBS curve: ``C(u) = sum_i N_{i,p}(u) w_i P_i / sum_i N_{i,p}(u) w_i``.

    Parameters
    ----------
    knots : KnotVector or array_like
        As for :class:`~knotwork.BSpline`: ``n_control + degree + 1`` knots.
    control_points : array_like, shape (n_control, dim) or (n_control,)
        The points ``P_i`` (Cartesian, not weighted). A 1-d array makes a scalar curve.
    degree : int
        The degree ``p``.
    weights : array_like, shape (n_control,), keyword-only
        Finite, positive weights ``w_i`` (all 1 if left out). Equal weights give the
        B-spline on the same knots and points. (The old call ``NURBS(knots,
        control_points, weights, degree)``, weights before the degree, is still
        accepted.)
    periodic : bool, optional
        A closed curve: the first ``degree`` control points and weights must equal the
        last ``degree`` ones and the knot spacing must repeat (see :meth:`closed`).

    Examples
    --------
    A quarter of the unit circle: the quadratic with weights ``(1, sqrt(2)/2, 1)``.

    >>> import math
    >>> from knotwork import NURBS
    >>> w = math.sqrt(2) / 2
    >>> q = NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, w, 1])
    >>> q
    <NURBS degree=2 dim=2 n_control=3 domain=[0, 1]>
    >>> x, y = q(0.5)
    >>> bool(abs(math.hypot(x, y) - 1) < 1e-15)
    True
    """

    __slots__ = ("_weights",)
    _core: _NURBSCore
    _core_type = _NURBSCore
    _piece_kind = "NURBS"

    def __init__(
        self,
        knots: KnotsLike,
        control_points: ArrayLike,
        degree: int,
        *old_form: Any,
        weights: ArrayLike | None = None,
        periodic: bool = False,
    ) -> None:
        degree, weights = _old_form(degree, old_form, weights, "NURBS(knots, control_points")
        kv = knots if isinstance(knots, KnotVector) else KnotVector(knots)
        points, scalar = as_points(control_points)
        w = _as_weights(weights, len(points))
        core = _core.NURBSCore(
            kv._core, points, w, as_degree(degree), as_flag(periodic, "periodic")
        )
        self._init(core, scalar)

    def _init(self, core: _NURBSCore, scalar: bool) -> None:
        super()._init(core, scalar)
        self._weights = frozen(core.weights)

    def _state(self) -> dict[str, Any]:
        return {
            "knots": self.knots.tolist(),
            "control_points": self.control_points.tolist(),
            "degree": self.degree,
            "weights": self.weights.tolist(),
            "periodic": self.periodic,
        }

    # A rational curve's derivative is no NURBS curve: curve(u, nu) is the last order of
    # the quotient rule's recursion (A4.2), as derivatives() computes it.
    _nu_values = Curve._last_derivative

    # --- construction -------------------------------------------------------------------

    @classmethod
    def _from_parts(cls, parts: SplineParts, source: str) -> NURBS:
        """A peer's curve, rational or not (a polynomial one gets weights 1)."""
        return cls(
            parts.knots,
            parts.control_points,
            parts.degree,
            weights=parts.weights,
            periodic=parts.periodic,
        )

    @classmethod
    def closed(
        cls,
        control_points: ArrayLike,
        degree: int,
        *old_form: Any,
        weights: ArrayLike | None = None,
    ) -> NURBS:
        """The closed curve on ``n`` distinct points and their weights, domain ``[0, n]``.

        As :meth:`BSpline.closed <knotwork.BSpline.closed>`: stored on the integer knots
        ``-degree .. n + degree`` with the last ``degree`` points (and weights) repeated in
        front; evaluation wraps any ``u``. ``weights`` are all 1 if left out (the old
        call ``closed(control_points, weights, degree)`` is still accepted).

        Examples
        --------
        >>> c = NURBS.closed([[0, 0], [1, 0], [1, 1], [0, 1]], 2, weights=[1, 2, 1, 2])
        >>> c.domain, c.periodic, bool(np.allclose(c(0.5), c(4.5), atol=1e-15))
        ((0.0, 4.0), True, True)
        """
        degree, weights = _old_form(degree, old_form, weights, "NURBS.closed(control_points")
        points, scalar = as_points(control_points)
        w = _as_weights(weights, len(points))
        return cls._wrap(_core.NURBSCore.closed(points, w, as_degree(degree)), scalar)

    @classmethod
    def from_bspline(cls, bspline: BSpline, weights: ArrayLike | None = None) -> NURBS:
        """The B-spline's knots and control points with ``weights`` (all 1 by default).

        Examples
        --------
        >>> from knotwork import BSpline
        >>> b = BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2)
        >>> n = NURBS.from_bspline(b)
        >>> n.weights.tolist(), bool(np.allclose(n([0.3, 1.7]), b([0.3, 1.7]), atol=1e-15))
        ([1.0, 1.0, 1.0, 1.0], True)
        """
        if not isinstance(bspline, BSpline):
            raise TypeError(f"bspline must be a BSpline, got {type(bspline).__name__}")
        w = None if weights is None else _as_weights(weights, bspline.n_control)
        return cls._wrap(_core.NURBSCore.from_bspline(bspline._core, w), bspline._scalar)

    @classmethod
    def circle(
        cls,
        center: ArrayLike,
        radius: float,
        *,
        plane: tuple[ArrayLike, ArrayLike] | None = None,
    ) -> NURBS:
        """The whole circle, exactly: the 9-point rational quadratic (The NURBS Book, 7.5).

        Control points are the corners and edge midpoints of the circumscribed square,
        weights ``1, sqrt(2)/2, 1, ...``, knots ``0,0,0, 1/4,1/4, 1/2,1/2, 3/4,3/4, 1,1,1``;
        ``C(0) = C(1) = center + radius x``, counter-clockwise (from ``x`` towards ``y``).

        Parameters
        ----------
        center : array_like, shape (dim,)
            ``dim >= 2``.
        radius : float
            Positive.
        plane : (x_axis, y_axis), optional
            Two perpendicular direction vectors of dimension ``dim`` (their lengths do not
            matter); by default the first two coordinate axes.

        Examples
        --------
        >>> c = NURBS.circle([1, 2], 3)
        >>> c.n_control, c(0).tolist(), c(0.25).tolist()
        (9, [4.0, 2.0], [1.0, 5.0])
        >>> r = np.hypot(*(c(np.linspace(0, 1, 1000)) - [1, 2]).T)
        >>> bool(np.all(np.abs(r - 3) <= 1e-15 * 3 * 2))
        True
        """
        c = _as_vector(center, "center")
        core = _core.NURBSCore.circle(c, as_scalar(radius, "radius"), _as_plane(plane))
        return cls._wrap(core)

    @classmethod
    def arc(
        cls,
        center: ArrayLike,
        radius: float,
        start: float,
        end: float,
        *,
        plane: tuple[ArrayLike, ArrayLike] | None = None,
    ) -> NURBS:
        """The circular arc from angle ``start`` to ``end`` (radians), exactly (A7.1).

        One rational quadratic segment per started quarter turn, middle weights
        ``cos(dtheta / 2)``, on the domain ``[0, 1]``. ``end < start`` runs clockwise;
        ``|end - start|`` may be at most ``2 pi`` (A7.1 adds 360° to an end below the start
        instead: pass ``end + 2 pi`` for its behaviour).

        Examples
        --------
        >>> import math
        >>> a = NURBS.arc([0, 0], 2, 0, math.pi)
        >>> a.n_control, a.weights.round(12).tolist()
        (5, [1.0, 0.707106781187, 1.0, 0.707106781187, 1.0])
        >>> a(1).round(12).tolist()
        [-2.0, 0.0]
        """
        c = _as_vector(center, "center")
        core = _core.NURBSCore.arc(
            c,
            as_scalar(radius, "radius"),
            as_scalar(start, "start"),
            as_scalar(end, "end"),
            _as_plane(plane),
        )
        return cls._wrap(core)

    @classmethod
    def arc_through(cls, p0: ArrayLike, p1: ArrayLike, p2: ArrayLike) -> NURBS:
        """The circular arc from ``p0`` through ``p1`` to ``p2``, exactly (any dimension).

        The centre is the points' circumcentre; the arc is :meth:`arc` in the plane they
        span, starting at ``p0`` and turning towards ``p1``, on the domain ``[0, 1]``.
        Three points on one line (or two equal) are a
        :class:`~knotwork.errors.ParameterError` (rule ``"not_collinear"``).

        Examples
        --------
        >>> a = NURBS.arc_through([1, 0], [0, 1], [-1, 0])   # the upper half circle
        >>> a(0.5).round(12).tolist(), a(1).round(12).tolist()
        ([0.0, 1.0], [-1.0, 0.0])
        """
        points = [_as_vector(p, name) for p, name in ((p0, "p0"), (p1, "p1"), (p2, "p2"))]
        return cls._wrap(_core.NURBSCore.arc_through(*points))

    @classmethod
    def ellipse(cls, center: ArrayLike, major_axis: ArrayLike, minor: ArrayLike) -> NURBS:
        """The whole ellipse ``C(theta) = center + cos(theta) A + sin(theta) B``, exactly.

        Parameters
        ----------
        center : array_like, shape (dim,)
        major_axis : array_like, shape (dim,)
            The semi-major axis vector ``A`` (from the centre to a vertex).
        minor : float or array_like, shape (dim,)
            The semi-minor radius (2-D only: ``B`` is ``A`` turned by +90° and scaled to
            it), or the semi-minor axis vector ``B``, perpendicular to ``A``.

        Examples
        --------
        >>> e = NURBS.ellipse([0, 0], [2, 0], 1)
        >>> e(0).tolist(), e(0.25).round(15).tolist()
        ([2.0, 0.0], [0.0, 1.0])
        >>> x, y = e(np.linspace(0, 1, 100)).T
        >>> bool(np.allclose((x / 2) ** 2 + y**2, 1, rtol=0, atol=1e-15))
        True
        """
        c = _as_vector(center, "center")
        a = _as_vector(major_axis, "major_axis")
        b = as_float_array(minor, "minor", ParameterError)
        if b.ndim == 0:
            return cls._wrap(_core.NURBSCore.ellipse(c, a, float(b)))
        return cls._wrap(_core.NURBSCore.ellipse_in_plane(c, a, _as_vector(b, "minor")))

    @classmethod
    def elliptic_arc(
        cls,
        center: ArrayLike,
        x_axis: ArrayLike,
        y_axis: ArrayLike,
        start: float,
        end: float,
    ) -> NURBS:
        """The arc ``C(theta) = center + cos(theta) X + sin(theta) Y``, ``theta`` from
        ``start`` to ``end``, exactly (A7.1 mapped by the affine map of ``X`` and ``Y``).

        ``X`` and ``Y`` may be any two independent vectors (conjugate semi-diameters of
        the ellipse); ``theta`` is the ellipse's parameter angle, not the polar angle.

        Examples
        --------
        >>> import math
        >>> e = NURBS.elliptic_arc([0, 0, 1], [2, 0, 0], [0, 1, 1], 0, math.pi / 2)
        >>> e(1).round(15).tolist()
        [0.0, 1.0, 2.0]
        """
        core = _core.NURBSCore.elliptic_arc(
            _as_vector(center, "center"),
            _as_vector(x_axis, "x_axis"),
            _as_vector(y_axis, "y_axis"),
            as_scalar(start, "start"),
            as_scalar(end, "end"),
        )
        return cls._wrap(core)

    # --- properties ---------------------------------------------------------------------

    @property
    def weights(self) -> Floats:
        """The weights ``w_i``, read-only, ``(n_control,)``."""
        return self._weights

    @property
    def is_rational(self) -> bool:
        """``False`` when all weights are equal (to 8 ulps): the curve is then a B-spline."""
        return not self._core.is_polynomial()

    @property
    def homogeneous(self) -> BSpline:
        """The B-spline of dimension ``dim + 1`` on the points ``(w_i P_i, w_i)``."""
        return BSpline._wrap(self._core.homogeneous(), False)

    # --- the rational constructions ------------------------------------------------------

    def de_boor(self, u: float) -> RationalDeBoorNet:
        """Every level of the rational de Boor construction at ``u``.

        De Boor's algorithm runs on the homogeneous points ``(w_i P_i, w_i)`` (the
        polynomial curve :attr:`homogeneous`, The NURBS Book, eq. (4.5)); each level is
        also projected by ``x / w``, which is the rational construction seen in the
        curve's space. The shape is :class:`~knotwork.DeBoorNet`'s (``span``, ``u``,
        ``levels``: the projected points, the last one ``C(u)``) with the homogeneous
        levels added. ``u`` must lie in the domain; a closed curve wraps it.

        Parameters
        ----------
        u : float
            The parameter.

        Returns
        -------
        RationalDeBoorNet
            ``levels[r]`` has shape ``(degree + 1 - r, dim)``, ``homogeneous[r]`` shape
            ``(degree + 1 - r, dim + 1)`` (the weight last).

        Examples
        --------
        A quarter of the unit circle: every projected point lies on the circle's
        construction, the last one on the circle.

        >>> import math
        >>> w = math.sqrt(2) / 2
        >>> q = NURBS([0, 0, 0, 1, 1, 1], [[1, 0], [1, 1], [0, 1]], 2, weights=[1, w, 1])
        >>> net = q.de_boor(0.5)
        >>> net.span, [level.shape for level in net.levels]
        (2, [(3, 2), (2, 2), (1, 2)])
        >>> net.homogeneous[0][1].tolist() == [w, w, w]
        True
        >>> x, y = net.levels[-1][0]
        >>> bool(abs(math.hypot(x, y) - 1) < 1e-15)
        True
        """
        span, uu, levels, homogeneous = self._core.de_boor(as_scalar(u, "u"))
        return RationalDeBoorNet(
            int(span),
            float(uu),
            [np.asarray(level) for level in levels],
            [np.asarray(level) for level in homogeneous],
        )

    def rational_basis(self, u: ArrayLike) -> Floats:
        """The rational basis functions ``R_{i,p}(u)``: the dense ``(len(u), n_control)`` matrix.

        ``R_{i,p}(u) = N_{i,p}(u) w_i / sum_j N_{j,p}(u) w_j`` (The NURBS Book,
        eq. (4.2)), so that ``C(u) = sum_i R_{i,p}(u) P_i``. As for
        :func:`~knotwork.basis`, ``u`` may lie anywhere in the knot range (a closed
        curve's functions are those of its stored control points, ``u`` not wrapped);
        in the domain the functions are non-negative and sum to one. Where every
        ``N_{j,p}(u)`` vanishes (the ends of an unclamped knot range) the row is zero,
        the notes' ``0/0 = 0``.

        Parameters
        ----------
        u : float or array_like
            A scalar gives a row ``(n_control,)``; an array of shape ``s`` gives
            ``s + (n_control,)``.

        Returns
        -------
        numpy.ndarray
            The values ``R_{i,p}(u)``.

        Examples
        --------
        Weight 2 in the middle of a quadratic Bezier curve: at ``u = 1/2`` the
        Bernstein values ``(1/4, 1/2, 1/4)`` weigh ``(1/4, 1, 1/4)``, out of ``3/2``.

        >>> c = NURBS([0, 0, 0, 1, 1, 1], [[0, 0], [1, 1], [2, 0]], 2, weights=[1, 2, 1])
        >>> c.rational_basis(0.5).tolist() == [1 / 6, 2 / 3, 1 / 6]
        True
        >>> c.rational_basis([0.0, 1.0]).tolist()
        [[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
        """
        flat, shape = as_params(u)
        out = self._core.rational_basis(flat)
        return out.reshape((*shape, out.shape[1]))

    # --- the toolbox (the rest is SplineToolbox's) -------------------------------------

    def to_beziers(self) -> list[NURBS]:
        """The rational Bezier segments, one per non-empty knot span of the domain (A5.6).

        Segment ``i`` is the curve on ``[breakpoints[i], breakpoints[i + 1]]``
        reparametrised to ``[0, 1]``, as a NURBS curve on the Bezier knots
        ``0 (p + 1 times), 1 (p + 1 times)``.

        Examples
        --------
        >>> quarters = NURBS.circle([0, 0], 1).to_beziers()
        >>> len(quarters), quarters[1].control_points.tolist()
        (4, [[0.0, 1.0], [-1.0, 1.0], [-1.0, 0.0]])
        """
        return [self._same(s) for _, _, s in self._core.to_beziers()]

    def to_bspline(self) -> BSpline:
        """The same curve as a :class:`~knotwork.BSpline`, when all weights are equal.

        Raises :class:`~knotwork.WeightError` naming the first weight that differs.

        Examples
        --------
        >>> NURBS([0, 0, 1, 1], [[0, 0], [1, 1]], 1, weights=[2, 2]).to_bspline()
        <BSpline degree=1 dim=2 n_control=2 domain=[0, 1]>
        """
        return BSpline._wrap(self._core.to_bspline(), self._scalar)
