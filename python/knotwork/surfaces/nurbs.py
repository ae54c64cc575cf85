"""Rational surfaces: :class:`NURBSSurface`.

``S(u, v) = sum N_{i,p}(u) N_{j,q}(v) w_ij P_ij / sum N_{i,p}(u) N_{j,q}(v) w_ij``
(The NURBS Book, eq. (4.15)): the core sums the weighted net ``(w P, w)`` as a
polynomial surface of one more dimension and projects it (A4.3; derivatives by A4.4).
Spheres, tori, cylinders and cones are exact (see ``knotwork.surfaces.construct``).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats, frozen
from ..knots import KnotsLike
from ._build import Parts, as_weights, core, explicit
from ._family import UniformFamily, ones_if_none
from ._toolbox import RationalToolbox

__all__ = ["NURBSSurface"]


class NURBSSurface(UniformFamily, RationalToolbox):
    """A tensor-product NURBS surface.

    Parameters
    ----------
    knots_u, knots_v, control_net, degree_u, degree_v, periodic_u, periodic_v
        As for :class:`~knotwork.BSplineSurface` (the points ``P_ij`` Cartesian, not
        weighted).
    weights : array_like, shape (n_u, n_v), keyword-only
        Finite, positive weights ``w_ij`` (all 1 if left out), as the curves'
        :class:`~knotwork.NURBS` takes them.

    Examples
    --------
    A quarter of the unit cylinder: a quadratic arc in u, a line in v.

    >>> import math
    >>> from knotwork import NURBSSurface
    >>> h = math.sqrt(2) / 2
    >>> s = NURBSSurface([0, 0, 0, 1, 1, 1], [0, 0, 1, 1],
    ...                  [[[1, 0, 0], [1, 0, 1]], [[1, 1, 0], [1, 1, 1]],
    ...                   [[0, 1, 0], [0, 1, 1]]], 2, 1, weights=[[1, 1], [h, h], [1, 1]])
    >>> x, y, z = s(0.3, 0.7)
    >>> bool(abs(x * x + y * y - 1) < 1e-15), round(float(z), 15)
    (True, 0.7)
    """

    __slots__ = ("_weights",)
    _weights: Floats

    def __init__(
        self,
        knots_u: KnotsLike,
        knots_v: KnotsLike,
        control_net: ArrayLike,
        degree_u: int,
        degree_v: int,
        *,
        weights: ArrayLike | None = None,
        periodic_u: bool = False,
        periodic_v: bool = False,
    ) -> None:
        parts, scalar = explicit(
            knots_u, knots_v, control_net, degree_u, degree_v, None, (periodic_u, periodic_v)
        )
        parts = _weighted(parts, weights)
        self._init(core(parts), scalar)

    def _init(self, core: Any, scalar: bool) -> None:
        super()._init(core, scalar)
        self._weights = frozen(core.weights)

    @property
    def weights(self) -> Floats:
        """The weights, read-only, ``(n_u, n_v)``."""
        return self._weights

    def _state(self) -> dict[str, Any]:
        return {
            "knots_u": self.knots_u.tolist(),
            "knots_v": self.knots_v.tolist(),
            "control_net": self.control_net.tolist(),
            "degree_u": self.degree_u,
            "degree_v": self.degree_v,
            "weights": self.weights.tolist(),
            "periodic_u": self.periodic_u,
            "periodic_v": self.periodic_v,
        }

    @classmethod
    def _family_weights(cls, weights: ArrayLike | None, net: ArrayLike) -> ArrayLike:
        return ones_if_none(weights, net)


def _weighted(parts: Parts, weights: ArrayLike | None) -> Parts:
    """``parts`` with the given weights (all 1 if None), checked against the net."""
    w = as_weights(weights, parts.net)
    return parts._replace(weights=np.ones(parts.net.shape[:2]) if w is None else w)
