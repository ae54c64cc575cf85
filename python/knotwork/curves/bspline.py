"""The curve classes: :class:`Bezier` and :class:`BSpline`.

Both are immutable values: every operation returns a new curve. Control points are
``(n_points, dim)`` float64 arrays (or ``(n_points,)`` for a scalar-valued curve); a
parameter array of shape ``s`` evaluates to ``s + (dim,)`` (or ``s`` for scalar
curves), a scalar ``u`` to ``(dim,)``.
"""

from __future__ import annotations

from typing import Any, NamedTuple, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._arrays import (
    Floats,
    as_affine,
    as_count,
    as_degree,
    as_domain,
    as_params,
    as_points,
    as_scalar,
    frozen,
)
from .._core import BSplineCore as _BSplineCore
from .._evaluation import derivatives, points
from ..errors import ControlPointError
from ..knots import KnotsLike, KnotVector
from ._geometry import GeometryMixin
from ._toolbox import SplineToolbox

__all__ = ["BSpline", "Bezier", "DeBoorNet"]


_Curve = TypeVar("_Curve", "Bezier", "BSpline")


def _call(curve: _Curve, u: ArrayLike, nu: int, extrapolate: bool, out: Floats | None) -> Floats:
    """``curve(u, nu)``: the points, or the values of the ``nu``-th derivative curve
    (made on first use and kept in ``curve._derived``; the curve is immutable)."""
    k = as_count(nu, "nu")
    if k == 0:
        return points(curve._core, u, curve._scalar, extrapolate, out)
    derived = curve._derived.get(k)
    if derived is None:
        derived = curve._derived[k] = curve.derivative(k)
    return derived(u, extrapolate=extrapolate, out=out)


def _fmt(x: float) -> str:
    return f"{x:g}"


