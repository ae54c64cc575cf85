"""geomdl (NURBS-Python) curves to and from knotwork: ``BSpline.Curve`` and
``NURBS.Curve``.

geomdl keeps all ``n + p + 1`` knots (knotwork writes them with ``normalize_kv=False``,
which keeps them as they are: geomdl's default rescales them to ``[0, 1]``), and a
NURBS curve's points weighted, ``ctrlptsw = (w x, w y, w z, w)``, with the Cartesian
``ctrlpts`` and the ``weights`` computed from them. knotwork writes its own weighted
points (those of ``NURBS.homogeneous``) there, so geomdl evaluates the very curve knotwork does;
coming back, the Cartesian points are divided by the weights (within an ulp of
knotwork's). geomdl has no closed curves: a periodic curve goes out as its knots and
points (geomdl evaluates it on the domain) and :func:`from_geomdl` takes ``periodic``.
geomdl holds degree 1 and above, dimension 2 and above.

Examples
--------
>>> from knotwork import NURBS
>>> c = NURBS.circle([0, 0], 1)
>>> g = c.to_geomdl()
>>> type(g).__module__, g.degree, len(g.ctrlptsw[0])
('geomdl.NURBS', 2, 3)
>>> x, y = g.evaluate_single(0.125)
>>> bool(abs(x - c(0.125)[0]) < 1e-15 and abs(y - c(0.125)[1]) < 1e-15)
True
>>> NURBS.from_geomdl(g).weights.tolist() == c.weights.tolist()
True
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import DegreeError, ShapeError
from . import SplineParts, check_weights, curve_parts, peer_module

if TYPE_CHECKING:
    from ..curves.base import Curve

__all__ = ["from_geomdl", "to_geomdl"]


def from_geomdl(curve: Any, *, periodic: bool = False) -> SplineParts:
    """The parts of a geomdl ``BSpline.Curve`` or ``NURBS.Curve`` (weights from its
    ``ctrlptsw``); ``periodic=True`` marks a closed curve (knotwork checks it wraps).

    Returns
    -------
    SplineParts

    Raises
    ------
    WeightError
        A weight that is not finite and positive (rule ``positive``).
    TypeError
        Another object.
    """
    bspline = peer_module("geomdl.BSpline", "geomdl")
    if not isinstance(curve, bspline.Curve):
        raise TypeError(
            f"curve must be a geomdl BSpline.Curve or NURBS.Curve, got {type(curve).__name__}"
        )
    knots = np.asarray(curve.knotvector, dtype=float)
    if curve.rational:
        pw = np.asarray(curve.ctrlptsw, dtype=float)
        w = pw[:, -1]
        check_weights(w, "the geomdl curve's ctrlptsw[{}][-1]")
        points, weights = pw[:, :-1] / w[:, None], w
    else:
        points, weights = np.asarray(curve.ctrlpts, dtype=float), None
    return SplineParts(knots, points, int(curve.degree), weights, periodic)


def to_geomdl(curve: Curve) -> Any:
    """The curve as a geomdl curve: a ``NURBS.Curve`` for a NURBS curve (weights even if
    equal), a ``BSpline.Curve`` for the others, knots as they are
    (``normalize_kv=False``).

    Raises
    ------
    DegreeError
        Degree 0 (rule ``peer_degree``).
    ShapeError
        Dimension 1 (rule ``peer_dimension``: geomdl's curves are 2-D or more).
    """
    parts = curve_parts(curve)
    if parts.degree < 1:
        raise DegreeError(
            "geomdl curves have degree 1 or more: degree 0 cannot be held",
            argument="degree",
            rule="peer_degree",
            value=parts.degree,
        )
    points = parts.control_points.reshape(len(parts.control_points), -1)
    if points.shape[1] < 2:
        raise ShapeError(
            "geomdl curves have dimension 2 or more: a scalar (dimension-1) curve cannot be "
            "held (to_geomdl of curve.transform([[1], [0]]) writes it as a plane curve)",
            argument="dimension",
            rule="peer_dimension",
            value=points.shape[1],
        )
    if parts.weights is None:
        out = peer_module("geomdl.BSpline", "geomdl").Curve(normalize_kv=False)
        out.degree = parts.degree
        out.ctrlpts = points.tolist()
    else:
        out = peer_module("geomdl.NURBS", "geomdl").Curve(normalize_kv=False)
        out.degree = parts.degree
        w = parts.weights[:, None]  # (w P, w): knotwork's weighted points, the same products
        out.ctrlptsw = np.hstack([points * w, w]).tolist()
    out.knotvector = parts.knots.tolist()
    return out
