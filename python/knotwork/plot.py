"""The figures of the lecture notes, for any curve, drawn with matplotlib.

matplotlib is imported inside each function, so ``import knotwork`` (and even
``import knotwork.plot``) never imports it; install it with ``pip install
knotwork[plot]``. Every function takes ``ax=None`` (a new figure is made when it is
``None``) and returns the Axes it drew on, so figures compose::

    fig, (left, right) = plt.subplots(1, 2)
    plot.bezier(curve, ax=left)
    plot.span_hull(spline, 2.5, ax=right)

Curves are drawn in the plane of their first two coordinates, with equal aspect. A
scalar curve (``dim == 1``) is drawn as its graph ``u -> P(u)``, with its control
points at the Greville abscissae ``(u_{i+1} + ... + u_{i+p}) / p``: that is exactly the
planar curve whose first coordinate is ``u``, so every construction (de Casteljau,
convex hull) is drawn correctly for it too.

Every artist a function draws carries a ``gid`` naming its role (``"curve"``,
``"control-polygon"``, ``"de-casteljau-level-2"``, ``"segment-4"``, ``"affected"``...),
so that a figure can be restyled, or tested, by role.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any, Literal, TypeVar, Union, cast, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ._arrays import Floats
from .curves import NURBS, Bezier, BSpline, convex_hull_2d
from .errors import ShapeError
from .knots import KnotsLike, KnotVector, basis_triangle
from .knots import basis as _basis

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "basis",
    "bezier",
    "bspline",
    "compare_degrees",
    "compare_kinds",
    "de_casteljau",
    "local_modification",
    "span_hull",
    "surface",
]

Curve = Union[Bezier, BSpline, NURBS]
Spline = Union[BSpline, NURBS]

CURVE = "#1f5fbf"
POLYGON = "#7f7f7f"
POINTS = "#c0392b"
HULL = "#f5b041"
HIGHLIGHT = "#e67e22"
PALETTE = (
    "#1f77b4",
    "#ff7f0e",
    "#2ca02c",
    "#d62728",
    "#9467bd",
    "#8c564b",
    "#e377c2",
    "#17becf",
    "#bcbd22",
    "#7f7f7f",
)
SAMPLES = 400


# --------------------------------------------------------------------------- helpers


F = TypeVar("F", bound=Callable[..., Any])

#: The parameter and the result every figure function shares, written once: inserted
#: before the "Examples" section of each docstring by :func:`_draws_on_axes`.
_AXES_DOC = """    ax : matplotlib Axes, optional
        Where to draw; by default a new figure's Axes.

    Returns
    -------
    matplotlib.axes.Axes
        The Axes drawn on.

"""


def _draws_on_axes(function: F) -> F:
    """Completes ``function``'s docstring with the ``ax`` parameter and the result."""
    doc = function.__doc__ or ""
    function.__doc__ = doc.replace("\n\n    Examples\n", "\n" + _AXES_DOC + "    Examples\n", 1)
    return function


def _new_axes(ax: Axes | None, figsize: tuple[float, float] = (7.0, 5.0)) -> Axes:
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    _, new = plt.subplots(figsize=figsize, layout="constrained")
    return new


def _greville(knots: Floats, degree: int, n: int) -> Floats:
    if degree == 0:
        return np.asarray((knots[:n] + knots[1 : n + 1]) / 2)
    return np.array([knots[i + 1 : i + degree + 1].mean() for i in range(n)])


def _planar(curve: Curve) -> Curve:
    """The curve in the plane: its first two coordinates, or the graph of a scalar curve."""
    if not isinstance(curve, (Bezier, BSpline, NURBS)):
        raise TypeError(
            f"curve must be a Bezier or a BSpline or a NURBS curve, got {type(curve).__name__}"
        )
    pts = np.asarray(curve.control_points, dtype=np.float64).reshape(len(curve.control_points), -1)
    if isinstance(curve, NURBS):
        if pts.shape[1] == 1:
            # u = sum R_i g_i holds for B-splines (linear precision), not for rational
            # bases: the graph has no control points of its own.
            raise ShapeError(
                "a scalar NURBS curve has no graph in its control points; "
                "plot its homogeneous B-spline (curve.homogeneous) instead",
                argument="curve",
                rule="plane",
            )
        if pts.shape[1] == 2:
            return curve
        # The projection onto the first two coordinates commutes with the rational
        # combination: the same weights on the projected points.
        return NURBS(
            curve.knots, pts[:, :2], curve.degree, weights=curve.weights, periodic=curve.periodic
        )
    if isinstance(curve, Bezier):
        if pts.shape[1] >= 2:
            return curve if pts.shape[1] == 2 else Bezier(pts[:, :2])
        n = len(pts)
        abscissae = np.linspace(0.0, 1.0, n) if n > 1 else np.zeros(1)
        return Bezier(np.column_stack([abscissae, pts[:, 0]]))
    if pts.shape[1] == 2:
        return curve
    if pts.shape[1] > 2:
        return BSpline(curve.knots, pts[:, :2], curve.degree, periodic=curve.periodic)
    g = _greville(curve.knots, curve.degree, len(pts))
    # The graph of a closed scalar curve does not wrap (u grows): the same B-spline
    # without the wrap evaluates identically on the domain.
    return BSpline(curve.knots, np.column_stack([g, pts[:, 0]]), curve.degree)


def _is_graph(curve: Curve) -> bool:
    return curve.dim == 1


def _points(curve: Curve) -> Floats:
    return np.asarray(curve.control_points, dtype=np.float64).reshape(-1, 2)


def _sample(curve: Curve, lo: float, hi: float, count: int = SAMPLES) -> Floats:
    u = np.linspace(lo, hi, count)
    return np.asarray(curve(u), dtype=np.float64).reshape(count, 2)


def _as_spline(curve: Curve) -> Spline:
    return curve.to_bspline() if isinstance(curve, Bezier) else curve


