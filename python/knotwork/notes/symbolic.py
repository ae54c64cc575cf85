"""Exact piecewise polynomials of B-spline and Bezier curves.

Everything here is pure Python on :class:`fractions.Fraction`: the basis functions
``N_{i,p}`` of any knot vector by the Cox-de Boor recursion (the notes' (1.1) and
(1.2), with ``0/0 = 0``), piece by piece with the interval of each piece; the weight
polynomial of every control point on every span of a curve; the matrix form of the
uniform B-spline and of the Bezier curve of any degree. Every result renders as
plain text, Markdown and LaTeX, in degree notation (``N_{i,p}``, the default) or in
the notes' order notation (``N_{i,k}`` with ``k = degree + 1``).

Words of the lecture notes, and knotwork's names for them:

==============================================  ====================================
notes                                           knotwork ``kind``
==============================================  ====================================
non-periodic, open (uniform) knots, eq. (1.3)   ``"clamped"``
periodic, non-open (uniform) knots              ``"unclamped"``
closed periodic curve                           ``"closed"``
non-uniform knots                               no ``kind`` (any valid vector)
order ``k``                                     ``degree + 1``
``n + 1`` control points                        ``n_control``
==============================================  ====================================

Spans are half-open, ``[u_i, u_{i+1})``; the last non-empty span is closed on the
right so that the end of the domain evaluates. (The notes' (1.2) prints
``u_i <= u <= u_{i+1}``, which counts a knot in two spans: an erratum.)

Numbers
-------
Knots and parameters may be ``int``, :class:`~fractions.Fraction`,
:class:`~decimal.Decimal` or strings such as ``"0.25"`` or ``"1/3"``; all stay
exact. A ``float`` is accepted only when its exact binary value is the decimal it
prints as (``0.25``, ``1.0``, ``0.375``). ``0.1`` is refused, with an error naming
its exact value ``3602879701896397/36028797018963968``: reading it as ``1/10``
would compute with a number the caller never passed (a silent repair), and
keeping its binary value would print fractions nobody meant. Pass ``"0.1"``.

Examples
--------
>>> from knotwork.notes import symbolic
>>> for n in symbolic.basis_pieces([0, 0, 0, 1, 1, 1], 2):
...     print(n.to_text(notation="order"))
N_{0,3}(u) = (1 - u)^2   for 0 <= u <= 1
             0           otherwise
N_{1,3}(u) = 2u(1 - u)   for 0 <= u <= 1
             0           otherwise
N_{2,3}(u) = u^2   for 0 <= u <= 1
             0     otherwise
>>> print(symbolic.curve_pieces([0, 0, 1, 2, 3, 3], 1).to_text())
B-spline curve of degree p = 1, 4 control points p_0 .. p_3, knots (0, 0, 1, 2, 3, 3)
P(u) = (1 - u) p_0 + u p_1         for 0 <= u < 1
P(u) = (2 - u) p_1 + (u - 1) p_2   for 1 <= u < 2
P(u) = (3 - u) p_2 + (u - 2) p_3   for 2 <= u <= 3
"""

from __future__ import annotations

import bisect
import itertools
import math
import numbers
import re
from collections.abc import Callable, Iterable, Iterator, Sequence, Sized
from dataclasses import dataclass
from decimal import Decimal
from fractions import Fraction
from typing import Literal, Union, overload

from knotwork.errors import CurveError, DegreeError, DomainError, KnotError
from knotwork.knots import KnotVector
from knotwork.notes.errata import ERRATA as _ERRATA_LIST

# Beside __all__ (the API for readers of the notes), the public helpers the sibling
# courseware modules (explain, tour, check, and the CLI) share: as_exact, check_degree,
# check_count, check_notation, check_kind, check_sequence, Renderer, Latex, RENDERERS, basis_name,
# render_poly, ERRATA, ERRATUM_INPUTS, last_nonempty, exact_triangle, basis_from.
__all__ = [
    "BasisFunction",
    "BasisFunctions",
    "BasisMatrix",
    "CurvePiece",
    "CurvePieces",
    "Piece",
    "Polynomial",
    "basis_pieces",
    "bezier_matrix",
    "bezier_pieces",
    "check_knots",
    "curve_pieces",
    "knot_vector",
    "uniform_matrix",
]

#: What an exact input may be.
ExactLike = Union[int, Fraction, Decimal, str, float]
#: ``"degree"`` (``N_{i,p}``) or ``"order"`` (the notes' ``N_{i,k}``, ``k = p + 1``).
Notation = Literal["degree", "order"]
#: The notes' uniform knot vector types, in knotwork's words.
Kind = Literal["clamped", "unclamped", "closed"]

#: Size limits: exact arithmetic grows without bound, so each function states how far it
#: goes and refuses more at once (a typed error naming the argument) instead of hanging.
#: The most knots of one vector.
MAX_KNOTS = 1000
#: The most ``knots * (degree + 1)^2`` of exact pieces: the Cox-de Boor triangle costs
#: that many polynomial steps of ``degree`` Fractions each (1000 cubic knots, 16,000,
#: take about 2 s to compute and print).
MAX_PIECES_COST = 20_000
#: The highest degree of :func:`uniform_matrix`: its derivation costs O(p^4) exact
#: steps (degree 20 takes about 1.5 s, 30 about 12 s).
MAX_UNIFORM_MATRIX_DEGREE = 20
#: The highest degree of :func:`bezier_matrix` and :func:`bezier_pieces`: (p + 1)^2
#: binomial products of up to 2p bits (degree 200 takes about 0.2 s).
MAX_BEZIER_DEGREE = 200
#: The most bits of exact coefficients: ``2 (degree + 1)`` times the longest knot's bits
#: (numerator and denominator) bounds the coefficients of the pieces, and 12,000 bits
#: (about 3,600 digits) keeps every printed number under Python's 4,300-digit limit
#: for integer to text conversion.
MAX_EXACT_BITS = 12_000

_KINDS = ("clamped", "unclamped", "closed")
_NOTES_WORDS = {
    "open": "clamped",
    "non-periodic": "clamped",
    "nonperiodic": "clamped",
    "periodic": "unclamped",
    "non-open": "unclamped",
    "closed periodic": "closed",
    "periodic closed": "closed",
}


# --------------------------------------------------------------------------------------
# Exact numbers
# --------------------------------------------------------------------------------------


