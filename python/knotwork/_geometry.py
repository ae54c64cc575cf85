"""Geometric queries shared by every curve class (tangent, curvature, arc length, ...)."""

from __future__ import annotations


class GeometryMixin:
    """Methods that every curve class gets: see each method's docstring."""

    __slots__ = ()