def _spans(spline: Spline) -> list[int]:
    knots = spline.knots
    return [j for j in range(spline.degree, spline.n_control) if knots[j] < knots[j + 1]]


def _finish(ax: Axes, graph: bool, title: str | None = None) -> Axes:
    if graph:
        ax.margins(0.06)
        ax.set_xlabel("u")
        ax.set_ylabel("P(u)")
    else:
        ax.margins(0.08)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x")
        ax.set_ylabel("y")
    if title is not None:
        ax.set_title(title)
    ax.grid(True, color="#e5e5e5", linewidth=0.6)
    ax.set_axisbelow(True)
    return ax


def _draw_polygon(
    ax: Axes,
    points: Floats,
    *,
    closed: bool = False,
    labels: bool = True,
    label: str = "control polygon",
    colour: str = POLYGON,
    alpha: float = 1.0,
    gid: str = "control-polygon",
) -> None:
    xy = np.vstack([points, points[:1]]) if closed else points
    (line,) = ax.plot(
        xy[:, 0],
        xy[:, 1],
        "--",
        color=colour,
        linewidth=1.0,
        marker="o",
        markersize=5,
        markerfacecolor=POINTS,
        markeredgecolor="white",
        alpha=alpha,
        label=label,
        zorder=3,
    )
    line.set_gid(gid)
    if labels:
        _label_points(ax, points)


def _label_points(
    ax: Axes,
    points: Floats,
    first: int = 0,
    colour: str = POINTS,
    distance: float = 10.0,
    indices: Sequence[int] | None = None,
) -> None:
    """``P_i`` next to each point, pushed away from the points' centre."""
    if len(points) > 16:
        return
    centre = points.mean(axis=0)
    for k, (x, y) in enumerate(points):
        away = np.array([x, y]) - centre
        norm = float(np.hypot(*away))
        direction = away / norm if norm > 0 else np.array([0.0, 1.0])
        index = indices[k] if indices is not None else first + k
        text = ax.annotate(
            f"$P_{{{index}}}$",
            (x, y),
            xytext=(direction[0] * distance, direction[1] * distance),
            textcoords="offset points",
            ha="center",
            va="center",
            fontsize=9,
            color=colour,
        )
        text.set_gid("point-label")


def _polygon(curve: Curve) -> tuple[Floats, bool]:
    """The control polygon to draw: the closed polygon of a closed curve's own points."""
    pts = _points(curve)
    if isinstance(curve, (BSpline, NURBS)) and curve.periodic:
        return pts[curve.degree :], True
    return pts, False


def _user_index(curve: Curve, k: int) -> int:
    """The index of stored control point ``k`` among the points given to ``closed``."""
    if isinstance(curve, (BSpline, NURBS)) and curve.periodic:
        return (k - curve.degree) % (curve.n_control - curve.degree)
    return k


def _draw_curve(
    ax: Axes,
    xy: Floats,
    *,
    label: str | None = "curve",
    colour: str = CURVE,
    width: float = 2.0,
    gid: str = "curve",
    zorder: float = 2,
    **style: Any,
) -> None:
    (line,) = ax.plot(
        xy[:, 0], xy[:, 1], color=colour, linewidth=width, label=label, zorder=zorder, **style
    )
    line.set_gid(gid)


def _draw_whole(ax: Axes, curve: Curve, **style: Any) -> None:
    """``curve`` over its whole domain, in the plane of its first two coordinates."""
    plane = _planar(curve)
    _draw_curve(ax, _sample(plane, *plane.domain), **style)


def _plane_points(points: ArrayLike, who: str) -> Floats:
    """``points`` as an ``(n, dim >= 2)`` float array, or the ValueError of ``who``."""
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] < 2:
        raise ValueError(f"{who} draws planar curves: points must be (n, dim >= 2)")
    return pts


def _draw_hull(
    ax: Axes, points: Floats, *, gid: str, label: str, colour: str = HULL, alpha: float = 0.25
) -> None:
    from matplotlib.patches import Polygon

    pts = np.ascontiguousarray(points, dtype=np.float64)
    hull = pts[convex_hull_2d(pts)]
    patch = Polygon(
        hull,
        closed=True,
        facecolor=colour,
        edgecolor=colour,
        alpha=alpha,
        linewidth=1.5,
        label=label,
        zorder=1,
    )
    patch.set_gid(gid)
    ax.add_patch(patch)


def _fmt(x: float) -> str:
    return f"{x:g}"


def _draw_level(
    ax: Axes, level: Floats, colour: str, last: bool, first: bool, label: str | None
) -> Any:
    """One level of a de Casteljau / de Boor construction: a polyline, or the point."""
    if last:
        (line,) = ax.plot(
            level[:, 0], level[:, 1], "o", color=colour, markersize=9,
            markeredgecolor="black", label=label, zorder=5,
        )  # fmt: skip
        return line
    (line,) = ax.plot(
        level[:, 0], level[:, 1], "-", color=colour, linewidth=2.0 if first else 1.3,
        marker="s" if first else "o", markersize=4, label=label, zorder=4,
    )  # fmt: skip
    return line


def _label_at(ax: Axes, xy: Floats, text: str, colour: str, offset: tuple[float, float]) -> None:
    ax.annotate(
        text, (float(xy[0]), float(xy[1])), xytext=offset, textcoords="offset points",
        ha="center", va="center", fontsize=8, color=colour,
    ).set_gid("level-label")  # fmt: skip


# --------------------------------------------------------------------------- figures


