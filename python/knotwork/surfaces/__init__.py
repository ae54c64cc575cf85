"""Tensor-product surfaces: :class:`BezierSurface`, :class:`BSplineSurface` and
:class:`NURBSSurface`, evaluated on grids and at scattered pairs by the Rust core, and
the constructions of :mod:`knotwork.surfaces.construct`."""

from .base import Curvatures, FundamentalForms, Surface, SurfaceClosestPoint, SurfaceMesh
from .bspline import BezierSurface, BSplineSurface
from .construct import (
    bilinear,
    cone,
    coons,
    cylinder,
    extrusion,
    revolution,
    ruled,
    skinned,
    sphere,
    torus,
)
from .fitting import fit_grid, grid_parameters, interpolate_grid
from .nurbs import NURBSSurface

__all__ = [
    "BSplineSurface",
    "BezierSurface",
    "Curvatures",
    "FundamentalForms",
    "NURBSSurface",
    "Surface",
    "SurfaceClosestPoint",
    "SurfaceMesh",
    "bilinear",
    "cone",
    "coons",
    "cylinder",
    "extrusion",
    "fit_grid",
    "grid_parameters",
    "interpolate_grid",
    "revolution",
    "ruled",
    "skinned",
    "sphere",
    "torus",
]
