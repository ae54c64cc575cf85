"""The errata of the lecture notes "Bezier vs B-Spline", and their recognition.

:data:`ERRATA` lists, in the tour's order and numbering (``E1`` .. ``E8``, the anchors
``#erratum-1`` .. of its errata section), every place where the notes are wrong: what
they print and what holds instead. Each entry is a statement; the tour measures every
correction with knotwork and prints the value beside it.

:func:`recognise` tells whether a knot vector a student typed is one the notes print by
mistake, so that the place where it is typed (the studio's knot field, ``explain``, the
tour) can say so and give the right vector. The library itself (``BSpline``) knows
nothing of the notes: its message says only that the count is wrong and, where one
end is one knot short of clamped, which vector would fit.

Examples
--------
>>> from knotwork.notes import errata
>>> e = errata.recognise([0, 0, 0, 0, 1, 2, 2, 2], 5, 3)
>>> e.label, [int(x) for x in e.right]
('E1', [0, 0, 0, 0, 1, 2, 2, 2, 2])
>>> print(e.message())
(0, 0, 0, 0, 1, 2, 2, 2) is the lecture notes' printed knot vector for degree 3 on 5 \
control points (erratum E1 of the tour): it needs n + k + 1 = 9 knots, not eight; the \
right vector is (0, 0, 0, 0, 1, 2, 2, 2, 2)
>>> errata.recognise([0, 0, 0, 0, 1, 2, 2, 2, 2], 5, 3) is None
True
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from knotwork.errors import ControlPointError, DegreeError, KnotError, ParameterError

__all__ = ["ERRATA", "Erratum", "erratum", "recognise"]


@dataclass(frozen=True)
class Erratum:
    """One place where the notes are wrong.

    Attributes
    ----------
    number : int
        Its number on the tour's errata list (``label`` is ``"E<number>"``).
    key : str
        A stable name, e.g. ``"knot-count"``.
    notes : str
        What the notes print, quoted (plain text, ``u_0`` for a subscript).
    correction : str
        What holds instead, in the same plain text.
    printed, right : tuple of int or Fraction, optional
        For a misprinted knot vector: the vector the notes print and the right one.
    degree, n_points : int, optional
        For a misprinted knot vector: the example's degree and number of control points.
    reason : str
        For a misprinted knot vector: why the printed one is wrong, in a clause.
    typed : str
        For an erratum recognised from other input (the control points): what a student
        who followed the notes there reads.
    """

    number: int
    key: str
    notes: str
    correction: str
    printed: tuple[Fraction, ...] | None = None
    right: tuple[Fraction, ...] | None = None
    degree: int | None = None
    n_points: int | None = None
    kind: str | None = None
    reason: str = ""
    typed: str = ""

    @property
    def label(self) -> str:
        """``"E1"``, ``"E2"``, ...: how the tour and the messages name it."""
        return f"E{self.number}"

    @property
    def anchor(self) -> str:
        """The id of its entry on the tour's page (``index.html#erratum-1``)."""
        return f"erratum-{self.number}"

    def message(self) -> str:
        """What a student who typed the misprinted vector reads (knot errata only).

        Raises
        ------
        ParameterError
            For an erratum that cannot be typed (neither a knot vector nor points).
        """
        if self.typed:
            return f"{self.typed} (erratum {self.label} of the tour)"
        if self.printed is None or self.right is None:
            raise ParameterError(
                f"erratum {self.label} ({self.key}) is not a knot vector that can be typed",
                argument="erratum",
                rule="knot_erratum",
                value=self.key,
            )
        what = "periodic knot vector" if self.kind == "unclamped" else "knot vector"
        return (
            f"{_vec(self.printed)} is the lecture notes' printed {what} for degree "
            f"{self.degree} on {self.n_points} control points (erratum {self.label} of the "
            f"tour): {self.reason}; the right vector is {_vec(self.right)}"
        )


