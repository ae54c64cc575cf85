"""The curve classes: :class:`Bezier`, :class:`BSpline` and :class:`NURBS`.

Each is an immutable value over a compiled core object (``knotwork._core``): every
operation returns a new curve. ``base`` holds what all three share (:class:`Curve`:
the call, derivatives, equality, hash, repr, pickling, the SVG picture), ``_toolbox``
the knot, degree and cut-and-join operations of the two spline classes, ``_geometry``
the queries (length, closest point, bounds, frames, intersections), ``_svg`` the
picture Jupyter shows; ``bezier``, ``bspline`` and ``nurbs`` one class each.
"""

from __future__ import annotations

from ._geometry import convex_hull_2d
from ._toolbox import Reduction
from .base import Curve
from .bezier import Bezier, BezierReduction
from .bspline import BSpline, DeBoorNet
from .nurbs import NURBS, RationalDeBoorNet

__all__ = [
    "NURBS",
    "BSpline",
    "Bezier",
    "BezierReduction",
    "Curve",
    "DeBoorNet",
    "RationalDeBoorNet",
    "Reduction",
    "convex_hull_2d",
]
