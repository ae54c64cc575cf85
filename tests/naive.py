"""A naive reference for the tests only: the formulas of the notes, written literally.

Nothing here is fast or clever, and nothing here calls knotwork: it is the independent
source of expected values for ``test_properties.py`` (and a second opinion next to
scipy). Pure Python floats, ``math.comb``, plain recursion.

- :func:`cox_de_boor` is the recursion (1.1) / (1.2) of the notes, ``N_{i,p}(u)`` with
  degree ``p`` (the notes' order is ``k = p + 1``) and the convention ``0/0 = 0``. Spans
  are half-open ``[t_i, t_{i+1})`` (the notes' closed interval in (1.2) is an erratum:
  it counts a knot in two spans), except that the last non-empty span that ends at the
  domain's end ``t_n`` is closed on the right, so ``u = t_n`` evaluates; the same is
  done at the end of the knot range ``t_m``.
- :func:`bspline_point` is the literal sum ``sum_i N_{i,p}(u) P_i`` over all ``i``.
- :func:`de_casteljau` is the literal triangle of repeated ``u : 1 - u`` divisions.
- :func:`bernstein_point` is ``sum_i C(n, i) u^i (1 - u)^(n - i) P_i`` with ``math.comb``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from fractions import Fraction

Point = list[float]


def _ratio(num: float, den: float) -> float:
    """``num / den`` with the notes' convention ``0/0 = 0`` (a zero-length span)."""
    if den == 0.0:
        return 0.0
    return num / den


def domain_end(knots: Sequence[float], degree: int) -> float:
    """``t_n`` with ``n = m - degree``: where a degree-``degree`` curve's domain ends."""
    return float(knots[len(knots) - 1 - degree])


def _closing_end(knots: Sequence[float], end: float, u: float) -> float | None:
    """The point ``u`` is at where a span must be closed on the right, if any."""
    if u == end:
        return end
    if u == knots[-1]:
        return float(knots[-1])
    return None


def degree0(knots: Sequence[float], i: int, u: float, end: float) -> float:
    """``N_{i,0}(u)``: 1 on the half-open span ``[t_i, t_{i+1})``.

    At ``u == end`` (the domain's end) or ``u == t_m`` only the last non-empty span that
    ends there counts, closed on the right, so every ``u`` lies in exactly one span.
    """
    lo, hi = knots[i], knots[i + 1]
    closing = _closing_end(knots, end, u)
    if closing is not None:
        return 1.0 if lo < hi == closing else 0.0
    return 1.0 if lo <= u < hi else 0.0


def cox_de_boor(
    knots: Sequence[float], i: int, p: int, u: float, end: float | None = None
) -> float:
    """``N_{i,p}(u)`` by the literal recursion (1.1) / (1.2), ``0/0 = 0``.

    ``end`` is where the right-closed span sits; it defaults to the domain's end of a
    degree-``p`` curve. Pass the top degree's ``end`` when evaluating lower degrees of
    one triangle, so that every row uses the same degree-0 functions.
    """
    t = [float(x) for x in knots]
    if end is None:
        end = domain_end(t, p)
    return _cdb(t, i, p, float(u), end)


def _cdb(t: list[float], i: int, p: int, u: float, end: float) -> float:
    if p == 0:
        return degree0(t, i, u, end)
    left = _ratio(u - t[i], t[i + p] - t[i]) * _cdb(t, i, p - 1, u, end)
    right = _ratio(t[i + p + 1] - u, t[i + p + 1] - t[i + 1]) * _cdb(t, i + 1, p - 1, u, end)
    return left + right


def basis_row(knots: Sequence[float], p: int, u: float, end: float | None = None) -> list[float]:
    """All ``N_{i,p}(u)``, ``i = 0 .. len(knots) - p - 2``."""
    n = len(knots) - p - 1
    return [cox_de_boor(knots, i, p, u, end) for i in range(n)]


def basis_derivative(knots: Sequence[float], i: int, p: int, u: float, order: int) -> float:
    """``d^order/du^order N_{i,p}(u)`` by the literal derivative recursion.

    ``N'_{i,p} = p N_{i,p-1} / (t_{i+p} - t_i) - p N_{i+1,p-1} / (t_{i+p+1} - t_{i+1})``
    (The NURBS Book, eq. (2.7)), ``0/0 = 0``, the lower-degree functions closed at the
    degree-``p`` domain's end (one set of spans for the whole evaluation).
    """
    t = [float(x) for x in knots]
    return _dcdb(t, i, p, float(u), order, domain_end(t, p))


