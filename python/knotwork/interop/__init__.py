"""Curves of other libraries to and from knotwork: one module per peer.

=============  ==========================================================================
module         peer objects
=============  ==========================================================================
``scipy``      ``scipy.interpolate.BSpline``, ``tck`` tuples (``splrep``, ``splprep``),
               ``PPoly`` and ``BPoly``
``geomdl``     ``geomdl.BSpline.Curve`` and ``geomdl.NURBS.Curve``
``rhino``      ``rhino3dm.NurbsCurve`` and ``rhino3dm.BezierCurve`` (OpenNURBS)
``occt``       ``Geom_BSplineCurve``, ``Geom_BezierCurve`` and their ``Geom2d`` kin (OCP)
=============  ==========================================================================

Each module imports its peer only when one of its functions is called (each peer is an
optional extra: ``pip install "knotwork[scipy,geomdl,rhino,cad]"``), and none imports
the curve classes: a peer's curve comes in as :class:`SplineParts` (what the curve
classes' constructors take), and a knotwork curve goes out read through its public
properties. The curve classes' ``from_*`` and ``to_*`` methods (``BSpline.from_scipy``,
``curve.to_rhino()``...) are the usual way in; ``docs/interop.md`` has the conventions
of every peer side by side.
"""

from __future__ import annotations

import importlib
from types import ModuleType
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from .._arrays import Floats
from ..errors import DomainError, KnotError, ShapeError, WeightError

if TYPE_CHECKING:
    from ..curves.base import Curve

__all__ = [
    "SplineParts",
    "check_no_jump",
    "check_weights",
    "curve_parts",
    "knot_error",
    "peer_module",
    "points_in",
    "refused",
]


class SplineParts(NamedTuple):
    """A peer's curve as knotwork's constructor arguments: knots, points, weights.

    ``control_points`` are Cartesian (never weighted), ``(n, dim)``, or ``(n,)`` for a
    scalar-valued curve; ``weights`` is None for a polynomial curve; ``knots`` is the
    whole knot vector, ``n + degree + 1`` values (the peers that store fewer or
    store multiplicities are expanded); ``periodic`` marks a closed curve in knotwork's
    form (the first ``degree`` points repeated at the end).
    """

    knots: Floats
    control_points: Floats
    degree: int
    weights: Floats | None
    periodic: bool

    def polynomial(self, source: str) -> SplineParts:
        """The same parts without weights, if all of them are equal (the curve is then
        the B-spline on the same points); else :class:`~knotwork.WeightError` naming
        ``source`` and the first weight that differs."""
        w = self.weights
        if w is None:
            return self
        differs = np.flatnonzero(w != w[0])
        if differs.size:
            i = int(differs[0])
            raise WeightError(
                f"{source} is rational (weights[{i}] = {w[i]!r} != weights[0] = {w[0]!r}): "
                "a BSpline or Bezier holds no weights; use the NURBS class",
                argument="weights",
                rule="polynomial",
                value=float(w[i]),
            )
        return self._replace(weights=None)

    def bezier_points(self, source: str) -> Floats:
        """The control points, if the knots are the Bezier knots ``0 (p + 1 times),
        1 (p + 1 times)`` of one open piece on ``[0, 1]``; else
        :class:`~knotwork.DomainError` (another domain) or :class:`~knotwork.KnotError`
        (more than one piece, or a closed curve)."""
        p, t = self.degree, self.knots
        if (
            self.periodic
            or len(t) != 2 * p + 2
            or t[p] == t[p + 1]
            or not (np.all(t[: p + 1] == t[0]) and np.all(t[p + 1 :] == t[-1]))
        ):
            raise KnotError(
                f"{source} is not one Bezier piece: its knots are not "
                f"{p + 1} equal values followed by {p + 1} equal values",
                argument="knots",
                rule="bezier_knots",
                value=tuple(float(x) for x in t),
            )
        if (t[0], t[-1]) != (0.0, 1.0):
            raise DomainError(
                f"{source} is a Bezier piece on [{t[0]!r}, {t[-1]!r}]; a knotwork Bezier "
                "curve lives on [0, 1] (make a BSpline, or reparametrize it first)",
                argument="domain",
                rule="unit_interval",
                value=(float(t[0]), float(t[-1])),
            )
        return self.control_points


