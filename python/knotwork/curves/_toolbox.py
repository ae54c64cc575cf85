"""The toolbox methods that B-splines and NURBS curves share: :class:`SplineToolbox`.

Both classes hold a compiled core with the same operations (the NURBS core runs them
on the homogeneous curve ``(w P, w)``), so the Python side of each operation is written
once here: check the arguments, call the core, wrap the result in the caller's class.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar, Literal, NamedTuple, TypeVar, overload

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats, as_affine, as_count, as_flag, as_params, as_scalar, as_vector
from ..errors import ControlPointError, KnotError, ParameterError
from ..knots import KnotVector
from ._peers import SplinePeerMixin
from .base import Curve

__all__ = ["Reduction", "SplineToolbox"]

S = TypeVar("S", bound="SplineToolbox")


class Reduction(NamedTuple):
    """What ``remove_knot``, ``simplify`` and ``reduce`` return with ``full_output=True``."""

    #: The new curve, of the caller's class.
    curve: SplineToolbox
    #: How many knots went (``reduce``: knots removed after lowering the degree).
    removed: int
    #: A bound on ``max |C(u) - C_new(u)|``.
    bound: float


def _fmt(x: float) -> str:
    return f"{x:g}"


class SplineToolbox(SplinePeerMixin, Curve):
    """Knot, degree, cut-and-join and affine operations; each returns a new curve."""

    __slots__ = ("_knots",)
    _knots: KnotVector
    # The compiled class (its from_beziers) and the name of the pieces it joins.
    _core_type: ClassVar[Any]
    _piece_kind: ClassVar[str]

    def _init(self, core: Any, scalar: bool) -> None:
        super()._init(core, scalar)
        self._knots = KnotVector._wrap(core.knots)

    def _describe(self) -> str:
        a, b = self.domain
        closed = " periodic" if self.periodic else ""
        return (
            f"degree={self.degree} dim={self.dim} n_control={self.n_control} "
            f"domain=[{_fmt(a)}, {_fmt(b)}]{closed}"
        )

    @property
    def knots(self) -> Floats:
        """The knots, a read-only float64 array."""
        return self._knots.values

    @property
    def knot_vector(self) -> KnotVector:
        """The knots as a :class:`~knotwork.KnotVector`."""
        return self._knots

    @property
    def n_control(self) -> int:
        """The number of control points."""
        return len(self._control)

    @property
    def domain(self) -> tuple[float, float]:
        """``(knots[degree], knots[n_control])``."""
        a, b = self._core.domain
        return float(a), float(b)

    @property
    def periodic(self) -> bool:
        """Whether the curve is closed (evaluation wraps ``u``)."""
        return bool(self._core.periodic)

    # --- knots -------------------------------------------------------------------------

    def insert_knot(self: S, u: float, times: int = 1, *, periodic: bool = False) -> S:
        """The same curve with ``u`` inserted ``times`` times (The NURBS Book, A5.1).

        ``u`` must lie in the domain (a closed curve wraps it); the multiplicity of ``u``
        may reach at most ``degree``. With ``periodic=True`` a B-spline that is not
        closed but has periodic knots (``t[i + N] = t[i] + P``, ``N = n_control -
        degree``) is treated as FITPACK's ``insert`` with ``iopt = 1`` treats it
        (scipy's ``insert(u, tck, times, per=True)``): after each insertion the first
        (or last) ``degree`` coefficients and knots are made the periodic copies of the
        other end's, on the side the new knot reached, so that the result has periodic
        knots too; where the coefficients did not wrap, the curve changes there, as
        FITPACK's does. It needs ``degree`` interior knots on one side of ``u``
        (:class:`~knotwork.errors.KnotError`, rule ``"at_least"``).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSpline
        >>> c = BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2)
        >>> d = c.insert_knot(0.5)
        >>> d.knots.tolist(), bool(np.allclose(c([0.2, 0.7]), d([0.2, 0.7]), atol=1e-15))
        ([0.0, 0.0, 0.0, 0.5, 1.0, 2.0, 2.0, 2.0], True)
        >>> w = BSpline(np.arange(-2.0, 7.0), [1, 2, 3, 4, 5, 6], 2)   # period 4
        >>> e = w.insert_knot(3.5, periodic=True)
        >>> e.knots.tolist()
        [-1.0, -0.5, 0.0, 1.0, 2.0, 3.0, 3.5, 4.0, 5.0, 6.0]
        """
        x, n = as_scalar(u, "u"), as_count(times, "times")
        if not as_flag(periodic, "periodic"):
            return self._same(self._core.insert_knot(x, n))
        if not hasattr(self._core, "insert_knot_periodic"):
            raise ParameterError(
                "periodic=True is FITPACK's insertion into a B-spline; a NURBS curve has "
                "no such form (insert into a closed curve instead)",
                argument="periodic",
                rule="bspline",
                value=True,
            )
        return self._same(self._core.insert_knot_periodic(x, n))

    def refine(self: S, knots: ArrayLike) -> S:
        """The same curve with all of ``knots`` inserted in one pass (The NURBS Book, A5.4).

        ``knots`` must be non-decreasing and in the domain; ``O(n + len(knots))``.
        """
        return self._same(self._core.refine(as_vector(knots, "new_knots", KnotError)))

    @overload
    def remove_knot(
        self: S, u: float, times: int = ..., *, tol: float = ..., full_output: Literal[False] = ...
    ) -> S: ...
    @overload
    def remove_knot(
        self: S, u: float, times: int = ..., *, tol: float = ..., full_output: Literal[True]
    ) -> Reduction: ...
    def remove_knot(
        self: S, u: float, times: int = 1, *, tol: float = 1e-12, full_output: bool = False
    ) -> S | Reduction:
        """The curve with the interior knot ``u`` removed ``times`` times (The NURBS Book, A5.8).

        Each removal happens only if the curve moves by at most ``tol`` in all (for a
        NURBS curve the homogeneous test runs with the book's ``tol * w_min / (1 + |P|_max)``,
        remark on eq. (5.30)). Raises :class:`~knotwork.KnotError` when fewer than
        ``times`` copies can go; with ``full_output=True`` returns a :class:`Reduction`
        ``(curve, removed, bound)`` instead, ``bound`` being a bound on ``max |C(u) - C_new(u)|``.

        Examples
        --------
        >>> from knotwork import BSpline
        >>> c = BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2)
        >>> c.insert_knot(0.5).remove_knot(0.5) == c
        True
        """
        x, k, t = as_scalar(u, "u"), as_count(times, "times"), as_scalar(tol, "tol")
        core, removed, bound = self._core.remove_knot(x, k, t)
        curve = self._same(core)
        if full_output:
            return Reduction(curve, int(removed), float(bound))
        if removed < k:
            raise KnotError(
                f"u = {x} can be removed only {removed} of {k} time(s) within tol = {t:g}; "
                "pass a larger tol, or full_output=True to see what can go",
                argument="u",
                rule="removable",
                value=x,
            )
        return curve

    @overload
    def simplify(self: S, tol: float, *, full_output: Literal[False] = ...) -> S: ...
    @overload
    def simplify(self: S, tol: float, *, full_output: Literal[True]) -> Reduction: ...
    def simplify(self: S, tol: float, *, full_output: bool = False) -> S | Reduction:
        """The curve with every knot removed that can go while it moves by at most ``tol``.

        With ``full_output=True`` returns a :class:`Reduction` ``(curve, removed, bound)``.
        """
        core, removed, bound = self._core.simplify(as_scalar(tol, "tol"))
        curve = self._same(core)
        return Reduction(curve, int(removed), float(bound)) if full_output else curve

    @property
    def breakpoints(self) -> Floats:
        """The distinct knots in the domain: segment ``i`` of ``to_beziers()`` covers
        ``[breakpoints[i], breakpoints[i + 1]]``."""
        a, b = self.domain
        d = np.unique(self.knots)
        return d[(d >= a) & (d <= b)]

    # --- degree ------------------------------------------------------------------------

    def elevate(self: S, times: int = 1) -> S:
        """The same curve with its degree raised by ``times``, continuity kept (cf. A5.9).

        An unclamped curve comes back clamped on the same domain; a closed one stays closed.
        """
        return self._same(self._core.elevate(as_count(times, "times")))

    @overload
    def reduce(self: S, *, tol: float, full_output: Literal[False] = ...) -> S: ...
    @overload
    def reduce(self: S, *, tol: float, full_output: Literal[True]) -> Reduction: ...
    def reduce(self: S, *, tol: float, full_output: bool = False) -> S | Reduction:
        """The curve with its degree lowered by one, within ``tol`` (cf. A5.11).

        Raises :class:`~knotwork.DegreeError` with the bound reached when a segment cannot
        be reduced within ``tol``. With ``full_output=True`` returns a :class:`Reduction`
        ``(curve, removed, bound)``.
        """
        core, removed, bound = self._core.reduce(as_scalar(tol, "tol"))
        curve = self._same(core)
        return Reduction(curve, int(removed), float(bound)) if full_output else curve

    # --- cut, join, map ----------------------------------------------------------------

    @classmethod
    def from_beziers(
        cls: type[S], curves: Sequence[Any], breaks: ArrayLike | None = None, *, tol: float = 1e-12
    ) -> S:
        """Joins Bezier pieces of one degree, end to start, into a clamped curve.

        A B-spline joins :class:`~knotwork.Bezier` curves; a NURBS curve joins rational
        Bezier curves (single-segment NURBS, as :meth:`to_beziers` gives them), each
        one's weights scaled (which leaves it unchanged) so that its first weight equals
        the previous one's last. ``breaks`` (default ``0, 1, ..., len(curves)``) are the
        parameters of the joints; interior ones become knots of multiplicity ``degree``.
        Consecutive curves must meet within ``tol``.

        Examples
        --------
        >>> from knotwork import NURBS
        >>> c = NURBS.circle([0, 0], 1)
        >>> NURBS.from_beziers(c.to_beziers(), c.breakpoints) == c
        True
        """
        piece = Curve._kinds[cls._piece_kind]
        if not curves or not all(isinstance(c, piece) for c in curves):
            raise ControlPointError(
                f"curves must be a non-empty list of {cls._piece_kind} curves",
                argument="curves",
                rule="non_empty_pieces",
            )
        b = None if breaks is None else as_params(breaks, "breaks")[0]
        cores = [c._core for c in curves]
        core = cls._core_type.from_beziers(cores, b, as_scalar(tol, "tol"))
        return cls._wrap(core, curves[0]._scalar)

    def split(self: S, u: float) -> tuple[S, S]:
        """The curves on ``[a, u]`` and ``[u, b]``, each clamped, for ``a < u < b``."""
        left, right = self._core.split(as_scalar(u, "u"))
        return self._same(left), self._same(right)

    def subcurve(self: S, u0: float, u1: float) -> S:
        """The piece on ``[u0, u1]``, clamped."""
        return self._same(self._core.subcurve(as_scalar(u0, "u0"), as_scalar(u1, "u1")))

    def reversed(self: S) -> S:
        """The same curve traversed backwards on the same domain: ``Q(u) = P(a + b - u)``."""
        return self._same(self._core.reversed())

    def reparametrize(self: S, start: float, end: float) -> S:
        """The same curve on the domain ``[start, end]`` (an affine change of parameter).

        Examples
        --------
        >>> from knotwork import BSpline
        >>> BSpline.clamped([[0, 0], [1, 1], [2, 0]], 2).reparametrize(0, 10).domain
        (0.0, 10.0)
        """
        return self._same(
            self._core.reparametrized(as_scalar(start, "start"), as_scalar(end, "end"))
        )

    def to_clamped(self: S) -> S:
        """The same curve on the same domain with end knots of multiplicity ``degree + 1``."""
        return self._same(self._core.clamped_form())

    def join(self: S, other: S, *, tol: float = 1e-12) -> S:
        """This curve followed by ``other`` (shifted to continue the domain), joined ``C^0``.

        ``other`` must be of the same class and degree and start where this curve ends,
        within ``tol`` (a NURBS curve's weights are scaled to match at the joint, which
        leaves it unchanged).
        """
        if not isinstance(other, type(self)):
            raise TypeError(f"other must be a {type(self).__name__}, got {type(other).__name__}")
        return self._same(self._core.join(other._core, as_scalar(tol, "tol")))

    def transform(self: S, matrix: ArrayLike, offset: ArrayLike | None = None) -> S:
        """The curve under ``x -> matrix @ x + offset``: by affine invariance, the map of
        the control points (a NURBS curve keeps its weights).

        ``matrix`` is ``(out_dim, dim)``; the result has dimension ``out_dim``.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSpline
        >>> c = BSpline.clamped([[0, 0], [1, 1], [2, 0]], 2)
        >>> c.transform(2 * np.eye(2), [1, 0]).control_points.tolist()
        [[1.0, 0.0], [3.0, 2.0], [5.0, 0.0]]
        """
        m, o = as_affine(matrix, offset, self.dim)
        return type(self)._wrap(self._core.transformed(m, o), self._scalar and m.shape[0] == 1)