def _dcdb(t: list[float], i: int, p: int, u: float, order: int, end: float) -> float:
    if order == 0:
        return _cdb(t, i, p, u, end)
    if p == 0:
        return 0.0
    a = _ratio(p, t[i + p] - t[i]) * _dcdb(t, i, p - 1, u, order - 1, end)
    b = _ratio(p, t[i + p + 1] - t[i + 1]) * _dcdb(t, i + 1, p - 1, u, order - 1, end)
    return a - b


def bspline_point(
    knots: Sequence[float], control: Sequence[Sequence[float]], p: int, u: float
) -> Point:
    """``sum_i N_{i,p}(u) P_i`` over every ``i`` (no span search, no de Boor)."""
    dim = len(control[0])
    out = [0.0] * dim
    for i, point in enumerate(control):
        n = cox_de_boor(knots, i, p, u)
        for d in range(dim):
            out[d] += n * float(point[d])
    return out


def de_casteljau(control: Sequence[Sequence[float]], u: float) -> list[list[Point]]:
    """Every level of the triangle: level 0 the points, each next level ``(1-u) a + u b``."""
    levels = [[[float(x) for x in point] for point in control]]
    while len(levels[-1]) > 1:
        prev = levels[-1]
        levels.append(
            [[(1.0 - u) * a + u * b for a, b in zip(p, q)] for p, q in zip(prev, prev[1:])]
        )
    return levels


def bernstein(n: int, i: int, u: float) -> float:
    """``B_{n,i}(u) = n! / (i! (n-i)!) u^i (1-u)^(n-i)``."""
    return math.comb(n, i) * u**i * (1.0 - u) ** (n - i)


def bernstein_point(control: Sequence[Sequence[float]], u: float) -> Point:
    """``sum_i B_{n,i}(u) P_i``."""
    n = len(control) - 1
    dim = len(control[0])
    out = [0.0] * dim
    for i, point in enumerate(control):
        b = bernstein(n, i, u)
        for d in range(dim):
            out[d] += b * float(point[d])
    return out


# Exact rational arithmetic (fractions.Fraction): the judge of the kernels' accuracy.
# Every float converts to a Fraction exactly, so these are the true values of the curve
# the floats define, inside the domain and outside it (extrapolation continues the end
# spans' polynomials), with no rounding anywhere.


def exact_span(knots: Sequence[Fraction], p: int, u: Fraction) -> int:
    """The span of ``u`` as the library defines it (The NURBS Book, A2.1, by a scan):
    the largest ``k`` in ``p .. n - 1`` with ``t_k <= u < t_{k+1}``; at or past
    ``t_n`` the last non-empty span, before ``t_p`` the first non-empty one."""
    n = len(knots) - p - 1
    spans = [k for k in range(p, n) if knots[k] < knots[k + 1]]
    if u >= knots[n]:
        return spans[-1]
    if u < knots[p]:
        return spans[0]
    return next(k for k in spans if knots[k] <= u < knots[k + 1])


def exact_de_boor(
    knots: Sequence[Fraction], control: Sequence[Sequence[Fraction]], p: int, u: Fraction
) -> list[Fraction]:
    """De Boor's algorithm (The NURBS Book, eq. (5.8) / A3.1 by knot insertion), literally
    and exactly: ``d_i <- (1 - a) d_{i-1} + a d_i``, ``a = (u - t_i) / (t_{i+p+1-r} - t_i)``."""
    k = exact_span(knots, p, u)
    d = [list(control[j]) for j in range(k - p, k + 1)]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = j + k - p
            a = (u - knots[i]) / (knots[i + p + 1 - r] - knots[i])
            d[j] = [(1 - a) * x + a * y for x, y in zip(d[j - 1], d[j])]
    return d[p]


