"""SVG paths through `svgelements <https://github.com/meerk40t/svgelements>`_
(``pip install knotwork[svg]``).

Reading: every ``<path>`` (commands ``M L H V C S Q T A Z``, absolute and relative)
and every basic shape (``rect``, ``circle``, ``ellipse``, ``line``, ``polyline``,
``polygon``) becomes one curve per subpath, in the user coordinates of the root
``<svg>`` (every ``transform`` of the element and its groups applied, not the root's
viewBox-to-viewport scaling). Lines, quadratic and cubic Beziers are joined exactly
into a B-spline of the subpath's highest degree (lower pieces degree-elevated); a
subpath with an elliptical arc is a NURBS curve whose arcs are exact rational
quadratics (the W3C's endpoint-to-centre conversion, SVG 1.1 appendix F.6.5, done
here from the arc's own parameters). Piece ``i`` of a subpath has the parameters
``[i, i + 1]`` (an arc of several quarter turns is split evenly in it). Text and
images are listed in a :class:`~knotwork.io.SkippedContentWarning`.

Writing: one ``<path>`` per 2-D curve, each Bezier piece as ``L``, ``Q`` or ``C``
(coordinates written to full precision, the y axis pointing down as SVG's does).
Rational pieces and pieces of degree above 3 cannot be path commands: they are
refused, or, given ``tol``, approximated by cubics within ``tol`` (see
:func:`cubic_pieces`; the bound is returned).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from typing import Any, NamedTuple

import numpy as np

from ..curves import NURBS, Bezier, BSpline
from ..errors import FormatError, ParameterError
from ._common import (
    Curve,
    build,
    check_readable,
    fault,
    finite_points,
    need_dims,
    peer_fault,
    replace_atomically,
    warn_skipped,
)

__all__ = ["Approximation", "cubic_pieces", "path_data", "read", "write"]


def _svgelements() -> Any:
    try:
        import svgelements
    except ImportError:
        raise ImportError(
            "reading and writing .svg files needs svgelements: pip install 'knotwork[svg]'"
        ) from None
    return svgelements


# --- reading -------------------------------------------------------------------------------


class _Piece(NamedTuple):
    """A Bezier piece: control points (n, 2) and weights, None when polynomial."""

    points: np.ndarray
    weights: np.ndarray | None


def read(path: Any) -> list[Curve]:
    """Every subpath of every path and shape in the SVG file at ``path``, in file order.

    Raises
    ------
    FormatError
        For a file svgelements cannot parse (not XML, truncated) or a path whose data
        are malformed or non-finite, naming the path, the element and the rule.
    OSError
        Naming the path, for a file that cannot be read (before svgelements parses anything).

    Examples
    --------
    >>> import os, tempfile, knotwork as kw
    >>> path = os.path.join(tempfile.mkdtemp(), "a.svg")
    >>> with open(path, "w") as f:
    ...     _ = f.write('<svg xmlns="http://www.w3.org/2000/svg">'
    ...                 '<path d="M 0 0 C 1 2 3 2 4 0 A 2 2 0 0 1 0 0 Z"/></svg>')
    >>> (c,) = kw.io.load_all(path)
    >>> c
    <NURBS degree=3 dim=2 n_control=10 domain=[0, 2]>
    >>> c(1.5).round(12).tolist()  # the arc's midpoint, the circle's lowest point
    [2.0, 2.0]
    """
    se = _svgelements()
    name = check_readable(path)
    try:
        doc = se.SVG.parse(name, reify=False)
        elements = list(doc.elements())
        user = ~se.Matrix(doc.viewbox_transform)
    except OSError:
        raise
    except Exception as exc:  # ParseError, ValueError, RecursionError...
        raise peer_fault(name, "svgelements", exc, "svg_syntax") from None
    curves: list[Curve] = []
    skipped: list[str] = []
    for index, e in enumerate(elements):
        if isinstance(e, (se.Text, se.Image)):
            skipped.append(type(e).__name__.lower())
        elif isinstance(e, se.Shape):
            where = f"<{e.values.get('tag', 'path')}> element #{index}" + (
                f" (id {e.id!r})" if e.id else ""
            )
            matrix = e.transform * user
            for sub, pieces in enumerate(_subpaths(se, name, where, e)):
                curves.append(_built(name, f"{where}, subpath {sub}", pieces, matrix))
    warn_skipped(name, skipped)
    return curves


def _built(name: str, where: str, pieces: list[list[_Piece]], matrix: Any) -> Curve:
    return build(name, where, lambda: _curve(pieces, matrix))


def _raw_path_class(se: Any) -> Any:
    """svgelements' Path, keeping each arc's own parameters (rx, ry, rotation, flags):
    its Arc segments hold a centre computed with a loss of half the digits where the
    radii are scaled up (F.6.6), which knotwork recomputes exactly."""

    class RawPath(se.Path):  # type: ignore[misc]
        def arc(self, *args: Any, relative: bool = False, **kwargs: Any) -> Any:
            for i in range(0, len(args), 6):
                super().arc(*args[i : i + 6], relative=relative, **kwargs)
                self[-1].knotwork_raw = tuple(args[i : i + 5])
            return self

    return RawPath


def _segments(se: Any, name: str, where: str, e: Any) -> Any:
    if isinstance(e, se.Path):
        d = e.values.get("d")
        if d is None:
            return list(e)
        try:
            return list(_raw_path_class(se)(d))
        except Exception as exc:
            raise fault(
                name, where, f"malformed path data ({type(exc).__name__}: {exc})", "path_data"
            ) from None
    try:
        return list(se.Path(e))
    except Exception as exc:
        raise fault(
            name, where, f"malformed shape ({type(exc).__name__}: {exc})", "shape"
        ) from None


def _subpaths(se: Any, name: str, where: str, e: Any) -> list[list[list[_Piece]]]:
    """The pieces of each subpath, grouped by path segment."""
    out: list[list[list[_Piece]]] = []
    current: list[list[_Piece]] = []
    for seg in _segments(se, name, where, e):
        if isinstance(seg, se.Move):
            if current:
                out.append(current)
            current = []
            continue
        got = _pieces_of(se, name, where, seg)
        if got:
            current.append(got)
    if current:
        out.append(current)
    return out


def _xy(name: str, where: str, *points: Any) -> np.ndarray:
    return finite_points(name, where, "coordinates", [(p.x, p.y) for p in points], 2)


def _pieces_of(se: Any, name: str, where: str, seg: Any) -> list[_Piece]:
    if isinstance(seg, se.Linear):  # Line and Close
        pts = _xy(name, where, seg.start, seg.end)
        gap = float(np.abs(pts[1] - pts[0]).max())
        # A Close over a rounding gap (a basic shape's arcs end a few ulps off their
        # start) is no segment; an explicit L of any length is one.
        if gap == 0 or (isinstance(seg, se.Close) and gap <= 1e-12 * _size(pts)):
            return []
        return [_Piece(pts, None)]
    if isinstance(seg, se.QuadraticBezier):
        return [_Piece(_xy(name, where, seg.start, seg.control, seg.end), None)]
    if isinstance(seg, se.CubicBezier):
        return [_Piece(_xy(name, where, seg.start, seg.control1, seg.control2, seg.end), None)]
    if isinstance(seg, se.Arc):
        return _arc(name, where, seg)
    raise fault(name, where, f"unknown path segment {type(seg).__name__}", "segment")


def _size(points: np.ndarray) -> float:
    return max(1.0, float(np.abs(points).max()))


def _arc(name: str, where: str, seg: Any) -> list[_Piece]:
    ends = _xy(name, where, seg.start, seg.end)
    if np.array_equal(ends[0], ends[1]):
        return []  # F.6.2: an arc to its own start point is omitted
    raw = getattr(seg, "knotwork_raw", None)
    if raw is not None:
        rx, ry, phi = abs(float(raw[0])), abs(float(raw[1])), float(raw[2])
        axes = _endpoint_to_center(ends[0], ends[1], rx, ry, phi, bool(raw[3]), bool(raw[4]))
        if axes is None:
            return [_Piece(ends, None)]  # F.6.2: a zero radius makes a straight line
        c, x, y, t0, t1 = axes
    else:  # a basic shape's quarter arcs: centre and axes exact as given
        c, px, py = _xy(name, where, seg.center, seg.prx, seg.pry)
        x, y = px - c, py - c
        t0 = _angle_of(ends[0] - c, x, y)
        t1 = t0 + float(seg.sweep)
    arc = NURBS.elliptic_arc(c, x, y, t0, t1)
    pieces = [_Piece(p.control_points.copy(), p.weights) for p in arc.to_beziers()]
    pieces[0].points[0] = ends[0]  # the end points exactly as the path gives them
    pieces[-1].points[-1] = ends[1]
    return pieces


def _endpoint_to_center(
    p1: np.ndarray, p2: np.ndarray, rx: float, ry: float, phi: float, large: bool, sweep: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray, float, float] | None:
    """SVG 1.1, F.6.5 and F.6.6: centre, the two semi-axis vectors, start and end angle."""
    if rx == 0 or ry == 0:
        return None
    cos, sin = math.cos(math.radians(phi)), math.sin(math.radians(phi))
    dx, dy = (p1 - p2) / 2
    x1, y1 = cos * dx + sin * dy, -sin * dx + cos * dy
    lam = (x1 / rx) ** 2 + (y1 / ry) ** 2
    if lam >= 1:  # F.6.6: radii too small, scaled up: the centre is the chord's midpoint
        rx, ry = rx * math.sqrt(lam), ry * math.sqrt(lam)
        cx, cy = 0.0, 0.0
    else:
        num = (rx * ry) ** 2 - (rx * y1) ** 2 - (ry * x1) ** 2
        den = (rx * y1) ** 2 + (ry * x1) ** 2
        k = math.sqrt(max(0.0, num / den)) * (-1 if large == sweep else 1)
        cx, cy = k * rx * y1 / ry, -k * ry * x1 / rx
    center = np.array([cos * cx - sin * cy, sin * cx + cos * cy]) + (p1 + p2) / 2
    ux, uy = (x1 - cx) / rx, (y1 - cy) / ry
    vx, vy = (-x1 - cx) / rx, (-y1 - cy) / ry
    t0 = math.atan2(uy, ux)
    dt = math.atan2(ux * vy - uy * vx, ux * vx + uy * vy)
    if sweep and dt <= 0:
        dt += 2 * math.pi
    elif not sweep and dt >= 0:
        dt -= 2 * math.pi
    x_axis = rx * np.array([cos, sin])
    y_axis = ry * np.array([-sin, cos])
    return center, x_axis, y_axis, t0, t0 + dt


def _angle_of(v: np.ndarray, x: np.ndarray, y: np.ndarray) -> float:
    """``t`` with ``v = cos(t) x + sin(t) y``."""
    a, b = np.linalg.solve(np.column_stack([x, y]), v)
    return math.atan2(b, a)


def _curve(segments: list[list[_Piece]], matrix: Any) -> Curve:
    """The subpath's pieces joined into one curve, then mapped by the element's matrix."""
    pieces = [p for seg in segments for p in seg]
    degree = max(len(p.points) - 1 for p in pieces)
    breaks = [0.0]
    for i, seg in enumerate(segments):
        breaks.extend(i + j / len(seg) for j in range(1, len(seg) + 1))
    scale = max(1.0, max(float(np.abs(p.points).max()) for p in pieces))
    tol = 1e-12 * scale
    m = np.array([[matrix.a, matrix.c], [matrix.b, matrix.d]], dtype=float)
    offset = np.array([matrix.e, matrix.f], dtype=float)
    if all(p.weights is None for p in pieces):
        beziers = [_elevated(Bezier(p.points), degree) for p in pieces]
        curve: Curve = BSpline.from_beziers(beziers, breaks, tol=tol)
    else:
        degree = max(degree, 2)
        rational = []
        for p in pieces:
            q = len(p.points) - 1
            w = np.ones(q + 1) if p.weights is None else p.weights
            n = NURBS([0.0] * (q + 1) + [1.0] * (q + 1), p.points, q, weights=w)
            rational.append(n.elevate(degree - q) if q < degree else n)
        curve = NURBS.from_beziers(rational, breaks, tol=tol)
    return curve.transform(m, offset)


def _elevated(b: Bezier, degree: int) -> Bezier:
    return b.elevate(degree - b.degree) if b.degree < degree else b


# --- writing -------------------------------------------------------------------------------


class Approximation(NamedTuple):
    """Cubic Beziers (control points ``(4, 2)`` each), the parameter interval of the
    piece each replaces (in order, covering ``[0, 1]``), and the bound: every cubic
    ``C_k`` satisfies ``|C_k(s) - R(t0 + s (t1 - t0))| <= bound`` for ``s`` in ``[0, 1]``."""

    cubics: list[np.ndarray]
    intervals: list[tuple[float, float]]
    bound: float


#: How many halvings :func:`cubic_pieces` may make of one piece before it gives up.
MAX_DEPTH = 24


def cubic_pieces(points: Any, weights: Any, tol: float) -> Approximation:
    """Cubic Beziers within ``tol`` of the (rational) Bezier piece ``points, weights``.

    Each cubic is the Hermite cubic of the piece: the same end points and end
    derivatives. Its distance from the piece is bounded, not sampled: with ``A(t)`` the
    piece's homogeneous numerator and ``w(t)`` its weight function, ``R - C =
    (A - w C) / w``; ``A - w C`` is a Bezier curve of degree ``p + 3`` (Bernstein
    products, Farouki and Rajan 1988) lying in the hull of its control points, and
    ``w(t)`` is at least its smallest control value, both taken on 8 subintervals (de
    Casteljau) so that the hulls hug the functions. A piece whose bound exceeds ``tol``
    is halved (de Casteljau on the homogeneous points) and each half treated the same way.

    Raises
    ------
    FormatError
        (rule ``"svg_tolerance"``) when ``MAX_DEPTH`` halvings do not reach ``tol``.

    Examples
    --------
    A quarter circle within 1e-6 (the bound holds at equal parameters, so it is no
    tighter than the cubic's parametrisation allows):

    >>> import math
    >>> w = math.sqrt(0.5)
    >>> fit = cubic_pieces([[1, 0], [1, 1], [0, 1]], [1, w, 1], 1e-6)
    >>> len(fit.cubics), fit.bound < 1e-6
    (16, True)
    """
    pts = np.asarray(points, dtype=float)
    w = np.asarray(weights, dtype=float)
    stack = [(np.column_stack([pts * w[:, None], w]), 0, 0.0, 1.0)]
    out: list[np.ndarray] = []
    intervals: list[tuple[float, float]] = []
    worst = 0.0
    while stack:
        hom, depth, t0, t1 = stack.pop()
        cubic, bound = _hermite(hom)
        if bound <= tol:
            out.append(cubic)
            intervals.append((t0, t1))
            worst = max(worst, bound)
            continue
        if depth >= MAX_DEPTH:
            raise FormatError(
                f"a piece could not be brought within tol = {tol} by {MAX_DEPTH} halvings "
                f"(bound {bound:.3g})",
                argument="tol",
                rule="svg_tolerance",
                value=tol,
            )
        left, right = _halves(hom)
        mid = (t0 + t1) / 2
        stack.append((right, depth + 1, mid, t1))
        stack.append((left, depth + 1, t0, mid))
    return Approximation(out, intervals, worst)


def _hermite(hom: np.ndarray) -> tuple[np.ndarray, float]:
    p = len(hom) - 1
    w = hom[:, -1]
    pts = hom[:, :-1] / w[:, None]
    d0 = p * w[1] / w[0] * (pts[1] - pts[0])
    d1 = p * w[-2] / w[-1] * (pts[-1] - pts[-2])
    cubic = np.array([pts[0], pts[0] + d0 / 3, pts[-1] - d1 / 3, pts[-1]])
    diff = _product(hom[:, :-1], np.ones((4, 1))) - _product(w[:, None], cubic)
    top = max(float(np.linalg.norm(q, axis=1).max()) for q in _split(diff, _HULL_LEVELS))
    low = min(float(q.min()) for q in _split(w[:, None], _HULL_LEVELS))
    return cubic, top / low


#: How often the difference and the weight function are halved before their control
#: points are taken as bounds: each halving brings the hull closer to the function
#: (quadratically), so the bound is tight without costing many more cubics.
_HULL_LEVELS = 3


def _split(coeffs: np.ndarray, levels: int) -> list[np.ndarray]:
    """The Bezier function's control points on ``2**levels`` equal parameter intervals."""
    parts = [coeffs]
    for _ in range(levels):
        parts = [half for part in parts for half in _halves(part)]
    return parts


def _product(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of the product of two Bezier functions (rows: coefficients):
    ``c_k = sum_{i + j = k} C(m, i) C(n, j) / C(m + n, k) a_i b_j``."""
    weights = _product_weights(len(a) - 1, len(b) - 1)
    out: np.ndarray = np.einsum("kij,id,jd->kd", weights, a, b)
    return out


@functools.lru_cache(maxsize=64)
def _product_weights(m: int, n: int) -> np.ndarray:
    out = np.zeros((m + n + 1, m + 1, n + 1))
    for i in range(m + 1):
        for j in range(n + 1):
            out[i + j, i, j] = math.comb(m, i) * math.comb(n, j) / math.comb(m + n, i + j)
    return out


def _halves(hom: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    left, right, level = [hom[0]], [hom[-1]], hom
    while len(level) > 1:
        level = (level[:-1] + level[1:]) / 2
        left.append(level[0])
        right.append(level[-1])
    return np.array(left), np.array(right[::-1])


def _num(x: float) -> str:
    return repr(float(x)).replace("e+", "e")


def _pieces_to_write(curve: Curve) -> list[tuple[np.ndarray, np.ndarray | None]]:
    if isinstance(curve, Bezier):
        return [(curve.control_points, None)]
    if isinstance(curve, NURBS):
        if not curve.is_rational:
            return _pieces_to_write(curve.to_bspline())
        return [(b.control_points, b.weights) for b in curve.to_beziers()]
    return [(b.control_points, None) for b in curve.to_beziers()]


def path_data(curve: Curve, *, tol: float | None = None, index: int = 0) -> tuple[str, float]:
    """The SVG path data (``d``) of a 2-D curve and the bound on its distance (0.0: exact).

    Raises
    ------
    FormatError
        For a rational piece or one of degree above 3 without ``tol`` (rule
        ``"svg_exact"``), or of degree 0 (rule ``"svg_degree"``).

    Examples
    --------
    >>> from knotwork import BSpline
    >>> path_data(BSpline([0, 0, 1, 2, 2], [[0, 0], [1, 1], [2, 0]], 1))
    ('M 0.0 0.0 L 1.0 1.0 L 2.0 0.0', 0.0)
    """
    words: list[str] = []
    bound = 0.0
    for points, weights in _pieces_to_write(curve):
        p = len(points) - 1
        if p == 0:
            raise FormatError(
                f"curve_or_curves[{index}] is of degree 0 (a point): an SVG path cannot hold it",
                argument="curve_or_curves",
                rule="svg_degree",
                value=index,
            )
        if not words:
            words.append(f"M {_num(points[0][0])} {_num(points[0][1])}")
        if weights is None and p <= 3:
            words.append(_command(points))
            continue
        if tol is None:
            what = "rational pieces" if weights is not None else f"pieces of degree {p}"
            raise FormatError(
                f"curve_or_curves[{index}] has {what}: SVG paths hold polynomial pieces "
                "of degree <= 3 only; pass tol=... to write cubics within tol",
                argument="curve_or_curves",
                rule="svg_exact",
                value=index,
            )
        fit = cubic_pieces(points, np.ones(p + 1) if weights is None else weights, tol)
        bound = max(bound, fit.bound)
        words.extend(_command(c) for c in fit.cubics)
    start = _pieces_to_write(curve)[0][0][0]
    end = _pieces_to_write(curve)[-1][0][-1]
    if np.array_equal(start, end):
        words.append("Z")
    return " ".join(words), bound


def _command(points: np.ndarray) -> str:
    letter = "LQC"[len(points) - 2]
    return letter + " " + " ".join(f"{_num(x)} {_num(y)}" for x, y in points[1:])


def write(curves: Sequence[Curve], path: Any, *, tol: float | None = None) -> float:
    """Writes each 2-D curve as a ``<path>``; returns the largest error bound.

    Raises
    ------
    FormatError
        For a curve that is not 2-D, or that SVG cannot hold exactly when ``tol`` is
        None (see :func:`path_data`).
    ParameterError
        For a ``tol`` that is not a positive number.
    """
    if tol is not None and not (isinstance(tol, (int, float)) and math.isfinite(tol) and tol > 0):
        raise ParameterError(
            f"tol must be a positive number, got {tol!r}",
            argument="tol",
            rule="positive",
            value=tol,
        )
    need_dims(curves, (2,), "SVG")
    paths = [path_data(c, tol=tol, index=i) for i, c in enumerate(curves)]
    lo = np.min([np.asarray(c.control_points).min(axis=0) for c in curves], axis=0)
    hi = np.max([np.asarray(c.control_points).max(axis=0) for c in curves], axis=0)
    pad = max(float((hi - lo).max()) * 0.05, 1.0)
    x, y = lo - pad
    w, h = hi - lo + 2 * pad
    body = "\n".join(
        f'  <path d="{d}" fill="none" stroke="black" vector-effect="non-scaling-stroke"/>'
        for d, _ in paths
    )
    text = (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        f'<svg xmlns="http://www.w3.org/2000/svg" viewBox="{_num(x)} {_num(y)} {_num(w)} '
        f'{_num(h)}" width="{_num(w)}" height="{_num(h)}">\n{body}\n</svg>\n'
    )

    def save(tmp: str) -> None:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)

    replace_atomically(path, save)
    return max(b for _, b in paths)
