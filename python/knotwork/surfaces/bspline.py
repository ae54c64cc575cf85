"""Polynomial surfaces: :class:`BSplineSurface`, and :class:`BezierSurface` (one patch).

``S(u, v) = sum_i sum_j N_{i,p}(u) N_{j,q}(v) P_ij`` (The NURBS Book, eq. (3.11)) over a
control net ``(n_u, n_v, dim)``: row ``i`` of the net holds ``P_i0 .. P_i,n_v-1``, so u
runs down the rows and v along them, as ``surface(u, v)`` lays out its grid.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats
from ..knots import KnotsLike, KnotVector
from ._build import Parts, core, explicit, uniform
from ._family import UniformFamily, no_weights
from ._toolbox import SurfaceToolbox
from .base import Surface

__all__ = ["BSplineSurface", "BezierSurface"]


class BSplineSurface(UniformFamily):
    """A tensor-product B-spline surface.

    Parameters
    ----------
    knots_u, knots_v : KnotVector or array_like
        ``n_u + degree_u + 1`` and ``n_v + degree_v + 1`` knots, each with the rules of
        :class:`~knotwork.BSpline`'s knots; an error names ``knots_u`` or ``knots_v``.
    control_net : array_like, shape (n_u, n_v, dim) or (n_u, n_v)
        The control points ``P_ij``; a 2-d net makes a scalar-valued surface.
    degree_u, degree_v : int
        The degrees ``p`` and ``q``.
    periodic_u, periodic_v : bool, optional
        Closed in that direction: as for a closed curve, the first ``degree`` rows of
        the net along it must equal the last ``degree`` and the knot spacing repeat
        (see :meth:`closed`); evaluation then wraps the parameter.

    Examples
    --------
    >>> from knotwork import BSplineSurface
    >>> s = BSplineSurface([0, 0, 1, 1], [0, 0, 0, 1, 1, 1],
    ...                    [[[0, 0, 0], [0, 1, 1], [0, 2, 0]],
    ...                     [[1, 0, 0], [1, 1, 1], [1, 2, 0]]], 1, 2)
    >>> s
    <BSplineSurface degree=(1, 2) dim=3 n_control=(2, 3) domain=[0, 1] x [0, 1]>
    >>> s(0.5, 0.5).tolist()
    [0.5, 1.0, 0.5]
    """

    __slots__ = ()

    def __init__(
        self,
        knots_u: KnotsLike,
        knots_v: KnotsLike,
        control_net: ArrayLike,
        degree_u: int,
        degree_v: int,
        *,
        periodic_u: bool = False,
        periodic_v: bool = False,
    ) -> None:
        parts, scalar = explicit(
            knots_u, knots_v, control_net, degree_u, degree_v, None, (periodic_u, periodic_v)
        )
        self._init(core(parts), scalar)

    def _state(self) -> dict[str, Any]:
        return {
            "knots_u": self.knots_u.tolist(),
            "knots_v": self.knots_v.tolist(),
            "control_net": self.control_net.tolist(),
            "degree_u": self.degree_u,
            "degree_v": self.degree_v,
            "periodic_u": self.periodic_u,
            "periodic_v": self.periodic_v,
        }

    def to_nurbs(self) -> Surface:
        """The same surface as a :class:`~knotwork.NURBSSurface` with every weight 1.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.clamped(np.random.default_rng(12).random((3, 3, 3)), 2, 2)
        >>> n = s.to_nurbs()
        >>> n.weights.tolist() == [[1.0] * 3] * 3, bool(np.allclose(n(0.3, 0.4), s(0.3, 0.4)))
        (True, True)
        """
        parts = Parts(
            _knots(self.knots_u),
            _knots(self.knots_v),
            np.asarray(self._net),
            np.ones(self.shape),
            self.degree_u,
            self.degree_v,
            (self.periodic_u, self.periodic_v),
        )
        return Surface._kinds["NURBSSurface"]._wrap(core(parts), self._scalar)

    @classmethod
    def _family_weights(cls, weights: ArrayLike | None, net: ArrayLike) -> None:
        no_weights(weights)


class BezierSurface(SurfaceToolbox):
    """A tensor-product Bezier patch of degrees ``(n_u - 1, n_v - 1)`` on ``[0, 1]^2``:
    ``S(u, v) = sum_i sum_j B_{i,p}(u) B_{j,q}(v) P_ij`` (The NURBS Book, eq. (1.14)),
    the B-spline surface on clamped knots with one span each way.

    Parameters
    ----------
    control_net : array_like, shape (n_u, n_v, dim) or (n_u, n_v)
        The control points.

    Examples
    --------
    >>> from knotwork import BezierSurface
    >>> s = BezierSurface([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]])
    >>> s
    <BezierSurface degree=(1, 1) dim=3 n_control=(2, 2) domain=[0, 1] x [0, 1]>
    >>> s(0.25, 0.5).tolist()
    [0.25, 0.5, 0.125]
    """

    __slots__ = ()

    def __init__(self, control_net: ArrayLike) -> None:
        parts, scalar = uniform(control_net, 0, 0, None, ("clamped", "clamped"), (None, None))
        n_u, n_v = parts.net.shape[:2]
        knots_u = [0.0] * n_u + [1.0] * n_u
        knots_v = [0.0] * n_v + [1.0] * n_v
        parts, _ = explicit(knots_u, knots_v, parts.net, n_u - 1, n_v - 1, None, (False, False))
        self._init(core(parts), scalar)

    def _state(self) -> dict[str, Any]:
        return {"control_net": self.control_net.tolist()}

    def _result_class(self, parts: Parts) -> type[SurfaceToolbox]:
        """A Bezier patch while the result is one span on ``[0, 1]^2``, else a
        B-spline surface (knot insertion, splitting)."""
        bezier = all(
            len(k) == 2 * (p + 1) and k.values.tolist() == [0.0] * (p + 1) + [1.0] * (p + 1)
            for k, p in ((parts.knots_u, parts.degree_u), (parts.knots_v, parts.degree_v))
        )
        return BezierSurface if bezier else BSplineSurface

    def to_bspline(self) -> BSplineSurface:
        """The same patch as a :class:`BSplineSurface` (clamped knots on ``[0, 1]``).

        Examples
        --------
        >>> from knotwork import BezierSurface
        >>> BezierSurface([[[0, 0], [0, 1]], [[1, 0], [1, 1]]]).to_bspline().knots_u.tolist()
        [0.0, 0.0, 1.0, 1.0]
        """
        return BSplineSurface._wrap(self._core, self._scalar)


def _knots(values: Floats) -> KnotVector:
    return KnotVector(values)