def _plain(q: Fraction) -> str:
    """``q`` for a message: an integer, a short exact decimal, or ``a/b``."""
    if q.denominator == 1:
        return str(q.numerator)
    den = q.denominator
    twos = fives = 0
    while den % 2 == 0:
        den //= 2
        twos += 1
    while den % 5 == 0:
        den //= 5
        fives += 1
    digits = max(twos, fives)
    if den == 1 and digits <= 12:
        scaled = abs(q.numerator) * (10**digits // q.denominator)
        whole, frac = divmod(scaled, 10**digits)
        sign = "-" if q < 0 else ""
        return f"{sign}{whole}.{frac:0{digits}d}".rstrip("0")
    return f"{q.numerator}/{q.denominator}"


def _vec(values: Iterable[Fraction]) -> str:
    return "(" + ", ".join(_plain(v) for v in values) + ")"


#: Exact text and Decimal inputs: a longer number, or a decimal exponent beyond this, would
#: take seconds or gigabytes to turn into a Fraction ("1e-999999999" is 10^999999999).
_MAX_TEXT = 1000
_MAX_EXPONENT = 1000
_EXPONENT = re.compile(r"[eE]\s*([+-]?\d+)")


def _short(text: str) -> str:
    return repr(text) if len(text) <= 40 else f"{text[:30]!r}... ({len(text)} characters)"


def as_exact(value: object, name: str = "value", error: type[CurveError] = CurveError) -> Fraction:
    """``value`` as an exact Fraction, or ``error`` naming ``name`` and the rule."""
    if isinstance(value, bool):
        raise error(
            f"{name} must be a number, got the bool {value!r}",
            argument=name,
            rule="type",
            value=value,
        )
    if isinstance(value, Fraction):
        return value
    if isinstance(value, numbers.Integral):
        return Fraction(int(value))
    if isinstance(value, str):
        exponent = _EXPONENT.search(value)
        if len(value) > _MAX_TEXT or (exponent and abs(int(exponent.group(1))) > _MAX_EXPONENT):
            raise error(
                f"{name} must be a number of at most {_MAX_TEXT} characters with a decimal "
                f"exponent of at most {_MAX_EXPONENT}, got {_short(value)}",
                argument=name,
                rule="size_limit",
                value=_short(value),
            )
        try:
            return Fraction(value.strip())
        except (ValueError, ZeroDivisionError):
            raise error(
                f"{name} must be a number such as '0.25' or '1/3', got {value!r}",
                argument=name,
                rule="exact_number",
                value=value,
            ) from None
    if isinstance(value, Decimal):
        if not value.is_finite():
            raise error(
                f"{name} must be finite, got {value}",
                argument=name,
                rule="finite",
                value=str(value),
            )
        if abs(value.adjusted()) > _MAX_EXPONENT:
            raise error(
                f"{name} must have a decimal exponent of at most {_MAX_EXPONENT}, got {value:.6e}",
                argument=name,
                rule="size_limit",
                value=str(value),
            )
        return Fraction(value)
    if isinstance(value, numbers.Rational):
        return Fraction(int(value.numerator), int(value.denominator))
    if isinstance(value, numbers.Real):
        f = float(value)
        if not math.isfinite(f):
            raise error(f"{name} must be finite, got {f!r}", argument=name, rule="finite", value=f)
        binary = Fraction(f)
        decimal = Fraction(repr(f))
        if binary != decimal:
            raise error(
                f"{name} = {f!r} is a float whose exact value is {binary}, not "
                f"{_plain(decimal)}; pass the string '{f!r}' (or "
                f"Fraction({decimal.numerator}, {decimal.denominator})) for exact "
                "arithmetic",
                argument=name,
                rule="exact_float",
                value=f,
            )
        return binary
    raise error(
        f"{name} must be a number, got {type(value).__name__} {value!r}",
        argument=name,
        rule="type",
        value=type(value).__name__,
    )


def _integral(value: object, argument: str, what: str) -> int:
    """``value`` as an int, or a `DegreeError` (rule ``type``) saying that ``argument``
    must be a ``what`` integer: a bool or a float is refused, never rounded."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise DegreeError(
            f"{argument} must be a {what} integer, got {value!r}",
            argument=argument,
            rule="type",
            value=repr(value),
        )
    return int(value)


def check_sequence(
    value: object, argument: str, what: str, error: type[CurveError]
) -> Iterable[object]:
    """``value``, refused unless it is an iterable other than a string: ``error`` (rule
    ``type``) saying that ``argument`` must be a sequence of ``what``."""
    if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
        raise error(
            f"{argument} must be a sequence of {what}, got {value!r}",
            argument=argument,
            rule="type",
            value=type(value).__name__,
        )
    return value


def check_degree(degree: object, limit: int | None = None, why: str = "") -> int:
    """``degree`` as an int, or a `DegreeError`: not an integer, negative, or over ``limit``."""
    degree = _integral(degree, "degree", "non-negative")
    if int(degree) < 0:
        raise DegreeError(
            f"degree must be a non-negative integer, got {int(degree)}",
            argument="degree",
            rule="non_negative",
            value=int(degree),
        )
    if limit is not None and int(degree) > limit:
        raise DegreeError(
            f"degree must be at most {limit} ({why}), got {int(degree)}",
            argument="degree",
            rule="size_limit",
            value=int(degree),
        )
    return int(degree)


def _approx(q: Fraction) -> float:
    """``q`` as the nearest float, infinite where it is beyond float64's range."""
    try:
        return float(q)
    except OverflowError:
        return math.copysign(math.inf, q)


def _check_knot_count(count: int) -> None:
    if count > MAX_KNOTS:
        raise KnotError(
            f"knots must number at most {MAX_KNOTS} for exact arithmetic, got {count}",
            argument="knots",
            rule="size_limit",
            value=count,
        )


def _check_exact_size(kv: Sequence[Fraction], degree: int) -> None:
    """Refuses knots whose exact pieces would have coefficients too long to print."""
    if not kv:
        return
    bits = [q.numerator.bit_length() + q.denominator.bit_length() for q in kv]
    i = max(range(len(kv)), key=bits.__getitem__)
    if 2 * (degree + 1) * bits[i] > MAX_EXACT_BITS:
        shown = f"{_approx(kv[i]):.6g}"
        raise KnotError(
            f"knots must be short enough exact numbers for degree {degree}: 2 (degree + 1) "
            f"x the bits of the longest knot must be at most {MAX_EXACT_BITS} (the exact "
            f"coefficients would pass Python's 4300-digit limit), got knots[{i}] = {shown} "
            f"of {bits[i]} bits: 2 x {degree + 1} x {bits[i]} = {2 * (degree + 1) * bits[i]}",
            argument="knots",
            rule="size_limit",
            value=_approx(kv[i]),
        )


def check_count(n_control: object, degree: int) -> int:
    """``n_control`` as an int, or a `DegreeError` unless it is at least ``degree + 1``."""
    n = _integral(n_control, "n_control", "positive")
    if n < degree + 1:
        raise DegreeError(
            f"degree {degree} needs at least degree + 1 = {degree + 1} control "
            f"points (the notes: the order k = {degree + 1} cannot exceed the "
            f"number of control points n + 1), got n_control = {n}",
            argument="n_control",
            rule="enough_control_points",
            value=n,
        )
    return n


def check_notation(notation: object) -> Notation:
    """``notation`` as a `Notation`, or a `CurveError` unless ``"degree"`` or ``"order"``."""
    if notation == "degree":
        return "degree"
    if notation == "order":
        return "order"
    raise CurveError(
        f"notation must be 'degree' or 'order', got {notation!r}",
        argument="notation",
        rule="one_of",
        value=repr(notation),
    )


def check_kind(kind: object) -> Kind:
    """``kind`` as a `Kind`, or a `CurveError` unless one of the notes' three types."""
    if kind == "clamped":
        return "clamped"
    if kind == "unclamped":
        return "unclamped"
    if kind == "closed":
        return "closed"
    if isinstance(kind, str) and kind.strip().lower() in _NOTES_WORDS:
        word = _NOTES_WORDS[kind.strip().lower()]
        raise KnotError(
            f"kind must be one of 'clamped', 'unclamped', 'closed': {kind!r} is the "
            f"notes' word for kind={word!r}",
            argument="kind",
            rule="one_of",
            value=kind,
        )
    raise KnotError(
        f"kind must be one of 'clamped', 'unclamped', 'closed', got {kind!r}",
        argument="kind",
        rule="one_of",
        value=repr(kind),
    )


# --------------------------------------------------------------------------------------
# Renderers: one small class per output format
# --------------------------------------------------------------------------------------


class Renderer:
    """Plain text; the base of every renderer (`Latex`, the Markdown one): how the
    courseware writes numbers, subscripts, paragraphs and displays in one format."""

    fmt = "text"
    le = "<="
    times = " * "
    dots = ".."
    quad = "   "

    #: What follows a fractional coefficient in front of a product.
    coef_gap = " "
    #: What separates a weight from the control point it multiplies.
    product_gap = " "

    def num(self, q: Fraction) -> str:
        if q.denominator == 1:
            return str(q.numerator)
        sign = "-" if q < 0 else ""
        return sign + self.frac(str(abs(q.numerator)), str(q.denominator))

    def pnum(self, q: Fraction) -> str:
        """``num`` in parentheses when negative, for ``u - (-1)``."""
        return f"({self.num(q)})" if q < 0 else self.num(q)

    def coef(self, q: Fraction) -> str:
        """``q`` written in front of a product."""
        if q == 1:
            return ""
        if q == -1:
            return "-"
        if q.denominator == 1:
            return str(q.numerator)
        return self.num(q) + self.coef_gap

    def pow(self, base: str, e: int) -> str:
        return base if e == 1 else f"{base}^{e}"

    def sub(self, name: str, *index: object) -> str:
        idx = ",".join(str(i) for i in index)
        return f"{name}_{idx}" if len(idx) == 1 else f"{name}_{{{idx}}}"

    def sup(self, base: str, e: object) -> str:
        return f"{base}^{e}" if len(str(e)) == 1 else f"{base}^{{{e}}}"

    def frac(self, a: str, b: str) -> str:
        def wrap(s: str) -> str:
            return f"({s})" if any(c in s for c in " +-/") else s

        return f"{wrap(a)}/{wrap(b)}"

    def cond(self, a: Fraction, b: Fraction, closed: bool) -> str:
        right = self.le if closed else "<"
        return f"{self.num(a)} {self.le} u {right} {self.num(b)}"

    def interval(self, a: Fraction, b: Fraction, closed: bool) -> str:
        return f"[{self.num(a)}, {self.num(b)}{']' if closed else ')'}"

    def vec(self, values: Iterable[str]) -> str:
        return "(" + ", ".join(values) + ")"

    def mtext(self, s: str) -> str:
        return s

    def math(self, s: str) -> str:
        return s

    # blocks ---------------------------------------------------------------------------
    def heading(self, s: str) -> str:
        return f"{s}\n{'=' * len(s)}"

    def subheading(self, s: str) -> str:
        return f"{s}\n{'-' * len(s)}"

    def para(self, s: str) -> str:
        return s

    def items(self, lines: Sequence[str]) -> str:
        return "\n".join(f"- {s}" for s in lines)

    def display(self, rows: Sequence[tuple[str, str]]) -> str:
        """Aligned equations: each row ``(lhs, rhs)`` reads ``lhs = rhs``."""
        width = max(len(lhs) for lhs, _ in rows)
        return "\n".join(f"    {lhs:>{width}} = {rhs}".rstrip() for lhs, rhs in rows)

    def cases(self, lhs: str, rows: Sequence[tuple[str, str]]) -> str:
        width = max(len(expr) for expr, _ in rows)
        pad = " " * (len(lhs) + 3)
        lines = []
        for j, (expr, cond) in enumerate(rows):
            head = f"{lhs} = " if j == 0 else pad
            lines.append(f"{head}{expr:<{width}}   {cond}".rstrip())
        return "\n".join(lines)

    def matrix(self, rows: Sequence[Sequence[str]]) -> str:
        width = max(len(x) for row in rows for x in row)
        return "\n".join("[ " + " ".join(f"{x:>{width}}" for x in row) + " ]" for row in rows)

    def join(self, blocks: Iterable[str]) -> str:
        return "\n\n".join(b for b in blocks if b)

    def for_cond(self, cond: str) -> str:
        return f"for {cond}"

    def otherwise(self) -> str:
        return "otherwise"


class Latex(Renderer):
    """A LaTeX fragment (amsmath) to paste into a document."""

    fmt = "latex"
    le = r"\le"
    times = r" \cdot "
    dots = r"\dots"
    quad = r"\quad "
    coef_gap = ""
    product_gap = r"\,"

    def pow(self, base: str, e: int) -> str:
        return base if e == 1 else f"{base}^{{{e}}}"

    def sub(self, name: str, *index: object) -> str:
        return f"{name}_{{{','.join(str(i) for i in index)}}}"

    def sup(self, base: str, e: object) -> str:
        return f"{base}^{{{e}}}"

    def frac(self, a: str, b: str) -> str:
        return rf"\frac{{{a}}}{{{b}}}"

    def interval(self, a: Fraction, b: Fraction, closed: bool) -> str:
        return rf"[{self.num(a)}, {self.num(b)}{']' if closed else ')'}"

    def vec(self, values: Iterable[str]) -> str:
        return r"\left(" + ", ".join(values) + r"\right)"

    def mtext(self, s: str) -> str:
        return rf"\text{{{s}}}"

    def math(self, s: str) -> str:
        return f"${s}$"

    def heading(self, s: str) -> str:
        return rf"\subsection*{{{s}}}"

    def subheading(self, s: str) -> str:
        return rf"\subsubsection*{{{s}}}"

    def items(self, lines: Sequence[str]) -> str:
        body = "\n".join(rf"  \item {s}" for s in lines)
        return f"\\begin{{itemize}}\n{body}\n\\end{{itemize}}"

    def _aligned(self, rows: Sequence[tuple[str, str]]) -> str:
        return " \\\\\n".join(f"  {lhs} &= {rhs}" for lhs, rhs in rows)

    def display(self, rows: Sequence[tuple[str, str]]) -> str:
        return f"\\begin{{align*}}\n{self._aligned(rows)}\n\\end{{align*}}"

    def _cases(self, lhs: str, rows: Sequence[tuple[str, str]]) -> str:
        body = r" \\ ".join(f"{expr} & {cond}" for expr, cond in rows)
        return rf"{lhs} = \begin{{cases}} {body} \end{{cases}}"

    def cases(self, lhs: str, rows: Sequence[tuple[str, str]]) -> str:
        return f"\\[\n{self._cases(lhs, rows)}\n\\]"

    def _matrix(self, rows: Sequence[Sequence[str]]) -> str:
        body = r" \\ ".join(" & ".join(row) for row in rows)
        return rf"\begin{{pmatrix}} {body} \end{{pmatrix}}"

    def matrix(self, rows: Sequence[Sequence[str]]) -> str:
        return self._matrix(rows)

    def for_cond(self, cond: str) -> str:
        return cond

    def otherwise(self) -> str:
        return r"\text{otherwise}"


class _Markdown(Latex):
    """Markdown with ``$...$`` / ``$$...$$`` math (GitHub, Jupyter, MkDocs)."""

    fmt = "markdown"

    def heading(self, s: str) -> str:
        return f"### {s}"

    def subheading(self, s: str) -> str:
        return f"#### {s}"

    def items(self, lines: Sequence[str]) -> str:
        return "\n".join(f"- {s}" for s in lines)

    def display(self, rows: Sequence[tuple[str, str]]) -> str:
        return f"$$\n\\begin{{aligned}}\n{self._aligned(rows)}\n\\end{{aligned}}\n$$"

    def cases(self, lhs: str, rows: Sequence[tuple[str, str]]) -> str:
        return f"$$\n{self._cases(lhs, rows)}\n$$"


#: The renderers by format name: ``"text"``, ``"markdown"``, ``"latex"``.
RENDERERS: dict[str, Renderer] = {
    "text": Renderer(),
    "markdown": _Markdown(),
    "latex": Latex(),
}


class _Renderable:
    """``to_text``, ``to_markdown``, ``to_latex`` and ``str`` from one ``_render``."""

    def _render(self, r: Renderer, notation: Notation) -> str:  # pragma: no cover
        raise NotImplementedError

    def to_text(self, notation: Notation = "degree") -> str:
        """Plain text; ``notation="order"`` writes the notes' ``N_{i,k}``."""
        return self._render(RENDERERS["text"], check_notation(notation))

    def to_markdown(self, notation: Notation = "degree") -> str:
        """Markdown with ``$...$`` math; ``notation`` as in :meth:`to_text`."""
        return self._render(RENDERERS["markdown"], check_notation(notation))

    def to_latex(self, notation: Notation = "degree") -> str:
        """A LaTeX (amsmath) fragment; ``notation`` as in :meth:`to_text`."""
        return self._render(RENDERERS["latex"], check_notation(notation))

    def __str__(self) -> str:
        return self.to_text()


def basis_name(r: Renderer, i: object, degree: int, notation: Notation) -> str:
    """The name ``N_{i,p}`` (or ``N_{i,k}`` in the order notation) in ``r``'s markup."""
    return r.sub("N", i, degree + 1 if notation == "order" else degree)


def _degree_words(degree: int, notation: Notation) -> str:
    if notation == "order":
        return f"order k = {degree + 1} (degree {degree})"
    return f"degree p = {degree}"


# --------------------------------------------------------------------------------------
# Polynomials
# --------------------------------------------------------------------------------------


class Polynomial(_Renderable):
    """An exact polynomial ``c0 + c1 u + c2 u^2 + ...`` in the curve parameter ``u``.

    Parameters
    ----------
    coefficients : sequence of exact numbers
        ``c0, c1, ...`` (ascending powers). Trailing zeros are dropped, so the zero
        polynomial has ``coefficients == ()`` and ``degree == -1``.

    Examples
    --------
    >>> p = Polynomial((1, -2, 1))
    >>> print(p)
    u^2 - 2u + 1
    >>> print(p.to_text(roots=[0, 1], interval=(0, 1)))
    (1 - u)^2
    >>> p("1/4")
    Fraction(9, 16)
    """

    __slots__ = ("_coefficients",)
    _coefficients: tuple[Fraction, ...]

    def __init__(self, coefficients: Iterable[ExactLike] = ()) -> None:
        cs = [as_exact(c, "coefficient") for c in coefficients]
        while cs and cs[-1] == 0:
            cs.pop()
        object.__setattr__(self, "_coefficients", tuple(cs))

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("Polynomial is immutable")

    def __reduce__(self) -> tuple[object, ...]:
        return (Polynomial, (self._coefficients,))

    @property
    def coefficients(self) -> tuple[Fraction, ...]:
        """``c0, c1, ...`` as Fractions, without trailing zeros."""
        return self._coefficients

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Polynomial):
            return NotImplemented
        return self._coefficients == other._coefficients

    def __hash__(self) -> int:
        return hash(("Polynomial", self._coefficients))

    def __repr__(self) -> str:
        return f"Polynomial({self._coefficients!r})"

    @property
    def degree(self) -> int:
        """The degree; ``-1`` for the zero polynomial."""
        return len(self.coefficients) - 1

    def is_zero(self) -> bool:
        """Whether this is the zero polynomial."""
        return not self.coefficients

    @overload
    def __call__(self, u: float) -> float: ...
    @overload
    def __call__(self, u: int | Fraction | Decimal | str) -> Fraction: ...
    def __call__(self, u: ExactLike) -> Fraction | float:
        """The value at ``u``: exact for exact ``u``, a float for a float ``u``."""
        if isinstance(u, float):
            acc = 0.0
            for c in reversed(self.coefficients):
                acc = acc * u + float(c)
            return acc
        x = as_exact(u, "u")
        exact = Fraction(0)
        for c in reversed(self.coefficients):
            exact = exact * x + c
        return exact

    def __add__(self, other: Polynomial | int | Fraction) -> Polynomial:
        b = other.coefficients if isinstance(other, Polynomial) else (Fraction(other),)
        a = self.coefficients
        n = max(len(a), len(b))
        return Polynomial(
            tuple((a[j] if j < len(a) else 0) + (b[j] if j < len(b) else 0) for j in range(n))
        )

    __radd__ = __add__

    def __neg__(self) -> Polynomial:
        return Polynomial(tuple(-c for c in self.coefficients))

    def __sub__(self, other: Polynomial | int | Fraction) -> Polynomial:
        return self + (-other)

    def __rsub__(self, other: int | Fraction) -> Polynomial:
        return (-self) + other

    def __mul__(self, other: Polynomial | int | Fraction) -> Polynomial:
        if not isinstance(other, Polynomial):
            return Polynomial(tuple(c * other for c in self.coefficients))
        a, b = self.coefficients, other.coefficients
        if not a or not b:
            return Polynomial(())
        out = [Fraction(0)] * (len(a) + len(b) - 1)
        for i, x in enumerate(a):
            for j, y in enumerate(b):
                out[i + j] += x * y
        return Polynomial(tuple(out))

    __rmul__ = __mul__

    def derivative(self, order: int = 1) -> Polynomial:
        """The ``order``-th derivative with respect to ``u``."""
        cs = list(self.coefficients)
        for _ in range(order):
            cs = [j * c for j, c in enumerate(cs)][1:]
        return Polynomial(tuple(cs))

    def antiderivative(self) -> Polynomial:
        """The antiderivative that vanishes at ``u = 0``: ``c0 u + c1 u^2 / 2 + ...``.

        Examples
        --------
        >>> print(Polynomial((1, -2, 1)).antiderivative())   # int (1 - u)^2
        1/3 (u^3 - 3u^2 + 3u)
        """
        return Polynomial((0, *(c / (j + 1) for j, c in enumerate(self.coefficients))))

    def integral(self, a: ExactLike, b: ExactLike) -> Fraction:
        """``int_a^b`` of the polynomial, exactly.

        Examples
        --------
        >>> Polynomial((0, 2, 2)).integral(0, 1)   # int_0^1 2u + 2u^2
        Fraction(5, 3)
        """
        f = self.antiderivative()
        return f(as_exact(b, "b")) - f(as_exact(a, "a"))

    def shifted(self, a: ExactLike) -> Polynomial:
        """The polynomial ``t -> self(t + a)`` (a change of parameter ``u = t + a``).

        Examples
        --------
        >>> Polynomial((0, 0, 1)).shifted(1).coefficients  # (t + 1)^2
        (Fraction(1, 1), Fraction(2, 1), Fraction(1, 1))
        """
        shift = Polynomial((as_exact(a, "a"), 1))
        out = Polynomial(())
        for c in reversed(self.coefficients):
            out = out * shift + c
        return out

    def rational_roots(self) -> tuple[tuple[Fraction, int], ...]:
        """The rational roots with their multiplicities, increasing, exactly.

        By the rational root theorem on the integer multiple of the polynomial: every
        rational root ``a/b`` in lowest terms has ``a`` dividing the lowest and ``b``
        the highest non-zero coefficient; each is divided out as often as it divides.
        Roots that are not rational (``u^2 - 2``) are not listed. Refused for the zero
        polynomial (every number is a root) and for coefficients whose divisors are
        too many to try (more than 10^6 candidates).

        Examples
        --------
        >>> Polynomial((1, -4, 4)).rational_roots()           # (1 - 2u)^2
        ((Fraction(1, 2), 2),)
        >>> Polynomial((0, 0, -3, 1)).rational_roots()        # u^2 (u - 3)
        ((Fraction(0, 1), 2), (Fraction(3, 1), 1))
        """
        if self.is_zero():
            raise CurveError(
                "the zero polynomial has every number as a root",
                argument="polynomial",
                rule="finitely_many",
                value=None,
            )
        cs = list(self.coefficients)
        found: list[tuple[Fraction, int]] = []
        zeros = next(i for i, c in enumerate(cs) if c != 0)
        if zeros:
            found.append((Fraction(0), zeros))
        rest = Polynomial(cs[zeros:])
        scale = math.lcm(*(c.denominator for c in rest.coefficients))
        ints = [int(c * scale) for c in rest.coefficients]
        candidates = sorted(
            {
                Fraction(sign * a, b)
                for a in _divisors(abs(ints[0]))
                for b in _divisors(abs(ints[-1]))
                for sign in (1, -1)
            }
        )
        for r in candidates:
            rest, count = rest.divide_out(r)
            if count:
                found.append((r, count))
        return tuple(sorted(found))

    def divide_out(self, root: Fraction) -> tuple[Polynomial, int]:
        """``(q, m)``: ``self = (u - root)^m q`` with ``m`` as large as it goes (a
        constant ``q`` ends it), by repeated exact division."""
        q, m = self, 0
        while q.degree >= 1:
            quotient, remainder = q._divide_linear(root)
            if remainder != 0:
                break
            q, m = quotient, m + 1
        return q, m

    def _divide_linear(self, root: Fraction) -> tuple[Polynomial, Fraction]:
        """Synthetic division by ``u - root``: ``(quotient, remainder)``."""
        cs = self.coefficients
        if not cs:
            return Polynomial(()), Fraction(0)
        q = [Fraction(0)] * (len(cs) - 1)
        acc = cs[-1]
        for j in range(len(cs) - 2, -1, -1):
            q[j] = acc
            acc = cs[j] + acc * root
        return Polynomial(tuple(q)), acc

    # rendering -----------------------------------------------------------------------
    def _render(self, r: Renderer, notation: Notation) -> str:
        return render_poly(self, r)

    def to_text(
        self,
        notation: Notation = "degree",
        *,
        roots: Iterable[ExactLike] = (),
        interval: tuple[ExactLike, ExactLike] | None = None,
    ) -> str:
        """Plain text, factored over the candidate ``roots`` where it factors.

        Linear factors are written positive on ``interval`` (``(1 - u)`` on
        ``[0, 1]``, as the notes write them). ``notation`` is accepted for symmetry
        with the other results and changes nothing here.
        """
        return self._format(RENDERERS["text"], notation, roots, interval)

    def to_markdown(
        self,
        notation: Notation = "degree",
        *,
        roots: Iterable[ExactLike] = (),
        interval: tuple[ExactLike, ExactLike] | None = None,
    ) -> str:
        """Markdown (``$...$``); arguments as in :meth:`to_text`."""
        return "$" + self._format(RENDERERS["markdown"], notation, roots, interval) + "$"

    def to_latex(
        self,
        notation: Notation = "degree",
        *,
        roots: Iterable[ExactLike] = (),
        interval: tuple[ExactLike, ExactLike] | None = None,
    ) -> str:
        """LaTeX math (no ``$``); arguments as in :meth:`to_text`."""
        return self._format(RENDERERS["latex"], notation, roots, interval)

    def _format(
        self,
        r: Renderer,
        notation: Notation,
        roots: Iterable[ExactLike],
        interval: tuple[ExactLike, ExactLike] | None,
    ) -> str:
        check_notation(notation)
        rs = tuple(as_exact(x, "roots") for x in roots)
        iv = None if interval is None else (as_exact(interval[0]), as_exact(interval[1]))
        return render_poly(self, r, rs, iv)


