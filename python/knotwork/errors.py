"""Errors raised by knotwork.

Every invalid input raises a :class:`CurveError` (a :class:`ValueError`), or one of
its subclasses, whose message names the argument, the rule and the values::

    knots must be non-decreasing: knots[4] = 0.3 < knots[3] = 0.5

The classes mirror the error kinds of the Rust core (``crates/knotwork/src/error.rs``);
the binding maps each kind onto the class of the same name here.
"""

from __future__ import annotations

__all__ = [
    "ControlPointError",
    "CurveError",
    "DegreeError",
    "DomainError",
    "FormatError",
    "KnotError",
    "ParameterError",
    "ShapeError",
    "WeightError",
]


class CurveError(ValueError):
    """Base class of every error knotwork raises for invalid input."""


class KnotError(CurveError):
    """A knot vector breaks a rule: non-finite, decreasing, wrong count, multiplicity."""


class DegreeError(CurveError):
    """A degree is negative, or too high for the number of control points."""


class ControlPointError(CurveError):
    """Control points are empty, ragged, non-finite or of the wrong dimension."""


class WeightError(CurveError):
    """NURBS weights are non-finite, zero or negative, or of the wrong count."""


class ParameterError(CurveError):
    """A parameter ``u`` (or another numeric argument) is invalid, e.g. NaN."""


class DomainError(ParameterError):
    """A parameter lies outside the curve's domain (pass ``extrapolate=True`` to allow)."""


class ShapeError(CurveError):
    """An array has the wrong rank or shape."""


class FormatError(CurveError):
    """A saved curve (JSON) does not follow the knotwork format."""
