"""Step-by-step derivations, written the way the lecture notes write them.

Each function returns a :class:`Derivation`: print it (plain text), or ask for
``to_markdown()`` or ``to_latex()``. Arithmetic is exact (:class:`fractions.Fraction`)
whenever the input is exact, so a student can check an exercise line by line
against the slides, in the notes' order notation (``N_{i,k}``, ``k = degree + 1``)
with ``notation="order"`` or in degree notation (``N_{i,p}``, the default).

- :func:`knots`: how equation (1.3), or the periodic rule, produces each knot.
- :func:`basis`: the Cox-de Boor triangle, order 1 first, every ``0/0`` shown and
  dropped, piece by piece, ending with ``P(u)`` on each span.
- :func:`de_casteljau`: every level of de Casteljau's construction.

The notes' words map onto knotwork's ``kind`` as in :mod:`knotwork.notes.symbolic`:
non-periodic / open = ``"clamped"``, periodic / non-open = ``"unclamped"``, closed
periodic = ``"closed"``.

Examples
--------
>>> from knotwork.notes import explain
>>> print(explain.knots("clamped", 4, 1, notation="order"))  # doctest: +ELLIPSIS
Clamped (open, non-periodic) uniform knot vector, equation (1.3)
================================================================
<BLANKLINE>
The degree is k - 1 = 1, so the order is k = 2; n + 1 = 4 control points, so n = 3.
...
u = (0, 0, 1, 2, 3, 3): n + k + 1 = 6 knots, as required. Both ends ...
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal
from fractions import Fraction
from typing import Any, Union

from knotwork.errors import ControlPointError, DomainError, ParameterError
from knotwork.notes import errata, symbolic
from knotwork.notes.symbolic import (
    RENDERERS,
    ExactLike,
    Kind,
    Latex,
    Notation,
    Polynomial,
    Renderer,
    as_exact,
    basis_name,
    check_count,
    check_degree,
    check_kind,
    check_notation,
    render_poly,
)

__all__ = ["MAX_POINTS", "Derivation", "basis", "de_casteljau", "knots"]

#: The most control points of :func:`de_casteljau` (its triangle holds n (n + 1) / 2 points).
MAX_POINTS = 200

Number = Union[Fraction, float]


@dataclass(frozen=True)
class Derivation:
    """A derivation, ready to print as text, Markdown or LaTeX.

    Attributes
    ----------
    title : str
    result : object
        What was derived: the knots (tuple of Fraction) for :func:`knots`, the
        :class:`~knotwork.notes.symbolic.BasisFunctions` for :func:`basis`, the point for
        :func:`de_casteljau`.
    data : mapping
        The intermediate values (e.g. ``"levels"`` of de Casteljau).
    notation : {"degree", "order"}
        The notation it renders in unless told otherwise.
    """

    title: str
    result: Any
    data: Mapping[str, Any]
    notation: Notation
    _build: Callable[[Renderer, Notation], list[str]] = field(repr=False, compare=False)
    # The title in another notation than the derivation's own (None: the same words).
    _title_in: Callable[[Notation], str] | None = field(default=None, repr=False, compare=False)

    def _render(self, fmt: str, notation: Notation | None) -> str:
        nt = self.notation if notation is None else check_notation(notation)
        r = RENDERERS[fmt]
        title = self.title if self._title_in is None else self._title_in(nt)
        return r.join([r.heading(title), *self._build(r, nt)])

    def to_text(self, notation: Notation | None = None) -> str:
        """Plain text (in the derivation's notation unless ``notation`` is given)."""
        return self._render("text", notation)

    def to_markdown(self, notation: Notation | None = None) -> str:
        """Markdown with ``$...$`` math."""
        return self._render("markdown", notation)

    def to_latex(self, notation: Notation | None = None) -> str:
        """A LaTeX (amsmath) fragment."""
        return self._render("latex", notation)

    def __str__(self) -> str:
        return self.to_text()


def _n(r: Renderer, q: Fraction) -> str:
    return r.num(q)


def _vec(r: Renderer, values: Iterable[Fraction]) -> str:
    return r.vec(r.num(v) for v in values)


def _m(r: Renderer, s: str) -> str:
    return r.math(s)


# --------------------------------------------------------------------------------------
# knots
# --------------------------------------------------------------------------------------


def knots(kind: Kind, n_control: int, degree: int, notation: Notation = "degree") -> Derivation:
    """How the notes' rule produces each knot of a uniform knot vector.

    Parameters
    ----------
    kind : {"clamped", "unclamped", "closed"}
        ``"clamped"``: the notes' non-periodic (open) uniform vector, equation
        (1.3). ``"unclamped"``: the periodic (non-open) uniform vector
        ``u_i = i - k``, which knotwork shifts to ``0, 1, .., n + k``.
        ``"closed"``: the knots of the closed periodic curve, as in
        :func:`knotwork.notes.symbolic.knot_vector`.
    n_control : int
        The number of control points ``n + 1`` (distinct points for ``"closed"``).
    degree : int
        ``k - 1``.
    notation : {"degree", "order"}

    Returns
    -------
    Derivation
        ``result`` is the tuple of knots (Fractions); ``data`` holds ``n``, ``k``,
        ``degree`` and the curve's ``domain``.

    Raises
    ------
    KnotError, DegreeError

    Examples
    --------
    >>> d = knots("clamped", 5, 3)
    >>> [int(u) for u in d.result]
    [0, 0, 0, 0, 1, 2, 2, 2, 2]
    >>> "erratum" in d.to_text()
    True
    """
    kd = check_kind(kind)
    p = check_degree(degree)
    n1 = check_count(n_control, p)
    nt = check_notation(notation)
    values = symbolic.knot_vector(kd, n1, p)
    n, k = n1 - 1, p + 1
    titles = {
        "clamped": "Clamped (open, non-periodic) uniform knot vector, equation (1.3)",
        "unclamped": "Unclamped (periodic, non-open) uniform knot vector",
        "closed": "Closed periodic curve: its knot vector",
    }
    n_basis = len(values) - p - 1
    domain = (values[p], values[n_basis])

    def build(r: Renderer, nt: Notation) -> list[str]:
        order = nt == "order"

        def u(i: object) -> str:
            return r.sub("u", i)

        setup = (
            f"The degree is {_m(r, f'k - 1 = {p}')}, so the order is {_m(r, f'k = {k}')}"
            if order
            else f"The degree is {_m(r, f'p = {p}')}"
        )
        count = f"{_m(r, f'n + 1 = {n1}')} control points, so {_m(r, f'n = {n}')}"
        blocks = [r.para(f"{setup}; {count}.")]
        builder = {"clamped": _build_clamped, "unclamped": _build_unclamped}.get(kd, _build_closed)
        blocks += builder(_KnotRule(r, order, n, p, values, u))
        lo, hi = domain
        blocks.append(
            r.para(
                "The domain of the curve is "
                + _m(r, f"[{u(p)}, {u(n_basis)}] = {r.interval(lo, hi, True)}")
                + "."
            )
        )
        if (kd, n1, p) in symbolic.ERRATA:
            blocks.append(r.para(f"Note: {symbolic.ERRATA[(kd, n1, p)]}."))
        return blocks

    return Derivation(
        titles[kd],
        values,
        {"n": n, "k": k, "degree": p, "domain": domain},
        nt,
        build,
    )


def _count_line(r: Renderer, order: bool, n: int, p: int, total: int, name: str = "n") -> str:
    k = p + 1
    if order:
        rule = f"m + 1 = {name} + k + 1 = {n} + {k} + 1 = {total}"
    else:
        rule = f"m + 1 = {name} + p + 2 = {n} + {p} + 2 = {total}"
    return r.para(
        "Number of knots: "
        + _m(r, rule)
        + ", "
        + _m(r, f"{r.sub('u', 0)} {r.dots} {r.sub('u', total - 1)}")
        + "."
    )


def _result_line(
    r: Renderer,
    order: bool,
    values: Sequence[Fraction],
    extra: str = "",
    name: str = "n",
) -> str:
    rule = f"{name} + k + 1" if order else f"{name} + p + 2"
    return r.para(
        _m(r, f"u = {_vec(r, values)}")
        + f": {_m(r, rule)} = {len(values)} knots, as required.{extra}"
    )


@dataclass(frozen=True)
class _KnotRule:
    """What a knot-vector derivation (clamped, unclamped, closed) is written from: the
    renderer, the notation (``order``: the notes' k), ``n`` and ``p``, the knot values
    and the name of knot ``i``."""

    r: Renderer
    order: bool
    n: int
    p: int
    values: Sequence[Fraction]
    u: Callable[[int], str]


def _build_clamped(spec: _KnotRule) -> list[str]:
    r, order, n, p, values, u = spec.r, spec.order, spec.n, spec.p, spec.values, spec.u
    k = p + 1
    le = r.le
    if order:
        cases = [
            ("0", f"0 {le} i < k"),
            ("i - k + 1", f"k {le} i {le} n"),
            ("n - k + 2", f"n < i {le} n + k"),
        ]
        bounds = [(0, k - 1), (k, n), (n + 1, n + k)]
    else:
        cases = [
            ("0", f"0 {le} i {le} p"),
            ("i - p", f"p < i {le} n"),
            ("n - p + 1", f"n < i {le} n + p + 1"),
        ]
        bounds = [(0, p), (p + 1, n), (n + 1, n + p + 1)]
    blocks = [_count_line(r, order, n, p, len(values))]
    blocks.append(r.para("Equation (1.3):"))
    blocks.append(_cases(r, r.sub("u", "i"), cases))
    items = []
    for i, v in enumerate(values):
        if i <= bounds[0][1]:
            how = f"{u(i)} = 0"
            cond = f"0 {le} {i} < {k}" if order else f"0 {le} {i} {le} {p}"
        elif i <= bounds[1][1]:
            how = (
                f"{u(i)} = {i} - {k} + 1 = {r.num(v)}"
                if order
                else f"{u(i)} = {i} - {p} = {r.num(v)}"
            )
            cond = f"{k} {le} {i} {le} {n}" if order else f"{p} < {i} {le} {n}"
        else:
            how = (
                f"{u(i)} = {n} - {k} + 2 = {r.num(v)}"
                if order
                else f"{u(i)} = {n} - {p} + 1 = {r.num(v)}"
            )
            cond = f"{n} < {i} {le} {n + k}" if order else f"{n} < {i} {le} {n + p + 1}"
        items.append(_m(r, how) + f" (as {_m(r, cond)})")
    blocks.append(r.items(items))
    times = f"k = {k}" if order else f"p + 1 = {k}"
    ends = (
        f" Both ends are repeated {_m(r, times)} times, so the curve passes "
        f"through {_m(r, r.sub('p', 0))} and {_m(r, r.sub('p', n))}."
    )
    blocks.append(_result_line(r, order, values, ends))
    return blocks


def _build_unclamped(spec: _KnotRule) -> list[str]:
    r, order, n, p, values, u = spec.r, spec.order, spec.n, spec.p, spec.values, spec.u
    k = p + 1
    kk = "k" if order else "(p + 1)"
    blocks = [_count_line(r, order, n, p, len(values))]
    blocks.append(
        r.para(
            "The notes' periodic rule is "
            + _m(r, f"{r.sub('u', 'i')} = i - {kk}, 0 {r.le} i {r.le} n + {kk}")
            + ". Any shift of the knots gives the same curve; knotwork shifts by "
            + _m(r, f"{kk} = {k}")
            + " and uses "
            + _m(r, f"{r.sub('u', 'i')} = i")
            + ":"
        )
    )
    items = [_m(r, f"{u(i)} = {i} - {k} + {k} = {r.num(v)}") for i, v in enumerate(values)]
    blocks.append(r.items(items))
    blocks.append(
        _result_line(
            r,
            order,
            values,
            " The ends are not repeated: the curve does not pass through the end points.",
        )
    )
    return blocks


def _build_closed(spec: _KnotRule) -> list[str]:
    r, order, n, p, values, u = spec.r, spec.order, spec.n, spec.p, spec.values, spec.u
    n1 = n + 1
    kk = "k" if order else "p + 1"
    basis0 = r.sub("N", 0, "k" if order else "p")
    blocks = [
        r.para(
            "The notes' closed periodic curve is "
            + _m(
                r,
                f"P(u) = sum_{{i=0}}^{{n}} {basis0}((u - i) mod (n + 1)) {r.sub('p', 'i')}"
                if r.fmt == "text"
                else rf"P(u) = \sum_{{i=0}}^{{n}} {basis0}((u - i) \bmod (n + 1))\,"
                rf"{r.sub('p', 'i')}",
            )
            + ", "
            + _m(r, f"0 {r.le} u {r.le} n + 1 = {n1}")
            + f", where {_m(r, basis0)} is the uniform basis function on the knots "
            + _m(r, f"0, 1, {r.dots}, {kk}")
            + "."
        )
    ]
    wrapped = [(j - p) % n1 for j in range(n1 + p)]
    names = ", ".join(r.sub("p", i) for i in wrapped)
    nn = n + p
    last = f"k - 1 = {p}" if order else f"p = {p}"
    blocks.append(
        r.para(
            f"As an ordinary B-spline: put the last {_m(r, last)} points in front "
            f"again, control points {_m(r, names)}: "
            + _m(r, f"n' + 1 = {n1} + {p} = {nn + 1}")
            + " of them, on the uniform knots "
            + _m(r, f"{r.sub('u', 'j')} = j - {p}")
            + " (so that the curve is the notes' one, parameter for parameter)."
        )
    )
    blocks.append(_count_line(r, order, nn, p, len(values), "n'"))
    blocks.append(
        r.items([_m(r, f"{u(j)} = {j} - {p} = {r.num(v)}") for j, v in enumerate(values)])
    )
    blocks.append(_result_line(r, order, values, "", "n'"))
    return blocks


def _cases(r: Renderer, lhs: str, rows: Sequence[tuple[str, str]]) -> str:
    if r.fmt == "text":
        return r.cases(lhs, rows)
    assert isinstance(r, Latex)
    return r.cases(lhs, [(e, c) for e, c in rows])


# --------------------------------------------------------------------------------------
# basis
# --------------------------------------------------------------------------------------


def _top_level_space(s: str) -> bool:
    depth = 0
    for ch in s:
        if ch in "({[":
            depth += 1
        elif ch in ")}]":
            depth -= 1
        elif ch == " " and depth == 0:
            return True
    return False


def _paren(s: str) -> str:
    return f"({s})" if _top_level_space(s) else s


def _lin(r: Renderer, value: Fraction, left: bool) -> str:
    """``u - value`` (left) or ``value - u`` (right), simplified."""
    if left:
        if value == 0:
            return "u"
        return f"u - {r.num(value)}" if value > 0 else f"u + {r.num(-value)}"
    return "-u" if value == 0 else f"{r.pnum(value)} - u"


def basis(
    knots: Iterable[ExactLike],
    degree: int,
    notation: Notation = "degree",
    *,
    n_control: int | None = None,
    kind: Kind | None = None,
) -> Derivation:
    """The Cox-de Boor triangle, step by step, as the notes compute it.

    First the functions of order 1 (degree 0) on their spans, by the notes' (1.2)
    with half-open spans; then each function of the next order by (1.1), with the
    knot values substituted, every ``0/0`` term shown and dropped, simplified,
    piece by piece; finally the functions and ``P(u)`` on each span of the domain.

    Parameters
    ----------
    knots : iterable of exact numbers
        As in :func:`knotwork.notes.symbolic.basis_pieces`.
    degree : int
    notation : {"degree", "order"}
    n_control, kind
        Optional checks, as in :func:`knotwork.notes.symbolic.check_knots`.

    Returns
    -------
    Derivation
        ``result`` is the :class:`~knotwork.notes.symbolic.BasisFunctions`; ``data`` has
        the whole ``"triangle"`` (``[q][i]``: span index to
        :class:`~knotwork.notes.symbolic.Polynomial`) and the ``"curve"``
        (:class:`~knotwork.notes.symbolic.CurvePieces`, or ``None`` when the knots carry
        fewer than ``degree + 1`` functions).

    Raises
    ------
    KnotError, DegreeError

    Examples
    --------
    >>> d = basis([0, 0, 1, 2, 3, 3], 1, notation="order")
    >>> print(d.to_text())  # doctest: +ELLIPSIS
    Cox-de Boor recursion: B-spline basis functions of order k = 2 (degree 1)
    ...
        N_{1,2}(u) = (u - u_1)/(u_2 - u_1) N_{1,1}(u) + (u_3 - u)/(u_3 - u_2) N_{2,1}(u)
                   = (u - 0)/(1 - 0) N_{1,1}(u) + (2 - u)/(2 - 1) N_{2,1}(u)
                   = u N_{1,1}(u) + (2 - u) N_{2,1}(u)
    ...
    P(u) = (2 - u) p_1 + (u - 1) p_2   for 1 <= u < 2
    ...
    """
    p = check_degree(degree)
    nt = check_notation(notation)
    kv = symbolic.check_knots(knots, p, n_control=n_control, kind=kind)
    functions = symbolic.basis_from(kv, p)
    tri = symbolic.exact_triangle(kv, p)
    m = len(kv) - 1
    n_basis = m - p
    curve: symbolic.CurvePieces | None = None
    if n_basis >= p + 1 and kv[p] < kv[n_basis]:
        curve = symbolic.curve_pieces(kv, p, kind=kind)
    last = symbolic.last_nonempty(kv)
    roots = sorted(set(kv))
    misprint = errata.recognise(kv, m - p if n_control is None else n_control, p)

    def build(r: Renderer, nt: Notation) -> list[str]:
        order = nt == "order"

        def u(i: object) -> str:
            return r.sub("u", i)

        def N(i: object, q: int) -> str:
            return basis_name(r, i, q, nt)

        blocks: list[str] = []
        kword = f"k = {p + 1}" if order else f"p = {p}"
        count = "m - k + 1" if order else "m - p"
        listing = ", ".join(f"{u(i)} = {r.num(v)}" for i, v in enumerate(kv))
        blocks.append(
            r.para(
                f"Knots {_m(r, listing)}: "
                + _m(r, f"m + 1 = {m + 1}")
                + " knots, "
                + _m(r, kword)
                + (f" (degree {p})" if order else "")
                + f", so there are {_m(r, f'{count} = {n_basis}')}"
                + " basis functions "
                + _m(r, f"{N(0, p)} {r.dots} {N(n_basis - 1, p)}")
                + "."
            )
        )
        if misprint is not None:
            blocks.append(r.para(f"Note: {misprint.message()}."))
        blocks.append(
            r.para(
                "Spans are half-open, "
                + _m(r, f"[{u('i')}, {u('i+1')})")
                + "; the last non-empty span is closed on the right so that the end "
                "of the domain evaluates. (The notes' (1.2) prints "
                + _m(r, f"{u('i')} {r.le} u {r.le} {u('i+1')}")
                + ", which counts a knot in two spans: an erratum.)"
            )
        )
        # order 1 -------------------------------------------------------------------
        blocks.append(
            r.subheading(
                "Order k = 1 (degree 0), equation (1.2)" if order else "Degree 0, equation (1.2)"
            )
        )
        rule = (
            f"{N('i', 0)}(u) = 1 for {u('i')} {r.le} u < {u('i+1')}, 0 otherwise"
            if r.fmt == "text"
            else rf"{N('i', 0)}(u) = 1 \text{{ for }} {u('i')} \le u < {u('i+1')}, "
            r"\ 0 \text{ otherwise}"
        )
        blocks.append(r.para(_m(r, rule)))
        items = []
        for i in range(m):
            a, b = kv[i], kv[i + 1]
            span = f"[{u(i)}, {u(i + 1)}) = [{r.num(a)}, {r.num(b)})"
            if a == b:
                items.append(_m(r, f"{N(i, 0)}(u) = 0") + f": the span {_m(r, span)} is empty")
            else:
                closed = i == last
                cond = r.cond(a, b, closed)
                text = _m(r, f"{N(i, 0)}(u) = 1") + f" for {_m(r, cond)}, 0 otherwise"
                if closed:
                    text += " (the last non-empty span, closed on the right)"
                items.append(text)
        blocks.append(r.items(items))
        # orders 2 .. p + 1 -----------------------------------------------------------
        for q in range(1, p + 1):
            k = q + 1
            blocks.append(
                r.subheading(
                    f"Order k = {k} (degree {q}), equation (1.1)"
                    if order
                    else f"Degree {q}, equation (1.1) with k = p + 1"
                )
            )
            blocks.append(r.para(_m(r, _general(r, nt, q))))
            for i in range(m - q):
                blocks.extend(_one_function(r, nt, kv, tri, q, i, roots, last))
        # results ---------------------------------------------------------------------
        blocks.append(r.subheading("Result"))
        for f in functions:
            body = f._render(r, nt)
            blocks.append(f"\\[\n{body}\n\\]" if r.fmt == "latex" else body)
        if curve is not None:
            blocks.append(r.subheading("The curve, span by span"))
            kk = "k" if order else "p"
            total = (
                f"P(u) = sum_{{i=0}}^{{n}} {r.sub('N', 'i', kk)}(u) {r.sub('p', 'i')}"
                if r.fmt == "text"
                else rf"P(u) = \sum_{{i=0}}^{{n}} {r.sub('N', 'i', kk)}(u)\,"
                rf"{r.sub('p', 'i')}"
            )
            blocks.append(r.para(_m(r, total) + ":"))
            blocks.append(curve._render(r, nt))
        else:
            blocks.append(
                r.para(
                    f"These knots carry {n_basis} basis function(s) of degree {p}, "
                    f"fewer than the {p + 1} a curve needs (the order cannot exceed "
                    "the number of control points): no curve P(u)."
                )
            )
        return blocks

    def title_in(notation: Notation) -> str:
        return f"Cox-de Boor recursion: B-spline basis functions of {_words(p, notation)}"

    return Derivation(
        title_in(nt), functions, {"triangle": tri, "curve": curve}, nt, build, title_in
    )


def _words(p: int, nt: Notation) -> str:
    return f"order k = {p + 1} (degree {p})" if nt == "order" else f"degree p = {p}"


def _general(r: Renderer, nt: Notation, q: int) -> str:
    """(1.1) with symbolic indices, for the level of degree ``q``."""
    order = nt == "order"
    j = "k" if order else "p"
    left = r.frac(
        f"u - {r.sub('u', 'i')}",
        f"{r.sub('u', f'i+{j}-1' if order else 'i+p')} - {r.sub('u', 'i')}",
    )
    far = r.sub("u", "i+k" if order else "i+p+1")
    right = r.frac(f"{far} - u", f"{far} - {r.sub('u', 'i+1')}")
    lower = f"{j}-1"
    return (
        f"{r.sub('N', 'i', j)}(u) = {left} {r.sub('N', 'i', lower)}(u) + {right} "
        f"{r.sub('N', 'i+1', lower)}(u)"
    )


def _one_function(
    r: Renderer,
    nt: Notation,
    kv: tuple[Fraction, ...],
    tri: list[list[dict[int, Polynomial]]],
    q: int,
    i: int,
    roots: Sequence[Fraction],
    last: int,
) -> list[str]:
    """The derivation of ``N_{i,q}`` (degree ``q``) from the level below."""

    def N(i_: object, q_: int) -> str:
        return basis_name(r, i_, q_, nt)

    def u(j: object) -> str:
        return r.sub("u", j)

    a, b, c, d = kv[i], kv[i + q], kv[i + 1], kv[i + q + 1]
    lhs = f"{N(i, q)}(u)"
    lo, hi = f"{N(i, q - 1)}(u)", f"{N(i + 1, q - 1)}(u)"
    rows = [
        (
            lhs,
            f"{r.frac(f'u - {u(i)}', f'{u(i + q)} - {u(i)}')} {lo} + "
            f"{r.frac(f'{u(i + q + 1)} - u', f'{u(i + q + 1)} - {u(i + 1)}')} {hi}",
        ),
        (
            "",
            f"{r.frac(f'u - {r.pnum(a)}', f'{r.pnum(b)} - {r.pnum(a)}')} {lo} + "
            f"{r.frac(f'{r.pnum(d)} - u', f'{r.pnum(d)} - {r.pnum(c)}')} {hi}",
        ),
    ]
    dropped = []
    terms = []
    coef_left = coef_right = None
    if b == a:
        dropped.append(
            ("first", f"{u(i + q)} - {u(i)} = {r.pnum(b)} - {r.pnum(a)} = 0", N(i, q - 1))
        )
    else:
        coef_left = _coef(r, _lin(r, a, True), b - a)
        terms.append(f"{_paren(coef_left)} {lo}")
    if d == c:
        dropped.append(
            (
                "second",
                f"{u(i + q + 1)} - {u(i + 1)} = {r.pnum(d)} - {r.pnum(c)} = 0",
                N(i + 1, q - 1),
            )
        )
    else:
        coef_right = _coef(r, _lin(r, d, False), d - c)
        terms.append(f"{_paren(coef_right)} {hi}")
    if dropped:
        parts = [
            "0" if coef_left is None else f"{_paren(coef_left)} {lo}",
            "0" if coef_right is None else f"{_paren(coef_right)} {hi}",
        ]
        rows.append(("", " + ".join(parts)))
    if terms:
        rows.append(("", " + ".join(terms)))
    elif rows[-1][1] != "0":
        rows.append(("", "0"))
    blocks = [r.display(rows)]
    if dropped:
        reasons = [
            f"the {which}, as {_m(r, den)} and {_m(r, f'{name} = 0')} on every span"
            for which, den, name in dropped
        ]
        blocks.append(r.para(f"Dropped as {_m(r, '0/0 = 0')}: " + "; ".join(reasons) + "."))
    spans = tri[q][i]
    if not spans:
        if terms:  # cannot happen when multiplicities are valid, kept for safety
            blocks.append(r.para(_m(r, f"{lhs} = 0") + " on every span."))
        return blocks
    piece_rows = []
    for j, poly in spans.items():
        products = []
        for coef, below in ((coef_left, tri[q - 1][i]), (coef_right, tri[q - 1][i + 1])):
            if coef is None or j not in below:
                continue
            prev = below[j]
            if prev.degree == 0 and prev.coefficients[0] == 1:
                products.append(coef)
            else:
                shown = render_poly(prev, r, roots, (kv[j], kv[j + 1]), standalone=False)
                products.append(f"{_paren(coef)}{r.times}{_paren(shown)}")
        value = render_poly(poly, r, roots, (kv[j], kv[j + 1]))
        expr = " + ".join(products)
        rhs = expr if expr == value else f"{expr} = {value}"
        cond = r.cond(kv[j], kv[j + 1], j == last)
        piece_rows.append((lhs, f"{rhs}{r.quad}{r.for_cond(cond)}"))
    blocks.append(r.display(piece_rows))
    return blocks


def _coef(r: Renderer, num: str, den: Fraction) -> str:
    return num if den == 1 else r.frac(num, r.num(den))


# --------------------------------------------------------------------------------------
# de Casteljau
# --------------------------------------------------------------------------------------


def _is_exact(x: object) -> bool:
    if isinstance(x, bool):
        return False
    return isinstance(x, (numbers.Rational, str, Decimal))


def _as_points(points: object) -> tuple[list[list[object]], bool]:
    """``(points as lists of coordinates, whether 1-D scalars were given)``."""
    points = symbolic.check_sequence(points, "points", "points", ControlPointError)
    rows: list[list[object]] = []
    scalar = None
    for i, pt in enumerate(points):
        if i == MAX_POINTS:
            raise ControlPointError(
                f"points must number at most {MAX_POINTS} (the construction prints every "
                "one of its n (n + 1) / 2 points), got more",
                argument="points",
                rule="size_limit",
                value=i + 1,
            )
        is_scalar = isinstance(pt, (numbers.Real, str, Decimal)) and not isinstance(pt, bool)
        if scalar is None:
            scalar = is_scalar
        if is_scalar != scalar:
            raise ControlPointError(
                f"points must all be numbers or all be coordinate sequences: "
                f"points[{i}] = {pt!r} differs from points[0]",
                argument="points",
                rule="same_kind",
                value=i,
            )
        if is_scalar:
            rows.append([pt])
        elif isinstance(pt, Iterable) and not isinstance(pt, bytes):
            rows.append(list(pt))
        else:
            raise ControlPointError(
                f"points[{i}] must be a point, got {pt!r}", argument="points", rule="type", value=i
            )
        if not rows[-1]:
            raise ControlPointError(
                f"points[{i}] has no coordinates", argument="points", rule="non_empty", value=i
            )
        if len(rows[-1]) != len(rows[0]):
            raise ControlPointError(
                f"points must all have the same dimension: points[{i}] has "
                f"{len(rows[-1])} coordinates, points[0] has {len(rows[0])}",
                argument="points",
                rule="same_dimension",
                value=i,
            )
    if not rows:
        raise ControlPointError(
            "points must contain at least one point, got none",
            argument="points",
            rule="non_empty",
            value=0,
        )
    return rows, bool(scalar)


def _to_float(x: object, name: str, error: type[ParameterError] | type[ControlPointError]) -> float:
    if isinstance(x, bool):
        raise error(f"{name} must be a number, got the bool {x!r}")
    try:
        v = float(Fraction(x.strip())) if isinstance(x, str) else float(x)  # type: ignore[arg-type]
    except (TypeError, ValueError, ZeroDivisionError):
        raise error(f"{name} must be a number, got {x!r}") from None
    if not math.isfinite(v):
        raise error(f"{name} must be finite, got {v!r}")
    return v


def de_casteljau(points: Sequence[Any], u: ExactLike) -> Derivation:
    """De Casteljau's construction at ``u``, every level, as the notes draw it.

    Each new point divides the segment between two neighbouring points of the
    level above in the ratio ``u : 1 - u``:
    ``P_i^r = (1 - u) P_i^(r-1) + u P_(i+1)^(r-1)``; the last level is ``P(u)``.

    Parameters
    ----------
    points : sequence of points
        ``P_0 .. P_n``; each a sequence of coordinates (any dimension), or a number
        (a 1-D curve).
    u : number
        In ``[0, 1]``.

    Returns
    -------
    Derivation
        ``result`` is ``P(u)`` (a tuple of coordinates, or a number for 1-D input);
        ``data["levels"]`` every level, ``data["exact"]`` whether Fractions were
        used. The arithmetic is exact (Fractions) when ``u`` and every coordinate
        are ints, Fractions, Decimals or strings; floats otherwise.

    Raises
    ------
    ControlPointError, DomainError, ParameterError

    Examples
    --------
    >>> d = de_casteljau([(0, 0), (1, 2), (3, 2)], "0.25")
    >>> d.result
    (Fraction(9, 16), Fraction(7, 8))
    >>> print(d)  # doctest: +ELLIPSIS
    De Casteljau's algorithm at u = 1/4
    ...
    - P_0^1 = 3/4 (0, 0) + 1/4 (1, 2) = (1/4, 1/2)
    ...
    """
    rows, scalar = _as_points(points)
    exact = _is_exact(u) and all(_is_exact(x) for row in rows for x in row)
    t: Number
    pts: list[tuple[Number, ...]]
    if exact:
        t = as_exact(u, "u", ParameterError)
        pts = [
            tuple(as_exact(x, f"points[{i}][{j}]", ControlPointError) for j, x in enumerate(row))
            for i, row in enumerate(rows)
        ]
    else:
        t = _to_float(u, "u", ParameterError)
        pts = [
            tuple(_to_float(x, f"points[{i}][{j}]", ControlPointError) for j, x in enumerate(row))
            for i, row in enumerate(rows)
        ]
    if not 0 <= t <= 1:
        raise DomainError(
            f"u must lie in the Bezier domain [0, 1], got {u!r}; de Casteljau's "
            "construction outside it is extrapolation",
            argument="u",
            rule="in_domain",
            value=t,
        )
    s = 1 - t
    levels: list[list[tuple[Number, ...]]] = [pts]
    while len(levels[-1]) > 1:
        prev = levels[-1]
        levels.append(
            [
                tuple(s * x + t * y for x, y in zip(prev[i], prev[i + 1]))
                for i in range(len(prev) - 1)
            ]
        )
    final = levels[-1][0]
    result: Any = final[0] if scalar else final
    n = len(pts) - 1

    def num(r: Renderer, x: Number) -> str:
        return r.num(x) if isinstance(x, Fraction) else format(x, ".15g")

    def point(r: Renderer, pt: tuple[Number, ...]) -> str:
        if scalar:
            return num(r, pt[0])
        return r.vec(num(r, x) for x in pt)

    def build(r: Renderer, nt: Notation) -> list[str]:
        def P(i: object, lev: object) -> str:
            return r.sup(r.sub("P", i), lev)

        blocks = [
            r.para(
                f"Degree {_m(r, f'n = {n}')} ({n + 1} control points). Each new point "
                "divides the segment between two neighbouring points of the level "
                "above in the ratio "
                + _m(r, f"u : 1 - u = {num(r, t)} : {num(r, s)}")
                + ": "
                + _m(
                    r,
                    f"{P('i', 'r')} = (1 - u) {P('i', 'r-1')} + u {P('i+1', 'r-1')}",
                )
                + "."
            ),
            r.subheading("Level 0: the control points"),
            r.items(
                [_m(r, f"{P(i, 0)} = {r.sub('P', i)} = {point(r, pt)}") for i, pt in enumerate(pts)]
            ),
        ]
        if scalar:
            sp = r.times  # 3/4 * 2: numbers are not juxtaposed
        else:
            sp = " " if r.fmt == "text" else r"\,"  # 3/4 (1, 2)
        for lev in range(1, len(levels)):
            blocks.append(r.subheading(f"Level {lev}"))
            items = []
            for i, pt in enumerate(levels[lev]):
                a, b = levels[lev - 1][i], levels[lev - 1][i + 1]
                lhs = f"{num(r, s)}{sp}{point(r, a)} + {num(r, t)}{sp}{point(r, b)}"
                items.append(_m(r, f"{P(i, lev)} = {lhs} = {point(r, pt)}"))
            blocks.append(r.items(items))
        blocks.append(
            r.para(
                _m(r, f"P({num(r, t)}) = {P(0, n)} = {point(r, final)}")
                + (" (exact)." if exact else " (floating point).")
            )
        )
        return blocks

    title = f"De Casteljau's algorithm at u = {num(RENDERERS['text'], t)}"
    return Derivation(title, result, {"levels": levels, "exact": exact, "u": t}, "degree", build)