def _divisors(n: int, limit: int = 1_000_000) -> list[int]:
    """The positive divisors of ``n >= 1`` by trial division up to ``sqrt(n)``;
    :class:`CurveError` if that takes more than ``limit`` trials."""
    root = math.isqrt(n)
    if root > limit:
        raise CurveError(
            f"the coefficients are too large for the rational root theorem: {n} has "
            f"divisors up to {root} to try (limit {limit})",
            argument="polynomial",
            rule="size_limit",
            value=n,
        )
    small = [d for d in range(1, root + 1) if n % d == 0]
    return sorted({*small, *(n // d for d in small)})


def _linear_factor(r: Renderer, root: Fraction, right: bool) -> str:
    """``(u - root)``, or ``(root - u)`` when ``right``; ``u`` for ``u - 0``."""
    if right:
        return f"({r.num(root)} - u)" if root != 0 else "(-u)"
    if root == 0:
        return "u"
    if root > 0:
        return f"(u - {r.num(root)})"
    return f"(u + {r.num(-root)})"


def _expanded(poly: Polynomial, r: Renderer) -> tuple[str, bool]:
    """An integer polynomial written out; ``(text, is_single_term)``."""
    cs = poly.coefficients
    terms = [(j, c) for j, c in enumerate(cs) if c != 0]
    if len(terms) == 2 and terms[0][0] == 0 and terms[1][0] == 1 and terms[1][1] < 0:
        order = terms  # the notes' "1 - u", "4 - 3u": constant first
    else:
        order = list(reversed(terms))
    out = []
    for n, (j, c) in enumerate(order):
        mag = abs(c)
        mono = "" if j == 0 else r.pow("u", j)
        body = r.num(mag) if j == 0 else ("" if mag == 1 else r.num(mag)) + mono
        if n == 0:
            out.append(("-" if c < 0 else "") + body)
        else:
            out.append((" - " if c < 0 else " + ") + body)
    return "".join(out), len(terms) == 1


def _near(
    roots: Sequence[Fraction], interval: tuple[Fraction, Fraction], degree: int
) -> Sequence[Fraction]:
    """The candidate roots of a piece on ``interval``: the distinct knots (sorted
    ``roots``) up to ``degree + 1`` away on either side, which hold the support of
    every function acting there. Trying every knot of the vector made printing a
    curve quadratic in its knots (400 knots: 12 s)."""
    lo = bisect.bisect_left(roots, interval[0])
    hi = bisect.bisect_right(roots, interval[1])
    return roots[max(lo - degree - 1, 0) : hi + degree + 1]


def render_poly(
    poly: Polynomial,
    r: Renderer,
    roots: Sequence[Fraction] = (),
    interval: tuple[Fraction, Fraction] | None = None,
    standalone: bool = True,
) -> str:
    """``poly`` factored over ``roots`` (written positive on ``interval``)."""
    if poly.is_zero():
        return "0"
    if poly.degree == 0:
        return r.num(poly.coefficients[0])
    q = poly
    found: list[tuple[Fraction, int]] = []
    for root in sorted(set(roots)):
        q, mult = q.divide_out(root)
        if mult:
            found.append((root, mult))
    sign = 1
    left: list[tuple[Fraction, int]] = []
    right: list[tuple[Fraction, int]] = []
    for root, mult in found:
        if interval is not None and root >= interval[1] and root > interval[0]:
            right.append((root, mult))
            sign *= (-1) ** mult
        else:
            left.append((root, mult))
    q = q * sign
    prim: Polynomial | None
    if q.degree == 0:
        c, prim = q.coefficients[0], None
    else:
        den = math.lcm(*(x.denominator for x in q.coefficients))
        ints = [int(x * den) for x in q.coefficients]
        c = Fraction(math.gcd(*ints), den)
        prim = q * (1 / c)  # c > 0: a sign stays inside, as the notes write it
    factors: list[tuple[str, bool]] = []  # (text, parenthesised binomial of power 1)
    for root, mult in left:
        f = _linear_factor(r, root, False)
        factors.append((r.pow(f, mult), mult == 1 and f.startswith("(")))
    if prim is not None:
        text, single = _expanded(prim, r)
        factors.append((text if single else f"({text})", not single))
    for root, mult in right:
        f = _linear_factor(r, root, True)
        factors.append((r.pow(f, mult), mult == 1))
    if standalone and c == 1 and len(factors) == 1 and factors[0][1]:
        return factors[0][0][1:-1]
    return r.coef(c) + "".join(f for f, _ in factors)


# --------------------------------------------------------------------------------------
# Pieces, basis functions, curves
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Piece:
    """One polynomial piece of a basis function, on one non-empty knot span.

    Attributes
    ----------
    interval : tuple of Fraction
        ``(a, b)``: the span ``[a, b)``, or ``[a, b]`` when ``closed``.
    coefficients : tuple of Fraction
        ``c0, c1, ...`` of ``c0 + c1 u + c2 u^2 + ...`` in the global parameter ``u``.
    span : int
        The knot span index ``j``: ``knots[j] = a < b = knots[j + 1]``.
    closed : bool
        Whether the interval is closed on the right (the last non-empty span).
    """

    interval: tuple[Fraction, Fraction]
    coefficients: tuple[Fraction, ...]
    span: int
    closed: bool = False

    @property
    def polynomial(self) -> Polynomial:
        """The piece as a :class:`Polynomial`."""
        return Polynomial(self.coefficients)

    def contains(self, u: ExactLike) -> bool:
        """Whether ``u`` lies in this piece's (half-open or closed) interval."""
        x = as_exact(u, "u")
        a, b = self.interval
        return a <= x < b or (self.closed and x == b)

    def __call__(self, u: ExactLike) -> Fraction:
        """The piece's polynomial at ``u`` (exact; wherever ``u`` lies)."""
        return self.polynomial(as_exact(u, "u"))


@dataclass(frozen=True)
class BasisFunction(_Renderable):
    """One B-spline basis function ``N_{i,p}``, as exact polynomial pieces.

    Attributes
    ----------
    index : int
        ``i``.
    degree : int
        ``p`` (the notes' order is ``k = p + 1``).
    pieces : tuple of Piece
        One piece per non-empty knot span of the support ``[u_i, u_{i+p+1}]``,
        left to right.
    knots : tuple of Fraction
        The whole knot vector.
    """

    index: int
    degree: int
    pieces: tuple[Piece, ...]
    knots: tuple[Fraction, ...]

    @property
    def support(self) -> tuple[Fraction, Fraction]:
        """``(u_i, u_{i+p+1})``: outside it the function is zero."""
        return self.knots[self.index], self.knots[self.index + self.degree + 1]

    def __call__(self, u: ExactLike) -> Fraction:
        """The exact value at ``u`` (half-open spans, last non-empty span closed).

        Raises :class:`~knotwork.errors.DomainError` outside ``[u_0, u_m]``.
        """
        x = as_exact(u, "u")
        if not self.knots[0] <= x <= self.knots[-1]:
            raise DomainError(
                f"u must lie in the knot range [{_plain(self.knots[0])}, "
                f"{_plain(self.knots[-1])}], got {_plain(x)}",
                argument="u",
                rule="in_domain",
                value=_approx(x),
            )
        for piece in self.pieces:
            if piece.contains(x):
                return piece(x)
        return Fraction(0)

    def integral(self) -> Fraction:
        """``int N_{i,p}``: the exact integrals of the pieces, summed.

        It equals ``(u_{i+p+1} - u_i) / (p + 1)`` (de Boor, *A Practical Guide to
        Splines*, ch. X), the weight of ``c_i`` in the antiderivative of a spline.

        Examples
        --------
        >>> [f.integral() for f in basis_pieces([0, 0, 1, 2, 3, 3], 1)]
        [Fraction(1, 2), Fraction(1, 1), Fraction(1, 1), Fraction(1, 2)]
        """
        return sum((pc.polynomial.integral(*pc.interval) for pc in self.pieces), start=Fraction(0))

    def _render(self, r: Renderer, notation: Notation) -> str:
        roots = sorted(set(self.knots))
        rows = [
            (
                render_poly(pc.polynomial, r, _near(roots, pc.interval, self.degree), pc.interval),
                r.for_cond(r.cond(pc.interval[0], pc.interval[1], pc.closed)),
            )
            for pc in self.pieces
        ]
        rows.append(("0", r.otherwise()))
        lhs = basis_name(r, self.index, self.degree, notation) + "(u)"
        if r.fmt == "text":
            return r.cases(lhs, rows)
        assert isinstance(r, Latex)
        return r._cases(lhs, rows) if r.fmt == "latex" else r.cases(lhs, rows)


class BasisFunctions(_Renderable, tuple[BasisFunction, ...]):
    """The basis functions ``N_{0,p} .. N_{n,p}`` of a knot vector: a tuple that renders
    (``to_text``, ``to_markdown``, ``to_latex``, ``str``).

    Attributes
    ----------
    knots : tuple of Fraction
    degree : int
    """

    knots: tuple[Fraction, ...]
    degree: int

    def __new__(
        cls, functions: Iterable[BasisFunction], knots: tuple[Fraction, ...], degree: int
    ) -> BasisFunctions:
        self = super().__new__(cls, functions)
        self.knots = knots
        self.degree = degree
        return self

    def __repr__(self) -> str:
        return f"BasisFunctions({list(self)!r})"

    def __reduce__(self) -> tuple[object, ...]:
        return (BasisFunctions, (tuple(self), self.knots, self.degree))

    def _render(self, r: Renderer, notation: Notation) -> str:
        head = (
            f"B-spline basis functions of {_degree_words(self.degree, notation)}, "
            f"knots {_vec(self.knots)}"
        )
        blocks = [r.para(head)]
        for f in self:
            body = f._render(r, notation)
            blocks.append(f"\\[\n{body}\n\\]" if r.fmt == "latex" else body)
        return r.join(blocks)


@dataclass(frozen=True)
class CurvePiece:
    """A curve on one knot span: the weight polynomial of each control point.

    Attributes
    ----------
    interval : tuple of Fraction
        ``(a, b)``, half-open ``[a, b)`` unless ``closed``.
    span : int
        The knot span index ``j`` with ``knots[j] = a``.
    weights : tuple of Polynomial
        ``weights[i]`` multiplies control point ``p_i``; zero for points that do
        not act on this span.
    closed : bool
        Whether the interval is closed on the right (the end of the domain).
    """

    interval: tuple[Fraction, Fraction]
    span: int
    weights: tuple[Polynomial, ...]
    closed: bool = False

    @property
    def active(self) -> tuple[int, ...]:
        """Indices of the control points with a non-zero weight on this span."""
        return tuple(i for i, w in enumerate(self.weights) if not w.is_zero())


@dataclass(frozen=True)
class CurvePieces(_Renderable):
    """A curve as exact pieces: ``P(u) = sum_i w_i(u) p_i`` on each span.

    Attributes
    ----------
    degree : int
    n_control : int
        The number of control points ``p_0 .. p_{n_control - 1}``.
    knots : tuple of Fraction
    pieces : tuple of CurvePiece
        The non-empty spans of the domain, left to right.
    kind : str
        ``"bspline"``, ``"closed"`` (weights of the wrapped copies summed, so that
        they refer to the distinct points) or ``"bezier"`` (Bernstein form).
    """

    degree: int
    n_control: int
    knots: tuple[Fraction, ...]
    pieces: tuple[CurvePiece, ...]
    kind: str = "bspline"

    def __len__(self) -> int:
        return len(self.pieces)

    def __iter__(self) -> Iterator[CurvePiece]:
        return iter(self.pieces)

    def __getitem__(self, j: int) -> CurvePiece:
        return self.pieces[j]

    @property
    def domain(self) -> tuple[Fraction, Fraction]:
        """``(a, b)``: where the curve is defined."""
        return self.pieces[0].interval[0], self.pieces[-1].interval[1]

    def weights_at(self, u: ExactLike) -> tuple[Fraction, ...]:
        """The exact weight of each control point at ``u`` (its basis values).

        Examples
        --------
        >>> curve_pieces([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2).weights_at("5/2")[2:5]
        (Fraction(1, 8), Fraction(3, 4), Fraction(1, 8))
        """
        x = as_exact(u, "u")
        a, b = self.domain
        if not a <= x <= b:
            raise DomainError(
                f"u must lie in the domain [{_plain(a)}, {_plain(b)}], got {_plain(x)}",
                argument="u",
                rule="in_domain",
                value=_approx(x),
            )
        for pc in self.pieces:
            lo, hi = pc.interval
            if lo <= x < hi or (pc.closed and x == hi):
                return tuple(w(x) for w in pc.weights)
        raise AssertionError("unreachable: the pieces cover the domain")

    def integral(
        self, a: ExactLike | None = None, b: ExactLike | None = None
    ) -> tuple[Fraction, ...]:
        """The exact ``int_a^b`` of each control point's weight, so ``int P = sum w_i p_i``.

        ``a`` and ``b`` default to the ends of the domain and must lie in it; ``a > b``
        gives the negatives. The integral of an exact piece is exact.

        Examples
        --------
        >>> curve_pieces([0, 0, 0, 1, 1, 1], 2).integral()      # the quadratic Bezier
        (Fraction(1, 3), Fraction(1, 3), Fraction(1, 3))
        >>> curve_pieces([0, 0, 1, 2, 3, 3], 1).integral("1/2", 2)
        (Fraction(1, 8), Fraction(7, 8), Fraction(1, 2), Fraction(0, 1))
        """
        lo, hi = self.domain
        x = lo if a is None else as_exact(a, "a")
        y = hi if b is None else as_exact(b, "b")
        for name, v in (("a", x), ("b", y)):
            if not lo <= v <= hi:
                raise DomainError(
                    f"{name} must lie in the domain [{_plain(lo)}, {_plain(hi)}], got {_plain(v)}",
                    argument=name,
                    rule="in_domain",
                    value=_approx(v),
                )
        sign, x, y = (1, x, y) if x <= y else (-1, y, x)
        total = [Fraction(0)] * self.n_control
        for pc in self.pieces:
            s, e = max(x, pc.interval[0]), min(y, pc.interval[1])
            if s < e:
                for i in pc.active:
                    total[i] += pc.weights[i].integral(s, e)
        return tuple(sign * w for w in total)

    def heading(
        self, notation: Notation = "degree", num: Callable[[Fraction], str] = _plain
    ) -> str:
        """The line above the equations: the kind, degree (or order), points and knots
        (each written by ``num``)."""
        if self.kind == "bezier":
            return f"Bezier curve of degree n = {self.degree} in Bernstein form"
        n = self.n_control
        what = "Closed B-spline curve" if self.kind == "closed" else "B-spline curve"
        knots = ", ".join(num(x) for x in self.knots)
        return (
            f"{what} of {_degree_words(self.degree, notation)}, {n} control points "
            f"p_0 .. p_{n - 1}, knots ({knots})"
        )

    def equations(self, r: Renderer, *, all_roots: bool = False) -> list[tuple[str, str]]:
        """``P(u) = expr`` for ``cond``, one ``(expr, cond)`` per piece, in ``r``'s format.
        Each weight is factored over the knots near its piece (every knot: ``all_roots``)."""
        roots = sorted(set(self.knots))
        rows = []
        for pc in self.pieces:
            near = roots if all_roots else _near(roots, pc.interval, self.degree)
            terms = []
            for i in pc.active:
                w = render_poly(pc.weights[i], r, near, pc.interval, standalone=False)
                sep = "" if w in ("", "-") else r.product_gap
                terms.append(w + sep + r.sub("p", i))
            expr = terms[0]
            for t in terms[1:]:
                expr += f" - {t[1:]}" if t.startswith("-") else f" + {t}"
            rows.append((expr, r.for_cond(r.cond(*pc.interval, pc.closed))))
        return rows

    def _render(self, r: Renderer, notation: Notation) -> str:
        head = self.heading(notation)
        rows = self.equations(r)
        if r.fmt == "text":
            width = max(len(e) for e, _ in rows)
            lines = [f"P(u) = {e:<{width}}   {c}" for e, c in rows]
            return "\n".join([head, *lines])
        assert isinstance(r, Latex)
        body = r._cases("P(u)", rows) if len(rows) > 1 else f"P(u) = {rows[0][0]}"
        if len(rows) == 1:
            body += rf", \quad {rows[0][1]}"
        if r.fmt == "latex":
            return f"{head}\n\\[\n{body}\n\\]"
        return f"{head}\n\n$$\n{body}\n$$"


# --------------------------------------------------------------------------------------
# Knot vectors and their validation
# --------------------------------------------------------------------------------------


def knot_vector(kind: Kind, n_control: int, degree: int) -> tuple[Fraction, ...]:
    """The notes' uniform knot vector of a kind, exactly.

    Parameters
    ----------
    kind : {"clamped", "unclamped", "closed"}
        ``"clamped"``: the notes' non-periodic (open) uniform knots, eq. (1.3),
        ``0, .., 0, 1, 2, .., n - k + 2, .., n - k + 2`` with both ends repeated
        ``k = degree + 1`` times. ``"unclamped"``: the periodic (non-open) uniform
        knots ``0, 1, .., n + k`` (the notes' ``u_i = i - k`` shifted by ``k``, the
        same curve). ``"closed"``: the knots ``-degree, .., n_control + degree`` of
        the closed periodic curve on ``n_control`` distinct points, whose domain is
        ``[0, n_control]`` (see :func:`curve_pieces`).
    n_control : int
        The number of control points ``n + 1`` (for ``"closed"``: distinct points).
    degree : int
        ``p = k - 1``.

    Returns
    -------
    tuple of Fraction

    Examples
    --------
    >>> [int(u) for u in knot_vector("clamped", 5, 3)]
    [0, 0, 0, 0, 1, 2, 2, 2, 2]
    >>> [int(u) for u in knot_vector("unclamped", 4, 3)]
    [0, 1, 2, 3, 4, 5, 6, 7]
    """
    kind = check_kind(kind)
    p = check_degree(degree)
    n1 = check_count(n_control, p)
    _check_knot_count(n1 + (2 * p + 1 if kind == "closed" else p + 1))
    if kind == "clamped":
        n, k = n1 - 1, p + 1
        return tuple(
            Fraction(0 if i < k else (i - k + 1 if i <= n else n - k + 2)) for i in range(n + k + 1)
        )
    if kind == "unclamped":
        return tuple(Fraction(i) for i in range(n1 + p + 1))
    return tuple(Fraction(i - p) for i in range(n1 + 2 * p + 1))


def _runs(knots: Sequence[Fraction]) -> list[tuple[Fraction, int, int]]:
    """``(value, first index, multiplicity)`` of each distinct knot value."""
    out: list[tuple[Fraction, int, int]] = []
    for i, v in enumerate(knots):
        if out and out[-1][0] == v:
            out[-1] = (v, out[-1][1], out[-1][2] + 1)
        else:
            out.append((v, i, 1))
    return out


#: The notes' misprinted examples, by ``(kind, n_control, degree)``: what the notes print
#: (from :data:`knotwork.notes.errata.ERRATA`, where each is numbered as on the tour).
ERRATA = {
    (e.kind, e.n_points, e.degree): (
        f"the lecture notes print {_vec(e.printed)}: an erratum ({e.label} of the tour), {e.reason}"
    )
    for e in _ERRATA_LIST
    if e.printed is not None
}
#: The misprinted knot vectors themselves, to the example of `ERRATA` each stands for.
ERRATUM_INPUTS = {
    e.printed: (e.kind, e.n_points, e.degree) for e in _ERRATA_LIST if e.printed is not None
}


def _erratum_note(knots: tuple[Fraction, ...], kind: str, n1: int, p: int) -> str:
    hit = ERRATUM_INPUTS.get(knots)
    if hit == (kind, n1, p):
        return f" ({ERRATA[hit]})"
    return ""


def _suggest(kind: str, n1: int, p: int) -> str:
    vec = _vec(knot_vector(kind, n1, p))  # type: ignore[arg-type]
    if kind == "clamped":
        return (
            f"the clamped (open) uniform vector of eq. (1.3) for {n1} control points of "
            f"degree {p} is {vec}"
        )
    if kind == "unclamped":
        return (
            f"the unclamped (periodic) uniform vector for {n1} control points of degree "
            f"{p} is {vec}, u_i = i (the notes' u_i = i - k, shifted)"
        )
    return f"the closed periodic curve on {n1} points of degree {p} has the knots {vec}"


def _check_uniform_steps(
    knots: tuple[Fraction, ...], runs: list[tuple[Fraction, int, int]], what: str
) -> str | None:
    """A message if the distinct values in ``runs`` are not evenly spaced."""
    if len(runs) < 3:
        return None
    step = runs[1][0] - runs[0][0]
    for j in range(2, len(runs)):
        if runs[j][0] - runs[j - 1][0] != step:
            a, b = runs[j - 1][1], runs[j][1]
            return (
                f"the knots of {what} are evenly spaced: knots[{b}] - knots[{a}] = "
                f"{_plain(knots[b])} - {_plain(knots[a])} = "
                f"{_plain(knots[b] - knots[a])}, but knots[{runs[1][1]}] - "
                f"knots[{runs[0][1]}] = {_plain(step)}"
            )
    return None


def _knot_count_error(length: int, n_control: int, degree: int) -> KnotError:
    """The core's error for ``length`` knots where ``n_control + degree + 1`` are due:
    the knot-count rule and its words are defined once, in the core."""
    try:
        KnotVector(list(range(length))).check_for(degree, n_control)
    except KnotError as exc:
        return exc
    raise AssertionError(f"{length} knots fit n_control = {n_control}, degree = {degree}")


def check_knots(
    knots: Iterable[ExactLike],
    degree: int,
    *,
    n_control: int | None = None,
    kind: Kind | None = None,
) -> tuple[Fraction, ...]:
    """Validate a knot vector and return it as exact Fractions.

    The rules: every knot exact (see the module's *Numbers*), non-decreasing, at
    least two distinct values, no value repeated more than ``degree + 1`` times
    (or a basis function would be identically zero), at least ``degree + 2``
    knots (one basis function). With ``n_control``: exactly
    ``n_control + degree + 1`` knots (the notes' ``n + k + 1``), for ``"closed"``
    ``n_control + 2 degree + 1``. With ``kind``: the structure of the notes'
    uniform vector of that kind (ends repeated ``k`` times and evenly spaced
    interior for ``"clamped"``; evenly spaced for ``"unclamped"`` and
    ``"closed"``), any shift or scale allowed (e.g. normalised to ``[0, 1]``).

    Errors speak to students: the notes' misprinted vectors get the right one.

    Parameters
    ----------
    knots : iterable of exact numbers
    degree : int
    n_control : int, optional
        The number of control points, if known; it fixes the number of knots.
    kind : {"clamped", "unclamped", "closed"}, optional

    Returns
    -------
    tuple of Fraction

    Raises
    ------
    KnotError, DegreeError

    Examples
    --------
    >>> check_knots([0, 0, 0, 0, 1, 2, 2, 2], 3, n_control=5)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    knotwork.errors.KnotError: knots must number n_control + degree + 1 = 5 + 3 + 1 = 9 \
...(0, 0, 0, 0, 1, 2, 2, 2, 2)...
    >>> check_knots(["0", "0.5", "1"], 1)
    (Fraction(0, 1), Fraction(1, 2), Fraction(1, 1))
    """
    p = check_degree(degree)
    check_sequence(knots, "knots", "numbers", KnotError)
    if isinstance(knots, Sized):
        _check_knot_count(len(knots))
    taken = list(itertools.islice(knots, MAX_KNOTS + 1))
    _check_knot_count(len(taken))
    kv = tuple(as_exact(v, f"knots[{i}]", KnotError) for i, v in enumerate(taken))
    _check_exact_size(kv, p)
    for i in range(1, len(kv)):
        if kv[i] < kv[i - 1]:
            raise KnotError(
                f"knots must be non-decreasing: knots[{i}] = {_plain(kv[i])} < "
                f"knots[{i - 1}] = {_plain(kv[i - 1])}",
                argument="knots",
                rule="non_decreasing",
                value=_approx(kv[i]),
            )
    kd: Kind | None = None if kind is None else check_kind(kind)
    runs = _runs(kv)
    if n_control is not None:
        n1 = check_count(n_control, p)
        if kd == "closed":
            need = n1 + 2 * p + 1
            if len(kv) != need:
                raise KnotError(
                    f"knots of a closed curve on {n1} points of degree {p} must have "
                    f"n_control + 2 degree + 1 = {need} values (the {n1} points and "
                    f"the {p} wrapped around make {n1 + p} control points, and "
                    f"{n1 + p} + {p} + 1 = {need}), got {len(kv)}: {_vec(kv)}; "
                    + _suggest("closed", n1, p),
                    argument="knots",
                    rule="knot_count",
                    value=len(kv),
                )
        elif len(kv) != n1 + p + 1:
            if kd is None:
                guess = "clamped" if runs and runs[0][2] > 1 else "unclamped"
                advice = "for example " + _suggest(guess, n1, p)
                note = _erratum_note(kv, guess, n1, p)
            else:
                advice = _suggest(kd, n1, p)
                note = _erratum_note(kv, kd, n1, p)
            core = _knot_count_error(len(kv), n1, p)
            raise KnotError(
                f"{core}: {_vec(kv)}; {advice}{note}",
                argument=core.argument,
                rule=core.rule,
                value=core.value,
            )
    if len(kv) < p + 2:
        raise KnotError(
            f"knots must have at least degree + 2 = {p + 2} values for one basis "
            f"function of degree {p}, got {len(kv)}: {_vec(kv)}",
            argument="knots",
            rule="knot_count",
            value=len(kv),
        )
    if len(runs) < 2:
        raise KnotError(
            f"knots must contain at least two distinct values, got {_vec(kv)}",
            argument="knots",
            rule="distinct_values",
            value=len(runs),
        )
    for value, first, mult in runs:
        if mult > p + 1:
            raise KnotError(
                f"a knot may appear at most degree + 1 = {p + 1} times (or a basis "
                f"function is identically zero): knot {_plain(value)} appears {mult} "
                f"times, knots[{first}] .. knots[{first + mult - 1}]",
                argument="knots",
                rule="multiplicity",
                value=mult,
            )
    if kd is not None:
        n1 = len(kv) - p - 1 if kd != "closed" else len(kv) - 2 * p - 1
        _check_kind_shape(kv, runs, p, kd, n1)
    return kv


def _check_kind_shape(
    kv: tuple[Fraction, ...],
    runs: list[tuple[Fraction, int, int]],
    p: int,
    kind: Kind,
    n1: int,
) -> None:
    if kind == "clamped":
        k = p + 1
        for end, (value, _first, mult) in (("first", runs[0]), ("last", runs[-1])):
            if mult != k:
                inner = [v for v, _, m in runs[1:-1] for _ in range(m)]
                implied = len(inner) + k  # n + k + 1 = 2k + interior, so n + 1
                fixed = (runs[0][0],) * k + tuple(inner) + (runs[-1][0],) * k
                hint = (
                    f"; with both ends repeated {k} times the vector is {_vec(fixed)}, "
                    f"n + k + 1 = {len(fixed)} knots for n + 1 = {implied} control "
                    "points"
                )
                raise KnotError(
                    f"a clamped (open) knot vector repeats its {end} knot k = degree + "
                    f"1 = {k} times: knot {_plain(value)} appears {mult} times"
                    f"{hint}{_erratum_note(kv, 'clamped', implied, p)}"
                )
        for value, first, mult in runs[1:-1]:
            if mult != 1:
                raise KnotError(
                    "the interior knots of a clamped uniform vector (eq. (1.3)) are "
                    f"simple: knot {_plain(value)} appears {mult} times, "
                    f"knots[{first}] .. knots[{first + mult - 1}]"
                )
        msg = _check_uniform_steps(kv, runs, "a clamped uniform vector (eq. (1.3))")
        if msg:
            raise KnotError(f"{msg}; " + _suggest("clamped", max(n1, p + 1), p))
        return
    what = (
        "an unclamped (periodic, non-open) uniform vector"
        if kind == "unclamped"
        else "the closed periodic curve"
    )
    for value, first, mult in runs:
        if mult != 1:
            raise KnotError(
                f"the knots of {what} are evenly spaced, hence distinct: knot "
                f"{_plain(value)} appears {mult} times, knots[{first}] .. "
                f"knots[{first + mult - 1}]; " + _suggest(kind, max(n1, p + 1), p)
            )
    msg = _check_uniform_steps(kv, runs, what)
    if msg:
        note = _erratum_note(kv, kind, n1, p)
        raise KnotError(f"{msg}; " + _suggest(kind, max(n1, p + 1), p) + note)


# --------------------------------------------------------------------------------------
# Cox-de Boor, exactly
# --------------------------------------------------------------------------------------


def last_nonempty(knots: Sequence[Fraction]) -> int:
    """The index ``j`` of the last non-empty span ``[knots[j], knots[j + 1])``."""
    return max(j for j in range(len(knots) - 1) if knots[j] < knots[j + 1])


def exact_triangle(knots: tuple[Fraction, ...], degree: int) -> list[list[dict[int, Polynomial]]]:
    """``tri[q][i][j]``: ``N_{i,q}`` on span ``j`` (only non-empty, non-zero pieces).

    The notes' (1.2) for ``q = 0`` (half-open spans) and (1.1) for ``q >= 1``; a
    term whose denominator is zero is ``0/0 = 0`` and is dropped, because its lower
    function vanishes identically (its support is an empty set of spans).
    """
    cost = len(knots) * (degree + 1) ** 2
    if cost > MAX_PIECES_COST:
        raise KnotError(
            f"knots * (degree + 1)^2 must be at most {MAX_PIECES_COST} for exact pieces "
            f"(the cost of the Cox-de Boor triangle), got {len(knots)} knots of degree "
            f"{degree}: {cost}",
            argument="knots",
            rule="size_limit",
            value=cost,
        )
    m = len(knots) - 1
    u = Polynomial((0, 1))
    level0: list[dict[int, Polynomial]] = [
        {i: Polynomial((1,))} if knots[i] < knots[i + 1] else {} for i in range(m)
    ]
    tri = [level0]
    for q in range(1, degree + 1):
        prev = tri[-1]
        row: list[dict[int, Polynomial]] = []
        for i in range(m - q):
            out: dict[int, Polynomial] = {}
            d1 = knots[i + q] - knots[i]
            d2 = knots[i + q + 1] - knots[i + 1]
            if d1 != 0:
                a = (u - knots[i]) * (1 / d1)
                for j, poly in prev[i].items():
                    out[j] = out.get(j, Polynomial(())) + a * poly
            if d2 != 0:
                b = (knots[i + q + 1] - u) * (1 / d2)
                for j, poly in prev[i + 1].items():
                    out[j] = out.get(j, Polynomial(())) + b * poly
            row.append({j: out[j] for j in sorted(out) if not out[j].is_zero()})
        tri.append(row)
    return tri


def basis_from(knots: tuple[Fraction, ...], degree: int) -> BasisFunctions:
    """Every ``N_{i,degree}`` over ``knots`` as exact pieces (from `exact_triangle`)."""
    tri = exact_triangle(knots, degree)
    last = last_nonempty(knots)
    functions = []
    for i, spans in enumerate(tri[degree]):
        pieces = tuple(
            Piece((knots[j], knots[j + 1]), poly.coefficients, j, j == last)
            for j, poly in spans.items()
        )
        functions.append(BasisFunction(i, degree, pieces, knots))
    return BasisFunctions(functions, knots, degree)


def basis_pieces(
    knots: Iterable[ExactLike],
    degree: int,
    *,
    n_control: int | None = None,
    kind: Kind | None = None,
) -> BasisFunctions:
    """The B-spline basis functions of a knot vector, as exact polynomial pieces.

    Cox-de Boor recursion, the notes' (1.1) and (1.2) (The NURBS Book, eqs. (2.5)
    and (2.6)), with ``0/0 = 0``, on half-open spans with the last non-empty span
    closed. Repeated knots of every multiplicity up to ``degree + 1`` are exact.

    Parameters
    ----------
    knots : iterable of exact numbers
        ``u_0 .. u_m``, non-decreasing; ints, Fractions, Decimals or strings such as
        ``"0.25"`` (floats only when exact, see the module's *Numbers*).
    degree : int
        ``p``; the notes' order is ``k = p + 1``.
    n_control, kind
        Optional checks, as in :func:`check_knots`.

    Returns
    -------
    BasisFunctions
        A tuple of :class:`BasisFunction`, ``N_{0,p} .. N_{m-p-1,p}``, each with
        its non-zero :class:`Piece` s, one per non-empty span of its support.

    Raises
    ------
    KnotError, DegreeError

    Examples
    --------
    >>> N = basis_pieces([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2)  # The NURBS Book Ex. 2.3
    >>> [N[i]("5/2") for i in (2, 3, 4)]
    [Fraction(1, 8), Fraction(3, 4), Fraction(1, 8)]
    >>> N[3].pieces[1].interval, N[3].pieces[1].coefficients
    ((Fraction(2, 1), Fraction(3, 1)), (Fraction(-11, 2), Fraction(5, 1), Fraction(-1, 1)))
    """
    kv = check_knots(knots, degree, n_control=n_control, kind=kind)
    return basis_from(kv, int(degree))


def curve_pieces(
    knots: Iterable[ExactLike],
    degree: int,
    *,
    n_control: int | None = None,
    kind: Kind | None = None,
) -> CurvePieces:
    """A B-spline curve span by span: the weight polynomial of each control point.

    ``P(u) = sum_i N_{i,p}(u) p_i`` on each non-empty span of the domain
    ``[u_p, u_{n+1}]`` (``n + 1`` control points; outside it the functions do not
    sum to one), in the notes' form ``P(u) = (2 - u) p_1 + (u - 1) p_2`` on
    ``[1, 2)``.

    For ``kind="closed"`` the knots are those of :func:`knot_vector` ``("closed",
    N, degree)``: the ``N`` distinct points with ``p_{N-p} .. p_{N-1}`` wrapped in
    front (control points ``p_{(j - p) mod N}``, ``j = 0 .. N + p - 1``), which is
    the notes' ``P(u) = sum_i N_{0,k}((u - i) mod (n + 1)) p_i`` on
    ``0 <= u <= n + 1``; the weights are given per distinct point ``p_0 ..
    p_{N-1}``, the wrapped copies summed.

    Parameters
    ----------
    knots : iterable of exact numbers
    degree : int
    n_control : int, optional
        The number of control points (for ``"closed"``: distinct points); checked
        against the number of knots. By default ``len(knots) - degree - 1`` (for
        ``"closed"``: ``len(knots) - 2 degree - 1``).
    kind : {"clamped", "unclamped", "closed"}, optional
        Check the knots against the notes' uniform vector of that kind.

    Returns
    -------
    CurvePieces

    Raises
    ------
    KnotError, DegreeError

    Examples
    --------
    >>> c = curve_pieces([0, 1, 2, 3, 4, 5, 6, 7], 3, kind="unclamped")
    >>> print(c.to_text(notation="order"))  # doctest: +NORMALIZE_WHITESPACE
    B-spline curve of order k = 4 (degree 3), 4 control points p_0 .. p_3,
    knots (0, 1, 2, 3, 4, 5, 6, 7)
    P(u) = 1/6 (4 - u)^3 p_0 + 1/6 (3u^3 - 33u^2 + 117u - 131) p_1
    + 1/6 (-3u^3 + 30u^2 - 96u + 100) p_2 + 1/6 (u - 3)^3 p_3   for 3 <= u <= 4
    """
    p = check_degree(degree)
    kv = check_knots(knots, p, n_control=n_control, kind=kind)
    n_basis = len(kv) - p - 1
    closed = kind == "closed"
    n_points = n_basis - p if closed else n_basis
    if closed:
        check_count(n_points, p)
    if n_basis < p + 1:
        raise DegreeError(
            f"degree {p} needs at least k = degree + 1 = {p + 1} control points (the "
            f"notes: the order k cannot exceed n + 1), but {len(kv)} knots give "
            f"n + 1 = len(knots) - degree - 1 = {n_basis}: {_vec(kv)}",
            argument="degree",
            rule="enough_control_points",
            value=p,
        )
    a, b = kv[p], kv[n_basis]
    if not a < b:
        raise KnotError(
            f"the domain [knots[degree], knots[n_control]] = [knots[{p}], "
            f"knots[{n_basis}]] = [{_plain(a)}, {_plain(b)}] must not be empty: "
            f"{_vec(kv)}",
            argument="knots",
            rule="non_empty_domain",
            value=(_approx(a), _approx(b)),
        )
    tri = exact_triangle(kv, p)[p]
    spans = [j for j in range(p, n_basis) if kv[j] < kv[j + 1]]
    pieces = []
    for j in spans:
        weights = [Polynomial(())] * n_points
        for i in range(j - p, j + 1):
            poly = tri[i].get(j)
            if poly is not None:
                target = (i - p) % n_points if closed else i
                weights[target] = weights[target] + poly
        pieces.append(CurvePiece((kv[j], kv[j + 1]), j, tuple(weights), j == spans[-1]))
    return CurvePieces(p, n_points, kv, tuple(pieces), "closed" if closed else "bspline")


def _bernstein(degree: int, i: int) -> Polynomial:
    """``B_{n,i}(u) = C(n, i) u^i (1 - u)^(n - i)`` expanded (the notes' Bezier form)."""
    c = math.comb(degree, i)
    coeffs = [Fraction(0)] * (degree + 1)
    for s in range(degree - i + 1):
        coeffs[i + s] = Fraction(c * math.comb(degree - i, s) * (-1) ** s)
    return Polynomial(tuple(coeffs))


def bezier_pieces(degree: int) -> CurvePieces:
    """A Bezier curve of degree ``n`` in Bernstein form, exactly.

    ``P(u) = sum_i B_{n,i}(u) p_i`` with ``B_{n,i}(u) = n!/(i!(n-i)!) u^i
    (1-u)^(n-i)``, ``0 <= u <= 1`` (the notes' first slide).

    Parameters
    ----------
    degree : int
        ``n``; the curve has ``n + 1`` control points.

    Returns
    -------
    CurvePieces
        One piece on ``[0, 1]``; its knots are ``0`` and ``1`` each repeated
        ``n + 1`` times (the Bezier curve as a clamped B-spline).

    Examples
    --------
    >>> print(bezier_pieces(3).to_text())
    Bezier curve of degree n = 3 in Bernstein form
    P(u) = (1 - u)^3 p_0 + 3u(1 - u)^2 p_1 + 3u^2(1 - u) p_2 + u^3 p_3   for 0 <= u <= 1
    """
    p = check_degree(degree, MAX_BEZIER_DEGREE, "the Bernstein form has (p + 1)^2 terms")
    knots = (Fraction(0),) * (p + 1) + (Fraction(1),) * (p + 1)
    weights = tuple(_bernstein(p, i) for i in range(p + 1))
    piece = CurvePiece((Fraction(0), Fraction(1)), p, weights, True)
    return CurvePieces(p, p + 1, knots, (piece,), "bezier")


# --------------------------------------------------------------------------------------
# Matrix forms
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class BasisMatrix(_Renderable):
    """The matrix ``M`` of ``P(u) = [u^p .. u 1] M [p_i .. p_{i+p}]^T`` on one span.

    Attributes
    ----------
    degree : int
    entries : tuple of tuple of Fraction
        ``entries[r][j]``: the coefficient of ``u^(p - r)`` in the weight of the
        ``j``-th control point of the span, local parameter ``0 <= u <= 1``.
    kind : str
        ``"uniform"`` (uniform B-spline) or ``"bezier"`` (Bernstein).
    """

    degree: int
    entries: tuple[tuple[Fraction, ...], ...]
    kind: str

    @property
    def denominator(self) -> int:
        """The least common denominator ``d`` of the entries (``M = (1/d) A``)."""
        return math.lcm(*(x.denominator for row in self.entries for x in row))

    @property
    def integer_entries(self) -> tuple[tuple[int, ...], ...]:
        """``A = d M`` with ``d`` the :attr:`denominator`: integers."""
        d = self.denominator
        return tuple(tuple(int(x * d) for x in row) for row in self.entries)

    def tolist(self) -> list[list[Fraction]]:
        """The entries as a list of lists."""
        return [list(row) for row in self.entries]

    def heading(self, notation: Notation = "degree") -> str:
        """The line above the matrix equation: the kind, degree (or order) and range."""
        if self.kind == "bezier":
            return f"Bezier curve of degree n = {self.degree} (Bernstein), 0 <= u <= 1"
        return (
            f"Uniform B-spline of {_degree_words(self.degree, notation)}, one span, local "
            "parameter 0 <= u <= 1"
        )

    def factors(self, r: Renderer) -> tuple[list[str], list[str]]:
        """``P(u) = [monomials] M [points]^T``: the monomials ``u^p .. 1`` and the control
        points (``p_i .. p_{i+p}`` of a span for the uniform B-spline), in ``r``'s markup."""
        p = self.degree
        mono = [r.pow("u", p - j) if p - j > 0 else "1" for j in range(p + 1)]
        if self.kind == "bezier":
            return mono, [r.sub("p", j) for j in range(p + 1)]
        return mono, [r.sub("p", "i" if j == 0 else f"i+{j}") for j in range(p + 1)]

    def _render(self, r: Renderer, notation: Notation) -> str:
        head = self.heading(notation)
        mono, pts = self.factors(r)
        d = self.denominator
        scale = "" if d == 1 else r.num(Fraction(1, d))
        rows = [[str(x) for x in row] for row in self.integer_entries]
        if r.fmt == "text":
            eq = f"P(u) = [{' '.join(mono)}] M [{' '.join(pts)}]^T"
            mat = r.matrix(rows).split("\n")
            lead = f"M = {scale + ' * ' if scale else ''}"
            lines = [(lead if j == 0 else " " * len(lead)) + s for j, s in enumerate(mat)]
            return "\n".join([head, eq, *lines])
        assert isinstance(r, Latex)
        head = head.replace("0 <= u <= 1", "$0 \\le u \\le 1$")
        eq = (
            rf"P(u) = \begin{{pmatrix}} {' & '.join(mono)} \end{{pmatrix}} M "
            rf"\begin{{pmatrix}} {' & '.join(pts)} \end{{pmatrix}}^{{T}}, \quad "
            rf"M = {scale}{r._matrix(rows)}"
        )
        if r.fmt == "latex":
            return f"{head}\n\\[\n{eq}\n\\]"
        return f"{head}\n\n$$\n{eq}\n$$"


def uniform_matrix(degree: int) -> BasisMatrix:
    """The exact matrix form of the uniform B-spline of any degree.

    Derived, not tabulated: the basis pieces of the uniform knots ``0, 1, ..,
    2p + 1`` on the span ``[p, p + 1]`` (where all ``p + 1`` functions act), moved
    to the local parameter ``t = u - p`` in ``[0, 1]``; row ``r`` holds the
    coefficients of ``t^(p - r)``. For degree 3 this is the notes' matrix
    ``1/6 [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]]``.

    Parameters
    ----------
    degree : int
        The degree ``p``, up to ``MAX_UNIFORM_MATRIX_DEGREE``.

    Returns
    -------
    BasisMatrix
        ``kind == "uniform"``, in the local parameter of one span.

    Examples
    --------
    >>> print(uniform_matrix(3).to_text(notation="order"))
    Uniform B-spline of order k = 4 (degree 3), one span, local parameter 0 <= u <= 1
    P(u) = [u^3 u^2 u 1] M [p_i p_{i+1} p_{i+2} p_{i+3}]^T
    M = 1/6 * [ -1  3 -3  1 ]
              [  3 -6  3  0 ]
              [ -3  0  3  0 ]
              [  1  4  1  0 ]
    """
    p = check_degree(
        degree, MAX_UNIFORM_MATRIX_DEGREE, "its exact derivation costs O(degree^4) steps"
    )
    knots = tuple(Fraction(i) for i in range(2 * p + 2))
    tri = exact_triangle(knots, p)[p]
    return _matrix_of_columns(p, [tri[j][p].shifted(p) for j in range(p + 1)], "uniform")


def _matrix_of_columns(p: int, columns: Sequence[Polynomial], kind: str) -> BasisMatrix:
    """The matrix whose column ``j`` holds ``columns[j]``'s coefficients, highest power
    (``u^p``) in row 0."""
    coefficients = [c.coefficients for c in columns]
    entries = tuple(
        tuple(col[p - r] if p - r < len(col) else Fraction(0) for col in coefficients)
        for r in range(p + 1)
    )
    return BasisMatrix(p, entries, kind)


def bezier_matrix(degree: int) -> BasisMatrix:
    """The exact matrix form of the Bezier curve (Bernstein basis) of any degree.

    Row ``r`` holds the coefficients of ``u^(n - r)`` of ``B_{n,0} .. B_{n,n}``.

    Parameters
    ----------
    degree : int
        The Bezier degree ``n``, up to ``MAX_BEZIER_DEGREE``.

    Returns
    -------
    BasisMatrix
        ``kind == "bezier"``.

    Examples
    --------
    >>> bezier_matrix(2).integer_entries
    ((1, -2, 1), (-2, 2, 0), (1, 0, 0))
    """
    p = check_degree(degree, MAX_BEZIER_DEGREE, "the matrix has (degree + 1)^2 entries")
    return _matrix_of_columns(p, [_bernstein(p, j) for j in range(p + 1)], "bezier")
