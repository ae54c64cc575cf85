"""B-spline curves: :class:`BSpline`, and :class:`DeBoorNet` (every level of de Boor).

Control points are ``(n_points, dim)`` float64 arrays (or ``(n_points,)`` for a
scalar-valued curve); a parameter array of shape ``s`` evaluates to ``s + (dim,)`` (or
``s`` for scalar curves), a scalar ``u`` to ``(dim,)``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from .. import _core
from .._arrays import (
    Floats,
    as_count,
    as_degree,
    as_domain,
    as_flag,
    as_points,
    as_scalar,
    renamed_keyword,
)
from .._core import BSplineCore as _BSplineCore
from ..knots import KnotsLike, KnotVector
from . import _power, fitting
from ._analysis import SplineAnalysis
from ._toolbox import SplineToolbox
from .bezier import Bezier

if TYPE_CHECKING:
    from ..interop import SplineParts

__all__ = ["BSpline", "DeBoorNet"]


class DeBoorNet(NamedTuple):
    """Every level of de Boor's algorithm at one parameter.

    ``levels[0]`` holds the ``degree + 1`` control points of the span, each next level
    one point fewer, the last one the point ``P(u)``.
    """

    span: int
    u: float
    levels: list[Floats]


class BSpline(SplineToolbox, SplineAnalysis):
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

    __slots__ = ()
    _core: _BSplineCore
    _core_type = _BSplineCore
    _piece_kind = "Bezier"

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
        core = _core.BSplineCore(kv._core, points, as_degree(degree), as_flag(periodic, "periodic"))
        self._init(core, scalar)

    def _state(self) -> dict[str, Any]:
        return {
            "knots": self.knots.tolist(),
            "control_points": self.control_points.tolist(),
            "degree": self.degree,
            "periodic": self.periodic,
        }

    @classmethod
    def _from_parts(cls, parts: SplineParts, source: str) -> BSpline:
        """A peer's curve (``from_scipy``, ``from_rhino``...); a rational one, unless all
        its weights are equal, is refused (:class:`~knotwork.WeightError`)."""
        p = parts.polynomial(source)
        return cls(p.knots, p.control_points, p.degree, periodic=p.periodic)

    @classmethod
    def from_power_basis(cls, c: ArrayLike, x: ArrayLike) -> BSpline:
        """The B-spline equal to a piecewise polynomial in the power basis, without scipy.

        ``c`` has scipy's ``PPoly`` layout: ``(k + 1, m)`` or ``(k + 1, m, dim)``, the
        highest power first, ``c[k - j, i]`` the coefficient of ``(u - x[i])^j`` on
        ``[x[i], x[i + 1]]``; ``x`` holds the ``m + 1`` increasing breakpoints. Each
        piece becomes its Bernstein coefficients (Farin's conversion, as scipy's
        ``BPoly.from_power_basis``) and each breakpoint a knot of multiplicity
        ``k + 1``, so jumps between pieces stay (:meth:`remove_knot` or :meth:`simplify`
        removes the knots a smooth piecewise polynomial does not need). Exact up to the
        rounding of ``h^j`` and of the conversion's sums.

        Examples
        --------
        >>> from knotwork import BSpline
        >>> c = BSpline.from_power_basis([[1.0, -1.0], [0.0, 1.0], [0.0, 1.0]], [0, 1, 2])
        >>> c(0.5).item(), c(1.5).item()  # u^2 on [0, 1], 1 + (u - 1) - (u - 1)^2 after
        (0.25, 1.25)
        >>> c.knots.tolist()
        [0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 2.0, 2.0, 2.0]
        """
        knots, points, degree = _power.bernstein_pieces(c, x)
        return cls(knots, points, degree)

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

    @renamed_keyword("order", "nu")
    def derivative(self, nu: int = 1) -> BSpline:
        """The ``nu``-th derivative as a B-spline of degree ``degree - nu`` (``order=``, the
        old name of ``nu``, warns).

        Examples
        --------
        >>> c = BSpline.clamped([0, 1, 4], 2)
        >>> d = c.derivative()
        >>> d.degree, d.control_points.tolist()
        (1, [2.0, 6.0])
        """
        return self._same(self._core.derivative(as_count(nu, "nu")))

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
        cores, control = self._core.to_beziers()
        return Bezier._wrap_all(cores, control, self._scalar)

    # --- fitting: curves through and near data (knotwork.fit) ---------------------------
    # The module's functions themselves, so that each is written (and documented) once.
    # (mypy's staticmethod keeps only the first of a function's overloads; read from the
    # class, the plain functions have exactly their own signatures.)

    if TYPE_CHECKING:
        interpolate = fitting.interpolate
        fit = fitting.fit
        fit_tolerance = fitting.fit_tolerance
        smooth = fitting.smooth
        smooth_to_residual = fitting.smooth_to_residual
        hermite = fitting.hermite
    else:
        interpolate = staticmethod(fitting.interpolate)
        fit = staticmethod(fitting.fit)
        fit_tolerance = staticmethod(fitting.fit_tolerance)
        smooth = staticmethod(fitting.smooth)
        smooth_to_residual = staticmethod(fitting.smooth_to_residual)
        hermite = staticmethod(fitting.hermite)