def peer_module(name: str, extra: str) -> ModuleType:
    """Imports the peer ``name`` (on first use only), or raises an :class:`ImportError`
    that names the extra which installs it."""
    try:
        return importlib.import_module(name)
    except ImportError as exc:
        raise ImportError(
            f'this conversion needs {name.split(".")[0]}: pip install "knotwork[{extra}]"'
        ) from exc


def curve_parts(curve: Curve) -> SplineParts:
    """A knotwork curve's parts, read through its public properties (a Bezier curve's
    knots are its Bezier knots on ``[0, 1]``)."""
    p = curve.degree
    knots = getattr(curve, "knots", None)
    if knots is None:  # a Bezier curve
        knots = np.repeat([0.0, 1.0], p + 1)
    weights = getattr(curve, "weights", None)
    periodic = bool(getattr(curve, "periodic", False))
    return SplineParts(np.asarray(knots), curve.control_points, p, weights, periodic)


def points_in(points: Floats, dims: tuple[int, ...], peer: str, dimension: int | None) -> Floats:
    """``(n, d)`` points for a peer whose curves have one of the dimensions ``dims``: the
    curve's own (a scalar curve's is 1), or ``dimension`` (more coordinates, all zero,
    which every point of the curve then has too); else :class:`~knotwork.ShapeError`."""
    pts = points.reshape(len(points), -1)
    want = pts.shape[1] if dimension is None else dimension
    if want not in dims or want < pts.shape[1]:
        raise ShapeError(
            f"{peer} holds curves of dimension {' or '.join(map(str, dims))}: "
            f"a curve of dimension {pts.shape[1]} cannot become one of dimension {want}",
            argument="dimension",
            rule="peer_dimension",
            value=want,
        )
    return np.hstack([pts, np.zeros((len(pts), want - pts.shape[1]))])


def knot_error(message: str, rule: str, value: object) -> KnotError:
    """The :class:`~knotwork.KnotError` of knots a peer cannot hold (argument ``knots``)."""
    return KnotError(message, argument="knots", rule=rule, value=value)


def refused(peer: str, reason: str) -> KnotError:
    """The error of a curve that the peer's own construction refuses, in its words
    (rule ``peer_construction``): a rule of the peer's that knotwork's checks do not know."""
    return knot_error(f"{peer} refuses the curve: {reason}", "peer_construction", reason)


def check_no_jump(knots: Floats, p: int, peer: str) -> None:
    """Refuses (:class:`~knotwork.KnotError`) knots that the peer, which holds at most
    ``p`` copies of an interior knot (no jump) and ``p + 1`` at an end, cannot hold."""
    values, counts = np.unique(knots[1:-1], return_counts=True)
    if counts.size and counts.max() > p:
        i = int(np.argmax(counts))
        copies = int(np.count_nonzero(knots == values[i]))
        message = (
            f"{peer} holds interior knots of multiplicity at most the degree {p}: "
            f"knot {values[i]!r} has {copies} (a jump)"
        )
        raise knot_error(message, "peer_multiplicity", float(values[i]))


def check_weights(w: Floats, where: str) -> None:
    """Refuses (:class:`~knotwork.WeightError`) a peer's weight that is not finite and
    positive before the points are divided by it; ``where`` names it, ``{}`` its index."""
    bad = np.flatnonzero(~(np.isfinite(w) & (w > 0)))
    if bad.size:
        i = int(bad[0])
        raise WeightError(
            f"weights must be finite and positive: {where.format(i)} = {w[i]!r}",
            argument="weights",
            rule="positive",
            value=float(w[i]),
        )
