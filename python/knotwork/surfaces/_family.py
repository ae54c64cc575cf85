"""The uniform knot families of B-spline and NURBS surfaces, per direction:
:class:`UniformFamily` (``uniform``, ``clamped``, ``unclamped``, ``closed``)."""

from __future__ import annotations

from typing import Any, TypeVar

import numpy as np
from numpy.typing import ArrayLike

from ..errors import WeightError
from ._build import as_net, core, uniform
from ._toolbox import SurfaceToolbox

__all__ = ["UniformFamily", "no_weights", "ones_if_none"]

F = TypeVar("F", bound="UniformFamily")


def no_weights(weights: ArrayLike | None) -> None:
    """A polynomial surface takes no weights."""
    if weights is not None:
        raise WeightError(
            "weights are for NURBSSurface: a BSplineSurface has none (use NURBSSurface)",
            argument="weights",
            rule="polynomial",
        )


def ones_if_none(weights: ArrayLike | None, control_net: ArrayLike) -> ArrayLike:
    """The weights given, or 1 for every control point."""
    if weights is not None:
        return weights
    net, _ = as_net(control_net)
    return np.ones(net.shape[:2])


class UniformFamily(SurfaceToolbox):
    """The classmethods that build a surface on the curves' uniform knots."""

    __slots__ = ()

    @classmethod
    def _family_weights(cls, weights: ArrayLike | None, net: ArrayLike) -> Any:
        raise NotImplementedError

    @classmethod
    def uniform(
        cls: type[F],
        control_net: ArrayLike,
        degree_u: int,
        degree_v: int,
        *,
        u: str = "clamped",
        v: str = "clamped",
        domain_u: tuple[float, float] | None = None,
        domain_v: tuple[float, float] | None = None,
        weights: ArrayLike | None = None,
    ) -> F:
        """The surface on the curves' uniform knots, chosen per direction: ``"clamped"``
        (the notes' eq. (1.3), through the net's edge rows), ``"unclamped"`` (``0, 1,
        ...``) or ``"closed"`` (the net holds the distinct rows, domain ``[0, n]``; the
        first ``degree`` rows, and weights, are repeated after the last, as
        :meth:`knotwork.BSpline.closed` does); ``domain_u``/``domain_v`` map a clamped or
        unclamped direction onto an interval. ``weights`` (``(n_u, n_v)``, all 1 if
        left out) are a :class:`~knotwork.NURBSSurface`'s only.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface, NURBSSurface
        >>> net = np.random.default_rng(0).random((4, 5, 3))
        >>> s = BSplineSurface.uniform(net, 2, 3, u="closed", v="clamped")
        >>> s.periodic_u, s.periodic_v, s.domain_u, s.domain_v
        (True, False, (0.0, 4.0), (0.0, 2.0))
        >>> bool(np.array_equal(s(0.5, 1.0), s(4.5, 1.0)))
        True
        >>> n = NURBSSurface.uniform(net, 2, 2, weights=np.full((4, 5), 2.0), v="closed")
        >>> n.shape, n.weights.shape, n.periodic_v
        ((4, 7), (4, 7), True)
        """
        w = cls._family_weights(weights, control_net)
        parts, scalar = uniform(control_net, degree_u, degree_v, w, (u, v), (domain_u, domain_v))
        return cls._wrap(core(parts), scalar)

    @classmethod
    def clamped(
        cls: type[F],
        control_net: ArrayLike,
        degree_u: int,
        degree_v: int,
        *,
        domain_u: tuple[float, float] | None = None,
        domain_v: tuple[float, float] | None = None,
        weights: ArrayLike | None = None,
    ) -> F:
        """Clamped uniform knots in both directions (:meth:`uniform`): the surface
        passes through the net's four corner points.

        Examples
        --------
        >>> from knotwork import BSplineSurface
        >>> net = [[[0, 0, 0], [0, 1, 0], [0, 2, 0]], [[1, 0, 0], [1, 1, 2], [1, 2, 0]],
        ...        [[2, 0, 0], [2, 1, 0], [2, 2, 0]]]
        >>> s = BSplineSurface.clamped(net, 1, 2, domain_u=(0, 1))
        >>> s.knots_u.tolist(), s.knots_v.tolist()
        ([0.0, 0.0, 0.5, 1.0, 1.0], [0.0, 0.0, 0.0, 1.0, 1.0, 1.0])
        >>> s(1, 1).tolist()
        [2.0, 2.0, 0.0]
        """
        return cls.uniform(
            control_net, degree_u, degree_v, domain_u=domain_u, domain_v=domain_v, weights=weights
        )

    @classmethod
    def unclamped(
        cls: type[F],
        control_net: ArrayLike,
        degree_u: int,
        degree_v: int,
        *,
        domain_u: tuple[float, float] | None = None,
        domain_v: tuple[float, float] | None = None,
        weights: ArrayLike | None = None,
    ) -> F:
        """Unclamped uniform knots ``0, 1, ...`` in both directions (:meth:`uniform`).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.unclamped(np.zeros((4, 4, 3)), 3, 3)
        >>> s.domain_u, s.knots_v.tolist()
        ((3.0, 4.0), [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0])
        """
        return cls.uniform(
            control_net,
            degree_u,
            degree_v,
            u="unclamped",
            v="unclamped",
            domain_u=domain_u,
            domain_v=domain_v,
            weights=weights,
        )

    @classmethod
    def closed(
        cls: type[F],
        control_net: ArrayLike,
        degree_u: int,
        degree_v: int,
        *,
        u: bool = True,
        v: bool = True,
        weights: ArrayLike | None = None,
    ) -> F:
        """Closed in the directions marked (``u``, ``v``), clamped in the others: the
        net holds each distinct row once, as for :meth:`knotwork.BSpline.closed`.

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSplineSurface
        >>> s = BSplineSurface.closed(np.random.default_rng(1).random((5, 6, 3)), 3, 2)
        >>> s.shape, s.domain_u, s.domain_v
        ((8, 8), (0.0, 5.0), (0.0, 6.0))
        """
        ku, kv = ("closed" if flag else "clamped" for flag in (u, v))
        return cls.uniform(control_net, degree_u, degree_v, u=ku, v=kv, weights=weights)
