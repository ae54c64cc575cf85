"""Errors raised by knotwork.

Every invalid input raises a :class:`CurveError` (a :class:`ValueError`), or one of
its subclasses, whose message names the argument, the rule and the values::

    knots must be non-decreasing: knots[4] = 0.3 < knots[3] = 0.5

The classes mirror the error kinds of the Rust core (``crates/knotwork/src/error.rs``);
the binding maps each kind onto the class of the same name here. Every error also
carries what its message says as data, for programs (a form marking the field at
fault, a table of failures)::

    >>> import knotwork as kw
    >>> try:
    ...     kw.KnotVector([0, 0.1, 0.2, 0.5, 0.3])
    ... except kw.CurveError as e:
    ...     print(e.argument, e.rule, e.value)
    knots non_decreasing 0.3
"""

from __future__ import annotations

from typing import Any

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
    """Base class of every error knotwork raises for invalid input.

    Parameters
    ----------
    message : str
        What is wrong, naming the argument, the rule and the values.
    argument : str, optional
        The name of the argument at fault, as the caller spelled it (``"knots"``,
        ``"u"``, ``"n_control"``...).
    rule : str, optional
        A stable identifier of the rule it breaks (``"finite"``, ``"non_decreasing"``,
        ``"knot_count"``, ``"in_domain"``, ``"size_limit"``...).
    value : object, optional
        The offending value: a number, a pair ``(start, end)``, a tuple of
        coordinates, or ``None`` where no single value is at fault.

    Attributes
    ----------
    argument : str or None
        As given.
    rule : str or None
        As given.
    value : object
        As given.
    """

    def __init__(
        self,
        message: str = "",
        *,
        argument: str | None = None,
        rule: str | None = None,
        value: Any = None,
    ) -> None:
        super().__init__(message)
        self.argument = argument
        self.rule = rule
        self.value = value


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