class Bezier(GeometryMixin):
    """A Bezier curve ``P(u) = sum_i B_{n,i}(u) p_i`` on ``[0, 1]``, any degree and dimension.

    Evaluated by Horner's rule on the Bernstein form scaled by ``C(n, i)`` (Schumaker &
    Volk), whose terms are all positive multiples of the control points, up to degree 200,
    and by de Casteljau's convex combinations above: accurate and finite at any degree
    (no ``n!``).

    Parameters
    ----------
    control_points : array_like, shape (n + 1, dim) or (n + 1,)

    Examples
    --------
    >>> from knotwork import Bezier
    >>> b = Bezier([[0, 0], [1, 2], [3, 0]])
    >>> b.degree, b(0.5).tolist()
    (2, [1.25, 1.0])
    >>> b([0, 1]).tolist()
    [[0.0, 0.0], [3.0, 0.0]]
    """

    __slots__ = ("_control", "_core", "_derived", "_scalar")

    def __init__(self, control_points: ArrayLike) -> None:
        points, scalar = as_points(control_points)
        self._init(_core.BezierCore(points), scalar)

    def _init(self, core: _core.BezierCore, scalar: bool) -> None:
        self._core = core
        self._scalar = scalar
        self._control = frozen(core.control_points)
        # Hodographs made for ``curve(u, nu)``, by order (the curve is immutable).
        self._derived: dict[int, Bezier] = {}

    @classmethod
    def _wrap(cls, core: _core.BezierCore, scalar: bool) -> Bezier:
        curve = cls.__new__(cls)
        curve._init(core, scalar)
        return curve

    @property
    def degree(self) -> int:
        """The degree ``n``: one less than the number of control points."""
        return int(self._core.degree)

    @property
    def dim(self) -> int:
        """The dimension of the points (1 for a scalar curve)."""
        return int(self._core.dim)

    @property
    def control_points(self) -> Floats:
        """The control points, read-only, ``(n + 1, dim)`` (``(n + 1,)`` for a scalar curve)."""
        return self._control[:, 0] if self._scalar else self._control

    @property
    def domain(self) -> tuple[float, float]:
        """Always ``(0.0, 1.0)``."""
        return (0.0, 1.0)

    def __call__(
        self,
        u: ArrayLike,
        nu: int = 0,
        *,
        extrapolate: bool = False,
        out: Floats | None = None,
    ) -> Floats:
        """The points at ``u`` (in ``[0, 1]`` unless ``extrapolate=True``), or with
        ``nu > 0`` the ``nu``-th derivatives there (as scipy's ``BSpline(x, nu)``).

        ``out``, a C-contiguous writeable float64 array of the result's shape, receives
        the values instead of a new array (and is returned).

        Examples
        --------
        >>> b = Bezier([[0, 0], [1, 2], [3, 0]])
        >>> b(0.5).tolist(), b(0.5, 1).tolist(), b(0.5, 2).tolist()
        ([1.25, 1.0], [3.0, 0.0], [2.0, -8.0])
        """
        return _call(self, u, nu, extrapolate, out)

    def de_casteljau(self, u: float, *, extrapolate: bool = False) -> list[Floats]:
        """Every level of de Casteljau's construction at ``u``.

        Level 0 is the control polygon; each next level divides every segment of the one
        before in the ratio ``u : 1 - u``; the last level is the single point ``P(u)``.
        ``u`` must lie in ``[0, 1]`` unless ``extrapolate=True`` (the same construction,
        with ratios outside ``[0, 1]``).

        Examples
        --------
        >>> levels = Bezier([[0, 0], [1, 2], [3, 0]]).de_casteljau(0.25)
        >>> [level.tolist() for level in levels]
        [[[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]], [[0.25, 0.5], [1.5, 1.5]], [[0.5625, 0.75]]]
        """
        levels = self._core.de_casteljau(as_scalar(u, "u"), bool(extrapolate))
        return [np.asarray(level) for level in levels]

    def split(self, u: float) -> tuple[Bezier, Bezier]:
        """The pieces on ``[0, u]`` and ``[u, 1]``, each as a Bezier curve on ``[0, 1]``.

        Examples
        --------
        >>> left, right = Bezier([0, 1, 0]).split(0.5)
        >>> left.control_points.tolist(), right.control_points.tolist()
        ([0.0, 0.5, 0.5], [0.5, 0.5, 0.0])
        """
        a, b = self._core.split(as_scalar(u, "u"))
        return Bezier._wrap(a, self._scalar), Bezier._wrap(b, self._scalar)

    def derivative(self, order: int = 1) -> Bezier:
        """The ``order``-th derivative (the hodograph), a Bezier curve of degree ``n - order``.

        The end tangent is ``n (p_1 - p_0)`` (the notes print ``p_1 - p_0``: the direction
        is right, the length is not).

        Examples
        --------
        >>> Bezier([[0, 0], [1, 1], [2, 1], [3, 0]]).derivative()(0).tolist()
        [3.0, 3.0]
        """
        return Bezier._wrap(self._core.derivative(as_count(order, "order")), self._scalar)

    def reversed(self) -> Bezier:
        """The same curve traversed backwards: ``Q(u) = P(1 - u)``."""
        return Bezier._wrap(self._core.reversed(), self._scalar)

    def to_bspline(self) -> BSpline:
        """The same curve as a clamped B-spline on knots ``0 (n+1 times), 1 (n+1 times)``."""
        return BSpline._wrap(self._core.to_bspline(), self._scalar)

    def elevate(self, times: int = 1) -> Bezier:
        """The same curve as a Bezier curve of degree ``n + times`` (The NURBS Book, eq. 5.36).

        Examples
        --------
        >>> Bezier([[0, 0], [3, 3], [6, 0]]).elevate().control_points.tolist()
        [[0.0, 0.0], [2.0, 2.0], [4.0, 2.0], [6.0, 0.0]]
        """
        return Bezier._wrap(self._core.elevate(as_count(times, "times")), self._scalar)

    def reduce(self, *, tol: float, full_output: bool = False) -> Any:
        """A Bezier curve of degree ``n - 1`` within ``tol`` of this one.

        The bound is computed, not estimated: the reduced curve elevated back differs
        from this one by a Bezier curve whose control points are the differences, and a
        Bezier curve lies in their convex hull. Raises :class:`~knotwork.DegreeError`
        (with the bound) when it exceeds ``tol``. With ``full_output=True`` returns
        ``(curve, bound)``.

        Examples
        --------
        >>> b = Bezier([[0, 0], [1, 2], [2, 0]]).elevate(2)
        >>> r, bound = b.reduce(tol=1e-12, full_output=True)
        >>> r.degree, bound < 1e-14
        (3, True)
        """
        core, bound = self._core.reduce(as_scalar(tol, "tol"))
        curve = Bezier._wrap(core, self._scalar)
        return (curve, float(bound)) if full_output else curve

    def transform(self, matrix: ArrayLike, offset: ArrayLike | None = None) -> Bezier:
        """The curve under ``x -> matrix @ x + offset`` (affine invariance: on the control points).

        ``matrix`` is ``(out_dim, dim)``; the result has dimension ``out_dim``.

        Examples
        --------
        >>> Bezier([[1, 0], [0, 1]]).transform([[0, -1], [1, 0]], [1, 1]).control_points.tolist()
        [[1.0, 2.0], [0.0, 1.0]]
        """
        m, o = as_affine(matrix, offset, self.dim)
        return Bezier._wrap(self._core.transformed(m, o), self._scalar and m.shape[0] == 1)

    @classmethod
    def fit(cls, points: ArrayLike, degree: int, **options: Any) -> Bezier:
        """The least-squares Bezier curve of ``degree`` to ``points``.

        See :func:`knotwork.fit.fit_bezier` for the options (``parametrization``,
        ``weights``, ``fix_ends``).

        Examples
        --------
        >>> t = np.linspace(0, 1, 9)
        >>> b = Bezier.fit(np.column_stack([t, t**2]), 2, parametrization="uniform")
        >>> np.round(b.control_points, 12).tolist()
        [[0.0, 0.0], [0.5, 0.0], [1.0, 1.0]]
        """
        from ..fit import fit_bezier

        return fit_bezier(points, degree, **options)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Bezier):
            return NotImplemented
        return self._scalar == other._scalar and bool(np.array_equal(self._control, other._control))

    def __hash__(self) -> int:
        return hash((self._scalar, self._control.shape, self._control.tobytes()))

    def __repr__(self) -> str:
        return f"<Bezier degree={self.degree} dim={self.dim}>"

    def __reduce__(self) -> tuple[Any, ...]:
        return (Bezier, (self.control_points.tolist(),))

    def _repr_svg_(self) -> str:
        from ._svg import curve_svg

        return curve_svg(self)


