"""Analysis on splines (:class:`SplineAnalysis`): integrals, roots, extrema.

The mathematics is in the Rust core (``crates/knotwork/src/bspline/integrate.rs``):
the antiderivative by de Boor's knot-difference sum (*A Practical Guide to Splines*,
ch. X), integrals as its differences, periodic ranges as whole periods plus the rest.
Roots (``geometry/solve.rs``) by Bezier subdivision with multiplicities. Exact
integrals and rational roots of exact pieces are in :mod:`knotwork.notes.symbolic`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal, TypeVar, overload

import numpy as np
from numpy.typing import NDArray

from .._arrays import Floats, as_count, as_finite_scalar, frozen
from .._evaluation import Extrapolation, extrapolation_name
from ..errors import ParameterError

__all__ = ["Extrapolation", "SplineAnalysis"]

A = TypeVar("A", bound="SplineAnalysis")


class SplineAnalysis:
    """Integrals, roots and extrema of a B-spline; mixed into :class:`~knotwork.BSpline`."""

    __slots__ = ()
    _core: Any
    _scalar: bool

    if TYPE_CHECKING:  # provided by Curve

        def _same(self: A, core: Any) -> A: ...

    def antiderivative(self: A, nu: int = 1) -> A:
        """The ``nu``-th antiderivative, a B-spline of degree ``degree + nu``.

        The knot-difference sum (de Boor, *A Practical Guide to Splines*, ch. X):
        ``Q_0 = 0``, ``Q_{i+1} = Q_i + c_i (t_{i+p+1} - t_i) / (p + 1)`` on the knots
        with one more copy of each end knot, the same curve as scipy's
        ``BSpline.antiderivative``. It vanishes at the first knot and has the curve's
        domain; the antiderivative of a closed curve is not closed.

        Parameters
        ----------
        nu : int, optional
            How many times to integrate (``0``: the curve itself), as scipy's ``nu``.

        Returns
        -------
        BSpline

        Examples
        --------
        >>> from knotwork import BSpline
        >>> c = BSpline([0, 0, 1, 2, 3, 3], [1, 1, 1, 1], 1)   # the constant 1
        >>> f = c.antiderivative()
        >>> f.degree, f.control_points.tolist()
        (2, [0.0, 0.5, 1.5, 2.5, 3.0])
        >>> float(f(2.5))
        2.5
        """
        return self._same(self._core.antiderivative(as_count(nu, "nu")))

    def integrate(
        self, a: float, b: float, *, extrapolate: Extrapolation = False
    ) -> Floats | float:
        """``int_a^b P(u) du``: one value per coordinate (a float for a scalar spline).

        ``a > b`` gives ``-int_b^a``. The ends must lie in the domain unless
        ``extrapolate`` says how to continue the curve outside it: ``True``, the end
        spans' polynomials (as ``curve(u, extrapolate=True)``); ``"periodic"``, the
        curve repeated with the period ``domain[1] - domain[0]`` (scipy's
        ``extrapolate='periodic'``). A closed curve is periodic whatever
        ``extrapolate`` says. (scipy clips the ends to the domain by default; knotwork
        raises :class:`~knotwork.errors.DomainError` instead of changing the question.)

        Parameters
        ----------
        a, b : float
            The ends of the range.
        extrapolate : bool or "periodic", optional

        Returns
        -------
        ndarray of shape (dim,), read-only, or float

        Examples
        --------
        >>> from knotwork import BSpline
        >>> c = BSpline.clamped([0, 1, 4], 2)            # 2u + 2u^2 on [0, 1]
        >>> round(c.integrate(0, 1), 15)                 # 1 + 2/3
        1.666666666666667
        >>> round(c.integrate(0, 2, extrapolate=True), 12)   # 4 + 16/3
        9.333333333333
        >>> wave = BSpline.closed([0, 1], 1)             # a triangle wave, period 2
        >>> float(wave.integrate(-3, 7))                 # five periods of area 1
        5.0
        """
        lo = as_finite_scalar(a, "a")
        hi = as_finite_scalar(b, "b")
        value = self._core.integral(lo, hi, extrapolation_name(extrapolate))
        if self._scalar:
            return float(value[0])
        return frozen(value)

    def _coordinate(self, coordinate: int | None) -> int:
        dim = int(self._core.dim)
        if coordinate is None:
            if dim != 1:
                raise ParameterError(
                    f"coordinate must be given for a curve of dimension {dim} (which "
                    "coordinate takes the value?)",
                    argument="coordinate",
                    rule="given",
                    value=None,
                )
            return 0
        return as_count(coordinate, "coordinate")

    @overload
    def solve(
        self,
        value: float = ...,
        coordinate: int | None = ...,
        *,
        multiplicity: Literal[False] = ...,
    ) -> Floats: ...
    @overload
    def solve(
        self, value: float = ..., coordinate: int | None = ..., *, multiplicity: Literal[True]
    ) -> tuple[Floats, NDArray[np.int64]]: ...
    def solve(
        self, value: float = 0.0, coordinate: int | None = None, *, multiplicity: bool = False
    ) -> Floats | tuple[Floats, NDArray[np.int64]]:
        """The parameters in the domain where one coordinate equals ``value``.

        scipy's ``PPoly.solve`` (and ``PPoly.roots`` for ``value = 0``), on the curve's
        Bezier segments by subdivision (Lane & Riesenfeld), with multiplicities: a
        root of multiplicity ``m`` is a simple root of the ``(m - 1)``-th derivative
        where the lower ones vanish within rounding, so double and triple roots are
        found once, where they touch, not as clusters. A knot where the spline jumps
        across ``value`` is a root of multiplicity ``0`` (``PPoly.roots``'
        ``discontinuity=True``). A coordinate equal to ``value`` on a whole span has
        infinitely many roots: :class:`~knotwork.errors.CurveError` (rule
        ``"finitely_many"``).

        Parameters
        ----------
        value : float, optional
        coordinate : int, optional
            Which coordinate; a scalar spline's is ``0``, for a curve it must be given.
        multiplicity : bool, optional
            Also return each root's multiplicity.

        Returns
        -------
        ndarray, read-only, or (ndarray, ndarray of int)

        Examples
        --------
        >>> from knotwork import BSpline
        >>> f = BSpline.clamped([1, -1, 1], 2)          # (1 - 2u)^2: a double root
        >>> u, m = f.solve(multiplicity=True)
        >>> u.tolist(), m.tolist()
        ([0.5], [2])
        >>> c = BSpline.clamped([[0, 0], [1, 2], [2, -2], [3, 0]], 3)
        >>> [round(x, 12) for x in c.solve(0.5, 0).tolist()]   # where x = 0.5
        [0.166666666667]
        """
        target = as_finite_scalar(value, "value")
        u, mult = self._core.solve(target, self._coordinate(coordinate))
        if multiplicity:
            return frozen(u), np.asarray(mult, dtype=np.int64)
        return frozen(u)

    @overload
    def roots(self, *, multiplicity: Literal[False] = ...) -> Floats: ...
    @overload
    def roots(self, *, multiplicity: Literal[True]) -> tuple[Floats, NDArray[np.int64]]: ...
    def roots(self, *, multiplicity: bool = False) -> Floats | tuple[Floats, NDArray[np.int64]]:
        """The roots of a scalar spline in its domain: :meth:`solve` of ``0``.

        Examples
        --------
        >>> from knotwork import BSpline
        >>> BSpline([0, 0, 1, 2, 3, 3], [-1, 1, -1, 1], 1).roots().tolist()
        [0.5, 1.5, 2.5]
        """
        if int(self._core.dim) != 1:
            raise ParameterError(
                "roots needs a scalar spline; for a curve use solve(value, coordinate)",
                argument="curve",
                rule="scalar",
                value=int(self._core.dim),
            )
        if multiplicity:
            return self.solve(0.0, 0, multiplicity=True)
        return self.solve(0.0, 0)

    def extrema(self, coordinate: int | None = None) -> Floats:
        """The parameters of the local extrema of one coordinate, ends included.

        The domain's ends (a closed curve has none), the roots of the derivative
        where it changes sign (odd multiplicity, or a jump across zero at a knot) and
        the knots where the spline itself jumps, increasing. The global minimum and
        maximum are among them (at a jump, on one side of it).

        Examples
        --------
        >>> from knotwork import BSpline
        >>> f = BSpline.clamped([0, 3, -3, 0], 3)        # 9u(1-u)(1-2u)... on [0, 1]
        >>> [round(x, 12) for x in f.extrema().tolist()]
        [0.0, 0.211324865405, 0.788675134595, 1.0]
        """
        return frozen(self._core.extrema(self._coordinate(coordinate)))

    def open_at(self: A, u: float) -> A:
        """A closed curve opened at ``u``: the same points on ``[u, u + period]``, not closed.

        The closed curve in clamped form, split at ``u`` (wrapped into the domain), and
        its two pieces joined the other way round (knot insertion, A5.1, and the
        toolbox's ``split`` / ``join``). The seam at ``u`` becomes the two clamped ends;
        the old seam is a knot of multiplicity ``degree`` inside.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSpline
        >>> ring = BSpline.closed([[1, 0], [0, 1], [-1, 0], [0, -1]], 3)
        >>> line = ring.open_at(1.5)
        >>> line.periodic, line.domain
        (False, (1.5, 5.5))
        >>> bool(np.allclose(line([1.5, 3.0, 5.0]), ring([1.5, 3.0, 1.0]), atol=1e-14))
        True
        """
        if not self._core.periodic:
            raise ParameterError(
                "open_at needs a closed (periodic) curve; this one is open",
                argument="curve",
                rule="closed",
                value=None,
            )
        x = as_finite_scalar(u, "u")
        a, b = (float(v) for v in self._core.domain)
        w = a + (x - a) % (b - a)
        opened = self._same(self._core.clamped_form())
        if w == a or w >= b:
            return opened.reparametrize(x, x + (b - a))  # type: ignore[attr-defined, no-any-return]
        left, right = opened.split(w)  # type: ignore[attr-defined]
        joined = right.join(
            left, tol=1e-9 * max(1.0, float(np.abs(self._core.control_points).max()))
        )
        return joined.reparametrize(x, x + (b - a))  # type: ignore[no-any-return]

    def close(self: A, continuity: int | None = None, *, tol: float | None = None) -> A:
        """This open curve closed: the closed (periodic) curve with the same points on the
        same domain, ``C^continuity`` across the seam at the domain's start.

        What Splipy's ``make_periodic(continuity)`` does, but where the ends do not
        meet it says so instead of averaging them. The curve in clamped form is one
        period of a closed curve with a seam knot of multiplicity ``degree`` once its
        end points meet (the seam point is their midpoint); each degree of continuity
        more is one removal of the seam knot (The NURBS Book, A5.8), which the curve
        allows exactly where its derivatives of that order agree at the ends. ``tol``
        bounds how far each step may move the curve (default ``1e-9`` times the
        largest control-point coordinate). The inverse of :meth:`open_at`.

        Parameters
        ----------
        continuity : int, optional
            ``0 .. degree - 1``; by default ``degree - 1`` (the most a closed curve with
            a simple seam knot has).
        tol : float, optional

        Returns
        -------
        BSpline
            Closed (``periodic``).

        Raises
        ------
        ControlPointError
            Rule ``"ends_meet"`` (value: ``|C(b) - C(a)|``) or ``"derivatives_meet"``
            (value: ``|C^(j)(b) - C^(j)(a)|`` for the first order ``j`` that differs).
        ParameterError
            ``continuity`` not below the degree; the curve already closed.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSpline
        >>> ring = BSpline.closed([[1, 0], [0, 1], [-1, 0], [0, -1]], 3)
        >>> again = ring.open_at(1.5).close()
        >>> again.periodic, again.domain
        (True, (1.5, 5.5))
        >>> u = np.linspace(0, 4, 9)
        >>> bool(np.allclose(again(u), ring(u), rtol=0, atol=1e-14))
        True
        >>> from knotwork.errors import ControlPointError
        >>> try:
        ...     BSpline.clamped([[0, 0], [1, 1], [2, 0]], 2).close()
        ... except ControlPointError as e:
        ...     print(e.argument, e.rule, e.value)
        curve ends_meet 2.0
        """
        if self._core.periodic:
            raise ParameterError(
                "close needs an open curve; this one is closed already",
                argument="curve",
                rule="open",
                value=None,
            )
        p = int(self._core.degree)
        r = max(p - 1, 0) if continuity is None else as_count(continuity, "continuity")
        if tol is None:
            size = float(np.max(np.abs(self._core.control_points)))
            limit = 1e-9 * size
        else:
            limit = as_finite_scalar(tol, "tol")
        return self._same(self._core.close(r, limit))
