"""The operations of B-spline and NURBS surfaces: :class:`SurfaceToolbox`.

Each operation in one direction is the curve operation applied to every row of the
net at once (The NURBS Book, sec. 5.2, A5.3 for knot insertion: "the surface algorithm
is the curve algorithm applied to each row/column of control points"): the rows along
that direction are the points of one curve of dimension ``n_other * width``, whose
knots and degree are the surface's in that direction. A rational surface's rows are
its weighted points ``(w P, w)``, whose B-spline the operation leaves the same, so the
rational surface is unchanged too. Knot insertion (A5.1 per row, as A5.3), refinement
(A5.4), degree elevation (A5.9), splitting, sub-patches, Bezier decomposition and
reversal all come from :class:`knotwork.BSpline`.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats, as_affine, as_count, as_flag, as_scalar
from ..curves import NURBS, BSpline
from ..errors import CurveError, ParameterError
from ..knots import KnotVector
from ._build import Parts, core
from .base import Surface

__all__ = ["SurfaceToolbox"]

S = TypeVar("S", bound="SurfaceToolbox")

# A curve's argument names as the surface names them in direction u or v.
_RENAMED = {"u": "{d}", "knots": "knots_{d}", "new_knots": "{d}", "degree": "degree_{d}"}


@contextmanager
def _direction(d: str) -> Iterator[None]:
    """A curve error raised by the operation along ``d`` as the surface's: it names
    ``u``/``v``, ``knots_u``/``knots_v``..."""
    try:
        yield
    except CurveError as exc:
        argument = _RENAMED.get(exc.argument or "", exc.argument or "").format(d=d)
        raise type(exc)(
            f"{argument} (the surface's {d} direction): {exc}",
            argument=argument,
            rule=exc.rule,
            value=exc.value,
        ) from None


def _one_direction(u: Any, v: Any, what: str) -> tuple[str, Any]:
    """The one direction given of ``u=...``/``v=...``."""
    if (u is None) == (v is None):
        raise ParameterError(
            f"{what} takes exactly one of u= and v=, got {'both' if u is not None else 'neither'}",
            argument="u" if u is None else "v",
            rule="one_direction",
        )
    return ("u", u) if u is not None else ("v", v)


class SurfaceToolbox(Surface):
    """Knot, degree and shape operations shared by B-spline and NURBS surfaces."""

    __slots__ = ()

    # --- the rows as one curve ------------------------------------------------------------

    def _homogeneous(self) -> Floats:
        """What the core sums: the net, or ``(w P, w)`` for a rational surface."""
        return np.asarray(self._net)

    def _weights_or_none(self) -> Floats | None:
        return None

    def _from_homogeneous(
        self: S,
        knots: tuple[Floats, Floats],
        h: Floats,
        degree: tuple[int, int],
        periodic: tuple[bool, bool],
    ) -> S:
        """A surface of this kind (and scalar-ness) from weighted rows ``h``."""
        net, w = self._split_homogeneous(h)
        parts = Parts(
            KnotVector(knots[0]), KnotVector(knots[1]), net, w, degree[0], degree[1], periodic
        )
        return self._result_class(parts)._wrap(core(parts), self._scalar)  # type: ignore[return-value]

    def _result_class(self, parts: Parts) -> type[SurfaceToolbox]:
        """The class of a result with ``parts`` (a Bezier patch's knot insertion is a
        B-spline surface)."""
        return type(self)

    def _split_homogeneous(self, h: Floats) -> tuple[Floats, Floats | None]:
        return np.ascontiguousarray(h), None

    def _rows(self, d: str) -> BSpline:
        """The rows along ``d`` as one B-spline curve."""
        h = self._homogeneous()
        if d == "v":
            h = h.transpose(1, 0, 2)
        knots = self.knots_u if d == "u" else self.knots_v
        degree = self.degree_u if d == "u" else self.degree_v
        closed = self.periodic_u if d == "u" else self.periodic_v
        return BSpline(knots, h.reshape(h.shape[0], -1), degree, periodic=closed)

    def _with_rows(self: S, d: str, curve: BSpline) -> S:
        """This surface with its rows along ``d`` replaced by ``curve``'s points."""
        h = self._homogeneous()
        n_other, width = (h.shape[1], h.shape[2]) if d == "u" else (h.shape[0], h.shape[2])
        rows = np.asarray(curve.control_points).reshape(curve.n_control, n_other, width)
        if d == "u":
            knots = (curve.knots, self.knots_v)
            degree = (curve.degree, self.degree_v)
            periodic = (curve.periodic, self.periodic_v)
        else:
            rows = rows.transpose(1, 0, 2)
            knots = (self.knots_u, curve.knots)
            degree = (self.degree_u, curve.degree)
            periodic = (self.periodic_u, curve.periodic)
        return self._from_homogeneous(knots, rows, degree, periodic)

    # --- knots and degree ---------------------------------------------------------------

    def insert_knot(
        self: S, *, u: float | None = None, v: float | None = None, times: int = 1
    ) -> S:
        """The same surface with ``u`` (or ``v``) inserted ``times`` times in that
        direction (The NURBS Book, A5.3).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(3).random((4, 5, 3)), 2, 3)
        >>> t = s.insert_knot(v=0.5, times=2)
        >>> t.shape, t.knots_v.tolist()
        ((4, 7), [0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 2.0, 2.0, 2.0, 2.0])
        >>> bool(np.allclose(s([0.3, 1.7], [0.2, 1.1]), t([0.3, 1.7], [0.2, 1.1]), atol=1e-14))
        True
        """
        d, t = _one_direction(u, v, "insert_knot")
        with _direction(d):
            curve = self._rows(d).insert_knot(as_scalar(t, d), as_count(times, "times"))
        return self._with_rows(d, curve)

    def refine(self: S, *, u: ArrayLike | None = None, v: ArrayLike | None = None) -> S:
        """The same surface with all the knots ``u`` and ``v`` inserted, in one pass per
        direction (The NURBS Book, A5.4 on the rows, A5.5).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(4).random((4, 4)), 3, 3)
        >>> s.refine(u=[0.25, 0.5], v=[0.5]).shape
        (6, 5)
        """
        out = self
        for d, knots in (("u", u), ("v", v)):
            if knots is not None:
                with _direction(d):
                    curve = out._rows(d).refine(knots)
                out = out._with_rows(d, curve)
        return out

    def elevate(self: S, *, u: int = 0, v: int = 0) -> S:
        """The same surface with its degrees raised by ``u`` and ``v`` (The NURBS Book,
        A5.10, the curve's A5.9 on the rows).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(5).random((3, 4, 3)), 1, 2)
        >>> s.elevate(u=2, v=1).degree
        (3, 3)
        """
        out = self
        for d, times in (("u", u), ("v", v)):
            k = as_count(times, d)
            if k:
                with _direction(d):
                    curve = out._rows(d).elevate(k)
                out = out._with_rows(d, curve)
        return out

    # --- pieces -------------------------------------------------------------------------

    def split(self: S, *, u: float | None = None, v: float | None = None) -> tuple[S, S]:
        """The two surfaces on either side of ``u = t`` (or ``v = t``), each clamped.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(6).random((4, 4, 3)), 2, 2)
        >>> a, b = s.split(u=0.5)
        >>> a.domain_u, b.domain_u
        ((0.0, 0.5), (0.5, 2.0))
        """
        d, t = _one_direction(u, v, "split")
        with _direction(d):
            left, right = self._rows(d).split(as_scalar(t, d))
        return self._with_rows(d, left), self._with_rows(d, right)

    def subsurface(
        self: S, *, u: tuple[float, float] | None = None, v: tuple[float, float] | None = None
    ) -> S:
        """The piece on ``u = (u0, u1)`` by ``v = (v0, v1)`` (a direction left out is
        kept whole), clamped.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(7).random((4, 4, 3)), 2, 2)
        >>> p = s.subsurface(u=(0.5, 1.5), v=(0.25, 2.0))
        >>> p.domain_u, p.domain_v
        ((0.5, 1.5), (0.25, 2.0))
        >>> bool(np.allclose(p(1.0, 1.0), s(1.0, 1.0), atol=1e-15))
        True
        """
        out = self
        for d, interval in (("u", u), ("v", v)):
            if interval is not None:
                with _direction(d):
                    a, b = interval
                    curve = out._rows(d).subcurve(as_scalar(a, d), as_scalar(b, d))
                out = out._with_rows(d, curve)
        return out

    def to_beziers(self) -> list[list[Surface]]:
        """The Bezier patches, ``patches[i][j]`` on the ``i``-th knot span in u and the
        ``j``-th in v, each on ``[0, 1]^2``: :class:`~knotwork.BezierSurface` for a
        B-spline surface, a single-span :class:`~knotwork.NURBSSurface` for a rational
        one (knots inserted to full multiplicity, The NURBS Book sec. 5.4).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(8).random((5, 4, 3)), 2, 3)
        >>> patches = s.to_beziers()
        >>> len(patches), len(patches[0]), type(patches[0][0]).__name__
        (3, 1, 'BezierSurface')
        >>> bool(np.allclose(patches[1][0](0.5, 0.5), s(1.5, 0.5), atol=1e-15))
        True
        """
        out: list[list[Surface]] = []
        with _direction("u"):
            columns = self._rows("u").to_beziers()
        for piece in columns:
            strip = self._with_rows("u", piece.to_bspline())
            with _direction("v"):
                rows = strip._rows("v").to_beziers()
            out.append([strip._patch(strip._with_rows("v", r.to_bspline())) for r in rows])
        return out

    def _patch(self, single: SurfaceToolbox) -> Surface:
        """A single-span surface as a Bezier patch on ``[0, 1]^2``."""
        return self._bezier_class()._wrap(core(_bezier_parts(single)), self._scalar)

    def _bezier_class(self) -> type[Surface]:
        return Surface._kinds["BezierSurface"]

    # --- shape --------------------------------------------------------------------------

    def isocurve(self, *, u: float | None = None, v: float | None = None) -> Any:
        """The isoparametric curve ``v -> S(u, v)`` at fixed ``u`` (or ``u -> S(u, v)``
        at fixed ``v``) as a curve object: a :class:`~knotwork.BSpline` of the other
        direction's knots and degree, a :class:`~knotwork.NURBS` for a rational surface.
        Its control points are the rows' curve at ``u`` (The NURBS Book, sec. 3.4).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(9).random((4, 5, 3)), 3, 2)
        >>> c = s.isocurve(u=0.4)
        >>> type(c).__name__, c.degree, bool(np.allclose(c([0.0, 2.5]), s(0.4, [0.0, 2.5])))
        ('BSpline', 2, True)
        """
        d, t = _one_direction(u, v, "isocurve")
        with _direction(d):
            row = self._rows(d)(as_scalar(t, d))
        q = row.reshape(-1, self._homogeneous().shape[2])
        knots = self.knots_v if d == "u" else self.knots_u
        degree = self.degree_v if d == "u" else self.degree_u
        closed = self.periodic_v if d == "u" else self.periodic_u
        return self._curve(knots, q, degree, closed)

    def _curve(self, knots: Floats, q: Floats, degree: int, closed: bool) -> Any:
        points = q[:, 0] if self._scalar else q
        return BSpline(knots, points, degree, periodic=closed)

    def transposed(self: S) -> S:
        """The surface with u and v exchanged: ``T(v, u) = S(u, v)``, the net transposed.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(10).random((4, 5, 3)), 3, 2)
        >>> t = s.transposed()
        >>> t.shape, bool(np.allclose(t(0.7, 0.2), s(0.2, 0.7), rtol=0, atol=1e-15))
        ((5, 4), True)
        """
        return type(self)._wrap(self._core.transposed(), self._scalar)

    def reversed(self: S, *, u: bool = False, v: bool = False) -> S:
        """The surface with the directions marked traversed backwards on the same
        domain: ``R(u, v) = S(a + b - u, v)`` for ``u=True``.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(11).random((4, 4, 3)), 2, 2)
        >>> r = s.reversed(u=True)
        >>> bool(np.allclose(r(0.5, 1.0), s(1.5, 1.0), atol=1e-15))
        True
        """
        out = self
        for d, flag in (("u", u), ("v", v)):
            if as_flag(flag, d):
                out = out._with_rows(d, out._rows(d).reversed())
        return out

    def transform(self: S, matrix: ArrayLike, offset: ArrayLike | None = None) -> S:
        """The surface under ``x -> matrix @ x + offset``: by affine invariance the map
        of the control points (a NURBS surface keeps its weights).

        Examples
        --------
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]], 1, 1)
        >>> s.transform([[2, 0, 0], [0, 1, 0], [0, 0, 1]], [0, 0, 5])(1, 1).tolist()
        [2.0, 1.0, 6.0]
        """
        m, o = as_affine(matrix, offset, self.dim)
        net = np.asarray(self._net) @ m.T + o
        w = self._weights_or_none()
        parts = Parts(
            _knot_vector(self.knots_u),
            _knot_vector(self.knots_v),
            np.ascontiguousarray(net),
            w,
            self.degree_u,
            self.degree_v,
            (self.periodic_u, self.periodic_v),
        )
        return type(self)._wrap(core(parts), self._scalar and m.shape[0] == 1)


