"""Bezier curves: :class:`Bezier`, one polynomial piece on ``[0, 1]``."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal, NamedTuple, cast, overload

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._arrays import (
    Floats,
    as_affine,
    as_count,
    as_float_array,
    as_points,
    as_scalar,
    renamed_keyword,
)
from .._evaluation import Extrapolation, resolve
from ..errors import ShapeError
from . import _power, fitting
from .base import Curve

if TYPE_CHECKING:
    from .bspline import BSpline

__all__ = ["Bezier", "BezierReduction"]


class BezierReduction(NamedTuple):
    """:meth:`Bezier.reduce` with ``full_output=True``: the curve of one degree less and
    a bound on its distance from the original."""

    curve: Bezier
    bound: float


class Bezier(Curve):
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

    __slots__ = ()
    _core: _core.BezierCore

    def __init__(self, control_points: ArrayLike) -> None:
        points, scalar = as_points(control_points)
        self._init(_core.BezierCore(points), scalar)

    def _state(self) -> dict[str, Any]:
        return {"control_points": self.control_points.tolist()}

    def _nu_values(self, u: ArrayLike, k: int, extrapolate: bool, out: Floats | None) -> Floats:
        """``curve(u, k)``: the last order of :meth:`derivatives` (the core's; order ``k``
        is the ``k``-th hodograph's value, bit for bit, or ``±inf`` where that overflows
        float64, docs/accuracy.md); past the degree the zero curve's value, at once."""
        if k > self.degree:
            return super()._nu_values(u, k, extrapolate, out)
        return self._last_derivative(u, k, extrapolate, out)

    @property
    def domain(self) -> tuple[float, float]:
        """Always ``(0.0, 1.0)``."""
        return (0.0, 1.0)

    def de_casteljau(self, u: float, *, extrapolate: Extrapolation = False) -> list[Floats]:
        """Every level of de Casteljau's construction at ``u``.

        Level 0 is the control polygon; each next level divides every segment of the one
        before in the ratio ``u : 1 - u``; the last level is the single point ``P(u)``.
        ``u`` must lie in ``[0, 1]`` unless ``extrapolate=True`` (the same construction,
        with ratios outside ``[0, 1]``) or ``"periodic"`` (``u mod 1``).

        Examples
        --------
        >>> levels = Bezier([[0, 0], [1, 2], [3, 0]]).de_casteljau(0.25)
        >>> [level.tolist() for level in levels]
        [[[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]], [[0.25, 0.5], [1.5, 1.5]], [[0.5625, 0.75]]]
        """
        x, flag = resolve(self._core, as_scalar(u, "u"), extrapolate)
        levels = self._core.de_casteljau(float(np.asarray(x)), flag)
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
        return self._same(a), self._same(b)

    @renamed_keyword("order", "nu")
    def derivative(self, nu: int = 1) -> Bezier:
        """The ``nu``-th derivative (the hodograph), a Bezier curve of degree ``n - nu``
        (``order=``, the old name of ``nu``, warns).

        The end tangent is ``n (p_1 - p_0)`` (the notes print ``p_1 - p_0``: the direction
        is right, the length is not). Raises ``ControlPointError`` (rule
        ``representable``) where a coefficient ``n (p_{i+1} - p_i)`` is beyond float64
        (coordinates near ``±1.8e308``): no finite curve is that derivative;
        ``curve(u, nu)`` and ``derivatives`` still give its values, ``±inf`` included.

        Examples
        --------
        >>> Bezier([[0, 0], [1, 1], [2, 1], [3, 0]]).derivative()(0).tolist()
        [3.0, 3.0]
        """
        return self._same(self._core.derivative(as_count(nu, "nu")))

    def reversed(self) -> Bezier:
        """The same curve traversed backwards: ``Q(u) = P(1 - u)``."""
        return self._same(self._core.reversed())

    def to_bspline(self) -> BSpline:
        """The same curve as a clamped B-spline on knots ``0 (n+1 times), 1 (n+1 times)``."""
        return cast("BSpline", Curve._wrap_as("BSpline", self._core.to_bspline(), self._scalar))

    def elevate(self, times: int = 1) -> Bezier:
        """The same curve as a Bezier curve of degree ``n + times`` (The NURBS Book, eq. 5.36).

        Examples
        --------
        >>> Bezier([[0, 0], [3, 3], [6, 0]]).elevate().control_points.tolist()
        [[0.0, 0.0], [2.0, 2.0], [4.0, 2.0], [6.0, 0.0]]
        """
        return self._same(self._core.elevate(as_count(times, "times")))

    @overload
    def reduce(self, *, tol: float, full_output: Literal[False] = ...) -> Bezier: ...
    @overload
    def reduce(self, *, tol: float, full_output: Literal[True]) -> BezierReduction: ...
    def reduce(self, *, tol: float, full_output: bool = False) -> Bezier | BezierReduction:
        """A Bezier curve of degree ``n - 1`` within ``tol`` of this one.

        The bound is computed, not estimated: the reduced curve elevated back differs
        from this one by a Bezier curve whose control points are the differences, and a
        Bezier curve lies in their convex hull. Raises :class:`~knotwork.DegreeError`
        (with the bound) when it exceeds ``tol``. With ``full_output=True`` returns
        a :class:`BezierReduction` ``(curve, bound)``.

        Examples
        --------
        >>> b = Bezier([[0, 0], [1, 2], [2, 0]]).elevate(2)
        >>> r, bound = b.reduce(tol=1e-12, full_output=True)
        >>> r.degree, bound < 1e-14
        (3, True)
        """
        core, bound = self._core.reduce(as_scalar(tol, "tol"))
        curve = self._same(core)
        return BezierReduction(curve, float(bound)) if full_output else curve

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

    # --- other libraries (knotwork.interop) ---------------------------------------------

    def to_rhino(self, *, dimension: int | None = None) -> Any:
        """The curve as a ``rhino3dm.BezierCurve``
        (:func:`knotwork.interop.rhino.to_rhino_bezier`).

        Examples
        --------
        >>> r = Bezier([[0, 0, 0], [1, 2, 0], [3, 0, 1]]).to_rhino()
        >>> r.ControlVertexCount, r.PointAt(0.5)
        (3, Point3d(1.25, 1, 0.25))
        """
        from ..interop import rhino

        return rhino.to_rhino_bezier(self, dimension=dimension)

    @classmethod
    def from_rhino(cls, curve: Any) -> Bezier:
        """A ``rhino3dm.BezierCurve``, or a ``NurbsCurve`` of one piece on ``[0, 1]``, as a
        Bezier curve; a rational one is refused (:class:`~knotwork.WeightError`: use
        ``NURBS.from_rhino``).

        Examples
        --------
        >>> r = Bezier([[0, 0], [1, 2], [3, 0]]).to_rhino()
        >>> Bezier.from_rhino(r).control_points.tolist()
        [[0.0, 0.0], [1.0, 2.0], [3.0, 0.0]]
        """
        from ..interop import rhino

        source = "the rhino3dm curve"
        return cls(rhino.from_rhino(curve).polynomial(source).bezier_points(source))

    @classmethod
    def from_occt(cls, curve: Any) -> Bezier:
        """An OCCT ``Geom_BezierCurve`` (or ``Geom2d_``), or a B-spline one of one piece on
        ``[0, 1]``, as a Bezier curve; a rational one is refused
        (:class:`~knotwork.WeightError`: use ``NURBS.from_occt``).

        Examples
        --------
        >>> g = Bezier([[0, 0, 0], [1, 2, 0], [3, 0, 1]]).to_occt()
        >>> type(g).__name__, Bezier.from_occt(g)(0.5).tolist()
        ('Geom_BezierCurve', [1.25, 1.0, 0.25])
        """
        from ..interop import occt

        source = "the OCCT curve"
        return cls(occt.from_occt(curve).polynomial(source).bezier_points(source))

    @classmethod
    def from_bpoly(cls, bp: Any) -> Bezier:
        """A ``scipy.interpolate.BPoly`` of one piece on ``[0, 1]`` as a Bezier curve: its
        coefficients are the control points (:class:`~knotwork.DomainError` for another
        interval: make a BSpline of it).

        Examples
        --------
        >>> from scipy.interpolate import BPoly
        >>> Bezier.from_bpoly(BPoly([[0.0], [2.0], [1.0]], [0, 1])).control_points.tolist()
        [0.0, 2.0, 1.0]
        """
        from ..interop import scipy

        source = "the BPoly"
        return cls(scipy.from_bpoly(bp).bezier_points(source))

    @classmethod
    def from_power_basis(cls, c: ArrayLike) -> Bezier:
        """The Bezier curve ``sum_j c[k - j] u^j`` on ``[0, 1]``, without scipy: ``c`` of
        shape ``(k + 1,)`` or ``(k + 1, dim)``, the highest power first (one piece of
        :meth:`BSpline.from_power_basis`; Farin's monomial-to-Bernstein conversion).

        Examples
        --------
        >>> Bezier.from_power_basis([1.0, 0.0, 0.0]).control_points.tolist()  # u^2
        [0.0, 0.0, 1.0]
        >>> Bezier.from_power_basis([[0.0, -4.0], [2.0, 4.0], [0.0, 0.0]])(0.5).tolist()
        [1.0, 1.0]
        """
        coef = as_float_array(c, "c", ShapeError)
        if coef.ndim == 0:
            raise ShapeError(
                "c must have shape (k + 1,) or (k + 1, dim), got a scalar",
                argument="c",
                rule="shape",
                value=(),
            )
        _, points, _ = _power.bernstein_pieces(coef[:, np.newaxis], [0.0, 1.0])
        return cls(points)

    @classmethod
    def from_ppoly(cls, pp: Any) -> Bezier:
        """A ``scipy.interpolate.PPoly`` of one piece on ``[0, 1]`` as a Bezier curve
        (scipy's change of basis, ``BPoly.from_power_basis``).

        Examples
        --------
        >>> from scipy.interpolate import PPoly
        >>> Bezier.from_ppoly(PPoly([[1.0], [0.0], [0.0]], [0, 1])).control_points.tolist()
        [0.0, 0.0, 1.0]
        """
        from ..interop import scipy

        return cls(scipy.from_ppoly(pp).bezier_points("the PPoly"))

    # The least-squares Bezier curve: knotwork.fit.fit_bezier itself (written once).
    fit = staticmethod(fitting.fit_bezier)