class DeBoorNet(NamedTuple):
    """Every level of de Boor's algorithm at one parameter.

    ``levels[0]`` holds the ``degree + 1`` control points of the span, each next level
    one point fewer, the last one the point ``P(u)``.
    """

    span: int
    u: float
    levels: list[Floats]


class BSpline(GeometryMixin, SplineToolbox):
    """A B-spline curve ``P(u) = sum_i N_{i,p}(u) p_i``.

    Parameters
    ----------
    knots : KnotVector or array_like
        ``n_control + degree + 1`` non-decreasing knots, each repeated at most
        ``degree + 1`` times. The domain is ``[knots[degree], knots[n_control]]``.
    control_points : array_like, shape (n_control, dim) or (n_control,)
        A 1-d array makes a scalar-valued spline, which evaluates to ``u``'s shape
        (as ``scipy.interpolate.BSpline`` does).
    degree : int
        The degree ``p`` (the notes' order is ``k = p + 1``).
    periodic : bool, optional
        A closed curve: the control points and the knot spacing must wrap (see
        :meth:`closed`); evaluation then wraps any ``u`` into the domain.

    Examples
    --------
    >>> from knotwork import BSpline
    >>> c = BSpline([0, 0, 1, 2, 3, 3], [[0, 0], [1, 1], [2, 0], [3, 1]], 1)
    >>> c
    <BSpline degree=1 dim=2 n_control=4 domain=[0, 3]>
    >>> c(1.5).tolist(), c(3).tolist()
    ([1.5, 0.5], [3.0, 1.0])
    """

    __slots__ = ("_control", "_core", "_derived", "_knots", "_scalar")
    _core: _BSplineCore

    def __init__(
        self,
        knots: KnotsLike,
        control_points: ArrayLike,
        degree: int,
        *,
        periodic: bool = False,
    ) -> None:
        kv = knots if isinstance(knots, KnotVector) else KnotVector(knots)
        points, scalar = as_points(control_points)
        core = _core.BSplineCore(kv._core, points, as_degree(degree), bool(periodic))
        self._init(core, scalar)

    def _init(self, core: _BSplineCore, scalar: bool) -> None:
        self._core = core
        self._scalar = scalar
        self._knots = KnotVector._wrap(core.knots)
        self._control = frozen(core.control_points)
        # Derivative curves made for ``curve(u, nu)``, by order (the curve is immutable).
        self._derived: dict[int, BSpline] = {}

    @classmethod
    def _wrap(cls, core: _BSplineCore, scalar: bool) -> BSpline:
        curve = cls.__new__(cls)
        curve._init(core, scalar)
        return curve

    @classmethod
    def clamped(
        cls,
        control_points: ArrayLike,
        degree: int,
        *,
        domain: tuple[float, float] | None = None,
    ) -> BSpline:
        """The notes' clamped ("open", non-periodic) curve on the knots of equation (1.3).

        It passes through the first and the last control point.

        Examples
        --------
        >>> c = BSpline.clamped([[0, 0], [1, 2], [2, 2], [3, 0], [4, 1]], 3)
        >>> c.knots.tolist()
        [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 2.0, 2.0, 2.0]
        >>> c(2).tolist()
        [4.0, 1.0]
        """
        points, scalar = as_points(control_points)
        return cls._wrap(
            _core.BSplineCore.clamped(points, as_degree(degree), as_domain(domain)), scalar
        )

    @classmethod
    def unclamped(
        cls,
        control_points: ArrayLike,
        degree: int,
        *,
        domain: tuple[float, float] | None = None,
    ) -> BSpline:
        """The notes' periodic uniform ("non-open") curve on knots ``0, 1, ..., n + degree``.

        It does not pass through its end points; its domain is ``[degree, n_control]``
        (or ``domain``).

        Examples
        --------
        >>> c = BSpline.unclamped([[0, 0], [1, 1], [2, 0], [3, 1]], 3)
        >>> c.domain
        (3.0, 4.0)
        """
        points, scalar = as_points(control_points)
        return cls._wrap(
            _core.BSplineCore.unclamped(points, as_degree(degree), as_domain(domain)), scalar
        )

    @classmethod
    def closed(cls, control_points: ArrayLike, degree: int) -> BSpline:
        """The notes' closed periodic curve ``P(u) = sum_i N_{0,k}((u - i) mod (n+1)) p_i``.

        Its domain is ``[0, n + 1]`` for ``n + 1`` points, and it wraps any ``u``. It is
        stored as a B-spline on the integer knots ``-degree .. n + 1 + degree`` whose
        control points are the last ``degree`` points followed by all of them.

        Examples
        --------
        >>> square = [[0, 0], [1, 0], [1, 1], [0, 1]]
        >>> c = BSpline.closed(square, 3)
        >>> c.domain, c(0).tolist() == c(4).tolist()
        ((0.0, 4.0), True)
        """
        points, scalar = as_points(control_points)
        return cls._wrap(_core.BSplineCore.closed(points, as_degree(degree)), scalar)

    @property
    def control_points(self) -> Floats:
        """The control points, read-only, ``(n_control, dim)`` (``(n_control,)`` if scalar)."""
        return self._control[:, 0] if self._scalar else self._control

    def __call__(
        self,
        u: ArrayLike,
        nu: int = 0,
        *,
        extrapolate: bool = False,
        out: Floats | None = None,
    ) -> Floats:
        """The points at ``u``, or with ``nu > 0`` the ``nu``-th derivatives there.

        Outside the domain raises :class:`~knotwork.DomainError` unless
        ``extrapolate=True``, which continues the first and last spans' polynomials.
        A closed curve wraps any ``u``. ``nu`` evaluates the derivative curve
        (:meth:`derivative`, made once and kept), as scipy's ``BSpline(x, nu)`` does;
        :meth:`derivatives` gives every order up to ``nu`` at once. ``out``, a
        C-contiguous writeable float64 array of the result's shape, receives the values
        instead of a new array (and is returned).

        Examples
        --------
        >>> c = BSpline.clamped([[0, 0], [1, 2], [3, 0]], 2)
        >>> buffer = np.empty((3, 2))
        >>> c([0, 0.5, 1], out=buffer) is buffer
        True
        >>> c(0.0, 1).tolist(), c(0.0, 2).tolist()
        ([2.0, 4.0], [2.0, -8.0])
        """
        return _call(self, u, nu, extrapolate, out)

    def derivatives(
        self,
        u: ArrayLike,
        order: int,
        *,
        extrapolate: bool = False,
        out: Floats | None = None,
    ) -> Floats:
        """The point and its derivatives up to ``order`` in one pass (The NURBS Book, A3.2).

        Returns ``(order + 1,) + u.shape + (dim,)`` (``dim`` dropped for a scalar spline);
        ``out``, a C-contiguous writeable float64 array of that shape, receives them
        instead of a new array (and is returned).

        Examples
        --------
        >>> c = BSpline.clamped([[0, 0], [1, 2], [3, 0]], 2)
        >>> c.derivatives(0.0, 2).tolist()
        [[0.0, 0.0], [2.0, 4.0], [2.0, -8.0]]
        """
        return derivatives(self._core, u, order, self._scalar, extrapolate, out)

    def derivative(self, order: int = 1) -> BSpline:
        """The ``order``-th derivative as a B-spline of degree ``degree - order``.

        Examples
        --------
        >>> c = BSpline.clamped([0, 1, 4], 2)
        >>> d = c.derivative()
        >>> d.degree, d.control_points.tolist()
        (1, [2.0, 6.0])
        """
        return BSpline._wrap(self._core.derivative(as_count(order, "order")), self._scalar)

    def de_boor(self, u: float) -> DeBoorNet:
        """Every level of de Boor's algorithm at ``u`` (the B-spline de Casteljau)."""
        span, uu, levels = self._core.de_boor(as_scalar(u, "u"))
        return DeBoorNet(int(span), float(uu), [np.asarray(level) for level in levels])

    def to_beziers(self) -> list[Bezier]:
        """The Bezier segments, one per non-empty knot span of the domain (A5.6).

        The notes: a cubic B-spline on 8 points is five cubic Bezier segments.

        Examples
        --------
        >>> pts = [[i, i % 3] for i in range(8)]
        >>> len(BSpline.clamped(pts, 3).to_beziers())
        5
        """
        return [Bezier._wrap(b, self._scalar) for _, _, b in self._core.to_beziers()]

    @classmethod
    def from_beziers(
        cls, curves: list[Bezier], breaks: ArrayLike | None = None, *, tol: float = 1e-12
    ) -> BSpline:
        """Joins Bezier curves of one degree, end to start, into a clamped B-spline.

        ``breaks`` (default ``0, 1, ..., len(curves)``) are the parameters of the joints;
        interior ones become knots of multiplicity ``degree``. Consecutive curves must
        meet within ``tol``.
        """
        if not curves or not all(isinstance(c, Bezier) for c in curves):
            raise ControlPointError("curves must be a non-empty list of Bezier curves")
        b = None if breaks is None else as_params(breaks, "breaks")[0]
        core = _core.BSplineCore.from_beziers([c._core for c in curves], b, as_scalar(tol, "tol"))
        return cls._wrap(core, curves[0]._scalar)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BSpline):
            return NotImplemented
        return (
            self.degree == other.degree
            and self.periodic == other.periodic
            and self._scalar == other._scalar
            and bool(np.array_equal(self.knots, other.knots))
            and bool(np.array_equal(self._control, other._control))
        )

    def __hash__(self) -> int:
        return hash((self.degree, self.periodic, self.knots.tobytes(), self._control.tobytes()))

    def __repr__(self) -> str:
        a, b = self.domain
        closed = " periodic" if self.periodic else ""
        return (
            f"<BSpline degree={self.degree} dim={self.dim} n_control={self.n_control} "
            f"domain=[{_fmt(a)}, {_fmt(b)}]{closed}>"
        )

    def __reduce__(self) -> tuple[Any, ...]:
        return (
            _rebuild_bspline,
            (self.knots.tolist(), self.control_points.tolist(), self.degree, self.periodic),
        )

    # --- fitting: curves through and near data (knotwork.fit) ---------------------------

    @classmethod
    def interpolate(cls, points: ArrayLike, degree: int = 3, **options: Any) -> BSpline:
        """The B-spline through every point (The NURBS Book, A9.1; banded solve).

        See :func:`knotwork.fit.interpolate` for the options (``parametrization``,
        ``knots``, ``end_derivatives``, ``bc_type``, ``closed``).

        Examples
        --------
        >>> pts = [[0, 0], [1, 2], [3, 3], [4, 0]]
        >>> c = BSpline.interpolate(pts, 3, parametrization="uniform")
        >>> np.round(c([0, 1 / 3, 2 / 3, 1]), 12).tolist()
        [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]]
        """
        from ..fit import interpolate

        return interpolate(points, degree, **options)

    @classmethod
    def fit(cls, points: ArrayLike, n_control: int, degree: int = 3, **options: Any) -> BSpline:
        """The least-squares B-spline with ``n_control`` control points (sec. 9.4.1).

        See :func:`knotwork.fit.fit` for the options (``parametrization``, ``weights``,
        ``fix_ends``, ``end_tangents``, ``knots``).
        """
        from ..fit import fit

        return fit(points, n_control, degree, **options)

    @classmethod
    def fit_tolerance(cls, points: ArrayLike, tol: float, degree: int = 3, **options: Any) -> Any:
        """Adds control points until the curve is within ``tol`` of every point.

        See :func:`knotwork.fit.fit_tolerance`.
        """
        from ..fit import fit_tolerance

        return fit_tolerance(points, tol, degree, **options)

    @classmethod
    def smooth(
        cls, points: ArrayLike, n_control: int | None = None, degree: int = 3, **options: Any
    ) -> Any:
        """A smoothing spline with a roughness penalty, ``lam`` given or chosen by GCV.

        See :func:`knotwork.fit.smooth`.
        """
        from ..fit import smooth

        return smooth(points, n_control, degree, **options)

    def _repr_svg_(self) -> str:
        from ._svg import curve_svg

        return curve_svg(self)


def _rebuild_bspline(
    knots: list[float], control_points: Any, degree: int, periodic: bool
) -> BSpline:
    return BSpline(knots, control_points, degree, periodic=periodic)