@_draws_on_axes
def de_casteljau(
    curve: Curve, us: Sequence[float] = (0.25, 0.5, 0.75), ax: Axes | None = None
) -> Axes:
    """De Casteljau's construction at each ``u``, every level drawn (the notes' figure).

    Each level divides every segment of the one before in the ratio ``u : 1 - u``.
    For a Bezier curve of degree ``n`` the levels ``1 .. n`` are drawn per ``u``:
    levels ``1 .. n-1`` as polylines (gid ``"de-casteljau-level-k"``) and level ``n``,
    the point ``P(u)``, as a large dot (gid ``"de-casteljau-level-n"``). For a B-spline
    the same is drawn for de Boor's algorithm (:meth:`BSpline.de_boor`), whose level 0
    is the ``degree + 1`` control points of the span of ``u`` (gids ``"de-boor-level-k"``,
    level 0 included, highlighted on the polygon).

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
    us : sequence of float, optional
        The parameters, the notes' ``0.25, 0.5, 0.75`` by default.

    Examples
    --------
    >>> from knotwork.plot import de_casteljau
    >>> import matplotlib.pyplot as plt
    >>> import knotwork as kw
    >>> ax = de_casteljau(kw.Bezier([[0, 0], [1, 2], [3, 2], [4, 0]]), us=[0.5])
    >>> [line.get_gid() for line in ax.lines if "level" in (line.get_gid() or "")]
    ['de-casteljau-level-1', 'de-casteljau-level-2', 'de-casteljau-level-3']
    >>> plt.close(ax.figure)
    """
    ax = _new_axes(ax)
    plane = _planar(curve)
    graph = _is_graph(curve)
    a, b = plane.domain
    _draw_curve(ax, _sample(plane, a, b), colour="#9db4d6", width=1.5)
    poly, closed = _polygon(plane)
    _draw_polygon(ax, poly, closed=closed, label="control polygon (level 0)")
    is_bezier = isinstance(plane, Bezier)
    prefix = "de-casteljau-level" if is_bezier else "de-boor-level"
    named: set[int] = set()  # the levels already in the legend
    for u in us:
        if isinstance(plane, Bezier):
            levels = [np.asarray(level).reshape(-1, 2) for level in plane.de_casteljau(u)]
            first = 1
        elif isinstance(plane, NURBS):
            # De Boor on the homogeneous curve (w P, w), each point projected by x / w:
            # the rational construction (The NURBS Book, sec. 4.2).
            net = plane.homogeneous.de_boor(u)
            levels = [np.asarray(level[:, :-1] / level[:, -1:]) for level in net.levels]
            first = 0
        else:
            net = plane.de_boor(u)
            levels = [np.asarray(level).reshape(-1, 2) for level in net.levels]
            first = 0
        depth = len(levels) - 1
        for k in range(first, depth + 1):
            # Each level its own colour (the same at every u), so that the drawing
            # matches the levels P_i^r of the construction written out.
            colour = PALETTE[k % len(PALETTE)]
            label = None if k in named else (f"$P(u)$, level {k}" if k == depth else f"level {k}")
            named.add(k)
            level = levels[k]
            line = _draw_level(ax, level, colour, k == depth, k == 0, label)
            line.set_gid(f"{prefix}-{k}")
            if k == depth:
                _label_at(ax, level[0], f"$P({_fmt(u)})$", colour, (8, -14))
            elif is_bezier and len(us) == 1:
                for i, xy in enumerate(level):
                    _label_at(ax, xy, f"$P_{{{i}}}^{{{k}}}$", colour, (0, 9))
    ax.legend(fontsize=8, loc="best")
    name = "De Casteljau" if is_bezier else "De Boor"
    return _finish(ax, graph, f"{name}'s construction at u = {', '.join(_fmt(u) for u in us)}")


@_draws_on_axes
def bezier(curve: Curve, hull: bool = True, ax: Axes | None = None) -> Axes:
    """The curve, its control polygon and the polygon's convex hull.

    The notes: a Bezier curve lies in the convex hull of its control points (so does a
    B-spline, which is drawn the same way). The hull is computed by
    :func:`knotwork.curves.convex_hull_2d` and drawn as a shaded patch (gid
    ``"convex-hull"``).

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS
    hull : bool, optional
        Shade the convex hull of the control points.

    Examples
    --------
    >>> from knotwork.plot import bezier
    >>> import matplotlib.pyplot as plt
    >>> import knotwork as kw
    >>> ax = bezier(kw.Bezier([[0, 0], [1, 2], [3, 2], [4, 0]]))
    >>> [patch.get_gid() for patch in ax.patches]
    ['convex-hull']
    >>> plt.close(ax.figure)
    """
    ax = _new_axes(ax)
    plane = _planar(curve)
    pts, closed = _polygon(plane)
    if hull:
        _draw_hull(ax, pts, gid="convex-hull", label="convex hull")
    a, b = plane.domain
    kind = (
        f"Bezier curve of degree {plane.degree}"
        if isinstance(plane, Bezier)
        else (f"B-spline of degree {plane.degree}")
    )
    _draw_curve(ax, _sample(plane, a, b), label=kind)
    _draw_polygon(ax, pts, closed=closed)
    ax.legend(fontsize=8, loc="best")
    return _finish(ax, _is_graph(curve), f"{kind}, {len(pts)} control points")