def exact_derivative_curve(
    knots: Sequence[Fraction], control: Sequence[Sequence[Fraction]], p: int
) -> tuple[list[Fraction], list[list[Fraction]], int]:
    """The derivative curve, eq. (3.8): ``Q_i = p (P_{i+1} - P_i) / (t_{i+p+1} - t_{i+1})``
    on ``t_1 .. t_{m-1}``, a function of empty support (``0/0``) kept with ``Q_i = 0``."""
    if p == 0:
        return list(knots), [[Fraction(0)] * len(control[0]) for _ in control], 0
    q = []
    for i in range(len(control) - 1):
        h = knots[i + p + 1] - knots[i + 1]
        q.append(
            [p * (b - a) / h if h else Fraction(0) for a, b in zip(control[i], control[i + 1])]
        )
    return list(knots[1:-1]), q, p - 1


def exact_bspline(
    knots: Sequence[float],
    control: Sequence[Sequence[float]],
    p: int,
    u: float,
    order: int = 0,
) -> list[Fraction]:
    """The ``order``-th derivative of the B-spline at ``u``, exactly (any ``u``: the end
    spans' polynomials continue outside the domain)."""
    key = (tuple(map(float, knots)), tuple(tuple(map(float, row)) for row in control), p)
    t, c, q = _derivative_chain(key, order)
    # The derivative curve keeps the domain [t_p, t_n] of the curve, so the spans agree.
    return exact_de_boor(t, c, q, Fraction(u))


@functools.lru_cache(maxsize=256)
def _derivative_chain(
    key: tuple[tuple[float, ...], tuple[tuple[float, ...], ...], int], order: int
) -> tuple[list[Fraction], list[list[Fraction]], int]:
    """The ``order``-th derivative curve, exactly, kept for the next parameters."""
    knots, control, p = key
    if order == 0:
        return [Fraction(x) for x in knots], [[Fraction(x) for x in row] for row in control], p
    return exact_derivative_curve(*_derivative_chain(key, order - 1))


def exact_bezier(control: Sequence[Sequence[float]], u: float) -> list[Fraction]:
    """``sum_i C(n, i) u^i (1 - u)^(n - i) P_i`` exactly."""
    n = len(control) - 1
    x = Fraction(u)
    out = [Fraction(0)] * len(control[0])
    for i, row in enumerate(control):
        b = math.comb(n, i) * x**i * (1 - x) ** (n - i)
        out = [o + b * Fraction(v) for o, v in zip(out, row)]
    return out


def exact_abs_sum(
    knots: Sequence[float], control: Sequence[Sequence[float]], p: int, u: float
) -> list[Fraction]:
    """``sum_i |N_i(u) P_i|`` per coordinate, exactly: the scale of the accuracy bounds
    (``N_i`` the basis functions of the span of ``u``, continued outside the domain)."""
    t = [Fraction(x) for x in knots]
    x = Fraction(u)
    k = exact_span(t, p, x)
    dim = len(control[0])
    out = [Fraction(0)] * dim
    for j in range(k - p, k + 1):
        unit = [[Fraction(int(i == j))] for i in range(len(control))]
        nj = exact_de_boor(t, unit, p, x)[0]
        out = [o + abs(nj * Fraction(control[j][d])) for d, o in enumerate(out)]
    return out


def exact_bound_scale(
    knots: Sequence[float], control: Sequence[Sequence[float]], p: int, u: float, order: int
) -> Fraction:
    """The scale ``M`` of the kernels' documented bound (docs/accuracy.md) for the
    ``order``-th derivative at ``u``: ``max(1, |x|)^q max_r |Q|_r`` over the ``q + 1``
    control points of the span of ``u`` of the derivative curve (degree ``q = p -
    order``), where ``|Q|`` is eq. (3.8) with ``|P_{i+1}| + |P_i|`` for the difference
    (so ``|Q| = |P|`` for the curve itself) and ``x = (2u - t_k - t_{k+1}) / (t_{k+1} -
    t_k)`` the local parameter, in ``[-1, 1]`` on the span."""
    t = [Fraction(x) for x in knots]
    c = [[abs(Fraction(x)) for x in row] for row in control]
    q = p
    for _ in range(order):
        if q == 0:
            return Fraction(0)
        nxt = []
        for i in range(len(c) - 1):
            h = t[i + q + 1] - t[i + 1]
            nxt.append([q * (a + b) / h if h else Fraction(0) for a, b in zip(c[i], c[i + 1])])
        t, c, q = t[1:-1], nxt, q - 1
    x = Fraction(u)
    k = exact_span(t, q, x)
    local = abs((2 * x - t[k] - t[k + 1]) / (t[k + 1] - t[k]))
    return max(Fraction(1), local) ** q * max(max(row) for row in c[k - q : k + 1])


