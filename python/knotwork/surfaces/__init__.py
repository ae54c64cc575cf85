"""Tensor-product surfaces: :class:`BezierSurface`, :class:`BSplineSurface` and
:class:`NURBSSurface`, evaluated on grids and at scattered pairs by the Rust core."""

from .base import Curvatures, FundamentalForms, Surface
from .bspline import BezierSurface, BSplineSurface
from .nurbs import NURBSSurface

__all__ = [
    "BSplineSurface",
    "BezierSurface",
    "Curvatures",
    "FundamentalForms",
    "NURBSSurface",
    "Surface",
]