def _knot_vector(values: Floats) -> KnotVector:
    return KnotVector(values)


def _bezier_parts(single: SurfaceToolbox) -> Parts:
    """A single-span surface's net (and weights) on Bezier knots ``[0, 1]^2``."""
    n_u, n_v = single.shape
    return Parts(
        KnotVector([0.0] * n_u + [1.0] * n_u),
        KnotVector([0.0] * n_v + [1.0] * n_v),
        np.asarray(single._net),
        single._weights_or_none(),
        n_u - 1,
        n_v - 1,
        (False, False),
    )


class RationalToolbox(SurfaceToolbox):
    """The toolbox on the weighted net ``(w P, w)`` of a rational surface."""

    __slots__ = ()

    def _homogeneous(self) -> Floats:
        w = np.asarray(self._core.weights)
        return np.concatenate([self._net * w[..., None], w[..., None]], axis=2)

    def _weights_or_none(self) -> Floats | None:
        return np.asarray(self._core.weights)

    def _split_homogeneous(self, h: Floats) -> tuple[Floats, Floats | None]:
        w = h[..., -1]
        return np.ascontiguousarray(h[..., :-1] / w[..., None]), np.ascontiguousarray(w)

    def _bezier_class(self) -> type[Surface]:
        return type(self)  # a rational patch is a single-span NURBS surface

    def _curve(self, knots: Floats, q: Floats, degree: int, closed: bool) -> Any:
        w = q[:, -1]
        points = q[:, :-1] / w[:, None]
        return NURBS(
            knots, points[:, 0] if self._scalar else points, degree, weights=w, periodic=closed
        )
