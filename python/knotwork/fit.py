"""Curves through and near data points: interpolation, least squares, smoothing.

The functions live in :mod:`knotwork.curves.fitting`, beside the curve classes whose
fitting methods they are (``BSpline.interpolate`` is :func:`interpolate`,
``BSpline.fit`` :func:`fit`, ``BSpline.fit_tolerance`` :func:`fit_tolerance`,
``BSpline.smooth`` :func:`smooth`, ``Bezier.fit`` :func:`fit_bezier`); this module is
their public address.

Examples
--------
>>> import knotwork
>>> from knotwork.fit import interpolate
>>> knotwork.BSpline.interpolate is interpolate
True
"""

from __future__ import annotations

# Re-exported by name (``import x as x``): the names of knotwork.curves.fitting.__all__.
from .curves.fitting import ParametrizationLike as ParametrizationLike
from .curves.fitting import ResidualFit as ResidualFit
from .curves.fitting import SmoothingFit as SmoothingFit
from .curves.fitting import ToleranceFit as ToleranceFit
from .curves.fitting import fit as fit
from .curves.fitting import fit_bezier as fit_bezier
from .curves.fitting import fit_tolerance as fit_tolerance
from .curves.fitting import hermite as hermite
from .curves.fitting import interpolate as interpolate
from .curves.fitting import parameters as parameters
from .curves.fitting import smooth as smooth
from .curves.fitting import smooth_to_residual as smooth_to_residual
