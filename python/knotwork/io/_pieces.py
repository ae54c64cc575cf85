"""Exact pieces that several formats share: straight segments, circular arcs given by a
bulge (DXF polylines) and the joining of pieces into one curve.

A circular arc of included angle ``theta < pi`` is the rational quadratic whose middle
control point is where the end tangents meet, with middle weight ``cos(theta / 2)``
(The NURBS Book, section 7.3, eq. 7.33); larger arcs are halved first.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..curves import NURBS, BSpline

_BEZIER2 = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]


def rational_quadratic(p0: np.ndarray, m: np.ndarray, p1: np.ndarray, w: float) -> NURBS:
    """The rational quadratic Bezier piece ``p0, m, p1`` with weights ``1, w, 1``."""
    return NURBS(_BEZIER2, np.array([p0, m, p1]), 2, weights=[1.0, w, 1.0])


def segment(p0: np.ndarray, p1: np.ndarray) -> NURBS:
    """The straight segment as a quadratic piece (its middle point halfway, weight 1)."""
    return rational_quadratic(p0, (p0 + p1) / 2, p1, 1.0)


def bulge_arc(p0: np.ndarray, p1: np.ndarray, bulge: float) -> list[NURBS]:
    """The arc from ``p0`` to ``p1`` (2-D) of DXF bulge ``tan(theta / 4)`` (positive:
    counter-clockwise), as one rational quadratic, or two for ``|bulge| >= 1``.

    With chord ``d = p1 - p0`` and its right normal ``n = (d_y, -d_x)``, the tangents
    meet at ``(p0 + p1) / 2 + n b / (1 - b^2)`` and the middle weight is
    ``cos(theta / 2) = (1 - b^2) / (1 + b^2)``: no trigonometry, exact to rounding.
    """
    if abs(bulge) >= 1:
        # The arc's midpoint is the sagitta b |d| / 2 along the normal; each half has
        # bulge tan(theta / 8) = b / (1 + sqrt(1 + b^2)) < 1.
        d = p1 - p0
        mid = (p0 + p1) / 2 + bulge / 2 * np.array([d[1], -d[0]])
        half = bulge / (1 + math.sqrt(1 + bulge * bulge))
        return bulge_arc(p0, mid, half) + bulge_arc(mid, p1, half)
    d = p1 - p0
    b2 = bulge * bulge
    m = (p0 + p1) / 2 + bulge / (1 - b2) * np.array([d[1], -d[0]])
    return [rational_quadratic(p0, m, p1, (1 - b2) / (1 + b2))]


def polyline(points: np.ndarray) -> BSpline:
    """The degree-1 B-spline through ``points``, one knot span per segment."""
    n = len(points)
    knots = [0.0, *range(n), n - 1.0]
    return BSpline(knots, points, 1)


def join(pieces: Sequence[NURBS], breaks: Sequence[float]) -> NURBS:
    """The pieces, end to start, as one clamped NURBS curve with joints at ``breaks``."""
    scale = max(1.0, float(np.abs(pieces[0].control_points).max()))
    return NURBS.from_beziers(list(pieces), np.asarray(breaks, dtype=float), tol=1e-12 * scale)


def spread(counts: Sequence[int]) -> list[float]:
    """Breaks giving segment ``i`` the parameter interval ``[i, i + 1]``, split evenly
    among its ``counts[i]`` pieces."""
    out = [0.0]
    for i, k in enumerate(counts):
        out.extend(i + j / k for j in range(1, k + 1))
    return out