def _vec(values: Iterable[Fraction]) -> str:
    return "(" + ", ".join(str(v) for v in values) + ")"


def _q(*values: int) -> tuple[Fraction, ...]:
    return tuple(Fraction(v) for v in values)


#: Every erratum of the notes, in the tour's order (``ERRATA[i].number == i + 1``).
ERRATA: tuple[Erratum, ...] = (
    Erratum(
        1,
        "knot-count",
        "degree 3 on 5 control points, knots (0, 0, 0, 0, 1, 2, 2, 2)",
        "n + k + 1 = 4 + 4 + 1 = 9 knots: (0, 0, 0, 0, 1, 2, 2, 2, 2)",
        printed=_q(0, 0, 0, 0, 1, 2, 2, 2),
        right=_q(0, 0, 0, 0, 1, 2, 2, 2, 2),
        degree=3,
        n_points=5,
        kind="clamped",
        reason="it needs n + k + 1 = 9 knots, not eight",
    ),
    Erratum(
        2,
        "periodic-knots",
        "the periodic cubic on 4 control points, knots (0, 1, 2, 3, 4, 5, 6, 8)",
        "periodic uniform knots are evenly spaced: (0, 1, 2, 3, 4, 5, 6, 7), or -4 .. 3 by "
        "u_i = i - k",
        printed=_q(0, 1, 2, 3, 4, 5, 6, 8),
        right=_q(0, 1, 2, 3, 4, 5, 6, 7),
        degree=3,
        n_points=4,
        kind="unclamped",
        reason="the knots of a periodic uniform vector are evenly spaced, and its last "
        "step is 8 - 6 = 2",
    ),
    Erratum(
        3,
        "closed-span",
        "(1.2) N_{i,1}(u) = 1 for u_i <= u <= u_{i+1}",
        "the half-open span u_i <= u < u_{i+1}, the last non-empty span closed on the right: "
        "a closed interval counts a knot in two spans",
    ),
    Erratum(
        4,
        "domain",
        "P(u) = sum_i N_{i,k}(u) p_i for u_0 < u < u_m (1.0)",
        "the domain is [u_{k-1}, u_{n+1}]; it is all of [u_0, u_m] only for clamped knots, "
        "whose ends repeat k times: elsewhere the basis functions do not sum to 1",
    ),
    Erratum(
        5,
        "end-tangent",
        "the end tangent P'(0) = P_1 - P_0",
        "P'(0) = n (P_1 - P_0) for degree n: the direction is right, the length is not",
    ),
    Erratum(
        6,
        "continuity",
        "a B-spline of degree m has C^(m-1) continuity",
        "C^(p-1) at simple knots; a knot of multiplicity r gives C^(p-r) there",
    ),
    Erratum(
        7,
        "closed-curve",
        "periodic knots generate closed curves when first = last control points",
        "the notes' closed curve P(u) = sum_i N_{0,k}((u - i) mod (n + 1)) p_i wraps the "
        "control polygon around: degree = k - 1 points repeat, the first and last points "
        "need not coincide (and making them coincide does not close a periodic curve)",
        typed="the first and last control points coincide, as the notes say a closed curve "
        "needs, but on periodic knots that does not close the curve: the notes' closed curve "
        "wraps degree points around instead (BSpline.closed on the distinct points, or the "
        "studio's closed knots)",
    ),
    Erratum(
        8,
        "stray-sum",
        "a stray sum_i 1/2^(i+1) on one slide of the degree 2 example",
        "an artefact of the export, not part of the method",
    ),
)


def erratum(key: str) -> Erratum:
    """The erratum named ``key`` (see :data:`ERRATA`).

    Raises
    ------
    ParameterError
        For a name that is not one of them.

    Examples
    --------
    >>> erratum("continuity").label
    'E6'
    """
    for e in ERRATA:
        if e.key == key:
            return e
    raise ParameterError(
        f"erratum must be one of {', '.join(e.key for e in ERRATA)}, got {key!r}",
        argument="key",
        rule="one_of",
        value=key,
    )


