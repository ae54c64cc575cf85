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

from .curves.fitting import (
    ParametrizationLike,
    SmoothingFit,
    ToleranceFit,
    fit,
    fit_bezier,
    fit_tolerance,
    interpolate,
    parameters,
    smooth,
)

__all__ = [
    "ParametrizationLike",
    "SmoothingFit",
    "ToleranceFit",
    "fit",
    "fit_bezier",
    "fit_tolerance",
    "interpolate",
    "parameters",
    "smooth",
]
