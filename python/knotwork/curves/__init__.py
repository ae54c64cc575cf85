"""The curve classes: :class:`Bezier`, :class:`BSpline` and :class:`NURBS`.

Each is an immutable value over a compiled core object (``knotwork._core``): every
operation returns a new curve. ``bspline`` holds the polynomial classes, ``nurbs`` the
rational one; ``_toolbox`` (knot, degree, cut-and-join operations), ``_geometry``
(queries: length, closest point, bounds, frames, intersections) and ``_svg`` (the
picture Jupyter shows) are the parts they share.
"""

from __future__ import annotations

from .bspline import Bezier, BSpline, DeBoorNet
from .nurbs import NURBS

__all__ = ["NURBS", "BSpline", "Bezier", "DeBoorNet"]