def _exact(value: object, index: int) -> Fraction:
    name = f"knots[{index}]"
    if isinstance(value, bool) or not isinstance(value, (numbers.Real, str)):
        raise KnotError(
            f"{name} must be a number, got {type(value).__name__} {value!r}",
            argument=name,
            rule="type",
            value=value,
        )
    if isinstance(value, numbers.Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    if isinstance(value, numbers.Real) and not math.isfinite(float(value)):
        raise KnotError(
            f"{name} must be finite, got {value!r}", argument=name, rule="finite", value=value
        )
    try:
        return Fraction(str(value)) if isinstance(value, str) else Fraction(float(value))
    except ValueError:
        raise KnotError(
            f"{name} must be a number, got {value!r}", argument=name, rule="type", value=value
        ) from None


def _count(value: object, name: str, error: type[ParameterError] | type[DegreeError]) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral) or int(value) < 0:
        raise error(
            f"{name} must be a non-negative integer, got {value!r}",
            argument=name,
            rule="non_negative_integer",
            value=value,
        )
    return int(value)


def _closes_by_repeating(exact: tuple[Fraction, ...], points: object) -> bool:
    """Evenly spaced, distinct knots (periodic uniform) and a first point equal to the last."""
    try:
        rows = np.asarray(points, dtype=float)
    except (TypeError, ValueError):
        raise ControlPointError(
            "control_points must be an array of numbers",
            argument="control_points",
            rule="numbers",
            value=None,
        ) from None
    steps = {b - a for a, b in zip(exact[:-1], exact[1:])}
    if len(steps) != 1 or min(steps) <= 0 or rows.ndim == 0 or len(rows) < 3:
        return False
    return bool(np.array_equal(rows[0], rows[-1]))


def recognise(
    knots: Iterable[object],
    n_points: int,
    degree: int,
    *,
    control_points: Iterable[object] | None = None,
) -> Erratum | None:
    """The erratum of the notes that ``knots`` is, if it is the vector they misprint.

    A vector is recognised when it equals (exactly, as numbers) a vector the notes
    print by mistake, for that example's degree, with either the example's number of
    control points or the number these knots fit (``len(knots) - degree - 1``): a
    student typing the notes' vector may have the example's points, or as many as the
    misprinted vector allows.

    Parameters
    ----------
    knots : iterable of numbers
        Integers, floats, Fractions or decimal strings, as typed.
    n_points : int
        The number of control points of the curve they are for.
    degree : int
        The curve's degree (the notes' order ``k`` is ``degree + 1``).
    control_points : array_like, optional
        The curve's control points: periodic uniform knots on points whose first equals
        the last are the notes' "closed when first = last" (erratum E7).

    Returns
    -------
    Erratum or None
        The entry of :data:`ERRATA`, whose :meth:`Erratum.message` says what is wrong
        and gives the right vector; None for any other vector.

    Raises
    ------
    KnotError
        A knot that is not a finite number.
    ParameterError, DegreeError
        ``n_points`` or ``degree`` not a non-negative integer.

    Examples
    --------
    >>> [int(x) for x in recognise([0, 1, 2, 3, 4, 5, 6, 8], 4, 3).right]
    [0, 1, 2, 3, 4, 5, 6, 7]
    >>> recognise([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0], 4, 2) is None  # another degree
    True
    >>> square = [[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]
    >>> recognise(range(9), 5, 3, control_points=square).label
    'E7'
    """
    n = _count(n_points, "n_points", ParameterError)
    p = _count(degree, "degree", DegreeError)
    exact = tuple(_exact(v, i) for i, v in enumerate(knots))
    for e in ERRATA:
        if e.printed != exact or e.degree != p:
            continue
        if n in (e.n_points, len(exact) - p - 1):
            return e
    if control_points is not None and _closes_by_repeating(exact, control_points):
        return erratum("closed-curve")
    return None