def knot_parameters(knots: Sequence[float], p: int) -> list[float]:
    """The parameters the kernels are judged at: each knot of the domain and the floats
    one ulp either side (``math.nextafter``), a few points between, and a few outside
    the domain (extrapolation)."""
    n = len(knots) - p - 1
    a, b = float(knots[p]), float(knots[n])
    us: set[float] = set()
    for t in knots[p : n + 1]:
        us |= {float(t), math.nextafter(t, -math.inf), math.nextafter(t, math.inf)}
    us |= {a + (b - a) * f for f in (0.1, 0.37, 0.5, 0.93)}
    us |= {a - 0.3 * (b - a), b + 0.25 * (b - a), a - 2.0 * (b - a)}
    return sorted(us)


# --- rational curves, exactly (The NURBS Book, eq. (4.2) and A4.1) -------------------


def _exact_degree0(t: Sequence[Fraction], i: int, u: Fraction, end: Fraction) -> Fraction:
    """``N_{i,0}(u)`` exactly, with the spans of :func:`degree0`."""
    lo, hi = t[i], t[i + 1]
    if u in (end, t[-1]):
        return Fraction(1 if lo < hi == u else 0)
    return Fraction(1 if lo <= u < hi else 0)


def _exact_cdb(t: Sequence[Fraction], i: int, p: int, u: Fraction, end: Fraction) -> Fraction:
    """The recursion (1.1) / (1.2) in exact rationals, ``0/0 = 0``."""
    if p == 0:
        return _exact_degree0(t, i, u, end)
    left = t[i + p] - t[i]
    right = t[i + p + 1] - t[i + 1]
    a = (u - t[i]) / left * _exact_cdb(t, i, p - 1, u, end) if left else Fraction(0)
    b = (t[i + p + 1] - u) / right * _exact_cdb(t, i + 1, p - 1, u, end) if right else Fraction(0)
    return a + b


def exact_rational_basis(
    knots: Sequence[float], p: int, weights: Sequence[float], u: float
) -> list[Fraction]:
    """``R_{i,p}(u) = N_{i,p}(u) w_i / sum_j N_{j,p}(u) w_j`` (eq. (4.2)) exactly, every
    ``N`` by the literal recursion; a row whose every ``N`` vanishes is zero."""
    t = [Fraction(x) for x in knots]
    end = t[len(t) - 1 - p]
    x = Fraction(u)
    weighted = [
        _exact_cdb(t, i, p, x, end) * Fraction(w) for i, w in zip(range(len(t) - p - 1), weights)
    ]
    total = sum(weighted, Fraction(0))
    return [r / total if total else Fraction(0) for r in weighted]


def exact_rational_net(
    knots: Sequence[float],
    control: Sequence[Sequence[float]],
    weights: Sequence[float],
    p: int,
    u: float,
) -> tuple[int, list[list[list[Fraction]]], list[list[list[Fraction]]]]:
    """``(span, homogeneous, projected)``: every level of de Boor's algorithm on the
    points ``(w_i P_i, w_i)`` (A4.1 with eq. (5.8) kept level by level), exactly, and
    each point projected by ``x / w``. Level ``r`` holds the points
    ``i = span - p + r ..= span``."""
    t = [Fraction(x) for x in knots]
    x = Fraction(u)
    k = exact_span(t, p, x)
    h = [
        [Fraction(c) * Fraction(w) for c in row] + [Fraction(w)] for row, w in zip(control, weights)
    ]
    d = [list(h[j]) for j in range(k - p, k + 1)]
    levels = [[list(row) for row in d]]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = j + k - p
            a = (x - t[i]) / (t[i + p + 1 - r] - t[i])
            d[j] = [(1 - a) * y0 + a * y1 for y0, y1 in zip(d[j - 1], d[j])]
        levels.append([list(row) for row in d[r:]])
    projected = [[[c / row[-1] for c in row[:-1]] for row in level] for level in levels]
    return k, levels, projected