@_draws_on_axes
def bspline(
    curve: Curve, knot_points: bool = True, segments: bool = True, ax: Axes | None = None
) -> Axes:
    """A B-spline as the notes draw it: its Bezier segments coloured, knot points marked.

    Each non-empty knot span ``[u_j, u_{j+1})`` of the domain is one polynomial
    (Bezier) segment, drawn in its own colour (gid ``"segment-j"``); the knot points
    ``P(u_i)`` at the distinct knots of the domain are one line of markers (gid
    ``"knot-points"``).

    Parameters
    ----------
    curve : BSpline, NURBS or Bezier
        A Bezier curve is drawn as its B-spline (one segment).
    knot_points : bool, optional
        Mark ``P(u_i)`` at each distinct knot of the domain.
    segments : bool, optional
        Colour each span's segment; otherwise draw the curve in one colour (gid
        ``"curve"``).

    Examples
    --------
    >>> from knotwork.plot import bspline
    >>> import matplotlib.pyplot as plt
    >>> import knotwork as kw
    >>> points = [[0, 0], [1, 2], [2, 2], [3, 0], [4, 1], [5, 3], [6, 0], [7, 1]]
    >>> ax = bspline(kw.BSpline.clamped(points, 3))  # the notes: 5 cubic segments
    >>> sum((line.get_gid() or "").startswith("segment") for line in ax.lines)
    5
    >>> plt.close(ax.figure)
    """
    ax = _new_axes(ax)
    plane = _as_spline(_planar(curve))
    graph = _is_graph(curve)
    knots = plane.knots
    spans = _spans(plane)
    per_span = max(40, SAMPLES // max(len(spans), 1))
    if segments:
        for k, j in enumerate(spans):
            xy = _sample(plane, float(knots[j]), float(knots[j + 1]), per_span)
            _draw_curve(
                ax,
                xy,
                label=f"[{_fmt(knots[j])}, {_fmt(knots[j + 1])}]",
                colour=PALETTE[k % len(PALETTE)],
                width=2.5,
                gid=f"segment-{j}",
            )
    else:
        a, b = plane.domain
        _draw_curve(ax, _sample(plane, a, b), label=f"degree {plane.degree}")
    poly, closed = _polygon(plane)
    _draw_polygon(ax, poly, closed=closed)
    n_knot_points = 0
    if knot_points:
        a, b = plane.domain
        values = np.unique(knots[(knots >= a) & (knots <= b)])
        xy = np.asarray(plane(values), dtype=np.float64).reshape(-1, 2)
        (line,) = ax.plot(
            xy[:, 0],
            xy[:, 1],
            "D",
            color="black",
            markerfacecolor="white",
            markersize=6,
            label="knot points $P(u_i)$",
            zorder=6,
        )
        line.set_gid("knot-points")
        n_knot_points = len(values)
        for t, (x, y) in zip(values, xy):
            ax.annotate(
                f"u={_fmt(t)}",
                (x, y),
                xytext=(6, 6),
                textcoords="offset points",
                fontsize=7,
                color="#333333",
            ).set_gid("knot-label")
    ax.legend(fontsize=7, loc="best", ncols=2 if len(spans) > 6 else 1)
    kind = "NURBS curve" if isinstance(plane, NURBS) else "B-spline"
    title = f"{kind} of degree {plane.degree}: {len(spans)} polynomial segments"
    if n_knot_points:
        title += f", {n_knot_points} knot points"
    return _finish(ax, graph, title)


def _basis_curves(kv: KnotVector, degree: int, top: int, per_span: int) -> tuple[Floats, Floats]:
    """Samples of every ``N_{i,degree}`` over the whole knot range, NaN between spans.

    Each span is sampled up to (just before) its right end, so that the jumps of
    discontinuous functions (degree 0, full multiplicity) are not drawn as steep lines.
    ``degree < top`` reads the row of the triangle of degree ``top``: the knots may
    repeat more than ``degree + 1`` times there, which :func:`knotwork.basis` refuses
    although the functions are defined (zero on the empty spans).
    """
    knots = kv.values
    parts: list[Floats] = []
    for j in range(len(knots) - 1):
        lo, hi = float(knots[j]), float(knots[j + 1])
        if lo == hi:
            continue
        u = np.linspace(lo, hi, per_span)
        u[-1] = hi - (hi - lo) * 1e-9
        parts.extend([u, np.array([np.nan])])
    u_all = np.concatenate(parts[:-1])
    n = len(knots) - degree - 1
    values = np.full((len(u_all), n), np.nan)
    finite = np.flatnonzero(~np.isnan(u_all))
    if degree == top:
        values[finite] = _basis(kv, degree, u_all[finite])
        return u_all, values
    values[finite] = 0.0
    for k in finite:
        first, row = basis_triangle(kv, top, float(u_all[k])).rows[degree]
        stop = min(first + len(row), n)
        values[k, first:stop] = row[: stop - first]
    return u_all, values


def _knots_text(values: Floats) -> str:
    shown = [_fmt(float(t)) for t in values]
    if len(shown) > 14:
        shown = [*shown[:6], "...", *shown[-6:]]
    return "(" + ", ".join(shown) + ")"


def _basis_axes(
    kv: KnotVector, degree: int, ax: Axes, domain_degree: int, notation: str = "degree"
) -> Axes:
    knots = kv.values
    second = degree + 1 if notation == "order" else degree  # N_{i,k}, k = p + 1, or N_{i,p}
    u, values = _basis_curves(kv, degree, domain_degree, 80)
    n = values.shape[1]
    for i in range(n):
        # Each function on its support [u_i, u_{i+d+1}) only, so that the zero parts
        # of the others do not pile up on the axis.
        lo, hi = float(knots[i]), float(knots[i + degree + 1])
        y = np.where((u >= lo) & (u < hi), values[:, i], np.nan)
        empty = lo == hi
        (line,) = ax.plot(
            u,
            y,
            color=PALETTE[i % len(PALETTE)],
            linewidth=1.8,
            label=f"_$N_{{{i},{second}}} = 0$" if empty else f"$N_{{{i},{second}}}$",
        )
        line.set_gid(f"N-{i}-{degree}")
    a, b = kv.domain(domain_degree)
    band = ax.axvspan(a, b, color="#f0f0f0", zorder=0, label=f"domain [{_fmt(a)}, {_fmt(b)}]")
    band.set_gid("domain")
    distinct = kv.distinct()
    ax.set_xticks(distinct)
    ax.set_xticklabels(
        [
            _fmt(t) if r == 1 else f"{_fmt(t)}\n(x{r})"
            for t, r in zip(distinct, kv.multiplicities())
        ],
        fontsize=8,
    )
    ax.set_xlim(float(knots[0]), float(knots[-1]))
    ax.set_ylim(-0.05, 1.08)
    ax.set_ylabel(f"k = {degree + 1}" if notation == "order" else f"degree {degree}")
    ax.grid(True, color="#e5e5e5", linewidth=0.6)
    ax.legend(
        fontsize=7,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        ncols=2 if n > 8 else 1,
        borderaxespad=0.0,
    )
    return ax


@overload
def basis(
    knots: KnotsLike,
    degree: int,
    ax: Axes | None = None,
    all_degrees: Literal[False] = False,
    *,
    notation: Literal["degree", "order"] = "degree",
) -> Axes: ...


@overload
def basis(
    knots: KnotsLike,
    degree: int,
    ax: Axes | Sequence[Axes] | NDArray[Any] | None = None,
    *,
    all_degrees: Literal[True],
    notation: Literal["degree", "order"] = "degree",
) -> NDArray[Any]: ...


def basis(
    knots: KnotsLike,
    degree: int,
    ax: Axes | Sequence[Axes] | NDArray[Any] | None = None,
    all_degrees: bool = False,
    *,
    notation: Literal["degree", "order"] = "degree",
) -> Axes | NDArray[Any]:
    """The basis functions ``N_{i,p}`` of a knot vector, over the whole knot range.

    The domain ``[u_p, u_{m-p}]``, where they sum to 1, is shaded; the knots are the
    x ticks, with their multiplicity above repeated ones. Functions that jump (degree 0,
    or at a knot of multiplicity ``p + 1``) are drawn without vertical lines.

    Parameters
    ----------
    knots : KnotVector or array_like
    degree : int
    ax : matplotlib Axes, optional
        With ``all_degrees=True``: ``degree + 1`` Axes (a sequence or array), or ``None``.
    all_degrees : bool, optional
        Draw the notes' triangle: one row of subplots per degree ``0 .. degree``, all on
        the same knots (each row's shaded domain is that of ``degree``).
    notation : {"degree", "order"}, optional
        Label the functions ``N_{i,p}`` by degree (the default) or ``N_{i,k}`` by the
        order ``k = p + 1`` of the lecture notes (and the rows ``k = 1 ..``).

    Returns
    -------
    matplotlib.axes.Axes, or numpy.ndarray of Axes
        One Axes; with ``all_degrees=True`` an object array of ``degree + 1`` Axes,
        ``[d]`` holding degree ``d`` (``result[0].figure`` is their Figure). Each line
        has gid ``"N-i-d"``.

    Examples
    --------
    >>> from knotwork.plot import basis
    >>> import matplotlib.pyplot as plt
    >>> ax = basis([0, 0, 0, 0, 1, 2, 2, 2, 2], 3)
    >>> [line.get_gid() for line in ax.lines]
    ['N-0-3', 'N-1-3', 'N-2-3', 'N-3-3', 'N-4-3']
    >>> axes = basis([0, 0, 0, 0, 1, 2, 2, 2, 2], 3, all_degrees=True)
    >>> axes.shape, len(axes[0].lines)
    ((4,), 8)
    >>> basis([0, 0, 0, 1, 1, 1], 2, notation="order").lines[0].get_label()
    '$N_{0,3}$'
    >>> plt.close("all")
    """
    kv = knots if isinstance(knots, KnotVector) else KnotVector(knots)
    kv.domain(degree)  # validates the degree against the knots
    if notation not in ("degree", "order"):
        raise ValueError(f'notation must be "degree" or "order", got {notation!r}')
    words = f"order k = {degree + 1}" if notation == "order" else f"degree {degree}"
    if not all_degrees:
        if ax is not None and not hasattr(ax, "plot"):
            raise TypeError("ax must be one matplotlib Axes when all_degrees is False")
        one = _new_axes(cast("Axes | None", ax))
        _basis_axes(kv, degree, one, degree, notation)
        one.set_xlabel("u")
        one.set_title(f"Basis functions of {words}, knots {_knots_text(kv.values)}")
        return one
    if ax is None:
        import matplotlib.pyplot as plt

        fig, grid = plt.subplots(
            degree + 1,
            1,
            sharex=True,
            figsize=(8.0, 1.9 * (degree + 1) + 0.6),
            layout="constrained",
            squeeze=False,
        )
        axes = np.asarray(grid[:, 0], dtype=object)
        rows = f"orders 1..{degree + 1}" if notation == "order" else f"degrees 0..{degree}"
        fig.suptitle(f"Basis functions of {rows}, knots {_knots_text(kv.values)}")
    else:
        axes = np.asarray(ax, dtype=object).reshape(-1)
        if len(axes) != degree + 1:
            raise ValueError(
                f"ax must hold degree + 1 = {degree + 1} Axes with all_degrees=True, "
                f"got {len(axes)}"
            )
    for d in range(degree + 1):
        _basis_axes(kv, d, axes[d], degree, notation)
    axes[-1].set_xlabel("u")
    return axes


@_draws_on_axes
def compare_kinds(points: ArrayLike, degree: int, ax: Axes | None = None) -> Axes:
    """Clamped, unclamped and closed curves of one degree on the same control points.

    The notes' three knot vector types: the clamped ("open") curve passes through the
    end points, the unclamped (periodic uniform) one does not, the closed one runs
    through the polygon wrapped around. Gids ``"clamped"``, ``"unclamped"``,
    ``"closed"``; the edge that closes the polygon is ``"closing-edge"``.

    Parameters
    ----------
    points : array_like, shape (n, dim)
    degree : int

    Examples
    --------
    >>> from knotwork.plot import compare_kinds
    >>> import matplotlib.pyplot as plt
    >>> square = [[0, 0], [2, 0], [3, 2], [1, 3], [-1, 2]]
    >>> ax = compare_kinds(square, 3)
    >>> [line.get_gid() for line in ax.lines][:3]
    ['clamped', 'unclamped', 'closed']
    >>> plt.close(ax.figure)
    """
    ax = _new_axes(ax)
    pts = _plane_points(points, "compare_kinds")
    # The unclamped curve is a part of the closed one (same uniform knots, the closed
    # one has the wrapped points too): the closed curve goes below, wide and light, the
    # unclamped one on top, so that both stay visible.
    curves = {
        "clamped": (BSpline.clamped(pts, degree), PALETTE[0], 2.0, 1.0, 3),
        "unclamped": (BSpline.unclamped(pts, degree), PALETTE[3], 2.0, 1.0, 4),
        "closed": (BSpline.closed(pts, degree), PALETTE[2], 6.0, 0.35, 2),
    }
    for name, (curve, colour, width, alpha, zorder) in curves.items():
        a, b = curve.domain
        _draw_whole(
            ax,
            curve,
            label=f"{name} (domain [{_fmt(a)}, {_fmt(b)}])",
            colour=colour,
            gid=name,
            width=width,
            alpha=alpha,
            zorder=zorder,
            solid_capstyle="butt",
        )
    xy = pts[:, :2]
    _draw_polygon(ax, xy)
    (edge,) = ax.plot(
        xy[[-1, 0], 0], xy[[-1, 0], 1], ":", color=POLYGON, linewidth=1.0, label="closing edge"
    )
    edge.set_gid("closing-edge")
    ax.legend(fontsize=8, loc="best")
    return _finish(ax, False, f"Degree {degree} on {len(xy)} points: clamped, unclamped, closed")


@_draws_on_axes
def compare_degrees(
    points: ArrayLike, degrees: Sequence[int] = (3, 5, 7), ax: Axes | None = None
) -> Axes:
    """Clamped B-splines of several degrees on the same control points (the notes' 3/5/7).

    The lower the degree, the closer the curve follows the control polygon. Gids
    ``"degree-d"``.

    Parameters
    ----------
    points : array_like, shape (n, dim)
        At least ``max(degrees) + 1`` points.
    degrees : sequence of int, optional

    Examples
    --------
    >>> from knotwork.plot import compare_degrees
    >>> import matplotlib.pyplot as plt
    >>> points = [[0, 0], [1, 3], [2, 0], [3, 3], [4, 0], [5, 3], [6, 0], [7, 3]]
    >>> ax = compare_degrees(points)
    >>> [line.get_gid() for line in ax.lines][:3]
    ['degree-3', 'degree-5', 'degree-7']
    >>> plt.close(ax.figure)
    """
    ax = _new_axes(ax)
    pts = _plane_points(points, "compare_degrees")
    for k, d in enumerate(degrees):
        colour = PALETTE[k % len(PALETTE)]
        _draw_whole(
            ax, BSpline.clamped(pts, d), label=f"degree {d}", colour=colour, gid=f"degree-{d}"
        )
    _draw_polygon(ax, pts[:, :2])
    ax.legend(fontsize=8, loc="best")
    listed = ", ".join(str(d) for d in degrees)
    return _finish(
        ax, False, f"Degrees {listed} on {len(pts)} points: lower degree follows the polygon"
    )


def _moved(curve: Curve, index: int, new_point: ArrayLike) -> Curve:
    """The curve with control point ``index`` moved (with its wrapped copies if closed)."""
    pts = np.asarray(curve.control_points, dtype=np.float64)
    scalar = pts.ndim == 1
    pts2 = pts.reshape(len(pts), -1).copy()
    target = np.asarray(new_point, dtype=np.float64).reshape(-1)
    dim = pts2.shape[1]
    if len(target) not in (dim, min(dim, 2)):
        raise ValueError(
            f"new_point must have {dim} coordinates (or the first two), got {len(target)}"
        )
    if isinstance(curve, (BSpline, NURBS)) and curve.periodic:
        period = curve.n_control - curve.degree
        if not 0 <= index < period:
            raise IndexError(f"index must be in 0..{period - 1} for this closed curve, got {index}")
        stored = [k for k in range(curve.n_control) if (k - curve.degree) % period == index]
    else:
        if not 0 <= index < len(pts2):
            raise IndexError(f"index must be in 0..{len(pts2) - 1}, got {index}")
        stored = [index]
    for k in stored:
        pts2[k, : len(target)] = target
    new_pts = pts2[:, 0] if scalar else pts2
    if isinstance(curve, Bezier):
        return Bezier(new_pts)
    if isinstance(curve, NURBS):
        return NURBS(
            curve.knots, new_pts, curve.degree, weights=curve.weights, periodic=curve.periodic
        )
    return BSpline(curve.knots, new_pts, curve.degree, periodic=curve.periodic)


@_draws_on_axes
def local_modification(
    curve: Curve, index: int, new_point: ArrayLike, ax: Axes | None = None
) -> Axes:
    """Before and after moving one control point, the part of the curve that moved highlighted.

    Moving ``P_i`` changes the curve only on ``[u_i, u_{i+p+1})`` (the notes'
    ``[u_i, u_{i+k})``): that piece of the new curve is drawn thick and translucent
    (gid ``"affected"``, label ``"affected: u in [a, b)"``, clipped to the domain), the
    old curve dashed (``"before"``), the new one solid (``"after"``). For a Bezier curve
    the piece is the whole curve: the notes' global modification. For a closed curve
    ``index`` counts the points as given to :meth:`BSpline.closed` and the piece wraps
    around (one ``"affected"`` line per stored copy of the point).

    Parameters
    ----------
    curve : BSpline, NURBS or Bezier
    index : int
        Which control point moves.
    new_point : array_like
        Its new position (all coordinates, or the first two).

    Examples
    --------
    >>> from knotwork.plot import local_modification
    >>> import matplotlib.pyplot as plt
    >>> import knotwork as kw
    >>> points = [[0, 0], [1, 2], [2, 2], [3, 0], [4, 1], [5, 3], [6, 0], [7, 1]]
    >>> ax = local_modification(kw.BSpline.clamped(points, 3), 4, [4, 3])
    >>> [line.get_label() for line in ax.lines if line.get_gid() == "affected"]
    ['affected: u in [1, 5)']
    >>> plt.close(ax.figure)
    """
    ax = _new_axes(ax)
    after = _moved(curve, index, new_point)
    before_plane = _planar(curve)
    after_plane = _planar(after)
    graph = _is_graph(curve)
    spline = _as_spline(curve)
    knots, p = spline.knots, spline.degree
    a, b = before_plane.domain
    _draw_curve(
        ax,
        _sample(before_plane, a, b),
        label="before",
        colour="#7f7f7f",
        gid="before",
        width=1.5,
        linestyle="--",
    )
    periodic = isinstance(curve, (BSpline, NURBS)) and curve.periodic
    # The moved point's interval [u_k, u_{k+p+1}): for a closed curve the stored copy
    # k = index + p, whose interval may run past the end of the domain and wraps (the
    # other copies' intervals are the same one shifted by the period).
    k = index + p if periodic else index
    lo, hi = float(knots[k]), float(knots[k + p + 1])
    if periodic:
        suffix = f" (mod {_fmt(b - a)})" if hi > b else ""
    else:
        lo, hi = max(lo, a), min(hi, b)
        suffix = ""
    if lo < hi:
        _draw_curve(
            ax,
            _sample(after_plane, lo, hi, 300),
            label=f"affected: u in [{_fmt(lo)}, {_fmt(hi)}){suffix}",
            colour=HIGHLIGHT,
            width=9.0,
            gid="affected",
            alpha=0.4,
            solid_capstyle="butt",
            zorder=1.5,
        )
    _draw_curve(ax, _sample(after_plane, a, b), label="after", gid="after")
    (old_pts, closed), (new_pts, _) = _polygon(before_plane), _polygon(after_plane)
    _draw_polygon(
        ax,
        old_pts,
        closed=closed,
        labels=False,
        label="polygon before",
        alpha=0.35,
        gid="polygon-before",
    )
    _draw_polygon(ax, new_pts, closed=closed, label="polygon after", gid="polygon-after")
    ax.annotate(
        "",
        xy=(new_pts[index, 0], new_pts[index, 1]),
        xytext=(old_pts[index, 0], old_pts[index, 1]),
        arrowprops={"arrowstyle": "->", "color": POINTS, "linewidth": 1.5},
    ).set_gid("move")
    ax.legend(fontsize=8, loc="best")
    if isinstance(curve, Bezier):
        title = f"Moving $P_{{{index}}}$ of a Bezier curve changes all of it (global modification)"
    else:
        title = (
            f"Moving $P_{{{index}}}$ changes the curve only on $[u_{{{k}}}, u_{{{k + p + 1}}})$ = "
            f"[{_fmt(float(knots[k]))}, {_fmt(float(knots[k + p + 1]))})"
        )
    return _finish(ax, graph, title)


@_draws_on_axes
def span_hull(curve: Curve, u: float, ax: Axes | None = None) -> Axes:
    """The strong convex hull: the piece on the span of ``u`` lies in the hull of its points.

    On the span ``[u_j, u_{j+1})`` containing ``u`` the curve depends only on
    ``P_{j-p} .. P_j``; the hull of those ``p + 1`` points is shaded (gid
    ``"span-hull"``), the points ringed (``"span-points"``), the span's piece of the
    curve drawn thick (``"span-piece"``) and ``P(u)`` marked (``"point"``).

    Parameters
    ----------
    curve : BSpline, NURBS or Bezier
    u : float
        A parameter in the domain.

    Examples
    --------
    >>> from knotwork.plot import span_hull
    >>> import matplotlib.pyplot as plt
    >>> import knotwork as kw
    >>> points = [[0, 0], [1, 2], [2, 2], [3, 0], [4, 1], [5, 3], [6, 0], [7, 1]]
    >>> ax = span_hull(kw.BSpline.clamped(points, 3), 2.5)
    >>> ax.patches[0].get_gid(), len(ax.patches[0].get_xy()) - 1  # closed: first repeated
    ('span-hull', 4)
    >>> plt.close(ax.figure)
    """
    ax = _new_axes(ax)
    plane = _as_spline(_planar(curve))
    graph = _is_graph(curve)
    knots, p = plane.knots, plane.degree
    j = plane.knot_vector.span(u, p)
    pts = _points(plane)
    local = pts[j - p : j + 1]
    indices = [_user_index(plane, k) for k in range(j - p, j + 1)]
    names = (
        f"$P_{{{j - p}}}$..$P_{{{j}}}$"
        if indices == list(range(j - p, j + 1))
        else ", ".join(f"$P_{{{i}}}$" for i in indices)
    )
    _draw_hull(ax, local, gid="span-hull", label=f"hull of {names}", colour=PALETTE[2], alpha=0.2)
    a, b = plane.domain
    _draw_curve(ax, _sample(plane, a, b), label="curve", colour="#9db4d6", width=1.5)
    lo, hi = float(knots[j]), float(knots[j + 1])
    _draw_curve(
        ax,
        _sample(plane, lo, hi, 200),
        label=f"span [{_fmt(lo)}, {_fmt(hi)})",
        colour=CURVE,
        width=3.0,
        gid="span-piece",
    )
    poly, closed = _polygon(plane)
    _draw_polygon(ax, poly, closed=closed, labels=False)
    (ring,) = ax.plot(
        local[:, 0],
        local[:, 1],
        "o",
        markersize=11,
        markerfacecolor="none",
        markeredgecolor=PALETTE[2],
        markeredgewidth=2,
        label=names,
        zorder=4,
    )
    ring.set_gid("span-points")
    _label_points(ax, local, colour="#1e7b1e", distance=15.0, indices=indices)
    point = np.asarray(plane(u), dtype=np.float64).reshape(2)
    (dot,) = ax.plot(
        [point[0]], [point[1]], "o", color="black", markersize=6, label=f"P({_fmt(u)})", zorder=6
    )
    dot.set_gid("point")
    ax.legend(fontsize=8, loc="best")
    return _finish(
        ax,
        graph,
        f"u = {_fmt(u)} in [{_fmt(lo)}, {_fmt(hi)}): the piece lies in the hull of {names}",
    )


# --- surfaces (issue 14) -------------------------------------------------------------


def _space(values: Floats, u: Floats, v: Floats) -> Floats:
    """Values of a surface as 3-d points: a scalar one as its graph ``(u, v, S)``, a
    planar one at height 0, the first three coordinates of any other."""
    if values.ndim == 2:  # scalar: the graph
        uu, vv = np.meshgrid(u, v, indexing="ij")
        return np.stack([uu, vv, values], axis=-1)
    if values.shape[-1] == 2:
        return np.concatenate([values, np.zeros((*values.shape[:-1], 1))], axis=-1)
    return values[..., :3]


def surface(
    surface: Any,
    *,
    net: bool = True,
    isocurves: int = 7,
    samples: int = 41,
    ax: Axes | None = None,
) -> Axes:
    """A surface in 3-d: the shaded surface (gid ``"surface"``), ``isocurves`` curves
    of constant u and of constant v (gids ``"isocurve-u-i"``, ``"isocurve-v-j"``) and,
    with ``net``, the control net (gid ``"control-net"``, its points
    ``"control-points"``).

    A scalar surface is drawn as its graph ``(u, v, S(u, v))`` with its control values
    at the Greville abscissae of each direction (that graph is the 3-d surface whose
    first coordinates are ``u`` and ``v``), a planar one at height 0.

    Parameters
    ----------
    surface : BezierSurface, BSplineSurface or NURBSSurface
    net : bool, optional
    isocurves : int, optional
        How many isocurves of each direction, the domain's edges included.
    samples : int, optional
        Points per direction of the shaded surface and along each isocurve.
    ax : mpl_toolkits.mplot3d.Axes3D, optional
        Axes with ``projection="3d"`` to draw on; a new figure when None.

    Returns
    -------
    Axes3D
        The Axes drawn on.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from knotwork import plot
    >>> from knotwork.surfaces import torus
    >>> ax = plot.surface(torus([0, 0, 0], 3, 1), isocurves=5)
    >>> sorted({(a.get_gid() or "").rstrip("-0123456789") for a in ax.get_children()} - {""})
    ['control-net', 'control-points', 'isocurve-u', 'isocurve-v', 'surface']
    >>> plt.close(ax.figure)
    """
    from .surfaces import Surface

    if not isinstance(surface, Surface):
        raise ShapeError(
            f"surface must be a knotwork surface, got {type(surface).__name__}",
            argument="surface",
            rule="surface",
            value=type(surface).__name__,
        )
    if ax is None:
        import matplotlib.pyplot as plt

        fig = plt.figure(figsize=(7.0, 5.5), layout="constrained")
        ax = fig.add_subplot(projection="3d")
    elif getattr(ax, "name", "") != "3d":
        raise ShapeError(
            'ax must be a 3-d Axes (projection="3d")',
            argument="ax",
            rule="projection_3d",
            value=getattr(ax, "name", None),
        )
    (a, b), (c, d) = surface.domain_u, surface.domain_v
    u, v = np.linspace(a, b, samples), np.linspace(c, d, samples)
    pts = _space(np.asarray(surface(u, v)), u, v)
    ax3 = cast(Any, ax)
    ax3.plot_surface(
        pts[..., 0], pts[..., 1], pts[..., 2], color=CURVE, alpha=0.35, linewidth=0, gid="surface"
    )
    for i, t in enumerate(np.linspace(a, b, isocurves)):
        line = _space(np.asarray(surface(np.array([t]), v)), np.array([t]), v)[0]
        ax3.plot(*line.T, color=CURVE, linewidth=0.9, gid=f"isocurve-u-{i}")
    for j, t in enumerate(np.linspace(c, d, isocurves)):
        line = _space(np.asarray(surface(u, np.array([t]))), u, np.array([t]))[:, 0]
        ax3.plot(*line.T, color=CURVE, linewidth=0.9, gid=f"isocurve-v-{j}")
    if net:
        _draw_net(ax3, surface)
    names = ("u", "v", "S(u, v)") if surface.dim == 1 else ("x", "y", "z")
    ax3.set_xlabel(names[0])
    ax3.set_ylabel(names[1])
    ax3.set_zlabel(names[2])
    ax3.set_box_aspect(np.ptp(pts.reshape(-1, 3), axis=0) + 1e-12)
    p, q = surface.degree
    ax3.set_title(f"{type(surface).__name__} of degrees ({p}, {q}), {surface.shape} control points")
    return cast("Axes", ax)


def _draw_net(ax: Any, surface: Any) -> None:
    """The control net's rows and columns and its points."""
    raw = np.asarray(surface.control_net, dtype=float)
    if raw.ndim == 2:  # scalar: control values over the Greville abscissae
        gu = _greville(np.asarray(surface.knots_u), surface.degree_u, raw.shape[0])
        gv = _greville(np.asarray(surface.knots_v), surface.degree_v, raw.shape[1])
        ctrl = _space(raw, gu, gv)
    else:
        ctrl = _space(raw, np.zeros(0), np.zeros(0))
    style = {"color": POLYGON, "linewidth": 0.7, "linestyle": "--", "gid": "control-net"}
    for row in ctrl:
        ax.plot(*row.T, **style)
    for column in ctrl.transpose(1, 0, 2):
        ax.plot(*column.T, **style)
    flat = ctrl.reshape(-1, 3)
    ax.scatter(*flat.T, color=POINTS, s=10, depthshade=False, gid="control-points")
